/*
 * adem/deposit.h -- the deposition protocol of doc/model.md §8 (SI section II,
 * Table S1): spheres released one after another above a substrate until
 * the bed they build is at rest.
 *
 *   - N spheres of radius r_p, released at random (x, y), uniform over the
 *     box, at height z_in = H above the substrate, with velocity (0, 0, -U0)
 *     and no spin, one every release_interval seconds.  A spot that would
 *     overlap a sphere already there is redrawn.
 *   - If the bed's top (the highest surface point of a sphere joined to the
 *     substrate through a chain of contacts) comes within top_gap of z_in, z_in moves up to keep that
 *     gap; the number of such moves is reported.
 *   - A sphere that rises above z_in (moving up: it rebounded, or an
 *     impact ejected it) is handled by the rebound rule (adem_rebound):
 *     removed for good (an open top, the default), re-released at once
 *     from a fresh spot at z_in moving down at U0, or reflected (a lid:
 *     its vertical velocity reversed, its speed kept).  The numbers of
 *     spheres that left, were re-released and were reflected are reported.
 *   - The run ends when all N are released and the bed is at rest, or at
 *     the time limit.  At rest (doc/model.md §8): at most rest_in_flight of
 *     the spheres are in flight (not joined to the substrate through a
 *     chain of contacts: alone, or a cluster knocked loose), and since the last
 *     release, for rest_window seconds no contact has been made or broken
 *     and none has reached a sliding, rolling or twisting limit -- or,
 *     whichever comes first, the total kinetic energy is below
 *     rest_energy_fraction * N * m U0^2 / 2.  A run that stops at its
 *     time limit has formed no packing (adem_deposit_end_is_packing()).
 *
 * The world is an ordinary adem_world (world.h): a caller may inspect it
 * between calls of adem_deposit_advance(), which runs the protocol in
 * slices so that a tool can print progress or stop.
 *
 * Reproducibility: all randomness comes from one GSL generator
 * (gsl_rng_mt19937) seeded with def.seed; the same definitions and seed
 * give the same run, bit for bit, for any number of threads.
 */
#ifndef ADEM_DEPOSIT_H
#define ADEM_DEPOSIT_H

#include <stddef.h>

#include "adem/error.h"
#include "adem/world.h"
#include "adem/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* [doc:rebound] */
/* What happens to a sphere that rises above the release height z_in. */
typedef enum adem_rebound {
  ADEM_REBOUND_REMOVE = 0,     /* it leaves the simulation for good: an open
                                  top.  Exactly N spheres are released; the
                                  bed holds N minus those that left */
  ADEM_REBOUND_RERELEASE,      /* it is put back at once at a random spot of
                                  the release plane, moving down at U0: an
                                  extra arrival */
  ADEM_REBOUND_LID             /* it is reflected: vertical velocity reversed,
                                  speed kept (a closed box; no sphere leaves) */
} adem_rebound;
/* [/doc:rebound] */

/* The rule's name ("remove", "rerelease", "lid"), or NULL if out of range. */
ADEM_API const char *adem_rebound_name(adem_rebound rule);

/* [doc:restructure] */
/* Whether a sphere may move on once it has touched the bed. */
typedef enum adem_restructure {
  ADEM_RESTRUCTURE_DYNAMICS = 0, /* the contact laws decide: spheres bounce,
                                    roll, slide and settle (the model) */
  ADEM_RESTRUCTURE_NONE          /* the ballistic-deposition limit, not a model
                                    of the paper: each sphere falls along its
                                    straight vertical release line and is fixed
                                    where it first touches the substrate or a
                                    sphere already fixed; one at a time, with no
                                    dynamics and no time stepping */
} adem_restructure;
/* [/doc:restructure] */

/* The choice's name ("dynamics", "none"), or NULL if out of range. */
ADEM_API const char *adem_restructure_name(adem_restructure choice);

