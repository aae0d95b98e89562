/*
 * test_cells.c -- Check suite for the neighbour search (adem/cells.h).
 *
 * The linked-cell Verlet list is tested against the most naive search
 * there is (as SQLite tests its clever structures against simple ones): every
 * i < j, minimum image, the distance test written exactly as adem/cells.h
 * documents it.  The two must give the same list, entry for entry: no
 * naive pair missing, no extra pair, same order.  Since both decide with
 * the same strict '<' on the same floating-point expression, even pairs
 * exactly at the cutoff must agree.
 *
 * The configurations are random (GSL's MT19937, fixed seeds) and cover
 * what the grid could get wrong: dense and dilute packings, equal radii
 * and radii spread by a factor 3, spheres on, near and far beyond the
 * periodic faces, a column 300 radii tall, a stray sphere far above it,
 * a box much wider than the spheres, boxes only 1, 2 or 3 cells across,
 * and n = 0 and 1.  Then: the rebuild criterion at 0.49 and 0.51 skin,
 * the minimum image, reuse of one object across different systems, and
 * every validation error with a check that its message names the field.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <check.h>
#include <gsl/gsl_rng.h>

#include "adem/cells.h"
#include "testutil.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ------------------------------------------------------------------ */
/* A system of spheres and the naive search                            */
/* ------------------------------------------------------------------ */

typedef struct {
  size_t n;
  double *x, *y, *z, *r;
} spheres;

static spheres spheres_alloc(size_t n)
{
  spheres s;
  size_t bytes = (n > 0 ? n : 1) * sizeof(double);
  s.n = n;
  s.x = malloc(bytes);
  s.y = malloc(bytes);
  s.z = malloc(bytes);
  s.r = malloc(bytes);
  ck_assert(s.x && s.y && s.z && s.r);
  return s;
}

static void spheres_free(spheres *s)
{
  free(s->x);
  free(s->y);
  free(s->z);
  free(s->r);
}

/* The reference: all i < j, the test of adem/cells.h verbatim. */
static adem_cells_pair *naive_pairs(const adem_cells_def *def,
                                    const spheres *s, size_t *n_pairs)
{
  size_t cap = 64, count = 0, i, j;
  adem_cells_pair *p = malloc(cap * sizeof *p);
  ck_assert(p != NULL);
  for (i = 0; i < s->n; i++)
    for (j = i + 1; j < s->n; j++) {
      double d_x = s->x[j] - s->x[i];
      double d_y = s->y[j] - s->y[i];
      double d_z = s->z[j] - s->z[i];
      double c_ij = s->r[i] + s->r[j] + def->range + def->skin;
      d_x -= def->L_x * round(d_x / def->L_x);
      d_y -= def->L_y * round(d_y / def->L_y);
      if (d_x * d_x + d_y * d_y + d_z * d_z < c_ij * c_ij) {
        if (count == cap) {
          cap *= 2;
          p = realloc(p, cap * sizeof *p);
          ck_assert(p != NULL);
        }
        p[count].i = i;
        p[count].j = j;
        count++;
      }
    }
  *n_pairs = count;
  return p;
}

/*
 * Builds c for s and asserts that its list is the naive one, entry by
 * entry, reporting the first missing or extra pair.  Also checks that the
 * caller's arrays were not touched.  Returns the number of pairs.
 */
static size_t assert_matches_naive(adem_cells *c, const adem_cells_def *def,
                                   const spheres *s, const char *name)
{
  adem_error err;
  adem_status status;
  size_t n_naive, n_cells, a = 0, b = 0;
  const adem_cells_pair *got;
  adem_cells_pair *want = naive_pairs(def, s, &n_naive);
  spheres copy = spheres_alloc(s->n);

  memcpy(copy.x, s->x, s->n * sizeof(double));
  memcpy(copy.y, s->y, s->n * sizeof(double));
  memcpy(copy.z, s->z, s->n * sizeof(double));
  memcpy(copy.r, s->r, s->n * sizeof(double));

  status = adem_cells_build(c, s->n, s->x, s->y, s->z, s->r, &err);
  ck_assert_msg(status == ADEM_OK, "%s: build failed: %s", name, err.message);
  got = adem_cells_pairs(c, &n_cells);

  /* Merge the two sorted lists; any difference is a missing or extra pair. */
  while (a < n_cells || b < n_naive) {
    int cmp;
    if (a == n_cells)
      cmp = 1;
    else if (b == n_naive)
      cmp = -1;
    else if (got[a].i != want[b].i)
      cmp = got[a].i < want[b].i ? -1 : 1;
    else
      cmp = got[a].j < want[b].j ? -1 : got[a].j > want[b].j ? 1 : 0;
    ck_assert_msg(cmp != 1, "%s: naive pair (%lu, %lu) is missing",
                  name, (unsigned long)want[b].i, (unsigned long)want[b].j);
    ck_assert_msg(cmp != -1, "%s: extra pair (%lu, %lu)",
                  name, (unsigned long)got[a].i, (unsigned long)got[a].j);
    a++;
    b++;
  }
  ck_assert_uint_eq(n_cells, n_naive);
  for (a = 0; a < n_cells; a++) {
    ck_assert(got[a].i < got[a].j);
    if (a > 0)
      ck_assert_msg(got[a - 1].i < got[a].i ||
                    (got[a - 1].i == got[a].i && got[a - 1].j < got[a].j),
                    "%s: pair list not sorted at entry %lu",
                    name, (unsigned long)a);
  }

  ck_assert_msg(memcmp(copy.x, s->x, s->n * sizeof(double)) == 0 &&
                memcmp(copy.y, s->y, s->n * sizeof(double)) == 0 &&
                memcmp(copy.z, s->z, s->n * sizeof(double)) == 0 &&
                memcmp(copy.r, s->r, s->n * sizeof(double)) == 0,
                "%s: the build modified the caller's arrays", name);
  spheres_free(&copy);
  free(want);
  return n_naive;
}

