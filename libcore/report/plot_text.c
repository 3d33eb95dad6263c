/* The words on post's pictures (plots.c): figures rounded for a reader, why
 * the run stopped, the CRS's name and EPSG code, the travel direction. */
#include <math.h>
#include <cpl_error.h>
#include <ogr_srs_api.h>
#include <stdio.h>
#include <string.h>

#include "post_internal.h"

/* v rounded for a reader: whole numbers with spaced thousands below 1e7,
 * else four significant digits. */
const char *post_plot_human(char *buf, size_t len, double v) {
  if (!isfinite(v)) {
    snprintf(buf, len, "n/a");
    return buf;
  }
  double a = fabs(v);
  if (a < 1000.0) {
    snprintf(buf, len, "%.3g", v);
    return buf;
  }
  if (a >= 1e7) {
    double mag = pow(10.0, floor(log10(a)) - 3.0);
    v = round(v / mag) * mag;
  }
  char digits[64];
  snprintf(digits, sizeof digits, "%.0f", fabs(v));
  size_t nd = strlen(digits), k = 0;
  if (v < 0 && k + 1 < len) buf[k++] = '-';
  for (size_t i = 0; i < nd && k + 2 < len; i++) {
    if (i > 0 && (nd - i) % 3 == 0) buf[k++] = ' ';
    buf[k++] = digits[i];
  }
  buf[k] = '\0';
  return buf;
}

/* Below this top particle speed (m/s) a run stopped by a cap is called
 * "all but still" rather than "still moving": 1 cm/s, a centimetre a second
 * being no motion a hazard map would show. */
#define LSPH_PLOT_MOVING 0.01

/* Why the run stopped, from /run's status and end_time and the last max
 * speed of /run/series: "at rest at 56 s", "stopped at the 150 s cap, still
 * moving at up to 2.5 m/s", ... */
void post_plot_stop_text(const post_run *run, char *buf, size_t len) {
  const char *st = run->run_status;
  double te = run->end_time;
  double v = run->max_speed && run->nseries ? run->max_speed[run->nseries - 1] : NAN;
  char moving[96] = "";
  if (isfinite(v) && v >= LSPH_PLOT_MOVING)
    snprintf(moving, sizeof moving, ", still moving at up to %.2g m/s", v);
  else if (isfinite(v))
    snprintf(moving, sizeof moving, ", all but still (fastest particle %.2g m/s)", v);
  else
    snprintf(moving, sizeof moving, " (no series: speed unknown)");
  if (!strcmp(st, "rest")) {
    char crit[64] = "";
    if (isfinite(run->rest_fraction))
      snprintf(crit, sizeof crit, "kinetic energy under %.3g%% of its peak",
               100.0 * run->rest_fraction);
    char fast[64] = "";
    if (isfinite(v) && v >= LSPH_PLOT_MOVING)
      snprintf(fast, sizeof fast, "%sfastest particle still %.2g m/s", *crit ? "; " : "", v);
    snprintf(buf, len, "at rest at %.3g s%s%s%s%s", te, *crit || *fast ? " (" : "", crit, fast,
             *crit || *fast ? ")" : "");
  }
  else if (!strcmp(st, "max-time"))
    snprintf(buf, len, "stopped at the %.3g s cap%s", isfinite(run->max_time) ? run->max_time : te,
             moving);
  else if (!strcmp(st, "completed"))
    snprintf(buf, len, "stopped at the end time asked for, %.3g s%s", te, moving);
  else if (!strcmp(st, "max-steps"))
    snprintf(buf, len, "stopped at the step cap at %.3g s%s", te, moving);
  else if (!strcmp(st, "checkpoint"))
    snprintf(buf, len, "interrupted at %.3g s (a checkpoint)%s", te, moving);
  else if (!*st)
    snprintf(buf, len, "the run file says not why it stopped (no /run status)");
  else
    snprintf(buf, len, "stopped by a guard at %.3g s: %.80s", te, st);
}

/* "deposit at t = 150 s: <why the run stopped>", or for a snapshot
 * (--at) the state's time and then the run's end. */
