/*
 * cells.c -- neighbour search: linked cells and a sorted Verlet pair list.
 *
 * What the pair list is and why skin/2 bounds the moves between builds is
 * explained in adem/cells.h; this file explains how the list is found.
 *
 * The grid.  With c_max = 2 r_max + range + skin, the largest cutoff of any
 * pair, the box is cut into n_x * n_y * n_z cells, each at least c_max wide
 * in every direction.  Two spheres closer than c_max then sit in the same
 * or in adjacent cells (periodically adjacent in x and y), so each sphere
 * need only look at the 27 cells around its own.
 *
 *   x, y:  n_x = floor(L_x / h) cells of width w_x = L_x / n_x >= h,
 *          h = c_max (1 + CELL_MARGIN); likewise y.  Coordinates are wrapped
 *          into [0, L) with fmod(), which is exact.
 *   z:     the layers follow the particles: layer 0 starts at the lowest
 *          centre z_lo, n_z = floor((z_hi - z_lo) / h) + 1 layers of height
 *          w_z = h.  The top layer also takes anything above it (only
 *          rounding can put a centre there), which is safe: spheres in
 *          layers a and b >= a + 2 are still more than w_z apart.
 *
 * CELL_MARGIN makes cells slightly wider than c_max so that rounding in
 * the binning (relative errors of a few 1e-16 of a coordinate) can never
 * put two spheres that are within c_max of each other two cells apart.
 *
 * A stray sphere far above the column would ask for a huge number of
 * empty layers; a box much wider than c_max with few spheres likewise.  So
 * the number of cells is capped at CELLS_PER_PARTICLE * n + CELLS_MIN by
 * halving the largest of n_x, n_y, n_z until the cap holds; the cells then
 * grow wider, which keeps every pair (cells must be *at least* c_max wide)
 * and costs only speed.  In adem's columns (doc/model.md §8: about one sphere
 * per cell and at most 4 L of height) the cap never binds.
 *
 * Few cells across.  With n_x >= 3 the neighbours of column k_x are
 * k_x - 1, k_x, k_x + 1 (mod n_x), three different columns.  With n_x = 2
 * the two "neighbours" k_x - 1 and k_x + 1 are the same column, and with
 * n_x = 1 all three are; each is visited once (neighbour_columns()), so no
 * pair is counted twice.  The minimum-image condition L >= 2 c_max checked
 * at build makes the pair distance unique (adem/cells.h), so visiting a
 * column once is enough even when a neighbour lies on "both sides".
 *
 * The build, O(n):
 *   1. validate the input and find r_max, z_lo, z_hi;
 *   2. size the grid; bin every sphere; counting-sort the indices by cell
 *      (stable, so each cell lists its spheres in increasing index);
 *   3. for i = 0, 1, ..., n-1, collect every j > i in the neighbouring cells
 *      that passes the distance test, then sort that run by j.
 * Step 3 emits pairs in increasing i and each run in increasing j, so the
 * list is sorted by (i, j) and depends on the input alone, not on the grid.
 *
 * Invariants of struct adem_cells:
 *   - built != 0 iff the last build succeeded; then n, x0/y0/z0 (copies of
 *     that build's positions), pairs[0 .. n_pairs) and the grid describe it;
 *   - every array holds at least as many entries as its cap_ field says and
 *     only grows; memory is released only by adem_cells_free().
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adem/cells.h"
#include "error_priv.h"
#include "rules.h"
#include "hot.h"
#include "periodic.h"

/* Relative widening of the cells beyond c_max [decided here]; see above.
   Any value well above the 1e-16 of rounding and well below 1 works. */
#define CELL_MARGIN 1e-6

/* Cap on the number of cells: CELLS_PER_PARTICLE * n + CELLS_MIN
   [decided here]; see above. */
#define CELLS_PER_PARTICLE 8
#define CELLS_MIN 64

/* A run of pairs shorter than this is sorted by insertion, else by qsort(). */
#define INSERTION_SORT_MAX 32

struct adem_cells {
  adem_cells_def def;

  /* The last build. */
  int built;              /* 1 after a successful build, 0 before/after a failure */
  size_t n;               /* number of spheres in it */
  size_t build_count;     /* successful builds so far */
  size_t update_count;    /* of them, by adem_cells_update() searching only what moved */
  double *x0, *y0, *z0;   /* their positions, for adem_cells_needs_rebuild() */
  double *r0;             /* and radii, for adem_cells_update() */