/* ------------------------------------------------------------------ */
/* Random configurations                                               */
/* ------------------------------------------------------------------ */

/* Where the centres go. */
typedef enum {
  PLACE_BOX,     /* uniform in [0, L_x) x [0, L_y) x column */
  PLACE_FACES,   /* on, near and far beyond the periodic faces */
  PLACE_CLUSTER, /* a small cluster straddling the corner x = y = 0 */
  PLACE_STRAY    /* uniform, but sphere 0 is 1 m above the rest */
} placement;

typedef struct {
  const char *name;
  unsigned long seed;
  size_t n;
  double L_x, L_y;     /* m; if cells_x > 0, L_x = cells_x c_max instead */
  double cells_x, cells_y;
  double r_lo, r_hi;   /* radii uniform in [r_lo, r_hi], m */
  double height;       /* the centres' z range above z_min + r_hi, m;
                          if phi > 0 it is chosen for that volume fraction */
  double phi;
  double range, skin;  /* m */
  double z_min;        /* m */
  placement place;
  size_t min_pairs;    /* the case is pointless if it has fewer pairs */
} config_case;

#define R0 0.4385e-6   /* a high-entropy radius, m */
#define L0 20.3e-6     /* a high-entropy box period, m */

static const config_case config_cases[] = {
  /* name              seed   n     L_x  L_y  cx   cy   r_lo    r_hi      height       phi   range    skin    z_min     place         min */
  { "dense equal",      11, 2000, L0,  L0,  0,   0,   R0,     R0,       0,           0.5,  0,       0.1*R0, 0,        PLACE_BOX,     2000 },
  { "dense unequal",    12, 1500, L0,  L0,  0,   0,   R0,     3*R0,     0,           0.5,  3.7e-9,  0.1*R0, 0,        PLACE_BOX,     1500 },
  { "dilute equal",     13, 1000, L0,  L0,  0,   0,   R0,     R0,       0,           0.02, 0,       0.1*R0, 0,        PLACE_BOX,     10 },
  { "dilute unequal",   14, 1000, L0,  L0,  0,   0,   R0,     3*R0,     0,           0.02, 8.4e-9,  0.2*R0, -3.1e-6,  PLACE_BOX,     10 },
  { "periodic faces",   15,  900, L0,  1.3*L0, 0, 0,  R0,     2*R0,     6*R0,        0,    2.1e-9,  0.1*R0, 1.7e-6,   PLACE_FACES,   200 },
  { "tall column",      16, 1500, L0,  L0,  0,   0,   R0,     1.5*R0,   300*R0,      0,    8.4e-9,  0.1*R0, 0,        PLACE_BOX,     100 },
  { "stray sphere",     17,  400, L0,  L0,  0,   0,   R0,     R0,       20*R0,       0,    0,       0.1*R0, 0,        PLACE_STRAY,   50 },
  { "wide box",         18,  300, 1e-3, 0.7e-3, 0, 0, R0,     3*R0,     8*R0,        0,    0,       0.1*R0, 0,        PLACE_CLUSTER, 100 },
  { "1 x 1 cells",      19,   80, 0,   0,   2.0, 2.0, R0,     1.7*R0,   10*R0,       0,    5.3e-9,  0.1*R0, 0,        PLACE_FACES,   30 },
  { "2 x 2 cells",      20,  120, 0,   0,   2.5, 2.7, R0,     1.7*R0,   10*R0,       0,    5.3e-9,  0.1*R0, 0,        PLACE_FACES,   30 },
  { "3 x 3 cells",      21,  200, 0,   0,   3.5, 3.2, R0,     1.7*R0,   10*R0,       0,    5.3e-9,  0.1*R0, 0,        PLACE_FACES,   30 },
  { "1 x 3 cells",      22,  150, 0,   0,   2.0, 3.9, R0,     R0,       0,           0.4,  0,       0.1*R0, 0,        PLACE_BOX,     30 },
  { "2 x 1 cells tall", 23,  300, 0,   0,   2.3, 2.0, R0,     R0,       300*R0,      0,    0,       0.1*R0, 0,        PLACE_BOX,     5 },
  { "one sphere",       24,    1, L0,  L0,  0,   0,   R0,     R0,       0,           0,    0,       0.1*R0, 0,        PLACE_BOX,     0 },
  { "no spheres",       25,    0, L0,  L0,  0,   0,   R0,     R0,       0,           0,    0,       0.1*R0, 0,        PLACE_BOX,     0 },
};

#define N_CONFIG_CASES (sizeof config_cases / sizeof config_cases[0])

static adem_cells_def case_def(const config_case *k)
{
  adem_cells_def def = adem_cells_def_default();
  double c_max = 2 * k->r_hi + k->range + k->skin;
  def.L_x = k->cells_x > 0 ? k->cells_x * c_max : k->L_x;
  def.L_y = k->cells_y > 0 ? k->cells_y * c_max : k->L_y;
  def.z_min = k->z_min;
  def.range = k->range;
  def.skin = k->skin;
  return def;
}

