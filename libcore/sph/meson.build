# sph wing: appends its C files to lsph_sources (C++ only in terrain/cgal_shim.cpp).
lsph_sources += files('cells.c', 'pairs.c', 'forces.c', 'walls.c', 'timestep.c', 'integrate.c',
  'guards.c', 'sim.c', 'rest.c', 'terrain_hold.c', 'series.c', 'controls_io.c', 'run_options.c', 'dry_run.c', 'checkpoint.c', 'xdmf.c', 'solver.c',
  'accuracy.c')
