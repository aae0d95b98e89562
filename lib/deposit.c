/*
 * deposit.c -- the deposition protocol of doc/model.md §8 (see adem/deposit.h).
 *
 * The protocol is a loop of slices.  Each slice runs the world up to the
 * next moment something has to be decided, which is the earliest of
 *
 *   - the next release time (releases are at k * release_interval),
 *   - the next bookkeeping check (every CHECK_STEPS steps: the rebound
 *     rule, the bed's top and z_in, the rest criteria),
 *   - the caller's step budget,
 *
 * so that the time-step loop itself (integrate.c) knows nothing of the
 * protocol.  Checking every CHECK_STEPS steps instead of every step delays
 * a decision by at most CHECK_STEPS dt (0.2 us for the defaults), which is
 * far below every time scale of the protocol (release interval 3.2 us,
 * rest window 15 us).
 *
 * Invariant: released <= N; every sphere released is in the world, in the
 * order of release, except the `left` that the rebound rule removed
 * (world n = released - left).
 */
#define _POSIX_C_SOURCE 200809L   /* fmemopen(), open_memstream() */

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_rng.h>

#include "adem/deposit.h"
#include "adem/integrate.h"
#include "adem/version.h"
#include "error_priv.h"
#include "rules.h"
#include "state_priv.h"
#include "world_priv.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/*
 * The instability guard [decided here].  A particle faster than
 * RUNAWAY_SPEED U0, a centre that is not finite, or two spheres that
 * overlap by more than RUNAWAY_OVERLAP of the smaller radius mean the
 * time step no longer resolves the contacts; the run stops.  (At U0 = 10
 * m/s the deepest overlaps are 0.2 r_p, and nothing moves faster than a
 * few U0.)
 */
#define RUNAWAY_SPEED 100.0
#define RUNAWAY_OVERLAP 0.5

/* Steps between bookkeeping checks [decided here; see the top]. */
#define CHECK_STEPS 100
/* Attempts at a non-overlapping release spot before giving up. */
#define MAX_REDRAWS 10000

struct adem_deposit {
  adem_deposit_def def;        /* resolved: no field left 0 that means "default" */
  adem_world *world;
  gsl_rng *rng;
  adem_deposit_progress progress;
  size_t events_seen;          /* made + broken + slips at the last check */
  double last_release_time;
  double kinetic_threshold;    /* J */
  size_t *root;                /* scratch: the components of bed_and_flight() */
  size_t cap_scratch;
};

adem_deposit_def adem_deposit_def_default(void)
{
  adem_deposit_def d;
  d.N = 1000;                  /* Table S1 */
  d.r_p = 1e-6;                /* Table S1 */
  d.U0 = 0.5;                  /* Table S2 */
  d.H = 0;                     /* 4 L */
  d.release_interval = 0;      /* (H/U0)/50 */
  d.top_gap = 0;               /* 4 r_p */
  d.rest_window = 0;           /* 100 T_osc */
  d.rest_energy_fraction = 1e-6;
  d.rest_in_flight = 0.01;
  d.time_limit = 0;
  d.rebound = ADEM_REBOUND_REMOVE;
  d.restructure = ADEM_RESTRUCTURE_DYNAMICS;
  d.seed = 1;
  return d;
}

const char *adem_rebound_name(adem_rebound rule)
{
  switch (rule) {
  case ADEM_REBOUND_REMOVE:    return "remove";
  case ADEM_REBOUND_RERELEASE: return "rerelease";
  case ADEM_REBOUND_LID:       return "lid";
  }
  return NULL;
}

const char *adem_restructure_name(adem_restructure choice)
{
  switch (choice) {
  case ADEM_RESTRUCTURE_DYNAMICS: return "dynamics";
  case ADEM_RESTRUCTURE_NONE:     return "none";
  }
  return NULL;
}

int adem_deposit_end_is_packing(adem_deposit_end end)
{
  return end == ADEM_DEPOSIT_AT_REST_QUIET || end == ADEM_DEPOSIT_AT_REST_ENERGY ||
         end == ADEM_DEPOSIT_PLACED;
}

const char *adem_deposit_end_name(adem_deposit_end end)
{
  switch (end) {
  case ADEM_DEPOSIT_RUNNING:        return "running";
  case ADEM_DEPOSIT_AT_REST_QUIET:  return "at rest (no contact event for the rest window)";
  case ADEM_DEPOSIT_AT_REST_ENERGY: return "at rest (kinetic energy below the threshold)";
  case ADEM_DEPOSIT_TIME_LIMIT:     return "time limit reached";
  case ADEM_DEPOSIT_PLACED:         return "placed (ballistic limit: each sphere fixed where it first touched)";
  }
  return "unknown";
}

double adem_deposit_adhesion_number(const adem_world_def *world,
                                    const adem_deposit_def *def)
{
  return world->model.w / (2.0 * world->material.rho * def->U0 * def->U0 * def->r_p);
}

/* The small-oscillation period at zero load of a pair of r_p spheres. */
static double oscillation_period(const adem_world_def *world, double r_p)
{
  adem_pair p;
  if (adem_jkr_pair(r_p, &world->material, r_p, &world->material, world->model.w,
                    &p, NULL) || p.w == 0)
    return 0;
  return 2.0 * M_PI * sqrt(p.m_eff / adem_jkr_stiffness(&p, p.a0));
}