/* A coordinate on, near or beyond the faces of [0, L): six kinds in turn. */
static double face_coordinate(gsl_rng *rng, double L, size_t kind)
{
  double u = gsl_rng_uniform(rng);
  switch (kind % 6) {
  case 0: return 1e-3 * L * u;                      /* just inside 0 */
  case 1: return L * (1 - 1e-3 * u);                /* just inside L */
  case 2: return -2 * L * u;                        /* negative, to -2 L */
  case 3: return L * (1 + 2 * u);                   /* beyond L, to 3 L */
  case 4: return u < 0.3 ? 0 : u < 0.6 ? L : -1e-17 * L;  /* on a face */
  default: return L * u;                            /* anywhere in the box */
  }
}

static spheres make_spheres(const config_case *k, const adem_cells_def *def)
{
  spheres s = spheres_alloc(k->n);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double height = k->height, mean_r3, z0;
  size_t i;

  gsl_rng_set(rng, k->seed);
  if (k->phi > 0) {
    /* phi = n (4/3) pi <r^3> / (L_x L_y height), <r^3> for r uniform. */
    mean_r3 = (pow(k->r_hi, 4) - pow(k->r_lo, 4)) / 4;
    mean_r3 = k->r_hi > k->r_lo ? mean_r3 / (k->r_hi - k->r_lo)
                                : pow(k->r_lo, 3);
    height = (double)k->n * (4.0 / 3.0) * M_PI * mean_r3 /
             (k->phi * def->L_x * def->L_y);
  }
  z0 = def->z_min + k->r_hi;
  for (i = 0; i < k->n; i++) {
    s.r[i] = k->r_lo + (k->r_hi - k->r_lo) * gsl_rng_uniform(rng);
    s.z[i] = z0 + height * gsl_rng_uniform(rng);
    switch (k->place) {
    case PLACE_BOX:
    case PLACE_STRAY:
      s.x[i] = def->L_x * gsl_rng_uniform(rng);
      s.y[i] = def->L_y * gsl_rng_uniform(rng);
      break;
    case PLACE_FACES:
      s.x[i] = face_coordinate(rng, def->L_x, i);
      s.y[i] = face_coordinate(rng, def->L_y, i / 6 + i);
      break;
    case PLACE_CLUSTER:
      /* Within 10 radii of the corner, on either side of both faces. */
      s.x[i] = 20 * R0 * (gsl_rng_uniform(rng) - 0.5);
      s.y[i] = 20 * R0 * (gsl_rng_uniform(rng) - 0.5);
      break;
    }
  }
  if (k->place == PLACE_STRAY && k->n > 0)
    s.z[0] = def->z_min + 1.0;
  gsl_rng_free(rng);
  return s;
}

/* The linked-cell list equals the naive list on every configuration. */
START_TEST(test_matches_naive)
{
  const config_case *k = &config_cases[_i];
  adem_cells_def def = case_def(k);
  spheres s = make_spheres(k, &def);
  adem_error err;
  adem_cells *c = adem_cells_alloc(&def, &err);
  size_t n_pairs;

  ck_assert_msg(c != NULL, "%s: %s", k->name, err.message);
  n_pairs = assert_matches_naive(c, &def, &s, k->name);
  ck_assert_msg(n_pairs >= k->min_pairs, "%s: only %lu pairs, want >= %lu",
                k->name, (unsigned long)n_pairs, (unsigned long)k->min_pairs);
  ck_assert_uint_eq(adem_cells_build_count(c), 1);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, s.n, s.x, s.y, s.z), 0);
  adem_cells_free(c);
  spheres_free(&s);
}
END_TEST

/*
 * Spheres exactly at the cutoff and just inside it, along z and across
 * the periodic faces.  Dyadic values make the cutoff and the separations
 * exact, so the strict '<' must exclude the pairs exactly at c_ij.
 */
START_TEST(test_cutoff_boundary)
{
  const double r = ldexp(1, -20);        /* 9.54e-7 m */
  adem_cells_def def = adem_cells_def_default();
  double c_ij, L;
  spheres s = spheres_alloc(8);
  adem_cells *c;
  const adem_cells_pair *p;
  size_t n_pairs, k;

  def.range = ldexp(1, -27);
  def.skin = ldexp(1, -23);
  c_ij = r + r + def.range + def.skin;   /* exact: bits 2^-19 ... 2^-27 */
  L = def.L_x = def.L_y = ldexp(21, -20);
  def.z_min = 0;
  for (k = 0; k < 8; k++) {
    s.r[k] = r;
    s.x[k] = s.y[k] = ldexp(5, -20);
  }
  /* 0-1: exactly c_ij apart in z, not a pair. */
  s.z[0] = ldexp(1, -16);
  s.z[1] = s.z[0] + c_ij;
  /* 2-3: one ulp closer than c_ij in z, a pair (z[2] = 0 keeps it exact). */
  s.z[2] = 0;
  s.z[3] = nextafter(c_ij, 0);
  /* 4-5: exactly c_ij apart across the face x = 0: 4 at 0.25 c_ij, 5 at
     L - 0.75 c_ij.  Not a pair. */
  s.z[4] = s.z[5] = ldexp(1, -15);
  s.x[4] = 0.25 * c_ij;
  s.x[5] = L - 0.75 * c_ij;
  /* 6-7: across y = L, 6 beyond L, a relative 2^-40 inside c_ij: a pair. */
  s.z[6] = s.z[7] = ldexp(3, -16);
  s.y[6] = L + 0.25 * c_ij;
  s.y[7] = s.y[6] - (c_ij - ldexp(c_ij, -40));

  c = adem_cells_alloc(&def, NULL);
  ck_assert_ptr_nonnull(c);
  assert_matches_naive(c, &def, &s, "cutoff boundary");
  p = adem_cells_pairs(c, &n_pairs);
  ck_assert_uint_eq(n_pairs, 2);
  ck_assert_uint_eq(p[0].i, 2);
  ck_assert_uint_eq(p[0].j, 3);
  ck_assert_uint_eq(p[1].i, 6);
  ck_assert_uint_eq(p[1].j, 7);
  adem_cells_free(c);
  spheres_free(&s);
}
END_TEST

