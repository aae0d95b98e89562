/*
 * test_deposit.c -- the deposition protocol (doc/model.md §8) on a small,
 * fast case, its validation, and its reproducibility.  The full Table S2
 * runs are benchmarks (bench/table_s2) and the 'slow' suite.
 */
#include <math.h>
#include <string.h>

#include <adem/adem.h>

#include "testutil.h"

/* N = 150 spheres from H = 40 um: a few seconds. */
static void small_case(adem_world_def *w, adem_deposit_def *d)
{
  *w = adem_world_def_default();
  *d = adem_deposit_def_default();
  d->N = 150;
  d->H = 40e-6;
}

/* The small case with these changes, allocated. */
static adem_deposit *alloc_small(int threads, unsigned long seed, size_t N, double H,
                                 adem_restructure restructure)
{
  adem_world_def w;
  adem_deposit_def d;
  adem_deposit *dep;
  adem_error err;
  small_case(&w, &d);
  d.N = N;
  d.H = H;
  w.threads = threads;
  d.seed = seed;
  d.restructure = restructure;
  dep = adem_deposit_alloc(&w, &d, &err);
  ck_assert_msg(dep != NULL, "%s", err.message);
  return dep;
}

static adem_deposit *run_small(int threads, unsigned long seed, size_t N, double H)
{
  adem_deposit *dep = alloc_small(threads, seed, N, H, ADEM_RESTRUCTURE_DYNAMICS);
  adem_error err;
  while (adem_deposit_get_progress(dep).end == ADEM_DEPOSIT_RUNNING)
    ck_assert_int_eq(adem_deposit_advance(dep, 50000, &err), ADEM_OK);
  return dep;
}

START_TEST(test_small_deposition)
{
  adem_deposit *dep = run_small(1, 2385, 150, 40e-6);
  const adem_world *w = adem_deposit_world_const(dep);
  adem_deposit_progress p = adem_deposit_get_progress(dep);
  adem_world_view view = adem_world_get_view(w);
  adem_world_contact *contacts;
  size_t *ci, *cj, n_c, k;
  adem_packing_box box = { 20e-6, 20e-6, 0.0 };
  adem_packing_slab slab;
  adem_packing_contacts list;
  adem_packing_coordination_stats zs;
  double phi;
  adem_error err;

  /* it ended by the rest rule, with every sphere released and present */
  ck_assert_msg(p.end == ADEM_DEPOSIT_AT_REST_QUIET || p.end == ADEM_DEPOSIT_AT_REST_ENERGY,
                "ended: %s", adem_deposit_end_name(p.end));
  ck_assert_uint_eq(p.released, 150);
  ck_assert_uint_eq(view.n, 150);
  for (k = 0; k < view.n; k++) {
    ck_assert(isfinite(view.x[0][k]) && isfinite(view.x[1][k]) && isfinite(view.x[2][k]));
    ck_assert(view.x[0][k] >= 0 && view.x[0][k] < 20e-6);
    ck_assert(view.x[2][k] >= 0.9e-6 && view.x[2][k] < p.z_in);
  }
  /* every sphere rests on something: the bed, not a cloud */
  {
    size_t pp[150], wall[150];
    adem_world_get_coordination(w, pp, wall);
    for (k = 0; k < view.n; k++)
      ck_assert_msg(pp[k] + wall[k] > 0, "sphere %zu touches nothing (z = %g)", k,
                    view.x[2][k]);
  }
  /* phi and Z in the range of an adhesive loose packing (doc/model.md §10:
     well below random loose packing, 0.55, and Z near 2-3 in the bulk) */
  n_c = adem_world_get_contacts(w, NULL, 0);
  contacts = malloc(n_c * sizeof *contacts);
  ci = malloc(n_c * sizeof *ci);
  cj = malloc(n_c * sizeof *cj);
  adem_world_get_contacts(w, contacts, n_c);
  for (k = 0; k < n_c; k++) {
    ci[k] = contacts[k].i;
    cj[k] = contacts[k].j;
  }
  list.n_contacts = n_c;
  list.i = ci;
  list.j = cj;
  list.F_n = NULL;
  ck_assert_int_eq(adem_packing_default_slab(view.n, view.x[2], view.r, &box, 1e-6,
                                             NULL, &slab, &err), ADEM_OK);
  ck_assert_int_eq(adem_packing_slab_volume_fraction(view.n, view.x[2], view.r, &box,
                                                     &slab, &phi, &err), ADEM_OK);
  ck_assert_int_eq(adem_packing_coordination(view.n, view.x[2], &slab, &list, NULL,
                                             NULL, 0, &zs, &err), ADEM_OK);
  ck_assert_msg(phi > 0.05 && phi < 0.35, "phi = %g", phi);
  ck_assert_msg(zs.Z >= 1.8 && zs.Z <= 3.2, "Z = %g", zs.Z);
  free(contacts);
  free(ci);
  free(cj);
  adem_deposit_free(dep);
}
END_TEST

