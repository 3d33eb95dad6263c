/* libFuzzer target: the pipeline file reader. Each input is an HDF5 image
 * handed to lsph_file_load (through a file, as a stage reads it), then to
 * every reader of the contract: meta, history, /boundary, /fluid (and the
 * final state), /materials and the grids. Built by scripts/fuzz.sh only. */
#include <hdf5.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lsph/pipefile.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static char path[64];
  if (!path[0]) snprintf(path, sizeof path, "/tmp/lsph-fuzz-%ld.h5", (long)getpid());
  FILE *fp = fopen(path, "wb");
  if (!fp) return 0;
  fwrite(data, 1, size, fp);
  fclose(fp);

  lsph_file *f = NULL;
  lsph_error e;
  lsph_error_clear(&e);
  int loaded = lsph_file_load(path, &f, &e);
  unlink(path); /* read whole: not needed any more */
  if (loaded == LSPH_OK) {
    lsph_meta m;
    if (lsph_file_get_meta(f, &m, &e) == LSPH_OK) lsph_meta_free(&m);
    free(lsph_file_history(f));
    lsph_boundary b;
    memset(&b, 0, sizeof b);
    if (lsph_file_read_boundary(f, &b, &e) == LSPH_OK) lsph_boundary_free(&b);
    const char *groups[] = {"/fluid", "/run/final"};
    for (int k = 0; k < 2; k++) {
      lsph_fluid fl;
      memset(&fl, 0, sizeof fl);
      if (lsph_file_read_fluid(f, groups[k], &fl, &e) == LSPH_OK) lsph_fluid_free(&fl);
    }
    lsph_materials t;
    if (lsph_file_read_materials(f, &t, &e) == LSPH_OK) lsph_materials_free(&t);
    const char *grids[] = {"/terrain/elevation", "/run/maxima/max_depth"};
    for (int k = 0; k < 2; k++) {
      lsph_grid g;
      if (lsph_file_read_grid(f, grids[k], &g, &e) == LSPH_OK) lsph_grid_free(&g);
    }
    size_t dims[1];
    void *v = NULL;
    if (lsph_file_read_array(f, "/run/series/time", LSPH_F64, 1, dims, &v, &e) == LSPH_OK)
      free(v);
    char *s = lsph_file_get_attr_str(f, "/", "crs_wkt", &e);
    free(s);
    lsph_file_close(f);
  }
  /* nothing of the file stays open in HDF5 (a leaked id keeps a corrupt
     file open until the library's exit handler closes it, and crashes) */
  if (H5Fget_obj_count((hid_t)H5F_OBJ_ALL, H5F_OBJ_ALL) != 0) abort();
  /* every failure leaves one line naming the input */
  if (e.code && (!e.msg[0] || strchr(e.msg, '\n'))) abort();
  return 0;
}
