#include "make_member.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

void tool_programs_dir(const char *argv0, char *out, size_t len) {
  char exe[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
  } else if (!realpath(argv0, exe)) {
    out[0] = '\0';
    return;
  }
  char *slash = strrchr(exe, '/');
  if (slash) slash[1] = '\0';
  snprintf(out, len, "%s", slash ? exe : "");
}

int tool_make_member(void *user, const char *dir, const char *id, lsph_error *e) {
  int quiet = *(const int *)user;
  char target[64];
  snprintf(target, sizeof target, "member-%s", id);
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) return lsph_fail(e, LSPH_EIO, "make: cannot fork: %s", strerror(errno));
  if (pid == 0) {
    int fd = quiet ? open("/dev/null", O_WRONLY) : dup(2);
    if (fd >= 0) {
      dup2(fd, 1);
      if (quiet) dup2(fd, 2);
      close(fd);
    }
    execlp("make", "make", "--no-print-directory", "-s", "-C", dir, target, (char *)NULL);
    _exit(127);
  }
  int status;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return lsph_fail(e, LSPH_EIO, "make: %s", strerror(errno));
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM))
    return lsph_fail(e, LSPH_EINTR, "make -C %s %s: interrupted", dir, target);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    return lsph_fail(e, LSPH_EIO, "make -C %s %s: make could not be run (is it installed?)",
                     dir, target);
  return LSPH_OK;
}
