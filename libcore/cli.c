/* The shared parts of the library's command-line parsers (lsph/cli.h). */
#include "lsph/cli.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int lsph_cli_number(const char *option, const char *text, double *v, lsph_error *e) {
  char *end = NULL;
  errno = 0;
  double x = strtod(text, &end);
  if (!text[0] || *end || errno || !isfinite(x))
    return lsph_fail(e, LSPH_EUSAGE, "%s: '%s' is not a number", option, text);
  *v = x;
  return LSPH_OK;
}

int lsph_cli_long(const char *option, const char *text, long *v, lsph_error *e) {
  char *end = NULL;
  errno = 0;
  long x = strtol(text, &end, 10);
  if (!text[0] || *end || errno)
    return lsph_fail(e, LSPH_EUSAGE, "%s: '%s' is not an integer", option, text);
  *v = x;
  return LSPH_OK;
}

int lsph_cli_numbers(const char *option, const char *text, double *v, int max, int *n,
                     lsph_error *e) {
  *n = 0;
  for (const char *s = text;;) {
    char *end = NULL;
    errno = 0;
    double x = strtod(s, &end);
    if (end == s || errno || !isfinite(x) || (*end && *end != ','))
      return lsph_fail(e, LSPH_EUSAGE, "%s: '%s' is not a comma-separated list of numbers",
                       option, text);
    if (*n == max)
      return lsph_fail(e, LSPH_EUSAGE, "%s: '%s' has more than %d numbers", option, text, max);
    v[(*n)++] = x;
    if (!*end) return LSPH_OK;
    s = end + 1;
  }
}

void lsph_cli_start(const lsph_cli_option *o, size_t n, struct option *lopts, char *shorts) {
  size_t ns = 0, nl = 0;
  shorts[ns++] = ':'; /* a missing value: ':' */
  for (size_t i = 0; i < n; i++) {
    if (o[i].name) /* not a letter alone */
      lopts[nl++] = (struct option){o[i].name, o[i].arg ? required_argument : no_argument, NULL,
                                    o[i].id};
    if (o[i].letter) {
      shorts[ns++] = (char)o[i].letter;
      if (o[i].arg) shorts[ns++] = ':';
    }
  }
  lopts[nl] = (struct option){0, 0, 0, 0};
  shorts[ns] = 0;
  opterr = 0;
  optind = 0; /* glibc: start afresh (a second parse in one process) */
}

int lsph_cli_next(int argc, char **argv, const struct option *lopts, const char *shorts, int *id,
                  const char **arg, lsph_error *e) {
  int ch = getopt_long(argc, argv, shorts, lopts, NULL);
  *id = 0;
  *arg = NULL;
  if (ch == -1) return LSPH_OK;
  if (ch == ':')
    return lsph_fail(e, LSPH_EUSAGE, "option '%s' needs a value", argv[optind - 1]);
  if (ch == '?') {
    if (optopt && optopt < 256) return lsph_fail(e, LSPH_EUSAGE, "unknown option '-%c'", optopt);
    return lsph_fail(e, LSPH_EUSAGE, "unknown option '%s'", argv[optind - 1]);
  }
  *id = ch;
  *arg = optarg;
  return LSPH_OK;
}

int lsph_cli_options(int argc, char **argv, const lsph_cli_option *o, size_t n,
                     lsph_cli_option_fn option, void *ctx, lsph_error *e) {
  struct option *lopts = malloc((n + 1) * sizeof *lopts);
  char *shorts = malloc(2 * n + 2);
  int rc = lopts && shorts ? LSPH_OK : lsph_fail(e, LSPH_ENOMEM, "options: out of memory");
  if (!rc) lsph_cli_start(o, n, lopts, shorts);
  int id = 0;
  const char *arg;
  while (!rc && !(rc = lsph_cli_next(argc, argv, lopts, shorts, &id, &arg, e)) && id)
    rc = option(ctx, id, arg, e);
  free(lopts);
  free(shorts);
  return rc;
}

char *lsph_cli_list(const lsph_cli_option *o, size_t n) {
  lsph_text t = {0};
  for (size_t i = 0; i < n; i++) {
    if (o[i].name) lsph_text_printf(&t, "--%s\n", o[i].name);
    if (o[i].letter) lsph_text_printf(&t, "-%c\n", o[i].letter);
  }
  return lsph_text_take(&t);
}

void lsph_cli_help_lines(lsph_text *t, const lsph_cli_option *o, size_t n, int column,
                         int indent) {
  size_t line = t->n; /* where the option's line starts */
  for (size_t i = 0; i < n; i++) {
    const int first = t->n == line; /* not joined to the row before */
    if (o[i].letter && !o[i].name) lsph_text_printf(t, "%s-%c", first ? "  " : "", o[i].letter);
    else if (o[i].letter)
      lsph_text_printf(t, "%s-%c, --%s", first ? "  " : "", o[i].letter, o[i].name);
    else lsph_text_printf(t, "%s--%s", first ? (indent ? "      " : "  ") : "", o[i].name);
    if (o[i].meta[0]) lsph_text_printf(t, " %s", o[i].meta);
    const char *s = o[i].help;
    if (!s) { /* the next row shares the line */
      lsph_text_printf(t, ", ");
      continue;
    }
    int head = (int)(t->n - line);
    if (!*s) lsph_text_printf(t, "\n");
    else if (*s == '\n') lsph_text_printf(t, "\n%*s", column, "");
    else if (head < column) lsph_text_printf(t, "%*s", column - head, "");
    else lsph_text_printf(t, "  ");
    if (*s == '\n') s++;
    while (*s) {
      size_t len = strcspn(s, "\n");
      lsph_text_printf(t, "%.*s\n", (int)len, s);
      if (!s[len]) break;
      s += len + 1;
      lsph_text_printf(t, "%*s", column, "");
    }
    line = t->n;
  }
}

char *lsph_cli_help(const char *intro, const lsph_cli_option *o, size_t n, int column,
                    int indent, const char *outro) {
  lsph_text t = {0};
  lsph_text_printf(&t, "%s", intro);
  lsph_cli_help_lines(&t, o, n, column, indent);
  lsph_text_printf(&t, "%s", outro);
  return lsph_text_take(&t);
}
