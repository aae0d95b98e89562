/*
 * test_packing.c -- Check suite for the packing measures (adem/packing.h).
 *
 * Every measure is checked against something computed another way:
 *
 *   - the volume of a sphere between two planes against the whole sphere,
 *     its halves, the spherical-cap formula pi h^2 (3 r - h) / 3 for caps
 *     down to 1e-9 r thick, GSL's adaptive quadrature of pi (r^2 - t^2)
 *     on thin and random slabs, and random partitions of a slab (the
 *     pieces must add up to the whole sphere);
 *   - phi of a simple cubic lattice in its periodic box, known in closed
 *     form (pi/6 when the spheres touch): any slab of whole periods, a
 *     slab from a centre plane to a mid-plane, and a slab in the gap
 *     between layers (phi = 0);
 *   - the profile against the slab phi of the same range and against the
 *     total volume above the wall, on a random bed, and bin by bin on the
 *     lattice;
 *   - coordination numbers and P(Z) on a hand-built contact graph (a
 *     chain, a triangle, a branching particle, wall contacts), for slabs
 *     that keep or drop particles, with exact expected counts;
 *   - the default slab on heights whose 90 % quantile is known by hand;
 *   - the force histogram on forces placed on, inside and outside its bins;
 *   - every validation error, with its whole message, and a check that a
 *     failed call leaves the outputs alone.
 *
 * Random inputs use GSL's MT19937 with fixed seeds.  Heights and radii are
 * micron-scale, "high-entropy" numbers (2.385e-6, not 1e-6) so that
 * accidental cancellations are unlikely to hide a bug.  The allocation
 * failures (ADEM_ENOMEM) are not provoked.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <check.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort_double.h>

#include "adem/packing.h"
#include "adem/world.h"
#include "testutil.h"

#define ARRAY_LEN(a) (sizeof(a) / sizeof((a)[0]))

static double sphere_volume(double r)
{
  return 4.0 / 3.0 * M_PI * r * r * r;
}

/* ------------------------------------------------------------------ */
/* The volume of a sphere between two planes                           */
/* ------------------------------------------------------------------ */

typedef struct {
  double r, z_c;
} sphere_case;

static const sphere_case spheres_table[] = {
  { 1.0e-6, 0.0 },
  { 2.385e-6, 7.1828e-6 },
  { 0.7731e-6, -3.14159e-6 },
  { 51.37e-6, 1.2e-3 },
  { 3.3e-9, 4.4e-9 },
};

START_TEST(test_volume_whole_and_halves)
{
  const sphere_case *c = &spheres_table[_i];
  double r = c->r, z = c->z_c, V = sphere_volume(r);
  /* The whole sphere, in a slab just containing it, a wider one and all space. */
  ck_assert_rel(adem_packing_sphere_slab_volume(r, z, z - r, z + r), V, 1e-14);
  ck_assert_rel(adem_packing_sphere_slab_volume(r, z, z - 3.7 * r, z + 2.9 * r),
                V, 1e-14);
  ck_assert_rel(adem_packing_sphere_slab_volume(r, z, -INFINITY, INFINITY), V,
                1e-14);
  /* The two halves, as half-spaces and as finite slabs. */
  ck_assert_rel(adem_packing_sphere_slab_volume(r, z, z, INFINITY), V / 2, 1e-14);
  ck_assert_rel(adem_packing_sphere_slab_volume(r, z, -INFINITY, z), V / 2, 1e-14);
  ck_assert_rel(adem_packing_sphere_slab_volume(r, z, z, z + 1.5 * r), V / 2,
                1e-14);
  /* Slabs that miss it, touch it or have no thickness. */
  ck_assert(adem_packing_sphere_slab_volume(r, z, z + 1.01 * r, z + 5 * r) == 0);
  ck_assert(adem_packing_sphere_slab_volume(r, z, z - 5 * r, z - r) == 0);
  ck_assert(adem_packing_sphere_slab_volume(r, z, z + 0.3 * r, z + 0.3 * r) == 0);
  ck_assert(adem_packing_sphere_slab_volume(r, z, INFINITY, INFINITY) == 0);
  ck_assert(adem_packing_sphere_slab_volume(0, z, -INFINITY, INFINITY) == 0);
}
END_TEST

/*
 * Caps at the pole, from a quarter of the sphere down to 1e-9 r thick,
 * against V = pi h^2 (3 r - h) / 3.  Centred at 0 so that the cap height
 * h = r - z_lo is exact and the check measures the formula alone.
 */
START_TEST(test_volume_thin_caps)
{
  const double r = 1.7321e-6;
  double rel_h;
  for (rel_h = 0.25; rel_h > 1e-9; rel_h *= 0.0731) {
    double z_lo = r - rel_h * r;
    double h = r - z_lo;
    double want = M_PI * h * h * (3 * r - h) / 3;
    ck_assert_rel(adem_packing_sphere_slab_volume(r, 0, z_lo, INFINITY), want,
                  1e-14);
    /* the bottom pole, by symmetry */
    ck_assert_rel(adem_packing_sphere_slab_volume(r, 0, -INFINITY, -z_lo), want,
                  1e-14);
  }
}
END_TEST

/* pi (r^2 - t^2) with t the height above the centre, factored as in
   (r - t)(r + t) so that the integrand itself is accurate near the poles. */
static double cross_section(double t, void *params)
{
  double r = *(const double *)params;
  return M_PI * (r - t) * (r + t);
}

static double integrate_slab(double r, double z_c, double z_lo, double z_hi)
{
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(100);
  gsl_function f;
  double a = z_lo - z_c, b = z_hi - z_c, result = 0, abserr;
  int status;
  ck_assert_ptr_nonnull(w);
  if (a < -r) a = -r;
  if (b > r) b = r;
  if (a >= b) {
    gsl_integration_workspace_free(w);
    return 0;
  }
  f.function = cross_section;
  f.params = &r;
  status = gsl_integration_qags(&f, a, b, 0, 1e-13, 100, w, &result, &abserr);
  ck_assert_int_eq(status, 0);
  gsl_integration_workspace_free(w);
  return result;
}

START_TEST(test_volume_vs_quadrature)
{
  const double r = 1.3183e-6;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double u, thickness;
  int k;
  gsl_rng_set(rng, 20150211);
  /* Thin slabs everywhere across the sphere, including at the poles.  The
     closed form is good to an ulp or two there (the caps above check
     that); the tolerance is the quadrature's own round-off on slabs a
     billionth of r thick. */
  for (u = -1.0; u < 1.0; u += 0.1373)
    for (thickness = 1e-3; thickness > 1e-9; thickness *= 0.0419) {
      double z_lo = u * r, z_hi = z_lo + thickness * r;
      double want = integrate_slab(r, 0, z_lo, z_hi);
      ck_assert_rel(adem_packing_sphere_slab_volume(r, 0, z_lo, z_hi), want,
                    1e-12);
    }
  /* Random slabs about an off-origin centre, some reaching beyond it. */
  for (k = 0; k < 500; k++) {
    double z_c = 4.7713e-6;
    double z1 = z_c + 2.6 * r * (gsl_rng_uniform(rng) - 0.5);
    double z2 = z_c + 2.6 * r * (gsl_rng_uniform(rng) - 0.5);
    double z_lo = z1 < z2 ? z1 : z2, z_hi = z1 < z2 ? z2 : z1;
    double want = integrate_slab(r, z_c, z_lo, z_hi);
    ck_assert_rel_to(adem_packing_sphere_slab_volume(r, z_c, z_lo, z_hi), want,
                     1e-12, sphere_volume(r));
  }
  gsl_rng_free(rng);
}
END_TEST

