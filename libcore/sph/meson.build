# sph wing, the numerical core: appends its C files to lsph_sources (C++ only
# in geometry/cgal_shim.cpp). Its private headers (state.h, ...) are read by
# the run wing above it through lsph_sph_inc.
lsph_sources += files('cells.c', 'pairs.c', 'forces.c', 'walls.c', 'timestep.c', 'integrate.c',
  'guards.c', 'sim.c', 'sim_read.c', 'rest.c', 'terrain_hold.c')
lsph_sph_inc = include_directories('.')
