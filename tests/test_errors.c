/*
 * test_errors.c -- the structured part of adem_error (adem/error.h): every
 * check of one parameter's rule in the set-up functions names the
 * parameter in err.field, the rule in err.rule and the rule in words in
 * err.allowed, each set by the check itself.
 *
 * One table row per check: which function, which input it spoils (by
 * offset into the inputs below, so that a row reads as the field it
 * names), the bad value, and the field and rule the error must carry.
 * Each row asserts the status, err.field, err.rule, that err.allowed is
 * not empty, and that the message is "<field> = <value>..." ending in
 * ": <allowed>": a check that wrote only a message would fail its row.
 * The messages themselves are the other suites' business (test_params.c,
 * test_packing.c, ...; the tools' tests compare them too).
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include <adem/adem.h>

#include "testutil.h"

/* Particles of the neighbour search and of the packing measures: a
   column of twelve spheres of radius 1 um, 1 um apart in height. */
#define N_SPHERES 12
#define N_CONTACTS 3
#define N_FORCE_BINS 3
#define N_PROFILE_BINS 64

/* Every input of every function below, valid as inputs_default() fills it. */
typedef struct {
  adem_world_def world;          /* adem_world_def_validate() */
  adem_deposit_def deposit;      /* adem_deposit_def_validate(), with ... */
  adem_world_def deposit_world;  /* ... this world */
  struct {
    double R, m_eff, E_eff, G_eff, w;
  } effective;                   /* adem_jkr_pair_effective() */
  struct {
    double r_i, r_j, w;
    adem_material mat_i, mat_j, wall;
  } pair;                        /* adem_jkr_pair(), adem_jkr_pair_wall() */
  struct {
    size_t n;
    double d_max;
  } table;                       /* adem_jkr_table_alloc() */
  adem_material material;        /* adem_material_validate(), name NULL */
  adem_model model;              /* adem_model_validate(), name NULL */
  double e_n;                    /* adem_model_alpha_from_restitution() */
  int threads;                   /* adem_world_set_threads() */
  adem_cells_def cells;          /* adem_cells_def_validate(), _alloc(), and
                                    with the spheres, adem_cells_build() */
  double x[N_SPHERES], y[N_SPHERES], z[N_SPHERES], r[N_SPHERES];
  adem_packing_box box;          /* the adem_packing_* functions */
  adem_packing_slab slab;
  double r_ref, dz;
  size_t ci[N_CONTACTS], cj[N_CONTACTS];
  double F_n[N_CONTACTS];
  int include_wall;
  double F_scale;
  size_t n_bins;
  double edges[N_FORCE_BINS + 1];
  struct {
    double x[3], v[3], omega[3], r;
    size_t i;
  } particle;                    /* adem_world_add(), _set_particle(),
                                    _set_velocity() on in->world */
} inputs;

static void inputs_default(inputs *in)
{
  size_t k;
  memset(in, 0, sizeof *in);
  in->world = adem_world_def_default();
  in->deposit = adem_deposit_def_default();
  in->deposit_world = adem_world_def_default();
  in->effective.R = 0.5e-6;
  in->effective.m_eff = 5.2e-15;
  in->effective.E_eff = 5.6e7;
  in->effective.G_eff = 2.1e7;
  in->effective.w = 0.03;
  in->pair.r_i = 1e-6;
  in->pair.r_j = 2.385e-6;
  in->pair.w = 0.03;
  in->pair.mat_i = in->pair.mat_j = in->pair.wall = adem_material_default();
  in->table.n = 1024;
  in->table.d_max = 64;
  in->material = adem_material_default();
  in->model = adem_model_default();
  in->e_n = 0.7;
  in->threads = 1;
  in->cells = adem_cells_def_default();
  for (k = 0; k < N_SPHERES; k++) {
    in->x[k] = (double)(k % 4) * 5e-6;
    in->y[k] = (double)(k / 4) * 5e-6;
    in->z[k] = 1e-6 * (double)(k + 1);
    in->r[k] = 1e-6;
  }
  in->box.L_x = in->box.L_y = 20e-6;
  in->box.z_wall = 0;
  in->slab.z_lo = 2e-6;
  in->slab.z_hi = 8e-6;
  in->r_ref = 0;
  in->dz = 0.5e-6;
  in->ci[0] = 0; in->cj[0] = 1;
  in->ci[1] = 1; in->cj[1] = 2;
  in->ci[2] = 0; in->cj[2] = ADEM_PACKING_WALL;
  for (k = 0; k < N_CONTACTS; k++)
    in->F_n[k] = 2.385e-7 * (double)(k + 1);
  in->include_wall = 1;
  in->F_scale = 2.385e-7;
  in->particle.x[0] = in->particle.x[1] = 5e-6;
  in->particle.x[2] = 3e-6;
  in->particle.r = in->world.r_max;
  in->n_bins = N_FORCE_BINS;
  for (k = 0; k <= N_FORCE_BINS; k++)
    in->edges[k] = 0.5 * (double)k;
}