  /* Per-sphere work space, cap_particles entries each. */
  size_t cap_particles;
  size_t *cell_of;        /* cell index of sphere k */
  size_t *cell_list;      /* sphere indices grouped by cell, increasing within a cell */
  unsigned char *moved;   /* adem_cells_update(): sphere k moved since the last build */

  /* The grid: cell (k_x, k_y, k_z) has index (k_z n_y + k_y) n_x + k_x. */
  size_t n_x, n_y, n_z;
  double w_x, w_y, w_z;   /* cell sizes, m, each >= c_max */
  double z_lo;            /* bottom of layer 0, m */
  size_t cap_cells;       /* cell_start holds cap_cells + 1 entries */
  size_t *cell_start;     /* cell c lists cell_list[cell_start[c] .. cell_start[c+1]) */

  /* The pair list. */
  adem_cells_pair *pairs;
  size_t n_pairs, cap_pairs;

  /* adem_cells_update()'s work space: the pairs that involve a sphere
     that moved, and the merged list that replaces pairs. */
  adem_cells_pair *touched, *merged;
  size_t cap_touched, cap_merged;
};

/* ------------------------------------------------------------------ */
/* The def                                                             */
/* ------------------------------------------------------------------ */

adem_cells_def adem_cells_def_default(void)
{
  adem_cells_def d;
  d.L_x = 20e-6;   /* m, Table S1: L = 20 r_p, r_p = 1 um */
  d.L_y = 20e-6;   /* m, as L_x */
  d.z_min = 0;     /* m, doc/model.md §6 */
  d.range = 0;     /* m, [decided here] touching only; JKR sets delta_C */
  d.skin = 1e-7;   /* m, [decided here] 0.1 r_p */
  return d;
}

static const rule_field def_rules[] = {
  { "L_x",   offsetof(adem_cells_def, L_x),   ADEM_RULE_POSITIVE,
    "the period of the box in x (m)" },
  { "L_y",   offsetof(adem_cells_def, L_y),   ADEM_RULE_POSITIVE,
    "the period of the box in y (m)" },
  { "z_min", offsetof(adem_cells_def, z_min), ADEM_RULE_FINITE,
    "the height of the substrate wall (m)" },
  { "range", offsetof(adem_cells_def, range), ADEM_RULE_NONNEGATIVE,
    "the interaction range beyond touching (m)" },
  { "skin",  offsetof(adem_cells_def, skin),  ADEM_RULE_POSITIVE,
    "the Verlet skin (m)" },
};

adem_status adem_cells_def_validate(const adem_cells_def *def, adem_error *err)
{
  if (def == NULL)
    return adem_error_set(err, ADEM_EINVAL, "cells def is NULL");
  return rules_check(def, def_rules, sizeof def_rules / sizeof def_rules[0],
                     "cells", err);
}

/* ------------------------------------------------------------------ */
/* Allocation                                                          */
/* ------------------------------------------------------------------ */

adem_cells *adem_cells_alloc(const adem_cells_def *def, adem_error *err)
{
  adem_cells *c;
  if (adem_cells_def_validate(def, err))
    return NULL;
  c = calloc(1, sizeof *c);
  if (c == NULL) {
    adem_error_set(err, ADEM_ENOMEM,
                   "adem_cells_alloc: out of memory for %lu bytes",
                   (unsigned long)sizeof *c);
    return NULL;
  }
  /* calloc left every pointer NULL and every count 0: nothing is built. */
  c->def = *def;
  return c;
}

void adem_cells_free(adem_cells *c)
{
  if (c == NULL)
    return;
  free(c->x0);
  free(c->y0);
  free(c->z0);
  free(c->r0);
  free(c->moved);
  free(c->cell_of);
  free(c->cell_list);
  free(c->cell_start);
  free(c->pairs);
  free(c->touched);
  free(c->merged);
  free(c);
}

/*
 * Makes *p hold at least `count` elements of `size` bytes, keeping its
 * contents.  Returns 0 on success; on failure (including overflow of
 * count * size) returns -1 and leaves *p as it was.
 */
static int grow(void **p, size_t count, size_t size)
{
  void *q;
  if (count == 0)
    count = 1;
  if (count > SIZE_MAX / size)
    return -1;
  q = realloc(*p, count * size);
  if (q == NULL)
    return -1;
  *p = q;
  return 0;
}