void post_plot_title_text(const post_run *run, const char *what, char *buf, size_t len) {
  char why[256];
  post_plot_stop_text(run, why, sizeof why);
  if (!strcmp(run->state_name, "final"))
    snprintf(buf, len, "%s at t = %.3g s, the run's end: %s", what, run->state_time, why);
  else
    snprintf(buf, len, "%s at t = %.3g s (%s; the run went on: %s)", what, run->state_time,
             run->state_name, why);
}

/* The CRS's name and its authority code when the WKT carries one. */
void post_plot_crs_text(const char *wkt, char *buf, size_t len) {
  if (!wkt || !*wkt) {
    snprintf(buf, len, "CRS: none in the run file");
    return;
  }
  OGRSpatialReferenceH h = OSRNewSpatialReference(NULL);
  char *w = (char *)wkt;
  if (!h || OSRImportFromWkt(h, &w) != OGRERR_NONE) {
    snprintf(buf, len, "CRS: unreadable WKT in the run file");
  } else {
    const char *name = OSRGetName(h);
    const char *an = OSRGetAuthorityName(h, NULL), *ac = OSRGetAuthorityCode(h, NULL);
    if (an && ac)
      snprintf(buf, len, "CRS: %s (%s:%s)", name ? name : "unnamed", an, ac);
    else
      snprintf(buf, len, "CRS: %s (no EPSG code in the file)", name ? name : "unnamed");
  }
  if (h) OSRDestroySpatialReference(h);
}

/* The direction travel is measured along, as an azimuth. */
void post_plot_travel_text(const post_run *run, char *buf, size_t len) {
  double dx = run->travel_dir[0], dy = run->travel_dir[1];
  if (!isfinite(dx) || !isfinite(dy) || (dx == 0.0 && dy == 0.0)) {
    snprintf(buf, len, "along the solver's travel direction (not recorded in this file)");
    return;
  }
  double az = atan2(dx, dy) * 180.0 / M_PI;
  if (az < 0) az += 360.0;
  static const char *names[] = {"N", "NE", "E", "SE", "S", "SW", "W", "NW"};
  snprintf(buf, len, "along azimuth %.0f° (%s, clockwise from grid north)",
           az, names[(int)floor(fmod(az + 22.5, 360.0) / 45.0) % 8]);
}


/* How far true north lies from grid north at (x, y), for the north arrow
 * of a north-up map: "true north 1.6° W" (the meridian convergence, from
 * the CRS through its geographic CRS); "" when the CRS cannot say. */
void post_plot_north_text(const char *wkt, double x, double y, char *buf, size_t len) {
  snprintf(buf, len, "%s", "");
  if (!wkt || !*wkt) return;
  OGRSpatialReferenceH crs = OSRNewSpatialReference(NULL), geo = NULL;
  OGRCoordinateTransformationH to = NULL, from = NULL;
  char *w = (char *)wkt;
  if (crs && OSRImportFromWkt(crs, &w) == OGRERR_NONE && OSRIsProjected(crs) &&
      (geo = OSRCloneGeogCS(crs))) {
    OSRSetAxisMappingStrategy(crs, OAMS_TRADITIONAL_GIS_ORDER);
    OSRSetAxisMappingStrategy(geo, OAMS_TRADITIONAL_GIS_ORDER);
    CPLPushErrorHandler(CPLQuietErrorHandler);
    to = OCTNewCoordinateTransformation(crs, geo);
    from = OCTNewCoordinateTransformation(geo, crs);
    double px[2] = {x, x}, py[2] = {y, y}, pz[2] = {0, 0};
    if (to && from && OCTTransform(to, 1, px, py, pz)) {
      px[1] = px[0];
      py[1] = py[0] + 0.01; /* 0.01 degree of latitude north */
      if (OCTTransform(from, 2, px, py, pz)) {
        /* true north's direction on the map, clockwise from grid north */
        double c = atan2(px[1] - px[0], py[1] - py[0]) * 180.0 / M_PI;
        if (isfinite(c) && fabs(c) >= 0.05)
          snprintf(buf, len, "true north %.1f° %s", fabs(c), c < 0 ? "W" : "E");
        else if (isfinite(c))
          snprintf(buf, len, "= true north");
      }
    }
    CPLPopErrorHandler();
  }
  if (to) OCTDestroyCoordinateTransformation(to);
  if (from) OCTDestroyCoordinateTransformation(from);
  if (geo) OSRDestroySpatialReference(geo);
  if (crs) OSRDestroySpatialReference(crs);
}