START_TEST(test_reproducible_and_thread_independent)
{
  /* 80 spheres, enough for the threaded loops (>= 64 items) to run threaded */
  adem_deposit *a = run_small(1, 917, 80, 25e-6), *b = run_small(2, 917, 80, 25e-6);
  adem_world_view va = adem_world_get_view(adem_deposit_world_const(a));
  adem_world_view vb = adem_world_get_view(adem_deposit_world_const(b));
  int c;
  ck_assert_uint_eq(va.n, vb.n);
  ck_assert_uint_eq(adem_world_steps(adem_deposit_world_const(a)),
                    adem_world_steps(adem_deposit_world_const(b)));
  for (c = 0; c < 3; c++) {
    ck_assert(memcmp(va.x[c], vb.x[c], va.n * sizeof(double)) == 0);
    ck_assert(memcmp(va.omega[c], vb.omega[c], va.n * sizeof(double)) == 0);
  }
  adem_deposit_free(a);
  adem_deposit_free(b);
}
END_TEST

static void run_to_end(adem_deposit *dep)
{
  adem_error err;
  while (adem_deposit_get_progress(dep).end == ADEM_DEPOSIT_RUNNING)
    ck_assert_int_eq(adem_deposit_advance(dep, 50000, &err), ADEM_OK);
}

/*
 * A copy of state made with adem_state_add(), array by array, without the
 * array called skip (if not NULL), and with *replace in place of the array
 * of its name (if not NULL).
 */
static adem_state *copy_state(const adem_state *state, const char *skip,
                              const adem_state_array *replace)
{
  adem_state *copy = adem_state_alloc();
  adem_error err;
  size_t k;
  ck_assert_ptr_nonnull(copy);
  for (k = 0; k < adem_state_count(state); k++) {
    const adem_state_array *a = adem_state_get(state, k);
    if (skip && strcmp(a->name, skip) == 0)
      continue;
    if (replace && strcmp(a->name, replace->name) == 0)
      a = replace;
    ck_assert_int_eq(adem_state_add(copy, a, &err), ADEM_OK);
  }
  return copy;
}

/* Loading copy fails with ADEM_EFORMAT and a message containing text. */
static void refused(adem_state *copy, const char *text)
{
  adem_error err;
  ck_assert_ptr_null(adem_deposit_load(copy, &err));
  ck_assert_int_eq(err.status, ADEM_EFORMAT);
  ck_assert_msg(strstr(err.message, text) != NULL, "'%s' does not name '%s'",
                err.message, text);
  adem_state_free(copy);
}

START_TEST(test_checkpoint_bitwise)
{
  /* Stop at an odd step (mid release interval, mid check period), save,
     throw the run away, load, finish: the same final state, bit for bit,
     as the run never interrupted.  Without sleeping (_i = 0), with it
     (_i = 1: the sleep state is part of the checkpoint), and a weakly
     adhesive bed that loses spheres through the open top (_i = 2). */
  adem_world_def w;
  adem_deposit_def d;
  adem_deposit *a, *b, *c;
  adem_error err;
  adem_state *state, *copy;
  adem_world_view va, vc;
  int k;
  small_case(&w, &d);
  w.threads = 1;
  w.sleep = _i == 1;
  d.N = 80;
  d.H = 25e-6;
  d.seed = 2385;
  if (_i == 2) {
    w.model.w = 1e-4;
    d.U0 = w.U0 = 2;
    d.time_limit = 1e-4;
  }
  a = adem_deposit_alloc(&w, &d, &err);
  ck_assert_msg(a != NULL, "%s", err.message);
  run_to_end(a);
  if (_i == 1)
    ck_assert_uint_gt(adem_world_asleep(adem_deposit_world_const(a)), 0);
  if (_i == 2)
    ck_assert_uint_gt(adem_deposit_get_progress(a).left, 0);

  b = adem_deposit_alloc(&w, &d, &err);
  ck_assert_int_eq(adem_deposit_advance(b, 23457, &err), ADEM_OK);
  ck_assert_int_eq(adem_deposit_save(b, &state, &err), ADEM_OK);
  adem_deposit_free(b);
  /* through a copy made array by array, as a file reader builds one */
  copy = copy_state(state, NULL, NULL);
  adem_state_free(state);
  c = adem_deposit_load(copy, &err);
  ck_assert_msg(c != NULL, "%s", err.message);
  adem_state_free(copy);
  run_to_end(c);

  va = adem_world_get_view(adem_deposit_world_const(a));
  vc = adem_world_get_view(adem_deposit_world_const(c));
  ck_assert_uint_eq(va.n, vc.n);
  ck_assert_uint_eq(adem_world_steps(adem_deposit_world_const(a)),
                    adem_world_steps(adem_deposit_world_const(c)));
  for (k = 0; k < 3; k++) {
    ck_assert(memcmp(va.x[k], vc.x[k], va.n * sizeof(double)) == 0);
    ck_assert(memcmp(va.v[k], vc.v[k], va.n * sizeof(double)) == 0);
    ck_assert(memcmp(va.omega[k], vc.omega[k], va.n * sizeof(double)) == 0);
  }
  adem_deposit_free(a);
  adem_deposit_free(c);
}
END_TEST