/* The pieces of a random partition of a range covering the sphere must add
   up to the whole sphere. */
START_TEST(test_volume_partition)
{
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double cuts[18];
  int k;
  gsl_rng_set(rng, 1410216500);
  for (k = 0; k < 400; k++) {
    double r = 1e-6 * (0.5 + 1.5 * gsl_rng_uniform(rng));
    double z_c = 1e-5 * gsl_rng_uniform(rng);
    size_t m = 2 + gsl_rng_uniform_int(rng, 16), p;
    double sum = 0;
    cuts[0] = z_c - r * (1 + gsl_rng_uniform(rng));
    cuts[m] = z_c + r * (1 + gsl_rng_uniform(rng));
    for (p = 1; p < m; p++)
      cuts[p] = cuts[0] + (cuts[m] - cuts[0]) * gsl_rng_uniform(rng);
    gsl_sort(cuts, 1, m + 1);
    for (p = 0; p < m; p++)
      sum += adem_packing_sphere_slab_volume(r, z_c, cuts[p], cuts[p + 1]);
    ck_assert_rel(sum, sphere_volume(r), 1e-12);
  }
  gsl_rng_free(rng);
}
END_TEST

START_TEST(test_volume_domain)
{
  const double r = 1.1e-6;
  ck_assert(isnan(adem_packing_sphere_slab_volume(-r, 0, -r, r)));
  ck_assert(isnan(adem_packing_sphere_slab_volume(INFINITY, 0, -r, r)));
  ck_assert(isnan(adem_packing_sphere_slab_volume(NAN, 0, -r, r)));
  ck_assert(isnan(adem_packing_sphere_slab_volume(r, NAN, -r, r)));
  ck_assert(isnan(adem_packing_sphere_slab_volume(r, INFINITY, -r, r)));
  ck_assert(isnan(adem_packing_sphere_slab_volume(r, 0, NAN, r)));
  ck_assert(isnan(adem_packing_sphere_slab_volume(r, 0, -r, NAN)));
  ck_assert(isnan(adem_packing_sphere_slab_volume(r, 0, 0.5 * r, 0.4 * r)));
}
END_TEST

/* ------------------------------------------------------------------ */
/* A simple cubic lattice                                              */
/* ------------------------------------------------------------------ */

/*
 * m_x by m_y columns of spacing a in a box of exactly that size, K layers,
 * the lowest centred at z_wall + z_0.  Its volume fraction is
 * (4/3 pi r^3) / a^3; pi/6 when the spheres touch (r = a/2).
 */
typedef struct {
  double a, r, z_0;   /* spacing, radius, height of layer 0 above the wall */
} lattice_case;

static const lattice_case lattices[] = {
  { 2.385e-6, 1.1925e-6, 1.1925e-6 },  /* touching, resting on the wall */
  { 2.7183e-6, 0.8652e-6, 3.1416e-6 }, /* dilute, gaps between layers */
  { 1.0e-6, 0.5e-6, 0.5e-6 },
};

enum { LAT_MX = 3, LAT_MY = 4, LAT_K = 12, LAT_N = LAT_MX * LAT_MY * LAT_K };
static const double lattice_z_wall = -1.4142e-6;

static void lattice_build(const lattice_case *c, double *z, double *r,
                          adem_packing_box *box)
{
  size_t k, col;
  for (k = 0; k < LAT_K; k++)
    for (col = 0; col < LAT_MX * LAT_MY; col++) {
      z[k * LAT_MX * LAT_MY + col] = lattice_z_wall + c->z_0 + (double)k * c->a;
      r[k * LAT_MX * LAT_MY + col] = c->r;
    }
  box->L_x = LAT_MX * c->a;
  box->L_y = LAT_MY * c->a;
  box->z_wall = lattice_z_wall;
}

START_TEST(test_lattice_phi)
{
  const lattice_case *c = &lattices[_i];
  double z[LAT_N], r[LAT_N], phi, shift;
  double want = sphere_volume(c->r) / (c->a * c->a * c->a);
  double z_1 = lattice_z_wall + c->z_0;  /* centre plane of layer 0 */
  adem_packing_box box;
  adem_packing_slab slab;
  adem_error err;
  int k1, k2;
  lattice_build(c, z, r, &box);
  if (c->r == 0.5 * c->a)
    ck_assert_rel(want, M_PI / 6, 1e-15);

  /* Slabs of whole periods: between centre planes, between mid-planes,
     and at arbitrary shifts, all inside the lattice. */
  for (shift = 0; shift < 1; shift += 0.1931)
    for (k1 = 1; k1 < 5; k1++)
      for (k2 = k1 + 1; k2 < LAT_K - 2; k2 += 3) {
        slab.z_lo = z_1 + (k1 + shift) * c->a;
        slab.z_hi = z_1 + (k2 + shift) * c->a;
        ck_assert_int_eq(adem_packing_slab_volume_fraction(LAT_N, z, r, &box,
                                                           &slab, &phi, &err),
                         ADEM_OK);
        ck_assert_rel(phi, want, 1e-12);
      }
  /* From a centre plane to the next mid-plane: half of each sphere of
     the layer in half a period -- the same fraction. */
  slab.z_lo = z_1 + 4 * c->a;
  slab.z_hi = z_1 + 4.5 * c->a;
  ck_assert_int_eq(adem_packing_slab_volume_fraction(LAT_N, z, r, &box, &slab,
                                                     &phi, &err), ADEM_OK);
  ck_assert_rel(phi, want, 1e-12);
  /* In the gap between layers, when there is one, nothing. */
  if (c->r < 0.5 * c->a) {
    slab.z_lo = z_1 + 6 * c->a + 1.0001 * c->r;
    slab.z_hi = z_1 + 7 * c->a - 1.0001 * c->r;
    ck_assert_int_eq(adem_packing_slab_volume_fraction(LAT_N, z, r, &box,
                                                       &slab, &phi, &err),
                     ADEM_OK);
    ck_assert(phi == 0);
  }
}
END_TEST

/* Bins of a/2 on a lattice resting on the wall: each holds half of one
   layer, so every bin has the lattice fraction. */
