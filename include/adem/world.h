/*
 * adem/world.h -- a world of adhesive spheres that another C code can
 * drive: particles, the substrate wall, the periodic box, gravity, their
 * contacts with their histories, and diagnostics.
 *
 * The time stepping itself (velocity Verlet, the time-step rule) is the
 * module integrate (adem/integrate.h); this header holds the object it
 * steps.  Typical use:
 *
 *     adem_world_def def = adem_world_def_default();   // doc/model.md §11
 *     def.L_x = def.L_y = 20e-6;
 *     adem_world *w = adem_world_alloc(&def, &err);
 *     adem_world_add(w, x, v, omega, 1e-6, &err);      // any time, also mid-run
 *     adem_integrate_run(w, 1000, &err);               // 1000 steps
 *     adem_world_view view = adem_world_get_view(w);   // positions etc.
 *     adem_world_free(w);
 *
 * Geometry: the box is periodic in x (period L_x) and y (period L_y); the
 * substrate, if enabled, is the plane z = z_wall with the open half-space
 * above it; gravity acts along -z.  Positions are kept wrapped into
 * [0, L_x) x [0, L_y).
 *
 * Storage is structure of arrays, one array per quantity so that loops
 * vectorise: x, v, omega, force and torque are each three arrays of n
 * doubles.  Views returned by
 * adem_world_get_view() and adem_world_get_contacts() are valid until the
 * next call that changes the world (step, add, set).
 *
 * Threads: with OpenMP the force evaluation runs in parallel, and its
 * results are bitwise identical for every number of threads: each contact
 * writes only its own record, and each particle sums its contacts in a
 * fixed order (there are no order-dependent atomic sums).
 */
#ifndef ADEM_WORLD_H
#define ADEM_WORLD_H

#include <stddef.h>

#include "adem/contact.h"
#include "adem/error.h"
#include "adem/params.h"
#include "adem/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* [doc:world-def] */
/* How a world is made.  Fill with adem_world_def_default(). */
typedef struct adem_world_def {
  double L_x, L_y;          /* periods of the box, m, > 0. Default 20e-6 each
                               (Table S1: L = 20 r_p, r_p = 1 um) */
  int wall;                 /* 1: a substrate wall at z = z_wall. Default 1 */
  double z_wall;            /* height of the wall, m. Default 0 */
  double gravity;           /* g along -z, m/s^2, >= 0. Default 9.81 (Table S1) */
  adem_material material;   /* of every particle. Default adem_material_default() */
  adem_material wall_material; /* of the wall. Default: the particles' (doc/model.md §6) */
  double wall_w;            /* work of adhesion between a sphere and the wall,
                               J/m^2, >= 0 and finite; < 0 means model.w, the
                               spheres' own.  0 makes the wall a Hertz
                               (non-adhesive) substrate.  Default -1: the
                               same as the spheres (doc/model.md §6) */
  adem_model model;         /* sphere-sphere and sphere-wall interaction.
                               Default adem_model_default() */
  double r_min, r_max;      /* the smallest and largest radius that will be
                               added, m; they size the neighbour search and
                               the time step. Default 1e-6 both (Table S1) */
  double U0;                /* the impact speed the time step must resolve
                               (the Hertz time of doc/model.md §7), m/s, > 0.
                               Default 0.5 (Table S2) */
  double dt;                /* time step, s; 0 chooses the default rule of
                               doc/model.md §7 (adem_integrate_dt_default()).
                               Default 0 */
  double skin;              /* Verlet skin of the pair list, m, > 0; 0 means
                               the default, adem_world_default_skin().
                               Default 0 */
  int unchecked_dt;         /* 1: accept a dt that cannot resolve a contact.
                               Only for provoking the instability guard in
                               tests; never for results. Default 0 */
  int threads;              /* OpenMP threads for this world; 0 = OpenMP's
                               default. Results do not depend on it. Default 0 */
  /* Sleeping of settled spheres (doc chapter 7, "Sleeping"): a sphere
     that touches something and has been quiet for sleep_window -- no
     contact of it made, broken or slipped, speed and spin r below
     sleep_speed U0, its force steady within sleep_force F_C -- is no
     longer moved, and a contact between two sleeping spheres is no
     longer evaluated.  It wakes when the force on it moves sleep_force
     F_C away from its force when it fell asleep, or one of its contacts
     is made, breaks or slips; its sleeping contacts wake with it. */
  int sleep;                /* 1: sleeping on (steps then run on one thread);
                               0: every sphere is stepped. Default 0 */
  double sleep_speed;       /* speed threshold as a fraction of U0, > 0.
                               Default 0.05 [decided here] */
  double sleep_force;       /* force threshold as a fraction of the pull-off
                               force F_C of two r_max spheres (the weight
                               m g without adhesion), > 0; the torque's is
                               this times F_C r_max. Default 0.05 */
  double sleep_window;      /* quiet time before a sphere sleeps, in contact
                               times T (doc/model.md §7: the smaller of the
                               zero-load oscillation period and the Hertz
                               time), > 0. Default 20 */
} adem_world_def;
/* [/doc:world-def] */