adem_status adem_deposit_def_validate(const adem_deposit_def *def,
                                      const adem_world_def *world,
                                      adem_error *err)
{
  adem_status status;
  double H, volume;
  if ((status = adem_world_def_validate(world, err)))
    return status;
  if (def->N < 1 || def->N > 100000000)
    return adem_error_set_field(err, "N", ADEM_RULE_RANGE,
                                "the number of spheres must be in [1, 1e8]",
                                "N = %lu is out of range", (unsigned long)def->N);
  if (!(def->r_p > 0 && def->r_p < INFINITY))
    return adem_error_range(err, NULL, "r_p", def->r_p, ADEM_RULE_POSITIVE,
                            "the radius (m) must be > 0 and finite");
  if (world->r_min != def->r_p || world->r_max != def->r_p)
    return adem_error_set(err, ADEM_EINVAL, "r_p = %g m does not match the world's "
                          "radius range [%g, %g] m: set r_min = r_max = r_p",
                          def->r_p, world->r_min, world->r_max);
  if (!(def->U0 > 0 && def->U0 < INFINITY))
    return adem_error_range(err, NULL, "U0", def->U0, ADEM_RULE_POSITIVE,
                            "the release speed (m/s) must be > 0 and finite");
  if (!rule_holds(def->H, ADEM_RULE_NONNEGATIVE))
    return adem_error_range(err, NULL, "H", def->H, ADEM_RULE_NONNEGATIVE,
                            "the release height (m) must be > 0 (or 0: 4 L) "
                            "and finite");
  if (!rule_holds(def->release_interval, ADEM_RULE_NONNEGATIVE))
    return adem_error_range(err, NULL, "release_interval", def->release_interval,
                            ADEM_RULE_NONNEGATIVE,
                            "it must be > 0 s (or 0: (H/U0)/50) and finite");
  if (!rule_holds(def->top_gap, ADEM_RULE_NONNEGATIVE))
    return adem_error_range(err, NULL, "top_gap", def->top_gap,
                            ADEM_RULE_NONNEGATIVE,
                            "it must be > 0 m (or 0: 4 r_p) and finite");
  if (!rule_holds(def->rest_window, ADEM_RULE_NONNEGATIVE))
    return adem_error_range(err, NULL, "rest_window", def->rest_window,
                            ADEM_RULE_NONNEGATIVE,
                            "it must be > 0 s (or 0: 100 oscillation periods) "
                            "and finite");
  if (!rule_holds(def->rest_energy_fraction, ADEM_RULE_NONNEGATIVE))
    return adem_error_range(err, NULL, "rest_energy_fraction",
                            def->rest_energy_fraction, ADEM_RULE_NONNEGATIVE,
                            "it must be >= 0 and finite");
  if (!(def->rest_in_flight >= 0 && def->rest_in_flight <= 1))
    return adem_error_range(err, NULL, "rest_in_flight", def->rest_in_flight,
                            ADEM_RULE_RANGE,
                            "the fraction of spheres that may be in flight at "
                            "rest must be in [0, 1]");
  if (!rule_holds(def->time_limit, ADEM_RULE_NONNEGATIVE))
    return adem_error_range(err, NULL, "time_limit", def->time_limit,
                            ADEM_RULE_NONNEGATIVE,
                            "it must be > 0 s (or 0: the default) and finite");
  if (adem_rebound_name(def->rebound) == NULL)
    return adem_error_set_field(err, "rebound", ADEM_RULE_CHOICE,
                                "the rebound rule must be ADEM_REBOUND_REMOVE "
                                "(0), ADEM_REBOUND_RERELEASE (1) or "
                                "ADEM_REBOUND_LID (2)",
                                "rebound = %d is out of range", (int)def->rebound);
  if (adem_restructure_name(def->restructure) == NULL)
    return adem_error_set_field(err, "restructure", ADEM_RULE_CHOICE,
                                "it must be ADEM_RESTRUCTURE_DYNAMICS (0) or "
                                "ADEM_RESTRUCTURE_NONE (1)",
                                "restructure = %d is out of range",
                                (int)def->restructure);
  if (!world->wall)
    return adem_error_set(err, ADEM_EINVAL, "wall = 0: a deposition needs the "
                          "substrate wall (wall = 1)");
  if (world->model.w == 0 && def->rest_window == 0)
    return adem_error_set(err, ADEM_EINVAL, "rest_window = 0 needs adhesion: "
                          "without it (w = 0) there is no oscillation period; "
                          "give rest_window in seconds");
  H = def->H > 0 ? def->H : 4.0 * world->L_x;
  if (H <= 2.0 * def->r_p) {
    char allowed[ADEM_ERROR_MESSAGE_SIZE];
    snprintf(allowed, sizeof allowed, "the release height must exceed the "
             "diameter 2 r_p = %g m", 2.0 * def->r_p);
    return adem_error_set_field(err, "H", ADEM_RULE_RANGE, allowed,
                                "H = %g m is too low", H);
  }
  volume = (double)def->N * (4.0 / 3.0) * M_PI * pow(def->r_p, 3);
  if (volume > 0.64 * world->L_x * world->L_y * H)
    return adem_error_set(err, ADEM_EINVAL, "N = %lu spheres of radius %g m cannot "
                          "fit below the release height H = %g m in a %g x %g m box: "
                          "even at random close packing (0.64) at most %.0f fit; "
                          "lower N or raise H or L", (unsigned long)def->N, def->r_p,
                          H, world->L_x, world->L_y,
                          floor(0.64 * world->L_x * world->L_y * H /
                                ((4.0 / 3.0) * M_PI * pow(def->r_p, 3))));
  return adem_error_clear(err);
}

adem_status adem_deposit_def_resolve(adem_deposit_def *def,
                                     const adem_world_def *world,
                                     adem_error *err)
{
  adem_status status = adem_deposit_def_validate(def, world, err);
  if (status)
    return status;
  if (def->H == 0)
    def->H = 4.0 * world->L_x;                         /* Table S1 */
  if (def->release_interval == 0)
    def->release_interval = def->H / def->U0 / 50.0;   /* doc/model.md §8 */
  if (def->top_gap == 0)
    def->top_gap = 4.0 * def->r_p;                     /* doc/model.md §8 */
  if (def->rest_window == 0)
    def->rest_window = 100.0 * oscillation_period(world, def->r_p);
  if (def->time_limit == 0) {
    /* [doc:time-limit] */
    /* Twice the schedule, ten rest windows, and twice the longest flight
       of a sphere that stays in the box: up to z_in and back down under
       gravity, 2 (2 H / g)^(1/2) [decided here]. */
    def->time_limit = 2.0 * ((double)def->N * def->release_interval +
                             def->H / def->U0) + 10.0 * def->rest_window;
    if (world->gravity > 0)
      def->time_limit += 4.0 * sqrt(2.0 * def->H / world->gravity);
    /* [/doc:time-limit] */
  }
  return ADEM_OK;
}

