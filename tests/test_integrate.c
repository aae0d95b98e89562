/*
 * test_integrate.c -- the world and its time stepping (doc/model.md §6-7):
 * the time-step rule, collisions against the energy-balance theory of
 * doc/model.md §1, conservation laws, the wall, the periodic box, and
 * bitwise-identical results for 1 and 2 threads.
 */
#include <math.h>
#include <string.h>

#include <gsl/gsl_rng.h>

#include <adem/adem.h>

#include "testutil.h"

static const double r_p = 1e-6;

/* A world without wall or gravity, for free collisions. */
static adem_world_def free_def(double w, double alpha_n)
{
  adem_world_def d = adem_world_def_default();
  d.wall = 0;
  d.gravity = 0;
  d.model.w = w;
  d.model.alpha_n = alpha_n;
  d.L_x = d.L_y = 40e-6;
  return d;
}

static double contact_time(const adem_world_def *d)
{
  double T;
  ck_assert_int_eq(adem_integrate_contact_time(d, &T, NULL, NULL), ADEM_OK);
  return T;
}

/* ---------------------------------------------------------------- */
/* The time step                                                    */
/* ---------------------------------------------------------------- */

START_TEST(test_dt_rule)
{
  /* By hand for the defaults: min over the sphere-sphere and sphere-wall
     pairs of 2 pi (m* / k_N(a0))^(1/2) and 2.87 (m*^2/(R E*^2 U0))^(1/5). */
  adem_world_def d = adem_world_def_default();
  adem_material m = d.material;
  adem_pair pp, pw;
  double T, dt, want = INFINITY;
  const adem_pair *p[2];
  int k;
  adem_jkr_pair(r_p, &m, r_p, &m, d.model.w, &pp, NULL);
  adem_jkr_pair_wall(r_p, &m, &m, d.model.w, &pw, NULL);
  p[0] = &pp;
  p[1] = &pw;
  for (k = 0; k < 2; k++) {
    double T_osc = 2 * M_PI * sqrt(p[k]->m_eff / (4.0 / 3.0 * p[k]->E_eff * p[k]->a0));
    double t_H = 2.87 * pow(p[k]->m_eff * p[k]->m_eff /
                            (p[k]->R * p[k]->E_eff * p[k]->E_eff * d.U0), 0.2);
    want = fmin(want, fmin(T_osc, t_H));
  }
  ck_assert_int_eq(adem_integrate_contact_time(&d, &T, &dt, NULL), ADEM_OK);
  ck_assert_rel(T, want, 1e-14);
  ck_assert_rel(dt, want / 50, 1e-14);
}
END_TEST

START_TEST(test_dt_refused)
{
  adem_world_def d = adem_world_def_default();
  adem_error err;
  double T = contact_time(&d);
  ck_assert_int_eq(adem_integrate_dt_check(&d, T / 10, NULL), ADEM_OK);
  ck_assert_int_eq(adem_integrate_dt_check(&d, T / 9.9, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "cannot resolve a contact"));
  d.dt = T / 3;
  ck_assert_ptr_null(adem_world_alloc(&d, &err));
  ck_assert_ptr_nonnull(strstr(err.message, "dt = "));
  d.dt = -1e-9;
  ck_assert_int_eq(adem_world_def_validate(&d, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "dt = -1e-09"));
}
END_TEST

/* ---------------------------------------------------------------- */
/* Head-on collisions                                               */
/* ---------------------------------------------------------------- */

typedef struct {
  double e;          /* restitution: relative speed after / before */
  int in_contact;    /* still stuck at the end */
  double drift;      /* (E_end - E_start) / E_start */
} collision;

/* Two equal spheres meet head-on at relative speed v. */
static collision collide(adem_world_def d, double v, double dt_per_T)
{
  adem_world *w;
  adem_error err;
  double gap = 0.02 * r_p, T;
  double x1[3] = { 10e-6, 10e-6, 10e-6 }, x2[3] = { 10e-6 + 2 * r_p + gap, 10e-6, 10e-6 };
  double v1[3] = { v / 2, 0, 0 }, v2[3] = { -v / 2, 0, 0 };
  adem_world_energy e0, e1;
  adem_world_view view;
  collision out;
  d.U0 = v;
  T = contact_time(&d);
  d.dt = T * dt_per_T;
  w = adem_world_alloc(&d, &err);
  ck_assert_msg(w != NULL, "%s", err.message);
  ck_assert_int_eq(adem_world_add(w, x1, v1, NULL, r_p, &err), ADEM_OK);
  ck_assert_int_eq(adem_world_add(w, x2, v2, NULL, r_p, &err), ADEM_OK);
  ck_assert_int_eq(adem_integrate_run(w, 0, &err), ADEM_OK);
  e0 = adem_world_get_energy(w);
  ck_assert_int_eq(adem_integrate_run(w, (size_t)((gap / v + 40 * T) / d.dt), &err),
                   ADEM_OK);
  e1 = adem_world_get_energy(w);
  view = adem_world_get_view(w);
  out.e = (view.v[0][1] - view.v[0][0]) / v;
  out.in_contact = (int)adem_world_get_stats(w).contacts;
  out.drift = (e1.total - e0.total) / e0.total;
  adem_world_free(w);
  return out;
}