START_TEST(test_lattice_profile)
{
  const lattice_case *c = &lattices[_i];
  double z[LAT_N], r[LAT_N], phi[2 * LAT_K + 1], dz_used;
  double want = sphere_volume(c->r) / (c->a * c->a * c->a);
  adem_packing_box box;
  size_t n_bins, k;
  lattice_build(c, z, r, &box);
  if (c->z_0 != c->r)
    return;  /* only the lattices that touch the wall */
  ck_assert_int_eq(adem_packing_profile(LAT_N, z, r, &box, c->a / 2, phi,
                                        ARRAY_LEN(phi), &n_bins, &dz_used, NULL),
                   ADEM_OK);
  /* The top of the highest sphere is z_wall + (K - 1) a + 2 r = z_wall + K a,
     the top of bin 2K - 1, up to round-off; if round-off puts it a few ulp
     above, the profile has one more bin (ceil), holding next to nothing. */
  ck_assert_msg(n_bins == 2 * LAT_K || n_bins == 2 * LAT_K + 1, "n_bins = %lu",
                (unsigned long)n_bins);
  ck_assert(dz_used == c->a / 2);
  for (k = 0; k < 2 * LAT_K; k++)
    ck_assert_rel(phi[k], want, 1e-12);
  if (n_bins > 2 * LAT_K)
    ck_assert_rel_to(phi[2 * LAT_K], 0, 1e-12, want);
}
END_TEST

/* ------------------------------------------------------------------ */
/* The profile on a random bed                                         */
/* ------------------------------------------------------------------ */

/* The fewest bins of width dz from z_wall that reach z_top, by counting. */
static size_t count_bins(double z_wall, double dz, double z_top)
{
  size_t m = 0;
  while (z_wall + (double)m * dz < z_top)
    m++;
  return m;
}

START_TEST(test_profile_random_bed)
{
  enum { N = 300 };
  static double z[N], r[N], phi[400], copy[400];
  const adem_packing_box box = { 19.37e-6, 21.11e-6, 0.6931e-6 };
  const double dz = 0.4871e-6;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double z_top = -INFINITY, above_wall = 0, sum = 0, dz_used, r_mean = 0;
  size_t n_bins, n_query, want_bins, k, t;
  adem_error err;
  gsl_rng_set(rng, 2385);
  for (k = 0; k < N; k++) {
    r[k] = 1e-6 * (0.8 + 0.4 * gsl_rng_uniform(rng));
    /* a few pressed slightly into the wall, the rest anywhere up to 60 um */
    z[k] = box.z_wall + (k % 17 == 0 ? 0.97 * r[k] : r[k] + 6e-5 * gsl_rng_uniform(rng));
    if (z[k] + r[k] > z_top)
      z_top = z[k] + r[k];
    above_wall += adem_packing_sphere_slab_volume(r[k], z[k], box.z_wall, INFINITY);
    r_mean += r[k];
  }
  r_mean /= N;
  gsl_rng_free(rng);

  /* The bin count, independently: the fewest bins that reach z_top. */
  want_bins = count_bins(box.z_wall, dz, z_top);
  /* A size query writes n_bins and nothing else. */
  ck_assert_int_eq(adem_packing_profile(N, z, r, &box, dz, NULL, 0, &n_query,
                                        NULL, &err), ADEM_OK);
  ck_assert_uint_eq(n_query, want_bins);
  ck_assert_uint_le(want_bins, ARRAY_LEN(phi) - 1);
  for (k = 0; k < ARRAY_LEN(phi); k++)
    phi[k] = -1;
  ck_assert_int_eq(adem_packing_profile(N, z, r, &box, dz, phi, ARRAY_LEN(phi),
                                        &n_bins, &dz_used, &err), ADEM_OK);
  ck_assert_uint_eq(n_bins, want_bins);
  ck_assert(dz_used == dz);
  ck_assert(phi[n_bins] == -1);  /* past the profile: left alone */

  /* Sum_k phi_k A dz is the volume above the wall. */
  for (k = 0; k < n_bins; k++) {
    ck_assert(phi[k] >= 0 && phi[k] < 1);
    sum += phi[k] * box.L_x * box.L_y * dz;
  }
  ck_assert_rel(sum, above_wall, 1e-12);

  /* The mean over bins k1 ... k2-1 is the slab phi of their range
     (phi is a fraction of 1, so the tolerance is relative to 1). */
  for (t = 0; t < 40; t++) {
    size_t k1 = (t * 7) % (n_bins - 1), k2 = k1 + 1 + (t * 13) % (n_bins - k1);
    double mean = 0, slab_phi;
    adem_packing_slab slab;
    for (k = k1; k < k2; k++)
      mean += phi[k];
    mean /= (double)(k2 - k1);
    slab.z_lo = box.z_wall + (double)k1 * dz;
    slab.z_hi = box.z_wall + (double)k2 * dz;
    ck_assert_int_eq(adem_packing_slab_volume_fraction(N, z, r, &box, &slab,
                                                       &slab_phi, &err), ADEM_OK);
    ck_assert_rel_to(mean, slab_phi, 1e-13, 1.0);
  }

  /* dz = 0: half the mean radius. */
  ck_assert_int_eq(adem_packing_profile(N, z, r, &box, 0, NULL, 0, &n_query,
                                        &dz_used, &err), ADEM_OK);
  ck_assert_rel(dz_used, r_mean / 2, 1e-14);
  ck_assert_uint_eq(n_query, count_bins(box.z_wall, dz_used, z_top));

  /* n_bins_max too small: n_bins still set, phi untouched. */
  memcpy(copy, phi, sizeof phi);
  ck_assert_int_eq(adem_packing_profile(N, z, r, &box, dz, phi, n_bins - 1,
                                        &n_query, NULL, &err), ADEM_EINVAL);
  ck_assert_uint_eq(n_query, n_bins);
  ck_assert(memcmp(copy, phi, sizeof phi) == 0);

  /* No spheres: no bins. */
  ck_assert_int_eq(adem_packing_profile(0, NULL, NULL, &box, dz, phi,
                                        ARRAY_LEN(phi), &n_query, NULL, &err),
                   ADEM_OK);
  ck_assert_uint_eq(n_query, 0);
}
END_TEST

/* ------------------------------------------------------------------ */
/* Coordination on a hand-built contact graph                          */
/* ------------------------------------------------------------------ */

/*
 * Nine particles (heights in units of S above the wall z = 0):
 *
 *   chain      0 - 1 - 2 - 3          heights 1.0 2.0 3.0 4.0
 *   triangle   4 - 5 - 6 - 4          heights 2.5 3.5 4.5
 *   particle 8 touches 3, 5 and 6     height  5.0
 *   particle 7 touches only the wall  height  1.0
 *   wall contacts: 0, 4, 7
 *
 * so Z_k = 1 2 2 2 2 3 3 0 3, 9 pairs and 3 wall contacts.  Some pairs
 * are listed with the larger index first, and wall contacts are mixed in.
 */
#define S 1.2385e-6
#define W ADEM_PACKING_WALL
static const double graph_z[9] = { 1.0 * S, 2.0 * S, 3.0 * S, 4.0 * S, 2.5 * S,
                                   3.5 * S, 4.5 * S, 1.0 * S, 5.0 * S };
static const size_t graph_i[] = { 1, 0, 1, 4, 3, 7, 5, 6, 8, 8, 4, 5 };
static const size_t graph_j[] = { 0, W, 2, 5, 2, W, 6, 4, 3, 6, W, 8 };
static const size_t graph_Z[9] = { 1, 2, 2, 2, 2, 3, 3, 0, 3 };

