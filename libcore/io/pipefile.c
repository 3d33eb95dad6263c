/* The pipeline file (docs/file-format.md): an HDF5 image held in memory with
 * the core driver, loaded whole from a file or stdin and saved whole to a
 * file (temporary + rename) or stdout. */
#include "lsph/pipefile.h"

#include <errno.h>
#include <hdf5.h>
#include <libgen.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lsph/checked.h"
#include "lsph/material.h"
#include "lsph/version.h"

struct lsph_file {
  hid_t fid;
  char *name;
  /* bytes of the image it was loaded from (0: a new file): a bound on what
   * it can hold that a corrupt superblock cannot raise */
  size_t loaded_bytes;
};

static const char hdf5_signature[8] = {'\211', 'H', 'D', 'F', '\r', '\n', '\032', '\n'};

static void quiet_hdf5(void) {
  static int done = 0;
  if (!done) {
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    done = 1;
  }
}

/* Each in-memory file needs a name no other open file has. */
static void memory_name(char *buf, size_t len) {
  static unsigned long counter = 0;
  snprintf(buf, len, "lsph-memory-%ld-%lu", (long)getpid(), ++counter);
}

static hid_t core_fapl(void) {
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 1 << 20, 0);
  return fapl;
}

static char *dup_str(const char *s) {
  size_t n = strlen(s) + 1;
  char *d = malloc(n);
  if (d) memcpy(d, s, n);
  return d;
}

void lsph_meta_free(lsph_meta *m) {
  free(m->crs_wkt);
  m->crs_wkt = NULL;
}

const char *lsph_file_name(const lsph_file *f) { return f->name; }
int64_t lsph_file_hid(const lsph_file *f) { return (int64_t)f->fid; }
size_t lsph_file_loaded_bytes(const lsph_file *f) { return f->loaded_bytes; }

static hsize_t image_size(lsph_file *f);

void lsph_file_close(lsph_file *f) {
  if (!f) return;
  if (f->fid >= 0) H5Fclose(f->fid);
  free(f->name);
  free(f);
}

/* ---- attributes ------------------------------------------------------- */

static int delete_attr_if_any(hid_t obj, const char *name) {
  htri_t ex = H5Aexists(obj, name);
  if (ex > 0) return H5Adelete(obj, name) < 0 ? -1 : 0;
  return ex < 0 ? -1 : 0;
}

static int set_attr(lsph_file *f, const char *path, const char *name, hid_t ftype,
                    hid_t mtype, size_t n, const void *v, lsph_error *e) {
  hid_t obj = H5Oopen(f->fid, path, H5P_DEFAULT);
  if (obj < 0) return lsph_fail(e, LSPH_EDATA, "%s: no object %s", f->name, path);
  int st = LSPH_OK;
  hid_t space = n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, (hsize_t[]){n}, NULL);
  hid_t a = -1;
  if (delete_attr_if_any(obj, name) < 0 ||
      (a = H5Acreate2(obj, name, ftype, space, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
      H5Awrite(a, mtype, v) < 0)
    st = lsph_fail(e, LSPH_EIO, "%s: cannot write attribute %s of %s", f->name, name, path);
  if (a >= 0) H5Aclose(a);
  H5Sclose(space);
  H5Oclose(obj);
  return st;
}

int lsph_file_set_attr_f64(lsph_file *f, const char *path, const char *name,
                           size_t n, const double *v, lsph_error *e) {
  return set_attr(f, path, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n == 1 ? 0 : n, v, e);
}

int lsph_file_set_attr_i64(lsph_file *f, const char *path, const char *name,
                           int64_t v, lsph_error *e) {
  return set_attr(f, path, name, H5T_STD_I64LE, H5T_NATIVE_INT64, 0, &v, e);
}

int lsph_file_set_attr_str(lsph_file *f, const char *path, const char *name,
                           const char *v, lsph_error *e) {
  hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, strlen(v) + 1);
  H5Tset_strpad(t, H5T_STR_NULLTERM);
  int st = set_attr(f, path, name, t, t, 0, v, e);
  H5Tclose(t);
  return st;
}

static hid_t open_attr(lsph_file *f, const char *path, const char *name, hid_t *obj,
                       lsph_error *e) {
  *obj = H5Oopen(f->fid, path, H5P_DEFAULT);
  if (*obj < 0) {
    lsph_fail(e, LSPH_EDATA, "%s: no object %s", f->name, path);
    return -1;
  }
  if (H5Aexists(*obj, name) <= 0) {
    lsph_fail(e, LSPH_EDATA, "%s: %s has no attribute '%s'", f->name, path, name);
    H5Oclose(*obj);
    return -1;
  }
  hid_t a = H5Aopen(*obj, name, H5P_DEFAULT);
  if (a < 0) {
    lsph_fail(e, LSPH_EDATA, "%s: cannot open attribute %s of %s", f->name, name, path);
    H5Oclose(*obj);
  }
  return a;
}

static int get_attr_num(lsph_file *f, const char *path, const char *name, hid_t mtype,
                        size_t n, void *v, lsph_error *e) {
  hid_t obj, a = open_attr(f, path, name, &obj, e);
  if (a < 0) return e ? e->code : LSPH_EDATA;
  int st = LSPH_OK;
  hid_t space = H5Aget_space(a);
  size_t count = 0;
  hid_t t = H5Aget_type(a);
  H5T_class_t cls = H5Tget_class(t);
  char what[160];
  snprintf(what, sizeof what, "the value count of attribute %s of %s", name, path);
  if ((st = lsph_size_from_i64(H5Sget_simple_extent_npoints(space), n, f->name, what,
                               &count, e))) {
  } else if (count != n || (cls != H5T_FLOAT && cls != H5T_INTEGER))
    st = lsph_fail(e, LSPH_EDATA, "%s: attribute %s of %s is not %zu number(s)", f->name,
                   name, path, n);
  else if (H5Aread(a, mtype, v) < 0)
    st = lsph_fail(e, LSPH_EDATA, "%s: cannot read attribute %s of %s", f->name, name, path);
  H5Tclose(t);
  H5Sclose(space);
  H5Aclose(a);
  H5Oclose(obj);
  return st;
}