/* The capacity to grow to when `need` entries do not fit in `cap`: at
   least half again as much, so that a column growing one sphere at a time
   reallocates only O(log n) times. */
static size_t next_capacity(size_t cap, size_t need)
{
  size_t more = cap + cap / 2;
  return more > need ? more : need;
}

static adem_status out_of_memory(adem_error *err, const char *what,
                                 size_t count)
{
  return adem_error_set(err, ADEM_ENOMEM,
                        "adem_cells_build: out of memory for %lu %s",
                        (unsigned long)count, what);
}

static adem_status reserve_particles(adem_cells *c, size_t n, adem_error *err)
{
  size_t cap;
  if (n <= c->cap_particles)
    return ADEM_OK;
  cap = next_capacity(c->cap_particles, n);
  /* Each array is grown separately and kept on failure; cap_particles is
     raised only when all have grown, so it never overstates any of them. */
  if (grow((void **)&c->x0, cap, sizeof *c->x0) ||
      grow((void **)&c->y0, cap, sizeof *c->y0) ||
      grow((void **)&c->z0, cap, sizeof *c->z0) ||
      grow((void **)&c->r0, cap, sizeof *c->r0) ||
      grow((void **)&c->moved, cap, sizeof *c->moved) ||
      grow((void **)&c->cell_of, cap, sizeof *c->cell_of) ||
      grow((void **)&c->cell_list, cap, sizeof *c->cell_list))
    return out_of_memory(err, "particles", cap);
  c->cap_particles = cap;
  return ADEM_OK;
}

static adem_status reserve_cells(adem_cells *c, size_t n_cells, adem_error *err)
{
  size_t cap;
  if (n_cells <= c->cap_cells)
    return ADEM_OK;
  cap = next_capacity(c->cap_cells, n_cells);
  if (cap == SIZE_MAX ||
      grow((void **)&c->cell_start, cap + 1, sizeof *c->cell_start))
    return out_of_memory(err, "cells", cap);
  c->cap_cells = cap;
  return ADEM_OK;
}

/* Appends (i, j) to the pair list, growing it if needed. */
static adem_status push_pair(adem_cells *c, size_t i, size_t j, adem_error *err)
{
  if (c->n_pairs == c->cap_pairs) {
    size_t cap = next_capacity(c->cap_pairs, c->n_pairs + 1);
    if (cap < 64)
      cap = 64;
    if (grow((void **)&c->pairs, cap, sizeof *c->pairs))
      return out_of_memory(err, "pairs", cap);
    c->cap_pairs = cap;
  }
  c->pairs[c->n_pairs].i = i;
  c->pairs[c->n_pairs].j = j;
  c->n_pairs++;
  return ADEM_OK;
}

/* ------------------------------------------------------------------ */
/* Building                                                            */
/* ------------------------------------------------------------------ */

/* "<axis>[k] = v is not finite: ...", the coordinate named in err->field. */
static adem_status not_finite(adem_error *err, const char *axis, size_t k,
                              double v)
{
  char field[32];
  snprintf(field, sizeof field, "%s[%lu]", axis, (unsigned long)k);
  return adem_error_set_field(err, field, ADEM_RULE_FINITE,
                              "particle coordinates must be finite",
                              "%s = %g is not finite", field, v);
}

/* Checks the spheres one by one and finds r_max and the z extent. */
static adem_status check_input(const adem_cells *c, size_t n, const double *x,
                               const double *y, const double *z,
                               const double *r, double *r_max, double *z_lo,
                               double *z_hi, adem_error *err)
{
  size_t k;
  *r_max = 0;
  *z_lo = INFINITY;
  *z_hi = -INFINITY;
  if (n == 0)
    return ADEM_OK;
  if (x == NULL || y == NULL || z == NULL || r == NULL)
    return adem_error_set(err, ADEM_EINVAL,
                          "adem_cells_build: %s is NULL with n = %lu spheres",
                          x == NULL ? "x" : y == NULL ? "y" :
                          z == NULL ? "z" : "r", (unsigned long)n);
  for (k = 0; k < n; k++) {
    /* Written so that NaN fails each test. */
    if (!(x[k] > -INFINITY && x[k] < INFINITY))
      return not_finite(err, "x", k, x[k]);
    if (!(y[k] > -INFINITY && y[k] < INFINITY))
      return not_finite(err, "y", k, y[k]);
    if (!(z[k] > -INFINITY && z[k] < INFINITY))
      return not_finite(err, "z", k, z[k]);
    if (!(z[k] >= c->def.z_min)) {
      char field[32];
      snprintf(field, sizeof field, "z[%lu]", (unsigned long)k);
      return adem_error_set_field(err, field, ADEM_RULE_RANGE,
                                  "a particle centre must lie at z >= z_min",
                                  "%s = %g is below the substrate wall "
                                  "cells.z_min = %g", field, z[k],
                                  c->def.z_min);
    }
    if (!(r[k] > 0 && r[k] < INFINITY)) {
      char field[32];
      snprintf(field, sizeof field, "r[%lu]", (unsigned long)k);
      return adem_error_range(err, NULL, field, r[k], ADEM_RULE_POSITIVE,
                              "a radius (m) must be > 0 and finite");
    }
    if (r[k] > *r_max)
      *r_max = r[k];
    if (z[k] < *z_lo)
      *z_lo = z[k];
    if (z[k] > *z_hi)
      *z_hi = z[k];
  }
  return ADEM_OK;
}

