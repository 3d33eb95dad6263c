/* lsph-badfile: make a broken pipeline file from a good one, for the
 * bad-input corpus (tests/cli/bad_*.sh) and the fuzzers' seed corpora.
 *
 *   lsph-badfile IN OUT OP [ARGS...]
 *
 * OP is one of
 *   version N            root format_version := N
 *   format NAME          root format := NAME
 *   dim N                root dim := N
 *   attr-f64 PATH NAME V[,V...]   a float attribute := the values
 *   attr-str PATH NAME S a string attribute := S
 *   drop PATH            remove an object
 *   rows PATH N          the dataset again with N rows (rows cut or zero-padded)
 *   set PATH I V         element I (row-major) := V ("nan", "inf" allowed)
 *   huge PATH N          the dataset again with N rows and no data written
 *   string PATH          the dataset replaced by a string dataset
 *   group PATH           the dataset replaced by an empty group
 *   scalar PATH          the dataset replaced by a scalar
 *   transpose PATH       an (n, k) dataset replaced by a (k, n) one
 *
 * Every other object is kept as it is. Exit 0 when OUT was written. */
#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/pipefile.h"

static int die(const char *msg, const char *arg) {
  fprintf(stderr, "badfile: %s%s%s\n", msg, arg ? ": " : "", arg ? arg : "");
  return 1;
}

/* The lsph type that holds a dataset's file type without loss. */
static enum lsph_type type_of(hid_t fid, const char *path) {
  hid_t d = H5Dopen2(fid, path, H5P_DEFAULT);
  hid_t t = H5Dget_type(d);
  enum lsph_type r = LSPH_F64;
  if (H5Tget_class(t) == H5T_INTEGER) {
    size_t sz = H5Tget_size(t);
    r = sz == 1 ? LSPH_U8 : sz <= 4 ? LSPH_I32 : LSPH_I64;
  }
  H5Tclose(t);
  H5Dclose(d);
  return r;
}

static int dataset_shape(hid_t fid, const char *path, int *rank, hsize_t dims[2]) {
  hid_t d = H5Dopen2(fid, path, H5P_DEFAULT);
  if (d < 0) return -1;
  hid_t s = H5Dget_space(d);
  *rank = H5Sget_simple_extent_ndims(s);
  dims[0] = dims[1] = 1;
  if (*rank > 2 || *rank < 0) *rank = -1;
  else H5Sget_simple_extent_dims(s, dims, NULL);
  H5Sclose(s);
  H5Dclose(d);
  return *rank < 1 ? -1 : 0;
}

/* Read a whole dataset as doubles. */
static double *read_all(lsph_file *f, const char *path, int rank, size_t dims[2]) {
  void *v = NULL;
  lsph_error e;
  lsph_error_clear(&e);
  if (lsph_file_read_array(f, path, LSPH_F64, rank, dims, &v, &e)) {
    fprintf(stderr, "badfile: %s\n", e.msg);
    return NULL;
  }
  return v;
}

/* Write doubles back as type t (integers rounded toward zero). */
static int write_all(lsph_file *f, const char *path, enum lsph_type t, int rank,
                     const size_t dims[2], const double *v) {
  size_t count = dims[0] * (rank == 2 ? dims[1] : 1);
  size_t esz = t == LSPH_U8 ? 1 : (t == LSPH_I32 ? 4 : 8);
  unsigned char *buf = malloc((count ? count : 1) * esz);
  if (!buf) return -1;
  for (size_t i = 0; i < count; i++) {
    switch (t) {
      case LSPH_U8: buf[i] = (unsigned char)v[i]; break;
      case LSPH_I32: ((int32_t *)buf)[i] = (int32_t)v[i]; break;
      case LSPH_I64: ((int64_t *)buf)[i] = (int64_t)v[i]; break;
      default: ((double *)buf)[i] = v[i]; break;
    }
  }
  lsph_error e;
  lsph_error_clear(&e);
  int st = lsph_file_write_array(f, path, t, rank, dims, buf, "1", "broken on purpose", &e);
  free(buf);
  if (st) fprintf(stderr, "badfile: %s\n", e.msg);
  return st ? -1 : 0;
}

