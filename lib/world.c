/*
 * world.c -- the world's bookkeeping: definition, particles, the pair list
 * and its contact histories, views and diagnostics.
 *
 * Time stepping is in integrate.c, the contact loop in contact_block.c and
 * contact_slot.c, the time-step rule in timestep.c; the invariants these
 * files keep are listed in world_impl.h.
 *
 * Contact histories across rebuilds.  The neighbour search returns its
 * pair list sorted by (i, j); the previous list is sorted the same way, so
 * one merge pass carries every surviving pair's slot (history, dissipation)
 * into the new list in O(pairs).  A pair that leaves the list cannot be in
 * contact (see world_impl.h), so only its dissipation needs keeping.
 */
#include <math.h>
#include <stddef.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adem/world.h"
#include "error_priv.h"
#include "rules.h"
#include "state_priv.h"
#include "timestep.h"
#include "world_impl.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

double adem_world_default_skin(const adem_world_def *def)
{
  return (def->sleep ? 0.2 : 0.1) * def->r_max;   /* [decided here] */
}

adem_world_def adem_world_def_default(void)
{
  adem_world_def d;
  d.L_x = d.L_y = 20e-6;      /* Table S1, L = 20 r_p */
  d.wall = 1;
  d.z_wall = 0;
  d.gravity = 9.81;           /* Table S1 */
  d.material = adem_material_default();
  d.wall_material = d.material;   /* doc/model.md §6 */
  d.wall_w = -1;                  /* model.w, doc/model.md §6 */
  d.model = adem_model_default();
  d.r_min = d.r_max = 1e-6;   /* Table S1 */
  d.U0 = 0.5;                 /* Table S2 */
  d.dt = 0;                   /* default rule, doc/model.md §7 */
  d.skin = 0;                 /* 0.1 r_max */
  d.threads = 0;
  d.unchecked_dt = 0;
  d.sleep = 0;
  d.sleep_speed = 0.05;       /* [decided here]: doc chapter 7 */
  d.sleep_force = 0.05;
  d.sleep_window = 20;
  return d;
}

/* The one wording of the rule for a thread count, in the definition and
   in adem_world_set_threads(). */
static adem_status threads_out_of_range(int threads, adem_error *err)
{
  return adem_error_set_field(err, "threads", ADEM_RULE_NONNEGATIVE,
                              "it must be >= 0 (0: OpenMP's default)",
                              "threads = %d is out of range", threads);
}

adem_status world_def_check_fields(const adem_world_def *def, adem_error *err)
{
  adem_status status;
  if (!rule_holds(def->L_x, ADEM_RULE_POSITIVE))
    return adem_error_range(err, NULL, "L_x", def->L_x, ADEM_RULE_POSITIVE,
                            "the box period (m) must be > 0 and finite");
  if (!rule_holds(def->L_y, ADEM_RULE_POSITIVE))
    return adem_error_range(err, NULL, "L_y", def->L_y, ADEM_RULE_POSITIVE,
                            "the box period (m) must be > 0 and finite");
  if (def->wall != 0 && def->wall != 1)
    return adem_error_set_field(err, "wall", ADEM_RULE_CHOICE,
                                "it must be 0 (no substrate) or 1",
                                "wall = %d is out of range", def->wall);
  if (!isfinite(def->z_wall))
    return adem_error_range(err, NULL, "z_wall", def->z_wall, ADEM_RULE_FINITE,
                            "the wall height (m) must be finite");
  if (!(def->gravity >= 0 && def->gravity < INFINITY))
    return adem_error_range(err, NULL, "gravity", def->gravity,
                            ADEM_RULE_NONNEGATIVE,
                            "g (m/s^2) must be >= 0 and finite");
  if (!(def->wall_w < INFINITY))   /* NaN too; any negative value means model.w */
    return adem_error_range(err, NULL, "wall_w", def->wall_w, ADEM_RULE_RANGE,
                            "the work of adhesion with the wall (J/m^2) must "
                            "be >= 0 and finite (or < 0: the spheres' w)");
  if ((status = adem_material_validate(&def->material, "material", err)) ||
      (status = adem_material_validate(&def->wall_material, "wall_material", err)) ||
      (status = adem_model_validate(&def->model, "model", err)))
    return status;
  if (!rule_holds(def->r_min, ADEM_RULE_POSITIVE))
    return adem_error_range(err, NULL, "r_min", def->r_min, ADEM_RULE_POSITIVE,
                            "the smallest radius (m) must be > 0 and finite");
  if (!(def->r_max >= def->r_min && def->r_max < INFINITY))
    return adem_error_range(err, NULL, "r_max", def->r_max, ADEM_RULE_RANGE,
                            "the largest radius (m) must be >= r_min = %g and "
                            "finite", def->r_min);
  if (!rule_holds(def->U0, ADEM_RULE_POSITIVE))
    return adem_error_range(err, NULL, "U0", def->U0, ADEM_RULE_POSITIVE,
                            "the impact speed (m/s) must be > 0 and finite");
  if (!(def->skin >= 0 && def->skin < INFINITY))
    return adem_error_range(err, NULL, "skin", def->skin, ADEM_RULE_NONNEGATIVE,
                            "the Verlet skin (m) must be >= 0 (0: 0.1 r_max) "
                            "and finite");
  if (def->threads < 0)
    return threads_out_of_range(def->threads, err);
  if (!(def->dt >= 0 && def->dt < INFINITY))
    return adem_error_range(err, NULL, "dt", def->dt, ADEM_RULE_NONNEGATIVE,
                            "the time step (s) must be >= 0 (0: the default "
                            "rule) and finite");
  if (def->unchecked_dt != 0 && def->unchecked_dt != 1)
    return adem_error_set_field(err, "unchecked_dt", ADEM_RULE_CHOICE,
                                "it must be 0 or 1",
                                "unchecked_dt = %d is out of range",
                                def->unchecked_dt);
  if (def->sleep != 0 && def->sleep != 1)
    return adem_error_set_field(err, "sleep", ADEM_RULE_CHOICE,
                                "it must be 0 (every sphere stepped) or 1 "
                                "(settled spheres sleep)",
                                "sleep = %d is out of range", def->sleep);
  if (!rule_holds(def->sleep_speed, ADEM_RULE_POSITIVE))
    return adem_error_range(err, NULL, "sleep_speed", def->sleep_speed,
                            ADEM_RULE_POSITIVE,
                            "the speed threshold (a fraction of U0) must be > 0 "
                            "and finite");
  if (!rule_holds(def->sleep_force, ADEM_RULE_POSITIVE))
    return adem_error_range(err, NULL, "sleep_force", def->sleep_force,
                            ADEM_RULE_POSITIVE,
                            "the force threshold (a fraction of F_C) must be > 0 "
                            "and finite");
  if (!(def->sleep_window >= 1 && def->sleep_window < 1e9))
    return adem_error_range(err, NULL, "sleep_window", def->sleep_window,
                            ADEM_RULE_RANGE,
                            "the quiet time before sleeping (in contact times T) "
                            "must be in [1, 1e9]");
  return adem_error_clear(err);
}

/* The largest neck reach allowed, as a fraction of r_min [decided here:
   the instability guard's overlap bound, deposit.h]. */
