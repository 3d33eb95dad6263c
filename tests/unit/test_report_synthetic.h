/* A run file with a known final state, written through libcore, for the
 * report tests (unit and CLI). See test_report_post.c for the numbers. */
#ifndef LSPH_TEST_REPORT_SYNTHETIC_H
#define LSPH_TEST_REPORT_SYNTHETIC_H

#include "lsph/pipefile.h"

/* The 3D scene: a plane z = 100 - 0.5 x (local x) on a 40 x 30 grid of 2 m
 * cells in EPSG:32632 whose top-left corner is the local origin + (0, 60);
 * origin (500000, 4000000, 0); dp = 1 m; rho = 2000.
 * Initial mass: 5 x 8 x 4 particles at x = 10..14 (+0.5), y = 20..27 (+0.5),
 * z = 100 - 0.5 x + 0.5 + k. Final state (t = 10 s): 10 x 8 x 2 particles
 * at x = 50..59 (+0.5), y = 20..27 (+0.5), z = 70.5 + k. Snapshot 000000 at
 * t = 0 (the initial state), 000001 at t = 5 (the initial mass moved 20 m
 * down the x axis). Series over t = 0..10 s step 0.1. */
#define SYN_ORIGIN_X 500000.0
#define SYN_ORIGIN_Y 4000000.0
#define SYN_EPSG 32632

/* parts: bit 1 /run/final, bit 2 /run/snapshots, bit 4 /run/series,
 * bit 8 /run/maxima; 0 gives a file with /run but no state. */
int syn_write_run(const char *path, int parts);
/* A boundary-only file (what dem2bnd writes). */
int syn_write_boundary_only(const char *path);
/* The 2D scene: profile s = 0..100 (1 m samples), z = 50 - 0.3 s, trace
 * x = 1000 + 0.6 s, y = 2000 + 0.8 s; initial 5 x 2 particles at s = 5..9,
 * final 10 x 1 at s = 60..69 (z = 50 - 0.3 s + 0.5). */
int syn_write_run_2d(const char *path);

#endif