/* min(floor(v), cap) as a count >= 1; v may be huge, infinite or NaN. */
static double cell_count(double v, double cap)
{
  v = floor(v);
  if (!(v >= 1))
    return 1;
  return v < cap ? v : cap;
}

/*
 * Sizes the grid for spheres of cutoff up to c_max spanning [z_lo, z_hi]
 * in z, capping the number of cells as explained at the top of the file.
 */
static void size_grid(adem_cells *c, size_t n, double c_max, double z_lo,
                      double z_hi)
{
  double h = c_max * (1 + CELL_MARGIN);
  double cap = (double)CELLS_PER_PARTICLE * (double)n + CELLS_MIN;
  double nx = cell_count(c->def.L_x / h, cap);
  double ny = cell_count(c->def.L_y / h, cap);
  double nz = cell_count((z_hi - z_lo) / h + 1, cap);
  double span = z_hi - z_lo;

  /* Each of nx, ny, nz <= cap, so the product is exact enough in double. */
  while (nx * ny * nz > cap) {
    if (nx >= ny && nx >= nz)
      nx = floor((nx + 1) / 2);
    else if (ny >= nz)
      ny = floor((ny + 1) / 2);
    else
      nz = floor((nz + 1) / 2);
  }
  c->n_x = (size_t)nx;
  c->n_y = (size_t)ny;
  c->n_z = (size_t)nz;
  /* nx <= floor(L_x / h) gives w_x >= h; likewise y. In z, n_z layers of
     height max(h, span / n_z) cover the span (the top one is open). */
  c->w_x = c->def.L_x / nx;
  c->w_y = c->def.L_y / ny;
  c->w_z = span / nz > h ? span / nz : h;
  c->z_lo = z_lo;
}

/* The index, in [0, n_cells), of the cell a coordinate t (already relative
   to the cell origin) falls in; clamps, and sends NaN to the last cell. */
static size_t bin(double t, double width, size_t n_cells)
{
  double k = floor(t / width);
  if (!(k < (double)n_cells))
    return n_cells - 1;
  if (k < 0)
    return 0;
  return (size_t)k;
}

/* v wrapped into [0, L]: fmod is exact, so only the "+ L" rounds (to L at
   worst, which bin() clamps into the last cell). */
static double wrap(double v, double L)
{
  double w = fmod(v, L);
  return w < 0 ? w + L : w;
}

/* [doc:sort-into-cells] */
/* Bins every sphere and counting-sorts the indices by cell. */
static void sort_into_cells(adem_cells *c, size_t n, const double *x,
                            const double *y, const double *z)
{
  size_t n_cells = c->n_x * c->n_y * c->n_z;
  size_t *start = c->cell_start;
  size_t k, cell;

  memset(start, 0, (n_cells + 1) * sizeof *start);
  for (k = 0; k < n; k++) {
    size_t kx = bin(wrap(x[k], c->def.L_x), c->w_x, c->n_x);
    size_t ky = bin(wrap(y[k], c->def.L_y), c->w_y, c->n_y);
    size_t kz = bin(z[k] - c->z_lo, c->w_z, c->n_z);
    cell = (kz * c->n_y + ky) * c->n_x + kx;
    c->cell_of[k] = cell;
    start[cell + 1]++;
  }
  /* Now start[cell + 1] counts cell; make start[cell] its first slot. */
  for (cell = 0; cell < n_cells; cell++)
    start[cell + 1] += start[cell];
  /* Place the spheres in increasing index (a stable sort), using start[]
     as the cursor: afterwards start[cell] is the first slot of cell + 1. */
  for (k = 0; k < n; k++)
    c->cell_list[start[c->cell_of[k]]++] = k;
  for (cell = n_cells; cell > 0; cell--)
    start[cell] = start[cell - 1];
  start[0] = 0;
}
/* [/doc:sort-into-cells] */