/* The function a row calls. */
typedef enum {
  CALL_WORLD_DEF, CALL_SET_THREADS, CALL_DEPOSIT_DEF, CALL_PAIR_EFFECTIVE,
  CALL_PAIR, CALL_PAIR_WALL, CALL_TABLE, CALL_MATERIAL, CALL_MODEL, CALL_ALPHA,
  CALL_CELLS_DEF, CALL_CELLS_ALLOC, CALL_CELLS_BUILD, CALL_PHI, CALL_DEFAULT_SLAB,
  CALL_PROFILE, CALL_COORDINATION, CALL_FORCES, CALL_WORLD_ADD,
  CALL_SET_PARTICLE, CALL_SET_VELOCITY, N_CALLS
} call_kind;

static const char *const call_names[N_CALLS] = {
  "adem_world_def_validate", "adem_world_set_threads",
  "adem_deposit_def_validate", "adem_jkr_pair_effective", "adem_jkr_pair",
  "adem_jkr_pair_wall", "adem_jkr_table_alloc", "adem_material_validate",
  "adem_model_validate", "adem_model_alpha_from_restitution",
  "adem_cells_def_validate", "adem_cells_alloc", "adem_cells_build",
  "adem_packing_slab_volume_fraction", "adem_packing_default_slab",
  "adem_packing_profile", "adem_packing_coordination",
  "adem_packing_force_histogram", "adem_world_add", "adem_world_set_particle",
  "adem_world_set_velocity"
};

