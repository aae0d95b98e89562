/*
 * packing.c -- packing measures: slab volume fraction, the default slab,
 * the profile phi(z), coordination numbers and contact-force histograms.
 *
 * doc/model.md §9; the formulas and conventions are in adem/packing.h,
 * which is the contract.  What this file adds is how they are computed:
 *
 *   - One closed form, adem_packing_sphere_slab_volume(), does all the
 *     geometry: a slab fraction is a sum of it over spheres, a profile the
 *     same sum bin by bin.  It is written as a sum of non-negative terms
 *     (derivation in the header), so a thin cap is as accurate as a whole
 *     sphere and a partition of a slab adds up to the slab to round-off.
 *   - Every public function first checks all of its input, then writes its
 *     outputs.  A failed call therefore leaves the caller's arrays as they
 *     were, and the checks (with their messages) are shared helpers so the
 *     same mistake reads the same in every function.
 *   - The only allocations are the optional temporaries the header names
 *     (the sorted copy of the heights, the per-particle counts), each with
 *     a way for the caller to pass its own array instead.
 *
 * Invariants: no globals, no I/O, no pointer kept past a call.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <gsl/gsl_sort_double.h>
#include <gsl/gsl_statistics_double.h>

#include "adem/packing.h"
#include "error_priv.h"
#include "rules.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ------------------------------------------------------------------ */
/* The volume of a sphere between two planes                           */
/* ------------------------------------------------------------------ */

/* [doc:slab-volume] */
double adem_packing_sphere_slab_volume(double r, double z_c, double z_lo,
                                       double z_hi)
{
  double a, b, p, q, s, t;
  /* Domain (written so that NaN fails): r >= 0 finite, z_c finite,
     z_lo <= z_hi with either end possibly infinite. */
  if (!(r >= 0 && r < INFINITY) || !rule_holds(z_c, ADEM_RULE_FINITE) || !(z_lo <= z_hi))
    return NAN;
  /* Heights from the centre, clipped to the sphere: -r <= a, b <= r. */
  a = z_lo - z_c;
  if (a < -r)
    a = -r;
  b = z_hi - z_c;
  if (b > r)
    b = r;
  if (!(a < b))
    return 0.0;  /* the slab misses the sphere (or has zero thickness) */
  /*
   *   V = pi (b - a) (r^2 - (a^2 + a b + b^2)/3)
   *     = pi (b - a) (p q + s t + (p t + q s)/2) / 3,
   *
   * p = r - a, q = r + a, s = r - b, t = r + b, all >= 0 here: no
   * cancellation for thin caps at the poles (adem/packing.h).
   */
  p = r - a;
  q = r + a;
  s = r - b;
  t = r + b;
  return M_PI * (b - a) * (p * q + s * t + 0.5 * (p * t + q * s)) / 3.0;
}
/* [/doc:slab-volume] */

/* ------------------------------------------------------------------ */
/* Shared checks                                                       */
/* ------------------------------------------------------------------ */

