# geometry wing, above io and below terrain, source and report (all three use
# it): surface meshes read and written (mesh_io.c), ray casting against them
# (raycast.c, Embree) and the CGAL shim (cgal_shim.cpp, the only C++: alpha
# shapes, polygon operations). Appends its files to lsph_sources and
# lsph_cpp_sources; the public headers are lsph/mesh_io.h, lsph/raycast.h and
# lsph/cgal_shim.h.
lsph_cpp_sources += files('cgal_shim.cpp')
lsph_sources += files('mesh_io.c', 'raycast.c')