void adem_deposit_free(adem_deposit *dep)
{
  if (dep == NULL)
    return;
  adem_world_free(dep->world);
  gsl_rng_free(dep->rng);
  free(dep->root);
  free(dep);
}

adem_deposit *adem_deposit_alloc(const adem_world_def *world,
                                 const adem_deposit_def *def, adem_error *err)
{
  adem_deposit *dep;
  adem_deposit_def *d;
  double m;
  if (adem_deposit_def_validate(def, world, err))
    return NULL;
  dep = calloc(1, sizeof *dep);
  if (dep == NULL) {
    adem_error_set(err, ADEM_ENOMEM, "out of memory allocating the deposition");
    return NULL;
  }
  dep->def = *def;
  d = &dep->def;
  adem_deposit_def_resolve(d, world, NULL);
  dep->world = adem_world_alloc(world, err);
  dep->rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (dep->world == NULL || dep->rng == NULL) {
    if (dep->rng == NULL)
      adem_error_set(err, ADEM_ENOMEM, "out of memory allocating the generator");
    adem_deposit_free(dep);
    return NULL;
  }
  /* All N spheres' room now: a run that cannot fit fails here, at once. */
  if (adem_world_reserve(dep->world, d->N, err)) {
    adem_deposit_free(dep);
    return NULL;
  }
  gsl_rng_set(dep->rng, def->seed);
  m = world->material.rho * (4.0 / 3.0) * M_PI * pow(d->r_p, 3);
  dep->kinetic_threshold = d->rest_energy_fraction * (double)d->N * 0.5 * m *
                           d->U0 * d->U0;
  dep->progress.z_in = d->H;
  dep->progress.end = ADEM_DEPOSIT_RUNNING;
  dep->last_release_time = -INFINITY;
  adem_error_clear(err);
  return dep;
}

adem_deposit_progress adem_deposit_get_progress(const adem_deposit *dep)
{
  return dep->progress;
}

const adem_deposit_def *adem_deposit_get_def(const adem_deposit *dep)
{
  return &dep->def;
}

adem_world *adem_deposit_world(adem_deposit *dep) { return dep->world; }

const adem_world *adem_deposit_world_const(const adem_deposit *dep)
{
  return dep->world;
}

/* ---------------------------------------------------------------- */
/* Releases                                                         */
/* ---------------------------------------------------------------- */

/* A spot at height z_in (above the wall) where a sphere overlaps nothing. */
static adem_status draw_spot(adem_deposit *dep, double x[3], adem_error *err)
{
  const adem_world_def *wd = adem_world_get_def(dep->world);
  adem_world_view view = adem_world_get_view(dep->world);
  double reach = 2.0 * dep->def.r_p;
  int attempt;
  x[2] = wd->z_wall + dep->progress.z_in;
  for (attempt = 0; attempt < MAX_REDRAWS; attempt++) {
    size_t i;
    int free_spot = 1;
    x[0] = wd->L_x * gsl_rng_uniform(dep->rng);
    x[1] = wd->L_y * gsl_rng_uniform(dep->rng);
    for (i = 0; i < view.n && free_spot; i++) {
      double dz = view.x[2][i] - x[2], dx, dy;
      if (fabs(dz) >= reach)
        continue;
      dx = view.x[0][i] - x[0];
      dy = view.x[1][i] - x[1];
      dx -= wd->L_x * floor(dx / wd->L_x + 0.5);
      dy -= wd->L_y * floor(dy / wd->L_y + 0.5);
      free_spot = dx * dx + dy * dy + dz * dz >= reach * reach;
    }
    if (free_spot)
      return ADEM_OK;
    dep->progress.redraws++;
  }
  return adem_error_set(err, ADEM_EINVAL, "no free release spot at z_in = %g m "
                        "after %d draws: the release plane is crowded; raise "
                        "release_interval", dep->progress.z_in, MAX_REDRAWS);
}

static adem_status release(adem_deposit *dep, adem_error *err)
{
  double x[3], v[3] = { 0, 0, 0 };
  adem_status status = draw_spot(dep, x, err);
  if (status)
    return status;
  v[2] = -dep->def.U0;
  status = adem_world_add(dep->world, x, v, NULL, dep->def.r_p, err);
  if (status)
    return status;
  dep->progress.released++;
  dep->last_release_time = adem_world_time(dep->world);
  return ADEM_OK;
}

/* [doc:ballistic] */
/*
 * restructure = none: the ballistic-deposition limit.  A sphere's release
 * velocity (0, 0, -U0) and gravity both point along -z, so it falls on a
 * straight vertical line through its release spot (x, y).  It stops where
 * it first touches: the highest of the substrate contact (centre at r_p
 * above the wall) and, for each sphere already fixed whose axis distance
 * d (nearest periodic image) is below the sum of the radii s, the centre
 * height z_j + (s^2 - d^2)^(1/2).  There it is fixed for good.
 *
 * So that the world holds the touching pair as a contact (a JKR contact
 * forms at delta >= 0), the sphere is then moved BALLISTIC_OVERLAP r_p
 * along the line of centres into what it touched: an overlap a billion
 * times smaller than its radius, and far above the rounding of the
 * coordinates (1e-16 of the box height).
 */
#define BALLISTIC_OVERLAP 1e-9

