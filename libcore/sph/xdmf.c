/* An XDMF sidecar (OUT.xmf) that lets ParaView open the snapshots of a run
 * file: a temporal collection of polyvertex grids whose data live in the
 * HDF5 file beside it. */
#include "xdmf.h"

#include <stdio.h>
#include <string.h>

int sph_xdmf_write(const char *xmf_path, const char *h5_path, size_t n, size_t count,
                   const char *const *groups, const double *times, const int *stress,
                   lsph_error *e) {
  const char *base = strrchr(h5_path, '/');
  base = base ? base + 1 : h5_path;
  char tmp[4096];
  if (snprintf(tmp, sizeof tmp, "%s.tmp", xmf_path) >= (int)sizeof tmp)
    return lsph_fail(e, LSPH_EUSAGE, "%s: path too long", xmf_path);
  FILE *fp = fopen(tmp, "w");
  if (!fp) return lsph_fail(e, LSPH_EIO, "%s: cannot write the XDMF sidecar", xmf_path);
  fprintf(fp, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
              "  <Grid Name=\"fluid\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  for (size_t k = 0; k < count; k++) {
    fprintf(fp, "   <Grid Name=\"%s\" GridType=\"Uniform\">\n", groups[k]);
    fprintf(fp, "    <Time Value=\"%.9g\"/>\n", times[k]);
    fprintf(fp, "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%zu\"/>\n", n);
    fprintf(fp, "    <Geometry GeometryType=\"XYZ\">\n     <DataItem Dimensions=\"%zu 3\" "
                "NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:%s/position</DataItem>\n"
                "    </Geometry>\n", n, base, groups[k]);
    fprintf(fp, "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
                "     <DataItem Dimensions=\"%zu 3\" NumberType=\"Float\" Precision=\"8\" "
                "Format=\"HDF\">%s:%s/velocity</DataItem>\n    </Attribute>\n", n, base, groups[k]);
    const char *scal[2] = {"density", "pressure"};
    for (int s = 0; s < 2; s++)
      fprintf(fp, "    <Attribute Name=\"%s\" AttributeType=\"Scalar\" Center=\"Node\">\n"
                  "     <DataItem Dimensions=\"%zu\" NumberType=\"Float\" Precision=\"8\" "
                  "Format=\"HDF\">%s:%s/%s</DataItem>\n    </Attribute>\n",
              scal[s], n, base, groups[k], scal[s]);
    if (stress && stress[k]) {
      fprintf(fp, "    <Attribute Name=\"deviatoric_stress\" AttributeType=\"Tensor6\" "
                  "Center=\"Node\">\n     <DataItem Dimensions=\"%zu 6\" NumberType=\"Float\" "
                  "Precision=\"8\" Format=\"HDF\">%s:%s/deviatoric_stress</DataItem>\n"
                  "    </Attribute>\n", n, base, groups[k]);
      fprintf(fp, "    <Attribute Name=\"yield_ratio\" AttributeType=\"Scalar\" "
                  "Center=\"Node\">\n     <DataItem Dimensions=\"%zu\" NumberType=\"Float\" "
                  "Precision=\"8\" Format=\"HDF\">%s:%s/yield_ratio</DataItem>\n"
                  "    </Attribute>\n", n, base, groups[k]);
    }
    fprintf(fp, "   </Grid>\n");
  }
  fprintf(fp, "  </Grid>\n </Domain>\n</Xdmf>\n");
  if (fclose(fp) != 0 || rename(tmp, xmf_path) != 0) {
    remove(tmp);
    return lsph_fail(e, LSPH_EIO, "%s: cannot write the XDMF sidecar", xmf_path);
  }
  return LSPH_OK;
}