static adem_status call(inputs *in, call_kind kind, adem_error *err)
{
  adem_pair pair;
  adem_packing_slab slab;
  adem_packing_contacts contacts;
  double phi[N_PROFILE_BINS], alpha;
  size_t n_bins, hist[N_FORCE_BINS];
  adem_status status;

  contacts.n_contacts = N_CONTACTS;
  contacts.i = in->ci;
  contacts.j = in->cj;
  contacts.F_n = in->F_n;
  switch (kind) {
  case CALL_WORLD_DEF:
    return adem_world_def_validate(&in->world, err);
  case CALL_SET_THREADS: {
    adem_world *w = adem_world_alloc(&in->world, err);
    ck_assert_ptr_nonnull(w);
    status = adem_world_set_threads(w, in->threads, err);
    adem_world_free(w);
    return status;
  }
  case CALL_DEPOSIT_DEF:
    return adem_deposit_def_validate(&in->deposit, &in->deposit_world, err);
  case CALL_PAIR_EFFECTIVE:
    return adem_jkr_pair_effective(in->effective.R, in->effective.m_eff,
                                   in->effective.E_eff, in->effective.G_eff,
                                   in->effective.w, &pair, err);
  case CALL_PAIR:
    return adem_jkr_pair(in->pair.r_i, &in->pair.mat_i, in->pair.r_j,
                         &in->pair.mat_j, in->pair.w, &pair, err);
  case CALL_PAIR_WALL:
    return adem_jkr_pair_wall(in->pair.r_i, &in->pair.mat_i, &in->pair.wall,
                              in->pair.w, &pair, err);
  case CALL_TABLE: {
    adem_jkr_table *table = adem_jkr_table_alloc(in->table.n, in->table.d_max,
                                                 err);
    adem_jkr_table_free(table);
    return table != NULL ? ADEM_OK : err->status;
  }
  case CALL_MATERIAL:
    return adem_material_validate(&in->material, NULL, err);
  case CALL_MODEL:
    return adem_model_validate(&in->model, NULL, err);
  case CALL_ALPHA:
    return adem_model_alpha_from_restitution(in->e_n, &alpha, err);
  case CALL_CELLS_DEF:
    return adem_cells_def_validate(&in->cells, err);
  case CALL_CELLS_ALLOC: {
    adem_cells *c = adem_cells_alloc(&in->cells, err);
    adem_cells_free(c);
    return c != NULL ? ADEM_OK : err->status;
  }
  case CALL_CELLS_BUILD: {
    /* The definition is checked by adem_cells_alloc(); a period too short
       for the minimum image only by the build, which knows r_max. */
    adem_cells *c = adem_cells_alloc(&in->cells, err);
    ck_assert_ptr_nonnull(c);
    status = adem_cells_build(c, N_SPHERES, in->x, in->y, in->z, in->r, err);
    adem_cells_free(c);
    return status;
  }
  case CALL_PHI:
    return adem_packing_slab_volume_fraction(N_SPHERES, in->z, in->r, &in->box,
                                             &in->slab, phi, err);
  case CALL_DEFAULT_SLAB:
    return adem_packing_default_slab(N_SPHERES, in->z, in->r, &in->box,
                                     in->r_ref, NULL, &slab, err);
  case CALL_PROFILE:
    return adem_packing_profile(N_SPHERES, in->z, in->r, &in->box, in->dz, phi,
                                N_PROFILE_BINS, &n_bins, NULL, err);
  case CALL_COORDINATION:
    return adem_packing_coordination(N_SPHERES, in->z, &in->slab, &contacts,
                                     NULL, NULL, 0, NULL, err);
  case CALL_FORCES:
    return adem_packing_force_histogram(N_SPHERES, &contacts, in->include_wall,
                                        in->F_scale, in->edges, in->n_bins, hist,
                                        NULL, err);
  case CALL_WORLD_ADD:
  case CALL_SET_PARTICLE:
  case CALL_SET_VELOCITY: {
    /* add, or add a valid particle and then set it to the inputs */
    const double x[3] = { 5e-6, 5e-6, 3e-6 }, v[3] = { 0, 0, 0 };
    adem_world *w = adem_world_alloc(&in->world, err);
    ck_assert_ptr_nonnull(w);
    if (kind == CALL_WORLD_ADD) {
      status = adem_world_add(w, in->particle.x, in->particle.v, in->particle.omega,
                              in->particle.r, err);
    } else {
      ck_assert_int_eq(adem_world_add(w, x, v, NULL, in->world.r_max, err), ADEM_OK);
      status = kind == CALL_SET_PARTICLE
                   ? adem_world_set_particle(w, in->particle.i, in->particle.x,
                                             in->particle.v, in->particle.omega, err)
                   : adem_world_set_velocity(w, in->particle.i, in->particle.v, err);
    }
    adem_world_free(w);
    return status;
  }
  case N_CALLS:
    break;
  }
  ck_abort_msg("unknown call %d", (int)kind);
  return ADEM_OK;
}

/* How a row writes its bad value into the inputs. */
typedef enum { V_DOUBLE, V_INT, V_SIZE } value_kind;

typedef struct {
  call_kind call;
  size_t offset, size;   /* of the spoiled member in `inputs` */
  value_kind kind;
  double value;          /* the bad value, converted to the member's type */
  const char *field;     /* err.field wanted */
  adem_rule rule;        /* err.rule wanted */
} rule_case;

/* A member of `inputs` and how to write it. */
#define AT(member, kind) offsetof(inputs, member), \
                         sizeof(((inputs *)0)->member), kind
#define D(member) AT(member, V_DOUBLE)
#define I(member) AT(member, V_INT)
#define S(member) AT(member, V_SIZE)