typedef struct {
  const char *name;
  int all;                  /* 1: no slab (every particle) */
  double z_lo, z_hi;        /* the slab, in units of S */
  size_t n_hist;
  size_t n_in_slab, sum_Z, Z_max;
  size_t hist[5];
} coordination_case;

static const coordination_case coordination_cases[] = {
  { "all particles", 1, 0, 0, 5, 9, 18, 3, { 1, 1, 4, 3, 0 } },
  /* closed ends: 1 (z = 2.0) and 6 (z = 4.5) are in; 0, 7 and 8 are out */
  { "slab [2, 4.5]", 0, 2.0, 4.5, 5, 6, 14, 3, { 0, 0, 4, 2, 0 } },
  { "slab [2, 4.5], Z >= 2 in the last entry", 0, 2.0, 4.5, 3, 6, 14, 3, { 0, 0, 6 } },
  { "slab [2, 4.5], Z >= 1 in the last entry", 0, 2.0, 4.5, 2, 6, 14, 3, { 0, 6 } },
  { "slab [2, 4.5], one entry", 0, 2.0, 4.5, 1, 6, 14, 3, { 6 } },
  { "slab [2, 4.5], no histogram", 0, 2.0, 4.5, 0, 6, 14, 3, { 0 } },
  { "the bottom: 0 and 7", 0, 0.5, 1.5, 4, 2, 1, 1, { 1, 1, 0, 0 } },
  { "the top: 8 alone", 0, 4.75, 6.0, 4, 1, 3, 3, { 0, 0, 0, 1 } },
  { "a thin slab through 2 and 5", 0, 2.9, 3.6, 5, 2, 5, 3, { 0, 0, 1, 1, 0 } },
};

START_TEST(test_coordination_graph)
{
  const coordination_case *c = &coordination_cases[_i];
  adem_packing_contacts contacts = { ARRAY_LEN(graph_i), graph_i, graph_j, NULL };
  adem_packing_slab slab;
  adem_packing_coordination_stats stats, stats2;
  size_t Z_each[9], hist[5] = { 99, 99, 99, 99, 99 }, k;
  adem_error err;
  slab.z_lo = c->z_lo * S;
  slab.z_hi = c->z_hi * S;
  ck_assert_msg(adem_packing_coordination(9, graph_z, c->all ? NULL : &slab,
                                          &contacts, Z_each,
                                          c->n_hist ? hist : NULL, c->n_hist,
                                          &stats, &err) == ADEM_OK,
                "%s: %s", c->name, err.message);
  for (k = 0; k < 9; k++)
    ck_assert_uint_eq(Z_each[k], graph_Z[k]);
  ck_assert_uint_eq(stats.n_in_slab, c->n_in_slab);
  ck_assert_uint_eq(stats.Z_max, c->Z_max);
  ck_assert_uint_eq(stats.n_pairs, 9);
  ck_assert_uint_eq(stats.n_wall, 3);
  ck_assert_rel(stats.Z, (double)c->sum_Z / (double)c->n_in_slab, 1e-15);
  for (k = 0; k < c->n_hist; k++)
    ck_assert_msg(hist[k] == c->hist[k], "%s: hist[%lu] = %lu, expected %lu",
                  c->name, (unsigned long)k, (unsigned long)hist[k],
                  (unsigned long)c->hist[k]);
  for (k = c->n_hist; k < 5; k++)
    ck_assert_uint_eq(hist[k], 99);  /* beyond n_hist: left alone */

  /* Without Z_each (a temporary is used) the result is the same. */
  ck_assert_int_eq(adem_packing_coordination(9, graph_z, c->all ? NULL : &slab,
                                             &contacts, NULL, NULL, 0, &stats2,
                                             &err), ADEM_OK);
  ck_assert(stats2.Z == stats.Z && stats2.n_in_slab == stats.n_in_slab &&
            stats2.Z_max == stats.Z_max);
}
END_TEST

/* Without a slab z is not needed; no contacts gives Z = 0; the wall
   marker is the world's, so its contact lists copy over unchanged. */
START_TEST(test_coordination_edge_cases)
{
  adem_packing_contacts none = { 0, NULL, NULL, NULL };
  adem_packing_contacts contacts = { ARRAY_LEN(graph_i), graph_i, graph_j, NULL };
  adem_packing_coordination_stats stats;
  size_t hist[3];
  ck_assert(ADEM_PACKING_WALL == ADEM_WORLD_WALL);
  ck_assert_int_eq(adem_packing_coordination(9, NULL, NULL, &contacts, NULL,
                                             NULL, 0, &stats, NULL), ADEM_OK);
  ck_assert_rel(stats.Z, 2.0, 1e-15);
  ck_assert_int_eq(adem_packing_coordination(4, graph_z, NULL, &none, NULL, hist,
                                             3, &stats, NULL), ADEM_OK);
  ck_assert(stats.Z == 0 && stats.n_in_slab == 4 && stats.Z_max == 0 &&
            stats.n_pairs == 0 && stats.n_wall == 0);
  ck_assert(hist[0] == 4 && hist[1] == 0 && hist[2] == 0);
  /* stats may be NULL */
  ck_assert_int_eq(adem_packing_coordination(9, NULL, NULL, &contacts, NULL,
                                             NULL, 0, NULL, NULL), ADEM_OK);
}
END_TEST

/* ------------------------------------------------------------------ */
/* The force histogram                                                 */
/* ------------------------------------------------------------------ */

/*
 * Forces in units of F_scale, placed below, on, inside and above the bins
 * [-1.5, -0.25) [-0.25, 0.75) [0.75, 3.25).  F_scale is a power of two
 * (2^-22 N = 2.38e-7 N, a pull-off force of the size of Table S2's) so
 * that F_n / F_scale is exact and the values on the edges stay on them.
 */
static const double force_hat[] = { -1.75, -1.5, -0.3, -0.25, 0.1, 0.75,
                                     3.2499, 3.25, 7.0, 0.5, -0.1 };
static const size_t force_i[] = { 0, 1, 2, 3, 4, 5, 6, 7, 8, 2, 5 };
static const size_t force_j[] = { 1, 2, 3, 4, 5, 6, 7, 8, 0, W, W };
static const double force_edges[] = { -1.5, -0.25, 0.75, 3.25 };

typedef struct {
  int include_wall;
  size_t hist[3];
  adem_packing_force_stats stats;
} force_case;

static const force_case force_cases[] = {
  { 0, { 2, 2, 2 }, { 9, 1, 2, 4 } },
  { 1, { 2, 4, 2 }, { 11, 1, 2, 5 } },
};

