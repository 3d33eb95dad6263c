/* The dry run's estimate (docs/performance.md, "Memory" and "Wall-time
 * estimate"): the peak resident memory of the run and its steps and wall
 * time, measured on the loaded sim (lsph_run_file with dry_run). */
#include <math.h>
#include <stdio.h>
#include <unistd.h>

#include "run_ctx.h"
#include "state.h"

/* Resident bytes now (/proc/self/statm), 0 when it cannot be read. */
static double resident_now(void) {
  FILE *f = fopen("/proc/self/statm", "r");
  long size = 0, res = 0;
  if (!f) return 0;
  if (fscanf(f, "%ld %ld", &size, &res) != 2) res = 0;
  fclose(f);
  return (double)res * (double)sysconf(_SC_PAGESIZE);
}

/* The peak resident memory of the run (docs/performance.md, "Memory"):
 * the process as it was before the file (libraries, HDF5) and the largest
 * of three moments. At the load the image is held once by HDF5's core
 * driver while the scene's copies (lsph_fluid, lsph_boundary) are read and
 * the sim is built from them (opening it holds the image twice, before the
 * sim). In the step loop the sim's pages (lsph_sim_memory), the input's
 * image and the maxima's grids are held. At the save the sim has been freed
 * and the output's image is held twice (lsph_file_save serialises a copy): the
 * input's, every snapshot and the final state (a fluid record each with
 * its absolute position, and the stress of the elasto-plastic model), the
 * checkpoint's columns, the sidecar's ids and boundary positions
 * (/run/xdmf) and the maxima's four grids, beside the maxima's five grids
 * in memory. */
static void dry_run_memory(run_ctx *r) {
  lsph_run_summary *sum = r->sum;
  const lsph_sim *s = r->s;
  const double nf = (double)sum->fluid, nb = (double)sum->boundary;
  const double image = (double)lsph_file_loaded_bytes(r->f);
  const double sim = (double)lsph_sim_memory(s, 1);
  const double copies = nf * (double)lsph_fluid_bytes_per_particle() +
                        nb * (double)lsph_boundary_bytes_per_particle();
  double load = image + copies + sim, open = 2 * image;
  if (open > load) load = open;
  /* the run's output: snapshots at 0, every, 2 every .. to the end, the
   * final state, the checkpoint (its columns of doubles, id and the lists'
   * reference positions) */
  double snaps = r->c.snapshot_every > 0 && r->end > 0 ? floor(r->end / r->c.snapshot_every) + 1
                                                       : 0;
  double record = (double)lsph_fluid_bytes_per_particle() + 3 * 8.0 + (s->plastic ? 7.0 * 8 : 0.0);
  int columns = 0;
  const int ck_mask = SPH_CK_STATE | (r->c.integrator == LSPH_INTEGRATOR_PEC ? SPH_CK_LAGGED : 0) |
                      (r->c.freeze_speed > 0 ? SPH_CK_REST : 0);
#define CK_SCALAR(type, name, n_, model, kept, ck, col, units, desc)                            \
  if (((ck) & ck_mask) && (model == SPH_ALL || s->plastic)) columns += 1;
#define CK_VECTOR(type, name, n_, model, kept, ck, col, units, desc)                            \
  if (((ck) & ck_mask) && (model == SPH_ALL || s->plastic)) columns += n_;
  SPH_FLUID_SCALARS(CK_SCALAR)
  SPH_FLUID_VECTORS(CK_VECTOR)
#undef CK_SCALAR
#undef CK_VECTOR
  double grid = r->max.on ? (double)r->max.elev.nx * (double)r->max.elev.ny * 8.0 : 0.0;
  double out = image + (snaps + 1) * nf * record + nf * 8.0 * (columns + 1 + 3) +
               (nf * 8.0 + nb * 4 * 8.0) + 4 * grid;
  /* the save: the sim freed before it (solver.c, release_sim) */
  double end = 2 * out + 5 * grid;
  /* the step loop: the input's image, the maxima and the sim */
  double loop = image + 5 * grid + sim;
  /* the rest of the process: what it holds now (libraries, HDF5 and the
   * OpenMP threads once started, the image, the maxima and the sim's
   * pages written so far) less what is counted; the RSS at the start if
   * that is larger (or none can be read) */
  double base = r->base_rss, now = resident_now();
  double other = now - (double)lsph_sim_memory(s, 2) - ceil(image / 1048576.0) * 1048576.0 -
                 5 * grid;
  if (other > base) base = other;
  sum->memory_base = base;
  const int when = end > load && end > loop ? 2 : loop > load ? 1 : 0;
  const double peak = when == 2 ? end : when == 1 ? loop : load;
  sum->memory_when = when;
  sum->memory_sim = when == 2 ? 0.0 : sim;
  sum->memory_file = peak - sum->memory_sim;
  sum->memory_bytes = sum->memory_base + peak;
  /* a short run: the fluid's boundary lists as the first build wrote them */
  sum->memory_short = sum->memory_base +
                      (when == 2 ? end : peak - sim + (double)lsph_sim_memory(s, 2));
}

/* The dry run: the memory the run takes, and its steps and wall time from
 * the first time step and the time of an evaluation. */
void sph_run_dry_run(run_ctx *r, lsph_error *e) {
  lsph_sim *s = r->s;
  lsph_run_summary *sum = r->sum;
  dry_run_memory(r);
  /* the time of a step as the run's loop takes it (the statistics, then
   * the step: evaluations, guards, integration), from real steps of this
   * sim, which the dry run then drops: the first, which sorts the fluid
   * into cell order and rebuilds the lists (every reorder_every steps),
   * and the ones after it for 0.3 s (2 at least, 19 at most), which rebuild
   * only when the fluid has moved skin/2; a step is then the mean over a
   * reorder cycle (docs/performance.md, "Wall-time estimate") */
  lsph_error se = {0};
  lsph_sim_stats st;
  double t0 = wall_now();
  int ok = lsph_sim_stats_get(s, &st, &se) == LSPH_OK && lsph_sim_step(s, &se) == LSPH_OK;
  double first = wall_now() - t0, rest = 0;
  int reps = 0;
  t0 = wall_now();
  while (ok && reps < r->c.reorder_every - 1 && (reps < 2 || wall_now() - t0 < 0.3)) {
    ok = lsph_sim_stats_get(s, &st, &se) == LSPH_OK && lsph_sim_step(s, &se) == LSPH_OK;
    reps++;
  }
  rest = wall_now() - t0;
  const int cycle = r->c.reorder_every > 0 ? r->c.reorder_every : 20;
  double per_step = reps ? (first + (cycle - 1) * rest / reps) / cycle : first;
  sum->est_step_first = first;
  sum->est_step_rest = reps ? rest / reps : 0;
  double end = r->end;
  sum->est_steps = end / r->st.dt;
  if (r->c.max_steps > 0 && (end <= 0 || sum->est_steps > (double)r->c.max_steps)) {
    sum->est_steps = (double)r->c.max_steps;
    end = sum->est_steps * r->st.dt;
  }
  sum->est_seconds = sum->est_steps * per_step;
  sum->end_time = end;
}
