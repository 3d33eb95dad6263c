# terrain wing: appends its C files to lsph_sources (C++ only in geometry/cgal_shim.cpp).
lsph_sources += files('boundary_from_grid.c', 'normals.c', 'profile.c')
lsph_sources += files('dem2bnd.c', 'dem2bnd_cli.c', 'reach.c', 'fall_height.c')
lsph_sources += files('box.c', 'heightfield.c')