START_TEST(test_force_histogram)
{
  const force_case *c = &force_cases[_i];
  const double F_scale = ldexp(1.0, -22);
  double F[ARRAY_LEN(force_hat)];
  adem_packing_contacts contacts = { ARRAY_LEN(force_hat), force_i, force_j, F };
  adem_packing_force_stats stats;
  size_t hist[3], k;
  adem_error err;
  for (k = 0; k < ARRAY_LEN(force_hat); k++)
    F[k] = force_hat[k] * F_scale;
  ck_assert_int_eq(adem_packing_force_histogram(9, &contacts, c->include_wall,
                                                F_scale, force_edges, 3, hist,
                                                &stats, &err), ADEM_OK);
  for (k = 0; k < 3; k++)
    ck_assert_uint_eq(hist[k], c->hist[k]);
  ck_assert_uint_eq(stats.n_used, c->stats.n_used);
  ck_assert_uint_eq(stats.n_below, c->stats.n_below);
  ck_assert_uint_eq(stats.n_above, c->stats.n_above);
  ck_assert_uint_eq(stats.n_tensile, c->stats.n_tensile);
  /* In newtons (F_scale = 1) with the edges scaled: the same counts. */
  {
    double edges_N[4];
    size_t hist_N[3];
    for (k = 0; k < 4; k++)
      edges_N[k] = force_edges[k] * F_scale;
    ck_assert_int_eq(adem_packing_force_histogram(9, &contacts, c->include_wall,
                                                  1.0, edges_N, 3, hist_N, NULL,
                                                  &err), ADEM_OK);
    for (k = 0; k < 3; k++)
      ck_assert_uint_eq(hist_N[k], c->hist[k]);
  }
}
END_TEST

/* ------------------------------------------------------------------ */
/* The default slab                                                    */
/* ------------------------------------------------------------------ */

START_TEST(test_default_slab)
{
  /* Ten heights above the wall (um), unsorted; sorted they are
     1.05 2.29 3.17 4.46 5.58 6.84 7.73 8.61 9.42 9.97, so with
     delta = 9 * 0.9 = 8.1, Q_0.9 = 0.9 * 9.42 + 0.1 * 9.97 = 9.475. */
  static const double h[10] = { 3.17, 9.42, 1.05, 7.73, 5.58,
                                8.61, 2.29, 6.84, 4.46, 9.97 };
  const adem_packing_box box = { 20e-6, 20e-6, 0.3183e-6 };
  double z[21], r[21], z_copy[21], work[21], r_mean = 0;
  adem_packing_slab slab, slab2;
  adem_error err;
  char want[ADEM_ERROR_MESSAGE_SIZE];
  size_t k;
  for (k = 0; k < 10; k++) {
    z[k] = box.z_wall + h[k] * 1e-6;
    r[k] = (0.9 + 0.0217 * (double)k) * 1e-6;
    r_mean += r[k];
  }
  r_mean /= 10;
  memcpy(z_copy, z, sizeof z);

  ck_assert_int_eq(adem_packing_default_slab(10, z, r, &box, 1.1e-6, NULL,
                                             &slab, &err), ADEM_OK);
  ck_assert_rel(slab.z_lo, box.z_wall + 4 * 1.1e-6, 1e-15);
  ck_assert_rel(slab.z_hi, box.z_wall + 9.475e-6, 1e-14);
  ck_assert(memcmp(z, z_copy, 10 * sizeof z[0]) == 0);  /* z not sorted */
  /* r_ref = 0: the mean radius; a work array gives the same result. */
  ck_assert_int_eq(adem_packing_default_slab(10, z, r, &box, 0, work, &slab2,
                                             &err), ADEM_OK);
  ck_assert_rel(slab2.z_lo, box.z_wall + 4 * r_mean, 1e-15);
  ck_assert(slab2.z_hi == slab.z_hi);
  ck_assert(memcmp(z, z_copy, 10 * sizeof z[0]) == 0);

  /* 21 heights: delta = 20 * 0.9 = 18 exactly, so Q_0.9 is the 19th
     smallest height, i.e. rank ceil(0.9 n). */
  for (k = 0; k < 21; k++) {
    z[k] = box.z_wall + 1e-6 * fmod(7.31 * (double)(k * 13 % 21), 21.37);
    r[k] = 1.0e-6;
  }
  memcpy(z_copy, z, sizeof z);
  gsl_sort(z_copy, 1, 21);
  ck_assert_int_eq(adem_packing_default_slab(21, z, r, &box, 0, NULL, &slab,
                                             &err), ADEM_OK);
  ck_assert(slab.z_hi == z_copy[18]);

  /* Too thin a bed: EDOM, the limits still written. */
  ck_assert_int_eq(adem_packing_default_slab(10, z, r, &box, 6e-6, NULL, &slab,
                                             &err), ADEM_EDOM);
  ck_assert_int_eq(err.status, ADEM_EDOM);
  ck_assert_rel(slab.z_lo, box.z_wall + 24e-6, 1e-15);
  snprintf(want, sizeof want, "the default slab is empty: z_hi = %g m (the 90 %% "
           "quantile of the centre heights) <= z_lo = %g m (z_wall + 4 r_p, "
           "r_p = 6e-06 m): the bed is too thin to have a bulk", slab.z_hi,
           slab.z_lo);
  ck_assert_str_eq(err.message, want);
  /* A success clears the message. */
  ck_assert_int_eq(adem_packing_default_slab(21, z, r, &box, 0, NULL, &slab,
                                             &err), ADEM_OK);
  ck_assert_int_eq(err.status, ADEM_OK);
  ck_assert_str_eq(err.message, "");
}
END_TEST

/* ------------------------------------------------------------------ */
/* Validation                                                          */
/* ------------------------------------------------------------------ */

/*
 * One valid set of inputs for every function; each error case spoils one
 * thing and checks the status, the whole message (or its start, where the
 * rest is a computed number) and that the outputs were not written.
 */
enum { FX_N = 12, FX_C = 8, SENTINEL = 77 };

typedef struct {
  size_t n;
  double z[FX_N], r[FX_N];
  const double *zp, *rp;
  adem_packing_box box;
  const adem_packing_box *boxp;
  adem_packing_slab slab;
  const adem_packing_slab *slabp;
  double phi, *phip;
  double r_ref;
  adem_packing_slab out_slab, *out_slabp;
  double dz, prof[32], *profp;
  size_t n_bins_max, n_bins, *n_binsp;
  size_t ci[FX_C], cj[FX_C];
  double F[FX_C];
  adem_packing_contacts contacts;
  const adem_packing_contacts *contactsp;
  size_t Z_each[FX_N], Z_hist[4], *Z_histp, n_hist;
  int include_wall;
  double F_scale, edges[4];
  const double *edgesp;
  size_t n_bins_f, hist[3], *histp;
} fixture;

