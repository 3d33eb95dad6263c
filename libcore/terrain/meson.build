# terrain wing: appends its C files to lsph_sources (C++ only in terrain/cgal_shim.cpp).
lsph_cpp_sources += files('cgal_shim.cpp')