START_TEST(test_checkpoint_refused)
{
  adem_world_def w;
  adem_deposit_def d;
  adem_deposit *dep;
  adem_error err;
  adem_state *state, *copy;
  adem_state_array a;
  const adem_state_array *pos, *radius, *pair_i;
  unsigned long long u = 4;
  double *r;
  size_t k;
  small_case(&w, &d);
  w.threads = 1;
  d.N = 20;
  dep = adem_deposit_alloc(&w, &d, &err);
  /* far enough for contacts (pairs in the list) */
  ck_assert_int_eq(adem_deposit_advance(dep, 40000, &err), ADEM_OK);
  ck_assert_int_eq(adem_deposit_save(dep, &state, &err), ADEM_OK);
  adem_deposit_free(dep);
  pos = adem_state_find(state, "world/particles/position");
  ck_assert_ptr_nonnull(pos);
  ck_assert_int_eq(pos->type, ADEM_STATE_F64);
  ck_assert_int_eq(pos->rank, 2);
  ck_assert_uint_eq(pos->cols, 3);

  /* every array it reads is required, and the message names it */
  for (k = 0; k < adem_state_count(state); k++) {
    const char *name = adem_state_get(state, k)->name;
    if (strcmp(name, "adem_version") == 0)
      continue;
    refused(copy_state(state, name, NULL),
            strcmp(name, "format_version") == 0 ? "format_version" : name);
  }
  /* another format version */
  a = *adem_state_find(state, "format_version");
  a.data = &u;
  refused(copy_state(state, NULL, &a), "format 4");
  /* an array of another type, another shape, another length */
  a = *pos;
  a.type = ADEM_STATE_U64;
  refused(copy_state(state, NULL, &a), "world/particles/position is u64");
  a = *pos;
  a.rank = 1;
  a.rows = 3 * pos->rows;
  a.cols = 1;
  refused(copy_state(state, NULL, &a), "world/particles/position");
  a = *pos;
  a.rows = pos->rows - 1;
  refused(copy_state(state, NULL, &a), "world/particles/position has");
  /* values out of range */
  radius = adem_state_find(state, "world/particles/radius");
  r = malloc(radius->rows * sizeof *r);
  memcpy(r, radius->data, radius->rows * sizeof *r);
  r[1] *= 2.385;
  a = *radius;
  a.data = r;
  refused(copy_state(state, NULL, &a), "world/particles/radius[1]");
  free(r);
  pair_i = adem_state_find(state, "world/pairs/i");
  ck_assert_uint_gt(pair_i->rows, 0);
  {
    unsigned long long *v = malloc(pair_i->rows * sizeof *v);
    memcpy(v, pair_i->data, pair_i->rows * sizeof *v);
    v[0] = 1000;
    a = *pair_i;
    a.data = v;
    refused(copy_state(state, NULL, &a), "world/pairs[0]");
    memset(v, 0, pair_i->rows * sizeof *v);
    v[0] = 2;
    a = *adem_state_find(state, "world/wall/in_contact");
    ck_assert_uint_ge(a.rows, pair_i->rows);
    a.rows = pair_i->rows;
    a.data = v;
    a.name = "world/pairs/in_contact";
    refused(copy_state(state, NULL, &a), "world/pairs/in_contact[0] = 2");
    free(v);
  }
  a = *adem_state_find(state, "rng/generator");
  a.data = "taus2";
  refused(copy_state(state, NULL, &a), "taus2");
  a = *adem_state_find(state, "world/def/L_x");
  u = 0;
  a.type = ADEM_STATE_U64;
  a.data = &u;
  refused(copy_state(state, NULL, &a), "world/def/L_x is u64");
  /* no format version at all: not a state */
  copy = adem_state_alloc();
  refused(copy, "no format_version");

  /* the container refuses what is not an array */
  copy = adem_state_alloc();
  a = *pos;
  ck_assert_int_eq(adem_state_add(copy, &a, &err), ADEM_OK);
  ck_assert_int_eq(adem_state_add(copy, &a, &err), ADEM_EINVAL);
  a.name = "x";
  a.rank = 3;
  ck_assert_int_eq(adem_state_add(copy, &a, &err), ADEM_EINVAL);
  a.rank = 0;
  ck_assert_int_eq(adem_state_add(copy, &a, &err), ADEM_EINVAL);
  a.name = "";
  a.rank = 2;
  ck_assert_int_eq(adem_state_add(copy, &a, &err), ADEM_EINVAL);
  ck_assert_uint_eq(adem_state_count(copy), 1);
  ck_assert_ptr_null(adem_state_get(copy, 1));
  ck_assert_str_eq(adem_state_type_name(ADEM_STATE_BYTES), "bytes");
  ck_assert_ptr_null(adem_state_type_name((adem_state_type)9));
  adem_state_free(copy);
  adem_state_free(NULL);

  /* and the intact state loads */
  dep = adem_deposit_load(state, &err);
  ck_assert_msg(dep != NULL, "%s", err.message);
  adem_deposit_free(dep);
  adem_state_free(state);
}
END_TEST

START_TEST(test_validation)
{
  adem_world_def w;
  adem_deposit_def d;
  adem_error err;

  small_case(&w, &d);
  d.N = 0;
  ck_assert_ptr_null(adem_deposit_alloc(&w, &d, &err));
  ck_assert_ptr_nonnull(strstr(err.message, "N = 0"));

  small_case(&w, &d);
  d.r_p = 2e-6;   /* the world's radius range is 1 um */
  ck_assert_int_eq(adem_deposit_def_validate(&d, &w, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "r_p = 2e-06"));

  small_case(&w, &d);
  d.U0 = -0.5;
  ck_assert_int_eq(adem_deposit_def_validate(&d, &w, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "U0 = -0.5"));

  small_case(&w, &d);
  d.N = 200000;   /* cannot fit below H = 40 um in a 20 um box */
  ck_assert_int_eq(adem_deposit_def_validate(&d, &w, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "cannot fit"));

  small_case(&w, &d);
  w.wall = 0;
  ck_assert_int_eq(adem_deposit_def_validate(&d, &w, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "wall = 0"));

  small_case(&w, &d);
  d.rest_energy_fraction = NAN;
  ck_assert_int_eq(adem_deposit_def_validate(&d, &w, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "rest_energy_fraction = nan"));

  small_case(&w, &d);
  d.H = 1.5e-6;
  ck_assert_int_eq(adem_deposit_def_validate(&d, &w, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "too low"));
}
END_TEST

