/* lsph-run: the SPH solver stage. Reads a seeded file, runs it, writes the
 * same file plus /run (docs/solver.md). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lsph/run_options.h"
#include "tool_common.h"

static volatile sig_atomic_t stop_flag = 0;
static void on_signal(int sig) {
  (void)sig;
  stop_flag = 1;
}

int main(int argc, char **argv) {
  tool_init("run");
  lsph_run_options o;
  lsph_error e = {0};
  if (lsph_run_options_parse(argc, argv, &o, &e)) tool_usage_error("%s", e.msg);
  int info = tool_info(o.help, o.list_options, o.version, lsph_run_options_help,
                       lsph_run_options_list);
  if (info >= 0) return info;
  lsph_run_request *rq = &o.rq;
  if (!rq->resume) rq->input = tool_input(rq->input);
  if (!rq->dry_run) {
    rq->output = tool_output(rq->output);
    if (!rq->resume) tool_refuse_same_file(rq->input, rq->output);
  }
  char ckbuf[4096];
  if (!rq->checkpoint && rq->output && strcmp(rq->output, "-")) {
    snprintf(ckbuf, sizeof ckbuf, "%s.ckpt", rq->output);
    rq->checkpoint = ckbuf;
  }
  if (!rq->output) rq->output = "-";
  rq->stop = &stop_flag;
  rq->argc = argc;
  rq->argv = argv;
  rq->program = "lsph-run";
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, NULL);
  sigaction(SIGTERM, &sa, NULL);
  lsph_log lg = tool_log(o.quiet);
  lsph_run_summary sum;
  int rc = lsph_run_file(rq, &o.c, &lg, &sum, &e);
  tool_progress_done();
  if (rc == LSPH_OK && rq->dry_run) {
    int status = 0;
    char *text = lsph_run_dry_run_report(&sum, &o.c, o.target_error, &status);
    if (!text) return tool_report(lsph_fail(&e, LSPH_ENOMEM, "out of memory"), &e);
    fputs(text, stdout);
    free(text);
    return status;
  }
  return tool_report(rc, &e);
}
