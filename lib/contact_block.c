/*
 * contact_block.c -- the contact loop, a block of contacts at a time.
 *
 * The laws of jkr.c, friction.c and rolling.c take one contact at a time,
 * which is how they read best and how a scientist calls them from another
 * code.  Run that way on every contact of a packing, though, one contact
 * is a chain of some 500 instructions in which almost every step waits for
 * the one before (a square root, then a division, then the table, then
 * another square root ...), and the processor, which could work on the
 * next contact meanwhile, cannot see that far ahead.
 *
 * This file evaluates the same laws on BLOCK contacts at once, as
 * short loops over structure-of-arrays lanes ("stages"): geometry, normal
 * force, sliding, rolling, twisting, sums.  Each stage calls on lane b the
 * kernel of its law in laws.h -- the code adem_contact_eval() runs on one
 * contact -- and is a loop the compiler vectorises (four contacts per
 * instruction with AVX2) and whose iterations are independent, so the long
 * chains of one contact overlap with those of the others.  Where a law
 * branches (is the contact made, does the spring slip), the kernels
 * compute both sides and keep one.
 *
 * With no fused multiply-adds (the library is built with
 * -ffp-contract=off) a vector operation rounds exactly as its scalar one,
 * so every result is the same, bit for bit, as one adem_contact_eval() per
 * contact: tests/test_lanes.c checks that on random contacts, and the test
 * "blocked" on whole depositions against a build of the library without
 * this file's loop (-DADEM_NO_BLOCKS).
 *
 * Lanes are only the common case: a JKR pair (w > 0) within the table's
 * range.  A Hertz pair (w = 0) or one pressed beyond half the table's range
 * goes one at a time (contact_slot.c); the rare events that need an
 * energy integral (a contact made or broken: adem_jkr_energy()) are done
 * lane by lane when the results are stored (lane_store()).
 */
#include <math.h>
#include <string.h>

#include "adem/contact.h"
#include "laws.h"
#include "world_impl.h"

/* The state of BLOCK contacts, one lane each (structure of arrays). */
typedef struct block {
  world_slot *slot[BLOCK];
  /* geometry in: separation d = x_j - x_i, its length, the overlap */
  double d[3][BLOCK], dist2[BLOCK], reach[BLOCK], r_i[BLOCK], r_j[BLOCK];
  double delta[BLOCK];          /* r_i + r_j - |d| */
  /* v_i - v_j, r_i Omega_i + r_j Omega_j, Omega_i - Omega_j */
  double dv[3][BLOCK], spin[3][BLOCK], omega_rel[3][BLOCK];
  /* the pair */
  double R[BLOCK], m_eff[BLOCK], E_eff[BLOCK], G_eff[BLOCK], F_c[BLOCK],
         a0[BLOCK], delta_c[BLOCK];
  /* history in and out */
  int was[BLOCK], in[BLOCK];
  int idx[BLOCK];               /* table interval, and where in it */
  double s[BLOCK], F_hat[BLOCK], x[BLOCK];
  double delta_t[3][BLOCK], xi[3][BLOCK], phi_t[BLOCK];
  /* geometry out */
  double n[3][BLOCK], v_rel[3][BLOCK], v_n[BLOCK];
  /* normal force */
  double a[BLOCK], F_ne[BLOCK], eta_n[BLOCK], F_nd[BLOCK], F_n[BLOCK];
  /* sliding, rolling, twisting */
  double F_s[3][BLOCK], T_s_i[3][BLOCK], T_s_j[3][BLOCK];
  double T_r[3][BLOCK], M_t[BLOCK], omega_T[BLOCK];
  double E_slip_s[BLOCK], E_slip_r[BLOCK], E_slip_t[BLOCK];
  double E_spring_s[BLOCK], E_spring_r[BLOCK], E_spring_t[BLOCK];
  int slipped[BLOCK];
  /* out */
  double F_i[3][BLOCK], T_i[3][BLOCK], T_j[3][BLOCK], power[BLOCK];
} block;

/* Lane b of a 3-vector of lanes, into and out of a plain 3-vector. */
static inline void lane_get(double v[3], double lanes[3][BLOCK], int b)
{
  v[0] = lanes[0][b];
  v[1] = lanes[1][b];
  v[2] = lanes[2][b];
}