START_TEST(test_resolve_and_adhesion_number)
{
  adem_world_def w = adem_world_def_default();
  adem_deposit_def d = adem_deposit_def_default();
  ck_assert_int_eq(adem_deposit_def_resolve(&d, &w, NULL), ADEM_OK);
  ck_assert_rel(d.H, 80e-6, 1e-15);                 /* 4 L */
  ck_assert_rel(d.release_interval, 80e-6 / 0.5 / 50, 1e-15);
  ck_assert_rel(d.top_gap, 4e-6, 1e-15);
  ck_assert_rel(d.rest_window, 15e-6, 0.01);         /* doc/model.md §8: 15 us */
  /* Table S2: Ad = 0.030 / (2 2500 0.25 1e-6) = 24 */
  ck_assert_rel(adem_deposit_adhesion_number(&w, &d), 24.0, 1e-12);
}
END_TEST

/*
 * The rebound rule on one sphere thrown upward through the release plane:
 * N = 2 with the second release far off, so the first sphere is alone.
 * It is released, then set just below z_in moving up at 2 m/s (and
 * sideways at 0.1 m/s); within the next bookkeeping check (every 100
 * steps) it is above z_in and the rule acts.
 */
static adem_deposit *throw_up(adem_rebound rule, double *z_in)
{
  adem_world_def w;
  adem_deposit_def d;
  adem_deposit *dep;
  adem_error err;
  double x[3] = { 5e-6, 5e-6, 0 }, v[3] = { 0.1, 0, 2.0 };
  small_case(&w, &d);
  w.threads = 1;
  d.N = 2;
  d.release_interval = 1e-3;
  d.rebound = rule;
  dep = adem_deposit_alloc(&w, &d, &err);
  ck_assert_msg(dep != NULL, "%s", err.message);
  ck_assert_int_eq(adem_deposit_advance(dep, 1, &err), ADEM_OK);
  ck_assert_uint_eq(adem_deposit_get_progress(dep).released, 1);
  *z_in = adem_deposit_get_progress(dep).z_in;
  x[2] = *z_in - 0.05e-6;
  ck_assert_int_eq(adem_world_set_particle(adem_deposit_world(dep), 0, x, v, NULL,
                                           &err), ADEM_OK);
  ck_assert_int_eq(adem_deposit_advance(dep, 300, &err), ADEM_OK);
  ck_assert_int_eq(adem_deposit_get_progress(dep).end, ADEM_DEPOSIT_RUNNING);
  return dep;
}

START_TEST(test_rebound_remove)
{
  double z_in;
  adem_deposit *dep = throw_up(ADEM_REBOUND_REMOVE, &z_in);
  const adem_world *w = adem_deposit_world_const(dep);
  adem_deposit_progress p = adem_deposit_get_progress(dep);
  adem_world_energy e = adem_world_get_energy(w);
  double m = 2500 * (4.0 / 3.0) * M_PI * 1e-18;
  ck_assert_uint_eq(adem_world_get_view(w).n, 0);
  ck_assert_uint_eq(p.released, 1);
  ck_assert_uint_eq(p.left, 1);
  ck_assert_uint_eq(p.rereleased + p.reflected, 0);
  /* what it carried away is counted: the balance still holds the energy
     it had when thrown, m (0.1^2 + 2^2) / 2 + m g z, to the integrator's
     error (a few hundred steps of free flight) */
  ck_assert_rel(e.total, 0.5 * m * (0.01 + 4.0) + m * 9.81 * (z_in - 0.05e-6), 1e-9);
  ck_assert_rel(e.removed, e.total, 1e-15);
  adem_deposit_free(dep);
}
END_TEST

START_TEST(test_rebound_rerelease)
{
  double z_in;
  adem_deposit *dep = throw_up(ADEM_REBOUND_RERELEASE, &z_in);
  adem_world_view view = adem_world_get_view(adem_deposit_world_const(dep));
  adem_deposit_progress p = adem_deposit_get_progress(dep);
  ck_assert_uint_eq(view.n, 1);
  ck_assert_uint_eq(p.released, 1);
  ck_assert_uint_eq(p.rereleased, 1);
  ck_assert_uint_eq(p.left + p.reflected, 0);
  /* back at the release plane, moving straight down at U0 (plus what
     gravity added since: < 1e-5 m/s) */
  ck_assert(view.x[2][0] <= z_in &&
            view.x[2][0] > z_in - 300 * adem_world_dt(adem_deposit_world_const(dep)) * 0.5);
  ck_assert(view.v[0][0] == 0 && view.v[1][0] == 0);
  ck_assert_rel(view.v[2][0], -0.5, 2e-5);
  adem_deposit_free(dep);
}
END_TEST

