project('lsph', ['c', 'cpp'],
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>=1.0',
  default_options: [
    'c_std=gnu11',
    'cpp_std=c++17',
    'warning_level=2',
    'buildtype=release',
    'b_ndebug=if-release',
  ])

cc = meson.get_compiler('c')
m_dep = cc.find_library('m', required: false)
gdal_dep = dependency('gdal')
hdf5_dep = dependency('hdf5', language: 'c')
openmp_dep = dependency('openmp')
embree_dep = dependency('embree', method: 'cmake')
cgal_dep = dependency('CGAL', method: 'cmake')
gmp_dep = dependency('gmp')
mpfr_dep = dependency('mpfr')
# calibration's derivative-free search (libcore/ensemble/calibrate.c)
nlopt_dep = dependency('nlopt')

add_project_arguments('-DLSPH_VERSION="@0@"'.format(meson.project_version()),
  language: ['c', 'cpp'])
add_project_arguments(cc.get_supported_arguments(['-Wno-unused-parameter']),
  language: 'c')
# sqrt and the like need not set errno (nothing reads it after a math call):
# without this a sqrt in a loop is a possible library call, and the solver's
# pair loops (libcore/sph/forces.c) cannot be vectorised.
add_project_arguments(cc.get_supported_arguments(['-fno-math-errno']),
  language: ['c', 'cpp'])
if get_option('native')
  add_project_arguments(cc.get_supported_arguments(['-march=native']),
    language: ['c', 'cpp'])
endif

subdir('libcore')
subdir('tools')
subdir('tests')
