/*
 * timestep.c -- the time-step rule of doc/model.md §7 (adem/integrate.h):
 *
 *     T = min(T_osc, t_H) over the pairs of two r_min spheres and of one
 *         with the wall,   dt = T / ADEM_INTEGRATE_STEPS_PER_CONTACT,
 *
 * with T_osc = 2 pi (m* / k_N)^(1/2) at the zero-load neck (k_N = (4/3) E*
 * a0; infinite without adhesion) and t_H = 2.87 (m*^2 / (R E*^2 U0))^(1/5)
 * the Hertz contact time at the impact speed.  A step longer than T /
 * ADEM_INTEGRATE_MIN_STEPS_PER_CONTACT cannot resolve a contact and is
 * refused.  Below the world (timestep.h): it needs only the pair laws.
 */
#include <math.h>
#include <stdio.h>

#include "adem/integrate.h"
#include "adem/jkr.h"
#include "error_priv.h"
#include "timestep.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* [doc:dt-rule] */
/* T_osc and t_H of one pair (integrate.h); T_osc is infinite without adhesion. */
static double pair_contact_time(const adem_pair *p, double U0)
{
  double t_H = 2.87 * pow(p->m_eff * p->m_eff / (p->R * p->E_eff * p->E_eff * U0), 0.2);
  double T = t_H;
  if (p->w > 0) {
    double k_N = adem_jkr_stiffness(p, p->a0);
    T = fmin(T, 2.0 * M_PI * sqrt(p->m_eff / k_N));
  }
  return T;
}
/* [/doc:dt-rule] */

adem_status timestep_contact_time(const adem_world_def *def, double *T,
                                  double *dt_default, adem_error *err)
{
  const adem_world_def d = *def;
  adem_pair pp, pw;
  adem_status status;
  double t;
  if ((status = adem_jkr_pair(d.r_min, &d.material, d.r_min, &d.material,
                              d.model.w, &pp, err)))
    return status;
  t = pair_contact_time(&pp, d.U0);
  if (d.wall) {
    if ((status = adem_jkr_pair_wall(d.r_min, &d.material, &d.wall_material,
                                     world_def_wall_w(&d), &pw, err)))
      return status;
    t = fmin(t, pair_contact_time(&pw, d.U0));
  }
  if (!(t > 0 && t < INFINITY))
    return adem_error_set(err, ADEM_EINVAL, "the contact time T = %g s is not a "
                          "usable time scale: U0 = %g m/s, r_min = %g m, E = %g Pa, "
                          "rho = %g kg/m^3 are too extreme for double precision",
                          t, d.U0, d.r_min, d.material.E, d.material.rho);
  if (T != NULL)
    *T = t;
  if (dt_default != NULL)
    *dt_default = t / ADEM_INTEGRATE_STEPS_PER_CONTACT;
  return adem_error_clear(err);
}

adem_status timestep_check(const adem_world_def *def, double dt, adem_error *err)
{
  double T, limit;
  adem_status status = timestep_contact_time(def, &T, NULL, err);
  if (status)
    return status;
  limit = T / ADEM_INTEGRATE_MIN_STEPS_PER_CONTACT;
  if (!(dt > 0 && dt <= limit)) {
    char allowed[ADEM_ERROR_MESSAGE_SIZE];
    snprintf(allowed, sizeof allowed, "the contact time is T = %g s and dt "
             "must be in (0, T/%d] = (0, %g] s (default T/%d = %g s)", T,
             ADEM_INTEGRATE_MIN_STEPS_PER_CONTACT, limit,
             ADEM_INTEGRATE_STEPS_PER_CONTACT,
             T / ADEM_INTEGRATE_STEPS_PER_CONTACT);
    return adem_error_set_field(err, "dt", ADEM_RULE_RANGE, allowed,
                                "dt = %g s cannot resolve a contact", dt);
  }
  return adem_error_clear(err);
}
