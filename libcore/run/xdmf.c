/* An XDMF sidecar (OUT.xmf) that every ParaView XDMF reader shows: the old
 * XDMFReader (XDMF 2) and Xdmf3ReaderS and Xdmf3ReaderT (XDMF 3), time steps
 * included (scripts/clients/paraview_check.py checks all three).
 *
 * What the readers need, as measured with ParaView 5.11:
 *  - a Polyvertex topology with an explicit connectivity (the XDMF 3 readers
 *    make no cells without one): /run/xdmf/particle_id, 0..n-1;
 *  - one time step per distinct time: two grids with the same time leave an
 *    empty step;
 *  - a grid without a time is not shown by the XDMF 3 readers once the file
 *    has times, and a spatial collection that holds the temporal collection
 *    and a static grid loses the static grid; so each time step is a spatial
 *    collection of the fluid grid and the boundary grid (the boundary's XML is
 *    repeated, its data stored once);
 *  - a Function DataItem that adds the origin works in XDMFReader only (the
 *    XDMF 3 readers skip an array whose type is known only once computed):
 *    the absolute coordinates are stored (GROUP/absolute_position,
 *    /run/xdmf/boundary_position). */
#include "xdmf.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* position + what the origin adds (docs/file-format.md): all of it in 3D;
 * in 2D only the elevation, x being the distance along the profile */
static void add_origin(double *p, size_t n, int dim, const double origin[3]) {
  for (size_t i = 0; i < n; i++)
    for (int c = 0; c < 3; c++)
      if (dim == 3 || c == 2) p[3 * i + c] += origin[c];
}

static int write_absolute(lsph_file *f, const char *from, const char *to, int dim,
                          const double origin[3], const char *what, size_t *rows,
                          lsph_error *e) {
  size_t dims[2];
  void *buf;
  int rc = lsph_file_read_array(f, from, LSPH_F64, 2, dims, &buf, e);
  if (rc) return rc;
  if (dims[1] != 3) {
    free(buf);
    return lsph_fail(e, LSPH_EDATA, "%s: %s has %zu columns, not 3", lsph_file_name(f), from,
                     dims[1]);
  }
  add_origin(buf, dims[0], dim, origin);
  char desc[160];
  snprintf(desc, sizeof desc,
           "%s position plus the root's origin: CRS coordinates (in 2D the distance along the "
           "profile, 0 and the elevation)", what);
  rc = lsph_file_write_array(f, to, LSPH_F64, 2, dims, buf, "m", desc, e);
  free(buf);
  if (!rc && rows) *rows = dims[0];
  return rc;
}

/* 0..n-1 as int64 at path */
static int write_ids(lsph_file *f, const char *path, size_t n, const char *desc, lsph_error *e) {
  int64_t *id = malloc((n ? n : 1) * sizeof *id);
  if (!id) return lsph_fail(e, LSPH_ENOMEM, "run: out of memory");
  for (size_t i = 0; i < n; i++) id[i] = (int64_t)i;
  size_t d[1] = {n};
  int rc = lsph_file_write_array(f, path, LSPH_I64, 1, d, id, "1", desc, e);
  free(id);
  return rc;
}

