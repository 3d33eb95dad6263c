/* The exact solver state in its working order, so that a resumed run
 * repeats the uninterrupted one bit for bit (same thread count). Stored in
 * /run/checkpoint of every run file. */
#ifndef LSPH_SPH_CHECKPOINT_H
#define LSPH_SPH_CHECKPOINT_H

#include "lsph/pipefile.h"
#include "state.h"

typedef struct sph_run_counters {
  double next_snapshot, next_series, peak_ke, below_since;
  long last_series_step, snapshots;
} sph_run_counters;

int sph_checkpoint_write(const lsph_sim *s, const sph_run_counters *rc, lsph_file *f,
                         lsph_error *e);
int sph_checkpoint_read(lsph_sim *s, sph_run_counters *rc, lsph_file *f, lsph_error *e);
/* The columns of the checkpoint group GROUP (SPH_CK_STATE, SPH_CK_LAGGED or
 * SPH_CK_REST) at PATH: every double field of fluid_fields.h that the group
 * keeps, the elasto-plastic model's only for it. Reading fails on a missing
 * or mis-sized column, except those named optional (older files). */
int sph_checkpoint_write_columns(const lsph_sim *s, int group, lsph_file *f, const char *path,
                                 lsph_error *e);
int sph_checkpoint_read_columns(lsph_sim *s, int group, lsph_file *f, const char *path,
                                lsph_error *e);
/* rest_checkpoint.c: the rest economy's part (GROUP), written when it is
 * on; read only when the resumed run has it on, else every particle starts
 * free */
int sph_rest_checkpoint_write(const lsph_sim *s, lsph_file *f, const char *group,
                              lsph_error *e);
int sph_rest_checkpoint_read(lsph_sim *s, lsph_file *f, const char *group, lsph_error *e);

#endif