/*
 * The distinct columns next to column k of a periodic row of n columns:
 * k-1, k, k+1 (mod n), each once.  Returns how many (1, 2 or 3).
 */
static size_t neighbour_columns(size_t k, size_t n, size_t out[3])
{
  if (n == 1) {
    out[0] = 0;
    return 1;
  }
  if (n == 2) {
    out[0] = k;
    out[1] = 1 - k;
    return 2;
  }
  out[0] = k == 0 ? n - 1 : k - 1;
  out[1] = k;
  out[2] = k + 1 == n ? 0 : k + 1;
  return 3;
}

static int compare_j(const void *a, const void *b)
{
  size_t ja = ((const adem_cells_pair *)a)->j;
  size_t jb = ((const adem_cells_pair *)b)->j;
  return (ja > jb) - (ja < jb);
}

/* Sorts a run of pairs that share i by j (the j are distinct). */
static void sort_run(adem_cells_pair *run, size_t len)
{
  size_t a, b;
  if (len > INSERTION_SORT_MAX) {
    qsort(run, len, sizeof *run, compare_j);
    return;
  }
  for (a = 1; a < len; a++) {
    adem_cells_pair p = run[a];
    for (b = a; b > 0 && run[b - 1].j > p.j; b--)
      run[b] = run[b - 1];
    run[b] = p;
  }
}

/* The pair test of a build: are spheres i < j closer than
   r_i + r_j + range + skin (minimum image)?  Every build, adem_cells_update()'s
   too, decides with this one expression, so that they agree bit for bit. */
static inline int close_pair(const adem_cells *c, size_t i, size_t j,
                             const double *x, const double *y, const double *z,
                             const double *r)
{
  const double L_x = c->def.L_x, L_y = c->def.L_y;
  double d_x = x[j] - x[i], d_y = y[j] - y[i], d_z = z[j] - z[i];
  double c_ij = r[i] + r[j] + c->def.range + c->def.skin;
  /* The documented test (cells.h) subtracts L round(d / L); for |d| < L/4
     the quotient is below 1/2 even after rounding, so round() gives 0 and
     the division and the call can be skipped. */
  if (!(fabs(d_x) < 0.25 * L_x))
    d_x -= L_x * round(d_x / L_x);
  if (!(fabs(d_y) < 0.25 * L_y))
    d_y -= L_y * round(d_y / L_y);
  return d_x * d_x + d_y * d_y + d_z * d_z < c_ij * c_ij;
}

/* [doc:find-pairs] */
/* Step 3 of the build: the pairs of sphere i with every j > i. */
static adem_status find_pairs_of(adem_cells *c, size_t i, const double *x,
                                 const double *y, const double *z,
                                 const double *r, adem_error *err)
{
  size_t cell = c->cell_of[i];
  size_t kx = cell % c->n_x;
  size_t ky = (cell / c->n_x) % c->n_y;
  size_t kz = cell / (c->n_x * c->n_y);
  size_t xs[3], ys[3], n_xs, n_ys, a, b, lz, hz, layer;
  size_t first = c->n_pairs;
  adem_status status;

  n_xs = neighbour_columns(kx, c->n_x, xs);
  n_ys = neighbour_columns(ky, c->n_y, ys);
  lz = kz == 0 ? 0 : kz - 1;
  hz = kz + 1 < c->n_z ? kz + 1 : kz;

  for (layer = lz; layer <= hz; layer++)
    for (b = 0; b < n_ys; b++)
      for (a = 0; a < n_xs; a++) {
        size_t other = (layer * c->n_y + ys[b]) * c->n_x + xs[a];
        size_t begin = c->cell_start[other];
        size_t p = c->cell_start[other + 1];
        /* A cell lists its spheres in increasing index, so walking it from
           the end visits exactly the j > i and then stops. */
        for (; p > begin && c->cell_list[p - 1] > i; p--) {
          size_t j = c->cell_list[p - 1];
          if (close_pair(c, i, j, x, y, z, r)) {
            status = push_pair(c, i, j, err);
            if (status)
              return status;
          }
        }
      }
  sort_run(c->pairs + first, c->n_pairs - first);
  return ADEM_OK;
}
/* [/doc:find-pairs] */