/* [doc:deposit-def] */
/* The protocol's parameters.  Fill with adem_deposit_def_default(). */
typedef struct adem_deposit_def {
  size_t N;                    /* spheres to release, >= 1. Default 1000 (Table S1) */
  double r_p;                  /* their radius, m. Default 1e-6 (Table S1); must
                                  equal the world's r_min = r_max */
  double U0;                   /* release speed, m/s, > 0. Default 0.5 (Table S2) */
  double H;                    /* release height above the substrate, m; 0 means
                                  4 L_x (Table S1: H = 4 L). Default 0 */
  double release_interval;     /* s between releases; 0 means (H/U0)/50, about 50
                                  spheres in flight [decided here]. Default 0 */
  double top_gap;              /* least gap between the bed's top and z_in, m;
                                  0 means 4 r_p [decided here]. Default 0 */
  double rest_window;          /* quiet time that means "at rest", s; 0 means
                                  100 small-oscillation periods at zero load,
                                  100 * 2 pi (m* / k_N(a0))^(1/2) (doc/model.md §8).
                                  Default 0 */
  double rest_energy_fraction; /* kinetic-energy rest threshold, as a fraction of
                                  N m U0^2 / 2, >= 0. Default 1e-6 (doc/model.md §8) */
  double rest_in_flight;       /* the bed is at rest only while at most this
                                  fraction of the spheres are in flight (not
                                  joined to the substrate), in [0, 1]; 0: every
                                  sphere must have landed. Default 0.01
                                  [decided here: doc chapter 8] */
  double time_limit;           /* simulated time at which the run stops anyway, s;
                                  0 means 2 (N release_interval + H/U0) + 10
                                  rest windows + 4 (2 H/g)^(1/2), the last
                                  twice the longest flight under gravity
                                  below z_in [decided here]. Default 0 */
  adem_rebound rebound;        /* the rebound rule above z_in. Default
                                  ADEM_REBOUND_REMOVE (doc chapter 8 gives the
                                  measurements behind the choice) */
  unsigned long seed;          /* seed of the random generator. Default 1 */
  adem_restructure restructure; /* ADEM_RESTRUCTURE_DYNAMICS (default), or
                                  ADEM_RESTRUCTURE_NONE: the ballistic limit
                                  (the time fields and the rebound rule are
                                  then unused) */
} adem_deposit_def;
/* [/doc:deposit-def] */

ADEM_API adem_deposit_def adem_deposit_def_default(void);

/*
 * Checks *def against the world it will run in (*world): every field's
 * range, r_p = world->r_min = world->r_max, a wall present, gravity along
 * -z, and that the N spheres can fit below the release height (their
 * volume must not exceed 0.64 -- random close packing -- of L_x L_y H).
 * The world definition itself is validated too.  ADEM_EINVAL with a
 * message naming the field, its value and the allowed range.
 */
ADEM_API adem_status adem_deposit_def_validate(const adem_deposit_def *def,
                                               const adem_world_def *world,
                                               adem_error *err);

/*
 * Replaces every field of *def that is 0 meaning "default" (H,
 * release_interval, top_gap, rest_window, time_limit) by its value for the
 * world *world, after validating both.  adem_deposit_alloc() does the
 * same; a tool calls this to print the configuration a run will use.
 */
ADEM_API adem_status adem_deposit_def_resolve(adem_deposit_def *def,
                                              const adem_world_def *world,
                                              adem_error *err);

/* Why a deposition ended. */
typedef enum adem_deposit_end {
  ADEM_DEPOSIT_RUNNING = 0,    /* not ended yet */
  ADEM_DEPOSIT_AT_REST_QUIET,  /* no contact event for rest_window */
  ADEM_DEPOSIT_AT_REST_ENERGY, /* kinetic energy below the threshold */
  ADEM_DEPOSIT_TIME_LIMIT,     /* time_limit reached first */
  ADEM_DEPOSIT_PLACED          /* restructure = none: every sphere placed where
                                  it first touched (a packing, with no time) */
} adem_deposit_end;

/* Name of an end reason: "running", "at rest (quiet)", ... */
ADEM_API const char *adem_deposit_end_name(adem_deposit_end end);

/*
 * 1 if a run that ended so has formed a packing (it came to rest), 0 if
 * not (still running, or stopped at its time limit with the bed still
 * moving: its phi and Z describe no packing and must not be averaged
 * with those of packings).
 */
ADEM_API int adem_deposit_end_is_packing(adem_deposit_end end);

