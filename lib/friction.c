/*
 * friction.c -- sliding (S9) and twisting (S10) resistance with adhesion.
 *
 * physics.md sections 3 and 5.  Symbols:
 *
 *   symbol     code      unit     meaning
 *   delta_t    delta_t   m        sliding spring displacement (history)
 *   v_s        v_s       m/s      sliding velocity, tangential part of v_rel
 *   k_t        k_t       N/m      tangential stiffness 8 G* a
 *   eta_t      eta       kg/s     tangential damping = eta_N (Marshall)
 *   F_crit     F_crit    N        mu_f |F_ne + 2 F_C|                 (S9)
 *   phi_t      phi_t     rad      twist angle (history)
 *   Omega_T    omega_T   rad/s    (Omega_i - Omega_j) . n
 *   k_Q        k_Q       N m/rad  k_t a^2 / 2
 *   eta_Q      eta_Q     N m s    eta_t a^2 / 2
 *   M_t,crit   M_crit    N m      (3 pi / 16) a F_crit              (S10)
 *
 * Both laws are "trial force, then cap": the spring is advanced as if the
 * contact stuck, and if the resulting force exceeds the Coulomb-like
 * limit the force is cut to the limit and the spring is reset to the
 * length that produces exactly the capped force.  Resetting the spring
 * (rather than only capping the force) is what makes a contact that slips
 * and then reverses start sticking again at once, without first unwinding
 * an over-stretched spring.
 *
 * Validity: Thornton's model assumes the only effect of adhesion on
 * friction is the raised limit; micro-slip inside the contact area is
 * ignored.
 */
#include <math.h>

#include "adem/contact.h"
#include "adem/friction.h"
#include "vec3.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* [doc:slip-loss] */
/*
 * Energy lost in one slipping step of a spring of stiffness k whose
 * history went old -> trial (stretched as if sticking) -> reset (cut back
 * to the limit), each a vector of length dim.
 *
 * Velocity Verlet applies a force for half a step at its old and half at
 * its new value, so the spring's work over the displacement trial - old is
 * -k (old + reset)/2 . (trial - old).  What that work does not store as
 * the spring's energy change k (|reset|^2 - |old|^2)/2 is dissipated:
 *
 *     E_slip = (k/2) (old + reset) . (trial - reset)  >= 0,
 *
 * which is F_crit times the slip distance in steady sliding, and 0 when
 * nothing slips (reset = trial).  rolling.c uses the same expression.
 */
double adem_friction_slip_loss(double k, const double *old,
                               const double *reset, const double *trial,
                               int dim)
{
  double sum = 0;
  int c;
  for (c = 0; c < dim; c++)
    sum += (old[c] + reset[c]) * (trial[c] - reset[c]);
  return 0.5 * k * sum;
}
/* [/doc:slip-loss] */

/* [doc:friction-limit] */
double adem_friction_limit(const adem_pair *pair, double mu_f, double F_ne)
{
  return mu_f * fabs(F_ne + 2.0 * pair->F_c);   /* S9 */
}
/* [/doc:friction-limit] */

void adem_friction_slide(const adem_pair *pair, double mu_f,
                         const adem_normal *normal,
                         const adem_contact_geom *geom, double dt,
                         double delta_t[3], adem_slide *out)
{
  const double *n = geom->n;
  const double eta = normal->eta_n;            /* eta_t = eta_N */
  const double k_t = 8.0 * pair->G_eff * normal->a;
  double v_s[3], F[3], F_len2, old[3];
  int c;

  /* [doc:slide-trial] */
  /* v_s = v_rel - (v_rel . n) n */
  for (c = 0; c < 3; c++)
    v_s[c] = geom->v_rel[c];
  vec3_axpy(-vec3_dot(v_s, n), n, v_s);

  /* Rotate the spring into today's tangent plane, then stretch it. */
  vec3_to_tangent_plane(delta_t, n);
  for (c = 0; c < 3; c++)
    old[c] = delta_t[c];
  vec3_axpy(dt, v_s, delta_t);

  /* Trial force, as if the contact sticks. */
  for (c = 0; c < 3; c++)
    F[c] = -k_t * delta_t[c] - eta * v_s[c];
  F_len2 = vec3_dot(F, F);
  /* [/doc:slide-trial] */

  /* [doc:slide-cap] */
  out->F_crit = adem_friction_limit(pair, mu_f, normal->F_ne);
  out->k_t = k_t;
  out->slipped = 0;
  out->E_slip = 0;
  /* |F| > F_crit, compared squared: the square root is needed only to cap */
  if (F_len2 > out->F_crit * out->F_crit) {
    double trial[3];
    for (c = 0; c < 3; c++)
      trial[c] = delta_t[c];
    vec3_scale(F, out->F_crit / sqrt(F_len2));
    /* The spring that gives exactly the capped force: F = -k_t delta_t - eta v_s.
       The dashpot part of the force is therefore -eta v_s whether or not
       the contact slips; only the spring is cut. */
    for (c = 0; c < 3; c++)
      delta_t[c] = k_t > 0 ? -(F[c] + eta * v_s[c]) / k_t : 0;
    out->slipped = 1;
    out->E_slip = adem_friction_slip_loss(k_t, old, delta_t, trial, 3);
  }
  /* [/doc:slide-cap] */
  out->E_spring = 0.5 * k_t * vec3_dot(delta_t, delta_t);

  for (c = 0; c < 3; c++)
    out->F[c] = F[c];
  /* [doc:slide-torque] */
  /* Torque on i about its centre: the force acts at r_i n from it;
     on j the force -F acts at -r_j n, giving the same sign. */
  vec3_cross(n, F, out->T_i);
  out->T_j[0] = out->T_i[0] * geom->r_j;
  out->T_j[1] = out->T_i[1] * geom->r_j;
  out->T_j[2] = out->T_i[2] * geom->r_j;
  vec3_scale(out->T_i, geom->r_i);
  /* [/doc:slide-torque] */
}

/* [doc:twist] */
void adem_friction_twist(const adem_pair *pair, double mu_f,
                         const adem_normal *normal,
                         const adem_contact_geom *geom, double dt,
                         double *phi_t, adem_twist *out)
{
  const double a = normal->a;
  const double k_t = 8.0 * pair->G_eff * a;
  const double k_Q = 0.5 * k_t * a * a;
  const double eta_Q = 0.5 * normal->eta_n * a * a;
  const double omega_T = vec3_dot(geom->omega_rel, geom->n);
  double M, phi_old;
  int c;

  phi_old = *phi_t;
  *phi_t += omega_T * dt;
  M = -k_Q * *phi_t - eta_Q * omega_T;

  out->M_crit = (3.0 * M_PI / 16.0) * a *
                adem_friction_limit(pair, mu_f, normal->F_ne);   /* S10 */
  out->k_Q = k_Q;
  out->slipped = 0;
  out->E_slip = 0;
  if (fabs(M) > out->M_crit) {
    double phi_trial = *phi_t;
    M = M > 0 ? out->M_crit : -out->M_crit;
    *phi_t = k_Q > 0 ? -(M + eta_Q * omega_T) / k_Q : 0;
    out->slipped = 1;
    out->E_slip = adem_friction_slip_loss(k_Q, &phi_old, phi_t, &phi_trial, 1);
  }
  out->E_spring = 0.5 * k_Q * *phi_t * *phi_t;
  out->M = M;
  for (c = 0; c < 3; c++) {
    out->T_i[c] = M * geom->n[c];
    out->T_j[c] = -out->T_i[c];
  }
}
/* [/doc:twist] */