#define MAX_NECK_REACH 0.5

adem_status adem_world_def_validate(const adem_world_def *def, adem_error *err)
{
  adem_status status = world_def_check_fields(def, err);
  adem_pair pair;
  if (status)
    return status;
  /* JKR theory is for deformations small against the radius; a neck that
     reaches half a radius (a very soft or very sticky material) is far
     outside it, and the neighbour search and the guards assume it is not. */
  if ((status = adem_jkr_pair(def->r_min, &def->material, def->r_min,
                              &def->material, def->model.w, &pair, err)))
    return status;
  if (!(pair.delta_c < MAX_NECK_REACH * def->r_min))
    return adem_error_set(err, ADEM_EINVAL, "w = %g J/m^2 with E = %g Pa and "
                          "r = %g m give a neck reach delta_C = %g m = %.3g r: "
                          "JKR theory assumes deformations small against the "
                          "radius, and adem needs delta_C < %g r: raise E or "
                          "lower w", def->model.w, def->material.E, def->r_min,
                          pair.delta_c, pair.delta_c / def->r_min, MAX_NECK_REACH);
  /* The pair list's minimum image needs a period of at least twice the
     reach of a pair (cells.h): two r_max spheres, their neck, the skin. */
  {
    adem_pair widest;
    double skin = def->skin > 0 ? def->skin : adem_world_default_skin(def), least;
    if ((status = adem_jkr_pair(def->r_max, &def->material, def->r_max,
                                &def->material, def->model.w, &widest, err)))
      return status;
    least = 2.0 * (2.0 * def->r_max + widest.delta_c + skin);
    if (!(def->L_x >= least) || !(def->L_y >= least)) {
      int in_x = !(def->L_x >= least);
      char allowed[ADEM_ERROR_MESSAGE_SIZE];
      snprintf(allowed, sizeof allowed, "the box period must be at least "
               "2 (2 r_max + delta_C + skin) = %g m (r_max = %g m, delta_C = "
               "%g m, skin = %g m), so that a pair has one nearest periodic "
               "image", least, def->r_max, widest.delta_c, skin);
      return adem_error_set_field(err, in_x ? "L_x" : "L_y", ADEM_RULE_RANGE,
                                  allowed, "%s = %g m is too small",
                                  in_x ? "L_x" : "L_y",
                                  in_x ? def->L_x : def->L_y);
    }
  }
  if (def->dt > 0 && !def->unchecked_dt)
    return timestep_check(def, def->dt, err);
  /* The pairs the world will form must exist (extreme values can overflow
     a mass or a modulus), and they give the default time step. */
  return timestep_contact_time(def, NULL, NULL, err);
}

/* ---------------------------------------------------------------- */
/* Allocation                                                       */
/* ---------------------------------------------------------------- */

static void free_particles(adem_world *w)
{
  int c;
  for (c = 0; c < 3; c++) {
    free(w->x[c]);
    free(w->v[c]);
    free(w->omega[c]);
    free(w->force[c]);
    free(w->torque[c]);
  }
  free(w->r);
  free(w->m);
  free(w->inv_m);
  free(w->inv_I);
  free(w->wall);
  free(w->sleep);
  free(w->awake);
  free(w->boundary);
  free(w->flipped);
  free(w->flip_mark);
}

void adem_world_free(adem_world *world)
{
  if (world == NULL)
    return;
  free_particles(world);
  free(world->slots);
  free(world->slots_spare);
  free(world->active);
  free(world->csr_start);
  free(world->csr_entry);
  free(world->slot_start);
  free(world->low_partner);
  adem_cells_free(world->cells);
  adem_jkr_table_free(world->table);
  free(world);
}

adem_world *adem_world_alloc(const adem_world_def *def, adem_error *err)
{
  adem_world *w;
  adem_cells_def cd = adem_cells_def_default();
  adem_pair widest;

  if (adem_world_def_validate(def, err))
    return NULL;
  w = calloc(1, sizeof *w);
  if (w == NULL) {
    adem_error_set(err, ADEM_ENOMEM, "out of memory allocating the world");
    return NULL;
  }
  w->def = *def;
  if (w->def.dt == 0 &&
      timestep_contact_time(def, NULL, &w->def.dt, err)) {
    adem_world_free(w);
    return NULL;
  }
  if (w->def.skin == 0)
    w->def.skin = adem_world_default_skin(def);

  w->table = adem_jkr_table_alloc(ADEM_JKR_TABLE_DEFAULT_N,
                                  ADEM_JKR_TABLE_DEFAULT_D_MAX, err);
  if (w->table == NULL) {
    adem_world_free(w);
    return NULL;
  }
  /* A neck holds until its surfaces are delta_C apart, and delta_C grows
     with R (as R^(1/3)): the widest-reaching pair is two r_max spheres. */
  adem_jkr_pair(def->r_max, &def->material, def->r_max, &def->material,
                def->model.w, &widest, NULL);
  w->widest = widest;
  w->pair_all = def->r_min == def->r_max ? &w->widest : NULL;
  cd.L_x = def->L_x;
  cd.L_y = def->L_y;
  /* Without a wall any finite height is allowed: a floor far below. */
  cd.z_min = def->wall ? def->z_wall : -1e300;
  cd.range = widest.delta_c;
  cd.skin = w->def.skin;
  w->cells = adem_cells_alloc(&cd, err);
  if (w->cells == NULL) {
    adem_world_free(w);
    return NULL;
  }
  w->need_rebuild = 1;
  world_sleep_init(w);
  adem_error_clear(err);
  return w;
}

adem_status adem_world_set_threads(adem_world *world, int threads,
                                   adem_error *err)
{
  if (threads < 0)
    return threads_out_of_range(threads, err);
  world->def.threads = threads;
  return adem_error_clear(err);
}

int adem_world_get_threads(const adem_world *world)
{
  if (world->def.sleep)
    return 1;
  if (world->def.threads > 0)
    return world->def.threads;
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

const adem_world_def *adem_world_get_def(const adem_world *world)
{
  return &world->def;
}

/* ---------------------------------------------------------------- */
/* Particles                                                        */
/* ---------------------------------------------------------------- */

static int grow(void **p, size_t size, size_t cap)
{
  void *q = realloc(*p, size * cap);
  if (q == NULL)
    return 0;
  *p = q;
  return 1;
}

/* Room for need particles: exactly need if exact, else by doubling. */
static adem_status reserve_particles(adem_world *w, size_t need, int exact)
{
  size_t cap = w->cap ? w->cap : 64;
  int ok = 1, c;
  if (need <= w->cap)
    return ADEM_OK;
  while (cap < need)
    cap *= 2;
  if (exact)
    cap = need;
  for (c = 0; c < 3; c++) {
    ok = ok && grow((void **)&w->x[c], sizeof(double), cap);
    ok = ok && grow((void **)&w->v[c], sizeof(double), cap);
    ok = ok && grow((void **)&w->omega[c], sizeof(double), cap);
    ok = ok && grow((void **)&w->force[c], sizeof(double), cap);
    ok = ok && grow((void **)&w->torque[c], sizeof(double), cap);
  }
  ok = ok && grow((void **)&w->r, sizeof(double), cap);
  ok = ok && grow((void **)&w->m, sizeof(double), cap);
  ok = ok && grow((void **)&w->inv_m, sizeof(double), cap);
  ok = ok && grow((void **)&w->inv_I, sizeof(double), cap);
  ok = ok && grow((void **)&w->wall, sizeof(world_slot), cap);
  ok = ok && grow((void **)&w->sleep, sizeof(world_sleep), cap);
  if (!ok)
    return ADEM_ENOMEM;
  w->cap = cap;
  return ADEM_OK;
}

/* Bytes a particle takes in the arrays reserve_particles() grows. */
#define PARTICLE_BYTES (19 * sizeof(double) + sizeof(world_slot) + \
                        sizeof(world_sleep))