/* The minimum image needs L >= 2 c_max in x and y. */
static adem_status check_box(const adem_cells *c, double c_max, double r_max,
                             adem_error *err)
{
  if (!(c->def.L_x >= 2 * c_max) || !(c->def.L_y >= 2 * c_max)) {
    int in_x = !(c->def.L_x >= 2 * c_max);
    char allowed[ADEM_ERROR_MESSAGE_SIZE];
    snprintf(allowed, sizeof allowed, "the box period must be at least "
             "2 (2 r_max + range + skin) = %g m (r_max = %g m)", 2 * c_max,
             r_max);
    return adem_error_set_field(err, in_x ? "cells.L_x" : "cells.L_y",
                                ADEM_RULE_RANGE, allowed,
                                "%s = %g is too small for the minimum image",
                                in_x ? "cells.L_x" : "cells.L_y",
                                in_x ? c->def.L_x : c->def.L_y);
  }
  return ADEM_OK;
}

adem_status adem_cells_build(adem_cells *c, size_t n, const double *x,
                             const double *y, const double *z,
                             const double *r, adem_error *err)
{
  double r_max, z_lo, z_hi, c_max;
  adem_status status;
  size_t i;

  if (c == NULL)
    return adem_error_set(err, ADEM_EINVAL, "adem_cells_build: cells is NULL");
  /* Whatever happens below, the old list no longer describes the spheres. */
  c->built = 0;
  c->n_pairs = 0;

  status = check_input(c, n, x, y, z, r, &r_max, &z_lo, &z_hi, err);
  if (status)
    return status;

  if (n > 0) {
    c_max = 2 * r_max + c->def.range + c->def.skin;
    status = check_box(c, c_max, r_max, err);
    if (status)
      return status;
    status = reserve_particles(c, n, err);
    if (status)
      return status;
    size_grid(c, n, c_max, z_lo, z_hi);
    status = reserve_cells(c, c->n_x * c->n_y * c->n_z, err);
    if (status)
      return status;
    sort_into_cells(c, n, x, y, z);
    for (i = 0; i < n; i++) {
      status = find_pairs_of(c, i, x, y, z, r, err);
      if (status) {
        c->n_pairs = 0;
        return status;
      }
    }
    memcpy(c->x0, x, n * sizeof *x);
    memcpy(c->y0, y, n * sizeof *y);
    memcpy(c->z0, z, n * sizeof *z);
    memcpy(c->r0, r, n * sizeof *r);
  }

  c->n = n;
  c->built = 1;
  c->build_count++;
  return adem_error_clear(err);
}

/* [doc:cells-update] */
/*
 * adem_cells_update(): the build's pair list, searching only around the
 * spheres that moved.
 *
 * A pair of two spheres that have not moved since the last build (same
 * centre and radius, bit for bit) is close now exactly when it was close
 * then, so it is in the last list exactly when it belongs in the new one:
 * those pairs are copied.  Every pair with a sphere that moved is found
 * afresh, by a look at the 27 cells around each sphere that moved.  The
 * two sorted lists are merged.  Each pair is decided by close_pair() on
 * the same numbers as a build would decide it, so the result is the
 * build's list, bit for bit; only the search is smaller.  The binning into
 * cells still visits every sphere, a few operations each.
 */

/* Appends (i, j) to the list *list of *n entries and capacity *cap. */
static int push_to(adem_cells_pair **list, size_t *n, size_t *cap, size_t i,
                   size_t j)
{
  if (*n == *cap) {
    size_t grown = next_capacity(*cap, *n + 1);
    if (grown < 64)
      grown = 64;
    if (grow((void **)list, grown, sizeof **list))
      return -1;
    *cap = grown;
  }
  (*list)[*n].i = i;
  (*list)[*n].j = j;
  (*n)++;
  return 0;
}

static int compare_pair(const void *a, const void *b)
{
  const adem_cells_pair *p = a, *q = b;
  if (p->i != q->i)
    return (p->i > q->i) - (p->i < q->i);
  return (p->j > q->j) - (p->j < q->j);
}

