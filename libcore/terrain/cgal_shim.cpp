// The CGAL shim: the only C++ in the tree, behind the C API of
// lsph/cgal_shim.h. Every entry point catches exceptions and returns a status.
#include "lsph/cgal_shim.h"

#include <CGAL/version.h>

extern "C" const char *lsph_cgal_version(void) { return CGAL_VERSION_STR; }
