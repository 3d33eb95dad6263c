/* What the ensemble's files share (not public). */
#ifndef LSPH_ENSEMBLE_INTERNAL_H
#define LSPH_ENSEMBLE_INTERNAL_H

#include <stdarg.h>
#include <stddef.h>

#include "lsph/ensemble.h"

/* Digits of a member id (at least 3): 000 .. n-1. */
int lsph_member_width(long n);
/* The whole file, malloc'd, NUL-terminated; NULL with errno set. */
char *lsph_slurp(const char *path, size_t *len);
/* path written through path.tmp and a rename; mode 0 keeps the default. */
int lsph_write_atomic(const char *path, const char *text, size_t len, int mode,
                      lsph_error *e);

/* Remove a file or folder tree (absent: fine). */
int lsph_remove_tree(const char *path, lsph_error *e);
/* The study folder arg (made if missing, its real path into dir, at most
 * LSPH_PATH_LEN): new, this study's (its study.toml is study_text), or with
 * overwrite another study's, whose members and the files named in
 * remove[] (NULL-terminated) are removed first. record is the file besides
 * members/ that marks a folder as holding a study's members (samples.csv,
 * calibration.csv). */
int lsph_claim_study_dir(const char *arg, const char *study, const char *study_text,
                         int overwrite, const char *record, const char *const *remove,
                         char *dir, const lsph_log *lg, lsph_error *e);
/* The Makefile of a calibration folder (its members' values in
 * members/NNN/values.mk), malloc'd; post_options NULL for none. */
char *lsph_calibration_makefile(const lsph_study *s, const char *programs, const char *dir,
                                const char *post_options, size_t *len);
/* A member's values.mk (v indexed by enum lsph_param; the material values
 * that are no input: base's), malloc'd. */
char *lsph_member_values_text(const char *id, const double *v, const lsph_material *base,
                              const char *release, size_t *len);
/* The inputs' values of the study's scene (v indexed by enum lsph_param):
 * the base material's values and the thickness; release 0. */
void lsph_study_values(const lsph_study *s, double *v);
/* The input (enum lsph_param) that is row k of the material table
 * (lsph/material_values.h), by its key; -1 when none. */
int lsph_study_material_param(size_t k);

#endif