ADEM_API adem_world_def adem_world_def_default(void);

/*
 * The skin that skin = 0 stands for [decided here]: 0.1 r_max, or 0.2 r_max
 * with sleeping.  The skin changes only how often the pair list is rebuilt,
 * never a result (a listed pair out of contact exerts nothing).  Exact
 * stepping evaluates every listed pair each step, so a thin skin pays;
 * with sleeping only the pairs of awake spheres are evaluated, while the
 * spheres in flight trigger the rebuilds, so a wider one does.
 */
ADEM_API double adem_world_default_skin(const adem_world_def *def);

/*
 * Checks every field (materials and model included) and that the time
 * step, default or given, resolves a contact (adem_integrate_dt_check()).
 * ADEM_EINVAL with a message naming the field, its value and the range.
 */
ADEM_API adem_status adem_world_def_validate(const adem_world_def *def, adem_error *err);

typedef struct adem_world adem_world;

/* Allocates a world with no particles.  NULL on bad def or no memory. */
ADEM_API adem_world *adem_world_alloc(const adem_world_def *def, adem_error *err);

/* Frees the world; NULL is a no-op. */
ADEM_API void adem_world_free(adem_world *world);

/* Changes the number of OpenMP threads (0: OpenMP's default); results do
   not depend on it.  ADEM_EINVAL for a negative number. */
ADEM_API adem_status adem_world_set_threads(adem_world *world, int threads,
                                            adem_error *err);

/* The number of threads a step uses: 1 with sleep = 1 (sleeping steps on
   one thread); otherwise the one set, or for 0 OpenMP's default
   (omp_get_max_threads(): OMP_NUM_THREADS, else the cores); 1 in a build
   without OpenMP. */
ADEM_API int adem_world_get_threads(const adem_world *world);

/* The definition the world was made with, dt resolved (never 0). */
ADEM_API const adem_world_def *adem_world_get_def(const adem_world *world);

/*
 * Makes room for n particles in all (so that adding up to n of them
 * allocates nothing for the particles themselves; the pair list still
 * grows with the contacts).  A code that knows how many spheres it will
 * add calls this first, so that running out of memory happens at once,
 * not hours into a run.  ADEM_ENOMEM with the size in the message.
 */
ADEM_API adem_status adem_world_reserve(adem_world *world, size_t n, adem_error *err);

/*
 * Adds a sphere of radius r (m, in [r_min, r_max]) at x (m), with velocity
 * v (m/s) and angular velocity omega (rad/s); omega may be NULL (no spin).
 * Its index is the number of particles before the call.  x[0], x[1] are
 * wrapped into the box; x[2] must not be below the wall.  The new particle
 * starts with no contacts; if it overlaps another, they snap into contact
 * at the next step.  ADEM_EINVAL (non-finite values, r out of range, below
 * the wall) or ADEM_ENOMEM.
 */
ADEM_API adem_status adem_world_add(adem_world *world, const double x[3],
                                    const double v[3], const double omega[3], double r,
                                    adem_error *err);

/*
 * Moves particle i to x with velocity v and angular velocity omega (may
 * be NULL), as if it were a new particle: all its contacts are dropped
 * (their stored energy is counted as removed, not dissipated).  Used by the
 * deposition to re-release a particle.  ADEM_EINVAL for a bad index/value.
 */
ADEM_API adem_status adem_world_set_particle(adem_world *world, size_t i,
                                             const double x[3], const double v[3],
                                             const double omega[3], adem_error *err);

/*
 * Sets particle i's velocity to v (m/s), keeping everything else: its
 * position, spin, contacts and their histories (the deposition's lid
 * reflects a sphere so).  ADEM_EINVAL for a bad index or a v not finite.
 */
ADEM_API adem_status adem_world_set_velocity(adem_world *world, size_t i,
                                             const double v[3], adem_error *err);

/*
 * Takes particle i out of the world for good (the deposition's open top):
 * its contacts are dropped, and particles i + 1 ... n - 1 move down one
 * index each, keeping their order.  Its kinetic and potential energy and
 * its contacts' stored energy are counted as removed, so the energy
 * balance stays closed.  The others' forces stay those of the last
 * evaluation until the next step, as after adem_world_set_particle().
 * ADEM_EINVAL for a bad index.
 */
ADEM_API adem_status adem_world_remove(adem_world *world, size_t i, adem_error *err);