/* The pairs of moved sphere a with every sphere b near it that has not
   moved, or that moved and has b > a (so that each pair is found once),
   appended to c->touched as (min, max). */
static int touched_pairs_of(adem_cells *c, size_t a, size_t *n_touched,
                            const double *x, const double *y, const double *z,
                            const double *r)
{
  size_t cell = c->cell_of[a];
  size_t kx = cell % c->n_x;
  size_t ky = (cell / c->n_x) % c->n_y;
  size_t kz = cell / (c->n_x * c->n_y);
  size_t xs[3], ys[3], n_xs, n_ys, u, v, lz, hz, layer, p;

  n_xs = neighbour_columns(kx, c->n_x, xs);
  n_ys = neighbour_columns(ky, c->n_y, ys);
  lz = kz == 0 ? 0 : kz - 1;
  hz = kz + 1 < c->n_z ? kz + 1 : kz;
  for (layer = lz; layer <= hz; layer++)
    for (v = 0; v < n_ys; v++)
      for (u = 0; u < n_xs; u++) {
        size_t other = (layer * c->n_y + ys[v]) * c->n_x + xs[u];
        for (p = c->cell_start[other]; p < c->cell_start[other + 1]; p++) {
          size_t b = c->cell_list[p];
          size_t i = a < b ? a : b, j = a < b ? b : a;
          if (b == a || (c->moved[b] && b < a))
            continue;
          if (close_pair(c, i, j, x, y, z, r) &&
              push_to(&c->touched, n_touched, &c->cap_touched, i, j))
            return -1;
        }
      }
  return 0;
}

adem_status adem_cells_update(adem_cells *c, size_t n, const double *x,
                              const double *y, const double *z,
                              const double *r, adem_error *err)
{
  double r_max, z_lo, z_hi;
  size_t k, n_moved = 0, n_touched = 0, n_merged = 0, a = 0, b = 0;
  adem_cells_pair *swap;
  adem_status status;

  if (c == NULL)
    return adem_error_set(err, ADEM_EINVAL, "adem_cells_update: cells is NULL");
  if (!c->built || n < c->n || n == 0)
    return adem_cells_build(c, n, x, y, z, r, err);
  status = check_input(c, n, x, y, z, r, &r_max, &z_lo, &z_hi, err);
  if (status == ADEM_OK)
    status = check_box(c, 2 * r_max + c->def.range + c->def.skin, r_max, err);
  if (status == ADEM_OK)
    status = reserve_particles(c, n, err);
  if (status) {
    c->built = 0;
    c->n_pairs = 0;
    return status;
  }
  for (k = 0; k < c->n; k++) {
    c->moved[k] = x[k] != c->x0[k] || y[k] != c->y0[k] || z[k] != c->z0[k] ||
                  r[k] != c->r0[k];
    n_moved += c->moved[k];
  }
  for (; k < n; k++)
    c->moved[k] = 1;   /* added since the last build */
  n_moved += n - c->n;
  /* When most spheres moved, the plain build is the shorter way. */
  if (2 * n_moved > n)
    return adem_cells_build(c, n, x, y, z, r, err);

  c->built = 0;
  size_grid(c, n, 2 * r_max + c->def.range + c->def.skin, z_lo, z_hi);
  status = reserve_cells(c, c->n_x * c->n_y * c->n_z, err);
  if (status) {
    c->n_pairs = 0;
    return status;
  }
  sort_into_cells(c, n, x, y, z);
  for (k = 0; k < n; k++)
    if (c->moved[k] && touched_pairs_of(c, k, &n_touched, x, y, z, r))
      goto no_memory;
  if (n_touched > 1)   /* (none found: touched may still be NULL) */
    qsort(c->touched, n_touched, sizeof *c->touched, compare_pair);
  /* Merge the last list's pairs of two unmoved spheres with the touched
     ones; both are sorted by (i, j) and no pair is in both. */
  while (a < c->n_pairs || b < n_touched) {
    const adem_cells_pair *old = a < c->n_pairs ? &c->pairs[a] : NULL;
    if (old != NULL && (c->moved[old->i] || c->moved[old->j])) {
      a++;
      continue;
    }
    if (old != NULL && (b == n_touched || compare_pair(old, &c->touched[b]) < 0)) {
      if (push_to(&c->merged, &n_merged, &c->cap_merged, old->i, old->j))
        goto no_memory;
      a++;
    } else {
      if (push_to(&c->merged, &n_merged, &c->cap_merged, c->touched[b].i,
                  c->touched[b].j))
        goto no_memory;
      b++;
    }
  }
  swap = c->pairs;
  c->pairs = c->merged;
  c->merged = swap;
  k = c->cap_pairs;
  c->cap_pairs = c->cap_merged;
  c->cap_merged = k;
  c->n_pairs = n_merged;
  for (k = 0; k < n; k++)
    if (c->moved[k]) {
      c->x0[k] = x[k];
      c->y0[k] = y[k];
      c->z0[k] = z[k];
      c->r0[k] = r[k];
    }
  c->n = n;
  c->built = 1;
  c->build_count++;
  c->update_count++;
  return adem_error_clear(err);

no_memory:
  c->n_pairs = 0;
  return adem_error_set(err, ADEM_ENOMEM, "adem_cells_update: out of memory "
                        "for the pairs of %lu moved spheres", (unsigned long)n_moved);
}
/* [/doc:cells-update] */