static const rule_case rule_cases[] = {
  /* world.c: adem_world_def_validate() and what it delegates */
  { CALL_WORLD_DEF, D(world.L_x), 0, "L_x", ADEM_RULE_POSITIVE },
  { CALL_WORLD_DEF, D(world.L_y), NAN, "L_y", ADEM_RULE_POSITIVE },
  { CALL_WORLD_DEF, I(world.wall), 2, "wall", ADEM_RULE_CHOICE },
  { CALL_WORLD_DEF, D(world.z_wall), INFINITY, "z_wall", ADEM_RULE_FINITE },
  { CALL_WORLD_DEF, D(world.gravity), -9.81, "gravity", ADEM_RULE_NONNEGATIVE },
  { CALL_WORLD_DEF, D(world.wall_w), NAN, "wall_w", ADEM_RULE_RANGE },
  { CALL_WORLD_DEF, D(world.material.E), -2.385e8, "material.E", ADEM_RULE_POSITIVE },
  { CALL_WORLD_DEF, D(world.wall_material.nu), 0.5, "wall_material.nu",
    ADEM_RULE_POISSON },
  { CALL_WORLD_DEF, D(world.model.theta_crit), 1, "model.theta_crit",
    ADEM_RULE_UNIT_OPEN },
  { CALL_WORLD_DEF, I(world.model.break_rule), 7, "model.break_rule",
    ADEM_RULE_CHOICE },
  { CALL_WORLD_DEF, D(world.r_min), -1e-6, "r_min", ADEM_RULE_POSITIVE },
  { CALL_WORLD_DEF, D(world.r_max), 0.5e-6, "r_max", ADEM_RULE_RANGE },
  { CALL_WORLD_DEF, D(world.U0), 0, "U0", ADEM_RULE_POSITIVE },
  { CALL_WORLD_DEF, D(world.skin), -1e-7, "skin", ADEM_RULE_NONNEGATIVE },
  { CALL_WORLD_DEF, I(world.threads), -1, "threads", ADEM_RULE_NONNEGATIVE },
  { CALL_WORLD_DEF, D(world.dt), -1e-9, "dt", ADEM_RULE_NONNEGATIVE },
  { CALL_WORLD_DEF, I(world.unchecked_dt), 2, "unchecked_dt", ADEM_RULE_CHOICE },
  { CALL_WORLD_DEF, I(world.sleep), -1, "sleep", ADEM_RULE_CHOICE },
  { CALL_WORLD_DEF, D(world.sleep_speed), 0, "sleep_speed", ADEM_RULE_POSITIVE },
  { CALL_WORLD_DEF, D(world.sleep_force), INFINITY, "sleep_force",
    ADEM_RULE_POSITIVE },
  { CALL_WORLD_DEF, D(world.sleep_window), 0.5, "sleep_window", ADEM_RULE_RANGE },
  /* ... the period against the reach of a pair, and (timestep.c) the step
     against the contact time */
  { CALL_WORLD_DEF, D(world.L_x), 4.2e-6, "L_x", ADEM_RULE_RANGE },
  { CALL_WORLD_DEF, D(world.L_y), 4.2e-6, "L_y", ADEM_RULE_RANGE },
  { CALL_WORLD_DEF, D(world.dt), 1e-6, "dt", ADEM_RULE_RANGE },
  { CALL_SET_THREADS, I(threads), -2, "threads", ADEM_RULE_NONNEGATIVE },

  /* deposit.c: adem_deposit_def_validate() */
  { CALL_DEPOSIT_DEF, S(deposit.N), 0, "N", ADEM_RULE_RANGE },
  { CALL_DEPOSIT_DEF, S(deposit.N), 2e8, "N", ADEM_RULE_RANGE },
  { CALL_DEPOSIT_DEF, D(deposit.r_p), NAN, "r_p", ADEM_RULE_POSITIVE },
  { CALL_DEPOSIT_DEF, D(deposit.U0), -1, "U0", ADEM_RULE_POSITIVE },
  { CALL_DEPOSIT_DEF, D(deposit.H), -1, "H", ADEM_RULE_NONNEGATIVE },
  { CALL_DEPOSIT_DEF, D(deposit.H), 1e-6, "H", ADEM_RULE_RANGE },
  { CALL_DEPOSIT_DEF, D(deposit.release_interval), -1, "release_interval",
    ADEM_RULE_NONNEGATIVE },
  { CALL_DEPOSIT_DEF, D(deposit.top_gap), INFINITY, "top_gap",
    ADEM_RULE_NONNEGATIVE },
  { CALL_DEPOSIT_DEF, D(deposit.rest_window), NAN, "rest_window",
    ADEM_RULE_NONNEGATIVE },
  { CALL_DEPOSIT_DEF, D(deposit.rest_energy_fraction), -1e-6,
    "rest_energy_fraction", ADEM_RULE_NONNEGATIVE },
  { CALL_DEPOSIT_DEF, D(deposit.rest_in_flight), 1.5, "rest_in_flight",
    ADEM_RULE_RANGE },
  { CALL_DEPOSIT_DEF, D(deposit.time_limit), -2.385, "time_limit",
    ADEM_RULE_NONNEGATIVE },
  { CALL_DEPOSIT_DEF, I(deposit.rebound), 3, "rebound", ADEM_RULE_CHOICE },
  { CALL_DEPOSIT_DEF, I(deposit.restructure), -1, "restructure",
    ADEM_RULE_CHOICE },
  { CALL_DEPOSIT_DEF, D(deposit_world.U0), -0.5, "U0", ADEM_RULE_POSITIVE },

  /* jkr.c: pair properties and the table */
  { CALL_PAIR_EFFECTIVE, D(effective.R), 0, "pair.R", ADEM_RULE_POSITIVE },
  { CALL_PAIR_EFFECTIVE, D(effective.m_eff), NAN, "pair.m_eff", ADEM_RULE_POSITIVE },
  { CALL_PAIR_EFFECTIVE, D(effective.E_eff), -5.6e7, "pair.E_eff",
    ADEM_RULE_POSITIVE },
  { CALL_PAIR_EFFECTIVE, D(effective.G_eff), INFINITY, "pair.G_eff",
    ADEM_RULE_POSITIVE },
  { CALL_PAIR_EFFECTIVE, D(effective.w), -0.03, "pair.w", ADEM_RULE_NONNEGATIVE },
  { CALL_PAIR, D(pair.r_i), 0, "r_i", ADEM_RULE_POSITIVE },
  { CALL_PAIR, D(pair.r_j), NAN, "r_j", ADEM_RULE_POSITIVE },
  { CALL_PAIR, D(pair.mat_i.rho), 0, "material_i.rho", ADEM_RULE_POSITIVE },
  { CALL_PAIR, D(pair.mat_j.nu), -1, "material_j.nu", ADEM_RULE_POISSON },
  { CALL_PAIR, D(pair.w), NAN, "pair.w", ADEM_RULE_NONNEGATIVE },
  { CALL_PAIR_WALL, D(pair.r_i), -1e-6, "r_i", ADEM_RULE_POSITIVE },
  { CALL_PAIR_WALL, D(pair.wall.E), 0, "wall.E", ADEM_RULE_POSITIVE },
  { CALL_TABLE, S(table.n), 15, "n", ADEM_RULE_RANGE },
  { CALL_TABLE, D(table.d_max), 0, "d_max", ADEM_RULE_RANGE },

  /* params.c, directly */
  { CALL_MATERIAL, D(material.E), INFINITY, "material.E", ADEM_RULE_POSITIVE },
  { CALL_MATERIAL, D(material.nu), 0.7, "material.nu", ADEM_RULE_POISSON },
  { CALL_MATERIAL, D(material.rho), NAN, "material.rho", ADEM_RULE_POSITIVE },
  { CALL_MODEL, D(model.w), -0.001, "model.w", ADEM_RULE_NONNEGATIVE },
  { CALL_MODEL, D(model.mu_f), NAN, "model.mu_f", ADEM_RULE_NONNEGATIVE },
  { CALL_MODEL, D(model.theta_crit), 0, "model.theta_crit", ADEM_RULE_UNIT_OPEN },
  { CALL_MODEL, D(model.alpha_n), -0.01, "model.alpha_n", ADEM_RULE_NONNEGATIVE },
  { CALL_MODEL, I(model.break_rule), 2, "model.break_rule", ADEM_RULE_CHOICE },
  { CALL_MODEL, I(model.rolling_radius), -1, "model.rolling_radius",
    ADEM_RULE_CHOICE },
  { CALL_ALPHA, D(e_n), 1.2, "e_n", ADEM_RULE_UNIT_HALF_OPEN },

  /* cells.c */
  { CALL_CELLS_DEF, D(cells.L_x), 0, "cells.L_x", ADEM_RULE_POSITIVE },
  { CALL_CELLS_DEF, D(cells.L_y), INFINITY, "cells.L_y", ADEM_RULE_POSITIVE },
  { CALL_CELLS_DEF, D(cells.z_min), NAN, "cells.z_min", ADEM_RULE_FINITE },
  { CALL_CELLS_DEF, D(cells.range), -1e-9, "cells.range", ADEM_RULE_NONNEGATIVE },
  { CALL_CELLS_ALLOC, D(cells.skin), 0, "cells.skin", ADEM_RULE_POSITIVE },
  { CALL_CELLS_BUILD, D(x[3]), NAN, "x[3]", ADEM_RULE_FINITE },
  { CALL_CELLS_BUILD, D(y[0]), INFINITY, "y[0]", ADEM_RULE_FINITE },
  { CALL_CELLS_BUILD, D(z[11]), -INFINITY, "z[11]", ADEM_RULE_FINITE },
  { CALL_CELLS_BUILD, D(z[5]), -1e-6, "z[5]", ADEM_RULE_RANGE },
  { CALL_CELLS_BUILD, D(r[7]), 0, "r[7]", ADEM_RULE_POSITIVE },
  { CALL_CELLS_BUILD, D(cells.L_x), 4e-6, "cells.L_x", ADEM_RULE_RANGE },
  { CALL_CELLS_BUILD, D(cells.L_y), 4e-6, "cells.L_y", ADEM_RULE_RANGE },

  /* packing.c: the shared checks through one function each, and each
     function's own parameters */
  { CALL_PHI, D(box.L_x), 0, "box.L_x", ADEM_RULE_POSITIVE },
  { CALL_PROFILE, D(box.L_y), NAN, "box.L_y", ADEM_RULE_POSITIVE },
  { CALL_DEFAULT_SLAB, D(box.z_wall), INFINITY, "box.z_wall", ADEM_RULE_FINITE },
  { CALL_PHI, D(slab.z_lo), NAN, "slab.z_lo", ADEM_RULE_FINITE },
  { CALL_COORDINATION, D(slab.z_hi), INFINITY, "slab.z_hi", ADEM_RULE_FINITE },
  { CALL_PHI, D(slab.z_hi), 2e-6, "slab.z_hi", ADEM_RULE_RANGE },
  { CALL_PHI, D(z[4]), NAN, "z[4]", ADEM_RULE_FINITE },
  { CALL_COORDINATION, D(z[9]), INFINITY, "z[9]", ADEM_RULE_FINITE },
  { CALL_PROFILE, D(z[3]), -0.5e-6, "z[3]", ADEM_RULE_RANGE },
  { CALL_DEFAULT_SLAB, D(r[2]), -1.1e-6, "r[2]", ADEM_RULE_POSITIVE },
  { CALL_DEFAULT_SLAB, D(r_ref), -1e-6, "r_ref", ADEM_RULE_NONNEGATIVE },
  { CALL_PROFILE, D(dz), NAN, "dz", ADEM_RULE_NONNEGATIVE },
  { CALL_COORDINATION, S(ci[1]), N_SPHERES, "contacts.i[1]", ADEM_RULE_RANGE },
  { CALL_COORDINATION, S(ci[2]), -1.0 /* ADEM_PACKING_WALL */, "contacts.i[2]",
    ADEM_RULE_RANGE },
  { CALL_FORCES, S(cj[0]), 40, "contacts.j[0]", ADEM_RULE_RANGE },
  { CALL_COORDINATION, S(cj[1]), 1, "contacts.j[1]", ADEM_RULE_RANGE },
  { CALL_FORCES, D(F_n[2]), NAN, "contacts.F_n[2]", ADEM_RULE_FINITE },
  { CALL_FORCES, I(include_wall), 2, "include_wall", ADEM_RULE_CHOICE },
  { CALL_FORCES, D(F_scale), 0, "F_scale", ADEM_RULE_POSITIVE },
  { CALL_FORCES, S(n_bins), 0, "n_bins", ADEM_RULE_POSITIVE },
  { CALL_FORCES, D(edges[3]), NAN, "edges[3]", ADEM_RULE_FINITE },
  { CALL_FORCES, D(edges[2]), 0.25, "edges[2]", ADEM_RULE_RANGE },
  /* world.c: the particles */
  { CALL_WORLD_ADD, D(particle.r), 2e-6, "r", ADEM_RULE_RANGE },
  { CALL_WORLD_ADD, D(particle.r), NAN, "r", ADEM_RULE_RANGE },
  { CALL_WORLD_ADD, D(particle.x[1]), INFINITY, "x[1]", ADEM_RULE_FINITE },
  { CALL_WORLD_ADD, D(particle.x[2]), -1e-7, "x[2]", ADEM_RULE_RANGE },
  { CALL_WORLD_ADD, D(particle.v[0]), NAN, "v[0]", ADEM_RULE_FINITE },
  { CALL_WORLD_ADD, D(particle.omega[2]), NAN, "omega[2]", ADEM_RULE_FINITE },
  { CALL_SET_PARTICLE, S(particle.i), 1, "i", ADEM_RULE_RANGE },
  { CALL_SET_PARTICLE, D(particle.x[2]), NAN, "x[2]", ADEM_RULE_FINITE },
  { CALL_SET_VELOCITY, S(particle.i), -1.0, "i", ADEM_RULE_RANGE },
  { CALL_SET_VELOCITY, D(particle.v[2]), INFINITY, "v[2]", ADEM_RULE_FINITE },
};

