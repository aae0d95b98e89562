/*
 * contact_slot.c -- the world's contacts one at a time: a slot of the pair
 * list or a particle's wall slot evaluated through adem_contact_eval(),
 * with its bookkeeping (forces, history, dissipation, events).
 *
 * The contact loop (contact_block.c) sends here the pairs its lanes do
 * not take (Hertz pairs, deep overlaps); the gather step (integrate.c)
 * the wall contacts.  Both files call this one, and it calls neither.
 *
 * What a slot keeps of a step (forces, history, events, dissipation) is
 * world_slot_store() (slot_store.h), shared with the lanes of the blocked
 * loop.
 */
#include <string.h>

#include "adem/contact.h"
#include "contact_priv.h"
#include "laws.h"
#include "slot_store.h"
#include "world_impl.h"

/*
 * Evaluates slot s for geometry g, updating its history, forces and
 * dissipation.  Adds the events it produced to *ev.
 */
static void eval_slot(const adem_world *w, world_slot *s,
                      const adem_contact_geom *g, double dt, world_events *ev)
{
  const int was = s->h.in_contact;
  adem_contact_force out;
  slot_result r;
  double power, F_n, E_slip[3], E_spring[3];
  int slipped, c;

  /* The law updates the history in place, and the forces go straight into
     the slot (zero out of contact): the store has only the scalars to
     read. */
  adem_contact_eval(w->table, &s->pair, &w->def.model, g, dt, &s->h, &out);
  memcpy(s->F_i, out.F_i, sizeof s->F_i);
  memcpy(s->T_i, out.T_i, sizeof s->T_i);
  memcpy(s->T_j, out.T_j, sizeof s->T_j);
  power = s->h.in_contact
              ? law_dashpot_power(out.normal.F_nd, out.normal.eta_n,
                                  out.normal.a, vec3_dot(g->v_rel, g->n),
                                  g->v_rel, vec3_dot(g->omega_rel, g->n))
              : 0;
  slipped = out.slide.slipped | out.roll.slipped | out.twist.slipped;
  F_n = out.normal.F_n;
  E_slip[0] = out.slide.E_slip;
  E_slip[1] = out.roll.E_slip;
  E_slip[2] = out.twist.E_slip;
  E_spring[0] = out.slide.E_spring;
  E_spring[1] = out.roll.E_spring;
  E_spring[2] = out.twist.E_spring;

  r.in_contact = s->h.in_contact;
  r.delta = &g->delta;
  r.F_n = &F_n;
  r.power = &power;
  r.slipped = &slipped;
  for (c = 0; c < 3; c++) {
    r.E_slip[c] = &E_slip[c];
    r.E_spring[c] = &E_spring[c];
    r.F_i[c] = r.T_i[c] = r.T_j[c] = r.delta_t[c] = r.xi[c] = NULL;
  }
  r.phi_t = NULL;
  world_slot_store(s, was, &r, dt, ev);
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