static inline void lane_put(double lanes[3][BLOCK], int b, const double v[3])
{
  lanes[0][b] = v[0];
  lanes[1][b] = v[1];
  lanes[2][b] = v[2];
}

static inline void block_set_pair(block *k, int b, const adem_pair *pair)
{
  k->R[b] = pair->R;
  k->m_eff[b] = pair->m_eff;
  k->E_eff[b] = pair->E_eff;
  k->G_eff[b] = pair->G_eff;
  k->F_c[b] = pair->F_c;
  k->a0[b] = pair->a0;
  k->delta_c[b] = pair->delta_c;
}

/* The geometry (law_geom_pair()) and the normal law with a table
   (adem_jkr_normal()), in four loops. */
static void stage_normal(block *k, int nb, const adem_model *model,
                         const jkr_table_layout *table)
{
  const double d_break = law_jkr_d_break(model->break_rule);
  const double alpha_n = model->alpha_n;
  int b;
  for (b = 0; b < nb; b++) {
    double d[3], dv[3], spin[3], omega_rel[3];
    adem_contact_geom g;
    lane_get(d, k->d, b);
    lane_get(dv, k->dv, b);
    lane_get(spin, k->spin, b);
    lane_get(omega_rel, k->omega_rel, b);
    law_geom_pair(d, sqrt(k->dist2[b]), k->reach[b], dv, spin, omega_rel,
                  k->r_i[b], k->r_j[b], &g);
    k->delta[b] = g.delta;
    lane_put(k->n, b, g.n);
    lane_put(k->v_rel, b, g.v_rel);
    k->v_n[b] = vec3_dot(g.v_rel, g.n);
  }
  for (b = 0; b < nb; b++) {
    const double d = k->delta[b] / k->delta_c[b];
    const int in = law_jkr_in_contact(d, k->was[b], d_break);
    /* A lane out of contact looks up d = 0 instead: any index is then
       inside the table, and the result is not used. */
    law_table_interval(table, sqrt(1.0 + (in ? d : 0.0)), &k->idx[b], &k->s[b]);
    k->in[b] = in;
  }
  /* The table's polynomials, in a loop of their own: its loads from
     scattered addresses do not vectorise (as gathers they are slower). */
  for (b = 0; b < nb; b++)
    law_table_spline(table, k->idx[b], k->s[b], &k->F_hat[b], &k->x[b]);
  for (b = 0; b < nb; b++) {
    adem_normal normal;
    double F_ne, a;
    law_jkr_scale(k->F_c[b], k->a0[b], k->F_hat[b], k->x[b], &F_ne, &a);
    law_normal(k->in[b], F_ne, a, alpha_n, k->m_eff[b], k->E_eff[b], k->v_n[b],
               &normal);
    k->F_ne[b] = normal.F_ne;
    k->a[b] = normal.a;
    k->eta_n[b] = normal.eta_n;
    k->F_nd[b] = normal.F_nd;
    k->F_n[b] = normal.F_n;
  }
}

/* adem_friction_slide() */
static void stage_slide(block *k, int nb, double mu_f, double dt)
{
  int b;
  for (b = 0; b < nb; b++) {
    const double k_t = law_tangential_stiffness(k->G_eff[b], k->a[b]);
    const double F_crit = law_friction_limit(mu_f, k->F_ne[b], k->F_c[b]);
    double n[3], v_rel[3], delta_t[3], F[3], T_i[3], T_j[3];
    lane_get(n, k->n, b);
    lane_get(v_rel, k->v_rel, b);
    lane_get(delta_t, k->delta_t, b);
    k->slipped[b] = law_slide(k_t, k->eta_n[b], F_crit, dt, n, v_rel, k->v_n[b],
                              delta_t, F, &k->E_slip_s[b], &k->E_spring_s[b]);
    law_slide_torque(n, F, k->r_i[b], k->r_j[b], T_i, T_j);
    lane_put(k->delta_t, b, delta_t);
    lane_put(k->F_s, b, F);
    lane_put(k->T_s_i, b, T_i);
    lane_put(k->T_s_j, b, T_j);
  }
}

/* adem_rolling_resist_radius() with adem_rolling_radius_of() (w > 0 in
   every lane, so k_r needs no test for w = 0) */
