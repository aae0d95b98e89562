/*
 * two_spheres.c -- two adhesive spheres collide head-on; chapter 1 of the
 * book (doc/01-two-spheres.md) walks through it.
 *
 * Two 1 um spheres of the default material meet at twice the sticking
 * speed v_c and at 0.9 v_c, with damping and friction switched off so that
 * the only loss is the JKR make-break cycle.  It prints whether they stuck
 * and the restitution coefficient beside e = (1 - v_c^2/v^2)^(1/2), and
 * exits with status 1 if the two disagree by more than 3 %.
 */
#include <math.h>
#include <stdio.h>

#include <adem/adem.h>

/* [doc:collide] */
/* Two spheres of radius r meet at relative speed v: the restitution
   coefficient, 0 if they stuck, -1 (and *err) if adem refused. */
static double collide(double v, adem_error *err)
{
  const double r = 1e-6, gap = 0.01 * r, mid = 10e-6;
  adem_world_def def = adem_world_def_default();
  def.wall = 0;                                  /* two spheres in space */
  def.gravity = 0;
  def.model.alpha_n = 0;                         /* no damping ...       */
  def.model.mu_f = 0;                            /* ... and no friction  */
  def.U0 = v;                                    /* dt resolves this impact */
  adem_world *w = adem_world_alloc(&def, err);
  if (w == NULL)
    return -1;
  double x1[3] = { mid - r - gap / 2, mid, mid }, v1[3] = { +v / 2, 0, 0 };
  double x2[3] = { mid + r + gap / 2, mid, mid }, v2[3] = { -v / 2, 0, 0 };
  if (adem_world_add(w, x1, v1, NULL, r, err) ||
      adem_world_add(w, x2, v2, NULL, r, err) ||
      adem_integrate_run(w, 2000, err)) {      /* 40 contact times */
    adem_world_free(w);
    return -1;
  }
  adem_world_view view = adem_world_get_view(w);
  double v_out = view.v[0][1] - view.v[0][0];  /* > 0: flying apart */
  int stuck = adem_world_get_contacts(w, NULL, 0) > 0;
  adem_world_free(w);
  return stuck ? 0 : v_out / v;
}
/* [/doc:collide] */

int main(void)
{
  /* [doc:theory] */
  adem_material mat = adem_material_default();
  adem_model model = adem_model_default();
  adem_pair pair;
  adem_error err;
  double U_break;
  if (adem_jkr_pair(1e-6, &mat, 1e-6, &mat, model.w, &pair, &err) ||
      adem_jkr_energy_hat(-1.0, &U_break)) {     /* U_break = 0.935503 */
    fprintf(stderr, "two_spheres: %s\n", err.message);
    return 1;
  }
  double v_c = sqrt(2 * U_break * pair.F_c * pair.delta_c / pair.m_eff);
  printf("sticking speed v_c = %.4f m/s\n", v_c);
  /* [/doc:theory] */

  /* [doc:compare] */
  const double speeds[2] = { 2.0, 0.9 };       /* in units of v_c */
  int failed = 0;
  for (int k = 0; k < 2; k++) {
    double v = speeds[k] * v_c, e = collide(v, &err);
    double e_jkr = v > v_c ? sqrt(1 - (v_c * v_c) / (v * v)) : 0;
    if (e < 0) {
      fprintf(stderr, "two_spheres: %s\n", err.message);
      return 1;
    }
    printf("v = %.1f v_c: %-7s  e = %.4f, theory %.4f\n", speeds[k],
           e > 0 ? "rebound" : "stuck", e, e_jkr);
    failed |= fabs(e - e_jkr) > 0.03 * fmax(e_jkr, 0.1);
  }
  return failed;
  /* [/doc:compare] */
}