/* The sticking speed of doc/model.md §1: v_c = (2 dW / m*)^(1/2). */
static double sticking_speed(void)
{
  adem_material m = adem_material_default();
  adem_pair p;
  adem_jkr_pair(r_p, &m, r_p, &m, 0.030, &p, NULL);
  return sqrt(2 * 0.935503 * p.F_c * p.delta_c / p.m_eff);
}

START_TEST(test_sticking_and_restitution)
{
  /* No damping, friction or rolling: the JKR loop is the only loss, so
     e(v) = (1 - v_c^2/v^2)^(1/2).  At the default time step. */
  static const double multiple[] = { 2.0, 5.0 };
  adem_world_def d = free_def(0.030, 0.0);
  double v_c = sticking_speed();
  collision c;
  size_t k;
  d.model.mu_f = 0;
  c = collide(d, 0.9 * v_c, 1.0 / 50);
  ck_assert_msg(c.in_contact == 1, "0.9 v_c did not stick (e = %g)", c.e);
  for (k = 0; k < 2; k++) {
    double want = sqrt(1 - 1 / (multiple[k] * multiple[k]));
    c = collide(d, multiple[k] * v_c, 1.0 / 50);
    ck_assert_int_eq(c.in_contact, 0);
    ck_assert_rel(c.e, want, 0.01);
  }
}
END_TEST

START_TEST(test_energy_hertz)
{
  /* Undamped, frictionless Hertz collision: the force is smooth enough
     (C^1 at first touch) that velocity Verlet returns the energy to
     1e-6 at dt = T/1000. */
  adem_world_def d = free_def(0.0, 0.0);
  collision c = collide(d, 0.73, 1.0 / 1000);
  ck_assert_rel(c.e, 1.0, 1e-6);
  ck_assert_msg(fabs(c.drift) <= 1e-6, "energy drift %.3g", c.drift);
}
END_TEST

START_TEST(test_energy_jkr_balance)
{
  /*
   * Undamped JKR collision: kinetic + elastic + make-break loss is the
   * conserved total.  Snap-in and break are discontinuities of the force,
   * which a fixed-step integrator places to within one step, so the
   * balance closes to O(dt), not to round-off: at the default dt the
   * measured drift is 3e-3 of the total, and it must shrink with dt.
   */
  adem_world_def d = free_def(0.030, 0.0);
  double v = 2 * sticking_speed();
  collision coarse = collide(d, v, 1.0 / 50), fine = collide(d, v, 1.0 / 500);
  ck_assert_msg(fabs(coarse.drift) < 1e-2, "drift %.3g at T/50", coarse.drift);
  ck_assert_msg(fabs(fine.drift) < 0.5 * fabs(coarse.drift),
                "drift %.3g at T/500 vs %.3g at T/50", fine.drift, coarse.drift);
}
END_TEST

/* ---------------------------------------------------------------- */
/* A periodic gas: momentum                                         */
/* ---------------------------------------------------------------- */

/* n particles on a jittered lattice, random velocities of size v. */
static void add_gas(adem_world *w, gsl_rng *rng, int nx, int nz, double spacing,
                    double z0, double v)
{
  int a, b, c, k;
  for (a = 0; a < nx; a++)
    for (b = 0; b < nx; b++)
      for (c = 0; c < nz; c++) {
        double x[3], u[3];
        x[0] = (a + 0.5) * spacing + 0.05 * r_p * gsl_rng_uniform(rng);
        x[1] = (b + 0.5) * spacing + 0.05 * r_p * gsl_rng_uniform(rng);
        x[2] = z0 + c * spacing + 0.05 * r_p * gsl_rng_uniform(rng);
        for (k = 0; k < 3; k++)
          u[k] = v * (2 * gsl_rng_uniform(rng) - 1);
        ck_assert_int_eq(adem_world_add(w, x, u, NULL, r_p, NULL), ADEM_OK);
      }
}