static void spoil(inputs *in, const rule_case *c)
{
  char *at = (char *)in + c->offset;
  switch (c->kind) {
  case V_DOUBLE: {
    double v = c->value;
    ck_assert_uint_eq(c->size, sizeof v);
    memcpy(at, &v, sizeof v);
    break;
  }
  case V_INT: {   /* an int or an enum stored as one */
    int v = (int)c->value;
    ck_assert_uint_eq(c->size, sizeof v);
    memcpy(at, &v, sizeof v);
    break;
  }
  case V_SIZE: {  /* a negative value stands for (size_t)-1 */
    size_t v = c->value < 0 ? (size_t)-1 : (size_t)c->value;
    ck_assert_uint_eq(c->size, sizeof v);
    memcpy(at, &v, sizeof v);
    break;
  }
  }
}

/* Every function accepts the unspoiled inputs, so that each row's failure
   is its own bad value's. */
START_TEST(test_inputs_accepted)
{
  inputs in;
  adem_error err;
  inputs_default(&in);
  ck_assert_msg(call(&in, (call_kind)_i, &err) == ADEM_OK, "%s: %s",
                call_names[_i], err.message);
  ck_assert_str_eq(err.field, "");
  ck_assert_int_eq(err.rule, ADEM_RULE_NONE);
}
END_TEST