static adem_status place_ballistic(adem_deposit *dep, adem_error *err)
{
  const adem_world_def *wd = adem_world_get_def(dep->world);
  adem_world_view view = adem_world_get_view(dep->world);
  const double r = dep->def.r_p, eps = BALLISTIC_OVERLAP * r;
  double x[3], v[3] = { 0, 0, 0 }, n[3] = { 0, 0, 1 }, top;
  adem_status status;
  size_t i;
  x[0] = wd->L_x * gsl_rng_uniform(dep->rng);
  x[1] = wd->L_y * gsl_rng_uniform(dep->rng);
  x[2] = wd->z_wall + r;                       /* the substrate */
  for (i = 0; i < view.n; i++) {
    double s = view.r[i] + r, dx, dy, d2, z;
    dx = x[0] - view.x[0][i];
    dy = x[1] - view.x[1][i];
    dx -= wd->L_x * floor(dx / wd->L_x + 0.5);
    dy -= wd->L_y * floor(dy / wd->L_y + 0.5);
    d2 = dx * dx + dy * dy;
    if (d2 >= s * s)
      continue;
    z = view.x[2][i] + sqrt(s * s - d2);
    if (z > x[2]) {                            /* met first on the way down */
      x[2] = z;
      n[0] = dx / s;                           /* unit: from j's centre to the */
      n[1] = dy / s;                           /* new one, at touching distance */
      n[2] = (z - view.x[2][i]) / s;
    }
  }
  for (i = 0; i < 3; i++)
    x[i] -= eps * n[i];
  if ((status = adem_world_add(dep->world, x, v, NULL, r, err)))
    return status;
  dep->progress.released++;
  top = x[2] + r - wd->z_wall;
  if (top > dep->progress.bed_top)
    dep->progress.bed_top = top;
  if (dep->progress.bed_top + dep->def.top_gap > dep->progress.z_in) {
    dep->progress.z_in = dep->progress.bed_top + dep->def.top_gap;
    dep->progress.z_in_moves++;
  }
  return ADEM_OK;
}

/*
 * Places up to max_spheres spheres; once all N are placed, evaluates the
 * contacts of the still bed once (with dt = 0: nothing moves, no history
 * advances) and ends the run.
 */
static adem_status advance_ballistic(adem_deposit *dep, size_t max_spheres,
                                     adem_error *err)
{
  adem_status status;
  size_t k;
  for (k = 0; k < max_spheres && dep->progress.released < dep->def.N; k++)
    if ((status = place_ballistic(dep, err)))
      return status;
  if (dep->progress.released == dep->def.N) {
    world_forget_forces(dep->world);
    if ((status = adem_integrate_run(dep->world, 0, err)))
      return status;
    dep->events_seen = adem_world_get_stats(dep->world).made;
    dep->progress.end = ADEM_DEPOSIT_PLACED;
  }
  return adem_error_clear(err);
}
/* [/doc:ballistic] */

/* ---------------------------------------------------------------- */
/* Bookkeeping                                                      */
/* ---------------------------------------------------------------- */

static adem_status grow_scratch(adem_deposit *dep, size_t n)
{
  size_t *p;
  if (n <= dep->cap_scratch)
    return ADEM_OK;
  p = realloc(dep->root, n * sizeof *p);
  if (p == NULL)
    return ADEM_ENOMEM;
  dep->root = p;
  dep->cap_scratch = n;
  return ADEM_OK;
}

/* [doc:bed] */
/*
 * The bed is every sphere joined to the substrate through a chain of
 * contacts; the others are in flight, alone or stuck together (a cluster
 * an impact knocked loose).  Sets the bed's top (the highest surface
 * point of a bed sphere, above the substrate) and the number in flight,
 * and adds the last `steps` steps to the particle-steps by phase.
 */
static void bed_and_flight(adem_deposit *dep, size_t steps)
{
  const adem_world *w = dep->world;
  const adem_world_view view = adem_world_get_view(w);
  const double z_wall = adem_world_get_def(w)->z_wall;
  size_t *root = dep->root, i, asleep = 0;
  double top = 0;
  world_contact_components(w, root);   /* the substrate is node n */
  dep->progress.in_flight = 0;
  for (i = 0; i < view.n; i++) {
    if (root[i] == root[view.n]) {
      top = fmax(top, view.x[2][i] + view.r[i] - z_wall);
      asleep += (size_t)adem_world_is_asleep(w, i);
    } else {
      dep->progress.in_flight++;
    }
  }
  dep->progress.bed_top = top;
  dep->progress.steps_flight += (double)steps * (double)dep->progress.in_flight;
  dep->progress.steps_bed_stepped +=
      (double)steps * (double)(view.n - dep->progress.in_flight - asleep);
  dep->progress.steps_bed_asleep += (double)steps * (double)asleep;
}
/* [/doc:bed] */

static adem_status guard(const adem_deposit *dep, adem_error *err)
{
  const adem_world *w = dep->world;
  adem_world_view view = adem_world_get_view(w);
  double v_max = RUNAWAY_SPEED * dep->def.U0;
  size_t i, j;
  double delta;
  for (i = 0; i < view.n; i++) {
    double v2 = view.v[0][i] * view.v[0][i] + view.v[1][i] * view.v[1][i] +
                view.v[2][i] * view.v[2][i];
    if (!(isfinite(view.x[0][i]) && isfinite(view.x[1][i]) && isfinite(view.x[2][i])) ||
        !(v2 <= v_max * v_max))
      return adem_error_set(err, ADEM_EUNSTABLE, "unstable at step %lu: particle %lu "
                            "has x = (%g, %g, %g) m, |v| = %g m/s (limit %g U0 = %g "
                            "m/s); the time step dt = %g s is likely too large for "
                            "these parameters", (unsigned long)adem_world_steps(w),
                            (unsigned long)i, view.x[0][i], view.x[1][i],
                            view.x[2][i], sqrt(v2), RUNAWAY_SPEED, v_max,
                            adem_world_dt(w));
  }
  if (world_find_deep_overlap(w, RUNAWAY_OVERLAP, &i, &j, &delta))
    return adem_error_set(err, ADEM_EUNSTABLE, "unstable at step %lu: particles "
                          "%lu and %lu overlap by %g m, more than %g of the radius; "
                          "the time step dt = %g s is likely too large for these "
                          "parameters", (unsigned long)adem_world_steps(w),
                          (unsigned long)i, (unsigned long)j, delta,
                          RUNAWAY_OVERLAP, adem_world_dt(w));
  return ADEM_OK;
}