adem_status adem_world_reserve(adem_world *world, size_t n, adem_error *err)
{
  if (n > ((size_t)-1) / PARTICLE_BYTES ||
      reserve_particles(world, n, 1) != ADEM_OK)
    return adem_error_set(err, ADEM_ENOMEM, "out of memory reserving room for "
                          "%lu particles (%.3g MB)", (unsigned long)n,
                          (double)n * (double)PARTICLE_BYTES / 1e6);
  return adem_error_clear(err);
}

static double wrap(double x, double L)
{
  double y = x - L * floor(x / L);
  return y < L ? y : 0.0;   /* floor() round-off can give exactly L */
}

/* Component c of vector name (x, v or omega) is not finite. */
static adem_status not_finite(adem_error *err, const char *name, int c, double value)
{
  char field[16];
  snprintf(field, sizeof field, "%s[%d]", name, c);
  return adem_error_set_field(err, field, ADEM_RULE_FINITE,
                              "a particle's position, velocity and spin must be finite",
                              "%s = %g is not finite", field, value);
}

static adem_status check_state(const adem_world *w, const double x[3],
                               const double v[3], const double omega[3],
                               adem_error *err)
{
  int c;
  for (c = 0; c < 3; c++) {
    if (!isfinite(x[c]))
      return not_finite(err, "x", c, x[c]);
    if (!isfinite(v[c]))
      return not_finite(err, "v", c, v[c]);
    if (omega && !isfinite(omega[c]))
      return not_finite(err, "omega", c, omega[c]);
  }
  if (w->def.wall && !(x[2] >= w->def.z_wall)) {
    char allowed[ADEM_ERROR_ALLOWED_SIZE];
    snprintf(allowed, sizeof allowed, "a centre must lie at z >= z_wall = %g m",
             w->def.z_wall);
    return adem_error_set_field(err, "x[2]", ADEM_RULE_RANGE, allowed,
                                "x[2] = %g m is below the wall", x[2]);
  }
  return ADEM_OK;
}

static void place(adem_world *w, size_t i, const double x[3], const double v[3],
                  const double omega[3])
{
  int c;
  w->x[0][i] = wrap(x[0], w->def.L_x);
  w->x[1][i] = wrap(x[1], w->def.L_y);
  w->x[2][i] = x[2];
  for (c = 0; c < 3; c++) {
    w->v[c][i] = v[c];
    w->omega[c][i] = omega ? omega[c] : 0.0;
    w->torque[c][i] = 0;
  }
  /* Until the next evaluation the particle feels gravity alone. */
  w->force[0][i] = w->force[1][i] = 0;
  w->force[2][i] = -w->m[i] * w->def.gravity;
}

adem_status adem_world_add(adem_world *world, const double x[3],
                           const double v[3], const double omega[3], double r,
                           adem_error *err)
{
  adem_world *w = world;
  size_t i = w->n;
  adem_status status;
  world_slot *s;

  if (!(r >= w->def.r_min && r <= w->def.r_max))
    return adem_error_range(err, NULL, "r", r, ADEM_RULE_RANGE, "the radius (m) "
                            "must lie in [r_min, r_max] = [%g, %g]",
                            w->def.r_min, w->def.r_max);
  if ((status = check_state(w, x, v, omega, err)))
    return status;
  if (reserve_particles(w, i + 1, 0))
    return adem_error_set(err, ADEM_ENOMEM, "out of memory adding particle %lu",
                          (unsigned long)i);
  w->r[i] = r;
  w->m[i] = w->def.material.rho * (4.0 / 3.0) * M_PI * r * r * r;
  w->inv_m[i] = 1.0 / w->m[i];
  w->inv_I[i] = 1.0 / (0.4 * w->m[i] * r * r);   /* I = (2/5) m r^2 (S1) */
  s = &w->wall[i];
  memset(s, 0, sizeof *s);
  s->i = i;
  s->j = ADEM_WORLD_WALL;
  adem_jkr_pair_wall(r, &w->def.material, &w->def.wall_material,
                     world_def_wall_w(&w->def),
                     &s->pair, NULL);
  memset(&w->sleep[i], 0, sizeof w->sleep[i]);
  w->sleep[i].quiet_since = w->steps;
  w->sleep_dirty = 1;
  w->n = i + 1;
  place(w, i, x, v, omega);
  w->need_rebuild = 1;
  return adem_error_clear(err);
}

/* Drops a slot's contact as if it had never been (energy counted as removed). */
static void drop_contact(adem_world *w, world_slot *s)
{
  if (s->h.in_contact)
    w->removed += world_slot_stored_energy(s);
  memset(&s->h, 0, sizeof s->h);
  s->delta = s->F_n = s->E_springs = 0;
  memset(s->F_i, 0, sizeof s->F_i);
  memset(s->T_i, 0, sizeof s->T_i);
  memset(s->T_j, 0, sizeof s->T_j);
}

static adem_status check_index(const adem_world *w, size_t i, adem_error *err)
{
  char allowed[ADEM_ERROR_ALLOWED_SIZE];
  if (i < w->n)
    return ADEM_OK;
  snprintf(allowed, sizeof allowed, "it must be a particle index < n = %lu",
           (unsigned long)w->n);
  return adem_error_set_field(err, "i", ADEM_RULE_RANGE, allowed,
                              "i = %lu is out of range", (unsigned long)i);
}

adem_status adem_world_set_particle(adem_world *world, size_t i,
                                    const double x[3], const double v[3],
                                    const double omega[3], adem_error *err)
{
  adem_world *w = world;
  adem_status status;
  size_t k;
  if ((status = check_index(w, i, err)))
    return status;
  if ((status = check_state(w, x, v, omega, err)))
    return status;
  if (w->sleep[i].asleep)
    world_sleep_wake(w, i);
  for (k = 0; k < w->n_slots; k++)
    if (w->slots[k].i == i || w->slots[k].j == i)
      drop_contact(w, &w->slots[k]);
  drop_contact(w, &w->wall[i]);
  place(w, i, x, v, omega);
  w->need_rebuild = 1;
  return adem_error_clear(err);
}

adem_status adem_world_set_velocity(adem_world *world, size_t i,
                                    const double v[3], adem_error *err)
{
  int c;
  adem_status status = check_index(world, i, err);
  if (status)
    return status;
  {
    int c;
    for (c = 0; c < 3; c++)
      if (!isfinite(v[c]))
        return not_finite(err, "v", c, v[c]);
  }
  if (world->sleep[i].asleep)
    world_sleep_wake(world, i);
  for (c = 0; c < 3; c++)
    world->v[c][i] = v[c];
  return adem_error_clear(err);
}

