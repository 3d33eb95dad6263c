# ensemble wing: above report; appends its C files to lsph_sources.
lsph_sources += files('study.c', 'lhs.c', 'sample.c', 'ensemble_products.c',
  'ensemble_maps.c',
  'calibrate.c', 'ensemble_cli.c')
