# io wing: appends its C files to lsph_sources (C++ only in geometry/cgal_shim.cpp).

lsph_sources += files('pipefile.c')
lsph_sources += files('gis_write.c')
lsph_sources += files('grid_io.c', 'vectors.c')
