/* A tiny check harness for the unit tests, and writers for the analytic
 * inputs the tests make themselves (DEMs through GDAL). */
#ifndef LSPH_TEST_UTIL_H
#define LSPH_TEST_UTIL_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

extern int test_failures;
extern int test_checks;

#define CHECK(cond, ...)                                                   \
  do {                                                                     \
    test_checks++;                                                         \
    if (!(cond)) {                                                         \
      test_failures++;                                                     \
      fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
      fprintf(stderr, __VA_ARGS__);                                        \
      fputc('\n', stderr);                                                 \
    }                                                                      \
  } while (0)

/* |a - b| <= tol */
#define CHECK_CLOSE(a, b, tol, what)                                         \
  do {                                                                       \
    double a_ = (a), b_ = (b), t_ = (tol);                                   \
    CHECK(fabs(a_ - b_) <= t_, "%s: %.12g vs %.12g (tol %.3g)", what, a_, b_, t_); \
  } while (0)

/* Print "name: N passed, N failed" and return the exit status. */
int test_summary(const char *name);

/* A command line for a parser under test: argv[0] = program, then the
 * words of ap up to a NULL (at most max - 2 of them), argv[argc] = NULL;
 * returns argc. */
int test_argv(char **argv, int max, const char *program, va_list ap);

/* static int parse(TYPE *c, lsph_error *e, words..., NULL): the parser
 * FN(argc, argv, c, e) of PROGRAM on a command line given as words, with e
 * cleared first; returns its status (the words in a static array of
 * parse's own). One per parser test. */
#define TEST_CLI_PARSE(TYPE, PROGRAM, FN)                                   \
  static int parse(TYPE *c, lsph_error *e, ...) {                           \
    static char *argv_[64];                                                 \
    va_list ap;                                                             \
    va_start(ap, e);                                                        \
    int argc = test_argv(argv_, 64, PROGRAM, ap);                           \
    va_end(ap);                                                             \
    memset(e, 0, sizeof *e);                                                \
    return FN(argc, argv_, c, e);                                           \
  }

/* A fresh temporary directory (removed by the caller or left in /tmp). */
const char *test_tmpdir(void);

/* Write a GeoTIFF DEM of nx*ny cells with geotransform gt and CRS (EPSG
 * code, or 0 for none), values from f(x, y) at cell centres; f returning NaN
 * writes nodata (-9999). Returns 0 on success. */
typedef double (*test_dem_fn)(double x, double y, void *user);
int test_write_dem(const char *path, int nx, int ny, const double gt[6],
                   int epsg, test_dem_fn f, void *user);

#endif