/*
 * One object reused for systems of very different size and shape (the
 * positions of the cases above, all put in one box) gives, each time, the
 * naive list, and bit for bit the list of a fresh object: the result
 * depends on the input alone, not on the history of the work space.
 */
START_TEST(test_reuse_and_determinism)
{
  /* tall, dense, tall in few cells, one, dense unequal, none, cluster ... */
  static const size_t order[] = { 5, 0, 12, 13, 1, 14, 7, 6, 0 };
  adem_cells_def def = case_def(&config_cases[0]);
  adem_cells *reused = adem_cells_alloc(&def, NULL);
  size_t k;

  ck_assert_ptr_nonnull(reused);
  for (k = 0; k < sizeof order / sizeof order[0]; k++) {
    const config_case *kase = &config_cases[order[k]];
    spheres s = make_spheres(kase, &def);
    adem_cells *fresh = adem_cells_alloc(&def, NULL);
    const adem_cells_pair *p_reused, *p_fresh;
    size_t n_reused, n_fresh;

    assert_matches_naive(reused, &def, &s, kase->name);
    ck_assert_ptr_nonnull(fresh);
    ck_assert_int_eq(adem_cells_build(fresh, s.n, s.x, s.y, s.z, s.r, NULL),
                     ADEM_OK);
    p_reused = adem_cells_pairs(reused, &n_reused);
    p_fresh = adem_cells_pairs(fresh, &n_fresh);
    ck_assert_uint_eq(n_reused, n_fresh);
    ck_assert(n_fresh == 0 ||
              memcmp(p_reused, p_fresh, n_fresh * sizeof *p_fresh) == 0);
    adem_cells_free(fresh);
    spheres_free(&s);
  }
  ck_assert_uint_eq(adem_cells_build_count(reused),
                    sizeof order / sizeof order[0]);
  adem_cells_free(reused);
}
END_TEST

/* ------------------------------------------------------------------ */
/* The rebuild criterion                                               */
/* ------------------------------------------------------------------ */

typedef struct {
  const char *name;
  double x0, y0, z0;    /* start of the moved sphere, in units of L (x, y)
                           and of skin above z = 5 r (z) */
  double move[3];       /* its displacement, in units of skin */
  int wrap;             /* 1: the caller wraps x, y back into [0, L) */
  int want;             /* expected adem_cells_needs_rebuild() */
} rebuild_case;

static const rebuild_case rebuild_cases[] = {
  { "0.49 skin in x",               0.37, 0.61, 0, { 0.49, 0, 0 },       0, 0 },
  { "0.51 skin in x",               0.37, 0.61, 0, { 0.51, 0, 0 },       0, 1 },
  { "0.49 skin in -z",              0.37, 0.61, 0, { 0, 0, -0.49 },      0, 0 },
  { "0.51 skin in +z",              0.37, 0.61, 0, { 0, 0, 0.51 },       0, 1 },
  { "0.49 skin diagonally",         0.37, 0.61, 0, { 0.2829, -0.2829, 0.2829 }, 0, 0 },
  { "0.51 skin diagonally",         0.37, 0.61, 0, { 0.2945, 0.2945, -0.2945 }, 0, 1 },
  { "tiny step across x = L",       1 - 1e-9, 0.61, 0, { 2e-3, 0, 0 },  0, 0 },
  { "tiny step across x = L, wrapped", 1 - 1e-9, 0.61, 0, { 2e-3, 0, 0 }, 1, 0 },
  { "tiny step across y = 0, wrapped", 0.37, 1e-9, 0, { 0, -2e-3, 0 },  1, 0 },
  { "0.49 skin across y = 0, wrapped", 0.37, 1e-9, 0, { 0, -0.49, 0 },  1, 0 },
  { "0.51 skin across x = 0, wrapped", 1e-9, 0.61, 0, { -0.51, 0, 0 },  1, 1 },
  { "no move",                      0.37, 0.61, 0, { 0, 0, 0 },          0, 0 },
};

#define N_REBUILD_CASES (sizeof rebuild_cases / sizeof rebuild_cases[0])

START_TEST(test_needs_rebuild)
{
  const rebuild_case *k = &rebuild_cases[_i];
  const size_t n = 3, moved = 1;
  adem_cells_def def = adem_cells_def_default();
  double x[3], y[3], z[3], r[3];
  size_t m;
  adem_cells *c;

  def.L_x = L0;
  def.L_y = 1.17 * L0;
  def.skin = 2.385e-8;
  for (m = 0; m < n; m++) {
    r[m] = R0;
    x[m] = (0.1 + 0.3 * (double)m) * def.L_x;
    y[m] = (0.2 + 0.25 * (double)m) * def.L_y;
    z[m] = (5 + 3 * (double)m) * R0;
  }
  x[moved] = k->x0 * def.L_x;
  y[moved] = k->y0 * def.L_y;
  z[moved] = 5 * R0 + k->z0 * def.skin;

  c = adem_cells_alloc(&def, NULL);
  ck_assert_ptr_nonnull(c);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, n, x, y, z), 1);
  ck_assert_int_eq(adem_cells_build(c, n, x, y, z, r, NULL), ADEM_OK);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, n, x, y, z), 0);

  x[moved] += k->move[0] * def.skin;
  y[moved] += k->move[1] * def.skin;
  z[moved] += k->move[2] * def.skin;
  if (k->wrap) {
    x[moved] -= def.L_x * floor(x[moved] / def.L_x);
    y[moved] -= def.L_y * floor(y[moved] / def.L_y);
  }
  ck_assert_msg(adem_cells_needs_rebuild(c, n, x, y, z) == k->want,
                "%s: needs_rebuild = %d, want %d", k->name,
                adem_cells_needs_rebuild(c, n, x, y, z), k->want);
  /* the list form: the same answer for a list holding the moved sphere,
     0 for one without it (the caller vouches that the others are still),
     1 for an index out of range */
  {
    const size_t with[2] = { 0, moved }, without[2] = { 0, 2 }, bad[1] = { 3 };
    ck_assert_int_eq(adem_cells_needs_rebuild_list(c, n, with, 2, x, y, z), k->want);
    ck_assert_int_eq(adem_cells_needs_rebuild_list(c, n, without, 2, x, y, z), 0);
    ck_assert_int_eq(adem_cells_needs_rebuild_list(c, n, bad, 1, x, y, z), 1);
    ck_assert_int_eq(adem_cells_needs_rebuild_list(c, n + 1, with, 2, x, y, z), 1);
  }
  adem_cells_free(c);
}
END_TEST

