#include "test_util.h"

#include <cpl_conv.h>
#include <gdal.h>
#include <ogr_srs_api.h>
#include <stdlib.h>
#include <string.h>

int test_failures = 0;
int test_checks = 0;

int test_summary(const char *name) {
  printf("%s: %d passed, %d failed\n", name, test_checks - test_failures,
         test_failures);
  return test_failures ? 1 : 0;
}

const char *test_tmpdir(void) {
  static char dir[256];
  if (!dir[0]) {
    snprintf(dir, sizeof dir, "/tmp/lsph-test-XXXXXX");
    if (!mkdtemp(dir)) {
      perror("mkdtemp");
      exit(1);
    }
  }
  return dir;
}

int test_write_dem(const char *path, int nx, int ny, const double gt[6],
                   int epsg, test_dem_fn f, void *user) {
  GDALAllRegister();
  GDALDriverH drv = GDALGetDriverByName("GTiff");
  if (!drv) return -1;
  GDALDatasetH ds = GDALCreate(drv, path, nx, ny, 1, GDT_Float64, NULL);
  if (!ds) return -1;
  GDALSetGeoTransform(ds, (double *)gt);
  if (epsg) {
    OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
    OSRImportFromEPSG(srs, epsg);
    char *wkt = NULL;
    OSRExportToWkt(srs, &wkt);
    GDALSetProjection(ds, wkt);
    CPLFree(wkt);
    OSRDestroySpatialReference(srs);
  }
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  GDALSetRasterNoDataValue(band, -9999.0);
  double *row = malloc((size_t)nx * sizeof *row);
  int bad = 0;
  for (int r = 0; r < ny && !bad; r++) {
    for (int c = 0; c < nx; c++) {
      double x = gt[0] + (c + 0.5) * gt[1] + (r + 0.5) * gt[2];
      double y = gt[3] + (c + 0.5) * gt[4] + (r + 0.5) * gt[5];
      double z = f(x, y, user);
      row[c] = isnan(z) ? -9999.0 : z;
    }
    bad = GDALRasterIO(band, GF_Write, 0, r, nx, 1, row, nx, 1, GDT_Float64, 0, 0) != CE_None;
  }
  free(row);
  GDALClose(ds);
  return bad ? -1 : 0;
}

int test_argv(char **argv, int max, const char *program, va_list ap) {
  int argc = 0;
  argv[argc++] = (char *)program;
  for (char *w; argc < max - 1 && (w = va_arg(ap, char *));) argv[argc++] = w;
  argv[argc] = NULL;
  return argc;
}