static void fixture_init(fixture *f)
{
  static const double h[FX_N] = { 1.0731, 2.91, 4.137, 5.262, 6.718, 7.455,
                                  8.309, 9.871, 10.64, 11.93, 12.57, 13.88 };
  static const double r[FX_N] = { 1.0731, 1.1213, 0.9874, 1.0452, 1.1897, 0.9632,
                                  1.0218, 1.1545, 0.9981, 1.0764, 1.1329, 1.0097 };
  static const size_t ci[FX_C] = { 0, 1, 1, 2, 4, 5, 11, 9 };
  static const size_t cj[FX_C] = { W, 0, 2, 3, 5, 3, 10, W };
  static const double F[FX_C] = { 3.1e-7, -1.2e-7, 4.4e-8, 9.9e-7, 1.7e-7,
                                  -2.5e-8, 6.1e-7, 2.2e-7 };
  static const double edges[4] = { -1.5, -0.25, 0.75, 3.25 };
  size_t k;
  memset(f, 0, sizeof *f);
  f->n = FX_N;
  f->box.L_x = 19.87e-6;
  f->box.L_y = 20.13e-6;
  f->box.z_wall = 0.7315e-6;
  for (k = 0; k < FX_N; k++) {
    f->z[k] = f->box.z_wall + h[k] * 1e-6;
    f->r[k] = r[k] * 1e-6;
    f->Z_each[k] = SENTINEL;
  }
  f->zp = f->z;
  f->rp = f->r;
  f->boxp = &f->box;
  f->slab.z_lo = 3.3e-6;
  f->slab.z_hi = 11.7e-6;
  f->slabp = &f->slab;
  f->phi = SENTINEL;
  f->phip = &f->phi;
  f->r_ref = 0;
  f->out_slab.z_lo = f->out_slab.z_hi = SENTINEL;
  f->out_slabp = &f->out_slab;
  f->dz = 1e-6;  /* z_top - z_wall = 14.8897 um: 15 bins */
  for (k = 0; k < ARRAY_LEN(f->prof); k++)
    f->prof[k] = SENTINEL;
  f->profp = f->prof;
  f->n_bins_max = ARRAY_LEN(f->prof);
  f->n_bins = SENTINEL;
  f->n_binsp = &f->n_bins;
  memcpy(f->ci, ci, sizeof ci);
  memcpy(f->cj, cj, sizeof cj);
  memcpy(f->F, F, sizeof F);
  f->contacts.n_contacts = FX_C;
  f->contacts.i = f->ci;
  f->contacts.j = f->cj;
  f->contacts.F_n = f->F;
  f->contactsp = &f->contacts;
  for (k = 0; k < 4; k++)
    f->Z_hist[k] = SENTINEL;
  f->Z_histp = f->Z_hist;
  f->n_hist = 4;
  f->include_wall = 1;
  f->F_scale = 2.385e-7;
  memcpy(f->edges, edges, sizeof edges);
  f->edgesp = f->edges;
  f->n_bins_f = 3;
  for (k = 0; k < 3; k++)
    f->hist[k] = SENTINEL;
  f->histp = f->hist;
}

/* Which function a case calls. */
typedef enum { CALL_PHI, CALL_DEFAULT, CALL_PROFILE, CALL_COORD, CALL_FORCE } call_kind;

/* What a case spoils. */
typedef enum {
  SP_NONE, SP_BOX_NULL, SP_LX, SP_LY, SP_ZWALL, SP_Z_NULL, SP_R_NULL, SP_Z, SP_R,
  SP_SLAB_NULL, SP_ZLO, SP_ZHI, SP_PHI_NULL, SP_RREF, SP_OUT_SLAB_NULL, SP_N,
  SP_DZ, SP_NBINS_NULL, SP_NBINS_MAX, SP_CONTACTS_NULL, SP_CI_NULL, SP_CJ_NULL,
  SP_F_NULL, SP_CI, SP_CJ, SP_F, SP_ZHIST_NULL, SP_INCLUDE_WALL, SP_FSCALE,
  SP_NBINS_F, SP_EDGES_NULL, SP_HIST_NULL, SP_EDGE
} spoil_kind;

typedef struct {
  call_kind call;
  spoil_kind spoil;
  size_t index;       /* which element, for SP_Z, SP_R, SP_CI, ... */
  double value;       /* the bad value (doubles, and ints/sizes that fit) */
  adem_status status;
  int prefix;         /* 1: message must start with `message` */
  const char *message;
} error_case;