int sph_xdmf_datasets(lsph_file *f, size_t count, const char *const *groups,
                      sph_xdmf_layout *out, lsph_error *e) {
  memset(out, 0, sizeof *out);
  lsph_meta meta = {0};
  int rc = lsph_file_get_meta(f, &meta, e);
  double origin[3] = {meta.origin[0], meta.origin[1], meta.origin[2]};
  int dim = meta.dim;
  lsph_meta_free(&meta);
  if (rc) return rc;
  for (size_t k = 0; !rc && k < count; k++) {
    char from[96], to[96];
    snprintf(from, sizeof from, "%s/position", groups[k]);
    snprintf(to, sizeof to, "%s/absolute_position", groups[k]);
    if (!lsph_file_has(f, to))
      rc = write_absolute(f, from, to, dim, origin, "fluid particle", NULL, e);
  }
  if (rc) return rc;
  size_t dims[2];
  void *buf;
  if ((rc = lsph_file_read_array(f, "/fluid/position", LSPH_F64, 2, dims, &buf, e))) return rc;
  free(buf);
  const size_t n = dims[0];
  if ((rc = lsph_file_remove(f, "/run/xdmf", e)) ||
      (rc = lsph_file_make_group(f, "/run/xdmf", e)) ||
      (rc = write_ids(f, "/run/xdmf/particle_id", n,
                      "particle id, the row in /fluid (every state is in that order); the "
                      "fluid grids' polyvertex connectivity in the XDMF sidecar", e)))
    return rc;
  size_t nb = 0;
  if (lsph_file_has(f, "/boundary/position")) {
    rc = write_absolute(f, "/boundary/position", "/run/xdmf/boundary_position", dim, origin,
                        "boundary particle", &nb, e);
    if (!rc && nb)
      rc = write_ids(f, "/run/xdmf/boundary_id", nb,
                     "boundary particle id, the row in /boundary; the boundary grid's "
                     "polyvertex connectivity in the XDMF sidecar", e);
    if (rc) return rc;
  }
  out->fluid = n;
  out->boundary = nb;
  return LSPH_OK;
}

/* the base name with XML's special characters escaped */
static void xml_name(char *dst, size_t len, const char *s) {
  size_t k = 0;
  for (; *s && k + 7 < len; s++) {
    const char *r = *s == '&' ? "&amp;" : *s == '<' ? "&lt;" : *s == '>' ? "&gt;"
                  : *s == '"' ? "&quot;" : NULL;
    if (r) {
      memcpy(dst + k, r, strlen(r));
      k += strlen(r);
    } else
      dst[k++] = *s;
  }
  dst[k] = 0;
}

/* one HDF DataItem: dims ("n" or "n c"), its number type and precision */
static void item(FILE *fp, const char *ind, const char *dims, const char *type, int prec,
                 const char *base, const char *group, const char *name) {
  fprintf(fp, "%s<DataItem Dimensions=\"%s\" NumberType=\"%s\" Precision=\"%d\" "
              "Format=\"HDF\">%s:%s/%s</DataItem>\n", ind, dims, type, prec, base, group, name);
}

static void attribute(FILE *fp, const char *name, const char *atype, size_t n, int ncomp,
                      const char *type, int prec, const char *base, const char *group,
                      const char *dataset) {
  char dims[48];
  if (ncomp > 1) snprintf(dims, sizeof dims, "%zu %d", n, ncomp);
  else snprintf(dims, sizeof dims, "%zu", n);
  fprintf(fp, "     <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n", name, atype);
  item(fp, "      ", dims, type, prec, base, group, dataset);
  fprintf(fp, "     </Attribute>\n");
}

/* the head of a Uniform grid of n points: connectivity /run/xdmf/IDS,
 * coordinates POS_GROUP/POS */
static void grid_head(FILE *fp, const char *name, size_t n, const char *base, const char *ids,
                      const char *pos_group, const char *pos) {
  char dims[48];
  snprintf(dims, sizeof dims, "%zu", n);
  fprintf(fp, "    <Grid Name=\"%s\" GridType=\"Uniform\">\n", name);
  fprintf(fp, "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%zu\" "
              "NodesPerElement=\"1\">\n", n);
  item(fp, "      ", dims, "Int", 8, base, "/run/xdmf", ids);
  fprintf(fp, "     </Topology>\n     <Geometry GeometryType=\"XYZ\">\n");
  snprintf(dims, sizeof dims, "%zu 3", n);
  item(fp, "      ", dims, "Float", 8, base, pos_group, pos);
  fprintf(fp, "     </Geometry>\n");
}