/* A change of n, a NaN, or a failed build all ask for a rebuild. */
START_TEST(test_needs_rebuild_other_causes)
{
  adem_cells_def def = adem_cells_def_default();
  double x[3] = { 1.1e-6, 7.3e-6, 13.9e-6 };
  double y[3] = { 2.9e-6, 11.3e-6, 5.5e-6 };
  double z[3] = { 1.2e-6, 3.4e-6, 8.8e-6 };
  double r[3] = { R0, R0, R0 };
  double nan_x[3];
  adem_cells *c = adem_cells_alloc(&def, NULL);
  size_t n_pairs = 99;

  ck_assert_ptr_nonnull(c);
  ck_assert_ptr_null(adem_cells_pairs(c, &n_pairs));
  ck_assert_uint_eq(n_pairs, 0);
  ck_assert_int_eq(adem_cells_build(c, 3, x, y, z, r, NULL), ADEM_OK);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, 3, x, y, z), 0);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, 2, x, y, z), 1);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, 0, NULL, NULL, NULL), 1);
  memcpy(nan_x, x, sizeof x);
  nan_x[2] = NAN;
  ck_assert_int_eq(adem_cells_needs_rebuild(c, 3, nan_x, y, z), 1);

  /* A failed build discards the list. */
  ck_assert_int_eq(adem_cells_build(c, 3, nan_x, y, z, r, NULL), ADEM_EINVAL);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, 3, x, y, z), 1);
  ck_assert_ptr_null(adem_cells_pairs(c, &n_pairs));
  ck_assert_uint_eq(n_pairs, 0);
  ck_assert_uint_eq(adem_cells_build_count(c), 1);

  /* n = 0 builds and then needs no rebuild for n = 0. */
  ck_assert_int_eq(adem_cells_build(c, 0, NULL, NULL, NULL, NULL, NULL), ADEM_OK);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, 0, NULL, NULL, NULL), 0);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, 3, x, y, z), 1);
  ck_assert_uint_eq(adem_cells_build_count(c), 2);
  adem_cells_free(c);

  /* NULL objects. */
  ck_assert_int_eq(adem_cells_needs_rebuild(NULL, 3, x, y, z), 1);
  ck_assert_uint_eq(adem_cells_build_count(NULL), 0);
  ck_assert_ptr_null(adem_cells_pairs(NULL, &n_pairs));
  adem_cells_free(NULL);
}
END_TEST

/* ------------------------------------------------------------------ */
/* Minimum image                                                       */
/* ------------------------------------------------------------------ */

typedef struct {
  double d[3];       /* in units of (L_x, L_y, L_x) */
  double want[3];
} image_case;

static const image_case image_cases[] = {
  { { 0.13, -0.27, 5.1 },   { 0.13, -0.27, 5.1 } },
  { { 0.61, -0.73, -2.2 },  { -0.39, 0.27, -2.2 } },
  { { 2.31, -3.94, 0 },     { 0.31, 0.06, 0 } },
  { { -0.999, 0.999, 300 }, { 0.001, -0.001, 300 } },
  { { 0.49, -0.49, 0.49 },  { 0.49, -0.49, 0.49 } },
};

START_TEST(test_min_image)
{
  const image_case *k = &image_cases[_i];
  adem_cells_def def = adem_cells_def_default();
  adem_cells *c;
  double d[3], want[3];
  int a;

  def.L_x = L0;
  def.L_y = 1.37 * L0;
  c = adem_cells_alloc(&def, NULL);
  ck_assert_ptr_nonnull(c);
  d[0] = k->d[0] * def.L_x;
  d[1] = k->d[1] * def.L_y;
  d[2] = k->d[2] * def.L_x;
  want[0] = k->want[0] * def.L_x;
  want[1] = k->want[1] * def.L_y;
  want[2] = k->want[2] * def.L_x;
  adem_cells_min_image(c, d);
  for (a = 0; a < 3; a++)
    ck_assert_rel_to(d[a], want[a], 1e-12, def.L_x);
  ck_assert(fabs(d[0]) <= def.L_x / 2 && fabs(d[1]) <= def.L_y / 2);
  ck_assert(d[2] == want[2]);  /* z untouched, bit for bit */
  adem_cells_free(c);
}
END_TEST

/* ------------------------------------------------------------------ */
/* Validation                                                          */
/* ------------------------------------------------------------------ */

