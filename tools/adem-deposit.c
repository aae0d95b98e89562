/*
 * adem-deposit -- build an adhesive packing by deposition (doc/model.md §8),
 * measure it (doc/model.md §9), and write it to HDF5 with an XDMF sidecar
 * (the result file, tools/result.h).
 *
 * With no arguments it runs the Table S2 case: N = 1000 spheres of
 * r_p = 1 um, U0 = 0.5 m/s, w = 30 mJ/m^2, L = 20 r_p, H = 4 L.  Every
 * parameter can be set in a configuration file (-c FILE) and overridden on
 * the command line as key=value; --print-config prints the resolved
 * configuration in the file format, so any run can be repeated exactly.
 *
 * The order of work is chosen so that nothing is lost: every argument is
 * parsed and the whole run validated (the library refuses impossible
 * combinations), then the output location is checked, and only then does
 * the simulation start.  Results are written to temporary names and
 * renamed when complete.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <hdf5.h>

#include <adem/adem.h>

#include "cli.h"
#include "config.h"
#include "deposit_setup.h"
#include "json.h"
#include "result.h"

static volatile sig_atomic_t interrupted = 0;

static void on_signal(int sig)
{
  interrupted = sig;
}

/* ---------------------------------------------------------------- */
/* Progress                                                         */
/* ---------------------------------------------------------------- */