/* Copy every attribute of src onto dst (raw bytes, same types). */
static herr_t copy_one_attr(hid_t src, const char *name, const H5A_info_t *info, void *dst) {
  (void)info;
  hid_t a = H5Aopen(src, name, H5P_DEFAULT);
  hid_t t = H5Aget_type(a), s = H5Aget_space(a);
  size_t bytes = H5Tget_size(t) * (size_t)H5Sget_simple_extent_npoints(s);
  void *buf = calloc(bytes ? bytes : 1, 1);
  if (buf && H5Aread(a, t, buf) >= 0) {
    if (H5Aexists(*(hid_t *)dst, name) > 0) H5Adelete(*(hid_t *)dst, name);
    hid_t b = H5Acreate2(*(hid_t *)dst, name, t, s, H5P_DEFAULT, H5P_DEFAULT);
    if (b >= 0) {
      H5Awrite(b, t, buf);
      H5Aclose(b);
    }
  }
  free(buf);
  H5Sclose(s);
  H5Tclose(t);
  H5Aclose(a);
  return 0;
}

/* Keep the attributes of the object at path across its replacement:
 * park it under a temporary name, then copy them back and drop it. */
static void park(hid_t fid, const char *path) {
  H5Lmove(fid, path, fid, "/badfile-parked", H5P_DEFAULT, H5P_DEFAULT);
}
static void unpark(hid_t fid, const char *path) {
  hid_t old = H5Oopen(fid, "/badfile-parked", H5P_DEFAULT);
  hid_t now = H5Oopen(fid, path, H5P_DEFAULT);
  if (old >= 0 && now >= 0) {
    hsize_t idx = 0;
    H5Aiterate2(old, H5_INDEX_NAME, H5_ITER_NATIVE, &idx, copy_one_attr, &now);
  }
  if (now >= 0) H5Oclose(now);
  if (old >= 0) H5Oclose(old);
  H5Ldelete(fid, "/badfile-parked", H5P_DEFAULT);
}

static int replace_empty(hid_t fid, const char *path, hid_t ftype, int rank,
                         const hsize_t *dims) {
  if (H5Lexists(fid, path, H5P_DEFAULT) > 0) H5Ldelete(fid, path, H5P_DEFAULT);
  hid_t s = rank ? H5Screate_simple(rank, dims, NULL) : H5Screate(H5S_SCALAR);
  hid_t d = H5Dcreate2(fid, path, ftype, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(s);
  if (d < 0) return -1;
  H5Dclose(d);
  return 0;
}

static int op_dataset(lsph_file *f, const char *op, const char *path, const char *arg,
                      const char *arg2) {
  hid_t fid = (hid_t)lsph_file_hid(f);
  int rank;
  hsize_t hd[2];
  if (dataset_shape(fid, path, &rank, hd)) return die("no rank-1 or rank-2 dataset", path);
  enum lsph_type t = type_of(fid, path);
  size_t dims[2] = {(size_t)hd[0], (size_t)hd[1]};

  if (!strcmp(op, "set")) { /* in place: the dataset and its attributes stay */
    size_t cols = rank == 2 ? dims[1] : 1;
    size_t i = strtoul(arg, NULL, 10);
    if (i >= dims[0] * cols) return die("index out of range", arg);
    double x = strtod(arg2, NULL);
    hsize_t at[2] = {i / cols, i % cols}, one = 1;
    hid_t d = H5Dopen2(fid, path, H5P_DEFAULT);
    hid_t fs = H5Dget_space(d), ms = H5Screate_simple(1, &one, NULL);
    H5Sselect_elements(fs, H5S_SELECT_SET, 1, at);
    herr_t w = H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs, H5P_DEFAULT, &x);
    H5Sclose(ms);
    H5Sclose(fs);
    H5Dclose(d);
    return w < 0 ? die("cannot write", path) : 0;
  }
  if (!strcmp(op, "rows")) {
    double *v = read_all(f, path, rank, dims);
    if (!v) return 1;
    size_t cols = rank == 2 ? dims[1] : 1;
    size_t n = strtoul(arg, NULL, 10);
    double *w = calloc((n ? n : 1) * cols, sizeof *w);
    if (!w) return die("out of memory", NULL);
    memcpy(w, v, (n < dims[0] ? n : dims[0]) * cols * sizeof *w);
    free(v);
    dims[0] = n;
    park(fid, path);
    int st = write_all(f, path, t, rank, dims, w);
    unpark(fid, path);
    free(w);
    return st ? 1 : 0;
  }
  if (!strcmp(op, "huge")) {
    hd[0] = (hsize_t)strtoull(arg, NULL, 10);
    hid_t ft = t == LSPH_U8 ? H5T_STD_U8LE : t == LSPH_I32 ? H5T_STD_I32LE
               : t == LSPH_I64 ? H5T_STD_I64LE : H5T_IEEE_F64LE;
    park(fid, path);
    int r = replace_empty(fid, path, ft, rank, hd);
    unpark(fid, path);
    return r ? die("cannot write", path) : 0;
  }
  if (!strcmp(op, "string")) {
    hid_t st = H5Tcopy(H5T_C_S1);
    H5Tset_size(st, 16);
    int r = replace_empty(fid, path, st, rank, hd);
    H5Tclose(st);
    return r ? die("cannot write", path) : 0;
  }
  if (!strcmp(op, "scalar"))
    return replace_empty(fid, path, H5T_IEEE_F64LE, 0, hd) ? die("cannot write", path) : 0;
  if (!strcmp(op, "group")) {
    H5Ldelete(fid, path, H5P_DEFAULT);
    hid_t g = H5Gcreate2(fid, path, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0) return die("cannot write", path);
    H5Gclose(g);
    return 0;
  }
  if (!strcmp(op, "transpose")) {
    if (rank != 2) return die("not rank 2", path);
    double *v = read_all(f, path, rank, dims);
    if (!v) return 1;
    size_t count = dims[0] * dims[1];
    double *w = malloc((count ? count : 1) * sizeof *w);
    if (!w) return die("out of memory", NULL);
    for (size_t i = 0; i < dims[0]; i++)
      for (size_t j = 0; j < dims[1]; j++) w[j * dims[0] + i] = v[i * dims[1] + j];
    size_t td[2] = {dims[1], dims[0]};
    park(fid, path);
    int st = write_all(f, path, t, 2, td, w);
    unpark(fid, path);
    free(v);
    free(w);
    return st ? 1 : 0;
  }
  return die("unknown operation", op);
}