int lsph_file_get_attr_f64(lsph_file *f, const char *path, const char *name,
                           size_t n, double *v, lsph_error *e) {
  return get_attr_num(f, path, name, H5T_NATIVE_DOUBLE, n, v, e);
}

int lsph_file_get_attr_i64(lsph_file *f, const char *path, const char *name,
                           int64_t *v, lsph_error *e) {
  return get_attr_num(f, path, name, H5T_NATIVE_INT64, 1, v, e);
}

char *lsph_file_get_attr_str(lsph_file *f, const char *path, const char *name,
                             lsph_error *e) {
  hid_t obj, a = open_attr(f, path, name, &obj, e);
  if (a < 0) return NULL;
  char *out = NULL;
  hid_t t = H5Aget_type(a), space = H5Aget_space(a);
  char what[160];
  snprintf(what, sizeof what, "the string count of attribute %s of %s", name, path);
  size_t count = 0, sz = 0;
  /* H5Aread fills every element: a string attribute must hold exactly one */
  if (H5Tget_class(t) != H5T_STRING) {
    lsph_fail(e, LSPH_EDATA, "%s: attribute %s of %s is not a string", f->name, name, path);
  } else if (lsph_size_from_i64(H5Sget_simple_extent_npoints(space), 1, f->name, what,
                                &count, e)) {
  } else if (count != 1) {
    lsph_fail(e, LSPH_EDATA, "%s: attribute %s of %s holds no string", f->name, name, path);
  } else if (H5Tis_variable_str(t) > 0) {
    char *vs = NULL;
    hid_t mt = H5Tcopy(H5T_C_S1);
    H5Tset_size(mt, H5T_VARIABLE);
    if (H5Aread(a, mt, &vs) >= 0 && vs) {
      out = dup_str(vs);
      H5free_memory(vs);
    }
    H5Tclose(mt);
  } else if (!lsph_size_from_u64(H5Tget_size(t), image_size(f), f->name,
                                  "the length of a string attribute", &sz, e)) {
    out = calloc(sz + 1, 1);
    hid_t mt = H5Tcopy(H5T_C_S1);
    H5Tset_size(mt, sz);
    if (out && H5Aread(a, mt, out) < 0) {
      free(out);
      out = NULL;
    }
    H5Tclose(mt);
  }
  if (!out && e && !e->code)
    lsph_fail(e, LSPH_EDATA, "%s: cannot read attribute %s of %s", f->name, name, path);
  H5Sclose(space);
  H5Tclose(t);
  H5Aclose(a);
  H5Oclose(obj);
  return out;
}

/* ---- objects ---------------------------------------------------------- */

int lsph_file_has(lsph_file *f, const char *path) {
  if (!strcmp(path, "/")) return 1;
  /* check every link along the path, as H5Lexists requires */
  char buf[512];
  snprintf(buf, sizeof buf, "%s", path);
  for (char *s = buf + 1;; s++) {
    if (*s == '/' || *s == '\0') {
      char c = *s;
      *s = '\0';
      if (H5Lexists(f->fid, buf, H5P_DEFAULT) <= 0) return 0;
      if (c == '\0') break;
      *s = c;
    }
  }
  return H5Oexists_by_name(f->fid, path, H5P_DEFAULT) > 0;
}

int lsph_file_has_attr(lsph_file *f, const char *path, const char *name) {
  if (!lsph_file_has(f, path)) return 0;
  return H5Aexists_by_name(f->fid, path, name, H5P_DEFAULT) > 0;
}

int lsph_file_require(lsph_file *f, const char *path, const char *what, lsph_error *e) {
  if (lsph_file_has(f, path)) return LSPH_OK;
  return lsph_fail(e, LSPH_EDATA, "%s: not %s (it has no %s)", f->name, what, path);
}

int lsph_file_remove(lsph_file *f, const char *path, lsph_error *e) {
  if (!lsph_file_has(f, path)) return LSPH_OK;
  if (H5Ldelete(f->fid, path, H5P_DEFAULT) < 0)
    return lsph_fail(e, LSPH_EIO, "%s: cannot remove %s", f->name, path);
  return LSPH_OK;
}

int lsph_file_make_group(lsph_file *f, const char *path, lsph_error *e) {
  char buf[512];
  if (snprintf(buf, sizeof buf, "%s", path) >= (int)sizeof buf)
    return lsph_fail(e, LSPH_EUSAGE, "%s: path too long: %s", f->name, path);
  hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, 0);
  int st = LSPH_OK;
  for (char *s = buf + 1; st == LSPH_OK; s++) {
    if (*s == '/' || *s == '\0') {
      char c = *s;
      *s = '\0';
      if (buf[0] && !lsph_file_has(f, buf)) {
        hid_t g = H5Gcreate2(f->fid, buf, H5P_DEFAULT, gcpl, H5P_DEFAULT);
        if (g < 0)
          st = lsph_fail(e, LSPH_EIO, "%s: cannot create group %s", f->name, buf);
        else
          H5Gclose(g);
      }
      if (c == '\0') break;
      *s = c;
    }
  }
  H5Pclose(gcpl);
  return st;
}

static int make_parent(lsph_file *f, const char *path, lsph_error *e) {
  char buf[512];
  snprintf(buf, sizeof buf, "%s", path);
  char *slash = strrchr(buf, '/');
  if (!slash || slash == buf) return LSPH_OK;
  *slash = '\0';
  return lsph_file_make_group(f, buf, e);
}

static hid_t file_type(enum lsph_type t) {
  switch (t) {
    case LSPH_F64: return H5T_IEEE_F64LE;
    case LSPH_F32: return H5T_IEEE_F32LE;
    case LSPH_I32: return H5T_STD_I32LE;
    case LSPH_I64: return H5T_STD_I64LE;
    case LSPH_U8: return H5T_STD_U8LE;
  }
  return H5T_IEEE_F64LE;
}

static hid_t mem_type(enum lsph_type t) {
  switch (t) {
    case LSPH_F64: return H5T_NATIVE_DOUBLE;
    case LSPH_F32: return H5T_NATIVE_FLOAT;
    case LSPH_I32: return H5T_NATIVE_INT32;
    case LSPH_I64: return H5T_NATIVE_INT64;
    case LSPH_U8: return H5T_NATIVE_UINT8;
  }
  return H5T_NATIVE_DOUBLE;
}

