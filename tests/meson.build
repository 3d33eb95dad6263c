# Test suites: unit (C programs over libcore), cli (shell scripts over the
# built programs). Long validation cases go in the 'validation' suite and
# benchmarks through benchmark(); neither is part of the default run.
test_env = environment()
test_env.set('LSPH_BUILD', meson.project_build_root())
test_env.set('LSPH_SOURCE', meson.project_source_root())
test_env.set('OMP_WAIT_POLICY', 'passive')
bash = find_program('bash')

test_util = static_library('test_util', 'unit/test_util.c',
  dependencies: lsph_dep)
test_util_dep = declare_dependency(link_with: test_util, dependencies: lsph_dep,
  include_directories: include_directories('unit'))

# Unit tests: name: source. Each is a C program that exits non-zero on failure.
unit_tests = {
  'report_alpha': 'unit/test_report_alpha.c',
  'kernel': 'unit/test_kernel.c',
  'cells': 'unit/test_cells.c',
  'solver_conservation': 'unit/test_solver_conservation.c',
  'solver_hydrostatic': 'unit/test_solver_hydrostatic.c',
  'solver_dambreak': 'unit/test_solver_dambreak.c',
  'solver_plastic': 'unit/test_solver_plastic.c',
  'solver_threads': 'unit/test_solver_threads.c',
  'solver_obstacle': 'unit/test_solver_obstacle.c',
  'solver_series': 'unit/test_solver_series.c',
  'solver_maxima': 'unit/test_solver_maxima.c',
  'solver_guards': 'unit/test_solver_guards.c',
  'seed_volume': 'unit/test_seed_volume.c',
  'seed_mesh': 'unit/test_seed_mesh.c',
  'seed_material': 'unit/test_seed_material.c',
  'dem2bnd': 'unit/test_dem2bnd.c',
  'reach': 'unit/test_reach.c',
  'grid_io': 'unit/test_grid_io.c',
  'report_post': ['unit/test_report_post.c', 'unit/test_report_synthetic.c'],
  'pipefile': 'unit/test_pipefile.c',
  'accuracy': 'unit/test_accuracy.c',
  'run_options': 'unit/test_run_options.c',
  'seed_cli': 'unit/test_seed_cli.c',
  'dem2bnd_cli': 'unit/test_dem2bnd_cli.c',
  'post_cli': 'unit/test_post_cli.c',
  'case_cli': 'unit/test_case_cli.c',
  'ensemble_lhs': 'unit/test_ensemble_lhs.c',
  'ensemble_cli': 'unit/test_ensemble_cli.c',
  'sim_memory': 'unit/test_sim_memory.c',
}
foreach name, src : unit_tests
  test(name, executable('test_' + name, src, dependencies: test_util_dep),
    env: test_env, suite: 'unit', timeout: 300)
endforeach

# The incline of tests/unit/test_solver_incline.c, one test per model and
# check. The Cross model's stop/go and creep checks fail on that scene (it
# creeps below yield): they run as expected failures, so that a change that
# makes them pass is seen (meson reports it as an unexpected pass, a failure).
test_incline = executable('test_solver_incline', 'unit/test_solver_incline.c',
  dependencies: test_util_dep)
foreach mode : ['elastoplastic', 'cross', 'cross-stop', 'cross-creep']
  test('solver_incline_' + mode.underscorify(), test_incline, args: [mode],
    env: test_env, suite: 'unit', timeout: 300,
    should_fail: mode in ['cross-stop', 'cross-creep'])
endforeach

# CLI tests: name: script (bash). Run after the programs are built.
cli_tests = {
  'pipeline': 'cli/pipeline.sh',
  'cli_dem2bnd': 'cli/dem2bnd.sh',
  'seed': 'cli/seed.sh',
  'post': 'cli/post.sh',
  'run': 'cli/run.sh',
  'resume_bits': 'cli/resume_bits.sh',
  'run_target': 'cli/run_target.sh',
  'run_rest': 'cli/run_rest.sh',
  'run_yield': 'cli/run_yield.sh',
  'run_dilatancy': 'cli/run_dilatancy.sh',
  'xdmf': 'cli/xdmf.sh',
  'gis': 'cli/gis.sh',
  'field_incline': 'cli/field_incline.sh',
  'terrain_holds': 'cli/terrain_holds.sh',
  'sound_speed': 'cli/sound_speed.sh',
  'cli_case': 'cli/case.sh',
  'help_options': 'cli/help_options.sh',
  'cli_case_channel': 'cli/case_channel.sh',
  'cli_case_flume': 'cli/case_flume.sh',
  'stability_quick': 'cli/stability_quick.sh',
  'validation_quick': 'cli/validation_quick.sh',
  'cli_ensemble': 'cli/ensemble.sh',
  'cli_ensemble_calibrate': 'cli/ensemble_calibrate.sh',
}
foreach name, script : cli_tests
  test(name, bash, args: [files(script)], env: test_env, suite: 'cli',
    timeout: 600, depends: lsph_tool_targets)