/* ------------------------------------------------------------------ */
/* Queries                                                             */
/* ------------------------------------------------------------------ */

const adem_cells_pair *adem_cells_pairs(const adem_cells *c, size_t *n_pairs)
{
  if (c == NULL || !c->built) {
    if (n_pairs != NULL)
      *n_pairs = 0;
    return NULL;
  }
  if (n_pairs != NULL)
    *n_pairs = c->n_pairs;
  return c->pairs;
}

/* [doc:needs-rebuild] */
/* Spheres tested between two looks for one that moved too far. */
#define MOVE_CHUNK 256

ADEM_HOT int adem_cells_needs_rebuild(const adem_cells *c, size_t n, const double *x,
                             const double *y, const double *z)
{
  double limit, limit2;
  size_t k;
  if (c == NULL || !c->built || n != c->n)
    return 1;
  if (n == 0)
    return 0;
  if (x == NULL || y == NULL || z == NULL)
    return 1;
  limit = c->def.skin / 2;
  limit2 = limit * limit;
  /* In chunks without an exit inside, so that the compiler vectorises the
     test; a rebuild is rare, so finishing the chunk costs nothing. */
  for (k = 0; k < n; k += MOVE_CHUNK) {
    size_t q, end = n - k < MOVE_CHUNK ? n : k + MOVE_CHUNK;
    int moved = 0;
    for (q = k; q < end; q++) {
      /* |d| >= 3L/2 (a caller's positions a period apart) comes out at
         least L/2, more than the skin: a rebuild, which is always safe. */
      double d_x = periodic_min_image(x[q] - c->x0[q], c->def.L_x);
      double d_y = periodic_min_image(y[q] - c->y0[q], c->def.L_y);
      double d_z = z[q] - c->z0[q];
      /* Written so that NaN asks for a rebuild (which will then refuse it). */
      moved |= !(d_x * d_x + d_y * d_y + d_z * d_z <= limit2);
    }
    if (moved)
      return 1;
  }
  return 0;
}
/* [/doc:needs-rebuild] */

int adem_cells_needs_rebuild_list(const adem_cells *c, size_t n, const size_t *list,
                                  size_t n_list, const double *x, const double *y,
                                  const double *z)
{
  double limit2;
  size_t k;
  if (c == NULL || !c->built || n != c->n)
    return 1;
  if (x == NULL || y == NULL || z == NULL || (list == NULL && n_list > 0))
    return 1;
  limit2 = (c->def.skin / 2) * (c->def.skin / 2);
  for (k = 0; k < n_list; k++) {
    size_t q = list[k];
    double d_x, d_y, d_z;
    if (q >= n)
      return 1;
    d_x = periodic_min_image(x[q] - c->x0[q], c->def.L_x);
    d_y = periodic_min_image(y[q] - c->y0[q], c->def.L_y);
    d_z = z[q] - c->z0[q];
    if (!(d_x * d_x + d_y * d_y + d_z * d_z <= limit2))
      return 1;
  }
  return 0;
}

void adem_cells_min_image(const adem_cells *c, double d[3])
{
  d[0] -= c->def.L_x * round(d[0] / c->def.L_x);
  d[1] -= c->def.L_y * round(d[1] / c->def.L_y);
}

size_t adem_cells_build_count(const adem_cells *c)
{
  return c == NULL ? 0 : c->build_count;
}

size_t adem_cells_update_count(const adem_cells *c)
{
  return c == NULL ? 0 : c->update_count;
}