/* Read-only views of the particle arrays (valid until the world changes). */
typedef struct adem_world_view {
  size_t n;                 /* number of particles */
  const double *x[3];       /* centres, m (x, y wrapped into the box) */
  const double *v[3];       /* velocities, m/s */
  const double *omega[3];   /* angular velocities, rad/s */
  const double *force[3];   /* total force at the last evaluation, N */
  const double *torque[3];  /* total torque at the last evaluation, N m */
  const double *r;          /* radii, m */
  const double *m;          /* masses, kg */
} adem_world_view;

ADEM_API adem_world_view adem_world_get_view(const adem_world *world);

/* Simulated time (s), steps taken, and the time step (s). */
ADEM_API double adem_world_time(const adem_world *world);
ADEM_API size_t adem_world_steps(const adem_world *world);
ADEM_API double adem_world_dt(const adem_world *world);

/* The j of a contact with the wall. */
#define ADEM_WORLD_WALL ((size_t)-1)

/* One contact that is in contact (JKR state 1). */
typedef struct adem_world_contact {
  size_t i, j;              /* particles, i < j; j = ADEM_WORLD_WALL for the wall */
  double delta;             /* overlap at the last evaluation, m (< 0: a neck in tension) */
  double F_n;               /* normal force (elastic + damping), N, > 0 repulsive */
  adem_contact_history history;
} adem_world_contact;

/*
 * Copies the contacts that are in contact into *out (at most max of them;
 * pass max = 0 to count) and returns how many there are.  Sorted: pairs
 * by (i, j), then wall contacts by i.
 */
ADEM_API size_t adem_world_get_contacts(const adem_world *world, adem_world_contact *out,
                                        size_t max);

/*
 * Per-particle numbers of contacts in contact: particle-particle contacts
 * into pp[i] and the wall contact (0 or 1) into wall[i], for i < n.  Either
 * array may be NULL; each must hold adem_world_get_view().n entries.
 */
ADEM_API void adem_world_get_coordination(const adem_world *world, size_t *pp,
                                          size_t *wall);

/* Counts of contacts in contact, and events since the world was made. */
typedef struct adem_world_stats {
  size_t contacts;          /* particle-particle contacts in contact */
  size_t wall_contacts;     /* particle-wall contacts in contact */
  size_t made;              /* contacts made (snap-ins) */
  size_t broken;            /* contacts broken */
  size_t slips;             /* contact-steps at a sliding, rolling or twisting limit */
  size_t rebuilds;          /* pair-list rebuilds */
  size_t pairs;             /* entries of the current pair list */
} adem_world_stats;

ADEM_API adem_world_stats adem_world_get_stats(const adem_world *world);

/*
 * Energy bookkeeping (J).  kinetic + potential + elastic + dissipated +
 * frozen + removed is conserved by the equations of motion; its drift measures the
 * integration error.  Dissipation is integrated with the half-step
 * velocities of velocity Verlet, so it is exact to O(dt).
 */
typedef struct adem_world_energy {
  double kinetic_trans;     /* sum m v^2 / 2 */
  double kinetic_rot;       /* sum I omega^2 / 2, I = (2/5) m r^2 */
  double potential;         /* gravity, sum m g (z - z_wall) */
  double elastic_normal;    /* JKR energy stored in contacts (adem_jkr_energy) */
  double elastic_tangential;/* sliding, rolling and twisting springs */
  double dissipated_damping;   /* normal, tangential and twisting dashpots */
  double dissipated_sliding;   /* sliding slip */
  double dissipated_rolling;   /* irreversible rolling */
  double dissipated_twisting;  /* twisting slip */
  double dissipated_make_break;/* energy left in a contact when it breaks */
  double frozen;            /* kinetic energy of spheres when they fell
                               asleep (their velocities are zeroed) */
  double removed;           /* energy taken out of the world: stored energy of
                               contacts dropped by set_particle and remove,
                               and the kinetic and potential energy of
                               removed particles */
  double total;             /* the sum of all of the above */
} adem_world_energy;

ADEM_API adem_world_energy adem_world_get_energy(const adem_world *world);

/* Spheres asleep now (0 unless def.sleep = 1), and wake-ups so far. */
ADEM_API size_t adem_world_asleep(const adem_world *world);
ADEM_API size_t adem_world_wakeups(const adem_world *world);

/*
 * Particle-steps integrated: the sum over the steps run of the particles
 * moved in each (all of them with exact stepping, the awake ones with
 * sleeping), since this world was allocated or loaded from a checkpoint
 * (it is not part of the state).  The cost of a run in a unit that does
 * not depend on the machine.
 */
ADEM_API double adem_world_particle_steps(const adem_world *world);

/* 1 if particle i (< n) is asleep, else 0. */
ADEM_API int adem_world_is_asleep(const adem_world *world, size_t i);

/* Total linear momentum sum m v (kg m/s). */
ADEM_API void adem_world_momentum(const adem_world *world, double p[3]);

#ifdef __cplusplus
}
#endif

#endif /* ADEM_WORLD_H */
