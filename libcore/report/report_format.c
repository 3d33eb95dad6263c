/* The report as one JSON object or as `key<TAB>value<TAB>unit` lines. In 2D
 * areas become lengths (keys *_length_m) and volumes areas per metre of
 * width (keys *_volume_m2). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/report.h"
#include "lsph/text.h"

typedef lsph_text text; /* lsph/text.h */

typedef struct fmt_ctx {
  text *t;
  int json, first;
} fmt_ctx;

static void num(fmt_ctx *c, const char *key, double v, const char *unit) {
  if (c->json) {
    lsph_text_printf(c->t, "%s\n  \"%s\": ", c->first ? "" : ",", key);
    if (isfinite(v))
      lsph_text_printf(c->t, "%.10g", v);
    else
      lsph_text_printf(c->t, "null");
  } else {
    lsph_text_printf(c->t, "%s\t", key);
    if (isfinite(v))
      lsph_text_printf(c->t, "%.10g", v);
    else
      lsph_text_printf(c->t, "nan");
    lsph_text_printf(c->t, "\t%s\n", unit);
  }
  c->first = 0;
}

static void str(fmt_ctx *c, const char *key, const char *v) {
  if (c->json) {
    lsph_text_printf(c->t, "%s\n  \"%s\": \"", c->first ? "" : ",", key);
    for (const char *p = v; *p; p++) {
      if (*p == '"' || *p == '\\')
        lsph_text_printf(c->t, "\\%c", *p);
      else if ((unsigned char)*p < 0x20)
        lsph_text_printf(c->t, "\\u%04x", (unsigned char)*p);
      else
        lsph_text_printf(c->t, "%c", *p);
    }
    lsph_text_printf(c->t, "\"");
  } else {
    lsph_text_printf(c->t, "%s\t", key);
    for (const char *p = v; *p; p++) lsph_text_printf(c->t, "%c", *p == '\t' || *p == '\n' ? ' ' : *p);
    lsph_text_printf(c->t, "\t-\n");
  }
  c->first = 0;
}

char *lsph_report_format(const lsph_report *r, int json) {
  text t = {malloc(4096), 0, 4096, 0};
  if (!t.s) return NULL;
  t.s[0] = '\0';
  fmt_ctx c = {&t, json, 1};
  const int d3 = r->dim == 3;
  if (json) lsph_text_printf(&t, "{");
  num(&c, "dim", r->dim, "-");
  str(&c, "state", r->state);
  num(&c, "state_time_s", r->state_time_s, "s");
  num(&c, "particles", (double)r->particles, "-");
  num(&c, "deposit_particles", (double)r->deposit_particles, "-");
  num(&c, "spacing_m", r->spacing_m, "m");
  num(&c, "min_thickness_m", r->min_thickness_m, "m");
  if (d3) num(&c, "alpha_radius_m", r->alpha_radius_m, "m");

  num(&c, "runout_m", r->runout_m, "m");
  num(&c, "fall_height_m", r->fall_height_m, "m");
  num(&c, "h_over_l", r->h_over_l, "-");
  num(&c, "fahrboeschung_deg", r->fahrboeschung_deg, "deg");
  num(&c, "crown_x", r->crown[0], "m");
  num(&c, "crown_y", r->crown[1], "m");
  num(&c, "crown_z", r->crown[2], "m");
  num(&c, "toe_x", r->toe[0], "m");
  num(&c, "toe_y", r->toe[1], "m");
  num(&c, "toe_z", r->toe[2], "m");
  num(&c, "com_travel_m", r->com_travel_m, "m");
  num(&c, "com_drop_m", r->com_drop_m, "m");
  num(&c, "com_angle_deg", r->com_angle_deg, "deg");

  num(&c, "front_travel_m", r->front_travel_m, "m");
  num(&c, "rear_travel_m", r->rear_travel_m, "m");
  num(&c, "max_front_speed_m_s", r->max_front_speed_m_s, "m/s");
  num(&c, "max_rear_speed_m_s", r->max_rear_speed_m_s, "m/s");
  num(&c, "max_speed_m_s", r->max_speed_m_s, "m/s");
  num(&c, "duration_s", r->duration_s, "s");
  str(&c, "duration_basis", r->duration_basis);
  num(&c, "end_time_s", r->end_time_s, "s");
  str(&c, "run_status", r->run_status);
  num(&c, "terrain_held", r->terrain_held, "-");
  num(&c, "terrain_held_steps", r->terrain_held_steps, "-");

  const char *vu = d3 ? "m3" : "m2"; /* volume unit */
  char key[64];
#define VOL(name, v)                                            \
  do {                                                          \
    snprintf(key, sizeof key, "%s_volume_%s", name, vu);        \
    num(&c, key, v, d3 ? "m^3" : "m^2 (per m of width)");        \
  } while (0)
  if (d3) {
    num(&c, "deposit_area_m2", r->deposit_area_m2, "m^2");
    num(&c, "outline_area_m2", r->outline_area_m2, "m^2");
    num(&c, "outline_polygons", (double)r->outline_polygons, "-");
  } else {
    num(&c, "deposit_length_m", r->deposit_area_m2, "m");
    num(&c, "outline_length_m", r->outline_area_m2, "m");
    num(&c, "outline_parts", (double)r->outline_polygons, "-");
  }
  VOL("deposit", r->deposit_volume_m3);
  snprintf(key, sizeof key, "deposit_volume_grid_%s", vu);
  num(&c, key, r->deposit_volume_grid_m3, d3 ? "m^3" : "m^2 (per m of width)");
  snprintf(key, sizeof key, "deposit_volume_difference_%s", vu);
  num(&c, key, r->deposit_volume_grid_m3 - r->deposit_volume_m3, d3 ? "m^3" : "m^2");
  VOL("state", r->state_volume_m3);
  VOL("thin", r->thin_volume_m3);
  VOL("off_grid", r->off_grid_volume_m3);
  num(&c, "max_thickness_m", r->max_thickness_m, "m");
  VOL("source", r->source_volume_m3);
  VOL("described", r->described_volume_m3);
  num(&c, d3 ? "mass_initial_kg" : "mass_initial_kg_m", r->mass_initial_kg,
      d3 ? "kg" : "kg/m");
  num(&c, d3 ? "mass_final_kg" : "mass_final_kg_m", r->mass_final_kg, d3 ? "kg" : "kg/m");
  num(&c, "mass_balance", r->mass_balance, "-");

  if (r->observed) {
    const char *au = d3 ? "m2" : "m";
    num(&c, "csi", r->csi, "-");
#define AREA(name, v)                                   \
  do {                                                  \
    snprintf(key, sizeof key, "%s_%s_%s", name, d3 ? "area" : "length", au); \
    num(&c, key, v, d3 ? "m^2" : "m");                  \
  } while (0)
    AREA("hit", r->hit_area_m2);
    AREA("missed", r->missed_area_m2);
    AREA("false", r->false_area_m2);
    AREA("observed", r->observed_area_m2);
    num(&c, "observed_runout_m", r->observed_runout_m, "m");
    num(&c, "runout_difference_m", r->runout_difference_m, "m");
  }
  if (json) lsph_text_printf(&t, "\n}\n");
  return lsph_text_take(&t);
}
