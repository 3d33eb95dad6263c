# The programs: thin mains over libcore, installed with an "lsph-" prefix so
# that no bare `run` or `post` lands on a user's PATH.
tool_common = static_library('tool_common', 'tool_common.c',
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
