/* The TOML subset of lsph's input files (lsph/keyvalue.h). */
#include "lsph/keyvalue.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static char *trim(char *s) {
  while (isspace((unsigned char)*s)) s++;
  char *t = s + strlen(s);
  while (t > s && isspace((unsigned char)t[-1])) *--t = '\0';
  return s;
}

/* Strip a trailing comment that is not inside quotes. */
static void strip_comment(char *s) {
  int quoted = 0;
  for (char *c = s; *c; c++) {
    if (*c == '"') quoted = !quoted;
    if (*c == '#' && !quoted) {
      *c = '\0';
      return;
    }
  }
}

static void printable(char *s) {
  for (char *c = s; *c; c++)
    if (!isprint((unsigned char)*c)) *c = '?';
}

int lsph_kv_next(FILE *fp, const char *path, lsph_kv_line *ln, lsph_error *e) {
  for (;;) {
    ln->eof = 0;
    if (!fgets(ln->buf, sizeof ln->buf, fp)) {
      ln->eof = 1;
      return ferror(fp) ? lsph_fail(e, LSPH_EIO, "%s: read failed", path) : LSPH_OK;
    }
    ln->line++;
    size_t len = strlen(ln->buf);
    if (len == sizeof ln->buf - 1 && ln->buf[len - 1] != '\n' && !feof(fp))
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: longer than %zu characters", path,
                       ln->line, sizeof ln->buf - 2);
    strip_comment(ln->buf);
    char *s = trim(ln->buf);
    if (!*s) continue;
    ln->header = 0;
    ln->key = ln->value = NULL;
    if (*s == '[') {
      char *t = s + strlen(s) - 1;
      while (*s == '[') s++;
      while (t > s && *t == ']') *t-- = '\0';
      s = trim(s);
      printable(s);
      if (!*s || strlen(s) >= sizeof ln->table || strchr(s, ']') || strchr(s, '['))
        return lsph_fail(e, LSPH_EDATA, "%s: line %ld: bad table header", path, ln->line);
      snprintf(ln->table, sizeof ln->table, "%s", s);
      ln->header = 1;
      return LSPH_OK;
    }
    char *eq = strchr(s, '=');
    if (!eq)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: expected 'key = value'", path, ln->line);
    *eq = '\0';
    ln->key = trim(s);
    ln->value = trim(eq + 1);
    printable(ln->key);
    printable(ln->value);
    return LSPH_OK;
  }
}

int lsph_kv_number(const lsph_kv_line *ln, const char *path, double *v, lsph_error *e) {
  char *end;
  errno = 0;
  double x = strtod(ln->value, &end);
  if (!*ln->value || *end || errno || !isfinite(x))
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: %.60s: '%.40s' is not a number", path,
                     ln->line, ln->key, ln->value);
  *v = x;
  return LSPH_OK;
}

/* Remove the quotes of "s" in place; 1 when it was quoted, 0 when bare, -1
 * when a quote is unbalanced. */
static int unquote(char **s) {
  size_t n = strlen(*s);
  if (n >= 2 && (*s)[0] == '"' && (*s)[n - 1] == '"') {
    (*s)[n - 1] = '\0';
    (*s)++;
    return strchr(*s, '"') ? -1 : 1;
  }
  return strchr(*s, '"') ? -1 : 0;
}

int lsph_kv_string(const lsph_kv_line *ln, const char *path, int bare_ok, char *out,
                   size_t len, lsph_error *e) {
  char tmp[sizeof ln->buf];
  snprintf(tmp, sizeof tmp, "%s", ln->value);
  char *s = tmp;
  int q = unquote(&s);
  if (q < 0 || (!q && !bare_ok))
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: %.60s: expected a \"quoted string\"",
                     path, ln->line, ln->key);
  if (strlen(s) >= len)
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: %.60s: longer than %zu characters",
                     path, ln->line, ln->key, len - 1);
  snprintf(out, len, "%s", s);
  return LSPH_OK;
}

int lsph_kv_array(lsph_kv_line *ln, const char *path, char **items, int max, int *n,
                  int *quoted, lsph_error *e) {
  char *s = ln->value;
  size_t len = strlen(s);
  *n = 0;
  *quoted = 0;
  if (len < 2 || s[0] != '[' || s[len - 1] != ']')
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: %.60s: expected a one-line array [...]",
                     path, ln->line, ln->key);
  s[len - 1] = '\0';
  s = trim(s + 1);
  if (!*s) return LSPH_OK;
  int nq = 0;
  for (;;) {
    char *comma = NULL;
    int inq = 0;
    for (char *c = s; *c; c++) {
      if (*c == '"') inq = !inq;
      if (*c == ',' && !inq) {
        comma = c;
        break;
      }
    }
    if (comma) *comma = '\0';
    char *item = trim(s);
    if (!*item && comma && !*trim(comma + 1)) break; /* a trailing comma */
    int q = unquote(&item);
    if (!*item && !q)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: %.60s: an empty array item", path,
                       ln->line, ln->key);
    if (q < 0)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: %.60s: unbalanced quotes", path,
                       ln->line, ln->key);
    if (*n >= max)
      return lsph_fail(e, LSPH_EDATA, "%s: line %ld: %.60s: more than %d items", path,
                       ln->line, ln->key, max);
    items[(*n)++] = item;
    nq += q;
    if (!comma) break;
    s = comma + 1;
  }
  if (nq && nq != *n)
    return lsph_fail(e, LSPH_EDATA, "%s: line %ld: %.60s: mixes strings and numbers", path,
                     ln->line, ln->key);
  *quoted = nq > 0;
  return LSPH_OK;
}