START_TEST(test_momentum_gas)
{
  adem_world_def d = free_def(0.030, 0.4);
  adem_world *w;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double p0[3], p1[3], scale = 0;
  adem_world_view view;
  size_t i;
  int c;
  d.L_x = d.L_y = 5 * 2.3 * r_p;
  d.U0 = 2.0;
  gsl_rng_set(rng, 2385);
  w = adem_world_alloc(&d, NULL);
  add_gas(w, rng, 5, 4, 2.3 * r_p, 2 * r_p, 2.0);
  adem_world_momentum(w, p0);
  ck_assert(adem_world_particle_steps(w) == 0);
  ck_assert_int_eq(adem_integrate_run(w, 3000, NULL), ADEM_OK);
  /* exact stepping moves every particle in every step */
  ck_assert(adem_world_particle_steps(w) == 3000.0 * (double)adem_world_get_view(w).n);
  adem_world_momentum(w, p1);
  view = adem_world_get_view(w);
  for (i = 0; i < view.n; i++)
    scale += view.m[i] * sqrt(view.v[0][i] * view.v[0][i] + view.v[1][i] * view.v[1][i] +
                              view.v[2][i] * view.v[2][i]);
  ck_assert_msg(adem_world_get_stats(w).made > 20, "too few collisions: %zu",
                adem_world_get_stats(w).made);
  for (c = 0; c < 3; c++)
    ck_assert_rel_to(p1[c], p0[c], 1e-13, scale);
  adem_world_free(w);
  gsl_rng_free(rng);
}
END_TEST

/* ---------------------------------------------------------------- */
/* The wall                                                         */
/* ---------------------------------------------------------------- */

START_TEST(test_rest_on_wall)
{
  /* A sphere released just above the wall settles at F_ne = m g. */
  adem_world_def d = adem_world_def_default();
  adem_world *w;
  adem_pair pw;
  adem_world_view view;
  double x[3] = { 5e-6, 5e-6, r_p + 1e-9 }, v[3] = { 0, 0, -0.01 }, m, d_eq, x_eq, F_hat;
  adem_world_contact contact;
  int iter;
  w = adem_world_alloc(&d, NULL);
  ck_assert_int_eq(adem_world_add(w, x, v, NULL, r_p, NULL), ADEM_OK);
  ck_assert_int_eq(adem_integrate_run(w, 20000, NULL), ADEM_OK);
  view = adem_world_get_view(w);
  m = view.m[0];
  adem_jkr_pair_wall(r_p, &d.material, &d.wall_material, d.model.w, &pw, NULL);
  /* Solve F_C F_hat(d) = m g by bisection on the exact curve. */
  {
    double lo = ADEM_JKR_D_MAX_TENSION, hi = 3.0;
    for (iter = 0; iter < 200; iter++) {
      d_eq = 0.5 * (lo + hi);
      adem_jkr_invert(d_eq, &F_hat, &x_eq);
      if (pw.F_c * F_hat > m * d.gravity) hi = d_eq; else lo = d_eq;
    }
  }
  ck_assert_uint_eq(adem_world_get_contacts(w, &contact, 1), 1);
  ck_assert(contact.j == ADEM_WORLD_WALL);
  ck_assert_rel_to(contact.delta, d_eq * pw.delta_c, 1e-6, pw.delta_c);
  ck_assert_rel_to(contact.F_n, m * d.gravity, 1e-3, m * d.gravity);
  ck_assert_rel_to(view.v[2][0], 0.0, 1e-9, 1.0);
  adem_world_free(w);
}
END_TEST