static void stage_roll(block *k, int nb, double theta_crit,
                       adem_rolling_radius rule, double dt)
{
  int b;
  for (b = 0; b < nb; b++) {
    const double R = law_rolling_radius(k->R[b], rule, k->r_j[b]);
    const double k_r = law_rolling_stiffness(k->F_c[b], k->a0[b], k->a[b]);
    double n[3], omega_rel[3], xi[3], T[3];
    lane_get(n, k->n, b);
    lane_get(omega_rel, k->omega_rel, b);
    lane_get(xi, k->xi, b);
    k->slipped[b] |= law_roll(R, theta_crit, k_r, dt, n, omega_rel, xi, T,
                              &k->E_slip_r[b], &k->E_spring_r[b]);
    lane_put(k->xi, b, xi);
    lane_put(k->T_r, b, T);
  }
}

/* adem_friction_twist() */
static void stage_twist(block *k, int nb, double mu_f, double dt)
{
  int b;
  for (b = 0; b < nb; b++) {
    const double a = k->a[b];
    const double k_Q = law_twist_coefficient(law_tangential_stiffness(k->G_eff[b], a), a);
    const double eta_Q = law_twist_coefficient(k->eta_n[b], a);
    const double M_crit = law_twist_limit(a, law_friction_limit(mu_f, k->F_ne[b],
                                                                k->F_c[b]));
    double n[3], omega_rel[3];
    lane_get(n, k->n, b);
    lane_get(omega_rel, k->omega_rel, b);
    k->omega_T[b] = vec3_dot(omega_rel, n);
    k->slipped[b] |= law_twist(k_Q, eta_Q, M_crit, k->omega_T[b], dt, &k->phi_t[b],
                               &k->M_t[b], &k->E_slip_t[b], &k->E_spring_t[b]);
  }
}

/* adem_contact_eval()'s sums, and the dashpots' power. */
static void stage_sum(block *k, int nb)
{
  int b;
  for (b = 0; b < nb; b++) {
    double n[3], v_rel[3], F_s[3], T_s_i[3], T_s_j[3], T_r[3], F_i[3], T_i[3], T_j[3];
    lane_get(n, k->n, b);
    lane_get(v_rel, k->v_rel, b);
    lane_get(F_s, k->F_s, b);
    lane_get(T_s_i, k->T_s_i, b);
    lane_get(T_s_j, k->T_s_j, b);
    lane_get(T_r, k->T_r, b);
    law_contact_sum(k->F_n[b], n, F_s, T_s_i, T_s_j, T_r, k->M_t[b], F_i, T_i, T_j);
    lane_put(k->F_i, b, F_i);
    lane_put(k->T_i, b, T_i);
    lane_put(k->T_j, b, T_j);
    k->power[b] = law_dashpot_power(k->F_nd[b], k->eta_n[b], k->a[b], k->v_n[b],
                                    v_rel, k->omega_T[b]);
  }
}

/* Lane b's results into its slot: the bookkeeping of contact_slot.c's
   eval_slot(). */
