/*
 * world_impl.h -- the inside of adem_world, shared by world.c (bookkeeping),
 * integrate.c (time stepping), contact_block.c and contact_slot.c (the
 * contact loop) and sleep.c; not installed.
 *
 * Invariants:
 *   - particle arrays hold n entries (capacity cap); x, y are wrapped into
 *     [0, L_x) x [0, L_y);
 *   - slots[0 .. n_slots) is the current pair list, sorted by (i, j) with
 *     i < j, one slot per pair of the neighbour search; a slot carries its
 *     contact's history and cumulative dissipation, so a pair that stays in
 *     the list keeps them across rebuilds;
 *   - every pair that is in contact is in the list (its centres are closer
 *     than r_i + r_j + delta_C <= the list cutoff);
 *   - csr_start/csr_entry list, for each particle, the slots it belongs to
 *     in increasing slot order (entry = 2 slot + role, role 0 for i, 1 for
 *     j): summing forces in that order makes the result independent of the
 *     number of threads;
 *   - slot_start and low_partner, made with the index, say where each
 *     particle's own slots begin in the list and which of its partners
 *     comes first: what the contact loop needs to sum a particle's forces
 *     as soon as its slots are evaluated (integrate.c);
 *   - wall[p] is particle p's contact with the substrate.
 */
#ifndef ADEM_WORLD_IMPL_H
#define ADEM_WORLD_IMPL_H

#include <math.h>
#include <string.h>

#include "adem/cells.h"
#include "adem/world.h"
#include "periodic.h"
#include "timestep.h"
#include "world_priv.h"

/* Kinds of dissipation, the order of adem_world_energy's fields. */
enum {
  DISS_DAMPING, DISS_SLIDING, DISS_ROLLING, DISS_TWISTING, DISS_MAKE_BREAK,
  DISS_KINDS
};

/* One contact (or potential contact) and what it remembers. */
typedef struct world_slot {
  size_t i, j;                 /* particles; j unused for a wall slot */
  adem_pair pair;              /* effective properties of the pair */
  adem_contact_history h;      /* JKR state and tangential histories */
  double delta;                /* overlap at the last evaluation, m */
  double F_n;                  /* normal force at the last evaluation, N */
  double E_springs;            /* tangential spring energy after the last step, J */
  double F_i[3], T_i[3], T_j[3];  /* what it exerted at the last evaluation */
  double diss[DISS_KINDS];     /* cumulative dissipation, J */
} world_slot;

/* A particle's sleeping state (sleep.c; used only with def.sleep = 1). */
typedef struct world_sleep {
  double F_ref[3], T_ref[3];   /* awake: its force (N) and torque (N m) when
                                  its quiet time began; asleep: when it fell
                                  asleep */
  size_t quiet_since;          /* the step its quiet time began */
  unsigned char asleep;        /* 1: not moved; its sleeping pairs not evaluated */
  unsigned char event;         /* a contact of it was made, broke or slipped
                                  in this step */
} world_sleep;

struct adem_world {
  adem_world_def def;          /* dt resolved */
  adem_jkr_table *table;
  adem_cells *cells;

  size_t n, cap;
  double *x[3], *v[3], *omega[3], *force[3], *torque[3];
  double *r, *m, *inv_m, *inv_I;
  world_slot *wall;            /* n of them (used only if def.wall) */

  adem_pair widest;            /* the pair of two r_max spheres */
  const adem_pair *pair_all;   /* &widest if every sphere is alike (r_min =
                                  r_max: every pair is widest), else NULL */
  world_slot *slots;           /* the pair list */
  size_t n_slots, cap_slots;
  world_slot *slots_spare;     /* the next pair list, built during a rebuild */
  size_t cap_spare;
  size_t *csr_start, *csr_entry;
  size_t cap_csr;
  size_t *slot_start;          /* slot_start[p]: the first slot whose i >= p
                                  (n + 1 of them) */
  size_t *low_partner;         /* low_partner[p]: p's lowest partner in the
                                  list, or p if none is lower (n of them) */
  size_t cap_starts;
  int need_rebuild;            /* set by add/set_particle */
  int forces_valid;            /* forces of the current state evaluated */

  double time;
  size_t steps;
  adem_world_stats stats;      /* event counters (contacts, wall_contacts and
                                  pairs are recomputed when asked) */
  double diss_retired[DISS_KINDS]; /* dissipation of slots that left the list */
  double removed;              /* energy of contacts dropped by set_particle */
  double stepped;              /* particle-steps integrated by this copy of
                                  the world (not checkpointed) */

  /* Sleeping (sleep.c), with def.sleep = 1. */
  world_sleep *sleep;          /* n of them */
  size_t n_asleep, wakeups;
  double frozen;               /* kinetic energy zeroed by falling asleep, J */
  double sleep_v2, sleep_F2, sleep_T2; /* thresholds, squared: (m/s)^2,
                                  N^2, (N m)^2 */
  size_t sleep_steps;          /* quiet steps before sleeping */
  int sleep_dirty;             /* the lists below are out of date: rebuild */
  size_t *awake, n_awake, cap_awake;         /* awake particles, in order */
  size_t *boundary, n_boundary, cap_boundary; /* sleeping particles with an
                                                active slot, in order */
  size_t *active, n_active, cap_active;      /* slots with an awake particle */
  size_t *flipped, n_flipped, cap_flipped;   /* particles that fell asleep or
                                                woke since the lists were made */
  unsigned char *flip_mark;    /* flip_mark[p]: p is in flipped (n of them) */
};

