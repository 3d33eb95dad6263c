/* The pipeline file: one HDF5 layout for every stage (docs/file-format.md).
 *
 * Every stage works on an in-memory HDF5 image: lsph_file_load reads a named
 * file or stdin ("-") whole and opens it read-write in memory (core driver);
 * lsph_file_save writes the image to stdout ("-") or to a file (through a
 * temporary and a rename, so a failed stage leaves no partial output). A file
 * sent down a pipe is therefore byte-identical to the same file on disk.
 * Object timestamps are not recorded, so the same input gives the same bytes. */
#ifndef LSPH_PIPEFILE_H
#define LSPH_PIPEFILE_H

#include <stddef.h>
#include <stdint.h>

#include "lsph/grid.h"
#include "lsph/particles.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define LSPH_FORMAT_NAME "lsph"
#define LSPH_FORMAT_VERSION 1

typedef struct lsph_file lsph_file;

/* Root attributes (DESIGN §2). */
typedef struct lsph_meta {
  int dim;           /* 2 or 3 */
  char *crs_wkt;     /* malloc'd; "" when unknown */
  double origin[3];  /* CRS coordinates of the local origin, m */
  double spacing;    /* particle spacing dp, m */
} lsph_meta;

void lsph_meta_free(lsph_meta *m);

/* A new empty in-memory file with the root attributes of meta. */
int lsph_file_new(const lsph_meta *meta, lsph_file **out, lsph_error *e);
/* Read path ("-": stdin) and check format name and version. `name` is how
 * the input is called in messages (usually path; "stdin" for "-"). */
int lsph_file_load(const char *path, lsph_file **out, lsph_error *e);
/* Write the image to path ("-": stdout). Refuses nothing; the tool decides
 * what may be overwritten. */
int lsph_file_save(lsph_file *f, const char *path, lsph_error *e);
/* The serialized image (malloc'd copy), for tests and for callers that send
 * it elsewhere. */
int lsph_file_image(lsph_file *f, void **buf, size_t *len, lsph_error *e);
void lsph_file_close(lsph_file *f);

/* The name used in messages ("stdin" or the path). */
const char *lsph_file_name(const lsph_file *f);
/* The raw HDF5 file id (hid_t) for code that writes its own groups. */
int64_t lsph_file_hid(const lsph_file *f);
/* The bytes of the image a loaded file was opened from (0 for a new one). */
size_t lsph_file_loaded_bytes(const lsph_file *f);

int lsph_file_get_meta(lsph_file *f, lsph_meta *m, lsph_error *e);
/* Appends "program version args..." as one line of the root `history`;
 * argc/argv as main received them (argv[0], the program's path, is left out). */
int lsph_file_append_history(lsph_file *f, const char *program, int argc,
                             char *const argv[], lsph_error *e);
/* The history, one line per stage, malloc'd ("" when none). */
char *lsph_file_history(lsph_file *f);

/* 1 when an object (group or dataset) exists at path, else 0. */
int lsph_file_has(lsph_file *f, const char *path);
/* 1 when the object at path has the attribute name. */
int lsph_file_has_attr(lsph_file *f, const char *path, const char *name);
/* Fails with "NAME: not a STAGE file (no PATH)" when path is missing. */
int lsph_file_require(lsph_file *f, const char *path, const char *what,
                      lsph_error *e);
/* Remove an object if it exists (e.g. a stage replacing its own output). */
int lsph_file_remove(lsph_file *f, const char *path, lsph_error *e);

/* Particle sets and tables, at fixed group paths or (fluid) any group so
 * snapshots share the layout. */
int lsph_file_write_boundary(lsph_file *f, const lsph_boundary *b, lsph_error *e);
int lsph_file_read_boundary(lsph_file *f, lsph_boundary *b, lsph_error *e);
int lsph_file_write_fluid(lsph_file *f, const char *group, const lsph_fluid *fl,
                          lsph_error *e);
int lsph_file_read_fluid(lsph_file *f, const char *group, lsph_fluid *fl,
                         lsph_error *e);
int lsph_file_write_materials(lsph_file *f, const lsph_materials *t, lsph_error *e);
int lsph_file_read_materials(lsph_file *f, lsph_materials *t, lsph_error *e);
/* A grid (elevation, maxima) at a dataset path; geotransform and CRS as
 * attributes; NaN for no data. */
int lsph_file_write_grid(lsph_file *f, const char *path, const lsph_grid *g,
                         const char *units, const char *description,
                         lsph_error *e);
int lsph_file_read_grid(lsph_file *f, const char *path, lsph_grid *g,
                        lsph_error *e);

/* Generic datasets: rank 1 or 2 arrays with units and description. */
enum lsph_type { LSPH_F64, LSPH_F32, LSPH_I32, LSPH_I64, LSPH_U8 };
int lsph_file_write_array(lsph_file *f, const char *path, enum lsph_type t,
                          int rank, const size_t *dims, const void *data,
                          const char *units, const char *description,
                          lsph_error *e);
/* Reads into a malloc'd buffer converted to type t; dims gets rank entries. */
int lsph_file_read_array(lsph_file *f, const char *path, enum lsph_type t,
                         int rank, size_t *dims, void **data, lsph_error *e);

/* Attributes on any object (path "/" for root). */
int lsph_file_set_attr_f64(lsph_file *f, const char *path, const char *name,
                           size_t n, const double *v, lsph_error *e);
int lsph_file_get_attr_f64(lsph_file *f, const char *path, const char *name,
                           size_t n, double *v, lsph_error *e);
int lsph_file_set_attr_i64(lsph_file *f, const char *path, const char *name,
                           int64_t v, lsph_error *e);
int lsph_file_get_attr_i64(lsph_file *f, const char *path, const char *name,
                           int64_t *v, lsph_error *e);
int lsph_file_set_attr_str(lsph_file *f, const char *path, const char *name,
                           const char *v, lsph_error *e);
/* malloc'd string, NULL on failure (with e set). */
char *lsph_file_get_attr_str(lsph_file *f, const char *path, const char *name,
                             lsph_error *e);
/* Create a group and any missing parents. */
int lsph_file_make_group(lsph_file *f, const char *path, lsph_error *e);

#ifdef __cplusplus
}
#endif
#endif