START_TEST(test_rest_on_hertz_wall)
{
  /* wall_w = 0: the substrate is a Hertz wall (no adhesion, the spheres
     still adhere to each other).  A sphere set down on it settles where
     (4/3) E* R^(1/2) delta^(3/2) = m g, an overlap far below the adhesive
     wall's of test_rest_on_wall. */
  adem_world_def d = adem_world_def_default();
  adem_world *w;
  adem_pair pw;
  adem_world_view view;
  double x[3] = { 5e-6, 5e-6, r_p }, v[3] = { 0, 0, 0 }, m, delta_eq;
  adem_world_contact contact;
  d.wall_w = 0;
  w = adem_world_alloc(&d, NULL);
  ck_assert_ptr_nonnull(w);
  ck_assert_int_eq(adem_world_add(w, x, v, NULL, r_p, NULL), ADEM_OK);
  ck_assert_int_eq(adem_integrate_run(w, 20000, NULL), ADEM_OK);
  view = adem_world_get_view(w);
  m = view.m[0];
  adem_jkr_pair_wall(r_p, &d.material, &d.wall_material, 0.0, &pw, NULL);
  delta_eq = pow(3.0 * m * d.gravity / (4.0 * pw.E_eff * sqrt(pw.R)), 2.0 / 3.0);
  ck_assert_uint_eq(adem_world_get_contacts(w, &contact, 1), 1);
  ck_assert(contact.j == ADEM_WORLD_WALL);
  ck_assert_rel_to(contact.delta, delta_eq, 1e-6, delta_eq);
  ck_assert_rel_to(contact.F_n, m * d.gravity, 1e-3, m * d.gravity);
  adem_world_free(w);

  /* and the value is checked */
  d.wall_w = NAN;
  {
    adem_error err;
    ck_assert_ptr_null(adem_world_alloc(&d, &err));
    ck_assert_ptr_nonnull(strstr(err.message, "wall_w = nan"));
  }
}
END_TEST

START_TEST(test_spin_stops_by_rolling_resistance)
{
  /*
   * A sphere resting on the wall, set spinning about a horizontal axis,
   * with friction and damping off so that rolling resistance alone acts:
   * once xi reaches xi_crit the torque is the constant k_r xi_crit, so the
   * spin falls linearly, omega(t) = omega0 - (k_r xi_crit / I) t, and stops
   * at t_stop = I omega0 / (k_r xi_crit); after that it only rocks
   * elastically in place, and the spin energy went into rolling loss.
   */
  adem_world_def d = adem_world_def_default();
  adem_world *w;
  double x[3] = { 5e-6, 5e-6, r_p }, v0[3] = { 0, 0, 0 }, omega[3] = { 2.385e6, 0, 0 };
  adem_world_energy e0, e1;
  adem_world_view view;
  adem_world_contact contact;
  adem_pair pw;
  double I, k_r, torque, t_stop, x_eq, F_hat;
  size_t half;
  d.model.mu_f = 0;
  d.model.alpha_n = 0.4;
  w = adem_world_alloc(&d, NULL);
  ck_assert_int_eq(adem_world_add(w, x, v0, NULL, r_p, NULL), ADEM_OK);
  ck_assert_int_eq(adem_integrate_run(w, 20000, NULL), ADEM_OK);   /* settle (damped) */
  view = adem_world_get_view(w);
  I = 0.4 * view.m[0] * r_p * r_p;
  ck_assert_uint_eq(adem_world_get_contacts(w, &contact, 1), 1);
  adem_jkr_pair_wall(r_p, &d.material, &d.wall_material, d.model.w, &pw, NULL);
  adem_jkr_invert(contact.delta / pw.delta_c, &F_hat, &x_eq);
  k_r = 4 * pw.F_c * pow(x_eq, 1.5);
  torque = k_r * d.model.theta_crit * pw.R;
  t_stop = I * omega[0] / torque;

  /* spin it up in place; from now on nothing damps but rolling */
  x[2] = view.x[2][0];
  ck_assert_int_eq(adem_world_set_particle(w, 0, x, v0, omega, NULL), ADEM_OK);
  ck_assert_int_eq(adem_integrate_run(w, 1, NULL), ADEM_OK);
  e0 = adem_world_get_energy(w);
  half = (size_t)(0.5 * t_stop / adem_world_dt(w));
  ck_assert_int_eq(adem_integrate_run(w, half, NULL), ADEM_OK);
  view = adem_world_get_view(w);
  ck_assert_rel(view.omega[0][0], 0.5 * omega[0], 0.02);
  ck_assert_int_eq(adem_integrate_run(w, 3 * half, NULL), ADEM_OK);
  view = adem_world_get_view(w);
  e1 = adem_world_get_energy(w);
  ck_assert_msg(fabs(view.omega[0][0]) < 0.05 * omega[0], "still spinning: %g rad/s",
                view.omega[0][0]);
  ck_assert_rel(e1.dissipated_rolling - e0.dissipated_rolling, e0.kinetic_rot, 0.02);
  ck_assert_rel_to(view.x[1][0], 5e-6, 1e-9, 5e-6);   /* no friction: no travel */
  adem_world_free(w);
}
END_TEST

