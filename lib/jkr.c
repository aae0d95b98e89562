/*
 * jkr.c -- JKR normal force: pair scales, the S4 curve, its exact
 * inversion, the S5 look-up table, hysteresis and Marshall damping.
 *
 * doc/model.md §1-2; SI eqs. S3-S5.  Symbols:
 *
 *   symbol    code       unit   meaning
 *   R         R          m      effective radius
 *   E*        E_eff      Pa     effective modulus
 *   w         w          J/m^2  work of adhesion
 *   F_C       F_c        N      pull-off force (3/2) pi w R
 *   a0        a0         m      contact radius at zero load
 *   delta_C   delta_c    m      critical overlap a0^2 / (2 6^(1/3) R)
 *   d         d          -      delta / delta_C
 *   x         x          -      a / a0
 *   F_hat     F_hat      -      F_ne / F_C
 *
 * The curve (S4):  F_hat = 4 x^3 - 4 x^(3/2),
 *                  d     = 6^(1/3) (2 x^2 - (4/3) x^(1/2)).
 *
 * A well-conditioned variable.  Everything below is written in
 *
 *     s = x^(1/2),   t = s - s_sep,   s_sep = 6^(-1/3),
 *
 * t = 0 being separation (x = 6^(-2/3), d = -1).  Substituting into S4 and
 * expanding about s_sep, the constant and linear terms vanish exactly
 * (dd/dx = 0 at separation), leaving
 *
 *     (d + 1) / 6^(1/3) = h(t) = t^2 (12 s_sep^2 + 8 s_sep t + 2 t^2).   (J1)
 *
 * The quadratic in brackets has negative discriminant, so h > 0 for t != 0
 * and h is increasing and convex for t >= 0: Newton's method started to
 * the right of the root converges monotonically (J1 is how
 * adem_jkr_invert() works).  Near separation J1 is solved for t ~ (d+1)^(1/2)
 * without the cancellation that d + 1 -> 0 causes in S4 itself.
 *
 * The table abscissa.  F(d) has a square-root singularity at d = -1, so it
 * is interpolated in
 *
 *     u = sign(t) (1 + d)^(1/2) = 6^(1/6) t (12 s_sep^2 + 8 s_sep t + 2 t^2)^(1/2),  (J2)
 *
 * which is a smooth, strictly increasing function of t (its derivative is
 * proportional to 24 s^2 + 24 s t + 8 t^2 > 0) and continues through u = 0
 * onto the unstable branch.  F_hat and x are then smooth functions of u,
 * and a cubic spline in u has its full fourth-order accuracy right down to
 * separation.
 *
 * Limits of validity: JKR assumes a Tabor parameter > 1 (compliant, strongly
 * adhesive spheres) and small strains (a << R); neither is checked here.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_spline.h>

#include "adem/jkr.h"
#include "error_priv.h"
#include "rules.h"
#include "laws.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define CBRT6      1.8171205928321397   /* 6^(1/3) */
#define SIXTH6     1.3480061545972777   /* 6^(1/6) */
#define S_SEP      0.55032120814910445  /* 6^(-1/3) = sqrt(x_sep) */
#define S_SEP_M1  (-0.44967879185089555) /* s_sep - 1, for F near zero load */

/* Knots past each end of the physical range; see adem_jkr_table_alloc(). */
#define TABLE_MARGIN 16

/* ------------------------------------------------------------------ */
/* Pair properties                                                     */
/* ------------------------------------------------------------------ */

