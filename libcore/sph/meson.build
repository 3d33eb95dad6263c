# sph wing: appends its C files to lsph_sources (C++ only in terrain/cgal_shim.cpp).
