/*
 * slot_store.h -- what a contact slot keeps of a step, written once for
 * both paths of the contact loop: one contact at a time (contact_slot.c)
 * and lane b of a block (contact_block.c); not installed.
 *
 * The laws (laws.h) give a step's forces and new history; the slot keeps
 * its forces and torques (read by the gather step), its history, overlap
 * and normal force, counts the contact events, and adds up the
 * dissipation of adem_world_energy:
 *
 *   - damping: the dashpots' power (law_dashpot_power()) times dt;
 *   - sliding, rolling, twisting: the slip losses of the springs
 *     (law_slip_loss());
 *   - make-break: when a contact breaks, whatever it still stored (the
 *     JKR energy at its last overlap and its springs), and when it snaps
 *     in at delta >= 0 rather than at 0 exactly, the attraction over
 *     [0, delta] that the discrete step never exerted (U(delta) <= 0).
 *
 * Out of contact a slot exerts nothing and remembers nothing but its
 * overlap and normal force: forces, torques and history become +0,
 * whatever a lane computed on that side of its kernels' branches.
 *
 * The results are handed over by address.  The blocked loop points into
 * lane b of its structure of arrays (one row per vector component), and
 * the store loads each value where it uses it: the slip losses only after
 * a slip, nothing but the overlap and the normal force out of contact, and
 * no value is held in a register across the rare make-break energy.
 * Handing over the values instead loads every lane's results first: 2.5 %
 * more instructions in the pair loop (callgrind on bench_steps, over the
 * bed of adem-deposit N=300, GCC 12).
 */
#ifndef ADEM_SLOT_STORE_H
#define ADEM_SLOT_STORE_H

#include <stddef.h>
#include <string.h>

#include "adem/jkr.h"
#include "world_impl.h"

/*
 * world_slot_store() is always inlined: otherwise GCC 12 (-O3, LTO) keeps
 * its two adem_jkr_energy() calls out of line in the pair loop that
 * ADEM_FLATTEN (hot.h) flattens, 1 % more instructions there.
 */
#if defined(__GNUC__)
#define SLOT_STORE_INLINE inline __attribute__((always_inline))
#else
#define SLOT_STORE_INLINE inline
#endif

/* Where one step's results for one contact are. */
typedef struct slot_result {
  int in_contact;             /* 1: made or held in this step */
  const double *delta;        /* the overlap evaluated, m */
  const double *F_n;          /* normal force, N (> 0 repulsive) */
  const double *power;        /* the dashpots' power, W */
  const int *slipped;         /* 1 if any of the three springs slipped */
  const double *E_slip[3];    /* slip losses of sliding, rolling, twisting, J */
  const double *E_spring[3];  /* their springs' energies after the step, J */
  /* Component c of the force on i and the torques on i and j, NULL if
     the caller has put them in the slot itself ... */
  const double *F_i[3], *T_i[3], *T_j[3];
  /* ... and of the new history, NULL likewise (contact_slot.c, whose law
     updates the history in place). */
  const double *delta_t[3], *xi[3], *phi_t;
} slot_result;

/*
 * Stores result r of slot s's step of length dt and counts the contact
 * made or broken and the slip into *ev.  was is whether the contact
 * existed before the step; s->delta and s->E_springs are still the
 * previous step's on entry.
 */
static SLOT_STORE_INLINE void world_slot_store(world_slot *s, int was,
                                                const slot_result *r,
                                                double dt, world_events *ev)
{
  int c;
  if (r->in_contact) {
    if (!was) {
      s->diss[DISS_MAKE_BREAK] -= adem_jkr_energy(&s->pair, *r->delta, 1);
      ev->made++;
    }
    s->diss[DISS_DAMPING] += *r->power * dt;
    /* Without a slip the losses are +0, and adding +0 to a sum that
       started at +0 never changes it: skipped (2 % of lanes slip). */
    if (*r->slipped) {
      s->diss[DISS_SLIDING] += *r->E_slip[0];
      s->diss[DISS_ROLLING] += *r->E_slip[1];
      s->diss[DISS_TWISTING] += *r->E_slip[2];
    }
    s->E_springs = *r->E_spring[0] + *r->E_spring[1] + *r->E_spring[2];
    ev->slips += (size_t)*r->slipped;
    if (r->F_i[0] != NULL)
      for (c = 0; c < 3; c++) {
        s->F_i[c] = *r->F_i[c];
        s->T_i[c] = *r->T_i[c];
        s->T_j[c] = *r->T_j[c];
      }
    if (r->delta_t[0] != NULL) {
      for (c = 0; c < 3; c++) {
        s->h.delta_t[c] = *r->delta_t[c];
        s->h.xi[c] = *r->xi[c];
      }
      s->h.phi_t = *r->phi_t;
    }
  } else {
    if (was) {
      /* s->delta is still the last overlap at which the neck existed. */
      s->diss[DISS_MAKE_BREAK] += adem_jkr_energy(&s->pair, s->delta, 1) +
                                  s->E_springs;
      ev->broken++;
    }
    s->E_springs = 0;
    memset(s->F_i, 0, sizeof s->F_i);
    memset(s->T_i, 0, sizeof s->T_i);
    memset(s->T_j, 0, sizeof s->T_j);
    memset(s->h.delta_t, 0, sizeof s->h.delta_t);
    memset(s->h.xi, 0, sizeof s->h.xi);
    s->h.phi_t = 0;
  }
  s->h.in_contact = r->in_contact;
  s->delta = *r->delta;
  s->F_n = *r->F_n;
}

#endif /* ADEM_SLOT_STORE_H */