/* Progress of a deposition. */
typedef struct adem_deposit_progress {
  size_t released;             /* spheres released so far (<= N) */
  size_t left;                 /* spheres that rose above z_in and left (remove) */
  size_t rereleased;           /* re-releases of spheres above z_in (rerelease) */
  size_t reflected;            /* reflections of spheres at z_in (lid) */
  size_t z_in_moves;           /* times z_in moved up to keep top_gap */
  size_t redraws;              /* release spots redrawn because of an overlap */
  size_t in_flight;            /* spheres not joined to the substrate through a
                                  chain of contacts, at the last check */
  double z_in;                 /* current release height above the substrate, m */
  double bed_top;              /* highest surface point of a sphere joined to the
                                  substrate, m */
  double time;                 /* simulated time, s */
  double last_event_time;      /* last contact made, broken or at a limit, s */
  /* Particle-steps by phase, over the whole run (resumes included),
     counted at each bookkeeping check for the steps since the one before:
     a sphere in flight (not joined to the substrate), one of the bed that
     was stepped (every bed sphere with sleep = 0, the awake ones with
     sleep = 1), and one of the bed that slept (not stepped). */
  double steps_flight, steps_bed_stepped, steps_bed_asleep;
  adem_deposit_end end;        /* ADEM_DEPOSIT_RUNNING until done */
} adem_deposit_progress;

typedef struct adem_deposit adem_deposit;

/*
 * Validates both definitions, makes the world (adem_world_alloc) and the
 * generator.  NULL with a message on failure.
 */
ADEM_API adem_deposit *adem_deposit_alloc(const adem_world_def *world,
                                          const adem_deposit_def *def, adem_error *err);

/* Frees the deposition and its world; NULL is a no-op. */
ADEM_API void adem_deposit_free(adem_deposit *dep);

/*
 * Runs the protocol for at most max_steps time steps, or until it ends.
 * Under restructure = none there are no time steps: each call places at
 * most max_steps spheres, and the call that places the last one
 * evaluates the bed's contacts once and ends the run (ADEM_DEPOSIT_PLACED,
 * at time 0).
 * Returns ADEM_OK (check adem_deposit_get_progress().end), or the status of
 * a failed step (adem_integrate_run()).
 */
ADEM_API adem_status adem_deposit_advance(adem_deposit *dep, size_t max_steps,
                                          adem_error *err);

ADEM_API adem_deposit_progress adem_deposit_get_progress(const adem_deposit *dep);

/* The resolved definition (H, release_interval, ... never 0). */
ADEM_API const adem_deposit_def *adem_deposit_get_def(const adem_deposit *dep);

/* The world being deposited into; valid until adem_deposit_free(). */
ADEM_API adem_world *adem_deposit_world(adem_deposit *dep);
ADEM_API const adem_world *adem_deposit_world_const(const adem_deposit *dep);

/*
 * Checkpoints: the state as named arrays.
 *
 * adem_deposit_save() describes the complete state of a deposition -- both
 * definitions, every particle and its sleep record, every pair-list and
 * wall contact with its history and dissipation, the counters, the
 * protocol's progress and the random generator -- as a list of named,
 * typed arrays (an adem_state).  adem_deposit_load() makes a deposition
 * from such a list that continues exactly, bit for bit, as the saved one
 * would have: a run saved, stopped and loaded ends in the same state as
 * the run never interrupted, for any number of threads (world.h).
 *
 * The list is a format, not a memory image: every value is one field of
 * the model under its own name, doubles and integers of fixed width, so a
 * program that knows nothing of adem's structs can read it.  Names are
 * paths of '/'-separated parts, "world/particles/position"; the part
 * before the last '/' is a group.  An array of rank 0 is one value (a
 * definition's field, a counter); of rank 1, `rows` values (one per
 * particle or per pair); of rank 2, rows x cols values stored row by row
 * (a vector per particle: rows x 3).  A file format maps a rank-0 array to
 * an attribute of its group and any other to a dataset; adem-deposit
 * writes the list under the group /state of its HDF5 checkpoint
 * (doc/C-reliability.md lists the names).  The list holds
 * "format_version" (ADEM_STATE_FORMAT) and "adem_version".
 *
 * Libraries of file formats stay outside adem: writing the arrays to a
 * file, atomically, is the caller's job, and so is reading them back into
 * an adem_state with adem_state_add().
 *
 * adem_deposit_load() refuses, with ADEM_EFORMAT and a message naming the
 * array and what is wrong with it, a list of another format version (or
 * without one), a missing array, an array of another type, rank or number
 * of columns, arrays per particle or per pair whose lengths disagree, and
 * values out of their range (a radius outside [r_min, r_max], a pair (i, j)
 * that is not i < j < n, a flag that is not 0 or 1, a definition that
 * adem_deposit_def_validate() refuses).  Arrays it does not know are
 * ignored.
 */
