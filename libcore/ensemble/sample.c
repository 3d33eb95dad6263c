/* `sample`: the design, its table and the two back-ends (lsph/ensemble.h). */
#define _XOPEN_SOURCE 700
#include <errno.h>
#include <ftw.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ensemble_internal.h"
#include "lsph/material.h"
#include "lsph/text.h"

int lsph_member_width(long n) {
  int w = 1;
  for (long m = n - 1; m >= 10; m /= 10) w++;
  return w < 3 ? 3 : w;
}

/* The whole of a (small) file, malloc'd and NUL-terminated; NULL with errno. */
char *lsph_slurp(const char *path, size_t *len) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap + 1);
  size_t got;
  while (buf && (got = fread(buf + n, 1, cap - n, fp)) > 0) {
    n += got;
    if (n == cap) {
      char *b = realloc(buf, 2 * cap + 1);
      if (!b) {
        free(buf);
        buf = NULL;
        errno = ENOMEM;
        break;
      }
      buf = b;
      cap *= 2;
    }
  }
  int bad = ferror(fp);
  fclose(fp);
  if (buf && bad) {
    free(buf);
    errno = EIO;
    return NULL;
  }
  if (buf) buf[n] = '\0';
  if (len) *len = n;
  return buf;
}

/* Write text to path through a temporary beside it and a rename. */
int lsph_write_atomic(const char *path, const char *text, size_t len, int mode,
                      lsph_error *e) {
  char tmp[LSPH_PATH_LEN + 16];
  snprintf(tmp, sizeof tmp, "%s.tmp", path);
  FILE *fp = fopen(tmp, "wb");
  if (!fp) return lsph_fail(e, LSPH_EIO, "%s: %s", tmp, strerror(errno));
  int ok = fwrite(text, 1, len, fp) == len;
  ok = (fclose(fp) == 0) && ok;
  if (ok && mode) ok = chmod(tmp, (mode_t)mode) == 0;
  if (!ok || rename(tmp, path)) {
    int err = errno;
    unlink(tmp);
    return lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(err));
  }
  return LSPH_OK;
}

typedef lsph_text text; /* lsph/text.h */

static int rm_entry(const char *p, const struct stat *sb, int flag, struct FTW *f) {
  (void)sb;
  (void)f;
  return flag == FTW_DP ? rmdir(p) : unlink(p);
}

int lsph_remove_tree(const char *path, lsph_error *e) {
  struct stat st;
  if (lstat(path, &st)) return errno == ENOENT ? LSPH_OK : lsph_fail(e, LSPH_EIO, "%s: %s", path, strerror(errno));
  if (nftw(path, rm_entry, 16, FTW_DEPTH | FTW_PHYS))
    return lsph_fail(e, LSPH_EIO, "%s: cannot remove: %s", path, strerror(errno));
  return LSPH_OK;
}

int lsph_claim_study_dir(const char *arg, const char *study, const char *study_text,
                         int overwrite, const char *record, const char *const *remove,
                         char *dir, const lsph_log *lg, lsph_error *e) {
  char p[LSPH_PATH_LEN + 64], real[PATH_MAX];
  if (mkdir(arg, 0777) && errno != EEXIST) return lsph_fail(e, LSPH_EIO, "%s: %s", arg, strerror(errno));
  if (!realpath(arg, real) || strlen(real) >= LSPH_PATH_LEN)
    return lsph_fail(e, LSPH_EIO, "%s: %s", arg, strerror(errno));
  snprintf(dir, LSPH_PATH_LEN, "%s", real);
  snprintf(p, sizeof p, "%s/study.toml", dir);
  char *old = lsph_slurp(p, NULL);
  int same = old && !strcmp(old, study_text);
  free(old);
  snprintf(p, sizeof p, "%s/members", dir);
  int has_members = access(p, F_OK) == 0;
  snprintf(p, sizeof p, "%s/%s", dir, record);
  int has_record = access(p, F_OK) == 0;
  if (!(has_members || has_record) || same) return LSPH_OK;
  if (!overwrite)
    return lsph_fail(e, LSPH_EUSAGE, "%s: holds the members of another study file (not %s); "
                     "--overwrite replaces them", arg, study);
  int st;
  snprintf(p, sizeof p, "%s/members", dir);
  if ((st = lsph_remove_tree(p, e))) return st;
  for (; *remove; remove++) {
    snprintf(p, sizeof p, "%s/%s", dir, *remove);
    if ((st = lsph_remove_tree(p, e))) return st;
  }
  lsph_logf(lg, LSPH_LOG_WARN, "%s: members of another study removed", arg);
  return LSPH_OK;
}