/* Moves particle src's state to index dst < src (adem_world_remove()). */
static void move_particle(adem_world *w, size_t dst, size_t src)
{
  int c;
  for (c = 0; c < 3; c++) {
    w->x[c][dst] = w->x[c][src];
    w->v[c][dst] = w->v[c][src];
    w->omega[c][dst] = w->omega[c][src];
    w->force[c][dst] = w->force[c][src];
    w->torque[c][dst] = w->torque[c][src];
  }
  w->r[dst] = w->r[src];
  w->m[dst] = w->m[src];
  w->inv_m[dst] = w->inv_m[src];
  w->inv_I[dst] = w->inv_I[src];
  w->wall[dst] = w->wall[src];
  w->wall[dst].i = dst;
  w->sleep[dst] = w->sleep[src];
}

adem_status adem_world_remove(adem_world *world, size_t i, adem_error *err)
{
  adem_world *w = world;
  adem_status status;
  size_t k, kept = 0, p;
  double v2 = 0, w2 = 0;
  int c;
  if ((status = check_index(w, i, err)))
    return status;
  if (w->sleep[i].asleep)
    world_sleep_wake(w, i);   /* and its sleeping contacts, which lose one */
  for (c = 0; c < 3; c++) {
    v2 += w->v[c][i] * w->v[c][i];
    w2 += w->omega[c][i] * w->omega[c][i];
  }
  w->removed += 0.5 * w->m[i] * v2 + 0.5 * w2 / w->inv_I[i] +
                w->m[i] * w->def.gravity * (w->x[2][i] - w->def.z_wall);
  /* The pair list loses i's slots; the others' indices above i drop by
     one, which keeps the list sorted by (i, j). */
  for (k = 0; k < w->n_slots; k++) {
    world_slot *s = &w->slots[k];
    if (s->i == i || s->j == i) {
      drop_contact(w, s);
      world_retire_slot(w, s);
      continue;
    }
    if (s->i > i)
      s->i--;
    if (s->j > i)
      s->j--;
    w->slots[kept++] = *s;
  }
  w->n_slots = kept;
  drop_contact(w, &w->wall[i]);
  world_retire_slot(w, &w->wall[i]);
  for (p = i + 1; p < w->n; p++)
    move_particle(w, p - 1, p);
  w->n--;
  w->need_rebuild = 1;
  w->sleep_dirty = 1;
  return adem_error_clear(err);
}

adem_world_view adem_world_get_view(const adem_world *world)
{
  adem_world_view view;
  int c;
  view.n = world->n;
  for (c = 0; c < 3; c++) {
    view.x[c] = world->x[c];
    view.v[c] = world->v[c];
    view.omega[c] = world->omega[c];
    view.force[c] = world->force[c];
    view.torque[c] = world->torque[c];
  }
  view.r = world->r;
  view.m = world->m;
  return view;
}

double adem_world_time(const adem_world *world) { return world->time; }
size_t adem_world_steps(const adem_world *world) { return world->steps; }
double adem_world_dt(const adem_world *world) { return world->def.dt; }

/* ---------------------------------------------------------------- */
/* The pair list                                                    */
/* ---------------------------------------------------------------- */

double world_slot_stored_energy(const world_slot *s)
{
  return adem_jkr_energy(&s->pair, s->delta, 1) + s->E_springs;
}

void world_retire_slot(adem_world *w, const world_slot *s)
{
  int k;
  for (k = 0; k < DISS_KINDS; k++)
    w->diss_retired[k] += s->diss[k];
}

static adem_status build_csr(adem_world *w)
{
  size_t n = w->n, k, p;
  if (w->cap_csr < n + 1 || w->cap_csr < 2 * w->n_slots) {
    size_t cap = n + 1 > 2 * w->n_slots ? n + 1 : 2 * w->n_slots;
    cap += cap / 2;
    if (!grow((void **)&w->csr_start, sizeof(size_t), cap) ||
        !grow((void **)&w->csr_entry, sizeof(size_t), cap))
      return ADEM_ENOMEM;
    w->cap_csr = cap;
  }
  if (w->cap_starts < n + 1) {
    size_t cap = n + 1 + n / 2 + 16;
    if (!grow((void **)&w->slot_start, sizeof(size_t), cap) ||
        !grow((void **)&w->low_partner, sizeof(size_t), cap))
      return ADEM_ENOMEM;
    w->cap_starts = cap;
  }
  /* Where each particle's own slots begin (the list is sorted by i), and
     its lowest partner. */
  for (p = 0, k = 0; p <= n; p++) {
    while (k < w->n_slots && w->slots[k].i < p)
      k++;
    w->slot_start[p] = k;
  }
  for (p = 0; p < n; p++)
    w->low_partner[p] = p;
  for (k = 0; k < w->n_slots; k++)
    if (w->slots[k].i < w->low_partner[w->slots[k].j])
      w->low_partner[w->slots[k].j] = w->slots[k].i;
  /* Count, prefix-sum, then fill in slot order: each particle's entries
     come out in increasing slot order. */
  memset(w->csr_start, 0, (n + 1) * sizeof(size_t));
  for (k = 0; k < w->n_slots; k++) {
    w->csr_start[w->slots[k].i + 1]++;
    w->csr_start[w->slots[k].j + 1]++;
  }
  for (p = 0; p < n; p++)
    w->csr_start[p + 1] += w->csr_start[p];
  /* Fill using csr_start[p] as p's cursor; afterwards csr_start[p] is
     where p + 1 begins, so shift it back by one. */
  for (k = 0; k < w->n_slots; k++) {
    w->csr_entry[w->csr_start[w->slots[k].i]++] = 2 * k;
    w->csr_entry[w->csr_start[w->slots[k].j]++] = 2 * k + 1;
  }
  for (p = n; p > 0; p--)
    w->csr_start[p] = w->csr_start[p - 1];
  w->csr_start[0] = 0;
  return ADEM_OK;
}