static void lane_store(const block *k, int b, double dt, world_events *ev)
{
  world_slot *s = k->slot[b];
  int c;
  if (k->in[b]) {
    if (!s->h.in_contact) {
      s->diss[DISS_MAKE_BREAK] -= adem_jkr_energy(&s->pair, k->delta[b], 1);
      ev->made++;
    }
    s->diss[DISS_DAMPING] += k->power[b] * dt;
    /* Without a slip the losses are +0, and adding +0 to a sum that
       started at +0 never changes it: skipped (2 % of lanes slip). */
    if (k->slipped[b]) {
      s->diss[DISS_SLIDING] += k->E_slip_s[b];
      s->diss[DISS_ROLLING] += k->E_slip_r[b];
      s->diss[DISS_TWISTING] += k->E_slip_t[b];
    }
    s->E_springs = k->E_spring_s[b] + k->E_spring_r[b] + k->E_spring_t[b];
    ev->slips += (size_t)k->slipped[b];
    for (c = 0; c < 3; c++) {
      s->F_i[c] = k->F_i[c][b];
      s->T_i[c] = k->T_i[c][b];
      s->T_j[c] = k->T_j[c][b];
      s->h.delta_t[c] = k->delta_t[c][b];
      s->h.xi[c] = k->xi[c][b];
    }
    s->h.phi_t = k->phi_t[b];
  } else {
    if (s->h.in_contact) {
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
  s->h.in_contact = k->in[b];
  s->delta = k->delta[b];
  s->F_n = k->F_n[b];
}

/*
 * The slots list[first .. last) of the pair list (list NULL: the slots
 * first .. last themselves).  With mark set, a slot that made an event
 * marks both its particles' sleep records (sleep.c).  Inlined into its two
 * callers, so that the plain pass keeps neither the indirection nor the
 * marking.
 */
static inline void eval_block_of(adem_world *w, const size_t *list, long first,
                                 long last, double dt, int mark, world_events *ev)
{
  const jkr_table_layout table = jkr_table_get_layout(w->table);
  /* A lane needs a JKR pair (w > 0) pressed less than half the table's
     range; when every pair is alike, one limit serves all. */
  const adem_pair *all = w->pair_all;
  const double half_range = 0.5 * table.d_max;
  const double limit_all = all == NULL || all->w == 0 ? -INFINITY
                                                      : half_range * all->delta_c;
  block k;
  long q;
  int nb = 0, b, c;

  /* Gather: the slots to evaluate become lanes; the rest is done here. */
  for (q = first; q < last; q++) {
    world_slot *s = &w->slots[list != NULL ? (long)list[q] : q];
    size_t i = s->i, j = s->j;
    double d[3], reach, limit, dist2 = world_slot_separation(w, s, d, &reach);
    if (dist2 < 0)
      continue;   /* apart and not bonded */
    if (!(dist2 > 0))
      continue;   /* coincident centres: no normal; the instability check reports it */
    /* Deeper than the limit (overlap reach - dist > limit) goes one at a
       time.  Decided on dist^2, so that the square root is taken in
       stage_normal(), four lanes at a time; near the limit either path
       gives the same result. */
    limit = all != NULL ? limit_all
                        : s->pair.w == 0 ? -INFINITY : half_range * s->pair.delta_c;
    if (limit < reach && dist2 < (reach - limit) * (reach - limit)) {
      size_t events = ev->made + ev->broken + ev->slips;
      world_eval_pair(w, s, d, sqrt(dist2), dt, ev);   /* one at a time */
      if (mark && ev->made + ev->broken + ev->slips != events)
        w->sleep[i].event = w->sleep[j].event = 1;
      continue;
    }
    k.slot[nb] = s;
    for (c = 0; c < 3; c++) {
      k.d[c][nb] = d[c];
      k.dv[c][nb] = w->v[c][i] - w->v[c][j];
      k.spin[c][nb] = w->r[i] * w->omega[c][i] + w->r[j] * w->omega[c][j];
      k.omega_rel[c][nb] = w->omega[c][i] - w->omega[c][j];
      k.delta_t[c][nb] = s->h.delta_t[c];
      k.xi[c][nb] = s->h.xi[c];
    }
    k.dist2[nb] = dist2;
    k.reach[nb] = reach;
    k.r_i[nb] = w->r[i];
    k.r_j[nb] = w->r[j];
    if (all == NULL)
      block_set_pair(&k, nb, &s->pair);
    k.was[nb] = s->h.in_contact;
    k.phi_t[nb] = s->h.phi_t;
    nb++;
  }
  if (nb == 0)
    return;
  if (all != NULL)
    for (b = 0; b < nb; b++)
      block_set_pair(&k, b, all);
  stage_normal(&k, nb, &w->def.model, &table);
  stage_slide(&k, nb, w->def.model.mu_f, dt);
  stage_roll(&k, nb, w->def.model.theta_crit, w->def.model.rolling_radius, dt);
  stage_twist(&k, nb, w->def.model.mu_f, dt);
  stage_sum(&k, nb);
  for (b = 0; b < nb; b++) {
    size_t events = ev->made + ev->broken + ev->slips;
    lane_store(&k, b, dt, ev);
    if (mark && ev->made + ev->broken + ev->slips != events)
      w->sleep[k.slot[b]->i].event = w->sleep[k.slot[b]->j].event = 1;
  }
}

void world_eval_block(adem_world *w, long first, long last, double dt,
                      world_events *ev)
{
  eval_block_of(w, NULL, first, last, dt, 0, ev);
}

void world_eval_block_list(adem_world *w, const size_t *list, long first,
                           long last, double dt, world_events *ev)
{
  eval_block_of(w, list, first, last, dt, 1, ev);
}