adem_status adem_jkr_pair_effective(double R, double m_eff, double E_eff,
                                    double G_eff, double w, adem_pair *pair,
                                    adem_error *err)
{
  adem_pair p;
  if (!rule_holds(R, ADEM_RULE_POSITIVE))
    return adem_error_range(err, "pair", "R", R, ADEM_RULE_POSITIVE,
                            "the effective radius (m) must be > 0 and finite");
  if (!rule_holds(m_eff, ADEM_RULE_POSITIVE))
    return adem_error_range(err, "pair", "m_eff", m_eff, ADEM_RULE_POSITIVE,
                            "the effective mass (kg) must be > 0 and finite");
  if (!rule_holds(E_eff, ADEM_RULE_POSITIVE))
    return adem_error_range(err, "pair", "E_eff", E_eff, ADEM_RULE_POSITIVE,
                            "the effective modulus (Pa) must be > 0 and finite");
  if (!rule_holds(G_eff, ADEM_RULE_POSITIVE))
    return adem_error_range(err, "pair", "G_eff", G_eff, ADEM_RULE_POSITIVE,
                            "the effective shear modulus (Pa) must be > 0 and "
                            "finite");
  if (!(w >= 0 && w < INFINITY))
    return adem_error_range(err, "pair", "w", w, ADEM_RULE_NONNEGATIVE,
                            "the work of adhesion (J/m^2) must be >= 0 and "
                            "finite");
  p.R = R;
  p.m_eff = m_eff;
  p.E_eff = E_eff;
  p.G_eff = G_eff;
  p.w = w;
  /* [doc:pair-scales] */
  if (w > 0) {
    /* S5 */
    p.F_c = 1.5 * M_PI * w * R;
    p.a0 = cbrt(9.0 * M_PI * w * R * R / (2.0 * E_eff));
    p.delta_c = p.a0 * p.a0 / (2.0 * CBRT6 * R);
  } else {
    p.F_c = p.a0 = p.delta_c = 0;
  }
  /* [/doc:pair-scales] */
  *pair = p;
  return adem_error_clear(err);
}

static adem_status check_radius(double r, const char *name, adem_error *err)
{
  if (!rule_holds(r, ADEM_RULE_POSITIVE))
    return adem_error_range(err, NULL, name, r, ADEM_RULE_POSITIVE,
                            "the radius (m) must be > 0 and finite");
  return ADEM_OK;
}

static double sphere_mass(double r, const adem_material *m)
{
  return m->rho * (4.0 / 3.0) * M_PI * r * r * r;
}

/* 1/E* contribution (1 - nu^2)/E and 1/G* contribution (2 - nu)/G of one body. */
static double compliance_normal(const adem_material *m)
{
  return (1.0 - m->nu * m->nu) / m->E;
}

static double compliance_shear(const adem_material *m)
{
  double G = m->E / (2.0 * (1.0 + m->nu));
  return (2.0 - m->nu) / G;
}

adem_status adem_jkr_pair(double r_i, const adem_material *mat_i,
                          double r_j, const adem_material *mat_j, double w,
                          adem_pair *pair, adem_error *err)
{
  adem_status status;
  double m_i, m_j;
  if ((status = check_radius(r_i, "r_i", err)) ||
      (status = check_radius(r_j, "r_j", err)) ||
      (status = adem_material_validate(mat_i, "material_i", err)) ||
      (status = adem_material_validate(mat_j, "material_j", err)))
    return status;
  m_i = sphere_mass(r_i, mat_i);
  m_j = sphere_mass(r_j, mat_j);
  /* S3 */
  return adem_jkr_pair_effective(
      r_i * r_j / (r_i + r_j), m_i * m_j / (m_i + m_j),
      1.0 / (compliance_normal(mat_i) + compliance_normal(mat_j)),
      1.0 / (compliance_shear(mat_i) + compliance_shear(mat_j)), w, pair, err);
}

adem_status adem_jkr_pair_wall(double r_i, const adem_material *mat_i,
                               const adem_material *wall, double w,
                               adem_pair *pair, adem_error *err)
{
  adem_status status;
  if ((status = check_radius(r_i, "r_i", err)) ||
      (status = adem_material_validate(mat_i, "material_i", err)) ||
      (status = adem_material_validate(wall, "wall", err)))
    return status;
  /* doc/model.md §6: the wall is a sphere of infinite radius and mass. */
  return adem_jkr_pair_effective(
      r_i, sphere_mass(r_i, mat_i),
      1.0 / (compliance_normal(mat_i) + compliance_normal(wall)),
      1.0 / (compliance_shear(mat_i) + compliance_shear(wall)), w, pair, err);
}

/* ------------------------------------------------------------------ */
/* The dimensionless curve                                             */
/* ------------------------------------------------------------------ */

/* [doc:parametric] */
void adem_jkr_parametric(double x, double *d, double *F_hat)
{
  double s = sqrt(x);             /* x^(1/2) */
  double x32 = x * s;             /* x^(3/2) */
  if (d != NULL)
    *d = CBRT6 * (2.0 * x * x - (4.0 / 3.0) * s);
  if (F_hat != NULL)
    *F_hat = 4.0 * x * x * x - 4.0 * x32;
}
/* [/doc:parametric] */

