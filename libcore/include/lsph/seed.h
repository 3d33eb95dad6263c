/* seed: the landslide mass as fluid particles (docs/seed.md). Each source
 * describes a volume above the terrain of a boundary file (a polygon with a
 * thickness, a thickness raster, a DEM pair, a closed mesh, or in 2D a range
 * along the profile); the volume is filled on a regular lattice at the
 * file's spacing dp, in vertical columns above each plan lattice point from
 * terrain + dp/2 upwards, with hydrostatic pressure and Tait density, and
 * written as /fluid, /materials and /source. */
#ifndef LSPH_SEED_H
#define LSPH_SEED_H

#include <stddef.h>

#include "lsph/log.h"
#include "lsph/particles.h"
#include "lsph/pipefile.h"
#include "lsph/status.h"

#ifdef __cplusplus
extern "C" {
#endif

enum lsph_source_kind {
  LSPH_SOURCE_POLYGON = 0,         /* OGR polygons + thickness or field */
  LSPH_SOURCE_RASTER = 1,          /* raster of vertical thickness, m */
  LSPH_SOURCE_FAILURE_SURFACE = 2, /* DEM of the sliding surface below the terrain */
  LSPH_SOURCE_PRE_FAILURE = 3,     /* DEM of the pre-failure surface above the terrain */
  LSPH_SOURCE_MESH = 4,            /* closed OBJ/STL/PLY surface of the mass */
  LSPH_SOURCE_RANGE = 5            /* 2D: interval [s1, s2] along the profile */
};

typedef struct lsph_source {
  enum lsph_source_kind kind;
  const char *path;            /* the input file (NULL for RANGE) */
  double thickness;            /* POLYGON and RANGE, m; NAN when a field gives it */
  const char *thickness_field; /* POLYGON: numeric attribute holding it, or NULL */
  const char *material_field;  /* POLYGON: string attribute naming a material of
                                  the options' list, or NULL */
  double range[2];             /* RANGE: s1 < s2, m along the profile */
  int mesh_local;              /* MESH: vertices relative to the file's origin
                                  (default: CRS coordinates) */
  long material;               /* index into lsph_seed_options.materials
                                  (ignored with material_field) */
} lsph_source;

typedef struct lsph_seed_options {
  size_t nsources;
  const lsph_source *sources;
  size_t nmaterials;
  const lsph_material *materials;
  int normal_thickness; /* thicknesses measured along the terrain normal */
  double tolerance;     /* largest relative difference between seeded and
                           described volume of each source (e.g. 0.05) */
  int replace;          /* replace an existing /fluid, /materials, /source */
  double gravity;       /* m/s^2 of the hydrostatic state and c0; 0: 9.81 (give
                           lsph-run's --gravity here too) */
  double c0_beta;       /* beta of c0 = beta sqrt(g h_max); 0: 10 (lsph-run's
                           --c0-beta) */
} lsph_seed_options;

typedef struct lsph_seed_report {
  size_t particles;
  double seeded_volume;    /* particles x dp^dim, m^3 (m^2 in 2D) */
  double described_volume; /* the sources' own volumes, summed */
  double thickness_max;    /* tallest seeded column, m */
  double h_max;            /* larger of the mass's height (vertical extent + dp)
                              and its fall height to the lowest terrain it can
                              reach (lsph_fall_height), m: as run takes it */
  double c0;               /* speed of sound for the Tait EOS, m/s */
  size_t materials;
} lsph_seed_report;

/* Seed the loaded boundary file f (it must have /boundary and /terrain) and
 * write /fluid, /materials and /source into it. Refuses, with one line
 * naming the input: a file that already has /fluid (unless replace) or
 * /run, a source off the terrain, a thickness <= 0, a source whose seeded
 * and described volumes differ by more than the tolerance, overlapping
 * sources. f is unchanged on failure. */
int lsph_seed(lsph_file *f, const lsph_seed_options *o, const lsph_log *lg,
              lsph_seed_report *r, lsph_error *e);

/* The whole stage: load in ("-": stdin), seed, append `program argv...` to
 * the history and save to out ("-": stdout). Nothing is written on failure. */
int lsph_seed_file(const char *in, const char *out, const lsph_seed_options *o,
                   const char *program, int argc, char *const argv[],
                   const lsph_log *lg, lsph_seed_report *r, lsph_error *e);

/* The name of a source kind as recorded in /source (polygon, raster,
 * failure-surface, pre-failure, mesh, range). */
const char *lsph_source_kind_name(enum lsph_source_kind k);

#ifdef __cplusplus
}
#endif
#endif
