/*
 * adem/cells.h -- neighbour search: a linked-cell grid and a Verlet pair
 * list for spheres in a box periodic in x and y and open in z.
 *
 * The box (doc/model.md §6-7) has period L_x in x and L_y in y, is bounded
 * below by the substrate wall z = z_min and is open above: a deposited
 * column may reach hundreds of radii above the wall and keeps growing
 * during a run, so the grid follows the particles in z instead of being
 * fixed in advance.
 *
 * What a "pair" is.  Two spheres i and j can interact while their centres
 * are closer than r_i + r_j + range (range: how far apart the surfaces of
 * a pair may be and still interact; for JKR the largest critical overlap
 * delta_C, since a neck holds until the surfaces are delta_C apart).  The
 * pair list keeps every unordered pair i < j whose minimum-image centre
 * distance is below
 *
 *     c_ij = r_i + r_j + range + skin,
 *
 * the skin being the Verlet margin that lets the same list serve for many
 * steps.  The list is rebuilt when adem_cells_needs_rebuild() says so: once
 * some particle has moved more than skin/2 since the last build.  That is
 * enough because a pair absent from the list was at least c_ij apart at
 * the build; if each of the two has moved at most skin/2, they are still at
 * least c_ij - skin = r_i + r_j + range apart, i.e. out of range, even when
 * they moved straight at each other.
 *
 * The distance test, exactly (so that another code can reproduce it bit
 * for bit; the tests do):
 *
 *     d_x = x[j] - x[i];  d_x -= L_x * round(d_x / L_x);   (same for y)
 *     d_z = z[j] - z[i];
 *     pair  <=>  d_x*d_x + d_y*d_y + d_z*d_z < c_ij * c_ij
 *
 * with c_ij = r[i] + r[j] + range + skin evaluated left to right.
 *
 * Use:
 *
 *     adem_cells_def def = adem_cells_def_default();
 *     def.L_x = def.L_y = 20 * r_p;  def.range = delta_C_max;  def.skin = ...;
 *     adem_cells *c = adem_cells_alloc(&def, &err);
 *     ...
 *     if (adem_cells_needs_rebuild(c, n, x, y, z))
 *       status = adem_cells_build(c, n, x, y, z, r, &err);
 *     pairs = adem_cells_pairs(c, &n_pairs);
 *     for (k = 0; k < n_pairs; k++) ... pairs[k].i, pairs[k].j ...
 *     adem_cells_free(c);
 *
 * Invariants and guarantees:
 *
 *   - The pair list depends on nothing but the arguments of the last build
 *     and the def: it is sorted by i, then by j, with i < j, and each pair
 *     appears once, however few cells fit across the box.  Callers rely on
 *     this for bitwise reproducibility and to match contact histories.
 *   - The caller owns every array it passes; adem_cells copies what it
 *     needs (the positions of the last build) and keeps no caller pointer.
 *   - The object holds its own work space, reused from build to build; a
 *     build allocates only when the system has grown past what it has seen.
 *   - It is tuned for what adem simulates: spheres of comparable size
 *     (radii within a factor of a few), a box a few tens of radii across,
 *     and a column up to a few hundred radii tall.  Grossly different radii
 *     stay correct but slow (the cell size follows the largest sphere).
 */
#ifndef ADEM_CELLS_H
#define ADEM_CELLS_H

#include <stddef.h>

#include "adem/error.h"
#include "adem/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/*
 * The box and the search distances.  Fill with adem_cells_def_default()
 * and change what you need; adem_cells_alloc() validates it.
 */
typedef struct adem_cells_def {
  double L_x;    /* period of the box in x, m, > 0 and finite.
                    Default 20e-6 (Table S1: L = 20 r_p with r_p = 1 um) */
  double L_y;    /* period of the box in y, m, > 0 and finite.
                    Default 20e-6 (as L_x) */
  double z_min;  /* height of the substrate wall, m, finite.  No particle
                    centre may lie below it: a centre below the wall means
                    the sphere has passed through it, and the build refuses.
                    Default 0 (doc/model.md §6) */
  double range;  /* extra distance beyond touching, m, >= 0 and finite:
                    a pair can interact while its centres are closer than
                    r_i + r_j + range.  For JKR set it to the largest
                    critical overlap delta_C of all pairs (adem_pair.delta_c;
                    8.4e-9 m for the defaults of doc/model.md §11), because a
                    neck holds until the surfaces are delta_C apart.
                    Default 0, touching only [decided here: the caller
                    knows its contact law, the neighbour search does not] */
  double skin;   /* Verlet skin, m, > 0 and finite: how much farther than
                    r_i + r_j + range the list looks, so that it stays valid
                    until some particle has moved skin/2.
                    Default 1e-7, i.e. 0.1 r_p [decided here: the usual
                    compromise between list length and rebuild frequency] */
} adem_cells_def;

/* The defaults listed above. */
ADEM_API adem_cells_def adem_cells_def_default(void);

/*
 * Checks every field of *def.  Returns ADEM_OK, or ADEM_EINVAL with a
 * message in *err (which may be NULL) naming the first bad field, its value
 * and the allowed range:
 *
 *   L_x, L_y > 0 and finite;  z_min finite;  range >= 0 and finite;
 *   skin > 0 and finite.  NaN fails every rule.
 *
 * Whether the box is wide enough depends on the radii, so that is checked
 * by adem_cells_build().
 */
ADEM_API adem_status adem_cells_def_validate(const adem_cells_def *def, adem_error *err);

/* A neighbour search.  Opaque. */
typedef struct adem_cells adem_cells;

/*
 * Allocates a neighbour search for the box *def (copied).  Returns NULL if
 * def is invalid (ADEM_EINVAL, see adem_cells_def_validate()) or memory
 * runs out (ADEM_ENOMEM), with the reason in *err (which may be NULL).
 * No pair list exists until the first adem_cells_build().
 */