/* [doc:rebound-rule] */
/* Spheres above the release plane and moving up: the rebound rule. */
static adem_status apply_rebound_rule(adem_deposit *dep, adem_error *err)
{
  adem_world *w = dep->world;
  const double z_top = adem_world_get_def(w)->z_wall + dep->progress.z_in;
  adem_world_view view = adem_world_get_view(w);
  adem_status status;
  size_t i = 0;
  while (i < view.n) {
    double x[3], v[3];
    if (!(view.x[2][i] > z_top && view.v[2][i] > 0)) {
      i++;
      continue;
    }
    switch (dep->def.rebound) {
    case ADEM_REBOUND_REMOVE:      /* it leaves; the next one moves to i */
      if ((status = adem_world_remove(w, i, err)))
        return status;
      dep->progress.left++;
      break;
    case ADEM_REBOUND_RERELEASE:   /* a new arrival from a fresh spot */
      if ((status = draw_spot(dep, x, err)))
        return status;
      v[0] = v[1] = 0;
      v[2] = -dep->def.U0;
      if ((status = adem_world_set_particle(w, i, x, v, NULL, err)))
        return status;
      dep->progress.rereleased++;
      i++;
      break;
    case ADEM_REBOUND_LID:         /* reflected, speed kept */
      v[0] = view.v[0][i];
      v[1] = view.v[1][i];
      v[2] = -view.v[2][i];
      if ((status = adem_world_set_velocity(w, i, v, err)))
        return status;
      dep->progress.reflected++;
      i++;
      break;
    }
    view = adem_world_get_view(w);
  }
  return ADEM_OK;
}
/* [/doc:rebound-rule] */

/* The rebound rule, the bed's top and z_in, and the rest criteria. */
static adem_status check(adem_deposit *dep, adem_error *err)
{
  adem_world *w = dep->world;
  adem_world_view view = adem_world_get_view(w);
  adem_world_stats stats = adem_world_get_stats(w);
  adem_deposit_progress *p = &dep->progress;
  double now = adem_world_time(w);
  size_t events = stats.made + stats.broken + stats.slips;
  adem_status status;

  if ((status = guard(dep, err)))
    return status;
  if (events != dep->events_seen) {
    dep->events_seen = events;
    p->last_event_time = now;
  }
  p->time = now;

  if ((status = apply_rebound_rule(dep, err)))
    return status;
  view = adem_world_get_view(w);

  /* The bed, its top, and z_in kept top_gap above it. */
  if (grow_scratch(dep, view.n + 1))
    return adem_error_set(err, ADEM_ENOMEM, "out of memory in the deposition check");
  bed_and_flight(dep, CHECK_STEPS);
  if (p->bed_top + dep->def.top_gap > p->z_in) {
    p->z_in = p->bed_top + dep->def.top_gap;
    p->z_in_moves++;
  }

  /* [doc:rest] */
  /* Rest: only once everything is released and has landed, but for at
     most rest_in_flight of the spheres (a sphere that touches nothing is
     in flight, and no event marks its flight). */
  if (p->released == dep->def.N &&
      (double)p->in_flight <= dep->def.rest_in_flight * (double)view.n) {
    double quiet_since = fmax(p->last_event_time, dep->last_release_time);
    if (now - quiet_since >= dep->def.rest_window) {
      p->end = ADEM_DEPOSIT_AT_REST_QUIET;
    } else {
      adem_world_energy e = adem_world_get_energy(w);
      if (e.kinetic_trans + e.kinetic_rot < dep->kinetic_threshold)
        p->end = ADEM_DEPOSIT_AT_REST_ENERGY;
    }
  }
  if (p->end == ADEM_DEPOSIT_RUNNING && now >= dep->def.time_limit)
    p->end = ADEM_DEPOSIT_TIME_LIMIT;
  /* [/doc:rest] */
  return ADEM_OK;
}

adem_status adem_deposit_advance(adem_deposit *dep, size_t max_steps,
                                 adem_error *err)
{
  adem_world *w = dep->world;
  const double dt = adem_world_dt(w);
  adem_status status;
  size_t done = 0;

  if (dep->def.restructure == ADEM_RESTRUCTURE_NONE)
    return dep->progress.end == ADEM_DEPOSIT_RUNNING
               ? advance_ballistic(dep, max_steps, err) : adem_error_clear(err);
  while (done < max_steps && dep->progress.end == ADEM_DEPOSIT_RUNNING) {
    size_t slice = CHECK_STEPS - adem_world_steps(w) % CHECK_STEPS;
    /* Release everything that is due now. */
    while (dep->progress.released < dep->def.N &&
           (double)dep->progress.released * dep->def.release_interval <=
               adem_world_time(w) + 0.5 * dt) {
      if ((status = release(dep, err)))
        return status;
    }
    if (dep->progress.released < dep->def.N) {
      double until = (double)dep->progress.released * dep->def.release_interval -
                     adem_world_time(w);
      size_t steps_to_release = (size_t)ceil(until / dt - 0.5);
      if (steps_to_release < 1)
        steps_to_release = 1;
      if (steps_to_release < slice)
        slice = steps_to_release;
    }
    if (slice > max_steps - done)
      slice = max_steps - done;
    if ((status = adem_integrate_run(w, slice, err)))
      return status;
    done += slice;
    if (adem_world_steps(w) % CHECK_STEPS == 0 && (status = check(dep, err)))
      return status;
    dep->progress.time = adem_world_time(w);
  }
  return adem_error_clear(err);
}

/* ---------------------------------------------------------------- */
/* Checkpoints                                                      */
/* ---------------------------------------------------------------- */

/*
 * The state as named arrays (adem/deposit.h).  The container owns copies
 * of everything added to it.  The deposition's own part is
 *
 *   format_version, adem_version        rank 0
 *   deposit/def/<field>                 rank 0, adem_deposit_def (resolved)
 *   deposit/progress/<field>            rank 0, adem_deposit_progress, and
 *                                       events_seen, last_release_time
 *   rng/generator                       the generator's name (gsl_rng_name)
 *   rng/state                           its state, gsl_rng_fwrite()'s bytes
 *
 * and the world's (world/...) is written by world.c (world_def_save(),
 * world_state_save()).
 */

struct adem_state {
  adem_state_array *arrays;
  size_t count, cap;
};