START_TEST(test_oblique_impact_slides_then_sticks)
{
  /* Slow, steep impact with a large tangential speed: the contact slips
     while the tangential speed is large, then sticks and stays. */
  adem_world_def d = adem_world_def_default();
  adem_world *w;
  double x[3] = { 5e-6, 5e-6, r_p + 0.01e-6 }, v[3] = { 0.3, 0, -0.1 };
  adem_world_stats s_early, s_late;
  d.U0 = 0.3;
  w = adem_world_alloc(&d, NULL);
  ck_assert_int_eq(adem_world_add(w, x, v, NULL, r_p, NULL), ADEM_OK);
  ck_assert_int_eq(adem_integrate_run(w, 3000, NULL), ADEM_OK);
  s_early = adem_world_get_stats(w);
  ck_assert_msg(s_early.slips > 0, "never slipped");
  ck_assert_int_eq(s_early.wall_contacts, 1);
  ck_assert_int_eq(adem_integrate_run(w, 30000, NULL), ADEM_OK);
  s_late = adem_world_get_stats(w);
  ck_assert_int_eq(s_late.wall_contacts, 1);   /* stuck to the wall */
  ck_assert_int_eq(s_late.broken, 0);
  {
    /* and no longer sliding: the last 10000 steps add no sliding loss */
    adem_world_energy a = adem_world_get_energy(w), b;
    ck_assert_int_eq(adem_integrate_run(w, 10000, NULL), ADEM_OK);
    b = adem_world_get_energy(w);
    ck_assert_rel_to(b.dissipated_sliding, a.dissipated_sliding, 1e-9,
                     a.dissipated_sliding);
  }
  adem_world_free(w);
}
END_TEST

/* ---------------------------------------------------------------- */
/* The periodic box                                                 */
/* ---------------------------------------------------------------- */

START_TEST(test_periodic_wrap_keeps_contact)
{
  /* A bonded pair drifts across x = L: positions re-enter at 0, the
     contact is the same contact throughout. */
  adem_world_def d = free_def(0.030, 0.4);
  adem_world *w;
  double L = d.L_x, gap = 2 * r_p - 1e-9;   /* pressed by 1 nm */
  double x1[3] = { L - 2.1e-6, 7e-6, 9e-6 }, x2[3] = { L - 2.1e-6 + gap, 7e-6, 9e-6 };
  double v[3] = { 0.4, 0.0, 0.0 };
  adem_world_view view;
  size_t k, steps;
  w = adem_world_alloc(&d, NULL);
  ck_assert_int_eq(adem_world_add(w, x1, v, NULL, r_p, NULL), ADEM_OK);
  ck_assert_int_eq(adem_world_add(w, x2, v, NULL, r_p, NULL), ADEM_OK);
  ck_assert_int_eq(adem_integrate_run(w, 1, NULL), ADEM_OK);
  ck_assert_int_eq(adem_world_get_stats(w).contacts, 1);
  steps = (size_t)(6e-6 / 0.4 / adem_world_dt(w));   /* travel 6 um */
  for (k = 0; k < 10; k++) {
    ck_assert_int_eq(adem_integrate_run(w, steps / 10, NULL), ADEM_OK);
    ck_assert_int_eq(adem_world_get_stats(w).contacts, 1);
  }
  view = adem_world_get_view(w);
  ck_assert(view.x[0][0] >= 0 && view.x[0][0] < L && view.x[0][1] < L);
  ck_assert(view.x[0][0] < L / 2);   /* both crossed the face */
  ck_assert(view.x[0][1] < L / 2);
  ck_assert_int_eq(adem_world_get_stats(w).broken, 0);
  ck_assert_int_eq(adem_world_get_stats(w).made, 1);
  adem_world_free(w);
}
END_TEST

/* ---------------------------------------------------------------- */
/* Threads                                                          */
/* ---------------------------------------------------------------- */

static adem_world *dense_run(int threads)
{
  adem_world_def d = adem_world_def_default();
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  adem_world *w;
  d.L_x = d.L_y = 8 * 2.2 * r_p;
  d.U0 = 1.0;
  d.threads = threads;
  gsl_rng_set(rng, 917);
  w = adem_world_alloc(&d, NULL);
  add_gas(w, rng, 8, 5, 2.2 * r_p, 1.2 * r_p, 1.0);
  ck_assert_int_eq(adem_integrate_run(w, 4000, NULL), ADEM_OK);
  gsl_rng_free(rng);
  return w;
}

