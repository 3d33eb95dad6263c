/* lsph-run's options from the table of lsph/run_controls.h: defaults, the
 * getopt_long table, parsing, range checks, the rules between options and
 * the --help text. */
#define _GNU_SOURCE /* open_memstream */
#include "lsph/run_options.h"

#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/cli.h"
#include "lsph/hydrostatic.h" /* LSPH_GRAVITY, a default */
#include "lsph/text.h"

#define AT_C(member) (offsetof(lsph_run_options, c) + offsetof(lsph_solver_controls, member))
#define AT_O(member) offsetof(lsph_run_options, member)
#define ROW(at, kind, member, option, letter, meta, dflt, lo, hi, bounds, units, group, file,  \
            help)                                                                             \
  {option,          letter, LSPH_RC_##kind,      at,    #member, meta, (double)(dflt), lo, hi, \
   LSPH_RC_##bounds, units,  LSPH_RC_##group, LSPH_RC_##file, help},
#define ROW_C(kind, member, ...) ROW(AT_C(member), kind, member, __VA_ARGS__)
#define ROW_O(kind, member, ...) ROW(AT_O(member), kind, member, __VA_ARGS__)
static const lsph_run_control rows[] = {LSPH_RUN_CONTROLS(ROW_C, ROW_O)};
#define NROWS (sizeof rows / sizeof *rows)

/* an O row's member has its kind's type (C rows' members are made from it) */
#define TYPE_CHECK(kind, member, ...)                                                          \
  _Static_assert(_Generic(((lsph_run_options *)0)->member, LSPH_RC_TYPE_##kind: 1, default: 0), \
                 "lsph_run_options." #member " is not of kind " #kind);
#define NO_CHECK(...)
LSPH_RUN_CONTROLS(NO_CHECK, TYPE_CHECK)

const lsph_run_control *lsph_run_control_table(size_t *n) {
  *n = NROWS;
  return rows;
}

void lsph_solver_defaults(lsph_solver_controls *c) {
  memset(c, 0, sizeof *c);
#define DEFAULT(kind, member, option, letter, meta, dflt, ...) c->member = dflt;
#define NO_DEFAULT(...)
  LSPH_RUN_CONTROLS(DEFAULT, NO_DEFAULT)
#undef DEFAULT
#undef NO_DEFAULT
}

void lsph_run_options_init(lsph_run_options *o) {
  memset(o, 0, sizeof *o);
  lsph_solver_defaults(&o->c);
#define DEFAULT(kind, member, option, letter, meta, dflt, ...) o->member = dflt;
#define NO_DEFAULT(...)
  LSPH_RUN_CONTROLS(NO_DEFAULT, DEFAULT)
#undef DEFAULT
#undef NO_DEFAULT
}

int lsph_run_control_enum_name(const char *names, int v, char *out, size_t size) {
  const char *s = names;
  for (int k = 0; s; k++) {
    const char *bar = strchr(s, '|');
    size_t len = bar ? (size_t)(bar - s) : strlen(s);
    if (k == v) {
      snprintf(out, size, "%.*s", (int)len, s);
      return 0;
    }
    s = bar ? bar + 1 : NULL;
  }
  if (size) out[0] = 0;
  return -1;
}

static int takes_argument(int kind) {
  return kind == LSPH_RC_F64 || kind == LSPH_RC_INT || kind == LSPH_RC_LONG ||
         kind == LSPH_RC_ENUM || kind == LSPH_RC_STR;
}

static void *member_of(lsph_run_options *o, const lsph_run_control *r) {
  return (char *)o + r->offset;
}

/* the range check of a given value: "--NAME: VALUE is not in [A, B]", or
 * for a range open above, "must be positive" / "at least A" */
static int check_range(const lsph_run_control *r, double v, const char *text, lsph_error *e) {
  const int lo_closed = r->bounds == LSPH_RC_CC || r->bounds == LSPH_RC_CO;
  const int hi_closed = r->bounds == LSPH_RC_CC || r->bounds == LSPH_RC_OC;
  if (r->bounds == LSPH_RC_ANY) return LSPH_OK;
  if ((lo_closed ? v >= r->lo : v > r->lo) && (hi_closed ? v <= r->hi : v < r->hi))
    return LSPH_OK;
  char lo[32], range[80];
  lsph_text_g(r->lo, lo, sizeof lo);
  if (isinf(r->hi)) {
    if (!lo_closed && r->lo == 0) return lsph_fail(e, LSPH_EUSAGE, "--%s: must be positive", r->option);
    if (lo_closed && r->lo == 0)
      return lsph_fail(e, LSPH_EUSAGE, "--%s: must not be negative", r->option);
    return lsph_fail(e, LSPH_EUSAGE, "--%s: must be %s %s", r->option,
                     lo_closed ? "at least" : "above", lo);
  }
  lsph_text_range(r->lo, r->hi, lo_closed, hi_closed, range, sizeof range);
  const int units = r->units[0] && strcmp(r->units, "1");
  return lsph_fail(e, LSPH_EUSAGE, "--%s: %s%s%s is not in %s", r->option, text,
                   units ? " " : "", units ? r->units : "", range);
}

/* "'x' is not a, b or c" of an ENUM row */
static int enum_value(const lsph_run_control *r, const char *text, int *v, lsph_error *e) {
  char name[64], list[256] = "";
  int n = 0;
  while (!lsph_run_control_enum_name(r->meta, n, name, sizeof name)) {
    if (!strcmp(name, text)) {
      *v = n;
      return LSPH_OK;
    }
    n++;
  }
  for (int k = 0; k < n; k++) {
    lsph_run_control_enum_name(r->meta, k, name, sizeof name);
    size_t len = strlen(list);
    snprintf(list + len, sizeof list - len, "%s%s", k == 0 ? "" : k == n - 1 ? " or " : ", ",
             name);
  }
  return lsph_fail(e, LSPH_EUSAGE, "--%s: '%s' is not %s", r->option, text, list);
}

static int set_value(const lsph_run_control *r, const char *text, lsph_run_options *o,
                     lsph_error *e) {
  void *m = member_of(o, r);
  char name[80];
  snprintf(name, sizeof name, "--%s", r->option);
  switch (r->kind) {
    case LSPH_RC_F64: {
      double v;
      int rc = lsph_cli_number(name, text, &v, e);
      if (rc) return rc;
      *(double *)m = v;
      return check_range(r, v, text, e);
    }
    case LSPH_RC_INT:
    case LSPH_RC_LONG: {
      long v;
      int rc = lsph_cli_long(name, text, &v, e);
      if (rc) return rc;
      if (r->kind == LSPH_RC_INT && (v < INT_MIN || v > INT_MAX))
        return lsph_fail(e, LSPH_EUSAGE, "--%s: %s is too large", r->option, text);
      if (r->kind == LSPH_RC_INT) *(int *)m = (int)v;
      else *(long *)m = v;
      return check_range(r, (double)v, text, e);
    }
    case LSPH_RC_ENUM: return enum_value(r, text, (int *)m, e);
    case LSPH_RC_STR: *(const char **)m = text; return LSPH_OK;
    case LSPH_RC_FLAG: *(int *)m = !(int)r->dflt; return LSPH_OK;
    default: *(int *)m = 1; return LSPH_OK; /* the actions */
  }
}

static size_t row_at(size_t offset) {
  for (size_t i = 0; i < NROWS; i++)
    if (rows[i].offset == offset) return i;
  return NROWS; /* not reached: the offsets below are rows' */
}

/* The rules between options, after all were read. */
static int cross_checks(lsph_run_options *o, const int *given, lsph_error *e) {
  lsph_solver_controls *c = &o->c;
  /* the elasto-plastic model's artificial viscosity damps its elastic
   * waves (docs/solver.md, "Elasto-plastic") */
  if (c->rheology == LSPH_RHEO_ELASTOPLASTIC && !given[row_at(AT_C(alpha_pi))])
    c->alpha_pi = LSPH_EP_ALPHA;
  const int have_time = given[row_at(AT_C(end_time))];
  if (have_time && c->until_rest)
    return lsph_fail(e, LSPH_EUSAGE, "give --time or --until-rest, not both");
  if (!have_time && !c->until_rest && !c->max_steps)
    return lsph_fail(e, LSPH_EUSAGE, "give --time S, --until-rest or --max-steps N");
  if (o->target_error > 0 && !o->rq.dry_run)
    return lsph_fail(e, LSPH_EUSAGE, "--target-error: only with --dry-run");
  /* the resume rule: a resumed run takes the PHYSICS rows from its file
   * (sph_controls_resume), so none may be given */
  for (size_t i = 0; i < NROWS && o->rq.resume; i++)
    if (given[i] && rows[i].group == LSPH_RC_PHYSICS)
      return lsph_fail(e, LSPH_EUSAGE,
                       "--resume: the physics controls come from %s; drop the physics options",
                       o->rq.resume);
  return LSPH_OK;
}

int lsph_run_options_parse(int argc, char **argv, lsph_run_options *o, lsph_error *e) {
  lsph_run_options_init(o);
  struct option lopts[NROWS + 1];
  char shorts[2 * NROWS + 2];
  size_t nl = 0, ns = 0;
  shorts[ns++] = ':'; /* a missing value: ':' (lsph_cli_next) */
  for (size_t i = 0; i < NROWS; i++) {
    const lsph_run_control *r = &rows[i];
    if (!r->option) continue;
    const int arg = takes_argument(r->kind);
    lopts[nl++] = (struct option){r->option, arg ? required_argument : no_argument, NULL,
                                  r->letter ? r->letter : 256 + (int)i};
    if (r->letter) {
      shorts[ns++] = (char)r->letter;
      if (arg) shorts[ns++] = ':';
    }
  }
  lopts[nl] = (struct option){0, 0, 0, 0};
  shorts[ns] = 0;
  int given[NROWS];
  memset(given, 0, sizeof given);
  int ch, rc;
  const char *arg;
  opterr = 0;
  optind = 0; /* glibc: start afresh (a second parse in one process) */
  /* "unknown option '--x'", "unknown option '-x'", "option '--x' needs a value" */
  while (!(rc = lsph_cli_next(argc, argv, lopts, shorts, &ch, &arg, e)) && ch) {
    size_t i = NROWS;
    if (ch >= 256) i = (size_t)(ch - 256);
    else
      for (size_t k = 0; k < NROWS; k++)
        if (rows[k].option && rows[k].letter == ch) i = k;
    if (i == NROWS) return lsph_fail(e, LSPH_EUSAGE, "unknown option '-%c'", ch); /* not reached */
    rc = set_value(&rows[i], arg, o, e);
    if (rc) return rc;
    given[i] = 1;
    if (rows[i].kind >= LSPH_RC_HELP) return LSPH_OK;
  }
  if (rc) return rc;
  if ((rc = cross_checks(o, given, e))) return rc;
  if (optind < argc) o->rq.input = argv[optind++];
  if (optind < argc) return lsph_fail(e, LSPH_EUSAGE, "unexpected argument '%s'", argv[optind]);
  if (o->rq.resume && o->rq.input)
    return lsph_fail(e, LSPH_EUSAGE, "give IN or --resume FILE, not both");
  return LSPH_OK;
}

/* ---- --help ---- */

static const char *const group_title[] = {"Stopping and output", "Physics (defaults are the paper's)"};

static const char intro[] =
    "Usage: lsph-run [IN] [-o OUT] (--time S | --until-rest | --max-steps N) [options]\n"
    "Run the SPH landslide solver on a seeded file (from lsph-seed) and write the\n"
    "same file with /run added: controls, time series, snapshots, final state and,\n"
    "on a DEM, per-cell maxima. IN and OUT are files or '-' (stdin/stdout, the\n"
    "defaults when not a terminal). A file OUT gets an XDMF sidecar OUT.xmf.\n";

static const char outro[] =
    "\n"
    "Exit status: 0 done, 1 data or run-time error (blow-up: the last good state\n"
    "is kept in OUT), 2 usage error; with --target-error, 3 the file's spacing\n"
    "does not meet E, 4 E is below what the validation ladder reached.\n"
    "\n"
    "Example:\n"
    "  lsph-dem2bnd dem.tif -s 7.5 | lsph-seed --release src.geojson --thickness 25 \\\n"
    "    --material shuicheng.toml | lsph-run --until-rest -o run.h5 && lsph-post run.h5\n";

/* a row's text with %D (default), %R (range) and %% replaced, its lines
 * after the first indented to the text's column */
static void put_text(FILE *f, const lsph_run_control *r) {
  for (const char *s = r->help; *s; s++) {
    if (*s == '\n') {
      fprintf(f, "\n%23s", "");
    } else if (*s == '%' && s[1] == 'D') {
      char t[64];
      if (r->kind == LSPH_RC_ENUM) lsph_run_control_enum_name(r->meta, (int)r->dflt, t, sizeof t);
      else lsph_text_g(r->dflt, t, sizeof t);
      fputs(t, f);
      s++;
    } else if (*s == '%' && s[1] == 'R') {
      char range[80];
      const int lc = r->bounds == LSPH_RC_CC || r->bounds == LSPH_RC_CO;
      const int hc = r->bounds == LSPH_RC_CC || r->bounds == LSPH_RC_OC;
      lsph_text_range(r->lo, r->hi, lc, hc, range, sizeof range);
      fputs(range, f);
      s++;
    } else if (*s == '%' && s[1] == '%') {
      fputc('%', f);
      s++;
    } else {
      fputc(*s, f);
    }
  }
}

char *lsph_run_options_help(void) {
  char *text = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&text, &len);
  if (!f) return NULL;
  fputs(intro, f);
  for (int g = LSPH_RC_RUN; g <= LSPH_RC_PHYSICS; g++) {
    fprintf(f, "\n%s:\n", group_title[g]);
    for (size_t i = 0; i < NROWS; i++) {
      const lsph_run_control *r = &rows[i];
      if (r->group != g || !r->option || !r->help) continue;
      char head[128];
      int n = snprintf(head, sizeof head, "  ");
      if (r->letter) n += snprintf(head + n, sizeof head - n, "-%c, ", r->letter);
      n += snprintf(head + n, sizeof head - n, "--%s%s%s", r->option, r->meta[0] ? " " : "",
                    r->meta);
      if (!r->help[0]) { /* rows without text share one line: --help, --version */
        while (i + 1 < NROWS && rows[i + 1].group == g && rows[i + 1].option &&
               rows[i + 1].help && !rows[i + 1].help[0])
          n += snprintf(head + n, sizeof head - n, ", --%s", rows[++i].option);
        fprintf(f, "%s\n", head);
        continue;
      }
      if (n <= 22) fprintf(f, "%-22s ", head);
      else fprintf(f, "%s  ", head);
      put_text(f, r);
      fputc('\n', f);
    }
  }
  fputs(outro, f);
  if (fclose(f)) {
    free(text);
    return NULL;
  }
  return text;
}

char *lsph_run_options_list(void) {
  char *text = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&text, &len);
  if (!f) return NULL;
  for (size_t i = 0; i < NROWS; i++) {
    if (!rows[i].option) continue;
    fprintf(f, "--%s\n", rows[i].option);
    if (rows[i].letter) fprintf(f, "-%c\n", rows[i].letter);
  }
  if (fclose(f)) {
    free(text);
    return NULL;
  }
  return text;
}