/* sleep.c: the thresholds for world w (at allocation). */
void world_sleep_init(adem_world *w);

/* sleep.c: makes the awake, boundary and active lists anew, from every
   particle and slot.  ADEM_ENOMEM if they cannot grow. */
adem_status world_sleep_lists(adem_world *w);

/* sleep.c: brings those lists up to date: anew if sleep_dirty, else by
   changing only the entries of the particles in flipped (and of their
   slots and partners).  ADEM_ENOMEM as above. */
adem_status world_sleep_refresh(adem_world *w);

/*
 * sleep.c, after a step's forces (the lists current): for each sleeping
 * particle on the boundary, whether an event of its contacts or the force
 * on it now wakes it; for each awake particle, whether it stays awake or
 * falls asleep.  Clears the particles' event flags.
 */
void world_sleep_update(adem_world *w);

/* sleep.c: wakes particle p (and its sleeping contacts). */
void world_sleep_wake(adem_world *w, size_t p);

/* adem_world_def_validate() without the time-step checks (which need it). */
adem_status world_def_check_fields(const adem_world_def *def, adem_error *err);

/* Folds a slot's dissipation into the world total (the slot leaves). */
void world_retire_slot(adem_world *w, const world_slot *s);

/* Stored (elastic) energy of a slot that is in contact, J. */
double world_slot_stored_energy(const world_slot *s);

/* Rebuilds the pair list, carrying histories over.  Serial. */
adem_status world_rebuild(adem_world *w, adem_error *err);

/* Event counts of one evaluation pass (integer: exact in any order). */
typedef struct world_events {
  size_t made, broken, slips;
} world_events;

/*
 * The contact loop's first look at pair slot s: d = x_j - x_i to the image
 * of j nearest to i, and *reach = r_i + r_j.  Returns |d|^2, or -1 after
 * the quick exit of the common case, a pair apart and not bonded (no
 * force; its gap recorded in delta), which then needs nothing more.
 */
static inline double world_slot_separation(const adem_world *w, world_slot *s,
                                           double d[3], double *reach)
{
  size_t i = s->i, j = s->j;
  double dist2;
  d[0] = periodic_min_image(w->x[0][j] - w->x[0][i], w->def.L_x);
  d[1] = periodic_min_image(w->x[1][j] - w->x[1][i], w->def.L_y);
  d[2] = w->x[2][j] - w->x[2][i];
  dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  *reach = w->r[i] + w->r[j];
  if (!s->h.in_contact && dist2 > *reach * *reach) {
    memset(s->F_i, 0, sizeof s->F_i);
    memset(s->T_i, 0, sizeof s->T_i);
    memset(s->T_j, 0, sizeof s->T_j);
    s->delta = *reach - sqrt(dist2);
    s->F_n = 0;
    return -1;
  }
  return dist2;
}

/*
 * Adds to F and T (zero on entry) the force and torque particle p's pair
 * slots exerted on it at their last evaluation, in slot order (csr_entry).  Shared by
 * the gather step (integrate.c) and the wake-up of a sleeping particle
 * (sleep.c), so that both add the same numbers in the same order.  It
 * takes the world's arrays, not the world, so that a loop over particles
 * reads the three pointers once.
 */
static inline void world_sum_slots(const world_slot *slots, const size_t *csr_start,
                                   const size_t *csr_entry, size_t p, double F[3],
                                   double T[3])
{
  size_t e;
  int c;
  /* [doc:gather-sum] */
  for (e = csr_start[p]; e < csr_start[p + 1]; e++) {
    const world_slot *s = &slots[csr_entry[e] >> 1];
    /* role 0: p is i; role 1: p is j, and Newton's third law gives it
       -F_i.  Written without a branch: which role comes next is as good
       as random, and a mispredicted branch costs more than the
       multiplication by +-1, which is exact. */
    size_t role = csr_entry[e] & 1;
    const double sign = role ? -1.0 : 1.0;
    const double *T_p = role ? s->T_j : s->T_i;
    for (c = 0; c < 3; c++) {
      F[c] += sign * s->F_i[c];
      T[c] += T_p[c];
    }
  }
  /* [/doc:gather-sum] */
}

/*
 * contact_slot.c: evaluates slot s (a pair of spheres at separation d =
 * x_j - x_i, nearest image, of length dist > 0) one contact at a time,
 * updating its history, forces and dissipation, and counts its events
 * into *ev.
 */
void world_eval_pair(const adem_world *w, world_slot *s, const double d[3],
                     double dist, double dt, world_events *ev);

/*
 * contact_slot.c: the same for particle p's wall slot, if it is in
 * contact or touches the wall (returns 1); otherwise records its gap in
 * delta and returns 0 (no force: its F_i and T_i are not to be read).
 */
int world_eval_wall(const adem_world *w, size_t p, double dt, world_events *ev);

/*
 * contact_block.c: evaluates slots [first, last) of the pair list, BLOCK
 * of them at a time, with the same results, bit for bit, as
 * world_eval_pair() on each that is in reach (and, on the others, the
 * contact loop's quick exit).  last - first <= BLOCK.
 */
#define BLOCK 32
void world_eval_block(adem_world *w, long first, long last, double dt,
                      world_events *ev);

/*
 * The same on the slots list[first .. last) (last - first <= BLOCK), and
 * a slot that made an event marks its particles' sleep records (the
 * sleeping step, integrate.c).
 */
void world_eval_block_list(adem_world *w, const size_t *list, long first,
                           long last, double dt, world_events *ev);

#endif /* ADEM_WORLD_IMPL_H */
