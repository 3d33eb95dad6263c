# libcore: the shared library every tool is a thin main over. Each wing (io,
# geometry, terrain, source, sph, run, report, ensemble) appends its files to
# lsph_sources; the wings depend only on the ones listed before them.
lsph_inc = include_directories('include')
lsph_sources = files('status.c', 'checked.c', 'log.c', 'particles.c', 'grid.c', 'version.c', 'text.c',
  'cli.c',
  'keyvalue.c')
lsph_cpp_sources = []

subdir('io')
subdir('geometry')
subdir('terrain')
subdir('source')
subdir('sph')
subdir('run')
subdir('report')
subdir('ensemble')

lsph_deps = [m_dep, gdal_dep, hdf5_dep, openmp_dep, embree_dep, cgal_dep,
             gmp_dep, mpfr_dep, nlopt_dep]

libcore = library('lsph', lsph_sources + lsph_cpp_sources,
  include_directories: [lsph_inc, lsph_sph_inc],
  dependencies: lsph_deps,
  install: true)

lsph_dep = declare_dependency(link_with: libcore,
  include_directories: lsph_inc,
  dependencies: lsph_deps)
