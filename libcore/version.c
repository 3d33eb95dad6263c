#include "lsph/version.h"

#include <embree3/rtcore.h>
#include <gdal.h>
#include <hdf5.h>
#include <stdio.h>

#include "lsph/cgal_shim.h"

const char *lsph_version(void) { return LSPH_VERSION; }

void lsph_version_report(char *buf, size_t len) {
  unsigned maj = 0, min = 0, rel = 0;
  H5get_libversion(&maj, &min, &rel);
  snprintf(buf, len, "lsph %s\nGDAL %s\nHDF5 %u.%u.%u\nEmbree %s\nCGAL %s\n",
           LSPH_VERSION, GDALVersionInfo("RELEASE_NAME"), maj, min, rel,
           RTC_VERSION_STRING, lsph_cgal_version());
}