/* [doc:solve-t] */
/* J1's right-hand side h(t) and its derivative. */
static double h_of_t(double t)
{
  return t * t * (12.0 * S_SEP * S_SEP + 8.0 * S_SEP * t + 2.0 * t * t);
}

static double dh_dt(double t)
{
  return t * (24.0 * S_SEP * S_SEP + 24.0 * S_SEP * t + 8.0 * t * t);
}

/*
 * Solves h(t) = c for t >= 0 (c >= 0).  Both t0 = (c / (12 s_sep^2))^(1/2)
 * and t0 = (c/2)^(1/4) satisfy h(t0) >= c (each drops positive terms of
 * h), so the smaller is a start to the right of the root; from there the
 * Newton iterates of an increasing convex function decrease monotonically
 * to the root, and the loop stops when round-off ends the decrease.
 */
static double solve_t(double c)
{
  double t, t_next;
  int i;
  if (c <= 0)
    return 0;
  t = fmin(sqrt(c / (12.0 * S_SEP * S_SEP)), sqrt(sqrt(0.5 * c)));
  for (i = 0; i < 200; i++) {
    t_next = t - (h_of_t(t) - c) / dh_dt(t);
    if (!(t_next < t))
      break;
    t = t_next;
  }
  return t;
}
/* [/doc:solve-t] */

/* [doc:invert] */
/* F_hat and x at a point t of the curve.  F_hat = 4 s^3 (s^3 - 1) with
   s^3 - 1 = (s - 1)(s^2 + s + 1) keeps accuracy near zero load (s = 1). */
static void curve_at_t(double t, double *F_hat, double *x)
{
  double s = S_SEP + t;
  double s3 = s * s * s;
  double s3_m1 = (S_SEP_M1 + t) * (s * s + s + 1.0);
  if (F_hat != NULL)
    *F_hat = 4.0 * s3 * s3_m1;
  if (x != NULL)
    *x = s * s;
}

/* The table abscissa u of J2 at t. */
static double u_of_t(double t)
{
  return SIXTH6 * t * sqrt(12.0 * S_SEP * S_SEP + 8.0 * S_SEP * t + 2.0 * t * t);
}

adem_status adem_jkr_invert(double d, double *F_hat, double *x)
{
  if (!(d >= -1.0))
    return ADEM_EDOM;
  curve_at_t(solve_t((d + 1.0) / CBRT6), F_hat, x);
  return ADEM_OK;
}
/* [/doc:invert] */

adem_status adem_jkr_x_of_force(double F_hat, int branch, double *x)
{
  /*
   * The SI's a^3 = (3R/4E*) [F + 3 pi w R +/- (6 pi w R F + (3 pi w R)^2)^(1/2)]
   * becomes, in units of a0 and F_C, x^3 = (1/4)[F_hat + 2 +/- 2 (F_hat+1)^(1/2)]
   * = ((1 +/- (1 + F_hat)^(1/2)) / 2)^2.  That is the quadratic
   * 4 y^2 - 4 y - F_hat = 0 for y = x^(3/2), i.e. S4 itself solved for y:
   * y = (1 +/- (1 + F_hat)^(1/2)) / 2, computed in that form to avoid the
   * cancellation of the "-" root.
   */
  double y;
  if (branch == 1) {
    if (!(F_hat >= -1.0))
      return ADEM_EDOM;
    y = 0.5 * (1.0 + sqrt(1.0 + F_hat));
  } else if (branch == -1) {
    if (!(F_hat >= -1.0 && F_hat <= -5.0 / 9.0))
      return ADEM_EDOM;
    y = 0.5 * (1.0 - sqrt(1.0 + F_hat));
  } else {
    return ADEM_EDOM;
  }
  *x = cbrt(y * y);
  return ADEM_OK;
}

/* [doc:energy] */
/* P(x) of adem_jkr_energy_hat(): the antiderivative of F_hat dd/dx. */
static double energy_antiderivative(double x)
{
  double s = sqrt(x);
  return CBRT6 * ((16.0 / 5.0) * x * x * x * x * x
                  - (16.0 / 3.0) * x * x * x * s
                  + (4.0 / 3.0) * x * x);
}

adem_status adem_jkr_energy_hat(double d, double *U_hat)
{
  double x;
  adem_status status = adem_jkr_invert(d, NULL, &x);
  if (status)
    return status;
  *U_hat = energy_antiderivative(x)
           - energy_antiderivative(ADEM_JKR_X_FIRST_TOUCH);
  return ADEM_OK;
}
/* [/doc:energy] */