typedef struct {
  const char *field;    /* what the message must name */
  size_t which;         /* 0 L_x, 1 L_y, 2 z_min, 3 range, 4 skin */
  double value;
} def_error_case;

static const def_error_case def_error_cases[] = {
  { "L_x", 0, 0 },      { "L_x", 0, -20.3e-6 }, { "L_x", 0, NAN },
  { "L_x", 0, INFINITY },
  { "L_y", 1, 0 },      { "L_y", 1, -1e-6 },    { "L_y", 1, NAN },
  { "L_y", 1, INFINITY },
  { "z_min", 2, NAN },  { "z_min", 2, INFINITY }, { "z_min", 2, -INFINITY },
  { "range", 3, -8.4e-9 }, { "range", 3, NAN }, { "range", 3, INFINITY },
  { "skin", 4, 0 },     { "skin", 4, -2.385e-8 }, { "skin", 4, NAN },
  { "skin", 4, INFINITY },
};

#define N_DEF_ERROR_CASES (sizeof def_error_cases / sizeof def_error_cases[0])

START_TEST(test_def_errors)
{
  const def_error_case *k = &def_error_cases[_i];
  adem_cells_def def = adem_cells_def_default();
  double *fields[5];
  adem_error err;
  char field[32];

  fields[0] = &def.L_x;
  fields[1] = &def.L_y;
  fields[2] = &def.z_min;
  fields[3] = &def.range;
  fields[4] = &def.skin;
  *fields[k->which] = k->value;
  ck_assert_int_eq(adem_cells_def_validate(&def, &err), ADEM_EINVAL);
  ck_assert_ptr_null(adem_cells_alloc(&def, &err));
  ck_assert_int_eq(err.status, ADEM_EINVAL);
  snprintf(field, sizeof field, "cells.%s = ", k->field);
  ck_assert_msg(strstr(err.message, field) != NULL,
                "message \"%s\" does not name %s", err.message, k->field);
  ck_assert_msg(strstr(err.message, k->field[0] == 'z' ? "finite" : "> 0") ||
                strstr(err.message, ">= 0"),
                "message \"%s\" does not give the range", err.message);
}
END_TEST

START_TEST(test_def_default_and_null)
{
  adem_cells_def def = adem_cells_def_default();
  adem_error err;
  adem_cells *c;

  ck_assert_int_eq(adem_cells_def_validate(&def, &err), ADEM_OK);
  ck_assert_int_eq(err.status, ADEM_OK);
  ck_assert_rel(def.L_x, 20e-6, 1e-15);
  ck_assert_rel(def.L_y, 20e-6, 1e-15);
  ck_assert(def.z_min == 0 && def.range == 0);
  ck_assert_rel(def.skin, 1e-7, 1e-15);
  c = adem_cells_alloc(&def, &err);
  ck_assert_ptr_nonnull(c);
  adem_cells_free(c);

  ck_assert_ptr_null(adem_cells_alloc(NULL, &err));
  ck_assert_int_eq(err.status, ADEM_EINVAL);
  ck_assert_int_eq(adem_cells_def_validate(NULL, NULL), ADEM_EINVAL);
  ck_assert_int_eq(adem_cells_build(NULL, 0, NULL, NULL, NULL, NULL, &err),
                   ADEM_EINVAL);
}
END_TEST

/* Which input a build error case spoils. */
typedef enum {
  SPOIL_X, SPOIL_Y, SPOIL_Z, SPOIL_R, SPOIL_NULL_X, SPOIL_NULL_R,
  SPOIL_BOX_X, SPOIL_BOX_Y
} spoil;

typedef struct {
  spoil what;
  double value;
  const char *names;    /* what the message must contain */
} build_error_case;

static const build_error_case build_error_cases[] = {
  { SPOIL_X, NAN,       "x[2] = " },
  { SPOIL_X, INFINITY,  "x[2] = " },
  { SPOIL_Y, -INFINITY, "y[2] = " },
  { SPOIL_Y, NAN,       "y[2] = " },
  { SPOIL_Z, NAN,       "z[2] = " },
  { SPOIL_Z, INFINITY,  "z[2] = " },
  { SPOIL_Z, -7.3e-9,   "z_min" },    /* below the wall at z_min = 0 */
  { SPOIL_R, 0,         "r[2] = " },
  { SPOIL_R, -R0,       "r[2] = " },
  { SPOIL_R, NAN,       "r[2] = " },
  { SPOIL_R, INFINITY,  "r[2] = " },
  { SPOIL_NULL_X, 0,    "x is NULL" },
  { SPOIL_NULL_R, 0,    "r is NULL" },
  { SPOIL_BOX_X, 0,     "cells.L_x = " },
  { SPOIL_BOX_Y, 0,     "cells.L_y = " },
};

#define N_BUILD_ERROR_CASES (sizeof build_error_cases / sizeof build_error_cases[0])

