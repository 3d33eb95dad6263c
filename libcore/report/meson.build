# report wing: appends its C files to lsph_sources (C++ only in geometry/cgal_shim.cpp).

lsph_sources += files('run_state.c', 'deposit.c', 'runout.c', 'outline.c',
  'scoring.c', 'products.c', 'plots.c', 'picture.c', 'probability_map.c', 'plot_text.c', 'report_format.c', 'post.c', 'post_cli.c')