START_TEST(test_rebound_lid)
{
  double z_in;
  adem_deposit *dep = throw_up(ADEM_REBOUND_LID, &z_in);
  adem_world_view view = adem_world_get_view(adem_deposit_world_const(dep));
  adem_deposit_progress p = adem_deposit_get_progress(dep);
  ck_assert_uint_eq(view.n, 1);
  ck_assert_uint_eq(p.reflected, 1);
  ck_assert_uint_eq(p.left + p.rereleased, 0);
  /* reflected where it was: moving down at the speed it rose with (less
     what gravity took over 300 steps, < 1e-5 m/s), sideways unchanged */
  ck_assert(fabs(view.x[2][0] - z_in) <
            300 * adem_world_dt(adem_deposit_world_const(dep)) * 2.0);
  ck_assert(view.v[0][0] == 0.1 && view.v[1][0] == 0);
  ck_assert_rel(view.v[2][0], -2.0, 1e-5);
  adem_deposit_free(dep);
}
END_TEST

/*
 * A non-adhesive deposition that comes to rest: spheres without adhesion
 * between them (w = 0: Hertz pairs) onto an adhesive substrate (wall_w =
 * 30 mJ/m^2), under the default open top.  Spheres that land on the
 * substrate stick; those that bounce off a sphere either land on the
 * substrate or leave through the top.  The run ends at rest, every sphere
 * it holds on the substrate, and released = held + left.
 */
START_TEST(test_non_adhesive_reaches_rest)
{
  adem_world_def w;
  adem_deposit_def d;
  adem_deposit *dep;
  adem_deposit_progress p;
  adem_error err;
  size_t wall[40], k, n;
  small_case(&w, &d);
  w.threads = 1;
  w.model.w = 0;
  w.wall_w = 0.03;
  d.N = 40;
  d.H = 20e-6;
  d.rest_window = 2e-5;   /* no oscillation period without adhesion */
  dep = adem_deposit_alloc(&w, &d, &err);
  ck_assert_msg(dep != NULL, "%s", err.message);
  run_to_end(dep);
  p = adem_deposit_get_progress(dep);
  n = adem_world_get_view(adem_deposit_world_const(dep)).n;
  ck_assert_msg(adem_deposit_end_is_packing(p.end), "ended: %s",
                adem_deposit_end_name(p.end));
  ck_assert_uint_eq(p.released, 40);
  ck_assert_uint_eq(n + p.left, 40);
  ck_assert_uint_eq(p.in_flight, 0);
  ck_assert_uint_gt(n, 20);
  adem_world_get_coordination(adem_deposit_world_const(dep), NULL, wall);
  for (k = 0; k < n; k++)
    ck_assert_msg(wall[k] == 1, "sphere %zu is not on the substrate", k);
  adem_deposit_free(dep);
}
END_TEST

START_TEST(test_rebound_default_and_names)
{
  adem_world_def w;
  adem_deposit_def d = adem_deposit_def_default();
  adem_error err;
  ck_assert_int_eq(d.rebound, ADEM_REBOUND_REMOVE);
  ck_assert_str_eq(adem_rebound_name(ADEM_REBOUND_REMOVE), "remove");
  ck_assert_str_eq(adem_rebound_name(ADEM_REBOUND_RERELEASE), "rerelease");
  ck_assert_str_eq(adem_rebound_name(ADEM_REBOUND_LID), "lid");
  ck_assert_ptr_null(adem_rebound_name((adem_rebound)3));
  small_case(&w, &d);
  d.rebound = (adem_rebound)3;
  ck_assert_int_eq(adem_deposit_def_validate(&d, &w, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "rebound = 3"));
  ck_assert(adem_deposit_end_is_packing(ADEM_DEPOSIT_AT_REST_QUIET));
  ck_assert(adem_deposit_end_is_packing(ADEM_DEPOSIT_AT_REST_ENERGY));
  ck_assert(!adem_deposit_end_is_packing(ADEM_DEPOSIT_TIME_LIMIT));
  ck_assert(!adem_deposit_end_is_packing(ADEM_DEPOSIT_RUNNING));
}
END_TEST

/*
 * Sleeping (world.h, sleep = 1): a small bed deposited with sleeping on
 * ends mostly asleep; its sleeping spheres do not move; a sphere dropped
 * onto the highest one wakes it (and the spheres it touches), and the
 * energy the sleepers had is booked as frozen.
 */