static size_t type_size(enum lsph_type t) {
  switch (t) {
    case LSPH_F64: case LSPH_I64: return 8;
    case LSPH_F32: case LSPH_I32: return 4;
    case LSPH_U8: return 1;
  }
  return 8;
}

/* Bytes of the whole file image: no object in it can hold more. */
static hsize_t image_size(lsph_file *f) {
  hsize_t sz = 0;
  if (H5Fget_filesize(f->fid, &sz) < 0) sz = 0;
  /* a loaded file's size as HDF5 gives it comes from its superblock (the
   * end of the allocated space), which a corrupt file can make huge */
  if (f->loaded_bytes && (sz == 0 || sz > f->loaded_bytes)) sz = f->loaded_bytes;
  return sz;
}

/* The element count of a dataset of rank r with dims hd, refused (with a
 * message) when it overflows or when the file cannot hold that many values:
 * a corrupt or hostile header must not make a reader allocate without bound. */
static int dataset_count(lsph_file *f, hid_t d, const char *path, int r,
                         const hsize_t *hd, size_t *count, lsph_error *e) {
  hid_t ft = H5Dget_type(d);
  size_t esz = ft >= 0 ? H5Tget_size(ft) : 0;
  H5T_class_t cls = ft >= 0 ? H5Tget_class(ft) : H5T_NO_CLASS;
  if (ft >= 0) H5Tclose(ft);
  if (esz == 0) return lsph_fail(e, LSPH_EDATA, "%s: dataset %s has no valid type", f->name, path);
  /* every array of a pipeline file is of integers or floats of at most 8
   * bytes: another type (a corrupt one can declare gigabytes per value)
   * would make HDF5 allocate a conversion buffer of that size */
  if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || esz > 8)
    return lsph_fail(e, LSPH_EDATA, "%s: dataset %s is not of numbers (type class %d, %zu bytes)",
                     f->name, path, (int)cls, esz);
  size_t c = 1;
  for (int i = 0; i < r; i++) { /* the product stays within SIZE_MAX / 8 bytes */
    char what[600];
    snprintf(what, sizeof what, "dimension %d of dataset %s", i + 1, path);
    size_t n;
    int st = lsph_size_from_u64(hd[i], SIZE_MAX / 8 / esz / (c ? c : 1), f->name, what, &n, e);
    if (st) return st;
    c *= n;
  }
  /* every row of a pipeline table holds at least one value of a byte or
   * more, so no dimension can exceed the file's bytes, even where another
   * is 0 (a corrupt file declared 1.2e8 rows of 0 columns, and the reader
   * sized its particle arrays by the rows) */
  for (int i = 0; i < r; i++)
    if (hd[i] > image_size(f))
      return lsph_fail(e, LSPH_EDATA,
                       "%s: dataset %s declares %llu rows or columns, more than the file "
                       "holds bytes (truncated or corrupt)",
                       f->name, path, (unsigned long long)hd[i]);
  if (c) {
    hsize_t stored = H5Dget_storage_size(d), need = c * esz, have = image_size(f);
    if (stored < need || need > have)
      return lsph_fail(e, LSPH_EDATA,
                       "%s: dataset %s declares %llu values but the file holds only part "
                       "of them (truncated or corrupt)",
                       f->name, path, (unsigned long long)c);
  }
  *count = c;
  return LSPH_OK;
}

/* Create (replacing any old one) a dataset of file type ftype. */
static hid_t create_dataset(lsph_file *f, const char *path, hid_t ftype, int rank,
                            const size_t *dims, lsph_error *e) {
  if (make_parent(f, path, e) || lsph_file_remove(f, path, e)) return -1;
  hsize_t hd[2] = {0, 0};
  for (int i = 0; i < rank; i++) hd[i] = dims[i];
  hid_t space = H5Screate_simple(rank, hd, NULL);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl, 0);
  hid_t d = H5Dcreate2(f->fid, path, ftype, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  H5Pclose(dcpl);
  H5Sclose(space);
  if (d < 0) lsph_fail(e, LSPH_EIO, "%s: cannot create dataset %s", f->name, path);
  return d;
}

static int describe(lsph_file *f, const char *path, const char *units,
                    const char *description, lsph_error *e) {
  if (lsph_file_set_attr_str(f, path, "units", units ? units : "1", e)) return e->code;
  return lsph_file_set_attr_str(f, path, "description", description ? description : "", e);
}

