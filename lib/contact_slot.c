/*
 * contact_slot.c -- the world's contacts one at a time: a slot of the pair
 * list or a particle's wall slot evaluated through adem_contact_eval(),
 * with its bookkeeping (forces, history, dissipation, events).
 *
 * The contact loop (contact_block.c) sends here the pairs its lanes do
 * not take (Hertz pairs, deep overlaps); the gather step (integrate.c)
 * the wall contacts.  Both files call this one, and it calls neither.
 *
 * Dissipation bookkeeping (adem_world_energy): per slot, the dashpots'
 * power times dt, the slip losses of the springs (law_slip_loss()), and
 * the make-break loss: when a contact breaks, whatever it still stored,
 * and when it snaps in at delta > 0, the attraction over [0, delta] it
 * never exerted.
 */
#include <string.h>

#include "adem/contact.h"
#include "contact_priv.h"
#include "laws.h"
#include "world_impl.h"

/*
 * Evaluates slot s for geometry g, updating its history, forces and
 * dissipation.  Adds the events it produced to *ev.  The blocked loop
 * keeps the same books for a lane in lane_store() (contact_block.c),
 * written apart because a store shared by both paths costs the time step
 * 0.4 % more instructions (bench/instructions.sh); the test `blocked`
 * compares the two paths' energies and states bit for bit.
 */
static void eval_slot(const adem_world *w, world_slot *s,
                      const adem_contact_geom *g, double dt, world_events *ev)
{
  adem_contact_force out;
  int was = s->h.in_contact;
  double delta_before = s->delta, E_springs_before = s->E_springs;

  adem_contact_eval(w->table, &s->pair, &w->def.model, g, dt, &s->h, &out);
  s->delta = g->delta;
  s->F_n = out.normal.F_n;
  memcpy(s->F_i, out.F_i, sizeof s->F_i);
  memcpy(s->T_i, out.T_i, sizeof s->T_i);
  memcpy(s->T_j, out.T_j, sizeof s->T_j);

  if (s->h.in_contact) {
    const double v_n = vec3_dot(g->v_rel, g->n);
    const double omega_T = vec3_dot(g->omega_rel, g->n);
    s->diss[DISS_DAMPING] += law_dashpot_power(out.normal.F_nd, out.normal.eta_n,
                                               out.normal.a, v_n, g->v_rel,
                                               omega_T) * dt;
    s->diss[DISS_SLIDING] += out.slide.E_slip;
    s->diss[DISS_ROLLING] += out.roll.E_slip;
    s->diss[DISS_TWISTING] += out.twist.E_slip;
    s->E_springs = out.slide.E_spring + out.roll.E_spring + out.twist.E_spring;
    if (!was) {
      /* A discrete step snaps in at some delta >= 0, not at 0 exactly: the
         attraction over [0, delta] was never felt.  That shortfall is part
         of the make-break loss of the discrete model (U(delta) <= 0). */
      s->diss[DISS_MAKE_BREAK] -= adem_jkr_energy(&s->pair, g->delta, 1);
      ev->made++;
    }
    ev->slips += (size_t)(out.slide.slipped | out.roll.slipped | out.twist.slipped);
  } else {
    if (was) {
      /* What the neck held when it last existed is lost with it. */
      s->diss[DISS_MAKE_BREAK] += adem_jkr_energy(&s->pair, delta_before, 1) +
                                  E_springs_before;
      ev->broken++;
    }
    s->E_springs = 0;
  }
}

void world_eval_pair(const adem_world *w, world_slot *s, const double d[3],
                     double dist, double dt, world_events *ev)
{
  size_t i = s->i, j = s->j;
  double v_j[3], w_j[3], v_i[3], w_i[3];
  adem_contact_geom g;
  int c;
  for (c = 0; c < 3; c++) {
    v_i[c] = w->v[c][i];
    w_i[c] = w->omega[c][i];
    v_j[c] = w->v[c][j];
    w_j[c] = w->omega[c][j];
  }
  contact_geom_separation(d, dist, v_i, w_i, w->r[i], v_j, w_j, w->r[j], &g);
  eval_slot(w, s, &g, dt, ev);
}

int world_eval_wall(const adem_world *w, size_t p, double dt, world_events *ev)
{
  world_slot *s = &w->wall[p];
  const double gap = w->x[2][p] - w->r[p] - w->def.z_wall;
  adem_contact_geom g;
  double x[3], v[3], om[3];
  int c;
  if (!s->h.in_contact && gap > 0) {
    s->delta = -gap;   /* apart and not bonded: no force */
    return 0;
  }
  for (c = 0; c < 3; c++) {
    x[c] = w->x[c][p];
    v[c] = w->v[c][p];
    om[c] = w->omega[c][p];
  }
  adem_contact_geom_wall(x, v, om, w->r[p], w->def.z_wall, &g);
  eval_slot(w, s, &g, dt, ev);
  return 1;
}