START_TEST(test_build_errors)
{
  const build_error_case *k = &build_error_cases[_i];
  adem_cells_def def = adem_cells_def_default();
  double x[4] = { 1.1e-6, 7.3e-6, 13.9e-6, 17.7e-6 };
  double y[4] = { 2.9e-6, 11.3e-6, 5.5e-6, 19.1e-6 };
  double z[4] = { 1.2e-6, 3.4e-6, 8.8e-6, 2.2e-6 };
  double r[4] = { R0, 1.3 * R0, 0.7 * R0, R0 };
  const double *px = x, *pr = r;
  adem_cells *c;
  adem_error err;

  /* For the box cases: the box just too narrow for sphere 2, made the
     largest (c_max = 2 r[2] + range + skin with r[2] = 2.385e-6). */
  if (k->what == SPOIL_BOX_X || k->what == SPOIL_BOX_Y) {
    double c_max = 2 * 2.385e-6 + def.range + def.skin;
    double *L = k->what == SPOIL_BOX_X ? &def.L_x : &def.L_y;
    *L = 2 * c_max * (1 - 1e-9);
    r[2] = 2.385e-6;
  }
  c = adem_cells_alloc(&def, NULL);
  ck_assert_ptr_nonnull(c);
  switch (k->what) {
  case SPOIL_X: x[2] = k->value; break;
  case SPOIL_Y: y[2] = k->value; break;
  case SPOIL_Z: z[2] = k->value; break;
  case SPOIL_R: r[2] = k->value; break;
  case SPOIL_NULL_X: px = NULL; break;
  case SPOIL_NULL_R: pr = NULL; break;
  case SPOIL_BOX_X: case SPOIL_BOX_Y: break;
  }
  ck_assert_int_eq(adem_cells_build(c, 4, px, y, z, pr, &err), ADEM_EINVAL);
  ck_assert_int_eq(err.status, ADEM_EINVAL);
  ck_assert_msg(strstr(err.message, k->names) != NULL,
                "message \"%s\" does not contain \"%s\"", err.message,
                k->names);
  ck_assert_uint_eq(adem_cells_build_count(c), 0);
  adem_cells_free(c);
}
END_TEST

/* The box condition is L >= 2 c_max, equality allowed. */
START_TEST(test_box_at_limit)
{
  adem_cells_def def = adem_cells_def_default();
  double x[2] = { 0.1e-6, 9.7e-6 }, y[2] = { 0.3e-6, 0.3e-6 };
  double z[2] = { 3.1e-6, 3.1e-6 }, r[2] = { 2.385e-6, 2.385e-6 };
  adem_cells *c;

  def.L_x = def.L_y = 2 * (2 * 2.385e-6 + def.range + def.skin);
  c = adem_cells_alloc(&def, NULL);
  ck_assert_ptr_nonnull(c);
  ck_assert_int_eq(adem_cells_build(c, 2, x, y, z, r, NULL), ADEM_OK);
  adem_cells_free(c);
}
END_TEST

/* ------------------------------------------------------------------ */
/* adem_cells_update()                                                 */
/* ------------------------------------------------------------------ */

/* c's pair list equals ref's, entry for entry. */
static void assert_same_pairs(const adem_cells *c, const adem_cells *ref,
                              const char *name, int round)
{
  size_t n_c, n_ref, k;
  const adem_cells_pair *got = adem_cells_pairs(c, &n_c);
  const adem_cells_pair *want = adem_cells_pairs(ref, &n_ref);
  ck_assert_msg(n_c == n_ref, "%s, round %d: %lu pairs updated, %lu built", name,
                round, (unsigned long)n_c, (unsigned long)n_ref);
  for (k = 0; k < n_c; k++)
    ck_assert_msg(got[k].i == want[k].i && got[k].j == want[k].j,
                  "%s, round %d: pair %lu is (%lu, %lu) updated, (%lu, %lu) built",
                  name, round, (unsigned long)k, (unsigned long)got[k].i,
                  (unsigned long)got[k].j, (unsigned long)want[k].i,
                  (unsigned long)want[k].j);
}

/*
 * On every configuration, rounds of moves: a share of the spheres (none,
 * 1 %, 20 %, then 60 %, which is past the fallback to a whole build)
 * moves by up to two radii in each direction, across the periodic faces
 * too; one round also changes a radius and adds three spheres.  After
 * each round adem_cells_update() on one object must give exactly the list
 * adem_cells_build() gives on another, and must have searched only around
 * the moved spheres (update_count) except where it falls back.
 */
START_TEST(test_update_matches_build)
{
  static const double share[] = { 0, 0.01, 0.2, 0.01, 0.6, 0.05 };
  const config_case *k = &config_cases[_i];
  adem_cells_def def = case_def(k);
  spheres s = make_spheres(k, &def);
  size_t n = s.n, cap = s.n + 3, i;
  double *x = malloc(cap * sizeof *x), *y = malloc(cap * sizeof *y),
         *z = malloc(cap * sizeof *z), *r = malloc(cap * sizeof *r);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  adem_error err;
  adem_cells *c = adem_cells_alloc(&def, &err), *ref = adem_cells_alloc(&def, &err);
  int round;

  ck_assert(x && y && z && r && rng && c && ref);
  gsl_rng_set(rng, 1000 + k->seed);
  memcpy(x, s.x, n * sizeof *x);
  memcpy(y, s.y, n * sizeof *y);
  memcpy(z, s.z, n * sizeof *z);
  memcpy(r, s.r, n * sizeof *r);
  ck_assert_int_eq(adem_cells_update(c, n, x, y, z, r, &err), ADEM_OK);   /* a first build */
  ck_assert_uint_eq(adem_cells_update_count(c), 0);
  for (round = 0; round < (int)(sizeof share / sizeof share[0]); round++) {
    size_t before = adem_cells_update_count(c), moved = 0;
    for (i = 0; i < n; i++) {
      if (!(gsl_rng_uniform(rng) < share[round]))
        continue;
      x[i] += 2 * k->r_hi * (2 * gsl_rng_uniform(rng) - 1);
      y[i] += 2 * k->r_hi * (2 * gsl_rng_uniform(rng) - 1);
      z[i] += 2 * k->r_hi * gsl_rng_uniform(rng);   /* up: stays above z_min */
      moved++;
    }
    if (round == 3 && n > 0) {
      r[n / 2] = k->r_lo + (k->r_hi - k->r_lo) * 0.25;   /* a radius changes */
      moved++;
      for (i = n; i < cap; i++) {                       /* three spheres added */
        x[i] = def.L_x * gsl_rng_uniform(rng);
        y[i] = def.L_y * gsl_rng_uniform(rng);
        z[i] = z[i - 1] + 0.5 * k->r_lo;
        r[i] = k->r_lo;
      }
      moved += cap - n;
      n = cap;
    }
    ck_assert_msg(adem_cells_update(c, n, x, y, z, r, &err) == ADEM_OK,
                  "%s, round %d: %s", k->name, round, err.message);
    ck_assert_int_eq(adem_cells_build(ref, n, x, y, z, r, &err), ADEM_OK);
    assert_same_pairs(c, ref, k->name, round);
    ck_assert_int_eq(adem_cells_needs_rebuild(c, n, x, y, z), 0);
    ck_assert_msg(adem_cells_update_count(c) == before + (n > 0 && 2 * moved <= n),
                  "%s, round %d: %lu of %lu moved, update_count %lu -> %lu", k->name,
                  round, (unsigned long)moved, (unsigned long)n,
                  (unsigned long)before, (unsigned long)adem_cells_update_count(c));
  }
  /* Fewer spheres than the last build: a whole build, the same list. */
  if (n > 1) {
    size_t before = adem_cells_update_count(c);
    ck_assert_int_eq(adem_cells_update(c, n - 1, x, y, z, r, &err), ADEM_OK);
    ck_assert_int_eq(adem_cells_build(ref, n - 1, x, y, z, r, &err), ADEM_OK);
    assert_same_pairs(c, ref, k->name, -1);
    ck_assert_uint_eq(adem_cells_update_count(c), before);
  }
  gsl_rng_free(rng);
  adem_cells_free(c);
  adem_cells_free(ref);
  free(x);
  free(y);
  free(z);
  free(r);
  spheres_free(&s);
}
END_TEST