const char *adem_state_type_name(adem_state_type type)
{
  switch (type) {
  case ADEM_STATE_F64:   return "f64";
  case ADEM_STATE_U64:   return "u64";
  case ADEM_STATE_BYTES: return "bytes";
  case ADEM_STATE_TEXT:  return "text";
  }
  return NULL;
}

static size_t type_size(adem_state_type type)
{
  switch (type) {
  case ADEM_STATE_F64: return sizeof(double);
  case ADEM_STATE_U64: return sizeof(unsigned long long);
  default:             return 1;
  }
}

adem_state *adem_state_alloc(void)
{
  return calloc(1, sizeof(adem_state));
}

void adem_state_free(adem_state *st)
{
  size_t k;
  if (st == NULL)
    return;
  for (k = 0; k < st->count; k++) {
    free((void *)st->arrays[k].name);
    free((void *)st->arrays[k].data);
    free((void *)st->arrays[k].units);
  }
  free(st->arrays);
  free(st);
}

size_t adem_state_count(const adem_state *st)
{
  return st->count;
}

const adem_state_array *adem_state_get(const adem_state *st, size_t k)
{
  return k < st->count ? &st->arrays[k] : NULL;
}

const adem_state_array *adem_state_find(const adem_state *st, const char *name)
{
  size_t k;
  for (k = 0; k < st->count; k++)
    if (strcmp(st->arrays[k].name, name) == 0)
      return &st->arrays[k];
  return NULL;
}

static char *copy_text(const char *text)
{
  char *c = malloc(strlen(text) + 1);
  if (c != NULL)
    strcpy(c, text);
  return c;
}

adem_status adem_state_add(adem_state *st, const adem_state_array *a, adem_error *err)
{
  adem_state_array c;
  size_t bytes;
  const char *type = adem_state_type_name(a->type);
  if (a->name == NULL || a->name[0] == '\0')
    return adem_error_set(err, ADEM_EINVAL, "state array without a name");
  if (type == NULL || a->rank < 0 || a->rank > 2 ||
      (a->rank == 0 && (a->rows != 1 || a->cols != 1)) ||
      (a->rank == 1 && a->cols != 1) ||
      (a->type == ADEM_STATE_BYTES && a->rank != 1) ||
      (a->type == ADEM_STATE_TEXT && a->rank != 0) ||
      (a->rows > 0 && a->cols > ((size_t)-1 / 16) / a->rows))
    return adem_error_set(err, ADEM_EINVAL, "state array %s: type %d, rank %d, "
                          "%lu x %lu is not a valid shape", a->name, (int)a->type,
                          a->rank, (unsigned long)a->rows, (unsigned long)a->cols);
  if (adem_state_find(st, a->name) != NULL)
    return adem_error_set(err, ADEM_EINVAL, "state array %s is there twice", a->name);
  if (st->count == st->cap) {
    size_t cap = st->cap ? 2 * st->cap : 64;
    adem_state_array *q = realloc(st->arrays, cap * sizeof *q);
    if (q == NULL)
      return adem_error_set(err, ADEM_ENOMEM, "out of memory adding %s", a->name);
    st->arrays = q;
    st->cap = cap;
  }
  c = *a;
  bytes = a->type == ADEM_STATE_TEXT ? strlen(a->data) + 1
                                     : a->rows * a->cols * type_size(a->type);
  c.name = copy_text(a->name);
  c.units = a->units ? copy_text(a->units) : NULL;
  c.data = malloc(bytes + 1);
  if (c.name == NULL || c.data == NULL || (a->units && c.units == NULL)) {
    free((void *)c.name);
    free((void *)c.units);
    free((void *)c.data);
    return adem_error_set(err, ADEM_ENOMEM, "out of memory adding %s", a->name);
  }
  if (bytes > 0)
    memcpy((void *)c.data, a->data, bytes);
  st->arrays[st->count++] = c;
  return ADEM_OK;
}

adem_status state_put(adem_state *st, const char *name, adem_state_type type,
                      int rank, size_t rows, size_t cols, const void *data,
                      const char *units, adem_error *err)
{
  adem_state_array a;
  a.name = name;
  a.type = type;
  a.rank = rank;
  a.rows = rows;
  a.cols = cols;
  a.data = data;
  a.units = units;
  return adem_state_add(st, &a, err);
}

const void *state_get(const adem_state *st, const char *name, adem_state_type type,
                      int rank, size_t rows, size_t cols, size_t *rows_out,
                      adem_error *err)
{
  const adem_state_array *a = adem_state_find(st, name);
  if (a == NULL) {
    adem_error_set(err, ADEM_EFORMAT, "checkpoint: %s is missing", name);
    return NULL;
  }
  if (a->type != type || a->rank != rank || a->cols != cols) {
    adem_error_set(err, ADEM_EFORMAT, "checkpoint: %s is %s of rank %d with %lu "
                   "columns; expected %s of rank %d with %lu", name,
                   adem_state_type_name(a->type), a->rank, (unsigned long)a->cols,
                   adem_state_type_name(type), rank, (unsigned long)cols);
    return NULL;
  }
  if (rows != STATE_ANY_ROWS && a->rows != rows) {
    adem_error_set(err, ADEM_EFORMAT, "checkpoint: %s has %lu rows; expected %lu",
                   name, (unsigned long)a->rows, (unsigned long)rows);
    return NULL;
  }
  if (rows_out)
    *rows_out = a->rows;
  return a->data;
}

adem_status state_check_max(const char *name, const unsigned long long *v,
                            size_t count, unsigned long long max, adem_error *err)
{
  size_t k;
  for (k = 0; k < count; k++)
    if (v[k] > max)
      return adem_error_set(err, ADEM_EFORMAT, "checkpoint: %s[%lu] = %llu is out "
                            "of range: at most %llu", name, (unsigned long)k, v[k],
                            max);
  return ADEM_OK;
}