#define ADEM_STATE_FORMAT 5u

/* The element type of a state array. */
typedef enum adem_state_type {
  ADEM_STATE_F64 = 0,  /* double (IEEE 754 binary64), copied bit for bit */
  ADEM_STATE_U64,      /* unsigned 64-bit integer (unsigned long long):
                          counts, indices, flags, enumerations */
  ADEM_STATE_BYTES,    /* unsigned char: an opaque byte string (rank 1) */
  ADEM_STATE_TEXT      /* a NUL-terminated string (rank 0; rows = cols = 1) */
} adem_state_type;

/* The type's name ("f64", "u64", "bytes", "text"), or NULL if out of range. */
ADEM_API const char *adem_state_type_name(adem_state_type type);

/* One named array of a state. */
typedef struct adem_state_array {
  const char *name;      /* "group/.../name" */
  adem_state_type type;
  int rank;              /* 0, 1 or 2 */
  size_t rows, cols;     /* rank 0: 1 x 1; rank 1: cols = 1 */
  const void *data;      /* rows * cols elements of the type (for TEXT the
                            string) */
  const char *units;     /* SI unit of the values, or NULL */
} adem_state_array;

typedef struct adem_state adem_state;

/* An empty list; NULL if out of memory. */
ADEM_API adem_state *adem_state_alloc(void);

/* Frees the list and every array it holds; NULL is a no-op. */
ADEM_API void adem_state_free(adem_state *state);

/*
 * Appends a copy of *array (its name, data and units are copied: the
 * caller keeps its own).  ADEM_EINVAL for a rank other than 0, 1, 2, a
 * rank 0 array that is not 1 x 1, a rank 1 array with cols != 1, BYTES of
 * another rank than 1, TEXT of another rank than 0, an empty name or one
 * already in the list; ADEM_ENOMEM.
 */
ADEM_API adem_status adem_state_add(adem_state *state, const adem_state_array *array,
                                    adem_error *err);

/* The number of arrays, and the k-th of them in the order they were added
   (k < count; the pointers inside stay valid until adem_state_free()). */
ADEM_API size_t adem_state_count(const adem_state *state);
ADEM_API const adem_state_array *adem_state_get(const adem_state *state, size_t k);

/* The array called name, or NULL. */
ADEM_API const adem_state_array *adem_state_find(const adem_state *state,
                                                 const char *name);

/*
 * The state of dep as a new list (*state; adem_state_free() it).
 * ADEM_ENOMEM, or ADEM_EIO if the generator's state cannot be written
 * (gsl_rng_fwrite()).
 */
ADEM_API adem_status adem_deposit_save(const adem_deposit *dep, adem_state **state,
                                       adem_error *err);

/* A deposition continuing the one saved in *state; NULL with ADEM_EFORMAT
   (above) or ADEM_ENOMEM and a message. */
ADEM_API adem_deposit *adem_deposit_load(const adem_state *state, adem_error *err);

/* The world definition a deposition runs with (dt resolved). */
ADEM_API const adem_world_def *adem_deposit_get_world_def(const adem_deposit *dep);

/* The adhesion number Ad = w / (2 rho_p U0^2 r_p) (Li & Marshall 2007). */
ADEM_API double adem_deposit_adhesion_number(const adem_world_def *world,
                                             const adem_deposit_def *def);

#ifdef __cplusplus
}
#endif

#endif /* ADEM_DEPOSIT_H */