/* A moved sphere with a bad coordinate fails the update as it fails a
   build, naming it; no list is left, and the next update is a whole build. */
START_TEST(test_update_errors)
{
  const config_case *k = &config_cases[0];
  adem_cells_def def = case_def(k);
  spheres s = make_spheres(k, &def);
  adem_error err;
  adem_cells *c = adem_cells_alloc(&def, &err);
  size_t n_pairs, before;
  double keep = s.z[7];

  ck_assert_ptr_nonnull(c);
  ck_assert_int_eq(adem_cells_update(NULL, s.n, s.x, s.y, s.z, s.r, &err), ADEM_EINVAL);
  ck_assert_ptr_nonnull(strstr(err.message, "cells is NULL"));
  ck_assert_int_eq(adem_cells_build(c, s.n, s.x, s.y, s.z, s.r, &err), ADEM_OK);
  s.z[7] = NAN;
  ck_assert_int_eq(adem_cells_update(c, s.n, s.x, s.y, s.z, s.r, &err), ADEM_EINVAL);
  ck_assert_str_eq(err.field, "z[7]");
  ck_assert_ptr_null(adem_cells_pairs(c, &n_pairs));
  ck_assert_uint_eq(n_pairs, 0);
  ck_assert_int_eq(adem_cells_needs_rebuild(c, s.n, s.x, s.y, s.z), 1);
  s.z[7] = def.z_min - 1e-9;
  ck_assert_int_eq(adem_cells_update(c, s.n, s.x, s.y, s.z, s.r, &err), ADEM_EINVAL);
  ck_assert_str_eq(err.field, "z[7]");
  s.z[7] = keep;
  before = adem_cells_update_count(c);
  ck_assert_int_eq(adem_cells_update(c, s.n, s.x, s.y, s.z, s.r, &err), ADEM_OK);
  ck_assert_uint_eq(adem_cells_update_count(c), before);   /* a whole build */
  ck_assert_uint_ge(adem_cells_pairs(c, &n_pairs) != NULL ? n_pairs : 0, k->min_pairs);
  adem_cells_free(c);
  spheres_free(&s);
}
END_TEST

static Suite *cells_suite(void)
{
  Suite *s = suite_create("cells");
  TCase *tc;

  tc = tcase_create("naive");
  tcase_add_loop_test(tc, test_matches_naive, 0, (int)N_CONFIG_CASES);
  tcase_add_test(tc, test_cutoff_boundary);
  tcase_add_test(tc, test_reuse_and_determinism);
  suite_add_tcase(s, tc);

  tc = tcase_create("update");
  tcase_add_loop_test(tc, test_update_matches_build, 0, (int)N_CONFIG_CASES);
  tcase_add_test(tc, test_update_errors);
  suite_add_tcase(s, tc);

  tc = tcase_create("rebuild");
  tcase_add_loop_test(tc, test_needs_rebuild, 0, (int)N_REBUILD_CASES);
  tcase_add_test(tc, test_needs_rebuild_other_causes);
  suite_add_tcase(s, tc);

  tc = tcase_create("min_image");
  tcase_add_loop_test(tc, test_min_image, 0,
                      (int)(sizeof image_cases / sizeof image_cases[0]));
  suite_add_tcase(s, tc);

  tc = tcase_create("errors");
  tcase_add_loop_test(tc, test_def_errors, 0, (int)N_DEF_ERROR_CASES);
  tcase_add_test(tc, test_def_default_and_null);
  tcase_add_loop_test(tc, test_build_errors, 0, (int)N_BUILD_ERROR_CASES);
  tcase_add_test(tc, test_box_at_limit);
  suite_add_tcase(s, tc);

  return s;
}

ADEM_TEST_MAIN(cells_suite)