START_TEST(test_rule_named)
{
  const rule_case *c = &rule_cases[_i];
  size_t n_field = strlen(c->field), n_message, n_allowed;
  inputs in;
  adem_error err;
  inputs_default(&in);
  spoil(&in, c);
  memset(&err, 'x', sizeof err);   /* nothing may be left from before */
  ck_assert_msg(call(&in, c->call, &err) == ADEM_EINVAL,
                "%s with %s = %g: status %d", call_names[c->call], c->field,
                c->value, (int)err.status);
  ck_assert_int_eq(err.status, ADEM_EINVAL);
  ck_assert_msg(strcmp(err.field, c->field) == 0 && err.rule == c->rule,
                "%s with %s = %g: field '%s', rule %d; want '%s', rule %d "
                "(message: %s)", call_names[c->call], c->field, c->value,
                err.field, (int)err.rule, c->field, (int)c->rule, err.message);
  n_allowed = strlen(err.allowed);
  n_message = strlen(err.message);
  ck_assert_msg(n_allowed > 0, "%s: empty allowed", err.message);
  ck_assert_msg(strncmp(err.message, c->field, n_field) == 0 &&
                strncmp(err.message + n_field, " = ", 3) == 0,
                "message '%s' does not start with '%s = '", err.message,
                c->field);
  ck_assert_msg(n_message >= n_allowed + 2 &&
                strcmp(err.message + n_message - n_allowed, err.allowed) == 0 &&
                strncmp(err.message + n_message - n_allowed - 2, ": ", 2) == 0,
                "message '%s' does not end with ': %s'", err.message,
                err.allowed);
}
END_TEST