adem_status world_rebuild(adem_world *w, adem_error *err)
{
  const adem_cells_pair *pairs;
  size_t n_pairs, k, old = 0;
  adem_status status;
  world_slot *fresh, *swap;

  status = adem_cells_update(w->cells, w->n, w->x[0], w->x[1], w->x[2], w->r, err);
  if (status)
    return status;
  pairs = adem_cells_pairs(w->cells, &n_pairs);
  if (w->cap_spare < n_pairs) {
    size_t cap = n_pairs + n_pairs / 2 + 16;
    if (!grow((void **)&w->slots_spare, sizeof(world_slot), cap))
      return adem_error_set(err, ADEM_ENOMEM, "out of memory growing the pair "
                            "list to %lu pairs", (unsigned long)n_pairs);
    w->cap_spare = cap;
  }
  fresh = w->slots_spare;
  /* [doc:merge] */
  /* Merge: both lists are sorted by (i, j). */
  for (k = 0; k < n_pairs; k++) {
    size_t i = pairs[k].i, j = pairs[k].j;
    while (old < w->n_slots &&
           (w->slots[old].i < i || (w->slots[old].i == i && w->slots[old].j < j))) {
      world_retire_slot(w, &w->slots[old]);
      old++;
    }
    if (old < w->n_slots && w->slots[old].i == i && w->slots[old].j == j) {
      fresh[k] = w->slots[old++];
    } else {
      memset(&fresh[k], 0, sizeof fresh[k]);
      fresh[k].i = i;
      fresh[k].j = j;
      adem_jkr_pair(w->r[i], &w->def.material, w->r[j], &w->def.material,
                    w->def.model.w, &fresh[k].pair, NULL);
    }
  }
  for (; old < w->n_slots; old++)
    world_retire_slot(w, &w->slots[old]);
  /* [/doc:merge] */

  swap = w->slots;
  w->slots = fresh;
  w->slots_spare = swap;
  k = w->cap_slots;
  w->cap_slots = w->cap_spare;
  w->cap_spare = k;
  w->n_slots = n_pairs;
  w->stats.rebuilds++;
  w->need_rebuild = 0;
  w->sleep_dirty = 1;   /* slot indices changed */
  if (build_csr(w))
    return adem_error_set(err, ADEM_ENOMEM, "out of memory indexing the pair list");
  return ADEM_OK;
}

/* ---------------------------------------------------------------- */
/* Diagnostics                                                      */
/* ---------------------------------------------------------------- */

static size_t copy_contact(const world_slot *s, adem_world_contact *out,
                           size_t count, size_t max)
{
  if (!s->h.in_contact)
    return count;
  if (count < max) {
    out[count].i = s->i;
    out[count].j = s->j;
    out[count].delta = s->delta;
    out[count].F_n = s->F_n;
    out[count].history = s->h;
  }
  return count + 1;
}

size_t adem_world_get_contacts(const adem_world *world, adem_world_contact *out,
                               size_t max)
{
  size_t k, count = 0;
  for (k = 0; k < world->n_slots; k++)
    count = copy_contact(&world->slots[k], out, count, max);
  if (world->def.wall)
    for (k = 0; k < world->n; k++)
      count = copy_contact(&world->wall[k], out, count, max);
  return count;
}

void adem_world_get_coordination(const adem_world *world, size_t *pp,
                                 size_t *wall)
{
  size_t k;
  if (pp != NULL) {
    memset(pp, 0, world->n * sizeof *pp);
    for (k = 0; k < world->n_slots; k++)
      if (world->slots[k].h.in_contact) {
        pp[world->slots[k].i]++;
        pp[world->slots[k].j]++;
      }
  }
  if (wall != NULL)
    for (k = 0; k < world->n; k++)
      wall[k] = world->def.wall ? (size_t)world->wall[k].h.in_contact : 0;
}

adem_world_stats adem_world_get_stats(const adem_world *world)
{
  adem_world_stats s = world->stats;
  size_t k;
  s.contacts = s.wall_contacts = 0;
  for (k = 0; k < world->n_slots; k++)
    s.contacts += (size_t)world->slots[k].h.in_contact;
  if (world->def.wall)
    for (k = 0; k < world->n; k++)
      s.wall_contacts += (size_t)world->wall[k].h.in_contact;
  s.pairs = world->n_slots;
  return s;
}

static void add_slot_energy(const world_slot *s, adem_world_energy *e,
                            double diss[DISS_KINDS])
{
  int k;
  if (s->h.in_contact) {
    e->elastic_normal += adem_jkr_energy(&s->pair, s->delta, 1);
    e->elastic_tangential += s->E_springs;
  }
  for (k = 0; k < DISS_KINDS; k++)
    diss[k] += s->diss[k];
}

adem_world_energy adem_world_get_energy(const adem_world *world)
{
  const adem_world *w = world;
  adem_world_energy e;
  double diss[DISS_KINDS];
  size_t p, k;
  memset(&e, 0, sizeof e);
  memcpy(diss, w->diss_retired, sizeof diss);
  for (p = 0; p < w->n; p++) {
    double v2 = w->v[0][p] * w->v[0][p] + w->v[1][p] * w->v[1][p] +
                w->v[2][p] * w->v[2][p];
    double w2 = w->omega[0][p] * w->omega[0][p] + w->omega[1][p] * w->omega[1][p] +
                w->omega[2][p] * w->omega[2][p];
    e.kinetic_trans += 0.5 * w->m[p] * v2;
    e.kinetic_rot += 0.5 * w2 / w->inv_I[p];
    e.potential += w->m[p] * w->def.gravity * (w->x[2][p] - w->def.z_wall);
    if (w->def.wall)
      add_slot_energy(&w->wall[p], &e, diss);
  }
  for (k = 0; k < w->n_slots; k++)
    add_slot_energy(&w->slots[k], &e, diss);
  e.dissipated_damping = diss[DISS_DAMPING];
  e.dissipated_sliding = diss[DISS_SLIDING];
  e.dissipated_rolling = diss[DISS_ROLLING];
  e.dissipated_twisting = diss[DISS_TWISTING];
  e.dissipated_make_break = diss[DISS_MAKE_BREAK];
  e.frozen = w->frozen;
  e.removed = w->removed;
  e.total = e.kinetic_trans + e.kinetic_rot + e.potential + e.elastic_normal +
            e.elastic_tangential + e.dissipated_damping + e.dissipated_sliding +
            e.dissipated_rolling + e.dissipated_twisting +
            e.dissipated_make_break + e.frozen + e.removed;
  return e;
}

size_t adem_world_asleep(const adem_world *world) { return world->n_asleep; }
size_t adem_world_wakeups(const adem_world *world) { return world->wakeups; }
double adem_world_particle_steps(const adem_world *world) { return world->stepped; }

int adem_world_is_asleep(const adem_world *world, size_t i)
{
  return i < world->n && world->sleep[i].asleep;
}

void adem_world_momentum(const adem_world *world, double p[3])
{
  size_t i;
  int c;
  for (c = 0; c < 3; c++) {
    p[c] = 0;
    for (i = 0; i < world->n; i++)
      p[c] += world->m[i] * world->v[c][i];
  }
}

/* ---------------------------------------------------------------- */
/* For the layers above (world_priv.h)                              */
/* ---------------------------------------------------------------- */

static size_t find_root(size_t *parent, size_t a)
{
  while (parent[a] != a) {
    parent[a] = parent[parent[a]];   /* path halving */
    a = parent[a];
  }
  return a;
}

/* Joins the components of a and b under the smaller of their roots. */
static void join(size_t *parent, size_t a, size_t b)
{
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b)
    parent[a > b ? a : b] = a > b ? b : a;
}

void world_contact_components(const adem_world *w, size_t *root)
{
  const size_t n = w->n, substrate = w->n;
  size_t i, k;
  for (i = 0; i <= n; i++)
    root[i] = i;
  for (k = 0; k < w->n_slots; k++)
    if (w->slots[k].h.in_contact)
      join(root, w->slots[k].i, w->slots[k].j);
  if (w->def.wall)
    for (i = 0; i < n; i++)
      if (w->wall[i].h.in_contact)
        join(root, i, substrate);
  /* Every root is the smallest node of its tree, and a node's parent is
     smaller than it (or itself): in increasing order, each node's parent
     already points at its root. */
  for (i = 0; i <= n; i++)
    root[i] = root[root[i]];
}