int lsph_file_write_array(lsph_file *f, const char *path, enum lsph_type t, int rank,
                          const size_t *dims, const void *data, const char *units,
                          const char *description, lsph_error *e) {
  if (rank < 1 || rank > 2)
    return lsph_fail(e, LSPH_EUSAGE, "%s: dataset %s: rank %d unsupported", f->name, path, rank);
  hid_t d = create_dataset(f, path, file_type(t), rank, dims, e);
  if (d < 0) return e ? e->code : LSPH_EIO;
  size_t count = dims[0] * (rank == 2 ? dims[1] : 1);
  int st = LSPH_OK;
  if (count && H5Dwrite(d, mem_type(t), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    st = lsph_fail(e, LSPH_EIO, "%s: cannot write dataset %s", f->name, path);
  H5Dclose(d);
  if (st == LSPH_OK) st = describe(f, path, units, description, e);
  return st;
}

int lsph_file_read_array(lsph_file *f, const char *path, enum lsph_type t, int rank,
                         size_t *dims, void **data, lsph_error *e) {
  *data = NULL;
  if (!lsph_file_has(f, path))
    return lsph_fail(e, LSPH_EDATA, "%s: has no dataset %s", f->name, path);
  hid_t d = H5Dopen2(f->fid, path, H5P_DEFAULT);
  if (d < 0) return lsph_fail(e, LSPH_EDATA, "%s: %s is not a dataset", f->name, path);
  int st = LSPH_OK;
  hid_t space = H5Dget_space(d);
  int r = H5Sget_simple_extent_ndims(space);
  hsize_t hd[2] = {0, 0};
  if (r != rank) {
    st = lsph_fail(e, LSPH_EDATA, "%s: dataset %s has rank %d, expected %d", f->name, path,
                   r, rank);
  } else {
    H5Sget_simple_extent_dims(space, hd, NULL);
    size_t count = 0;
    st = dataset_count(f, d, path, rank, hd, &count, e);
    for (int i = 0; !st && i < rank; i++) dims[i] = (size_t)hd[i]; /* each checked */
    if (!st) *data = malloc((count ? count : 1) * type_size(t));
    if (st) {
    } else if (!*data)
      st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory reading %s", f->name, path);
    else if (count && H5Dread(d, mem_type(t), H5S_ALL, H5S_ALL, H5P_DEFAULT, *data) < 0)
      st = lsph_fail(e, LSPH_EDATA, "%s: cannot read dataset %s", f->name, path);
  }
  if (st) {
    free(*data);
    *data = NULL;
  }
  H5Sclose(space);
  H5Dclose(d);
  return st;
}

/* ---- file life -------------------------------------------------------- */

static int write_meta(lsph_file *f, const lsph_meta *m, lsph_error *e) {
  int st;
  if ((st = lsph_file_set_attr_str(f, "/", "format", LSPH_FORMAT_NAME, e)) ||
      (st = lsph_file_set_attr_i64(f, "/", "format_version", LSPH_FORMAT_VERSION, e)) ||
      (st = lsph_file_set_attr_i64(f, "/", "dim", m->dim, e)) ||
      (st = lsph_file_set_attr_str(f, "/", "crs_wkt", m->crs_wkt ? m->crs_wkt : "", e)) ||
      (st = lsph_file_set_attr_f64(f, "/", "origin", 3, m->origin, e)) ||
      (st = lsph_file_set_attr_f64(f, "/", "spacing", 1, &m->spacing, e)) ||
      (st = lsph_file_set_attr_str(f, "/", "units", "SI (m, s, kg, Pa); angles in degrees", e)) ||
      (st = lsph_file_set_attr_str(f, "/", "history", "", e)))
    return st;
  return LSPH_OK;
}

int lsph_file_new(const lsph_meta *meta, lsph_file **out, lsph_error *e) {
  quiet_hdf5();
  *out = NULL;
  if (meta->dim != 2 && meta->dim != 3)
    return lsph_fail(e, LSPH_EUSAGE, "new file: dim must be 2 or 3, not %d", meta->dim);
  if (!(meta->spacing > 0))
    return lsph_fail(e, LSPH_EUSAGE, "new file: spacing must be positive");
  char name[64];
  memory_name(name, sizeof name);
  hid_t fapl = core_fapl();
  hid_t fid = H5Fcreate(name, H5F_ACC_EXCL, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (fid < 0) return lsph_fail(e, LSPH_EIO, "cannot create an in-memory HDF5 file");
  lsph_file *f = calloc(1, sizeof *f);
  if (!f || !(f->name = dup_str("output"))) {
    H5Fclose(fid);
    free(f);
    return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  }
  f->fid = fid;
  int st = write_meta(f, meta, e);
  if (st) {
    lsph_file_close(f);
    return st;
  }
  *out = f;
  return LSPH_OK;
}

static int slurp(const char *path, const char *name, unsigned char **buf, size_t *len,
                 lsph_error *e) {
  FILE *in = strcmp(path, "-") ? fopen(path, "rb") : stdin;
  if (!in) return lsph_fail(e, LSPH_EIO, "%s: cannot open: %s", name, strerror(errno));
  size_t cap = 1 << 20, n = 0;
  unsigned char *b = malloc(cap);
  int st = b ? LSPH_OK : lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", name);
  while (st == LSPH_OK) {
    if (n == cap) {
      unsigned char *nb = realloc(b, cap *= 2);
      if (!nb) {
        st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory (%zu bytes read)", name, n);
        break;
      }
      b = nb;
    }
    size_t got = fread(b + n, 1, cap - n, in);
    n += got;
    if (got == 0) {
      if (ferror(in)) st = lsph_fail(e, LSPH_EIO, "%s: read failed: %s", name, strerror(errno));
      break;
    }
  }
  if (in != stdin) fclose(in);
  if (st) {
    free(b);
    return st;
  }
  *buf = b;
  *len = n;
  return LSPH_OK;
}

static int check_format(lsph_file *f, lsph_error *e) {
  hid_t root = f->fid;
  if (H5Aexists(root, "format") <= 0)
    return lsph_fail(e, LSPH_EDATA, "%s: not an lsph pipeline file (no 'format' attribute)",
                     f->name);
  char *fmt = lsph_file_get_attr_str(f, "/", "format", e);
  if (!fmt) return e ? e->code : LSPH_EDATA;
  int bad = strcmp(fmt, LSPH_FORMAT_NAME) != 0;
  if (bad) {
    lsph_fail(e, LSPH_EDATA, "%s: not an lsph pipeline file (format '%.64s')", f->name, fmt);
    free(fmt);
    return LSPH_EDATA;
  }
  free(fmt);
  int64_t v = 0;
  if (lsph_file_get_attr_i64(f, "/", "format_version", &v, e)) return LSPH_EDATA;
  if (v != LSPH_FORMAT_VERSION)
    return lsph_fail(e, LSPH_EDATA,
                     "%s: lsph format version %lld; this lsph %s reads version %d", f->name,
                     (long long)v, lsph_version(), LSPH_FORMAT_VERSION);
  return LSPH_OK;
}

/* Refuse an image whose version 0 or 1 superblock names a driver info block.
 * lsph and every single-file HDF5 writer leave it undefined; opened for
 * writing, HDF5 rewrites that block at close, and at a corrupt address the
 * write fails, H5Fclose leaves the file open and HDF5's exit handler then
 * crashes on it. (Superblocks 2 and 3 have no such block.) */
static int check_superblock(const unsigned char *buf, size_t len, const char *name,
                            lsph_error *e) {
  if (len < 16 || buf[8] > 1) return LSPH_OK; /* HDF5 judges the rest */
  size_t o = buf[13], at = (buf[8] == 0 ? 24 : 28) + 3 * o; /* base, ext, EOF, driver */
  if (o != 2 && o != 4 && o != 8) return LSPH_OK;
  if (at + o > len) return lsph_fail(e, LSPH_EDATA, "%s: truncated or corrupt HDF5 file", name);
  for (size_t i = 0; i < o; i++)
    if (buf[at + i] != 0xff)
      return lsph_fail(e, LSPH_EDATA, "%s: corrupt HDF5 superblock (a driver info block: "
                       "not a single-file HDF5 image)", name);
  return LSPH_OK;
}

int lsph_file_load(const char *path, lsph_file **out, lsph_error *e) {
  quiet_hdf5();
  *out = NULL;
  const char *name = strcmp(path, "-") ? path : "stdin";
  unsigned char *buf = NULL;
  size_t len = 0;
  int st = slurp(path, name, &buf, &len, e);
  if (st) return st;
  if (len == 0) {
    free(buf);
    return lsph_fail(e, LSPH_EDATA, "%s: empty input (no pipeline file)", name);
  }
  if (len < 8 || memcmp(buf, hdf5_signature, 8) != 0) {
    free(buf);
    return lsph_fail(e, LSPH_EDATA, "%s: not an HDF5 file", name);
  }
  if ((st = check_superblock(buf, len, name, e))) {
    free(buf);
    return st;
  }
  char mname[64];
  memory_name(mname, sizeof mname);
  hid_t fapl = core_fapl();
  H5Pset_file_image(fapl, buf, len);
  free(buf);
  hid_t fid = H5Fopen(mname, H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  if (fid < 0) return lsph_fail(e, LSPH_EDATA, "%s: truncated or corrupt HDF5 file", name);
  lsph_file *f = calloc(1, sizeof *f);
  if (!f || !(f->name = dup_str(name))) {
    H5Fclose(fid);
    free(f);
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", name);
  }
  f->fid = fid;
  f->loaded_bytes = len;
  if ((st = check_format(f, e))) {
    lsph_file_close(f);
    return st;
  }
  *out = f;
  return LSPH_OK;
}

int lsph_file_image(lsph_file *f, void **buf, size_t *len, lsph_error *e) {
  *buf = NULL;
  *len = 0;
  if (H5Fflush(f->fid, H5F_SCOPE_GLOBAL) < 0)
    return lsph_fail(e, LSPH_EIO, "%s: cannot flush the in-memory file", f->name);
  ssize_t n = H5Fget_file_image(f->fid, NULL, 0);
  if (n <= 0) return lsph_fail(e, LSPH_EIO, "%s: cannot serialise the file", f->name);
  void *b = malloc((size_t)n);
  if (!b) return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory (%zd bytes)", f->name, n);
  if (H5Fget_file_image(f->fid, b, (size_t)n) != n) {
    free(b);
    return lsph_fail(e, LSPH_EIO, "%s: cannot serialise the file", f->name);
  }
  *buf = b;
  *len = (size_t)n;
  return LSPH_OK;
}

static int write_all(int fd, const void *buf, size_t len) {
  const char *p = buf;
  while (len) {
    ssize_t w = write(fd, p, len);
    if (w < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    p += w;
    len -= (size_t)w;
  }
  return 0;
}

int lsph_file_save(lsph_file *f, const char *path, lsph_error *e) {
  void *buf;
  size_t len;
  int st = lsph_file_image(f, &buf, &len, e);
  if (st) return st;
  if (!strcmp(path, "-")) {
    fflush(stdout);
    if (write_all(STDOUT_FILENO, buf, len))
      st = lsph_fail(e, LSPH_EIO, "stdout: write failed: %s", strerror(errno));
    free(buf);
    return st;
  }
  /* temporary beside the target, then rename: never a partial file */
  char *copy = dup_str(path);
  char tmp[4096];
  snprintf(tmp, sizeof tmp, "%s/.%s.XXXXXX", dirname(copy), basename((char *)path));
  free(copy);
  int fd = mkstemp(tmp);
  if (fd < 0) {
    free(buf);
    return lsph_fail(e, LSPH_EIO, "%s: cannot write: %s", path, strerror(errno));
  }
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  if (write_all(fd, buf, len) || close(fd)) {
    st = lsph_fail(e, LSPH_EIO, "%s: write failed: %s", path, strerror(errno));
    unlink(tmp);
  } else if (rename(tmp, path)) {
    st = lsph_fail(e, LSPH_EIO, "%s: cannot write: %s", path, strerror(errno));
    unlink(tmp);
  }
  free(buf);
  return st;
}

/* ---- root metadata and history ---------------------------------------- */

int lsph_file_get_meta(lsph_file *f, lsph_meta *m, lsph_error *e) {
  memset(m, 0, sizeof *m);
  int64_t dim = 0;
  int st;
  if ((st = lsph_file_get_attr_i64(f, "/", "dim", &dim, e))) return st;
  if (dim != 2 && dim != 3)
    return lsph_fail(e, LSPH_EDATA, "%s: dim is %lld, not 2 or 3", f->name, (long long)dim);
  m->dim = (int)dim;
  if ((st = lsph_file_get_attr_f64(f, "/", "origin", 3, m->origin, e)) ||
      (st = lsph_file_get_attr_f64(f, "/", "spacing", 1, &m->spacing, e)))
    return st;
  if (!(m->spacing > 0) || !isfinite(m->spacing))
    return lsph_fail(e, LSPH_EDATA, "%s: spacing %g is not positive", f->name, m->spacing);
  if (!isfinite(m->origin[0]) || !isfinite(m->origin[1]) || !isfinite(m->origin[2]))
    return lsph_fail(e, LSPH_EDATA, "%s: origin (%g, %g, %g) is not finite", f->name,
                     m->origin[0], m->origin[1], m->origin[2]);
  m->crs_wkt = lsph_file_get_attr_str(f, "/", "crs_wkt", e);
  return m->crs_wkt ? LSPH_OK : LSPH_EDATA;
}

char *lsph_file_history(lsph_file *f) {
  char *h = lsph_file_get_attr_str(f, "/", "history", NULL);
  return h ? h : dup_str("");
}

int lsph_file_append_history(lsph_file *f, const char *program, int argc,
                             char *const argv[], lsph_error *e) {
  char *old = lsph_file_history(f);
  size_t len = strlen(old) + strlen(program) + strlen(lsph_version()) + 8;
  for (int i = 1; i < argc; i++) len += 4 * strlen(argv[i]) + 3;
  char *h = malloc(len);
  if (!h) {
    free(old);
    return lsph_fail(e, LSPH_ENOMEM, "out of memory");
  }
  char *p = h + sprintf(h, "%s%s%s %s", old, old[0] ? "\n" : "", program, lsph_version());
  for (int i = 1; i < argc; i++) { /* argv[0] is the program's path */
    const char *a = argv[i];
    int plain = a[0] && strcspn(a, " \t\n'\"\\$`*?;&|<>()") == strlen(a);
    if (plain) {
      p += sprintf(p, " %s", a);
    } else { /* shell single quotes */
      *p++ = ' ';
      *p++ = '\'';
      for (; *a; a++) {
        if (*a == '\'') p += sprintf(p, "'\\''");
        else *p++ = (*a == '\n') ? ' ' : *a;
      }
      *p++ = '\'';
      *p = '\0';
    }
  }
  free(old);
  int st = lsph_file_set_attr_str(f, "/", "history", h, e);
  free(h);
  return st;
}

/* ---- particle sets ---------------------------------------------------- */

static double *interleave3(size_t n, const double *a, const double *b, const double *c) {
  double *v = malloc((n ? n : 1) * 3 * sizeof *v);
  if (!v) return NULL;
  for (size_t i = 0; i < n; i++) {
    v[3 * i] = a[i];
    v[3 * i + 1] = b[i];
    v[3 * i + 2] = c[i];
  }
  return v;
}

static int write_vec3(lsph_file *f, const char *path, size_t n, const double *a,
                      const double *b, const double *c, const char *units,
                      const char *desc, lsph_error *e) {
  double *v = interleave3(n, a, b, c);
  if (!v) return lsph_fail(e, LSPH_ENOMEM, "out of memory writing %s", path);
  size_t dims[2] = {n, 3};
  int st = lsph_file_write_array(f, path, LSPH_F64, 2, dims, v, units, desc, e);
  free(v);
  return st;
}

/* Read an (n,3) dataset into three arrays of an already allocated set. */
static int read_vec3(lsph_file *f, const char *path, size_t n, double *a, double *b,
                     double *c, lsph_error *e) {
  size_t dims[2];
  double *v;
  int st = lsph_file_read_array(f, path, LSPH_F64, 2, dims, (void **)&v, e);
  if (st) return st;
  if (dims[0] != n || dims[1] != 3) {
    free(v);
    return lsph_fail(e, LSPH_EDATA, "%s: %s has shape (%zu,%zu), expected (%zu,3)", f->name,
                     path, dims[0], dims[1], n);
  }
  for (size_t i = 0; i < n; i++) {
    a[i] = v[3 * i];
    b[i] = v[3 * i + 1];
    c[i] = v[3 * i + 2];
  }
  free(v);
  return LSPH_OK;
}

/* Read a rank-1 dataset of exactly n values into dst (element size of t). */
static int read_column(lsph_file *f, const char *path, enum lsph_type t, size_t n,
                       void *dst, lsph_error *e) {
  size_t dims[1];
  void *v;
  int st = lsph_file_read_array(f, path, t, 1, dims, &v, e);
  if (st) return st;
  if (dims[0] != n) {
    free(v);
    return lsph_fail(e, LSPH_EDATA, "%s: %s has %zu rows, expected %zu", f->name, path,
                     dims[0], n);
  }
  memcpy(dst, v, n * type_size(t));
  free(v);
  return LSPH_OK;
}

static int count_rows(lsph_file *f, const char *path, size_t *n, lsph_error *e) {
  if (!lsph_file_has(f, path))
    return lsph_fail(e, LSPH_EDATA, "%s: has no dataset %s", f->name, path);
  hid_t d = H5Dopen2(f->fid, path, H5P_DEFAULT);
  if (d < 0) return lsph_fail(e, LSPH_EDATA, "%s: %s is not a dataset", f->name, path);
  hid_t s = H5Dget_space(d);
  hsize_t hd[2] = {0, 0};
  int r = H5Sget_simple_extent_ndims(s);
  if (r >= 1 && r <= 2) r = H5Sget_simple_extent_dims(s, hd, NULL);
  H5Sclose(s);
  size_t count = 0;
  int st = LSPH_OK;
  if (r < 1 || r > 2)
    st = lsph_fail(e, LSPH_EDATA, "%s: %s is not a table of rows (rank %d)", f->name, path, r);
  else
    st = dataset_count(f, d, path, r, hd, &count, e);
  H5Dclose(d);
  if (st) return st;
  *n = (size_t)hd[0];
  return LSPH_OK;
}

#define JOIN(buf, group, name) snprintf(buf, sizeof buf, "%s/%s", group, name)

int lsph_file_write_boundary(lsph_file *f, const lsph_boundary *b, lsph_error *e) {
  size_t n = b->n, d1[1] = {n};
  int st;
  if ((st = write_vec3(f, "/boundary/position", n, b->x, b->y, b->z, "m",
                       "boundary particle position relative to the origin", e)) ||
      (st = write_vec3(f, "/boundary/normal", n, b->nx, b->ny, b->nz, "1",
                       "outward unit normal, pointing to the flow side", e)) ||
      (st = lsph_file_write_array(f, "/boundary/volume", LSPH_F64, 1, d1, b->volume,
                                  "m^3 (m^2 in 2D)", "particle volume", e)) ||
      (st = lsph_file_write_array(f, "/boundary/kind", LSPH_U8, 1, d1, b->kind, "1",
                                  "0 terrain, 1 obstacle, 2 wall", e)) ||
      (st = lsph_file_write_array(f, "/boundary/friction", LSPH_U8, 1, d1, b->friction, "1",
                                  "1 friction boundary (eqs 22-24), 0 free slip", e)) ||
      (st = lsph_file_write_array(f, "/boundary/layer", LSPH_U8, 1, d1, b->layer, "1",
                                  "layer k lies (k + 1/2) dp below the wall surface", e)))
    return st;
  return LSPH_OK;
}

int lsph_file_read_boundary(lsph_file *f, lsph_boundary *b, lsph_error *e) {
  size_t n;
  int st = lsph_file_require(f, "/boundary", "a boundary file", e);
  if (st || (st = count_rows(f, "/boundary/position", &n, e))) return st;
  if (lsph_boundary_alloc(b, n))
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory for %zu boundary particles", f->name, n);
  if ((st = read_vec3(f, "/boundary/position", n, b->x, b->y, b->z, e)) ||
      (st = read_vec3(f, "/boundary/normal", n, b->nx, b->ny, b->nz, e)) ||
      (st = read_column(f, "/boundary/volume", LSPH_F64, n, b->volume, e)) ||
      (st = read_column(f, "/boundary/kind", LSPH_U8, n, b->kind, e)) ||
      (st = read_column(f, "/boundary/friction", LSPH_U8, n, b->friction, e)) ||
      (st = read_column(f, "/boundary/layer", LSPH_U8, n, b->layer, e)))
    lsph_boundary_free(b);
  for (size_t i = 0; !st && i < n; i++) {
    const char *what = NULL;
    if (!(isfinite(b->x[i]) && isfinite(b->y[i]) && isfinite(b->z[i])))
      what = "a non-finite position";
    else if (!(isfinite(b->nx[i]) && isfinite(b->ny[i]) && isfinite(b->nz[i])))
      what = "a non-finite normal";
    else if (!(isfinite(b->volume[i]) && b->volume[i] >= 0))
      what = "a negative or non-finite volume";
    else if (b->kind[i] > LSPH_BND_WALL || b->friction[i] > 1)
      what = "an unknown kind or friction flag";
    if (what) {
      st = lsph_fail(e, LSPH_EDATA, "%s: /boundary particle %zu has %s", f->name, i, what);
      lsph_boundary_free(b);
    }
  }
  return st;
}

int lsph_file_write_fluid(lsph_file *f, const char *group, const lsph_fluid *fl,
                          lsph_error *e) {
  char p[512];
  size_t n = fl->n, d1[1] = {n};
  int st;
  if ((st = lsph_file_make_group(f, group, e))) return st;
  JOIN(p, group, "position");
  if ((st = write_vec3(f, p, n, fl->x, fl->y, fl->z, "m",
                       "fluid particle position relative to the origin", e)))
    return st;
  JOIN(p, group, "velocity");
  if ((st = write_vec3(f, p, n, fl->vx, fl->vy, fl->vz, "m/s", "velocity", e))) return st;
  JOIN(p, group, "density");
  if ((st = lsph_file_write_array(f, p, LSPH_F64, 1, d1, fl->rho, "kg/m^3", "density", e)))
    return st;
  JOIN(p, group, "pressure");
  if ((st = lsph_file_write_array(f, p, LSPH_F64, 1, d1, fl->p, "Pa", "pressure", e)))
    return st;
  JOIN(p, group, "mass");
  if ((st = lsph_file_write_array(f, p, LSPH_F64, 1, d1, fl->m, "kg (kg/m in 2D)",
                                  "particle mass", e)))
    return st;
  JOIN(p, group, "material");
  return lsph_file_write_array(f, p, LSPH_I32, 1, d1, fl->material, "1",
                               "row of /materials", e);
}

int lsph_file_read_fluid(lsph_file *f, const char *group, lsph_fluid *fl, lsph_error *e) {
  char p[512];
  size_t n;
  int st = lsph_file_require(f, group, "a file with fluid particles", e);
  JOIN(p, group, "position");
  if (st || (st = count_rows(f, p, &n, e))) return st;
  if (lsph_fluid_alloc(fl, n))
    return lsph_fail(e, LSPH_ENOMEM, "%s: out of memory for %zu fluid particles", f->name, n);
  if (!(st = read_vec3(f, p, n, fl->x, fl->y, fl->z, e))) {
    JOIN(p, group, "velocity");
    st = read_vec3(f, p, n, fl->vx, fl->vy, fl->vz, e);
  }
  if (!st) {
    JOIN(p, group, "density");
    st = read_column(f, p, LSPH_F64, n, fl->rho, e);
  }
  if (!st) {
    JOIN(p, group, "pressure");
    st = read_column(f, p, LSPH_F64, n, fl->p, e);
  }
  if (!st) {
    JOIN(p, group, "mass");
    st = read_column(f, p, LSPH_F64, n, fl->m, e);
  }
  if (!st) {
    JOIN(p, group, "material");
    st = read_column(f, p, LSPH_I32, n, fl->material, e);
  }
  for (size_t i = 0; !st && i < n; i++) {
    const char *what = NULL;
    if (!(isfinite(fl->x[i]) && isfinite(fl->y[i]) && isfinite(fl->z[i])))
      what = "a non-finite position";
    else if (!(isfinite(fl->vx[i]) && isfinite(fl->vy[i]) && isfinite(fl->vz[i])))
      what = "a non-finite velocity";
    else if (!(isfinite(fl->rho[i]) && fl->rho[i] > 0 && isfinite(fl->m[i]) && fl->m[i] >= 0))
      what = "a density that is not positive or a negative mass";
    else if (!isfinite(fl->p[i]))
      what = "a non-finite pressure";
    else if (fl->material[i] < 0)
      what = "a negative material row";
    if (what)
      st = lsph_fail(e, LSPH_EDATA, "%s: %s particle %zu has %s", f->name, group, i, what);
  }
  if (st) lsph_fluid_free(fl);
  return st;
}

/* ---- materials -------------------------------------------------------- */

#define NAME_LEN 64

int lsph_file_write_materials(lsph_file *f, const lsph_materials *t, lsph_error *e) {
  size_t n = t->n, d1[1] = {n};
  double *col = malloc((n ? n : 1) * sizeof *col);
  char *names = calloc(n ? n : 1, NAME_LEN);
  int st = LSPH_OK;
  if (!col || !names) st = lsph_fail(e, LSPH_ENOMEM, "out of memory writing /materials");
  if (!st) {
    for (size_t i = 0; i < n; i++) snprintf(names + i * NAME_LEN, NAME_LEN, "%s", t->m[i].name);
    hid_t st64 = H5Tcopy(H5T_C_S1);
    H5Tset_size(st64, NAME_LEN);
    hid_t d = create_dataset(f, "/materials/name", st64, 1, d1, e);
    if (d < 0) st = e ? e->code : LSPH_EIO;
    else {
      if (n && H5Dwrite(d, st64, H5S_ALL, H5S_ALL, H5P_DEFAULT, names) < 0)
        st = lsph_fail(e, LSPH_EIO, "%s: cannot write /materials/name", f->name);
      H5Dclose(d);
      if (!st) st = describe(f, "/materials/name", "1", "material name", e);
    }
    H5Tclose(st64);
  }
  const lsph_material_value *v = lsph_material_values();
  for (size_t k = 0; !st && k < LSPH_MATERIAL_NVALUES; k++) { /* a column per value */
    char path[96];
    snprintf(path, sizeof path, "/materials/%s", v[k].key);
    for (size_t i = 0; i < n; i++) col[i] = lsph_material_get(&t->m[i], k);
    st = lsph_file_write_array(f, path, LSPH_F64, 1, d1, col, v[k].file_units,
                               v[k].description, e);
  }
  free(col);
  free(names);
  return st;
}

int lsph_file_read_materials(lsph_file *f, lsph_materials *t, lsph_error *e) {
  memset(t, 0, sizeof *t);
  size_t n;
  int st = lsph_file_require(f, "/materials", "a seeded file", e);
  const lsph_material_value *v = lsph_material_values();
  char path[96]; /* the row count: the first value's column (density, REQUIRED) */
  snprintf(path, sizeof path, "/materials/%s", v[0].key);
  if (st || (st = count_rows(f, path, &n, e))) return st;
  t->m = calloc(n ? n : 1, sizeof *t->m);
  double *col = malloc((n ? n : 1) * sizeof *col);
  char *names = calloc(n ? n : 1, NAME_LEN);
  if (!t->m || !col || !names) st = lsph_fail(e, LSPH_ENOMEM, "out of memory");
  t->n = n;
  if (!st) {
    hid_t d = lsph_file_has(f, "/materials/name")
                  ? H5Dopen2(f->fid, "/materials/name", H5P_DEFAULT) : -1;
    hid_t st64 = H5Tcopy(H5T_C_S1);
    H5Tset_size(st64, NAME_LEN);
    hsize_t rows = 0;
    if (d >= 0) { /* H5Dread fills the whole dataspace: it must hold n rows */
      hid_t sp = H5Dget_space(d), ty = H5Dget_type(d);
      /* (a corrupt type can declare gigabytes per string: HDF5 would
       * allocate its conversion buffer of that size) */
      if (H5Sget_simple_extent_ndims(sp) != 1 || H5Tget_class(ty) != H5T_STRING ||
          H5Tis_variable_str(ty) > 0 || H5Tget_size(ty) > 4096)
        rows = (hsize_t)-1;
      else
        H5Sget_simple_extent_dims(sp, &rows, NULL);
      H5Tclose(ty);
      H5Sclose(sp);
    }
    if (d < 0)
      st = lsph_fail(e, LSPH_EDATA, "%s: has no dataset /materials/name", f->name);
    else if (rows != (hsize_t)n)
      st = lsph_fail(e, LSPH_EDATA, "%s: /materials/name is not %zu fixed-length strings",
                     f->name, n);
    else if (n && H5Dread(d, st64, H5S_ALL, H5S_ALL, H5P_DEFAULT, names) < 0)
      st = lsph_fail(e, LSPH_EDATA, "%s: cannot read /materials/name", f->name);
    if (d >= 0) H5Dclose(d);
    H5Tclose(st64);
    for (size_t i = 0; !st && i < n; i++)
      snprintf(t->m[i].name, sizeof t->m[i].name, "%.63s", names + i * NAME_LEN);
  }
  for (size_t k = 0; !st && k < LSPH_MATERIAL_NVALUES; k++) {
    snprintf(path, sizeof path, "/materials/%s", v[k].key);
    if (v[k].need == LSPH_MV_OPTIONAL && !lsph_file_has(f, path)) { /* an older file */
      for (size_t i = 0; i < n; i++) *lsph_material_at(&t->m[i], k) = v[k].dflt;
      continue;
    }
    if (!(st = read_column(f, path, LSPH_F64, n, col, e)))
      for (size_t i = 0; i < n; i++) *lsph_material_at(&t->m[i], k) = col[i];
  }
  for (size_t i = 0; !st && i < n; i++) {
    char what[300];
    snprintf(what, sizeof what, "%s: /materials row %zu", f->name, i);
    st = lsph_material_validate(&t->m[i], what, e);
  }
  free(col);
  free(names);
  if (st) lsph_materials_free(t);
  return st;
}

/* ---- grids ------------------------------------------------------------ */

int lsph_file_write_grid(lsph_file *f, const char *path, const lsph_grid *g,
                         const char *units, const char *description, lsph_error *e) {
  size_t dims[2] = {(size_t)g->ny, (size_t)g->nx};
  int st = lsph_file_write_array(f, path, LSPH_F64, 2, dims, g->z, units, description, e);
  if (st || (st = lsph_file_set_attr_f64(f, path, "geotransform", 6, g->gt, e))) return st;
  return lsph_file_set_attr_str(f, path, "crs_wkt", g->crs_wkt ? g->crs_wkt : "", e);
}

int lsph_file_read_grid(lsph_file *f, const char *path, lsph_grid *g, lsph_error *e) {
  memset(g, 0, sizeof *g);
  size_t dims[2];
  double *z;
  int st = lsph_file_read_array(f, path, LSPH_F64, 2, dims, (void **)&z, e);
  if (st) return st;
  g->z = z;
  if (dims[0] < 1 || dims[1] < 1 || dims[0] > INT_MAX || dims[1] > INT_MAX) {
    free(z);
    g->z = NULL;
    return lsph_fail(e, LSPH_EDATA, "%s: grid %s has %zu x %zu cells", f->name, path,
                     dims[0], dims[1]);
  }
  g->nx = (int)dims[1];
  g->ny = (int)dims[0];
  if ((st = lsph_file_get_attr_f64(f, path, "geotransform", 6, g->gt, e)) ||
      !(g->crs_wkt = lsph_file_get_attr_str(f, path, "crs_wkt", e))) {
    lsph_grid_free(g);
    return st ? st : LSPH_EDATA;
  }
  int finite = 1;
  for (int i = 0; i < 6; i++) finite = finite && isfinite(g->gt[i]);
  if (!finite || g->gt[1] == 0 || g->gt[5] == 0) {
    lsph_grid_free(g);
    return lsph_fail(e, LSPH_EDATA, "%s: grid %s has a degenerate geotransform", f->name,
                     path);
  }
  return LSPH_OK;
}