static const error_case error_cases[] = {
  /* the box and the spheres, through each function that takes them */
  { CALL_PHI, SP_BOX_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_slab_volume_fraction: box is NULL" },
  { CALL_PHI, SP_LX, 0, 0, ADEM_EINVAL, 0,
    "box.L_x = 0 is out of range: the box period in x (m) must be > 0 and finite" },
  { CALL_PHI, SP_LX, 0, NAN, ADEM_EINVAL, 0,
    "box.L_x = nan is out of range: the box period in x (m) must be > 0 and finite" },
  { CALL_PROFILE, SP_LY, 0, -2.385e-5, ADEM_EINVAL, 0,
    "box.L_y = -2.385e-05 is out of range: the box period in y (m) must be > 0 and finite" },
  { CALL_DEFAULT, SP_LY, 0, INFINITY, ADEM_EINVAL, 0,
    "box.L_y = inf is out of range: the box period in y (m) must be > 0 and finite" },
  { CALL_PHI, SP_ZWALL, 0, NAN, ADEM_EINVAL, 0,
    "box.z_wall = nan is out of range: the height of the wall (m) must be finite" },
  { CALL_PHI, SP_Z_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_slab_volume_fraction: z is NULL with n = 12 particles" },
  { CALL_PROFILE, SP_R_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_profile: r is NULL with n = 12 particles" },
  { CALL_PHI, SP_Z, 5, NAN, ADEM_EINVAL, 0,
    "z[5] = nan is not finite: centre heights (m) must be finite" },
  { CALL_DEFAULT, SP_Z, 11, INFINITY, ADEM_EINVAL, 0,
    "z[11] = inf is not finite: centre heights (m) must be finite" },
  { CALL_PROFILE, SP_Z, 3, 0.5e-6, ADEM_EINVAL, 0,
    "z[3] = 5e-07 is below the wall box.z_wall = 7.315e-07: a centre must lie at z >= z_wall" },
  { CALL_PHI, SP_R, 7, 0, ADEM_EINVAL, 0,
    "r[7] = 0 is out of range: a radius (m) must be > 0 and finite" },
  { CALL_PHI, SP_R, 0, -1.1e-6, ADEM_EINVAL, 0,
    "r[0] = -1.1e-06 is out of range: a radius (m) must be > 0 and finite" },
  { CALL_DEFAULT, SP_R, 2, NAN, ADEM_EINVAL, 0,
    "r[2] = nan is out of range: a radius (m) must be > 0 and finite" },
  /* the slab */
  { CALL_PHI, SP_SLAB_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_slab_volume_fraction: slab is NULL" },
  { CALL_PHI, SP_ZLO, 0, NAN, ADEM_EINVAL, 0,
    "slab.z_lo = nan is out of range: the bottom of the slab (m) must be finite" },
  { CALL_PHI, SP_ZHI, 0, INFINITY, ADEM_EINVAL, 0,
    "slab.z_hi = inf is out of range: the top of the slab (m) must be finite" },
  { CALL_PHI, SP_ZHI, 0, 3.3e-6, ADEM_EINVAL, 0,
    "slab.z_hi = 3.3e-06 is out of range: the top of the slab (m) must be > slab.z_lo = 3.3e-06" },
  { CALL_COORD, SP_ZHI, 0, 2.1e-6, ADEM_EINVAL, 0,
    "slab.z_hi = 2.1e-06 is out of range: the top of the slab (m) must be > slab.z_lo = 3.3e-06" },
  { CALL_PHI, SP_PHI_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_slab_volume_fraction: phi is NULL" },
  /* the default slab */
  { CALL_DEFAULT, SP_RREF, 0, -1e-6, ADEM_EINVAL, 0,
    "r_ref = -1e-06 is out of range: the reference radius (m) must be >= 0 (0: the mean radius) and finite" },
  { CALL_DEFAULT, SP_RREF, 0, NAN, ADEM_EINVAL, 0,
    "r_ref = nan is out of range: the reference radius (m) must be >= 0 (0: the mean radius) and finite" },
  { CALL_DEFAULT, SP_OUT_SLAB_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_default_slab: slab is NULL" },
  { CALL_DEFAULT, SP_N, 0, 9, ADEM_EDOM, 0,
    "n = 9 is too small: the default slab needs at least 10 particles (its top is their 90 % height quantile)" },
  { CALL_DEFAULT, SP_N, 0, 0, ADEM_EDOM, 0,
    "n = 0 is too small: the default slab needs at least 10 particles (its top is their 90 % height quantile)" },
  { CALL_DEFAULT, SP_RREF, 0, 4e-6, ADEM_EDOM, 1,
    "the default slab is empty: z_hi = " },
  /* the profile */
  { CALL_PROFILE, SP_NBINS_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_profile: n_bins is NULL" },
  { CALL_PROFILE, SP_DZ, 0, -0.5e-6, ADEM_EINVAL, 0,
    "dz = -5e-07 is out of range: the bin width (m) must be >= 0 (0: half the mean radius) and finite" },
  { CALL_PROFILE, SP_DZ, 0, NAN, ADEM_EINVAL, 0,
    "dz = nan is out of range: the bin width (m) must be >= 0 (0: half the mean radius) and finite" },
  { CALL_PROFILE, SP_DZ, 0, INFINITY, ADEM_EINVAL, 0,
    "dz = inf is out of range: the bin width (m) must be >= 0 (0: half the mean radius) and finite" },
  { CALL_PROFILE, SP_DZ, 0, 1e-300, ADEM_EINVAL, 1,
    "dz = 1e-300 m is too small: the profile up to z_top = " },
  { CALL_PROFILE, SP_NBINS_MAX, 0, 14, ADEM_EINVAL, 0,
    "n_bins_max = 14 is too small: the profile has 15 bins" },
  /* contact lists, through both functions that take them */
  { CALL_COORD, SP_CONTACTS_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_coordination: contacts is NULL" },
  { CALL_FORCE, SP_CONTACTS_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_force_histogram: contacts is NULL" },
  { CALL_COORD, SP_CI_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_coordination: contacts.i is NULL with n_contacts = 8" },
  { CALL_COORD, SP_CJ_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_coordination: contacts.j is NULL with n_contacts = 8" },
  { CALL_FORCE, SP_F_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_force_histogram: contacts.F_n is NULL with n_contacts = 8" },
  { CALL_COORD, SP_CI, 4, 12, ADEM_EINVAL, 0,
    "contacts.i[4] = 12 is out of range: it must be a particle index < n = 12" },
  { CALL_COORD, SP_CI, 6, -1.0 /* ADEM_PACKING_WALL */, ADEM_EINVAL, 0,
    "contacts.i[6] = ADEM_PACKING_WALL is out of range: only j may mark the wall; i must be a particle index < n = 12" },
  { CALL_FORCE, SP_CJ, 2, 40, ADEM_EINVAL, 0,
    "contacts.j[2] = 40 is out of range: it must be a particle index < n = 12 or ADEM_PACKING_WALL" },
  { CALL_COORD, SP_CJ, 3, 2, ADEM_EINVAL, 0,
    "contacts.j[3] = 2 equals contacts.i[3]: a particle cannot be in contact with itself" },
  { CALL_FORCE, SP_F, 5, NAN, ADEM_EINVAL, 0,
    "contacts.F_n[5] = nan is not finite: contact forces (N) must be finite" },
  { CALL_FORCE, SP_F, 0, -INFINITY, ADEM_EINVAL, 0,
    "contacts.F_n[0] = -inf is not finite: contact forces (N) must be finite" },
  /* coordination */
  { CALL_COORD, SP_Z_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_coordination: z is NULL with n = 12 particles" },
  { CALL_COORD, SP_Z, 9, NAN, ADEM_EINVAL, 0,
    "z[9] = nan is not finite: centre heights (m) must be finite" },
  { CALL_COORD, SP_ZHIST_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_coordination: Z_hist is NULL with n_hist = 4" },
  { CALL_COORD, SP_ZLO, 0, 50e-6, ADEM_EDOM, 0,
    "no particle centre lies in the slab 5e-05 <= z <= 0.0001 m (n = 12): the mean coordination number is undefined" },
  { CALL_COORD, SP_SLAB_NULL, 0, 0, ADEM_EDOM, 0,
    "n = 0 particles: the mean coordination number is undefined" },
  /* the force histogram */
  { CALL_FORCE, SP_INCLUDE_WALL, 0, 2, ADEM_EINVAL, 0,
    "include_wall = 2 is out of range: it must be 0 or 1" },
  { CALL_FORCE, SP_FSCALE, 0, 0, ADEM_EINVAL, 0,
    "F_scale = 0 is out of range: the force scale (N) must be > 0 and finite" },
  { CALL_FORCE, SP_FSCALE, 0, NAN, ADEM_EINVAL, 0,
    "F_scale = nan is out of range: the force scale (N) must be > 0 and finite" },
  { CALL_FORCE, SP_NBINS_F, 0, 0, ADEM_EINVAL, 0,
    "n_bins = 0 is out of range: the histogram needs at least 1 bin" },
  { CALL_FORCE, SP_EDGES_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_force_histogram: edges is NULL" },
  { CALL_FORCE, SP_HIST_NULL, 0, 0, ADEM_EINVAL, 0,
    "adem_packing_force_histogram: hist is NULL" },
  { CALL_FORCE, SP_EDGE, 3, NAN, ADEM_EINVAL, 0,
    "edges[3] = nan is not finite: bin edges must be finite" },
  { CALL_FORCE, SP_EDGE, 2, -0.25, ADEM_EINVAL, 0,
    "edges[2] = -0.25 is out of range: bin edges must increase strictly, and edges[1] = -0.25" },
  { CALL_FORCE, SP_EDGE, 1, -2.0, ADEM_EINVAL, 0,
    "edges[1] = -2 is out of range: bin edges must increase strictly, and edges[0] = -1.5" },
};

static void spoil(fixture *f, const error_case *c)
{
  switch (c->spoil) {
  case SP_NONE: break;
  case SP_BOX_NULL: f->boxp = NULL; break;
  case SP_LX: f->box.L_x = c->value; break;
  case SP_LY: f->box.L_y = c->value; break;
  case SP_ZWALL: f->box.z_wall = c->value; break;
  case SP_Z_NULL: f->zp = NULL; break;
  case SP_R_NULL: f->rp = NULL; break;
  case SP_Z: f->z[c->index] = c->value; break;
  case SP_R: f->r[c->index] = c->value; break;
  case SP_SLAB_NULL:
    /* for coordination: no slab, and no particles (nor contacts) either */
    f->slabp = NULL;
    if (c->call == CALL_COORD) {
      f->n = 0;
      f->contacts.n_contacts = 0;
    }
    break;
  case SP_ZLO: f->slab.z_lo = c->value; f->slab.z_hi = 2 * c->value; break;
  case SP_ZHI: f->slab.z_hi = c->value; break;
  case SP_PHI_NULL: f->phip = NULL; break;
  case SP_RREF: f->r_ref = c->value; break;
  case SP_OUT_SLAB_NULL: f->out_slabp = NULL; break;
  case SP_N: f->n = (size_t)c->value; break;
  case SP_DZ: f->dz = c->value; break;
  case SP_NBINS_NULL: f->n_binsp = NULL; break;
  case SP_NBINS_MAX: f->n_bins_max = (size_t)c->value; break;
  case SP_CONTACTS_NULL: f->contactsp = NULL; break;
  case SP_CI_NULL: f->contacts.i = NULL; break;
  case SP_CJ_NULL: f->contacts.j = NULL; break;
  case SP_F_NULL: f->contacts.F_n = NULL; break;
  case SP_CI:
    f->ci[c->index] = c->value < 0 ? ADEM_PACKING_WALL : (size_t)c->value;
    break;
  case SP_CJ: f->cj[c->index] = (size_t)c->value; break;
  case SP_F: f->F[c->index] = c->value; break;
  case SP_ZHIST_NULL: f->Z_histp = NULL; break;
  case SP_INCLUDE_WALL: f->include_wall = (int)c->value; break;
  case SP_FSCALE: f->F_scale = c->value; break;
  case SP_NBINS_F: f->n_bins_f = (size_t)c->value; break;
  case SP_EDGES_NULL: f->edgesp = NULL; break;
  case SP_HIST_NULL: f->histp = NULL; break;
  case SP_EDGE: f->edges[c->index] = c->value; break;
  }
}

static adem_status call(fixture *f, call_kind kind, adem_error *err)
{
  adem_packing_coordination_stats cs;
  adem_packing_force_stats fs;
  switch (kind) {
  case CALL_PHI:
    return adem_packing_slab_volume_fraction(f->n, f->zp, f->rp, f->boxp,
                                             f->slabp, f->phip, err);
  case CALL_DEFAULT:
    return adem_packing_default_slab(f->n, f->zp, f->rp, f->boxp, f->r_ref,
                                     NULL, f->out_slabp, err);
  case CALL_PROFILE:
    return adem_packing_profile(f->n, f->zp, f->rp, f->boxp, f->dz, f->profp,
                                f->n_bins_max, f->n_binsp, NULL, err);
  case CALL_COORD:
    return adem_packing_coordination(f->n, f->zp, f->slabp, f->contactsp,
                                     f->Z_each, f->Z_histp, f->n_hist, &cs, err);
  case CALL_FORCE:
    return adem_packing_force_histogram(f->n, f->contactsp, f->include_wall,
                                        f->F_scale, f->edgesp, f->n_bins_f,
                                        f->histp, &fs, err);
  }
  return ADEM_OK;
}

/* The unspoiled fixture passes every function (so each case fails for its
   own reason only). */
START_TEST(test_fixture_valid)
{
  fixture f;
  adem_error err;
  int kind;
  for (kind = CALL_PHI; kind <= CALL_FORCE; kind++) {
    fixture_init(&f);
    ck_assert_msg(call(&f, (call_kind)kind, &err) == ADEM_OK, "call %d: %s",
                  kind, err.message);
    ck_assert_int_eq(err.status, ADEM_OK);
  }
  fixture_init(&f);
  ck_assert_int_eq(call(&f, CALL_PROFILE, NULL), ADEM_OK);
  ck_assert_uint_eq(f.n_bins, 15);
}
END_TEST

START_TEST(test_errors)
{
  const error_case *c = &error_cases[_i];
  fixture f;
  adem_error err;
  size_t k;
  fixture_init(&f);
  spoil(&f, c);
  ck_assert_int_eq(call(&f, c->call, &err), c->status);
  ck_assert_int_eq(err.status, c->status);
  if (c->prefix)
    ck_assert_msg(strncmp(err.message, c->message, strlen(c->message)) == 0,
                  "message \"%s\" does not start with \"%s\"", err.message,
                  c->message);
  else
    ck_assert_str_eq(err.message, c->message);
  /* NULL for err is allowed: same status. */
  fixture_init(&f);
  spoil(&f, c);
  ck_assert_int_eq(call(&f, c->call, NULL), c->status);

  /* Nothing written on failure, except what the header allows: the empty
     default slab writes its limits, and a short profile array n_bins. */
  ck_assert(f.phi == SENTINEL);
  if (!(c->call == CALL_DEFAULT && c->status == ADEM_EDOM && c->spoil == SP_RREF))
    ck_assert(f.out_slab.z_lo == SENTINEL && f.out_slab.z_hi == SENTINEL);
  if (c->spoil != SP_NBINS_MAX)
    ck_assert(f.n_bins == SENTINEL);
  for (k = 0; k < ARRAY_LEN(f.prof); k++)
    ck_assert(f.prof[k] == SENTINEL);
  for (k = 0; k < FX_N; k++)
    ck_assert(f.Z_each[k] == SENTINEL);
  for (k = 0; k < 4; k++)
    ck_assert(f.Z_hist[k] == SENTINEL);
  for (k = 0; k < 3; k++)
    ck_assert(f.hist[k] == SENTINEL);
}
END_TEST

static Suite *packing_suite(void)
{
  Suite *s = suite_create("packing");
  TCase *tc = tcase_create("volume");
  tcase_add_loop_test(tc, test_volume_whole_and_halves, 0,
                      (int)ARRAY_LEN(spheres_table));
  tcase_add_test(tc, test_volume_thin_caps);
  tcase_add_test(tc, test_volume_vs_quadrature);
  tcase_add_test(tc, test_volume_partition);
  tcase_add_test(tc, test_volume_domain);
  suite_add_tcase(s, tc);

  tc = tcase_create("phi");
  tcase_add_loop_test(tc, test_lattice_phi, 0, (int)ARRAY_LEN(lattices));
  tcase_add_loop_test(tc, test_lattice_profile, 0, (int)ARRAY_LEN(lattices));
  tcase_add_test(tc, test_profile_random_bed);
  tcase_add_test(tc, test_default_slab);
  suite_add_tcase(s, tc);

  tc = tcase_create("contacts");
  tcase_add_loop_test(tc, test_coordination_graph, 0,
                      (int)ARRAY_LEN(coordination_cases));
  tcase_add_test(tc, test_coordination_edge_cases);
  tcase_add_loop_test(tc, test_force_histogram, 0, (int)ARRAY_LEN(force_cases));
  suite_add_tcase(s, tc);

  tc = tcase_create("errors");
  tcase_add_test(tc, test_fixture_valid);
  tcase_add_loop_test(tc, test_errors, 0, (int)ARRAY_LEN(error_cases));
  suite_add_tcase(s, tc);
  return s;
}

ADEM_TEST_MAIN(packing_suite)