/* Member i's value of input j as text (the table's cell). */
static void cell(const lsph_ensemble_input *in, double u, char *out, size_t len) {
  double v = lsph_ensemble_value(in, u);
  if (in->dist == LSPH_DIST_CHOICE) snprintf(out, len, "%s", in->choice_text[(int)v]);
  else snprintf(out, len, "%.17g", v);
}

/* '$' doubled for make. */
static void make_text(text *t, const char *s) {
  for (; *s; s++) lsph_text_printf(t, *s == '$' ? "$$" : "%c", *s);
}

/* A member's values as make variables: REL_id, TH_id, MAT_id (lsph-seed's
 * option of every material value: the input's, else the base's). */
static void member_values(text *mk, const char *id, const double *v, const lsph_material *base,
                          const char *release) {
  lsph_text_printf(mk, "REL_%s := %s\nTH_%s := %.17g\n", id, release, id, v[LSPH_PARAM_THICKNESS]);
  lsph_text_printf(mk, "MAT_%s := --material-name member%s", id, id);
  for (size_t k = 0; k < LSPH_MATERIAL_NVALUES; k++) {
    int p = lsph_study_material_param(k);
    lsph_text_printf(mk, " --%s %.17g", lsph_material_values()[k].option,
                     p >= 0 ? v[p] : lsph_material_get(base, k));
  }
  lsph_text_printf(mk, "\n");
}

/* The Makefile's settings: the programs, the scene, the options. */
static void makefile_head(text *mk, const lsph_study *s, const char *what, const char *study,
                          const char *programs, const char *dir, const char *post_options) {
  const char *cmd = strcmp(what, "study") ? "calibrate" : "sample";
  lsph_text_printf(mk,
          "# The members of the %s %s, generated by lsph-ensemble %s\n"
          "# (docs/ensembles.md); %s again rather than edit.\n"
          "#   make -C %s -j N          every member not yet done (a rerun redoes\n"
          "#                              only the missing and failed ones)\n"
          "#   make -C %s member-NNN    one member (what each Slurm task runs)\n"
          "# Each stage writes a temporary and renames it when it succeeded; a\n"
          "# stage that fails writes members/NNN/failed (its name and exit status)\n"
          "# and its messages are in members/NNN/log.\n",
          what, study, cmd, cmd, dir, dir);
  lsph_text_printf(mk, "LSPH ?= ");
  make_text(mk, programs ? programs : "");
  lsph_text_printf(mk, "\nSHELL := /bin/bash\nMAKEFLAGS += --keep-going\n"
               "export OMP_NUM_THREADS := %d\nexport OMP_WAIT_POLICY ?= passive\n", s->threads);
  lsph_text_printf(mk, "DEM := %s\nSPACING := %.17g\nDEM2BND_OPTIONS := ", s->dem, s->spacing);
  if (s->crs[0]) lsph_text_printf(mk, "--t_srs %s ", s->crs);
  make_text(mk, s->dem2bnd_options);
  lsph_text_printf(mk, "\nSEED_OPTIONS := ");
  make_text(mk, s->seed_options);
  lsph_text_printf(mk, "\nRUN_OPTIONS := ");
  make_text(mk, s->run_options);
  lsph_text_printf(mk, " -j %d\n", s->threads);
  if (post_options) {
    lsph_text_printf(mk, "POST_OPTIONS := ");
    make_text(mk, post_options);
    lsph_text_printf(mk, "\n");
  }
}