adem_status state_put_fields(adem_state *st, const char *group,
                             const state_field *f, size_t count, const void *base,
                             adem_error *err)
{
  const char *b = base;
  char name[128];
  size_t k;
  adem_status status;
  for (k = 0; k < count; k++) {
    unsigned long long u = 0;
    snprintf(name, sizeof name, "%s/%s", group, f[k].name);
    switch (f[k].kind) {
    case STATE_DOUBLE:
      status = state_put(st, name, ADEM_STATE_F64, 0, 1, 1, b + f[k].offset,
                         f[k].units, err);
      break;
    case STATE_INT:   u = (unsigned long long)*(const int *)(b + f[k].offset); break;
    case STATE_SIZE:  u = *(const size_t *)(b + f[k].offset); break;
    case STATE_ULONG: u = *(const unsigned long *)(b + f[k].offset); break;
    }
    if (f[k].kind != STATE_DOUBLE)
      status = state_put(st, name, ADEM_STATE_U64, 0, 1, 1, &u, f[k].units, err);
    if (status)
      return status;
  }
  return ADEM_OK;
}

adem_status state_get_fields(const adem_state *st, const char *group,
                             const state_field *f, size_t count, void *base,
                             adem_error *err)
{
  char *b = base;
  char name[128];
  size_t k;
  for (k = 0; k < count; k++) {
    const void *p;
    unsigned long long u;
    snprintf(name, sizeof name, "%s/%s", group, f[k].name);
    if (f[k].kind == STATE_DOUBLE) {
      if ((p = state_get(st, name, ADEM_STATE_F64, 0, 1, 1, NULL, err)) == NULL)
        return err ? err->status : ADEM_EFORMAT;
      memcpy(b + f[k].offset, p, sizeof(double));
      continue;
    }
    if ((p = state_get(st, name, ADEM_STATE_U64, 0, 1, 1, NULL, err)) == NULL)
      return ADEM_EFORMAT;
    u = *(const unsigned long long *)p;
    switch (f[k].kind) {
    case STATE_INT:
      if (u > INT_MAX)
        return adem_error_set(err, ADEM_EFORMAT, "checkpoint: %s = %llu is out of "
                              "range for an int", name, u);
      *(int *)(b + f[k].offset) = (int)u;
      break;
    case STATE_SIZE:
      if (u > (size_t)-1)
        return adem_error_set(err, ADEM_EFORMAT, "checkpoint: %s = %llu is out of "
                              "range for a size", name, u);
      *(size_t *)(b + f[k].offset) = (size_t)u;
      break;
    default:
      if (u > ULONG_MAX)
        return adem_error_set(err, ADEM_EFORMAT, "checkpoint: %s = %llu is out of "
                              "range for an unsigned long", name, u);
      *(unsigned long *)(b + f[k].offset) = (unsigned long)u;
      break;
    }
  }
  return ADEM_OK;
}

/* The enumerations are written through int (STATE_INT). */
typedef char assert_enum_is_int[sizeof(adem_rebound) == sizeof(int) &&
                                sizeof(adem_restructure) == sizeof(int) &&
                                sizeof(adem_deposit_end) == sizeof(int) ? 1 : -1];

#define F(type, field, kind, units) { #field, kind, offsetof(type, field), units }
static const state_field deposit_def_fields[] = {
  F(adem_deposit_def, N, STATE_SIZE, NULL),
  F(adem_deposit_def, r_p, STATE_DOUBLE, "m"),
  F(adem_deposit_def, U0, STATE_DOUBLE, "m/s"),
  F(adem_deposit_def, H, STATE_DOUBLE, "m"),
  F(adem_deposit_def, release_interval, STATE_DOUBLE, "s"),
  F(adem_deposit_def, top_gap, STATE_DOUBLE, "m"),
  F(adem_deposit_def, rest_window, STATE_DOUBLE, "s"),
  F(adem_deposit_def, rest_energy_fraction, STATE_DOUBLE, NULL),
  F(adem_deposit_def, rest_in_flight, STATE_DOUBLE, NULL),
  F(adem_deposit_def, time_limit, STATE_DOUBLE, "s"),
  F(adem_deposit_def, rebound, STATE_INT, NULL),
  F(adem_deposit_def, seed, STATE_ULONG, NULL),
  F(adem_deposit_def, restructure, STATE_INT, NULL),
};

static const state_field deposit_progress_fields[] = {
  F(adem_deposit_progress, released, STATE_SIZE, NULL),
  F(adem_deposit_progress, left, STATE_SIZE, NULL),
  F(adem_deposit_progress, rereleased, STATE_SIZE, NULL),
  F(adem_deposit_progress, reflected, STATE_SIZE, NULL),
  F(adem_deposit_progress, z_in_moves, STATE_SIZE, NULL),
  F(adem_deposit_progress, redraws, STATE_SIZE, NULL),
  F(adem_deposit_progress, in_flight, STATE_SIZE, NULL),
  F(adem_deposit_progress, z_in, STATE_DOUBLE, "m"),
  F(adem_deposit_progress, bed_top, STATE_DOUBLE, "m"),
  F(adem_deposit_progress, time, STATE_DOUBLE, "s"),
  F(adem_deposit_progress, last_event_time, STATE_DOUBLE, "s"),
  F(adem_deposit_progress, steps_flight, STATE_DOUBLE, NULL),
  F(adem_deposit_progress, steps_bed_stepped, STATE_DOUBLE, NULL),
  F(adem_deposit_progress, steps_bed_asleep, STATE_DOUBLE, NULL),
  F(adem_deposit_progress, end, STATE_INT, NULL),
};

/* The deposition's own bookkeeping beyond its progress. */
typedef struct {
  size_t events_seen;
  double last_release_time;
} deposit_book;

static const state_field deposit_book_fields[] = {
  F(deposit_book, events_seen, STATE_SIZE, NULL),
  F(deposit_book, last_release_time, STATE_DOUBLE, "s"),
};
#undef F
#define COUNT(a) (sizeof a / sizeof a[0])

const adem_world_def *adem_deposit_get_world_def(const adem_deposit *dep)
{
  return adem_world_get_def(dep->world);
}