ADEM_API adem_cells *adem_cells_alloc(const adem_cells_def *def, adem_error *err);

/* Frees c and everything it holds.  adem_cells_free(NULL) does nothing. */
ADEM_API void adem_cells_free(adem_cells *c);

/*
 * Builds the pair list of n spheres with centres (x[k], y[k], z[k]) and
 * radii r[k], k = 0 ... n-1 (structure of arrays; none is modified).
 *
 * x and y may lie anywhere: they are wrapped into [0, L_x) x [0, L_y) for
 * binning only, and distances are minimum-image distances (see the top of
 * this file).  z is open: the grid spans the current lowest to highest
 * centre.  The cost is O(n) for spheres of comparable size at bounded
 * density (a counting sort into cells of side >= 2 r_max + range + skin,
 * then a look at the 27 surrounding cells), plus the sorting of each
 * particle's short neighbour list.
 *
 * Fails with ADEM_EINVAL, naming the first offending index and value, if
 *
 *   - n > 0 and one of the arrays is NULL;
 *   - a coordinate is NaN or infinite;
 *   - a radius is not > 0 and finite;
 *   - a centre lies below the wall, z[k] < z_min;
 *   - the box is too narrow for the minimum image:
 *
 *         L_x < 2 c_max   or   L_y < 2 c_max,   c_max = 2 r_max + range + skin,
 *
 *     r_max being the largest radius.  Then no pair can have two images
 *     within its cutoff (any other image is at least L - c_max >= c_max
 *     away, and the test is strict), so "the" distance of a pair is well
 *     defined;
 *
 * and with ADEM_ENOMEM if its work space cannot grow.  On failure the
 * previous pair list is discarded: adem_cells_pairs() gives none and
 * adem_cells_needs_rebuild() returns 1 until a build succeeds.  n = 0 is
 * allowed (the arrays may then be NULL) and gives no pairs.
 */
ADEM_API adem_status adem_cells_build(adem_cells *c, size_t n, const double *x,
                                      const double *y, const double *z,
                                      const double *r, adem_error *err);

/*
 * The same pair list as adem_cells_build() with the same arguments, bit
 * for bit, found with less work when few spheres have moved: a sphere
 * whose centre and radius are exactly those of the last build keeps its
 * pairs with the other such spheres from the last list, and only the
 * spheres that moved (and those added since, indices >= the last build's
 * n) are searched for neighbours.  The cost is O(n) small steps (the
 * comparison with the last build and the binning) plus the search around
 * the spheres that moved.  A world with sleeping (adem/world.h) holds its
 * sleeping spheres still, so its rebuilds search only around the awake
 * ones.
 *
 * Falls back to adem_cells_build() when no build has succeeded, when n is
 * smaller than the last build's (the caller may have renumbered), or when
 * more than half the spheres moved.  Fails as adem_cells_build() does, and
 * also with ADEM_ENOMEM; after a failure no pair list exists.
 */
ADEM_API adem_status adem_cells_update(adem_cells *c, size_t n, const double *x,
                                       const double *y, const double *z,
                                       const double *r, adem_error *err);

/* One entry of the pair list: particle indices with i < j. */
typedef struct adem_cells_pair {
  size_t i, j;
} adem_cells_pair;

/*
 * The pair list of the last successful build, sorted by i then j, and its
 * length in *n_pairs.  Valid until the next adem_cells_build(),
 * adem_cells_update() or adem_cells_free() on c.  Before any build (or
 * after a failed one) it is empty: *n_pairs = 0 and the pointer may be
 * NULL.
 */
ADEM_API const adem_cells_pair *adem_cells_pairs(const adem_cells *c, size_t *n_pairs);

/*
 * Returns 1 if the pair list must be rebuilt before it is used for the
 * positions (x, y, z) of n spheres, else 0.  It must be rebuilt if
 *
 *   - no build has succeeded yet, or n differs from that build's n, or
 *   - some sphere has moved more than skin/2 since that build (why skin/2
 *     is safe: see the top of this file), or some coordinate is NaN.
 *
 * Displacements are minimum-image in x and y, so a sphere that the caller
 * wraps back into the box, or that crosses a periodic face by a little,
 * has not moved far.  The radii are assumed unchanged since the build;
 * a caller that changes a radius must rebuild.
 */
ADEM_API int adem_cells_needs_rebuild(const adem_cells *c, size_t n, const double *x,
                                      const double *y, const double *z);

/*
 * The same test on the n_list spheres of list (indices < n) only, for a
 * caller that knows the others have not moved since the build (a world
 * with sleeping holds its sleeping spheres still).  1 as above, or if an
 * index is out of range.
 */
ADEM_API int adem_cells_needs_rebuild_list(const adem_cells *c, size_t n, const size_t *list,
                                           size_t n_list, const double *x, const double *y,
                                           const double *z);

/*
 * Replaces the separation vector d (m) by its minimum image in x and y,
 * d[0] -= L_x round(d[0] / L_x) and likewise d[1]; d[2] is left alone.
 * The result lies in [-L_x/2, L_x/2] x [-L_y/2, L_y/2].
 */
ADEM_API void adem_cells_min_image(const adem_cells *c, double d[3]);

/* How many builds of c have succeeded (for statistics and tests),
   adem_cells_update()'s included. */
ADEM_API size_t adem_cells_build_count(const adem_cells *c);

/* How many of them adem_cells_update() made by searching only around the
   spheres that moved (not by falling back to a whole build). */
ADEM_API size_t adem_cells_update_count(const adem_cells *c);

#ifdef __cplusplus
}
#endif

#endif /* ADEM_CELLS_H */