endforeach
# The 2D dam break's error against Martin & Moyce 1952 and Koshizuka & Oka
# 1996 grows with resolution (a/dp = 12 -> 24 by more than the experiments'
# scatter): an expected failure. It is no bug of the solver (with the
# artificial viscosity held at one viscosity the front converges, and
# validation_quick checks that): the default alpha's viscosity alpha h c0 / 8
# vanishes as h does, and the front tends to the ideal fluid's instant
# release, which both experiments lag (the gate's lift, the floor's boundary
# layer; docs/validation.md, "Why the 2D error grows with resolution"). When
# this passes unexpectedly, the drift is gone: drop should_fail.
test('validation_quick_drift', bash, args: [files('cli/validation_quick.sh'), '--drift'],
  env: test_env, suite: 'cli', timeout: 600, depends: lsph_tool_targets, should_fail: true)

# Golden run files compared bit for bit (tests/cli/golden.sh): the build's
# settings are part of what fixes the answers' last bits.
golden_env = test_env
golden_env.set('LSPH_BUILDTYPE', get_option('buildtype'))
golden_env.set('LSPH_SANITIZE_OPTION', get_option('b_sanitize'))
golden_env.set('LSPH_NATIVE', get_option('native') ? 'true' : 'false')
golden_env.set('CC', meson.get_compiler('c').cmd_array()[0])
test('golden', bash, args: [files('cli/golden.sh')], env: golden_env, suite: 'cli',
  timeout: 600, depends: lsph_tool_targets)

# The bad-input corpus (docs/bad-input.md): a maker of broken pipeline files
# and one script per program, replaying tests/data/bad/ too.
lsph_badfile = executable('lsph-badfile', 'fuzz/badfile.c', dependencies: lsph_dep)
bad_input_tests = {
  'bad_dem2bnd': 'cli/bad_dem2bnd.sh',
  'bad_seed': 'cli/bad_seed.sh',
  'bad_run': 'cli/bad_run.sh',
  'bad_post': 'cli/bad_post.sh',
}
foreach name, script : bad_input_tests
  test(name, bash, args: [files(script)], env: test_env, suite: 'cli',
    timeout: 300, depends: lsph_tool_targets + [lsph_badfile])
endforeach

# The fuzz targets (tests/fuzz/fuzz_*.c, scripts/fuzz.sh) built without
# libFuzzer, to replay the kept findings and the corpus of tests/data/bad/
# through the same readers and checks in the default suite (and under the
# sanitizers in scripts/test.sh's second stage). The hdf5-*.h5 files crash
# inside HDF5 1.10.8 itself (docs/bad-input.md) and are left out here.
replay_pipefile = executable('replay-pipefile',
  ['fuzz/fuzz_pipefile.c', 'fuzz/replay_main.c'], dependencies: [lsph_dep, hdf5_dep])
replay_text = executable('replay-text-inputs',
  ['fuzz/fuzz_text_inputs.c', 'fuzz/replay_main.c'], dependencies: lsph_dep)
bad_h5 = []
bad_text = []
foreach f : run_command('sh', '-c',
    'cd "$1" && ls', '-', meson.current_source_dir() / 'data' / 'bad',
    check: true).stdout().strip().split('\n')
  if f.endswith('.h5') and not f.startswith('hdf5-')
    bad_h5 += files('data/bad' / f)
  elif f.endswith('.toml') or f.endswith('.obj') or f.endswith('.stl') or f.endswith('.ply')
    bad_text += files('data/bad' / f)
  endif
endforeach
# under the sanitizers an allocation over 2 GB is a finding too (as it is to
# the fuzzer): no kept input needs one
replay_env = test_env
replay_env.set('ASAN_OPTIONS', 'detect_leaks=0:exitcode=86:max_allocation_size_mb=2048')
test('fuzz_replay_pipefile', replay_pipefile, args: bad_h5, env: replay_env, suite: 'cli')
test('fuzz_replay_text_inputs', replay_text, args: ['--pick-by-extension'] + bad_text,
  env: test_env, suite: 'cli')

# The validation ladder (scripts/validate.sh, docs/validation.md): 117
# runs, some two hours on one core. Run it with `meson test -C build --suite
# validation`; the default setup leaves it out (tests/cli/validation_quick.sh
# is its fast subset).
test('validation', bash,
  args: [files('../scripts/validate.sh'), '--out', meson.current_build_dir() / 'validation'],
  env: test_env, suite: 'validation', timeout: 10800, depends: lsph_tool_targets)
add_test_setup('default', exclude_suites: ['validation'], is_default: true)