/* The generator's state through gsl_rng_fwrite(), into memory. */
static adem_status save_rng(const gsl_rng *rng, adem_state *st, adem_error *err)
{
  char *bytes = NULL;
  size_t size = 0;
  adem_status status;
  FILE *fp = open_memstream(&bytes, &size);
  int failed = fp == NULL;
  if (!failed) {
    failed = gsl_rng_fwrite(fp, rng) != GSL_SUCCESS;
    failed |= fclose(fp) != 0;
  }
  if (failed) {
    free(bytes);
    return adem_error_set(err, ADEM_EIO, "checkpoint: cannot write the random "
                          "generator's state (gsl_rng_fwrite)");
  }
  if (!(status = state_put(st, "rng/generator", ADEM_STATE_TEXT, 0, 1, 1,
                           gsl_rng_name(rng), NULL, err)))
    status = state_put(st, "rng/state", ADEM_STATE_BYTES, 1, size, 1, bytes, NULL,
                       err);
  free(bytes);
  return status;
}

/* ... and back through gsl_rng_fread(), which takes exactly the size that
   gsl_rng_size() gives for this generator. */
static adem_status load_rng(gsl_rng *rng, const adem_state *st, adem_error *err)
{
  const char *name = state_get(st, "rng/generator", ADEM_STATE_TEXT, 0, 1, 1,
                               NULL, err);
  const void *bytes;
  FILE *fp;
  int failed;
  if (name == NULL)
    return ADEM_EFORMAT;
  if (strcmp(name, gsl_rng_name(rng)) != 0)
    return adem_error_set(err, ADEM_EFORMAT, "checkpoint: rng/generator is '%s'; "
                          "adem's generator is '%s'", name, gsl_rng_name(rng));
  bytes = state_get(st, "rng/state", ADEM_STATE_BYTES, 1, gsl_rng_size(rng), 1,
                    NULL, err);
  if (bytes == NULL)
    return ADEM_EFORMAT;
  if (gsl_rng_size(rng) == 0)
    return ADEM_OK;
  fp = fmemopen((void *)bytes, gsl_rng_size(rng), "rb");
  failed = fp == NULL || gsl_rng_fread(fp, rng) != GSL_SUCCESS;
  if (fp != NULL)
    fclose(fp);
  if (failed)
    return adem_error_set(err, ADEM_EFORMAT, "checkpoint: rng/state cannot be "
                          "read back (gsl_rng_fread)");
  return ADEM_OK;
}

adem_status adem_deposit_save(const adem_deposit *dep, adem_state **state,
                              adem_error *err)
{
  adem_state *st = adem_state_alloc();
  unsigned long long format = ADEM_STATE_FORMAT;
  deposit_book book;
  adem_status status;
  *state = NULL;
  if (st == NULL)
    return adem_error_set(err, ADEM_ENOMEM, "out of memory writing a checkpoint");
  book.events_seen = dep->events_seen;
  book.last_release_time = dep->last_release_time;
  if ((status = state_put(st, "format_version", ADEM_STATE_U64, 0, 1, 1, &format,
                          NULL, err)) ||
      (status = state_put(st, "adem_version", ADEM_STATE_TEXT, 0, 1, 1,
                          adem_version(), NULL, err)) ||
      (status = state_put_fields(st, "deposit/def", deposit_def_fields,
                                 COUNT(deposit_def_fields), &dep->def, err)) ||
      (status = state_put_fields(st, "deposit/progress", deposit_progress_fields,
                                 COUNT(deposit_progress_fields), &dep->progress,
                                 err)) ||
      (status = state_put_fields(st, "deposit/progress", deposit_book_fields,
                                 COUNT(deposit_book_fields), &book, err)) ||
      (status = save_rng(dep->rng, st, err)) ||
      (status = world_def_save(adem_world_get_def(dep->world), st, err)) ||
      (status = world_state_save(dep->world, st, err))) {
    adem_state_free(st);
    return status;
  }
  *state = st;
  return adem_error_clear(err);
}

adem_deposit *adem_deposit_load(const adem_state *st, adem_error *err)
{
  const unsigned long long *format;
  adem_world_def world;
  adem_deposit_def def;
  adem_deposit *dep;
  adem_deposit_progress progress;
  deposit_book book;
  if (adem_state_find(st, "format_version") == NULL) {
    adem_error_set(err, ADEM_EFORMAT, "not an adem deposition state: it has no "
                   "format_version");
    return NULL;
  }
  format = state_get(st, "format_version", ADEM_STATE_U64, 0, 1, 1, NULL, err);
  if (format == NULL)
    return NULL;
  if (*format != ADEM_STATE_FORMAT) {
    const adem_state_array *v = adem_state_find(st, "adem_version");
    adem_error_set(err, ADEM_EFORMAT, "checkpoint of format %llu (written by adem "
                   "%s); this is adem %s, which reads format %u: resume it with "
                   "the adem that wrote it", *format,
                   v && v->type == ADEM_STATE_TEXT ? (const char *)v->data : "?",
                   adem_version(), ADEM_STATE_FORMAT);
    return NULL;
  }
  memset(&def, 0, sizeof def);
  memset(&progress, 0, sizeof progress);
  if (world_def_load(&world, st, err) ||
      state_get_fields(st, "deposit/def", deposit_def_fields,
                       COUNT(deposit_def_fields), &def, err) ||
      state_get_fields(st, "deposit/progress", deposit_progress_fields,
                       COUNT(deposit_progress_fields), &progress, err) ||
      state_get_fields(st, "deposit/progress", deposit_book_fields,
                       COUNT(deposit_book_fields), &book, err))
    return NULL;
  if (adem_deposit_end_name(progress.end) == NULL ||
      progress.end > ADEM_DEPOSIT_PLACED) {
    adem_error_set(err, ADEM_EFORMAT, "checkpoint: deposit/progress/end = %d is "
                   "not a reason a deposition ends", (int)progress.end);
    return NULL;
  }
  dep = adem_deposit_alloc(&world, &def, err);
  if (dep == NULL)
    return NULL;
  dep->progress = progress;
  dep->events_seen = book.events_seen;
  dep->last_release_time = book.last_release_time;
  if (load_rng(dep->rng, st, err) || world_state_load(dep->world, st, err)) {
    adem_deposit_free(dep);
    return NULL;
  }
  adem_error_clear(err);
  return dep;
}
