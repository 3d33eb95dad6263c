# source wing: appends its C files to lsph_sources (C++ only in geometry/cgal_shim.cpp).
lsph_sources += files('material.c', 'seed_cli.c', 'case_cli.c', 'case_scene.c', 'lattice.c', 'seed_polygon.c',
  'seed_raster.c', 'seed_failure_surface.c', 'seed_mesh.c', 'seed_range.c', 'seed_profile.c',
  'seed.c')