static void fluid_grid(FILE *fp, lsph_file *f, const char *base, size_t n, const char *g) {
  grid_head(fp, "fluid", n, base, "particle_id", g, "absolute_position");
  attribute(fp, "velocity", "Vector", n, 3, "Float", 8, base, g, "velocity");
  attribute(fp, "density", "Scalar", n, 1, "Float", 8, base, g, "density");
  attribute(fp, "pressure", "Scalar", n, 1, "Float", 8, base, g, "pressure");
  attribute(fp, "mass", "Scalar", n, 1, "Float", 8, base, g, "mass");
  attribute(fp, "material", "Scalar", n, 1, "Int", 4, base, g, "material");
  attribute(fp, "id", "Scalar", n, 1, "Int", 8, base, "/run/xdmf", "particle_id");
  char p[96];
  snprintf(p, sizeof p, "%s/deviatoric_stress", g);
  if (lsph_file_has(f, p)) { /* a resumed file's older states may lack it */
    attribute(fp, "deviatoric_stress", "Tensor6", n, 6, "Float", 8, base, g, "deviatoric_stress");
    attribute(fp, "yield_ratio", "Scalar", n, 1, "Float", 8, base, g, "yield_ratio");
  }
  snprintf(p, sizeof p, "%s/plastic_shear_strain", g);
  if (lsph_file_has(f, p)) { /* written since the dilatancy angle */
    attribute(fp, "plastic_shear_strain", "Scalar", n, 1, "Float", 8, base, g,
              "plastic_shear_strain");
    attribute(fp, "plastic_volume_strain", "Scalar", n, 1, "Float", 8, base, g,
              "plastic_volume_strain");
  }
  fprintf(fp, "    </Grid>\n");
}

static void boundary_grid(FILE *fp, const char *base, size_t nb) {
  grid_head(fp, "boundary", nb, base, "boundary_id", "/run/xdmf", "boundary_position");
  attribute(fp, "normal", "Vector", nb, 3, "Float", 8, base, "/boundary", "normal");
  attribute(fp, "kind", "Scalar", nb, 1, "UChar", 1, base, "/boundary", "kind");
  attribute(fp, "layer", "Scalar", nb, 1, "UChar", 1, base, "/boundary", "layer");
  attribute(fp, "id", "Scalar", nb, 1, "Int", 8, base, "/run/xdmf", "boundary_id");
  fprintf(fp, "    </Grid>\n");
}

int sph_xdmf_write(lsph_file *f, const char *xmf_path, const char *h5_path,
                   const sph_xdmf_layout *lay, size_t count, const char *const *groups,
                   const double *times, lsph_error *e) {
  const char *slash = strrchr(h5_path, '/');
  char base[1024];
  xml_name(base, sizeof base, slash ? slash + 1 : h5_path);
  char tmp[4096];
  if (snprintf(tmp, sizeof tmp, "%s.tmp", xmf_path) >= (int)sizeof tmp)
    return lsph_fail(e, LSPH_EUSAGE, "%s: path too long", xmf_path);
  FILE *fp = fopen(tmp, "w");
  if (!fp) return lsph_fail(e, LSPH_EIO, "%s: cannot write the XDMF sidecar", xmf_path);
  fprintf(fp, "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
              "  <Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  double last = 0;
  for (size_t k = 0, kept = 0; k < count; k++) {
    if (kept && !(times[k] > last)) continue; /* one step per distinct time */
    kept++;
    last = times[k];
    fprintf(fp, "   <Grid Name=\"%s\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
                "    <Time Value=\"%.17g\"/>\n", groups[k], times[k]);
    fluid_grid(fp, f, base, lay->fluid, groups[k]);
    if (lay->boundary) boundary_grid(fp, base, lay->boundary);
    fprintf(fp, "   </Grid>\n");
  }
  fprintf(fp, "  </Grid>\n </Domain>\n</Xdmf>\n");
  if (fclose(fp) != 0 || rename(tmp, xmf_path) != 0) {
    remove(tmp);
    return lsph_fail(e, LSPH_EIO, "%s: cannot write the XDMF sidecar", xmf_path);
  }
  return LSPH_OK;
}