int world_find_deep_overlap(const adem_world *w, double fraction, size_t *i,
                            size_t *j, double *delta)
{
  size_t k;
  for (k = 0; k < w->n_slots; k++) {
    const world_slot *s = &w->slots[k];
    double r = fmin(w->r[s->i], w->r[s->j]);
    if (s->h.in_contact && !(s->delta <= fraction * r)) {
      *i = s->i;
      *j = s->j;
      *delta = s->delta;
      return 1;
    }
  }
  return 0;
}

void world_forget_forces(adem_world *w)
{
  w->forces_valid = 0;
}

/* ---------------------------------------------------------------- */
/* Checkpoints                                                      */
/* ---------------------------------------------------------------- */

/*
 * The world as named arrays (world_priv.h; the list in doc/C-reliability.md):
 *
 *   world/def/...               the definition, field by field; material,
 *                               wall_material and model in subgroups
 *   world/time, steps, ...      the clock, counters and energy books
 *   world/particles/...         n rows: position, velocity, spin, force,
 *                               torque (n x 3), radius
 *   world/sleep/...             n rows: each particle's sleep record
 *   world/wall/...              n rows: each particle's wall contact
 *   world/pairs/...             one row per pair-list slot: i, j and the
 *                               contact's history, forces and dissipation
 *
 * A slot's effective pair properties (adem_pair) are not written: they
 * are a function of the two radii and the definition, computed on loading
 * by the same call that computes them for the pair list.
 */

#define F(type, field, kind, units) { #field, kind, offsetof(type, field), units }
#define COUNT(a) (sizeof a / sizeof a[0])

typedef char assert_enums_are_int[sizeof(adem_break_rule) == sizeof(int) &&
                                  sizeof(adem_rolling_radius) == sizeof(int)
                                  ? 1 : -1];

static const state_field world_def_fields[] = {
  F(adem_world_def, L_x, STATE_DOUBLE, "m"),
  F(adem_world_def, L_y, STATE_DOUBLE, "m"),
  F(adem_world_def, wall, STATE_INT, NULL),
  F(adem_world_def, z_wall, STATE_DOUBLE, "m"),
  F(adem_world_def, gravity, STATE_DOUBLE, "m/s^2"),
  F(adem_world_def, wall_w, STATE_DOUBLE, "J/m^2"),
  F(adem_world_def, r_min, STATE_DOUBLE, "m"),
  F(adem_world_def, r_max, STATE_DOUBLE, "m"),
  F(adem_world_def, U0, STATE_DOUBLE, "m/s"),
  F(adem_world_def, dt, STATE_DOUBLE, "s"),
  F(adem_world_def, skin, STATE_DOUBLE, "m"),
  F(adem_world_def, unchecked_dt, STATE_INT, NULL),
  F(adem_world_def, threads, STATE_INT, NULL),
  F(adem_world_def, sleep, STATE_INT, NULL),
  F(adem_world_def, sleep_speed, STATE_DOUBLE, NULL),
  F(adem_world_def, sleep_force, STATE_DOUBLE, NULL),
  F(adem_world_def, sleep_window, STATE_DOUBLE, NULL),
};

static const state_field material_fields[] = {
  F(adem_material, E, STATE_DOUBLE, "Pa"),
  F(adem_material, nu, STATE_DOUBLE, NULL),
  F(adem_material, rho, STATE_DOUBLE, "kg/m^3"),
};

static const state_field model_fields[] = {
  F(adem_model, w, STATE_DOUBLE, "J/m^2"),
  F(adem_model, mu_f, STATE_DOUBLE, NULL),
  F(adem_model, theta_crit, STATE_DOUBLE, "rad"),
  F(adem_model, alpha_n, STATE_DOUBLE, NULL),
  F(adem_model, break_rule, STATE_INT, NULL),
  F(adem_model, rolling_radius, STATE_INT, NULL),
};

static const state_field world_counter_fields[] = {
  F(adem_world, time, STATE_DOUBLE, "s"),
  F(adem_world, steps, STATE_SIZE, NULL),
  F(adem_world, forces_valid, STATE_INT, NULL),
  { "contacts", STATE_SIZE, offsetof(adem_world, stats.contacts), NULL },
  { "wall_contacts", STATE_SIZE, offsetof(adem_world, stats.wall_contacts), NULL },
  { "made", STATE_SIZE, offsetof(adem_world, stats.made), NULL },
  { "broken", STATE_SIZE, offsetof(adem_world, stats.broken), NULL },
  { "slips", STATE_SIZE, offsetof(adem_world, stats.slips), NULL },
  { "rebuilds", STATE_SIZE, offsetof(adem_world, stats.rebuilds), NULL },
  { "pairs", STATE_SIZE, offsetof(adem_world, stats.pairs), NULL },
  { "retired_damping", STATE_DOUBLE,
    offsetof(adem_world, diss_retired) + DISS_DAMPING * sizeof(double), "J" },
  { "retired_sliding", STATE_DOUBLE,
    offsetof(adem_world, diss_retired) + DISS_SLIDING * sizeof(double), "J" },
  { "retired_rolling", STATE_DOUBLE,
    offsetof(adem_world, diss_retired) + DISS_ROLLING * sizeof(double), "J" },
  { "retired_twisting", STATE_DOUBLE,
    offsetof(adem_world, diss_retired) + DISS_TWISTING * sizeof(double), "J" },
  { "retired_make_break", STATE_DOUBLE,
    offsetof(adem_world, diss_retired) + DISS_MAKE_BREAK * sizeof(double), "J" },
  F(adem_world, removed, STATE_DOUBLE, "J"),
  F(adem_world, frozen, STATE_DOUBLE, "J"),
  F(adem_world, n_asleep, STATE_SIZE, NULL),
  F(adem_world, wakeups, STATE_SIZE, NULL),
};
#undef F

/* The doubles of a slot, each 1 or 3 per slot (h.in_contact, i and j are
   written apart: integers). */
typedef struct {
  const char *name;
  size_t offset, cols;
  const char *units;
} slot_doubles;

#define SD(field, cols, units) { #field, offsetof(world_slot, field), cols, units }
static const slot_doubles slot_fields[] = {
  { "delta_t", offsetof(world_slot, h.delta_t), 3, "m" },
  { "xi", offsetof(world_slot, h.xi), 3, "m" },
  { "phi_t", offsetof(world_slot, h.phi_t), 1, "rad" },
  { "overlap", offsetof(world_slot, delta), 1, "m" },
  SD(F_n, 1, "N"),
  SD(E_springs, 1, "J"),
  SD(F_i, 3, "N"),
  SD(T_i, 3, "N m"),
  SD(T_j, 3, "N m"),
  { "dissipated_damping", offsetof(world_slot, diss) + DISS_DAMPING * sizeof(double), 1, "J" },
  { "dissipated_sliding", offsetof(world_slot, diss) + DISS_SLIDING * sizeof(double), 1, "J" },
  { "dissipated_rolling", offsetof(world_slot, diss) + DISS_ROLLING * sizeof(double), 1, "J" },
  { "dissipated_twisting", offsetof(world_slot, diss) + DISS_TWISTING * sizeof(double), 1, "J" },
  { "dissipated_make_break", offsetof(world_slot, diss) + DISS_MAKE_BREAK * sizeof(double), 1, "J" },
};
#undef SD

