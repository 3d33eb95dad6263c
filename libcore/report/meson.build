# report wing: appends its C files to lsph_sources (C++ only in terrain/cgal_shim.cpp).

# Where post finds the gnuplot scripts of scripts/plots: LSPH_PLOT_SCRIPTS,
# else the installed copy, else the source tree.
lsph_plots_install_dir = get_option('datadir') / 'lsph' / 'plots'
lsph_plots_conf = configuration_data()
lsph_plots_conf.set_quoted('LSPH_PLOTS_SOURCE_DIR',
  meson.project_source_root() / 'scripts' / 'plots')
lsph_plots_conf.set_quoted('LSPH_PLOTS_INSTALL_DIR',
  get_option('prefix') / lsph_plots_install_dir)
configure_file(output: 'plots_config.h', configuration: lsph_plots_conf)
install_data(files('../../scripts/plots/deposit.gp', '../../scripts/plots/profile.gp',
                   '../../scripts/plots/motion.gp', '../../scripts/plots/energy.gp'),
  install_dir: lsph_plots_install_dir)

lsph_sources += files('run_state.c', 'deposit.c', 'runout.c', 'outline.c',
  'scoring.c', 'products.c', 'plots.c', 'report_format.c', 'post.c')