/* ------------------------------------------------------------------ */
/* The look-up table                                                   */
/* ------------------------------------------------------------------ */

/* [doc:table-layout] */
/*
 * Layout.  Knots are uniform in u (spacing h), so the interval holding a
 * given u is found by one multiplication, with no search: in a time step
 * every contact looks the table up once, and a binary search (GSL's
 * gsl_spline_eval() without an accelerator) costs more than the exact
 * inversion itself.  GSL builds the natural cubic spline through the
 * knots (it solves for the spline's derivatives); on each interval that
 * spline is the cubic with the knots' values y0, y1 and derivatives m0, m1,
 * which is stored in Horner form in s = (u - u_k)/h in [0, 1):
 *
 *     y(s) = a + s (b + s (c + s e)),   a = y0,  b = h m0,
 *            c = 3 (y1 - y0) - 2 h m0 - h m1,  e = 2 (y0 - y1) + h m0 + h m1.
 *
 * One interval's coefficients for F_hat and x fill one 64-byte cache line.
 * Because the knots are uniform in u rather than in t, placing them needs
 * t(u): for u >= 0 that is the exact inversion at d = u^2 - 1 (J1), for the
 * margin u < 0 a bisection of the monotonic J2.
 */
#define COEFS 8   /* a, b, c, e for F_hat, then for x */
/* [/doc:table-layout] */

struct adem_jkr_table {
  size_t n;           /* knots on the physical range */
  size_t n_all;       /* n + 2 TABLE_MARGIN */
  double h, inv_h;    /* knot spacing in u, and its inverse */
  double u_first;     /* u of knot 0 (= -TABLE_MARGIN h) */
  double u_max;       /* u at d_max: the last physical knot */
  double *d;          /* n_all overlaps d = u^2 - 1 (for the knots view) */
  double *F_hat;      /* n_all knot values */
  double *x;          /* n_all knot values */
  double *coef;       /* (n_all - 1) COEFS interval coefficients */
  jkr_table_layout layout;   /* coef, u_first, inv_h, as laws.h reads them */
  adem_jkr_table_info info;
};

void adem_jkr_table_free(adem_jkr_table *table)
{
  if (table == NULL)
    return;
  free(table->d);
  free(table->F_hat);
  free(table->x);
  free(table->coef);
  free(table);
}