static adem_status put_f64s(adem_state *st, const char *name, const double *v,
                            size_t rows, size_t cols, const char *units,
                            adem_error *err)
{
  return state_put(st, name, ADEM_STATE_F64, cols == 1 ? 1 : 2, rows, cols, v,
                   units, err);
}

/* The slots' fields as arrays "<group>/<name>"; scratch holds 3 count
   doubles (or unsigned long longs). */
static adem_status put_slots(adem_state *st, const char *group,
                             const world_slot *slots, size_t count, int with_ij,
                             void *scratch, adem_error *err)
{
  double *d = scratch;
  unsigned long long *u = scratch;
  char name[96];
  size_t f, k;
  int c;
  adem_status status;
  for (f = 0; f < COUNT(slot_fields); f++) {
    const slot_doubles *sd = &slot_fields[f];
    for (k = 0; k < count; k++)
      for (c = 0; c < (int)sd->cols; c++)
        d[sd->cols * k + c] =
            ((const double *)((const char *)&slots[k] + sd->offset))[c];
    snprintf(name, sizeof name, "%s/%s", group, sd->name);
    if ((status = put_f64s(st, name, d, count, sd->cols, sd->units, err)))
      return status;
  }
  for (k = 0; k < count; k++)
    u[k] = (unsigned long long)slots[k].h.in_contact;
  snprintf(name, sizeof name, "%s/in_contact", group);
  if ((status = state_put(st, name, ADEM_STATE_U64, 1, count, 1, u, NULL, err)))
    return status;
  if (!with_ij)
    return ADEM_OK;
  for (k = 0; k < count; k++)
    u[k] = slots[k].i;
  snprintf(name, sizeof name, "%s/i", group);
  if ((status = state_put(st, name, ADEM_STATE_U64, 1, count, 1, u, NULL, err)))
    return status;
  for (k = 0; k < count; k++)
    u[k] = slots[k].j;
  snprintf(name, sizeof name, "%s/j", group);
  return state_put(st, name, ADEM_STATE_U64, 1, count, 1, u, NULL, err);
}

/* The same fields read back into count slots (i, j and the pair apart). */
static adem_status get_slots(const adem_state *st, const char *group,
                             world_slot *slots, size_t count, adem_error *err)
{
  char name[96];
  const unsigned long long *u;
  size_t f, k;
  int c;
  for (f = 0; f < COUNT(slot_fields); f++) {
    const slot_doubles *sd = &slot_fields[f];
    const double *d;
    snprintf(name, sizeof name, "%s/%s", group, sd->name);
    d = state_get(st, name, ADEM_STATE_F64, sd->cols == 1 ? 1 : 2, count, sd->cols,
                  NULL, err);
    if (d == NULL)
      return ADEM_EFORMAT;
    for (k = 0; k < count; k++)
      for (c = 0; c < (int)sd->cols; c++)
        ((double *)((char *)&slots[k] + sd->offset))[c] = d[sd->cols * k + c];
  }
  snprintf(name, sizeof name, "%s/in_contact", group);
  if ((u = state_get(st, name, ADEM_STATE_U64, 1, count, 1, NULL, err)) == NULL ||
      state_check_max(name, u, count, 1, err))
    return ADEM_EFORMAT;
  for (k = 0; k < count; k++)
    slots[k].h.in_contact = (int)u[k];
  return ADEM_OK;
}

adem_status world_def_save(const adem_world_def *def, adem_state *st,
                           adem_error *err)
{
  adem_status status;
  if ((status = state_put_fields(st, "world/def", world_def_fields,
                                 COUNT(world_def_fields), def, err)) ||
      (status = state_put_fields(st, "world/def/material", material_fields,
                                 COUNT(material_fields), &def->material, err)) ||
      (status = state_put_fields(st, "world/def/wall_material", material_fields,
                                 COUNT(material_fields), &def->wall_material, err)))
    return status;
  return state_put_fields(st, "world/def/model", model_fields, COUNT(model_fields),
                          &def->model, err);
}

adem_status world_def_load(adem_world_def *def, const adem_state *st,
                           adem_error *err)
{
  adem_status status;
  memset(def, 0, sizeof *def);
  if ((status = state_get_fields(st, "world/def", world_def_fields,
                                 COUNT(world_def_fields), def, err)) ||
      (status = state_get_fields(st, "world/def/material", material_fields,
                                 COUNT(material_fields), &def->material, err)) ||
      (status = state_get_fields(st, "world/def/wall_material", material_fields,
                                 COUNT(material_fields), &def->wall_material, err)))
    return status;
  return state_get_fields(st, "world/def/model", model_fields, COUNT(model_fields),
                          &def->model, err);
}

adem_status world_state_save(const adem_world *w, adem_state *st, adem_error *err)
{
  static const char *const vectors[5] = { "position", "velocity", "spin", "force",
                                          "torque" };
  static const char *const units[5] = { "m", "m/s", "rad/s", "N", "N m" };
  const size_t n = w->n, rows = n > w->n_slots ? n : w->n_slots;
  double *d = malloc((3 * rows + 1) * sizeof *d);
  unsigned long long *u = (unsigned long long *)d, count;
  char name[64];
  size_t p;
  int v, c;
  adem_status status;
  if (d == NULL)
    return adem_error_set(err, ADEM_ENOMEM, "out of memory writing a checkpoint");
  count = n;
  status = state_put_fields(st, "world", world_counter_fields,
                            COUNT(world_counter_fields), w, err);
  if (!status)
    status = state_put(st, "world/particles/count", ADEM_STATE_U64, 0, 1, 1, &count,
                       NULL, err);
  for (v = 0; !status && v < 5; v++) {
    double *const *a = v == 0 ? w->x : v == 1 ? w->v : v == 2 ? w->omega
                     : v == 3 ? w->force : w->torque;
    for (p = 0; p < n; p++)
      for (c = 0; c < 3; c++)
        d[3 * p + c] = a[c][p];
    snprintf(name, sizeof name, "world/particles/%s", vectors[v]);
    status = put_f64s(st, name, d, n, 3, units[v], err);
  }
  if (!status)
    status = put_f64s(st, "world/particles/radius", w->r, n, 1, "m", err);
  /* the sleep records */
  for (v = 0; !status && v < 2; v++) {
    for (p = 0; p < n; p++)
      for (c = 0; c < 3; c++)
        d[3 * p + c] = v == 0 ? w->sleep[p].F_ref[c] : w->sleep[p].T_ref[c];
    status = put_f64s(st, v == 0 ? "world/sleep/F_ref" : "world/sleep/T_ref", d, n,
                      3, v == 0 ? "N" : "N m", err);
  }
  for (v = 0; !status && v < 3; v++) {
    for (p = 0; p < n; p++)
      u[p] = v == 0 ? w->sleep[p].quiet_since
           : v == 1 ? w->sleep[p].asleep : w->sleep[p].event;
    status = state_put(st, v == 0 ? "world/sleep/quiet_since"
                           : v == 1 ? "world/sleep/asleep" : "world/sleep/event",
                       ADEM_STATE_U64, 1, n, 1, u, NULL, err);
  }
  if (!status)
    status = put_slots(st, "world/wall", w->wall, n, 0, d, err);
  count = w->n_slots;
  if (!status)
    status = state_put(st, "world/pairs/count", ADEM_STATE_U64, 0, 1, 1, &count,
                       NULL, err);
  if (!status)
    status = put_slots(st, "world/pairs", w->slots, w->n_slots, 1, d, err);
  free(d);
  return status;
}