START_TEST(test_threads_bitwise)
{
  adem_world *one = dense_run(1), *two = dense_run(2);
  adem_world_view a = adem_world_get_view(one), b = adem_world_get_view(two);
  adem_world_energy ea = adem_world_get_energy(one), eb = adem_world_get_energy(two);
  int c;
  ck_assert_uint_eq(a.n, b.n);
  ck_assert_msg(adem_world_get_stats(one).contacts > 50, "not dense: %zu contacts",
                adem_world_get_stats(one).contacts);
  for (c = 0; c < 3; c++) {
    ck_assert(memcmp(a.x[c], b.x[c], a.n * sizeof(double)) == 0);
    ck_assert(memcmp(a.v[c], b.v[c], a.n * sizeof(double)) == 0);
    ck_assert(memcmp(a.omega[c], b.omega[c], a.n * sizeof(double)) == 0);
  }
  ck_assert(memcmp(&ea, &eb, sizeof ea) == 0);
  adem_world_free(one);
  adem_world_free(two);
}
END_TEST

/* ---------------------------------------------------------------- */
/* Validation                                                       */
/* ---------------------------------------------------------------- */

START_TEST(test_world_errors)
{
  adem_world_def d = adem_world_def_default();
  adem_world *w;
  adem_error err;
  double x[3] = { 1e-6, 1e-6, 2e-6 }, v[3] = { 0, 0, 0 };
  d.L_x = 0;
  ck_assert_ptr_null(adem_world_alloc(&d, &err));
  ck_assert_ptr_nonnull(strstr(err.message, "L_x = 0"));
  d = adem_world_def_default();
  d.r_max = 0.5e-6;
  ck_assert_ptr_null(adem_world_alloc(&d, &err));
  ck_assert_ptr_nonnull(strstr(err.message, "r_max = 5e-07"));
  d = adem_world_def_default();
  d.model.theta_crit = 0;
  ck_assert_ptr_null(adem_world_alloc(&d, &err));
  ck_assert_ptr_nonnull(strstr(err.message, "model.theta_crit = 0"));
  d = adem_world_def_default();
  d.gravity = NAN;
  ck_assert_ptr_null(adem_world_alloc(&d, &err));
  ck_assert_ptr_nonnull(strstr(err.message, "gravity = nan"));
  d = adem_world_def_default();
  d.material.E = 1.0e4;   /* a neck reaching 3.9 r: far outside JKR theory */
  ck_assert_ptr_null(adem_world_alloc(&d, &err));
  ck_assert_ptr_nonnull(strstr(err.message, "neck reach delta_C"));
  ck_assert_ptr_nonnull(strstr(err.message, "E = 10000"));

  d = adem_world_def_default();
  w = adem_world_alloc(&d, &err);
  ck_assert_int_eq(adem_world_add(w, x, v, NULL, 2e-6, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "r = 2e-06"));
  x[2] = -1e-7;
  ck_assert_int_eq(adem_world_add(w, x, v, NULL, 1e-6, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "below the wall"));
  x[2] = 2e-6;
  v[1] = NAN;
  ck_assert_int_eq(adem_world_add(w, x, v, NULL, 1e-6, &err), ADEM_EINVAL);
  ck_assert_str_eq(err.message, "v[1] = nan is not finite: a particle's position, "
                   "velocity and spin must be finite");
  v[1] = 0;
  ck_assert_int_eq(adem_world_set_particle(w, 0, x, v, NULL, &err), ADEM_EINVAL);
  ck_assert_str_eq(err.message, "i = 0 is out of range: it must be a particle index < n = 0");
  adem_world_free(w);
  adem_world_free(NULL);
}
END_TEST

static Suite *integrate_suite(void)
{
  Suite *s = suite_create("integrate");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_dt_rule);
  tcase_add_test(tc, test_dt_refused);
  tcase_add_test(tc, test_sticking_and_restitution);
  tcase_add_test(tc, test_energy_hertz);
  tcase_add_test(tc, test_energy_jkr_balance);
  tcase_add_test(tc, test_momentum_gas);
  tcase_add_test(tc, test_rest_on_wall);
  tcase_add_test(tc, test_rest_on_hertz_wall);
  tcase_add_test(tc, test_spin_stops_by_rolling_resistance);
  tcase_add_test(tc, test_oblique_impact_slides_then_sticks);
  tcase_add_test(tc, test_periodic_wrap_keeps_contact);
  tcase_add_test(tc, test_threads_bitwise);
  tcase_add_test(tc, test_world_errors);
  suite_add_tcase(s, tc);
  return s;
}

ADEM_TEST_MAIN(integrate_suite)