/* The targets and one rule a stage (MEMBERS and the values defined above). */
static void makefile_rules(text *mk, const lsph_study *s, int post_options) {
  lsph_text_printf(mk,
          "\n.PHONY: all $(MEMBERS:%%=member-%%)\n.DELETE_ON_ERROR:\n.SECONDARY:\n"
          "all: $(MEMBERS:%%=members/%%/done)\n"
          "$(MEMBERS:%%=member-%%): member-%%: members/%%/done ;\n");
  lsph_text_printf(mk,
          "\n# stage NAME,COMMAND: COMMAND writes $@.tmp, renamed to $@ when it succeeds\n"
          "stage = { $(2); } 2>> $(@D)/log && mv -f $@.tmp $@ || { rc=$$?; rm -rf $@.tmp; "
          "echo \"$(1): exit $$rc\" > $(@D)/failed; exit 1; }\n\n"
          "members/%%/terrain.h5:\n"
          "\t@mkdir -p $(@D) && rm -f $(@D)/failed && echo \"member $*\" > $(@D)/log\n"
          "\t@$(call stage,dem2bnd,$(LSPH)lsph-dem2bnd $(DEM) -s $(SPACING) $(DEM2BND_OPTIONS)%s "
          "-q -o $@.tmp)\n\n"
          "members/%%/seeded.h5: members/%%/terrain.h5\n"
          "\t@rm -f $(@D)/failed\n"
          "\t@$(call stage,seed,$(LSPH)lsph-seed $< --release $(REL_$*) --thickness $(TH_$*) "
          "$(MAT_$*) $(SEED_OPTIONS) -q -o $@.tmp)\n\n"
          "members/%%/run.h5: members/%%/seeded.h5\n"
          "\t@rm -f $(@D)/failed\n"
          "\t@$(call stage,run,$(LSPH)lsph-run $< $(RUN_OPTIONS) -q -o $@.tmp)\n"
          "\t@if [ -f $@.tmp.xmf ]; then sed 's|$(@F).tmp|$(@F)|g' $@.tmp.xmf > $@.xmf && "
          "rm -f $@.tmp.xmf; fi\n\n"
          "members/%%/done: members/%%/run.h5\n"
          "\t@rm -rf $(@D)/failed $(@D)/rasters $(@D)/rasters.tmp\n"
          "\t@$(call stage,post,$(LSPH)lsph-post $< -q%s --rasters $(@D)/rasters.tmp > "
          "$(@D)/summary.tsv && mv $(@D)/rasters.tmp $(@D)/rasters && echo ok > $@.tmp)\n"
          "\t@echo \"member $*: done\"\n",
          s->reach ? " --reach $(REL_$*) --reach-thickness $(TH_$*)" : "",
          post_options ? " $(POST_OPTIONS)" : "");
}

/* The Makefile: the members' values, then one rule a stage. */
static void makefile(text *mk, const lsph_study *s, const lsph_sample_options *o,
                     const char *dir, const double *u, int w) {
  size_t n = (size_t)s->members;
  int k = s->ninputs;
  makefile_head(mk, s, "study", o->study, o->programs, dir, NULL);
  lsph_text_printf(mk, "MEMBERS :=");
  for (size_t i = 0; i < n; i++) lsph_text_printf(mk, " %0*zu", w, i);
  lsph_text_printf(mk, "\n\n# each member's values: samples.csv's row (release, thickness, material)\n");
  for (size_t i = 0; i < n; i++) {
    double v[LSPH_NPARAMS];
    lsph_study_values(s, v);
    const char *release = s->release;
    for (int j = 0; j < k; j++) {
      const lsph_ensemble_input *in = &s->input[j];
      double x = lsph_ensemble_value(in, u[i * (size_t)k + (size_t)j]);
      if (in->param == LSPH_PARAM_RELEASE) release = in->choice_text[(int)x];
      else v[in->param] = in->dist == LSPH_DIST_CHOICE ? in->choice_value[(int)x] : x;
    }
    char id[32];
    snprintf(id, sizeof id, "%0*zu", w, i);
    member_values(mk, id, v, &s->base_material, release);
  }
  makefile_rules(mk, s, 0);
}

char *lsph_calibration_makefile(const lsph_study *s, const char *programs, const char *dir,
                                const char *post_options, size_t *len) {
  text mk = {0};
  makefile_head(&mk, s, "calibration", s->path, programs, dir, post_options);
  lsph_text_printf(&mk, "# each evaluation's values: members/NNN/values.mk, written by lsph-ensemble\n"
               "# calibrate before it runs the member\n"
               "VALUES := $(wildcard members/*/values.mk)\n"
               "MEMBERS := $(patsubst members/%%/values.mk,%%,$(VALUES))\n"
               "include $(VALUES)\n");
  makefile_rules(&mk, s, post_options != NULL);
  if (mk.failed) {
    lsph_text_free(&mk);
    return NULL;
  }
  *len = mk.n;
  return mk.s;
}

char *lsph_member_values_text(const char *id, const double *v, const lsph_material *base,
                              const char *release, size_t *len) {
  text mk = {0};
  member_values(&mk, id, v, base, release);
  if (mk.failed) {
    lsph_text_free(&mk);
    return NULL;
  }
  *len = mk.n;
  return mk.s;
}