/* Failures that are no one parameter's rule name no field, and a success
   clears what a failure wrote. */
START_TEST(test_no_rule_no_field)
{
  inputs in;
  adem_error err;
  adem_cells *cells;

  inputs_default(&in);
  ck_assert_int_eq(adem_material_validate(NULL, NULL, &err), ADEM_EINVAL);
  ck_assert_str_eq(err.message, "material is NULL");
  ck_assert_str_eq(err.field, "");
  ck_assert_str_eq(err.allowed, "");
  ck_assert_int_eq(err.rule, ADEM_RULE_NONE);

  /* Parameters that contradict each other. */
  in.deposit_world.wall = 0;
  ck_assert_int_eq(adem_deposit_def_validate(&in.deposit, &in.deposit_world,
                                             &err), ADEM_EINVAL);
  ck_assert_str_eq(err.field, "");
  ck_assert_str_eq(err.allowed, "");
  ck_assert_int_eq(err.rule, ADEM_RULE_NONE);
  in.deposit_world.wall = 1;
  in.deposit_world.r_min = 0.5e-6;
  ck_assert_int_eq(adem_deposit_def_validate(&in.deposit, &in.deposit_world,
                                             &err), ADEM_EINVAL);
  ck_assert_str_eq(err.field, "");
  ck_assert_int_eq(err.rule, ADEM_RULE_NONE);

  /* A NULL array. */
  cells = adem_cells_alloc(&in.cells, &err);
  ck_assert_ptr_nonnull(cells);
  ck_assert_int_eq(adem_cells_build(cells, N_SPHERES, in.x, NULL, in.z, in.r,
                                    &err), ADEM_EINVAL);
  ck_assert_str_eq(err.field, "");
  ck_assert_int_eq(err.rule, ADEM_RULE_NONE);
  adem_cells_free(cells);

  /* Success after a failure. */
  in.material.nu = 0.7;
  ck_assert_int_eq(adem_material_validate(&in.material, NULL, &err), ADEM_EINVAL);
  ck_assert_str_eq(err.field, "material.nu");
  in.material.nu = 0.33;
  ck_assert_int_eq(adem_material_validate(&in.material, NULL, &err), ADEM_OK);
  ck_assert_int_eq(err.status, ADEM_OK);
  ck_assert_str_eq(err.message, "");
  ck_assert_str_eq(err.field, "");
  ck_assert_str_eq(err.allowed, "");
  ck_assert_int_eq(err.rule, ADEM_RULE_NONE);
}
END_TEST