adem_status world_state_load(adem_world *w, const adem_state *st, adem_error *err)
{
  static const char *const vectors[5] = { "position", "velocity", "spin", "force",
                                          "torque" };
  const unsigned long long *count, *u, *uj;
  const double *d;
  char name[64];
  size_t n, n_slots, i;
  int v, c;
  if ((count = state_get(st, "world/particles/count", ADEM_STATE_U64, 0, 1, 1,
                         NULL, err)) == NULL)
    return ADEM_EFORMAT;
  n = (size_t)*count;
  if ((count = state_get(st, "world/pairs/count", ADEM_STATE_U64, 0, 1, 1, NULL,
                         err)) == NULL)
    return ADEM_EFORMAT;
  n_slots = (size_t)*count;
  /* The counts must be those of the arrays before anything is allocated. */
  if (state_get(st, "world/particles/radius", ADEM_STATE_F64, 1, n, 1, NULL,
                err) == NULL ||
      state_get(st, "world/pairs/i", ADEM_STATE_U64, 1, n_slots, 1, NULL, err) == NULL)
    return ADEM_EFORMAT;
  if (reserve_particles(w, n + 1, 0) ||
      (n_slots > w->cap_slots &&
       !grow((void **)&w->slots, sizeof(world_slot), n_slots + 16)))
    return adem_error_set(err, ADEM_ENOMEM, "out of memory restoring %lu particles",
                          (unsigned long)n);
  if (n_slots > w->cap_slots)
    w->cap_slots = n_slots + 16;
  if (state_get_fields(st, "world", world_counter_fields,
                       COUNT(world_counter_fields), w, err))
    return ADEM_EFORMAT;
  if (w->forces_valid > 1)
    return adem_error_set(err, ADEM_EFORMAT, "checkpoint: world/forces_valid = %d "
                          "is not 0 or 1", w->forces_valid);
  for (v = 0; v < 5; v++) {
    double **a = v == 0 ? w->x : v == 1 ? w->v : v == 2 ? w->omega
               : v == 3 ? w->force : w->torque;
    snprintf(name, sizeof name, "world/particles/%s", vectors[v]);
    if ((d = state_get(st, name, ADEM_STATE_F64, 2, n, 3, NULL, err)) == NULL)
      return ADEM_EFORMAT;
    for (i = 0; i < n; i++)
      for (c = 0; c < 3; c++)
        a[c][i] = d[3 * i + c];
  }
  d = state_get(st, "world/particles/radius", ADEM_STATE_F64, 1, n, 1, NULL, err);
  for (i = 0; i < n; i++) {
    double r = d[i];
    if (!(r >= w->def.r_min && r <= w->def.r_max))
      return adem_error_set(err, ADEM_EFORMAT, "checkpoint: world/particles/radius"
                            "[%lu] = %g m is outside [r_min, r_max] = [%g, %g]",
                            (unsigned long)i, r, w->def.r_min, w->def.r_max);
    w->r[i] = r;
    /* exactly as adem_world_add() computes them */
    w->m[i] = w->def.material.rho * (4.0 / 3.0) * M_PI * r * r * r;
    w->inv_m[i] = 1.0 / w->m[i];
    w->inv_I[i] = 1.0 / (0.4 * w->m[i] * r * r);
  }
  /* the sleep records */
  for (v = 0; v < 2; v++) {
    if ((d = state_get(st, v == 0 ? "world/sleep/F_ref" : "world/sleep/T_ref",
                       ADEM_STATE_F64, 2, n, 3, NULL, err)) == NULL)
      return ADEM_EFORMAT;
    for (i = 0; i < n; i++)
      for (c = 0; c < 3; c++)
        (v == 0 ? w->sleep[i].F_ref : w->sleep[i].T_ref)[c] = d[3 * i + c];
  }
  for (v = 0; v < 3; v++) {
    const char *sname = v == 0 ? "world/sleep/quiet_since"
                      : v == 1 ? "world/sleep/asleep" : "world/sleep/event";
    if ((u = state_get(st, sname, ADEM_STATE_U64, 1, n, 1, NULL, err)) == NULL ||
        (v > 0 && state_check_max(sname, u, n, 1, err)))
      return ADEM_EFORMAT;
    for (i = 0; i < n; i++) {
      if (v == 0)
        w->sleep[i].quiet_since = (size_t)u[i];
      else if (v == 1)
        w->sleep[i].asleep = (unsigned char)u[i];
      else
        w->sleep[i].event = (unsigned char)u[i];
    }
  }
  /* the wall contacts: particle p's is slot p, of the pair p-wall */
  if (n > 0)   /* (memset of a NULL array, even of 0 bytes, is undefined) */
    memset(w->wall, 0, n * sizeof *w->wall);
  if (get_slots(st, "world/wall", w->wall, n, err))
    return ADEM_EFORMAT;
  for (i = 0; i < n; i++) {
    w->wall[i].i = i;
    w->wall[i].j = ADEM_WORLD_WALL;
    adem_jkr_pair_wall(w->r[i], &w->def.material, &w->def.wall_material,
                       world_def_wall_w(&w->def), &w->wall[i].pair, NULL);
  }
  /* the pair list, sorted by (i, j) with i < j < n */
  if (n_slots > 0)
    memset(w->slots, 0, n_slots * sizeof *w->slots);
  if (get_slots(st, "world/pairs", w->slots, n_slots, err) ||
      (u = state_get(st, "world/pairs/i", ADEM_STATE_U64, 1, n_slots, 1, NULL,
                     err)) == NULL ||
      (uj = state_get(st, "world/pairs/j", ADEM_STATE_U64, 1, n_slots, 1, NULL,
                      err)) == NULL)
    return ADEM_EFORMAT;
  for (i = 0; i < n_slots; i++) {
    world_slot *s = &w->slots[i];
    if (!(u[i] < uj[i] && uj[i] < n) ||
        (i > 0 && !(u[i - 1] < u[i] || (u[i - 1] == u[i] && uj[i - 1] < uj[i]))))
      return adem_error_set(err, ADEM_EFORMAT, "checkpoint: world/pairs[%lu] is "
                            "(%llu, %llu) with %lu particles: the pairs must be "
                            "(i, j), i < j < n, in increasing order",
                            (unsigned long)i, u[i], uj[i], (unsigned long)n);
    s->i = (size_t)u[i];
    s->j = (size_t)uj[i];
    adem_jkr_pair(w->r[s->i], &w->def.material, w->r[s->j], &w->def.material,
                  w->def.model.w, &s->pair, NULL);
  }
  w->n = n;
  w->n_slots = n_slots;
  w->need_rebuild = 1;
  w->sleep_dirty = 1;
  return ADEM_OK;
}