int main(int argc, char **argv) {
  if (argc < 4) return die("usage: lsph-badfile IN OUT OP [ARGS...]", NULL);
  const char *in = argv[1], *out = argv[2], *op = argv[3];
  lsph_file *f;
  lsph_error e;
  lsph_error_clear(&e);
  if (lsph_file_load(in, &f, &e)) return die(e.msg, NULL);
  hid_t fid = (hid_t)lsph_file_hid(f);
  int st = 0;
#define NEED(k) if (argc < 4 + (k)) { lsph_file_close(f); return die("missing arguments for", op); }
  if (!strcmp(op, "version") || !strcmp(op, "dim")) {
    NEED(1);
    st = lsph_file_set_attr_i64(f, "/", !strcmp(op, "dim") ? "dim" : "format_version",
                                strtoll(argv[4], NULL, 10), &e);
  } else if (!strcmp(op, "format")) {
    NEED(1);
    st = lsph_file_set_attr_str(f, "/", "format", argv[4], &e);
  } else if (!strcmp(op, "attr-str")) {
    NEED(3);
    st = lsph_file_set_attr_str(f, argv[4], argv[5], argv[6], &e);
  } else if (!strcmp(op, "attr-f64")) {
    NEED(3);
    double v[16];
    size_t n = 0;
    for (char *s = argv[6]; n < 16;) {
      char *end;
      v[n++] = strtod(s, &end);
      if (*end != ',') break;
      s = end + 1;
    }
    /* replace, so that the count may change */
    hid_t obj = H5Oopen(fid, argv[4], H5P_DEFAULT);
    if (obj >= 0) {
      if (H5Aexists(obj, argv[5]) > 0) H5Adelete(obj, argv[5]);
      H5Oclose(obj);
    }
    st = lsph_file_set_attr_f64(f, argv[4], argv[5], n, v, &e);
  } else if (!strcmp(op, "drop")) {
    NEED(1);
    if (!lsph_file_has(f, argv[4])) st = die("no such object", argv[4]);
    else st = lsph_file_remove(f, argv[4], &e);
  } else {
    NEED(1);
    int need2 = !strcmp(op, "set") ? 2 : (!strcmp(op, "rows") || !strcmp(op, "huge")) ? 1 : 0;
    NEED(1 + need2);
    st = op_dataset(f, op, argv[4], need2 ? argv[5] : NULL, need2 > 1 ? argv[6] : NULL);
  }
  if (st) {
    if (e.msg[0]) fprintf(stderr, "badfile: %s\n", e.msg);
    lsph_file_close(f);
    return 1;
  }
  st = lsph_file_save(f, out, &e);
  lsph_file_close(f);
  if (st) return die(e.msg, NULL);
  return 0;
}