static adem_status check_box(const char *func, const adem_packing_box *box,
                             adem_error *err)
{
  if (box == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: box is NULL", func);
  if (!(box->L_x > 0 && box->L_x < INFINITY))
    return adem_error_range(err, "box", "L_x", box->L_x, ADEM_RULE_POSITIVE,
                            "the box period in x (m) must be > 0 and finite");
  if (!(box->L_y > 0 && box->L_y < INFINITY))
    return adem_error_range(err, "box", "L_y", box->L_y, ADEM_RULE_POSITIVE,
                            "the box period in y (m) must be > 0 and finite");
  if (!rule_holds(box->z_wall, ADEM_RULE_FINITE))
    return adem_error_range(err, "box", "z_wall", box->z_wall, ADEM_RULE_FINITE,
                            "the height of the wall (m) must be finite");
  return ADEM_OK;
}

static adem_status check_slab(const char *func, const adem_packing_slab *slab,
                              adem_error *err)
{
  if (slab == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: slab is NULL", func);
  if (!rule_holds(slab->z_lo, ADEM_RULE_FINITE))
    return adem_error_range(err, "slab", "z_lo", slab->z_lo, ADEM_RULE_FINITE,
                            "the bottom of the slab (m) must be finite");
  if (!rule_holds(slab->z_hi, ADEM_RULE_FINITE))
    return adem_error_range(err, "slab", "z_hi", slab->z_hi, ADEM_RULE_FINITE,
                            "the top of the slab (m) must be finite");
  if (!(slab->z_hi > slab->z_lo))
    return adem_error_range(err, "slab", "z_hi", slab->z_hi, ADEM_RULE_RANGE,
                            "the top of the slab (m) must be > slab.z_lo = %g",
                            slab->z_lo);
  return ADEM_OK;
}

/* The n centre heights: finite (and, if box is given, not below the wall). */
static adem_status check_heights(const char *func, size_t n, const double *z,
                                 const adem_packing_box *box, adem_error *err)
{
  size_t k;
  if (n > 0 && z == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: z is NULL with n = %lu "
                          "particles", func, (unsigned long)n);
  for (k = 0; k < n; k++) {
    char field[32];
    if (!rule_holds(z[k], ADEM_RULE_FINITE)) {
      snprintf(field, sizeof field, "z[%lu]", (unsigned long)k);
      return adem_error_set_field(err, field, ADEM_RULE_FINITE,
                                  "centre heights (m) must be finite",
                                  "%s = %g is not finite", field, z[k]);
    }
    if (box != NULL && !(z[k] >= box->z_wall)) {
      snprintf(field, sizeof field, "z[%lu]", (unsigned long)k);
      return adem_error_set_field(err, field, ADEM_RULE_RANGE,
                                  "a centre must lie at z >= z_wall",
                                  "%s = %g is below the wall box.z_wall = %g",
                                  field, z[k], box->z_wall);
    }
  }
  return ADEM_OK;
}

/* Box, heights and radii: what every geometric measure needs. */
static adem_status check_spheres(const char *func, size_t n, const double *z,
                                 const double *r, const adem_packing_box *box,
                                 adem_error *err)
{
  size_t k;
  adem_status status = check_box(func, box, err);
  if (status)
    return status;
  status = check_heights(func, n, z, box, err);
  if (status)
    return status;
  if (n > 0 && r == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: r is NULL with n = %lu "
                          "particles", func, (unsigned long)n);
  for (k = 0; k < n; k++)
    if (!(r[k] > 0 && r[k] < INFINITY)) {
      char field[32];
      snprintf(field, sizeof field, "r[%lu]", (unsigned long)k);
      return adem_error_range(err, NULL, field, r[k], ADEM_RULE_POSITIVE,
                              "a radius (m) must be > 0 and finite");
    }
  return ADEM_OK;
}

/*
 * A contact list over n particles: every i[c] a particle, every j[c] a
 * different particle or the wall, and (if need_F) every force finite.
 */
static adem_status check_contacts(const char *func, size_t n,
                                  const adem_packing_contacts *contacts,
                                  int need_F, adem_error *err)
{
  size_t c, m;
  if (contacts == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: contacts is NULL", func);
  m = contacts->n_contacts;
  if (m > 0 && (contacts->i == NULL || contacts->j == NULL ||
                (need_F && contacts->F_n == NULL)))
    return adem_error_set(err, ADEM_EINVAL, "%s: contacts.%s is NULL with "
                          "n_contacts = %lu", func,
                          contacts->i == NULL ? "i" :
                          contacts->j == NULL ? "j" : "F_n",
                          (unsigned long)m);
  for (c = 0; c < m; c++) {
    size_t i = contacts->i[c], j = contacts->j[c];
    char field[48], allowed[ADEM_ERROR_ALLOWED_SIZE];
    if (i == ADEM_PACKING_WALL || i >= n) {
      snprintf(field, sizeof field, "contacts.i[%lu]", (unsigned long)c);
      if (i == ADEM_PACKING_WALL) {
        snprintf(allowed, sizeof allowed, "only j may mark the wall; i must "
                 "be a particle index < n = %lu", (unsigned long)n);
        return adem_error_set_field(err, field, ADEM_RULE_RANGE, allowed,
                                    "%s = ADEM_PACKING_WALL is out of range",
                                    field);
      }
      snprintf(allowed, sizeof allowed, "it must be a particle index < n = %lu",
               (unsigned long)n);
      return adem_error_set_field(err, field, ADEM_RULE_RANGE, allowed,
                                  "%s = %lu is out of range", field,
                                  (unsigned long)i);
    }
    if (j != ADEM_PACKING_WALL && j >= n) {
      snprintf(field, sizeof field, "contacts.j[%lu]", (unsigned long)c);
      snprintf(allowed, sizeof allowed, "it must be a particle index < n = %lu "
               "or ADEM_PACKING_WALL", (unsigned long)n);
      return adem_error_set_field(err, field, ADEM_RULE_RANGE, allowed,
                                  "%s = %lu is out of range", field,
                                  (unsigned long)j);
    }
    if (j == i) {
      snprintf(field, sizeof field, "contacts.j[%lu]", (unsigned long)c);
      return adem_error_set_field(err, field, ADEM_RULE_RANGE,
                                  "a particle cannot be in contact with itself",
                                  "%s = %lu equals contacts.i[%lu]", field,
                                  (unsigned long)j, (unsigned long)c);
    }
    if (need_F && !rule_holds(contacts->F_n[c], ADEM_RULE_FINITE)) {
      snprintf(field, sizeof field, "contacts.F_n[%lu]", (unsigned long)c);
      return adem_error_set_field(err, field, ADEM_RULE_FINITE,
                                  "contact forces (N) must be finite",
                                  "%s = %g is not finite", field,
                                  contacts->F_n[c]);
    }
  }
  return ADEM_OK;
}

static double mean_radius(size_t n, const double *r)
{
  double sum = 0;
  size_t k;
  for (k = 0; k < n; k++)
    sum += r[k];
  return sum / (double)n;
}

/* ------------------------------------------------------------------ */
/* Volume fraction of a slab                                           */
/* ------------------------------------------------------------------ */

adem_status adem_packing_slab_volume_fraction(size_t n, const double *z,
                                              const double *r,
                                              const adem_packing_box *box,
                                              const adem_packing_slab *slab,
                                              double *phi, adem_error *err)
{
  static const char func[] = "adem_packing_slab_volume_fraction";
  double volume = 0;
  size_t k;
  adem_status status = check_spheres(func, n, z, r, box, err);
  if (status)
    return status;
  status = check_slab(func, slab, err);
  if (status)
    return status;
  if (phi == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: phi is NULL", func);

  /* phi = Sum_k V(r_k, z_k; z_lo, z_hi) / (L_x L_y (z_hi - z_lo)) */
  for (k = 0; k < n; k++)
    volume += adem_packing_sphere_slab_volume(r[k], z[k], slab->z_lo,
                                              slab->z_hi);
  *phi = volume / (box->L_x * box->L_y * (slab->z_hi - slab->z_lo));
  return adem_error_clear(err);
}

/* ------------------------------------------------------------------ */
/* The default slab                                                    */
/* ------------------------------------------------------------------ */

adem_status adem_packing_default_slab(size_t n, const double *z,
                                      const double *r,
                                      const adem_packing_box *box,
                                      double r_ref, double *work,
                                      adem_packing_slab *slab,
                                      adem_error *err)
{
  static const char func[] = "adem_packing_default_slab";
  double *sorted, r_p, z_lo, z_hi;
  size_t k;
  adem_status status = check_spheres(func, n, z, r, box, err);
  if (status)
    return status;
  if (!(r_ref >= 0 && r_ref < INFINITY))
    return adem_error_range(err, NULL, "r_ref", r_ref, ADEM_RULE_NONNEGATIVE,
                            "the reference radius (m) must be >= 0 (0: the mean "
                            "radius) and finite");
  if (slab == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: slab is NULL", func);
  if (n < ADEM_PACKING_SLAB_MIN_PARTICLES)
    return adem_error_set(err, ADEM_EDOM, "n = %lu is too small: the default "
                          "slab needs at least %d particles (its top is their "
                          "%g %% height quantile)", (unsigned long)n,
                          ADEM_PACKING_SLAB_MIN_PARTICLES,
                          100 * ADEM_PACKING_SLAB_TOP_QUANTILE);

  sorted = work != NULL ? work : malloc(n * sizeof *sorted);
  if (sorted == NULL)
    return adem_error_set(err, ADEM_ENOMEM, "out of memory sorting %lu centre "
                          "heights for the default slab", (unsigned long)n);
  for (k = 0; k < n; k++)
    sorted[k] = z[k];
  gsl_sort(sorted, 1, n);
  /* GSL's quantile: linear interpolation between ranks (adem/packing.h). */
  z_hi = gsl_stats_quantile_from_sorted_data(sorted, 1, n,
                                             ADEM_PACKING_SLAB_TOP_QUANTILE);
  if (work == NULL)
    free(sorted);

  r_p = r_ref > 0 ? r_ref : mean_radius(n, r);
  z_lo = box->z_wall + ADEM_PACKING_SLAB_BOTTOM_RADII * r_p;
  slab->z_lo = z_lo;
  slab->z_hi = z_hi;
  if (!(z_hi > z_lo))
    return adem_error_set(err, ADEM_EDOM, "the default slab is empty: z_hi = "
                          "%g m (the %g %% quantile of the centre heights) <= "
                          "z_lo = %g m (z_wall + %g r_p, r_p = %g m): the bed "
                          "is too thin to have a bulk", z_hi,
                          100 * ADEM_PACKING_SLAB_TOP_QUANTILE, z_lo,
                          ADEM_PACKING_SLAB_BOTTOM_RADII, r_p);
  return adem_error_clear(err);
}

/* ------------------------------------------------------------------ */
/* The profile phi(z)                                                  */
/* ------------------------------------------------------------------ */

/* The bottom of bin k.  Every edge is computed by this one expression, so
   the top of bin k and the bottom of bin k+1 are the same double and the
   bins partition their range exactly. */
static double bin_edge(double z_wall, double dz, size_t k)
{
  return z_wall + (double)k * dz;
}

adem_status adem_packing_profile(size_t n, const double *z, const double *r,
                                 const adem_packing_box *box, double dz,
                                 double *phi, size_t n_bins_max,
                                 size_t *n_bins, double *dz_used,
                                 adem_error *err)
{
  static const char func[] = "adem_packing_profile";
  double z_top = -INFINITY, bins_real, bin_volume;
  size_t k, m = 0;
  adem_status status = check_spheres(func, n, z, r, box, err);
  if (status)
    return status;
  if (n_bins == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: n_bins is NULL", func);
  if (!(dz >= 0 && dz < INFINITY))
    return adem_error_range(err, NULL, "dz", dz, ADEM_RULE_NONNEGATIVE,
                            "the bin width (m) must be >= 0 (0: half the mean "
                            "radius) and finite");
  if (dz == 0)
    dz = n > 0 ? 0.5 * mean_radius(n, r) : 0;

  if (n > 0) {
    for (k = 0; k < n; k++)
      if (z[k] + r[k] > z_top)
        z_top = z[k] + r[k];
    /* n_bins = ceil((z_top - z_wall) / dz), refused if no array of doubles
       could hold it (the conversion to size_t would then be undefined). */
    bins_real = ceil((z_top - box->z_wall) / dz);
    if (!(bins_real <= (double)(SIZE_MAX / sizeof(double))))
      return adem_error_set(err, ADEM_EINVAL, "dz = %g m is too small: the "
                            "profile up to z_top = %g m would have %g bins, "
                            "more than an array can hold", dz, z_top,
                            bins_real);
    m = (size_t)bins_real;
    /* Round-off in the division must not leave z_top above the last bin. */
    while (bin_edge(box->z_wall, dz, m) < z_top)
      m++;
  }
  *n_bins = m;
  if (phi == NULL) {
    if (dz_used != NULL)
      *dz_used = dz;
    return adem_error_clear(err);  /* a size query */
  }
  if (n_bins_max < m)
    return adem_error_set(err, ADEM_EINVAL, "n_bins_max = %lu is too small: "
                          "the profile has %lu bins", (unsigned long)n_bins_max,
                          (unsigned long)m);

  for (k = 0; k < m; k++)
    phi[k] = 0;
  for (k = 0; k < n; k++) {
    /* The bins the sphere [z - r, z + r] reaches, widened by one on each
       side so that round-off in the floor() cannot drop a sliver; the
       closed form gives 0 for a bin that misses. */
    double lo = floor((z[k] - r[k] - box->z_wall) / dz) - 1;
    double hi = floor((z[k] + r[k] - box->z_wall) / dz) + 1;
    size_t b0 = lo > 0 ? (size_t)lo : 0;
    size_t b1 = hi < (double)(m - 1) ? (size_t)hi : m - 1;
    size_t b;
    for (b = b0; b <= b1; b++)
      phi[b] += adem_packing_sphere_slab_volume(r[k], z[k],
                                                bin_edge(box->z_wall, dz, b),
                                                bin_edge(box->z_wall, dz, b + 1));
  }
  bin_volume = box->L_x * box->L_y * dz;
  for (k = 0; k < m; k++)
    phi[k] /= bin_volume;
  if (dz_used != NULL)
    *dz_used = dz;
  return adem_error_clear(err);
}

/* ------------------------------------------------------------------ */
/* Coordination                                                        */
/* ------------------------------------------------------------------ */

static int in_slab(const adem_packing_slab *slab, const double *z, size_t k)
{
  return slab == NULL || (z[k] >= slab->z_lo && z[k] <= slab->z_hi);
}

adem_status adem_packing_coordination(size_t n, const double *z,
                                      const adem_packing_slab *slab,
                                      const adem_packing_contacts *contacts,
                                      size_t *Z_each, size_t *Z_hist,
                                      size_t n_hist,
                                      adem_packing_coordination_stats *stats,
                                      adem_error *err)
{
  static const char func[] = "adem_packing_coordination";
  adem_packing_coordination_stats s = { 0, 0, 0, 0, 0 };
  size_t *count, k, c, sum = 0;
  adem_status status = check_contacts(func, n, contacts, 0, err);
  if (status)
    return status;
  if (slab != NULL) {
    status = check_slab(func, slab, err);
    if (status)
      return status;
    status = check_heights(func, n, z, NULL, err);
    if (status)
      return status;
  }
  if (Z_hist == NULL && n_hist > 0)
    return adem_error_set(err, ADEM_EINVAL, "%s: Z_hist is NULL with n_hist = "
                          "%lu", func, (unsigned long)n_hist);
  for (k = 0; k < n; k++)
    if (in_slab(slab, z, k))
      s.n_in_slab++;
  if (s.n_in_slab == 0) {
    if (slab != NULL)
      return adem_error_set(err, ADEM_EDOM, "no particle centre lies in the "
                            "slab %g <= z <= %g m (n = %lu): the mean "
                            "coordination number is undefined", slab->z_lo,
                            slab->z_hi, (unsigned long)n);
    return adem_error_set(err, ADEM_EDOM, "n = 0 particles: the mean "
                          "coordination number is undefined");
  }

  count = Z_each != NULL ? Z_each : malloc(n * sizeof *count);
  if (count == NULL)
    return adem_error_set(err, ADEM_ENOMEM, "out of memory counting the "
                          "contacts of %lu particles", (unsigned long)n);
  for (k = 0; k < n; k++)
    count[k] = 0;
  /* Each pair counts once for each of its particles; the wall not at all. */
  for (c = 0; c < contacts->n_contacts; c++) {
    size_t i = contacts->i[c], j = contacts->j[c];
    if (j == ADEM_PACKING_WALL) {
      s.n_wall++;
    } else {
      s.n_pairs++;
      count[i]++;
      count[j]++;
    }
  }
  for (k = 0; k < n_hist; k++)
    Z_hist[k] = 0;
  for (k = 0; k < n; k++) {
    if (!in_slab(slab, z, k))
      continue;
    sum += count[k];
    if (count[k] > s.Z_max)
      s.Z_max = count[k];
    if (n_hist > 0)  /* the last entry collects Z >= n_hist - 1 */
      Z_hist[count[k] < n_hist - 1 ? count[k] : n_hist - 1]++;
  }
  s.Z = (double)sum / (double)s.n_in_slab;
  if (Z_each == NULL)
    free(count);
  if (stats != NULL)
    *stats = s;
  return adem_error_clear(err);
}

/* ------------------------------------------------------------------ */
/* Contact-force histogram                                             */
/* ------------------------------------------------------------------ */

adem_status adem_packing_force_histogram(size_t n,
                                         const adem_packing_contacts *contacts,
                                         int include_wall, double F_scale,
                                         const double *edges, size_t n_bins,
                                         size_t *hist,
                                         adem_packing_force_stats *stats,
                                         adem_error *err)
{
  static const char func[] = "adem_packing_force_histogram";
  adem_packing_force_stats s = { 0, 0, 0, 0 };
  size_t k, c;
  adem_status status = check_contacts(func, n, contacts, 1, err);
  if (status)
    return status;
  if (include_wall != 0 && include_wall != 1)
    return adem_error_set_field(err, "include_wall", ADEM_RULE_CHOICE,
                                "it must be 0 or 1",
                                "include_wall = %d is out of range", include_wall);
  if (!(F_scale > 0 && F_scale < INFINITY))
    return adem_error_range(err, NULL, "F_scale", F_scale, ADEM_RULE_POSITIVE,
                            "the force scale (N) must be > 0 and finite");
  if (n_bins == 0)
    return adem_error_set_field(err, "n_bins", ADEM_RULE_POSITIVE,
                                "the histogram needs at least 1 bin",
                                "n_bins = %lu is out of range",
                                (unsigned long)n_bins);
  if (edges == NULL || hist == NULL)
    return adem_error_set(err, ADEM_EINVAL, "%s: %s is NULL", func,
                          edges == NULL ? "edges" : "hist");
  for (k = 0; k <= n_bins; k++) {
    char field[32];
    if (!rule_holds(edges[k], ADEM_RULE_FINITE)) {
      snprintf(field, sizeof field, "edges[%lu]", (unsigned long)k);
      return adem_error_set_field(err, field, ADEM_RULE_FINITE,
                                  "bin edges must be finite",
                                  "%s = %g is not finite", field, edges[k]);
    }
    if (k > 0 && !(edges[k] > edges[k - 1])) {
      snprintf(field, sizeof field, "edges[%lu]", (unsigned long)k);
      return adem_error_range(err, NULL, field, edges[k], ADEM_RULE_RANGE,
                              "bin edges must increase strictly, and "
                              "edges[%lu] = %g", (unsigned long)(k - 1),
                              edges[k - 1]);
    }
  }

  for (k = 0; k < n_bins; k++)
    hist[k] = 0;
  for (c = 0; c < contacts->n_contacts; c++) {
    double f;
    size_t lo, hi;
    if (contacts->j[c] == ADEM_PACKING_WALL && !include_wall)
      continue;
    s.n_used++;
    if (contacts->F_n[c] < 0)
      s.n_tensile++;
    f = contacts->F_n[c] / F_scale;
    if (f < edges[0]) {
      s.n_below++;
      continue;
    }
    if (f >= edges[n_bins]) {
      s.n_above++;
      continue;
    }
    /* Bisection for the k with edges[k] <= f < edges[k+1]. */
    lo = 0;
    hi = n_bins;
    while (hi - lo > 1) {
      size_t mid = lo + (hi - lo) / 2;
      if (f >= edges[mid])
        lo = mid;
      else
        hi = mid;
    }
    hist[lo]++;
  }
  if (stats != NULL)
    *stats = s;
  return adem_error_clear(err);
}