/* The Slurm job array: one task a member, each its Makefile target. */
static void slurm_script(text *sl, const lsph_study *s, const lsph_sample_options *o,
                         const char *dir, int w) {
  size_t n = (size_t)s->members;
  lsph_text_printf(sl,
          "#!/bin/bash\n"
          "# The members of the study %s as a Slurm job array, one task per\n"
          "# member, each running that member's Makefile target (the same layout\n"
          "# as make -C DIR -j N). Generated by lsph-ensemble sample.\n"
          "#   sbatch %s/slurm.sh\n"
          "#SBATCH --job-name=lsph-ensemble\n"
          "#SBATCH --array=0-%zu\n"
          "#SBATCH --ntasks=1\n"
          "#SBATCH --cpus-per-task=%d\n"
          "#SBATCH --time=%s\n"
          "#SBATCH --mem=%s\n"
          "#SBATCH --output=%s/slurm/%%A_%%a.out\n",
          o->study, dir, n - 1, s->slurm_cpus, s->slurm_time, s->slurm_mem, dir);
  if (s->slurm_partition[0]) lsph_text_printf(sl, "#SBATCH --partition=%s\n", s->slurm_partition);
  if (s->slurm_account[0]) lsph_text_printf(sl, "#SBATCH --account=%s\n", s->slurm_account);
  lsph_text_printf(sl, "set -u\nid=$(printf '%%0%dd' \"$SLURM_ARRAY_TASK_ID\")\n"
               "exec make --no-print-directory -C %s \"member-$id\"\n", w, dir);

}

int lsph_ensemble_sample(const lsph_sample_options *o, const lsph_log *lg, lsph_error *e) {
  lsph_study s;
  int st = lsph_study_read(o->study, &s, e);
  if (st) return st;
  if (s.members < 1) /* a calibration study may leave it out */
    return lsph_fail(e, LSPH_EDATA, "%s: [study] members: not given (a [calibration] study is "
                     "run by lsph-ensemble calibrate)", o->study);
  size_t slen;
  char *study_text = lsph_slurp(o->study, &slen);
  if (!study_text) return lsph_fail(e, LSPH_EIO, "%s: %s", o->study, strerror(errno));
  char p[LSPH_PATH_LEN + 64], dir[LSPH_PATH_LEN];
  double *u = NULL;
  text csv = {0}, mk = {0}, sl = {0};
  /* the folder: new, this study's, or (with overwrite) another's */
  static const char *const sample_remove[] = {"products", NULL};
  if ((st = lsph_claim_study_dir(o->dir, o->study, study_text, o->overwrite, "samples.csv",
                                 sample_remove, dir, lg, e)))
    goto done;
  snprintf(p, sizeof p, "%s/slurm", dir);
  if (mkdir(p, 0777) && errno != EEXIST) {
    st = lsph_fail(e, LSPH_EIO, "%s: %s", p, strerror(errno));
    goto done;
  }

  size_t n = (size_t)s.members;
  int k = s.ninputs;
  u = malloc(n * (size_t)(k ? k : 1) * sizeof *u);
  if (!u) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->study);
    goto done;
  }
  st = s.saltelli ? lsph_saltelli((size_t)s.base, k, s.seed, u, e) : lsph_lhs(n, k, s.seed, u, e);
  if (st) goto done;
  int w = lsph_member_width(s.members);

  /* samples.csv */
  lsph_text_printf(&csv, "member");
  for (int j = 0; j < k; j++) lsph_text_printf(&csv, ",%s", lsph_param_name(s.input[j].param));
  lsph_text_printf(&csv, "\n");
  for (size_t i = 0; i < n; i++) {
    lsph_text_printf(&csv, "%0*zu", w, i);
    for (int j = 0; j < k; j++) {
      char c[LSPH_PATH_LEN];
      cell(&s.input[j], u[i * (size_t)k + (size_t)j], c, sizeof c);
      lsph_text_printf(&csv, ",%s", c);
    }
    lsph_text_printf(&csv, "\n");
  }

  makefile(&mk, &s, o, dir, u, w);
  slurm_script(&sl, &s, o, dir, w);

  if (csv.failed || mk.failed || sl.failed) {
    st = lsph_fail(e, LSPH_ENOMEM, "%s: out of memory", o->study);
    goto done;
  }
  snprintf(p, sizeof p, "%s/study.toml", dir);
  if ((st = lsph_write_atomic(p, study_text, slen, 0, e))) goto done;
  snprintf(p, sizeof p, "%s/samples.csv", dir);
  if ((st = lsph_write_atomic(p, csv.s, csv.n, 0, e))) goto done;
  snprintf(p, sizeof p, "%s/Makefile", dir);
  if ((st = lsph_write_atomic(p, mk.s, mk.n, 0, e))) goto done;
  snprintf(p, sizeof p, "%s/slurm.sh", dir);
  if ((st = lsph_write_atomic(p, sl.s, sl.n, 0755, e))) goto done;
  lsph_logf(lg, LSPH_LOG_INFO, "%ld members of %d inputs (%s, seed %llu) in %s", s.members, k,
            s.saltelli ? "Saltelli design" : "Latin hypercube", (unsigned long long)s.seed, dir);
done:
  free(study_text);
  free(u);
  lsph_text_free(&csv);
  lsph_text_free(&mk);
  lsph_text_free(&sl);
  return st;
}
