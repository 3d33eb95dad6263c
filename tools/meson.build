# The programs: thin mains over libcore, installed with an "lsph-" prefix so
# that no bare `run` or `post` lands on a user's PATH.
# Where lsph-post finds the gnuplot scripts of scripts/plots: LSPH_PLOT_SCRIPTS,
# else the installed copy, else the source tree (tools/plotter.c).
lsph_plots_install_dir = get_option('datadir') / 'lsph' / 'plots'
lsph_plots_conf = configuration_data()
lsph_plots_conf.set_quoted('LSPH_PLOTS_SOURCE_DIR',
  meson.project_source_root() / 'scripts' / 'plots')
lsph_plots_conf.set_quoted('LSPH_PLOTS_INSTALL_DIR',
  get_option('prefix') / lsph_plots_install_dir)
configure_file(output: 'plots_config.h', configuration: lsph_plots_conf)
install_data(files('../scripts/plots/deposit.gp', '../scripts/plots/profile.gp',
                   '../scripts/plots/probability.gp', '../scripts/plots/map_frame.gp',
                   '../scripts/plots/motion.gp', '../scripts/plots/energy.gp'),
  install_dir: lsph_plots_install_dir)

# What the mains share: the messages and number parsing (tool_common.c), and
# gnuplot for the pictures of lsph-post and lsph-ensemble (plotter.c), make
# for lsph-ensemble's calibration members (make_member.c).
tool_common = static_library('tool_common', 'tool_common.c', 'plotter.c',
  'make_member.c',
  dependencies: lsph_dep)
tool_common_dep = declare_dependency(link_with: tool_common,
  dependencies: lsph_dep, include_directories: include_directories('.'))

# name: source file. Add a line here as each stage lands.
lsph_tools = {
  'seed': files('seed.c'),
  'dem2bnd': files('dem2bnd.c'),
  'post': files('post.c'),
  'run': files('run.c'),
  'case': files('case.c'),
  'ensemble': files('ensemble.c'),
}

lsph_tool_exes = {}
lsph_tool_targets = []
foreach name, src : lsph_tools
  exe = executable('lsph-' + name, src,
    dependencies: tool_common_dep, install: true)
  lsph_tool_exes += {name: exe}
  lsph_tool_targets += exe
endforeach