static double wall_clock(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void print_progress(const adem_deposit *dep, double elapsed)
{
  adem_deposit_progress p = adem_deposit_get_progress(dep);
  const adem_deposit_def *d = adem_deposit_get_def(dep);
  adem_world_stats s = adem_world_get_stats(adem_deposit_world_const(dep));
  double expected = (double)d->N * d->release_interval + d->H / d->U0;
  double eta = p.time > 0 ? elapsed * (expected / p.time - 1.0) : 0;
  fprintf(stderr, "\r  released %lu/%lu  t = %.3e s  contacts %lu  wall %.0f s"
                  "  ETA %.0f s   ",
          (unsigned long)p.released, (unsigned long)d->N, p.time,
          (unsigned long)(s.contacts + s.wall_contacts), elapsed,
          eta > 0 ? eta : 0);
  fflush(stderr);
}

/* ---------------------------------------------------------------- */
/* Analysis                                                         */
/* ---------------------------------------------------------------- */

typedef struct {
  size_t n_contacts;             /* all contacts in contact, wall included */
  size_t *ci, *cj;
  double *F_n, *delta;
  size_t *Z_each;                /* per particle */
  size_t Z_hist[RESULT_Z_BINS];  /* P(Z) as counts: Z = 0 ... RESULT_Z_BINS - 2,
                                    and Z >= RESULT_Z_BINS - 1 together */
  adem_packing_slab slab;
  double phi;
  adem_packing_coordination_stats zstats;
  double phi_bed, Z_bed;         /* over the whole bed: from the substrate to
                                    the highest sphere's top, every sphere */
  int slab_ok;                   /* 0: the bed is too thin for a bulk slab */
  char slab_note[ADEM_ERROR_MESSAGE_SIZE];
} analysis;

static void analysis_free(analysis *a)
{
  free(a->ci);
  free(a->cj);
  free(a->F_n);
  free(a->delta);
  free(a->Z_each);
}

/* [doc:whole-bed] */
/*
 * phi and Z of the whole bed, not of the bulk slab: every sphere, in the
 * layer from the substrate to the top of the highest one.  Both include
 * the substrate's layering and the loose top that the slab leaves out.
 */
static void whole_bed(const adem_world_view *view, const adem_packing_box *box,
                      const adem_packing_contacts *contacts, analysis *a)
{
  adem_packing_slab bed;
  adem_packing_coordination_stats stats;
  size_t i;
  a->phi_bed = a->Z_bed = NAN;
  if (view->n == 0)
    return;
  bed.z_lo = box->z_wall;
  bed.z_hi = view->x[2][0] + view->r[0];
  for (i = 1; i < view->n; i++)
    bed.z_hi = fmax(bed.z_hi, view->x[2][i] + view->r[i]);
  if (adem_packing_slab_volume_fraction(view->n, view->x[2], view->r, box, &bed,
                                        &a->phi_bed, NULL) != ADEM_OK)
    a->phi_bed = NAN;
  if (adem_packing_coordination(view->n, view->x[2], NULL, contacts, NULL, NULL,
                                0, &stats, NULL) == ADEM_OK)
    a->Z_bed = stats.Z;
}
/* [/doc:whole-bed] */

static int analyse(const adem_world *w, const run_config *cfg, analysis *a)
{
  adem_world_view view = adem_world_get_view(w);
  const adem_world_def *wd = adem_world_get_def(w);
  adem_packing_box box;
  adem_packing_contacts contacts;
  adem_world_contact *list;
  adem_error err;
  size_t k;
  adem_status status;

  memset(a, 0, sizeof *a);
  a->n_contacts = adem_world_get_contacts(w, NULL, 0);
  list = malloc((a->n_contacts + 1) * sizeof *list);
  a->ci = malloc((a->n_contacts + 1) * sizeof *a->ci);
  a->cj = malloc((a->n_contacts + 1) * sizeof *a->cj);
  a->F_n = malloc((a->n_contacts + 1) * sizeof *a->F_n);
  a->delta = malloc((a->n_contacts + 1) * sizeof *a->delta);
  a->Z_each = malloc((view.n + 1) * sizeof *a->Z_each);
  if (!list || !a->ci || !a->cj || !a->F_n || !a->delta || !a->Z_each) {
    free(list);
    cli_error("out of memory analysing the packing");
    return CLI_EXIT_FAILURE;
  }
  adem_world_get_contacts(w, list, a->n_contacts);
  for (k = 0; k < a->n_contacts; k++) {
    a->ci[k] = list[k].i;
    a->cj[k] = list[k].j;    /* ADEM_WORLD_WALL == ADEM_PACKING_WALL */
    a->F_n[k] = list[k].F_n;
    a->delta[k] = list[k].delta;
  }
  free(list);

  box.L_x = wd->L_x;
  box.L_y = wd->L_y;
  box.z_wall = wd->z_wall;
  contacts.n_contacts = a->n_contacts;
  contacts.i = a->ci;
  contacts.j = a->cj;
  contacts.F_n = a->F_n;
  /* Z of every particle, for the output. */
  adem_packing_coordination(view.n, view.x[2], NULL, &contacts, a->Z_each, NULL,
                            0, NULL, NULL);
  status = adem_packing_default_slab(view.n, view.x[2], view.r, &box,
                                     cfg->deposit.r_p, NULL, &a->slab, &err);
  if (status == ADEM_OK)
    status = adem_packing_slab_volume_fraction(view.n, view.x[2], view.r, &box,
                                               &a->slab, &a->phi, &err);
  if (status == ADEM_OK)
    status = adem_packing_coordination(view.n, view.x[2], &a->slab, &contacts,
                                       NULL, a->Z_hist, RESULT_Z_BINS, &a->zstats, &err);
  a->slab_ok = status == ADEM_OK;
  if (!a->slab_ok)
    snprintf(a->slab_note, sizeof a->slab_note, "%s", err.message);
  whole_bed(&view, &box, &contacts, a);
  return 0;
}

/* ---------------------------------------------------------------- */
/* Snapshots                                                        */
/* ---------------------------------------------------------------- */

/* Keeps the positions at this step, for /snapshots of the result; -1 if
   out of memory. */
static int take_snapshot(snapshots *s, const adem_world *w)
{
  adem_world_view view = adem_world_get_view(w);
  snapshot *sn;
  size_t i;
  if (s->count == s->cap) {
    size_t cap = s->cap ? 2 * s->cap : 16;
    snapshot *items = realloc(s->items, cap * sizeof *items);
    if (items == NULL)
      return -1;
    s->items = items;
    s->cap = cap;
  }
  sn = &s->items[s->count];
  sn->x = malloc((3 * view.n + 1) * sizeof(double));
  if (sn->x == NULL)
    return -1;
  for (i = 0; i < view.n; i++) {
    sn->x[3 * i] = view.x[0][i];
    sn->x[3 * i + 1] = view.x[1][i];
    sn->x[3 * i + 2] = view.x[2][i];
  }
  sn->n = view.n;
  sn->steps = adem_world_steps(w);
  sn->time = adem_world_time(w);
  s->count++;
  return 0;
}

/* ---------------------------------------------------------------- */
/* The summary                                                      */
/* ---------------------------------------------------------------- */

static void print_summary(FILE *out, const run_config *cfg, const adem_deposit *dep,
                          const analysis *a, double wall_time, size_t steps_done,
                          double psteps, const char *path, int json)
{
  const adem_world *w = adem_deposit_world_const(dep);
  adem_deposit_progress p = adem_deposit_get_progress(dep);
  adem_world_stats s = adem_world_get_stats(w);
  double Ad = adem_deposit_adhesion_number(&cfg->world, &cfg->deposit);
  /* A resumed run that had already ended has taken no steps here. */
  double rate = wall_time > 0 ? psteps / wall_time : 0;
  /* the spheres stepped in a step, on average over the steps this process
     ran (all in the box with exact stepping, the awake ones with sleeping) */
  double moved = steps_done > 0 ? psteps / (double)steps_done : 0;
  int threads = adem_world_get_threads(w);
  size_t k;
  if (json) {
    fprintf(out, "{\n  \"adem_version\": ");
    json_string(out, adem_version());
    fprintf(out, ",\n  \"adem_commit\": ");
    json_string(out, adem_version_commit());
    fprintf(out, ",\n  \"output\": ");
    json_string(out, path);
    fprintf(out, ",\n");
    fprintf(out, "  \"N\": %lu,\n  \"Ad\": ", (unsigned long)cfg->deposit.N);
    json_number_format(out, "%.6g", Ad);
    fprintf(out, ",\n  \"dt\": %.6g,\n  \"steps\": %lu,\n", adem_world_dt(w),
            (unsigned long)adem_world_steps(w));
    fprintf(out, "  \"time\": %.6g,\n  \"end\": \"%s\",\n", p.time,
            adem_deposit_end_name(p.end));
    fprintf(out, "  \"packing\": ");
    json_bool(out, adem_deposit_end_is_packing(p.end));
    fprintf(out, ",\n");
    fprintf(out, "  \"rebound\": \"%s\",\n  \"released\": %lu,\n  \"left\": %lu,\n"
                 "  \"reflected\": %lu,\n  \"held\": %lu,\n",
            adem_rebound_name(cfg->deposit.rebound), (unsigned long)p.released,
            (unsigned long)p.left, (unsigned long)p.reflected,
            (unsigned long)adem_world_get_view(w).n);
    fprintf(out, "  \"in_flight\": %lu,\n", (unsigned long)p.in_flight);
    if (a->slab_ok) {
      fprintf(out, "  \"slab\": [%.6g, %.6g],\n  \"phi\": ", a->slab.z_lo, a->slab.z_hi);
      json_number_format(out, "%.6g", a->phi);
      fprintf(out, ",\n  \"Z\": ");
      json_number_format(out, "%.6g", a->zstats.Z);
      fprintf(out, ",\n  \"n_in_slab\": %lu,\n  \"P_Z\": [", (unsigned long)a->zstats.n_in_slab);
      for (k = 0; k < RESULT_Z_BINS; k++) {
        fputs(k ? ", " : "", out);
        json_number_format(out, "%.6g", (double)a->Z_hist[k] / (double)a->zstats.n_in_slab);
      }
      fprintf(out, "],\n");
    } else {
      fprintf(out, "  \"phi\": null,\n  \"Z\": null,\n  \"slab_note\": ");
      json_string(out, a->slab_note);
      fprintf(out, ",\n");
    }
    fprintf(out, "  \"phi_bed\": ");
    json_number_format(out, "%.6g", a->phi_bed);
    fprintf(out, ",\n  \"Z_bed\": ");
    json_number_format(out, "%.6g", a->Z_bed);
    fprintf(out, ",\n  \"restructure\": \"%s\",\n",
            adem_restructure_name(cfg->deposit.restructure));
    fprintf(out, "  \"contacts\": %lu,\n  \"wall_contacts\": %lu,\n",
            (unsigned long)s.contacts, (unsigned long)s.wall_contacts);
    fprintf(out, "  \"rereleased\": %lu,\n  \"z_in_moves\": %lu,\n  \"z_in\": %.6g,\n",
            (unsigned long)p.rereleased, (unsigned long)p.z_in_moves, p.z_in);
    fprintf(out, "  \"sleep\": %d,\n  \"asleep\": %lu,\n  \"wakeups\": %lu,\n",
            cfg->world.sleep, (unsigned long)adem_world_asleep(w),
            (unsigned long)adem_world_wakeups(w));
    fprintf(out, "  \"wall_time\": %.3f,\n  \"particle_steps\": %.6g,\n"
                 "  \"moved_per_step\": %.6g,\n  \"particle_steps_per_second\": %.4g,\n",
            wall_time, psteps, moved, rate);
    fprintf(out, "  \"steps_flight\": %.6g,\n  \"steps_bed_stepped\": %.6g,\n"
                 "  \"steps_bed_asleep\": %.6g,\n", p.steps_flight, p.steps_bed_stepped,
            p.steps_bed_asleep);
    fprintf(out, "  \"threads\": %d\n}\n", threads);
    return;
  }
  fprintf(out, "adem-deposit %s: %lu spheres, r_p = %g m, U0 = %g m/s, w = %g J/m^2, "
               "L = %g m\n", adem_version(), (unsigned long)cfg->deposit.N,
          cfg->deposit.r_p, cfg->deposit.U0, cfg->world.model.w, cfg->L);
  fprintf(out, "  Ad = w / (2 rho U0^2 r_p)   %.4g\n", Ad);
  fprintf(out, "  dt                          %.4g s  (%lu steps, %.4g s simulated)\n",
          adem_world_dt(w), (unsigned long)adem_world_steps(w), p.time);
  fprintf(out, "  ended                       %s\n", adem_deposit_end_name(p.end));
  if (!adem_deposit_end_is_packing(p.end))
    fprintf(out, "  NOT A PACKING               the bed was still moving when the run "
                 "stopped: phi and Z below describe no packing (raise time_limit)\n");
  fprintf(out, "  spheres                     %lu released, %lu left through the top, "
               "%lu held (rebound = %s)\n", (unsigned long)p.released,
          (unsigned long)p.left, (unsigned long)adem_world_get_view(w).n,
          adem_rebound_name(cfg->deposit.rebound));
  fprintf(out, "  in flight at the end        %lu (not joined to the substrate)\n",
          (unsigned long)p.in_flight);
  if (a->slab_ok) {
    fprintf(out, "  bulk slab                   %.4g m <= z <= %.4g m (%lu particles)\n",
            a->slab.z_lo, a->slab.z_hi, (unsigned long)a->zstats.n_in_slab);
    fprintf(out, "  volume fraction phi         %.4f\n", a->phi);
    fprintf(out, "  coordination number Z       %.4f\n", a->zstats.Z);
    fprintf(out, "  P(Z)                       ");
    for (k = 0; k < 8; k++)
      fprintf(out, " %lu:%.3f", (unsigned long)k,
              (double)a->Z_hist[k] / (double)a->zstats.n_in_slab);
    fprintf(out, "\n");
  } else {
    fprintf(out, "  phi, Z                      not measured: %s\n", a->slab_note);
  }
  fprintf(out, "  whole bed: phi, Z            %.4f, %.4f (substrate to the highest top, "
               "every sphere)\n", a->phi_bed, a->Z_bed);
  if (cfg->deposit.restructure == ADEM_RESTRUCTURE_NONE)
    fprintf(out, "  restructure                 none: the ballistic-deposition limit, "
                 "no dynamics\n");
  fprintf(out, "  contacts                    %lu particle-particle, %lu with the wall\n",
          (unsigned long)s.contacts, (unsigned long)s.wall_contacts);
  fprintf(out, "  re-released, reflected      %lu, %lu\n", (unsigned long)p.rereleased,
          (unsigned long)p.reflected);
  if (cfg->world.sleep)
    fprintf(out, "  sleeping                    %lu asleep at the end, %lu wake-ups\n",
            (unsigned long)adem_world_asleep(w), (unsigned long)adem_world_wakeups(w));
  fprintf(out, "  particle-steps              %.4g (%.4g spheres moved per step)\n",
          psteps, moved);
  fprintf(out, "    by phase, whole run       in flight %.4g; bed stepped %.4g, "
               "asleep %.4g\n", p.steps_flight, p.steps_bed_stepped, p.steps_bed_asleep);
  fprintf(out, "  release height z_in         %.4g m (moved up %lu times)\n", p.z_in,
          (unsigned long)p.z_in_moves);
  fprintf(out, "  wall time                   %.1f s, %.3g particle-steps/s, %d thread(s)\n",
          wall_time, rate, threads);
  fprintf(out, "  output                      %s\n", path);
}

/* Frees what main() holds and returns status. */
/*
 * After a checkpoint could not be written (write_checkpoint() has said
 * why): says what there is to resume from.  good is the last checkpoint
 * known complete (NULL if none), of step good_step.
 */
static void say_last_good(const char *good, size_t good_step)
{
  if (good != NULL)
    cli_error("the last good checkpoint, of step %lu, is intact in '%s': once "
              "there is room, continue with: adem-deposit --resume '%s'",
              (unsigned long)good_step, good, good);
  else
    cli_error("no checkpoint had been written yet: there is nothing to resume "
              "from");
}

static int finish(adem_deposit *dep, snapshots *snaps, int status)
{
  adem_deposit_free(dep);
  snapshots_free(snaps);
  return status;
}

int main(int argc, char **argv)
{
  run_config cfg = config_default();
  deposit_options o = { 0, 0, 0, NULL, 0 };
  checkpoint ckpt;
  adem_deposit *dep;
  adem_error err;
  analysis a;
  snapshots snaps = { NULL, 0, 0 };
  double t0, last_print = 0, last_checkpoint, wall_time;
  size_t first_step;
  int status, progress;
  const char *good = NULL;     /* the last checkpoint known complete */
  size_t good_step = 0;
  char xdmf[CONFIG_PATH_MAX + 8];

  cli_set_program("adem-deposit");
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  memset(&ckpt, 0, sizeof ckpt);
  if ((status = deposit_parse_options(argc, argv, &cfg, &o, &ckpt)) != 0 ||
      o.done) {
    checkpoint_free(&ckpt);
    return status;
  }
  if (o.print_config) {
    config_print(&cfg, stdout);
    checkpoint_free(&ckpt);
    return CLI_EXIT_OK;
  }
  result_sidecar_path(cfg.output, xdmf, sizeof xdmf);
  if (strcmp(xdmf, cfg.output) == 0) {
    cli_error("output: '%s' is also the name of its XDMF sidecar (the name with "
              ".xdmf in place of its extension): give another extension", cfg.output);
    checkpoint_free(&ckpt);
    return CLI_EXIT_USAGE;
  }
  if ((status = cli_check_writable("output", cfg.output)) != 0 ||
      (status = cli_check_writable("output (XDMF sidecar)", xdmf)) != 0 ||
      (status = cli_check_writable("checkpoint", cfg.checkpoint)) != 0) {
    checkpoint_free(&ckpt);
    return status;
  }

  if (o.resume) {
    dep = adem_deposit_load(ckpt.state, &err);
    if (dep != NULL && adem_world_set_threads(adem_deposit_world(dep),
                                              cfg.world.threads, &err)) {
      adem_deposit_free(dep);
      dep = NULL;
    }
    snaps = ckpt.snaps;
    ckpt.snaps.items = NULL;
    ckpt.snaps.count = 0;
    checkpoint_free(&ckpt);
    if (dep == NULL) {
      cli_error("--resume '%s': %s", o.resume, err.message);
      return finish(NULL, &snaps, CLI_EXIT_FAILURE);
    }
    good = o.resume;
    good_step = adem_world_steps(adem_deposit_world(dep));
  } else {
    dep = adem_deposit_alloc(&cfg.world, &cfg.deposit, &err);
    if (dep == NULL) {
      cli_error("%s", err.message);
      return finish(NULL, &snaps, CLI_EXIT_FAILURE);
    }
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  /* A file outgrowing the size limit (ulimit -f) would otherwise kill the
     process where it writes; ignored, the write fails with EFBIG and is
     reported like a full disk, the previous checkpoint intact. */
  signal(SIGXFSZ, SIG_IGN);
  progress = !o.quiet && isatty(STDERR_FILENO);
  t0 = last_checkpoint = wall_clock();
  first_step = adem_world_steps(adem_deposit_world(dep));
  while (adem_deposit_get_progress(dep).end == ADEM_DEPOSIT_RUNNING) {
    adem_world *w = adem_deposit_world(dep);
    /* Small slices keep the loop responsive to signals and the progress line. */
    size_t before = adem_world_steps(w), budget = 2000;
    double now;
    if (cfg.snapshot_every > 0 && cfg.snapshot_every - before % cfg.snapshot_every < budget)
      budget = cfg.snapshot_every - before % cfg.snapshot_every;
    if (cfg.checkpoint_every > 0 &&
        cfg.checkpoint_every - before % cfg.checkpoint_every < budget)
      budget = cfg.checkpoint_every - before % cfg.checkpoint_every;
    if ((status = adem_deposit_advance(dep, budget, &err)) != ADEM_OK) {
      cli_error("the run failed at step %lu (t = %g s): %s",
                (unsigned long)adem_world_steps(w), adem_world_time(w), err.message);
      /* Keep the state for a post-mortem (not to resume from). */
      if (status == ADEM_EUNSTABLE) {
        char failed_path[CONFIG_PATH_MAX + 16];
        snprintf(failed_path, sizeof failed_path, "%s.failed", cfg.checkpoint);
        strcpy(cfg.checkpoint, failed_path);
        if (write_checkpoint(&cfg, dep, &snaps) == 0)
          cli_error("the state at the failure is in '%s' (for inspection)", failed_path);
      } else {
        /* Out of memory, most likely: the state is not worth keeping (it
           may be half a step), the last checkpoint is. */
        say_last_good(good, good_step);
      }
      return finish(dep, &snaps, CLI_EXIT_FAILURE);
    }
    if (cfg.snapshot_every > 0 && adem_world_steps(w) % cfg.snapshot_every == 0 &&
        take_snapshot(&snaps, w)) {
      cli_error("out of memory keeping snapshots");
      return finish(dep, &snaps, CLI_EXIT_FAILURE);
    }
    now = wall_clock();
    if (interrupted ||
        (cfg.checkpoint_every > 0 && adem_world_steps(w) % cfg.checkpoint_every == 0) ||
        (cfg.checkpoint_seconds > 0 && now - last_checkpoint >= cfg.checkpoint_seconds)) {
      if ((status = write_checkpoint(&cfg, dep, &snaps)) != 0) {
        say_last_good(good, good_step);
        return finish(dep, &snaps, status);
      }
      good = cfg.checkpoint;
      good_step = adem_world_steps(w);
      last_checkpoint = now;
    }
    if (interrupted) {
      if (progress)
        fputc('\n', stderr);
      cli_error("interrupted by signal %d at step %lu (t = %g s): the state is in "
                "'%s'; continue with: adem-deposit --resume '%s'", (int)interrupted,
                (unsigned long)adem_world_steps(w), adem_world_time(w),
                cfg.checkpoint, cfg.checkpoint);
      return finish(dep, &snaps, CLI_EXIT_FAILURE);
    }
    if (progress && now - last_print > 0.5) {
      print_progress(dep, now - t0);
      last_print = now;
    }
  }
  wall_time = wall_clock() - t0;
  if (progress)
    fputc('\n', stderr);

  if ((status = analyse(adem_deposit_world(dep), &cfg, &a)) == 0) {
    char *text = config_text(&cfg);
    result_contents out;
    out.dep = dep;
    out.world = &cfg.world;
    out.deposit = &cfg.deposit;
    out.configuration = text;
    out.wall_time = wall_time;
    out.n_contacts = a.n_contacts;
    out.ci = a.ci;
    out.cj = a.cj;
    out.delta = a.delta;
    out.F_n = a.F_n;
    out.Z_each = a.Z_each;
    out.slab = a.slab;
    out.slab_ok = a.slab_ok;
    out.phi = a.phi;
    out.Z = a.zstats.Z;
    out.Z_hist = a.Z_hist;
    out.phi_bed = a.phi_bed;
    out.Z_bed = a.Z_bed;
    out.snaps = &snaps;
    if (text == NULL) {
      cli_error("output: cannot write '%s': out of memory", cfg.output);
      status = CLI_EXIT_FAILURE;
    } else {
      status = result_write(cfg.output, &out);
    }
    free(text);
    if (status == 0) {
      /* The result is complete: the checkpoint has served its purpose. */
      remove(cfg.checkpoint);
      print_summary(stdout, &cfg, dep, &a, wall_time,
                    adem_world_steps(adem_deposit_world(dep)) - first_step,
                    adem_world_particle_steps(adem_deposit_world(dep)), cfg.output, o.json);
      if (!adem_deposit_end_is_packing(adem_deposit_get_progress(dep).end))
        cli_error("warning: the run stopped at its time limit (%g s) with the bed "
                  "still moving: '%s' holds no packing (packing = 0); raise "
                  "time_limit", adem_deposit_get_def(dep)->time_limit, cfg.output);
    }
    analysis_free(&a);
  }
  if (status != 0) {
    /* The run is done but its result is not written (a full disk, a lost
       directory): keep the final state, so that nothing is simulated twice. */
    if (write_checkpoint(&cfg, dep, &snaps) == 0)
      cli_error("the final state is in '%s': write the result with: adem-deposit "
                "--resume '%s' (add output=PATH to write it elsewhere)",
                cfg.checkpoint, cfg.checkpoint);
    else
      say_last_good(good, good_step);
  }
  return finish(dep, &snaps, status);
}
