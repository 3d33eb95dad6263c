/* A main for a libFuzzer target without libFuzzer: each FILE argument is
 * handed to LLVMFuzzerTestOneInput once, as the fuzzer would hand it, so
 * that the default suite replays the kept findings (tests/data/bad/)
 * through the same readers and checks (and, in the sanitizer build, under
 * ASan). A target that finds a bug aborts; a clean run exits 0.
 *
 *   replay [--pick-by-extension] FILE...
 *
 * --pick-by-extension: the text_inputs target's first byte picks the
 * reader; it is made from the file's extension (.toml 0, .obj 1, .stl 2,
 * .ply 3), as tests/data/bad/ keeps the files without it. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int pick(const char *path) {
  static const char *ext[] = {".toml", ".obj", ".stl", ".ply"};
  size_t n = strlen(path);
  for (int k = 0; k < 4; k++) {
    size_t m = strlen(ext[k]);
    if (n >= m && !strcmp(path + n - m, ext[k])) return k;
  }
  return -1;
}

int main(int argc, char **argv) {
  int by_ext = 0, first = 1;
  if (argc > 1 && !strcmp(argv[1], "--pick-by-extension")) by_ext = 1, first = 2;
  if (first >= argc) {
    fprintf(stderr, "usage: replay [--pick-by-extension] FILE...\n");
    return 2;
  }
  for (int a = first; a < argc; a++) {
    FILE *fp = fopen(argv[a], "rb");
    if (!fp) {
      fprintf(stderr, "replay: %s: cannot open\n", argv[a]);
      return 2;
    }
    fseek(fp, 0, SEEK_END);
    long len = ftell(fp);
    rewind(fp);
    int k = by_ext ? pick(argv[a]) : -1;
    if (by_ext && k < 0) {
      fprintf(stderr, "replay: %s: no reader for its extension\n", argv[a]);
      fclose(fp);
      return 2;
    }
    size_t off = by_ext ? 1 : 0, n = (size_t)(len > 0 ? len : 0);
    uint8_t *buf = malloc(n + off + 1);
    if (!buf || fread(buf + off, 1, n, fp) != n) {
      fprintf(stderr, "replay: %s: cannot read\n", argv[a]);
      fclose(fp);
      free(buf);
      return 2;
    }
    fclose(fp);
    if (by_ext) buf[0] = (uint8_t)k;
    LLVMFuzzerTestOneInput(buf, n + off);
    free(buf);
    printf("ok: %s\n", argv[a]);
  }
  return 0;
}