START_TEST(test_sleep_and_wake)
{
  adem_world_def wd;
  adem_deposit_def d;
  adem_deposit *dep;
  adem_world *w;
  adem_world_view view;
  adem_error err;
  size_t n, k, top = 0, asleep, wakeups;
  double *z0, x[3], v[3] = { 0, 0, -0.5 }, moved;
  small_case(&wd, &d);
  wd.threads = 1;
  wd.sleep = 1;
  d.N = 60;
  d.H = 25e-6;
  d.seed = 77;
  dep = adem_deposit_alloc(&wd, &d, &err);
  ck_assert_msg(dep != NULL, "%s", err.message);
  run_to_end(dep);
  w = adem_deposit_world(dep);
  view = adem_world_get_view(w);
  n = view.n;
  asleep = adem_world_asleep(w);
  ck_assert_msg(asleep >= n / 2, "%zu of %zu asleep", asleep, n);
  ck_assert(adem_world_get_energy(w).frozen > 0);
  /* the sleepers stay where they are, to the bit */
  z0 = malloc(n * sizeof *z0);
  for (k = 0; k < n; k++) {
    z0[k] = view.x[2][k];
    if (view.x[2][k] > view.x[2][top] && adem_world_is_asleep(w, k))
      top = k;
  }
  ck_assert(adem_world_is_asleep(w, top));
  moved = adem_world_particle_steps(w);
  wakeups = adem_world_wakeups(w);
  ck_assert_int_eq(adem_integrate_run(w, 200, &err), ADEM_OK);
  /* the bed at rest: nobody woke or fell asleep, and only the awake
     spheres were moved (particle-steps count them) */
  ck_assert_uint_eq(adem_world_wakeups(w), wakeups);
  ck_assert_uint_eq(adem_world_asleep(w), asleep);
  ck_assert(adem_world_particle_steps(w) - moved == 200.0 * (double)(n - asleep));
  view = adem_world_get_view(w);
  for (k = 0; k < n; k++)
    if (adem_world_is_asleep(w, k))
      ck_assert(view.x[2][k] == z0[k]);
  /* a sphere dropped onto the highest sleeper wakes it */
  wakeups = adem_world_wakeups(w);
  x[0] = view.x[0][top];
  x[1] = view.x[1][top];
  x[2] = view.x[2][top] + 2.2 * view.r[top];
  ck_assert_int_eq(adem_world_add(w, x, v, NULL, view.r[top], &err), ADEM_OK);
  for (k = 0; k < 40 && adem_world_is_asleep(w, top); k++)
    ck_assert_int_eq(adem_integrate_run(w, 100, &err), ADEM_OK);
  ck_assert_msg(!adem_world_is_asleep(w, top), "the sphere hit is still asleep");
  ck_assert_uint_gt(adem_world_wakeups(w), wakeups);
  free(z0);
  adem_deposit_free(dep);
}
END_TEST

/*
 * Particle-steps by phase (adem_deposit_progress): counted at the checks,
 * they add up to the particle-steps stepped (to within the sampling of a
 * check every 100 steps); without sleeping no bed sphere sleeps, with it
 * most of the bed's particle-steps are slept.
 */
START_TEST(test_phase_counts)
{
  int sleep;
  for (sleep = 0; sleep <= 1; sleep++) {
    adem_world_def wd;
    adem_deposit_def d;
    adem_deposit *dep;
    adem_error err;
    adem_deposit_progress p;
    double stepped;
    small_case(&wd, &d);
    wd.threads = 1;
    wd.sleep = sleep;
    d.N = 60;
    d.H = 25e-6;
    dep = adem_deposit_alloc(&wd, &d, &err);
    ck_assert_msg(dep != NULL, "%s", err.message);
    run_to_end(dep);
    p = adem_deposit_get_progress(dep);
    stepped = adem_world_particle_steps(adem_deposit_world_const(dep));
    ck_assert_msg(fabs(p.steps_flight + p.steps_bed_stepped - stepped) < 0.01 * stepped,
                  "sleep = %d: %g in flight + %g bed stepped against %g stepped", sleep,
                  p.steps_flight, p.steps_bed_stepped, stepped);
    ck_assert(p.steps_flight > 0 && p.steps_bed_stepped > 0);
    if (sleep)
      ck_assert_msg(p.steps_bed_asleep > p.steps_bed_stepped, "%g asleep, %g stepped",
                    p.steps_bed_asleep, p.steps_bed_stepped);
    else
      ck_assert(p.steps_bed_asleep == 0);
    adem_deposit_free(dep);
  }
}
END_TEST

/*
 * A dimer in mid-air does not fall asleep: two spheres that touch, at
 * rest far above the substrate, are slow (below sleep_speed U0 for the
 * first 2.5 ms of the fall) and feel a steady force (their weight) once
 * their neck has settled, so they pass every quiet test; but nothing
 * holds them up, and they fall, awake.  A sphere that touches the
 * substrate does fall asleep, and a sphere on top of it after it.
 */
START_TEST(test_no_sleep_in_mid_air)
{
  adem_world_def wd = adem_world_def_default();
  adem_world *w;
  adem_error err;
  adem_world_view view;
  const double r = 1e-6;
  double x1[3] = { 10e-6, 10e-6, 20e-6 }, x2[3] = { 10e-6 + 2 * r - 1e-9, 10e-6, 20e-6 };
  double x3[3] = { 5e-6, 5e-6, r }, x4[3] = { 5e-6, 5e-6, 3 * r - 1e-9 };
  double zero[3] = { 0, 0, 0 };
  size_t k;
  wd.sleep = 1;
  wd.threads = 1;
  w = adem_world_alloc(&wd, &err);
  ck_assert_msg(w != NULL, "%s", err.message);
  ck_assert_int_eq(adem_world_add(w, x1, zero, NULL, r, &err), ADEM_OK);
  ck_assert_int_eq(adem_world_add(w, x2, zero, NULL, r, &err), ADEM_OK);
  ck_assert_int_eq(adem_world_add(w, x3, zero, NULL, r, &err), ADEM_OK);
  ck_assert_int_eq(adem_world_add(w, x4, zero, NULL, r, &err), ADEM_OK);
  /* 40 sleep windows of the defaults (20 contact times each) */
  for (k = 0; k < 40; k++)
    ck_assert_int_eq(adem_integrate_run(w, 1000, &err), ADEM_OK);
  view = adem_world_get_view(w);
  ck_assert_uint_eq(adem_world_get_stats(w).contacts, 2);   /* the necks held */
  ck_assert_msg(!adem_world_is_asleep(w, 0) && !adem_world_is_asleep(w, 1),
                "the dimer fell asleep in mid-air");
  ck_assert(view.x[2][0] < x1[2] && view.x[2][1] < x2[2]);   /* and it falls */
  ck_assert_msg(adem_world_is_asleep(w, 2), "the sphere on the substrate is awake");
  ck_assert_msg(adem_world_is_asleep(w, 3), "the sphere on the sleeper is awake");
  adem_world_free(w);
}
END_TEST