/* t at a given table abscissa u (J2 inverted). */
static double t_of_u(double u)
{
  double lo = -S_SEP, hi = 0;
  int i;
  if (u >= 0)
    return solve_t(u * u / CBRT6);   /* J1 with d + 1 = u^2 */
  /* The unstable-branch margin: u_of_t is increasing, so bisect. */
  for (i = 0; i < 200 && hi - lo > 4 * DBL_EPSILON * S_SEP; i++) {
    double mid = 0.5 * (lo + hi);
    if (u_of_t(mid) < u) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/* The spline at u, which the caller guarantees lies in the knots' span
   (laws.h). */
static void table_lookup(const adem_jkr_table *table, double u,
                         double *F_hat, double *x)
{
  double s, F_hat_u, x_u;
  int k;
  law_table_interval(&table->layout, u, &k, &s);
  law_table_spline(&table->layout, k, s, &F_hat_u, &x_u);
  if (F_hat != NULL)
    *F_hat = F_hat_u;
  if (x != NULL)
    *x = x_u;
}

/* [doc:table-measure] */
/* Measures the error at the midpoint of every physical interval. */
static void table_measure(adem_jkr_table *table)
{
  size_t k;
  double err_F = 0, err_x = 0;
  for (k = 0; k + 1 < table->n; k++) {
    double u = ((double)k + 0.5) * table->h, F_exact, x_exact, F_tab, x_tab;
    curve_at_t(t_of_u(u), &F_exact, &x_exact);
    table_lookup(table, u, &F_tab, &x_tab);
    err_F = fmax(err_F, fabs(F_tab - F_exact) / fmax(1.0, fabs(F_exact)));
    err_x = fmax(err_x, fabs(x_tab - x_exact) / fmax(1.0, x_exact));
  }
  table->info.max_error_F = err_F;
  table->info.max_error_x = err_x;
}
/* [/doc:table-measure] */

/* Horner coefficients of one interval from end values and derivatives. */
static void hermite(double y0, double y1, double p0, double p1, double *c)
{
  c[0] = y0;
  c[1] = p0;
  c[2] = 3.0 * (y1 - y0) - 2.0 * p0 - p1;
  c[3] = 2.0 * (y0 - y1) + p0 + p1;
}

/* GSL's natural cubic spline through (u, y), its derivative at each knot
   into m.  Returns nonzero on failure (out of memory). */
static int spline_derivatives(const double *u, const double *y, size_t n,
                              double *m)
{
  gsl_spline *spline = gsl_spline_alloc(gsl_interp_cspline, n);
  gsl_interp_accel *acc = gsl_interp_accel_alloc();
  size_t k;
  int failed = spline == NULL || acc == NULL;
  if (!failed)
    failed = gsl_spline_init(spline, u, y, n) != 0;
  for (k = 0; !failed && k < n; k++)
    m[k] = gsl_spline_eval_deriv(spline, u[k], acc);
  gsl_spline_free(spline);
  gsl_interp_accel_free(acc);
  return failed;
}

adem_jkr_table *adem_jkr_table_alloc(size_t n, double d_max, adem_error *err)
{
  adem_jkr_table *table;
  gsl_error_handler_t *old_handler;
  double *u = NULL, *m_F = NULL, *m_x = NULL;
  size_t k, n_all;
  int failed;

  if (n < 16 || n > 10000000) {
    adem_error_set_field(err, "n", ADEM_RULE_RANGE,
                         "the number of knots must be in [16, 10000000]",
                         "n = %lu is out of range", (unsigned long)n);
    return NULL;
  }
  if (!(d_max > 0 && d_max <= 1e6)) {
    adem_error_range(err, NULL, "d_max", d_max, ADEM_RULE_RANGE,
                     "the largest tabulated delta/delta_C must be in (0, 1e6]");
    return NULL;
  }
  table = calloc(1, sizeof *table);
  n_all = n + 2 * TABLE_MARGIN;
  if (table != NULL) {
    table->d = malloc(n_all * sizeof(double));
    table->F_hat = malloc(n_all * sizeof(double));
    table->x = malloc(n_all * sizeof(double));
    table->coef = malloc((n_all - 1) * COEFS * sizeof(double));
  }
  u = malloc(n_all * sizeof(double));
  m_F = malloc(n_all * sizeof(double));
  m_x = malloc(n_all * sizeof(double));
  if (table == NULL || !table->d || !table->F_hat || !table->x || !table->coef ||
      !u || !m_F || !m_x) {
    adem_jkr_table_free(table);
    free(u);
    free(m_F);
    free(m_x);
    adem_error_set(err, ADEM_ENOMEM, "out of memory allocating the JKR table "
                   "(%lu knots)", (unsigned long)n);
    return NULL;
  }
  table->n = n;
  table->n_all = n_all;
  table->u_max = sqrt(1.0 + d_max);
  table->h = table->u_max / (double)(n - 1);
  table->inv_h = 1.0 / table->h;
  table->u_first = -(double)TABLE_MARGIN * table->h;
  table->layout.coef = table->coef;
  table->layout.u_first = table->u_first;
  table->layout.inv_h = table->inv_h;
  table->layout.k_last = (int)(n_all - 2);   /* n <= 10^7 */
  table->layout.d_max = d_max;

  /* [doc:table-knots] */
  /* Knots uniform in u, each an exact point of the curve. */
  for (k = 0; k < n_all; k++) {
    double t;
    u[k] = ((double)k - TABLE_MARGIN) * table->h;
    t = t_of_u(u[k]);
    table->d[k] = CBRT6 * h_of_t(t) - 1.0;   /* J1 */
    curve_at_t(t, &table->F_hat[k], &table->x[k]);
  }
  table->d[TABLE_MARGIN] = -1.0;              /* exact ends of the range */
  table->d[TABLE_MARGIN + n - 1] = d_max;
  /* [/doc:table-knots] */

  /* GSL reports failure through its handler, which by default aborts; a
     library must not, so the handler is off while GSL builds. */
  old_handler = gsl_set_error_handler_off();
  failed = spline_derivatives(u, table->F_hat, n_all, m_F) ||
           spline_derivatives(u, table->x, n_all, m_x);
  gsl_set_error_handler(old_handler);
  if (!failed)
    for (k = 0; k + 1 < n_all; k++) {
      hermite(table->F_hat[k], table->F_hat[k + 1], table->h * m_F[k],
              table->h * m_F[k + 1], table->coef + COEFS * k);
      hermite(table->x[k], table->x[k + 1], table->h * m_x[k],
              table->h * m_x[k + 1], table->coef + COEFS * k + 4);
    }
  free(u);
  free(m_F);
  free(m_x);
  if (failed) {
    adem_jkr_table_free(table);
    adem_error_set(err, ADEM_ENOMEM, "GSL could not build the JKR spline");
    return NULL;
  }

  table->info.n = n;
  table->info.d_min = -1.0;
  table->info.d_max = d_max;
  table_measure(table);
  adem_error_clear(err);
  return table;
}

adem_jkr_table_info adem_jkr_table_get_info(const adem_jkr_table *table)
{
  return table->info;
}

void adem_jkr_table_knots(const adem_jkr_table *table, const double **d,
                          const double **F_hat, const double **x)
{
  if (d != NULL)
    *d = table->d + TABLE_MARGIN;
  if (F_hat != NULL)
    *F_hat = table->F_hat + TABLE_MARGIN;
  if (x != NULL)
    *x = table->x + TABLE_MARGIN;
}

/* laws.h: what the kernels need to look the table up. */
jkr_table_layout jkr_table_get_layout(const adem_jkr_table *table)
{
  return table->layout;
}

/* [doc:table-eval] */
adem_status adem_jkr_table_eval(const adem_jkr_table *table, double d,
                                double *F_hat, double *x)
{
  double u;
  if (!(d >= -1.0))
    return ADEM_EDOM;
  u = sqrt(1.0 + d);
  if (u > table->u_max)
    return adem_jkr_invert(d, F_hat, x);
  table_lookup(table, u, F_hat, x);
  return ADEM_OK;
}
/* [/doc:table-eval] */

/* ------------------------------------------------------------------ */
/* The contact law                                                     */
/* ------------------------------------------------------------------ */

/* [doc:force] */
int adem_jkr_force(const adem_jkr_table *table, const adem_pair *pair,
                   adem_break_rule rule, double delta, int was_in_contact,
                   double *F_ne, double *a)
{
  double d, F_hat = 0, x = 0;   /* set by the evaluation below; d >= -1 there */

  if (pair->w == 0) {
    /* Hertz: in contact exactly while pressed. */
    if (delta > 0) {
      double a_h = sqrt(pair->R * delta);
      *F_ne = (4.0 / 3.0) * pair->E_eff * a_h * delta;  /* (4/3) E* R^(1/2) delta^(3/2) */
      *a = a_h;
      return 1;
    }
    *F_ne = *a = 0;
    return 0;
  }

  /* JKR: the hysteresis of laws.h decides, then the curve (S4). */
  d = delta / pair->delta_c;
  if (!law_jkr_in_contact(d, was_in_contact, law_jkr_d_break(rule))) {
    *F_ne = *a = 0;
    return 0;
  }
  if (table != NULL)
    adem_jkr_table_eval(table, d, &F_hat, &x);
  else
    adem_jkr_invert(d, &F_hat, &x);
  law_jkr_scale(pair->F_c, pair->a0, F_hat, x, F_ne, a);
  return 1;
}
/* [/doc:force] */

double adem_jkr_energy(const adem_pair *pair, double delta, int in_contact)
{
  double U_hat;
  if (!in_contact)
    return 0;
  if (pair->w == 0)
    return delta > 0 ? (8.0 / 15.0) * pair->E_eff * sqrt(pair->R) *
                       delta * delta * sqrt(delta)
                     : 0;
  if (adem_jkr_energy_hat(delta / pair->delta_c, &U_hat))
    return 0;
  return pair->F_c * pair->delta_c * U_hat;
}

/* Marshall damping: the kernels of laws.h. */
double adem_jkr_stiffness(const adem_pair *pair, double a)
{
  return law_jkr_stiffness(pair->E_eff, a);
}

double adem_jkr_damping(const adem_pair *pair, double alpha_n, double a)
{
  return law_jkr_damping(alpha_n, pair->m_eff, pair->E_eff, a);
}

void adem_jkr_normal(const adem_jkr_table *table, const adem_pair *pair,
                     const adem_model *model, double delta, double v_n,
                     int was_in_contact, adem_normal *out)
{
  double F_ne, a;
  int in = adem_jkr_force(table, pair, model->break_rule, delta, was_in_contact,
                          &F_ne, &a);
  law_normal(in, F_ne, a, model->alpha_n, pair->m_eff, pair->E_eff, v_n, out);
}