/* The words of the rule and the value, for one row of each function that
   writes them (the other suites check every message). */
START_TEST(test_allowed_words)
{
  inputs in;
  adem_error err;

  inputs_default(&in);
  in.world.wall = 2;
  ck_assert_int_eq(adem_world_def_validate(&in.world, &err), ADEM_EINVAL);
  ck_assert_str_eq(err.message, "wall = 2 is out of range: it must be 0 (no "
                                "substrate) or 1");
  ck_assert_str_eq(err.allowed, "it must be 0 (no substrate) or 1");

  inputs_default(&in);
  in.model.break_rule = (adem_break_rule)5;
  ck_assert_int_eq(adem_model_validate(&in.model, "m", &err), ADEM_EINVAL);
  ck_assert_str_eq(err.field, "m.break_rule");
  ck_assert_str_eq(err.message, "m.break_rule = 5 is not a rule: it must be "
                                "ADEM_BREAK_DISPLACEMENT (0) or ADEM_BREAK_LOAD (1)");
  ck_assert_str_eq(err.allowed, "it must be ADEM_BREAK_DISPLACEMENT (0) or "
                                "ADEM_BREAK_LOAD (1)");

  inputs_default(&in);
  in.deposit.N = 0;
  ck_assert_int_eq(adem_deposit_def_validate(&in.deposit, &in.deposit_world,
                                             &err), ADEM_EINVAL);
  ck_assert_str_eq(err.message, "N = 0 is out of range: the number of spheres "
                                "must be in [1, 1e8]");
  ck_assert_str_eq(err.allowed, "the number of spheres must be in [1, 1e8]");

  inputs_default(&in);
  in.world.r_max = 0.5e-6;
  ck_assert_int_eq(adem_world_def_validate(&in.world, &err), ADEM_EINVAL);
  ck_assert_str_eq(err.message, "r_max = 5e-07 is out of range: the largest "
                                "radius (m) must be >= r_min = 1e-06 and finite");
  ck_assert_str_eq(err.allowed, "the largest radius (m) must be >= r_min = "
                                "1e-06 and finite");
}
END_TEST

static Suite *errors_suite(void)
{
  Suite *s = suite_create("errors");
  TCase *tc = tcase_create("core");
  tcase_add_loop_test(tc, test_inputs_accepted, 0, N_CALLS);
  tcase_add_loop_test(tc, test_rule_named, 0,
                      sizeof rule_cases / sizeof rule_cases[0]);
  tcase_add_test(tc, test_no_rule_no_field);
  tcase_add_test(tc, test_allowed_words);
  suite_add_tcase(s, tc);
  return s;
}

ADEM_TEST_MAIN(errors_suite)