/*
 * The default skin (adem_world_default_skin): 0.1 r_max, 0.2 r_max with
 * sleeping; and the skin changes no result: a small bed deposited with
 * sleeping at the default skin and at 0.1 r_max ends with the same
 * positions and velocities, to the bit, after different numbers of
 * pair-list rebuilds.
 */
START_TEST(test_default_skin_changes_no_result)
{
  adem_world_def wd;
  adem_deposit_def d;
  adem_deposit *dep[2];
  adem_error err;
  size_t rebuilds[2], k, c;
  int run;
  small_case(&wd, &d);
  ck_assert(adem_world_default_skin(&wd) == 0.1 * wd.r_max);
  wd.sleep = 1;
  ck_assert(adem_world_default_skin(&wd) == 0.2 * wd.r_max);
  wd.threads = 1;
  d.N = 60;
  d.H = 25e-6;
  d.seed = 5;
  for (run = 0; run < 2; run++) {
    wd.skin = run == 0 ? 0 : 0.1 * wd.r_max;
    dep[run] = adem_deposit_alloc(&wd, &d, &err);
    ck_assert_msg(dep[run] != NULL, "%s", err.message);
    run_to_end(dep[run]);
    rebuilds[run] = adem_world_get_stats(adem_deposit_world(dep[run])).rebuilds;
  }
  ck_assert(adem_world_get_def(adem_deposit_world(dep[0]))->skin == 0.2 * wd.r_max);
  ck_assert_uint_lt(rebuilds[0], rebuilds[1]);
  {
    adem_world_view a = adem_world_get_view(adem_deposit_world(dep[0]));
    adem_world_view b = adem_world_get_view(adem_deposit_world(dep[1]));
    ck_assert_uint_eq(a.n, b.n);
    ck_assert_uint_eq(adem_world_steps(adem_deposit_world(dep[0])),
                      adem_world_steps(adem_deposit_world(dep[1])));
    for (k = 0; k < a.n; k++)
      for (c = 0; c < 3; c++) {
        ck_assert(a.x[c][k] == b.x[c][k]);
        ck_assert(a.v[c][k] == b.v[c][k]);
      }
  }
  adem_deposit_free(dep[0]);
  adem_deposit_free(dep[1]);
}
END_TEST

/*
 * restructure = none (the ballistic-deposition limit): every sphere is
 * fixed where its vertical fall first meets the substrate or an earlier
 * sphere.  Checked as properties of the result, sphere by sphere in the
 * order of placement, not by a second copy of the algorithm.
 */
static adem_deposit *ballistic(unsigned long seed, size_t N, size_t per_call,
                               int save_half)
{
  adem_deposit *dep = alloc_small(1, seed, N, 40e-6, ADEM_RESTRUCTURE_NONE);
  adem_error err;
  while (adem_deposit_get_progress(dep).end == ADEM_DEPOSIT_RUNNING) {
    ck_assert_int_eq(adem_deposit_advance(dep, per_call, &err), ADEM_OK);
    if (save_half && adem_deposit_get_progress(dep).released >= N / 2) {
      adem_state *state;
      save_half = 0;
      ck_assert_int_eq(adem_deposit_save(dep, &state, &err), ADEM_OK);
      adem_deposit_free(dep);
      dep = adem_deposit_load(state, &err);
      adem_state_free(state);
      ck_assert_msg(dep != NULL, "%s", err.message);
    }
  }
  return dep;
}

