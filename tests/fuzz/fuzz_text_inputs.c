/* libFuzzer target: the text inputs seed reads itself (GDAL and OGR read
 * the rest): material presets and surface meshes (.obj, .stl ASCII and
 * binary, .ply). The first byte picks the reader and the file name's
 * extension, the rest is the file. Built by scripts/fuzz.sh only. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "lsph/material.h"
#include "lsph/mesh_io.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size < 1) return 0;
  static const char *ext[] = {".toml", ".obj", ".stl", ".ply"};
  int which = data[0] % 4;
  char path[96];
  snprintf(path, sizeof path, "/tmp/lsph-fuzz-text-%ld%s", (long)getpid(), ext[which]);
  FILE *fp = fopen(path, "wb");
  if (!fp) return 0;
  fwrite(data + 1, 1, size - 1, fp);
  fclose(fp);
  lsph_error e;
  lsph_error_clear(&e);
  if (which == 0) {
    lsph_material m;
    if (lsph_material_read(path, &m, &e) == LSPH_OK)
      (void)lsph_material_validate(&m, path, &e);
  } else {
    lsph_mesh m;
    memset(&m, 0, sizeof m);
    if (lsph_mesh_read(path, &m, &e) == LSPH_OK) {
      if (lsph_mesh_weld(&m, &e) == LSPH_OK) (void)lsph_mesh_check_closed(&m, path, &e);
      lsph_mesh_free(&m);
    }
  }
  unlink(path);
  if (e.code && (!e.msg[0] || strchr(e.msg, '\n'))) abort();
  return 0;
}
