/* The tools' pictures through gnuplot (plotter.h). */
#include "plotter.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "plots_config.h"

static const char *const scripts[] = {"deposit.gp", "profile.gp",  "motion.gp",
                                      "energy.gp",  "probability.gp", "map_frame.gp"};

static int find_gnuplot(char *buf, size_t len, lsph_error *e) {
  const char *path = getenv("PATH");
  if (!path || !*path) path = "/usr/bin:/bin";
  const char *s = path;
  while (*s) {
    const char *colon = strchr(s, ':');
    size_t n = colon ? (size_t)(colon - s) : strlen(s);
    if (n == 0)
      snprintf(buf, len, "./gnuplot");
    else
      snprintf(buf, len, "%.*s/gnuplot", (int)n, s);
    struct stat sb;
    if (stat(buf, &sb) == 0 && S_ISREG(sb.st_mode) && access(buf, X_OK) == 0) return LSPH_OK;
    if (!colon) break;
    s = colon + 1;
  }
  buf[0] = '\0';
  return lsph_fail(e, LSPH_EDATA,
                   "gnuplot: not found on PATH (install gnuplot-nox, or leave out --plots)");
}

int tool_plotter_init(tool_plotter *pl, lsph_error *e) {
  memset(pl, 0, sizeof *pl);
  int st = find_gnuplot(pl->gnuplot, sizeof pl->gnuplot, e);
  if (st) return st;
  const char *env = getenv("LSPH_PLOT_SCRIPTS");
  char probe[4200];
  snprintf(probe, sizeof probe, "%s/deposit.gp", LSPH_PLOTS_INSTALL_DIR);
  const char *dir = env && *env                 ? env
                    : access(probe, R_OK) == 0 ? LSPH_PLOTS_INSTALL_DIR
                                               : LSPH_PLOTS_SOURCE_DIR;
  snprintf(pl->scripts, sizeof pl->scripts, "%s", dir);
  for (size_t i = 0; i < sizeof scripts / sizeof *scripts; i++) {
    snprintf(probe, sizeof probe, "%s/%s", pl->scripts, scripts[i]);
    if (access(probe, R_OK))
      return lsph_fail(e, LSPH_EDATA, "%s: plot script missing (set LSPH_PLOT_SCRIPTS?)",
                       probe);
  }
  return LSPH_OK;
}

int tool_plotter_draw(void *ctx, const lsph_plot_job *job, lsph_error *e) {
  const tool_plotter *pl = ctx;
  char script[4200];
  snprintf(script, sizeof script, "%s/%s", pl->scripts, job->script);
  int fd[2];
  if (pipe(fd)) return lsph_fail(e, LSPH_EIO, "gnuplot: cannot start: %s", strerror(errno));
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    return lsph_fail(e, LSPH_EIO, "gnuplot: cannot start: %s", strerror(errno));
  }
  if (pid == 0) {
    int null = open("/dev/null", O_RDONLY);
    if (null >= 0) dup2(null, STDIN_FILENO);
    dup2(fd[1], STDOUT_FILENO);
    dup2(fd[1], STDERR_FILENO);
    close(fd[0]);
    close(fd[1]);
    execl(pl->gnuplot, "gnuplot", "-e", job->assignments, script, (char *)NULL);
    _exit(127);
  }
  close(fd[1]);
  /* its output, kept up to 16 KiB (the first lines say what went wrong) */
  char log[16384];
  size_t n = 0;
  for (;;) {
    char chunk[4096];
    ssize_t k = read(fd[0], chunk, sizeof chunk);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) break;
    size_t take = (size_t)k < sizeof log - 1 - n ? (size_t)k : sizeof log - 1 - n;
    memcpy(log + n, chunk, take);
    n += take;
  }
  log[n] = '\0';
  close(fd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return LSPH_OK;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127 && n == 0)
    return lsph_fail(e, LSPH_EIO, "%s: cannot run", pl->gnuplot);
  /* the first line that says something */
  const char *line = "no message";
  for (char *s = log; *s;) {
    char *end = strchr(s, '\n');
    if (end) *end = '\0';
    if (s[strspn(s, " \t^")]) {
      line = s;
      break;
    }
    if (!end) break;
    s = end + 1;
  }
  return lsph_fail(e, LSPH_EIO, "%s: gnuplot failed: %s", script, line);
}