START_TEST(test_ballistic_limit)
{
  const size_t N = 300;
  const double r = 1e-6, L = 20e-6, tol = 3e-9 * r;
  adem_deposit *dep = ballistic(11, N, 1000, 0), *again, *resumed;
  const adem_world *w = adem_deposit_world_const(dep);
  adem_deposit_progress p = adem_deposit_get_progress(dep);
  adem_world_view view = adem_world_get_view(w), v2;
  adem_world_stats stats = adem_world_get_stats(w);
  size_t i, j, pp[300], wall[300];

  ck_assert_int_eq(p.end, ADEM_DEPOSIT_PLACED);
  ck_assert(adem_deposit_end_is_packing(p.end));
  ck_assert_uint_eq(p.released, N);
  ck_assert_uint_eq(view.n, N);
  ck_assert_uint_eq(adem_world_steps(w), 0);
  for (i = 0; i < N; i++) {
    int supported = fabs(view.x[2][i] - r) <= tol;        /* on the substrate */
    ck_assert(view.v[0][i] == 0 && view.v[1][i] == 0 && view.v[2][i] == 0);
    ck_assert_msg(view.x[2][i] >= r - tol, "sphere %zu is in the substrate", i);
    for (j = 0; j < N; j++) {
      double dx = view.x[0][i] - view.x[0][j], dy = view.x[1][i] - view.x[1][j];
      double dz = view.x[2][i] - view.x[2][j], d2, dist, s = 2 * r;
      if (j == i)
        continue;
      dx -= L * floor(dx / L + 0.5);
      dy -= L * floor(dy / L + 0.5);
      d2 = dx * dx + dy * dy;
      dist = sqrt(d2 + dz * dz);
      /* no two spheres overlap (beyond the contact's 1e-9 r_p) */
      ck_assert_msg(dist >= s - tol, "spheres %zu and %zu overlap by %g m", i, j,
                    s - dist);
      if (j > i)
        continue;
      /* an earlier sphere in i's column was met on the way down: i stayed
         above its centre (and so, not overlapping it, above its cap)... */
      if (d2 < s * s)
        ck_assert_msg(dz > 0, "sphere %zu fell through sphere %zu", i, j);
      /* ...and i rests on the substrate or touches an earlier sphere below */
      if (dist <= s + tol && dz > 0)
        supported = 1;
    }
    ck_assert_msg(supported, "sphere %zu (z = %g m) touches nothing below it", i,
                  view.x[2][i]);
  }
  /* the world holds each first touch as a contact, and nothing else */
  ck_assert_uint_eq(stats.contacts + stats.wall_contacts, N);
  adem_world_get_coordination(w, pp, wall);
  for (i = 0; i < N; i++)
    ck_assert_msg(pp[i] + wall[i] > 0, "sphere %zu has no contact", i);

  /* reproducible, seed-dependent, and a checkpoint halfway changes nothing */
  again = ballistic(11, N, 7, 0);
  resumed = ballistic(11, N, 10, 1);
  v2 = adem_world_get_view(adem_deposit_world_const(again));
  ck_assert_mem_eq(v2.x[2], view.x[2], N * sizeof(double));
  ck_assert_mem_eq(v2.x[0], view.x[0], N * sizeof(double));
  v2 = adem_world_get_view(adem_deposit_world_const(resumed));
  ck_assert_mem_eq(v2.x[2], view.x[2], N * sizeof(double));
  ck_assert_mem_eq(v2.x[1], view.x[1], N * sizeof(double));
  adem_deposit_free(again);
  adem_deposit_free(resumed);
  again = ballistic(12, N, 1000, 0);
  v2 = adem_world_get_view(adem_deposit_world_const(again));
  ck_assert(memcmp(v2.x[2], view.x[2], N * sizeof(double)) != 0);
  adem_deposit_free(again);

  ck_assert_str_eq(adem_restructure_name(ADEM_RESTRUCTURE_DYNAMICS), "dynamics");
  ck_assert_str_eq(adem_restructure_name(ADEM_RESTRUCTURE_NONE), "none");
  ck_assert_ptr_null(adem_restructure_name((adem_restructure)2));
  ck_assert_int_eq(adem_deposit_def_default().restructure, ADEM_RESTRUCTURE_DYNAMICS);
  adem_deposit_free(dep);
}
END_TEST

START_TEST(test_restructure_validated)
{
  adem_world_def w;
  adem_deposit_def d;
  adem_error err;
  small_case(&w, &d);
  d.restructure = (adem_restructure)2;
  ck_assert_int_eq(adem_deposit_def_validate(&d, &w, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "restructure = 2"));
}
END_TEST

static Suite *deposit_suite(void)
{
  Suite *s = suite_create("deposit");
  TCase *tc = tcase_create("core");
  /* The longer depositions (several N = 150 runs) are a case of their own,
     so that a slow checker (valgrind in CI) can leave them out with
     CK_RUN_CASE=core; "core" still runs whole depositions (N = 80). */
  TCase *runs = tcase_create("runs");
  tcase_set_timeout(tc, 240);
  tcase_set_timeout(runs, 240);
  tcase_add_test(tc, test_validation);
  tcase_add_test(tc, test_resolve_and_adhesion_number);
  tcase_add_loop_test(tc, test_checkpoint_bitwise, 0, 3);
  tcase_add_test(tc, test_checkpoint_refused);
  tcase_add_test(tc, test_rebound_remove);
  tcase_add_test(tc, test_rebound_rerelease);
  tcase_add_test(tc, test_rebound_lid);
  tcase_add_test(tc, test_rebound_default_and_names);
  tcase_add_test(tc, test_ballistic_limit);
  tcase_add_test(tc, test_restructure_validated);
  tcase_add_test(runs, test_small_deposition);
  tcase_add_test(runs, test_reproducible_and_thread_independent);
  tcase_add_test(runs, test_sleep_and_wake);
  tcase_add_test(runs, test_no_sleep_in_mid_air);
  tcase_add_test(runs, test_phase_counts);
  tcase_add_test(runs, test_default_skin_changes_no_result);
  tcase_add_test(runs, test_non_adhesive_reaches_rest);
  suite_add_tcase(s, tc);
  suite_add_tcase(s, runs);
  return s;
}

ADEM_TEST_MAIN(deposit_suite)
