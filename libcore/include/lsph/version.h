/* Versions of lsph and the libraries it stands on, for --version. */
#ifndef LSPH_VERSION_H
#define LSPH_VERSION_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

const char *lsph_version(void);
/* Multi-line report: "lsph X\nGDAL X\nHDF5 X\nEmbree X\nCGAL X\n". */
void lsph_version_report(char *buf, size_t len);

#ifdef __cplusplus
}
#endif
#endif
