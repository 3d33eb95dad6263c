# run wing, the driver above the numerical core (sph/): lsph_run_file and its
# load, loop and finish, the checkpoint, series, XDMF and the /run
# attributes of the controls, lsph-run's options and dry run, and the
# ladder's accuracy table. Appends its C files to lsph_sources; reads the
# core's private headers (state.h, ...) through lsph_sph_inc.
lsph_sources += files('series.c', 'controls_io.c', 'run_options.c', 'dry_run.c',
  'dry_run_estimate.c', 'checkpoint.c', 'rest_checkpoint.c', 'xdmf.c', 'solver.c', 'accuracy.c')
