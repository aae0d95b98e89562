/*
 * result.h -- the result file of adem-deposit, in one place: the names
 * of its groups, datasets and attributes, the writer (result_write(),
 * adem-deposit) and the reader with its checks (result_read(),
 * adem-analyze), all in result.c.  Tool-internal.
 *
 * The file:
 *
 *   /                      attributes creator ("adem-deposit"),
 *                          adem_version, adem_commit (the git commit of
 *                          the source, adem_version_commit()),
 *                          configuration (the run's 'key = value'
 *                          lines), and the run's summary:
 *                          end, packing, rebound, restructure, phi_bed,
 *                          Z_bed, released, left, reflected, held,
 *                          in_flight, time, steps, dt, seed, threads,
 *                          rereleased, wall_time, Ad
 *   /particles/position    n x 3 doubles, m
 *   /particles/radius      n doubles, m
 *   /particles/...         velocity, angular_velocity, coordination
 *   /contacts/i, j         m unsigned 64-bit integers each; j =
 *                          RESULT_WALL: the substrate
 *   /contacts/in_contact   m doubles, 1 for a pair the model holds in contact
 *   /contacts/normal_force m doubles, N
 *   /contacts/overlap      m doubles, m
 *   /analysis              attributes slab_z_lo, slab_z_hi, phi, Z and the
 *                          dataset P_Z_counts (RESULT_Z_BINS counts):
 *                          adem-deposit's own analysis
 *   /snapshots/NNNNNN      attributes step, time; dataset position
 *
 * Beside it the writer puts an XDMF sidecar (the name with .xdmf in place
 * of its extension, result_sidecar_path()) that shows /particles to
 * ParaView and VisIt as points.
 *
 * The writer stores numbers as little-endian IEEE doubles and unsigned
 * 64-bit integers, and every non-empty dataset with a Fletcher-32
 * checksum (h5out.h).  The reader trusts nothing in the file (h5in.h): a
 * file that is not an adem-deposit result, a dataset missing or of the
 * wrong type or shape, or values that make no sense (NaN positions,
 * radii <= 0, a centre below the substrate, a contact index out of
 * range, a contact listed twice) are refused with a message naming the
 * file, the object and the problem.
 */
#ifndef ADEM_TOOLS_RESULT_H
#define ADEM_TOOLS_RESULT_H

#include <stddef.h>

#include <adem/adem.h>

#include "deposit_setup.h"   /* snapshots */

/* The creator attribute of a result. */
#define RESULT_CREATOR "adem-deposit"

/* Root attributes. */
#define RESULT_ATTR_CREATOR       "creator"
#define RESULT_ATTR_VERSION       "adem_version"
#define RESULT_ATTR_COMMIT        "adem_commit"   /* adem_version_commit() */
#define RESULT_ATTR_CONFIGURATION "configuration"

/* Groups, and the datasets in them (names within the group). */
#define RESULT_PARTICLES         "particles"
#define RESULT_POSITION          "position"
#define RESULT_VELOCITY          "velocity"
#define RESULT_ANGULAR_VELOCITY  "angular_velocity"
#define RESULT_RADIUS            "radius"
#define RESULT_COORDINATION      "coordination"
#define RESULT_CONTACTS          "contacts"
#define RESULT_CONTACT_I         "i"
#define RESULT_CONTACT_J         "j"
#define RESULT_OVERLAP           "overlap"
#define RESULT_NORMAL_FORCE      "normal_force"
#define RESULT_IN_CONTACT        "in_contact"
#define RESULT_ANALYSIS          "analysis"
#define RESULT_P_Z_COUNTS        "P_Z_counts"
#define RESULT_SNAPSHOTS         "snapshots"

/* Attributes of /analysis. */
#define RESULT_ATTR_SLAB_Z_LO "slab_z_lo"
#define RESULT_ATTR_SLAB_Z_HI "slab_z_hi"
#define RESULT_ATTR_PHI       "phi"
#define RESULT_ATTR_Z         "Z"

/* The absolute path of dataset `name` in group `group`, as a string
   literal: RESULT_PATH(RESULT_PARTICLES, RESULT_RADIUS) is
   "/particles/radius". */
#define RESULT_PATH(group, name) "/" group "/" name

/* The j of a wall contact: 2^64 - 1. */
#define RESULT_WALL 18446744073709551615ULL

/* Entries of P_Z_counts: Z = 0 ... RESULT_Z_BINS - 2, and the last one
   for Z >= RESULT_Z_BINS - 1. */
#define RESULT_Z_BINS 13

/*
 * What result_write() writes: a finished deposition, the configuration
 * it ran with, and adem-deposit's analysis of it.  The writer only reads
 * what the pointers point at, during the call.
 */
typedef struct result_contents {
  const adem_deposit *dep;          /* the run: particles, progress, world */
  const adem_world_def *world;      /* the configuration's world and */
  const adem_deposit_def *deposit;  /* deposition (rebound, restructure,
                                       seed, and with world the Ad) */
  const char *configuration;        /* the same as 'key = value' lines */
  double wall_time;                 /* of the run, s */
  /* The contacts the model holds in contact, wall contacts included. */
  size_t n_contacts;
  const size_t *ci, *cj;            /* cj = ADEM_PACKING_WALL: the substrate */
  const double *delta;              /* overlaps, m */
  const double *F_n;                /* normal forces, N */
  const size_t *Z_each;             /* per particle: its particle-particle
                                       contacts */
  /* The bulk slab and what was measured in it.  slab_ok = 0: the bed
     was too thin for one; phi and Z are then written as NaN. */
  adem_packing_slab slab;
  int slab_ok;
  double phi, Z;
  const size_t *Z_hist;             /* RESULT_Z_BINS counts (P_Z_counts) */
  double phi_bed, Z_bed;            /* of the whole bed (root attributes) */
  const snapshots *snaps;           /* the positions kept during the run */
} result_contents;

/*
 * Writes the result to path and its XDMF sidecar beside it, each
 * atomically (h5out_commit(), cli_atomic): the file is built in memory
 * and renamed into place when complete.  If the sidecar cannot be
 * written, the HDF5 file is removed again, so that a result is never
 * left without it.  Returns 0, or CLI_EXIT_FAILURE with the message
 * printed ("adem-deposit: output: cannot write '<path>': ...").
 */
int result_write(const char *path, const result_contents *c);

/* The sidecar's name for the result h5: "dir/name.h5" -> "dir/name.xdmf"
   (a name without an extension gets ".xdmf" added), in xdmf[0 .. size). */
void result_sidecar_path(const char *h5, char *xdmf, size_t size);

/* What a result file holds, read and checked. */
typedef struct result {
  char *creator;          /* root attribute, or NULL if absent */
  char *version;          /* adem_version, or NULL */
  char *configuration;    /* the run's 'key = value' lines */
  double L, r_p, w, z_wall;
  size_t n;               /* particles */
  double *x;              /* n x 3 centres, m */
  double *z;              /* n heights, m (the third column of x) */
  double *r;              /* n radii, m */
  size_t m;               /* contacts in contact */
  size_t *ci, *cj;        /* their particles; cj = ADEM_PACKING_WALL */
  double *F_n;            /* their normal forces, N (with --forces) */
  int stored;             /* /analysis read: adem-deposit's own values */
  double stored_z_lo, stored_z_hi, stored_phi, stored_Z;
} result;

/*
 * Reads and checks the result at path (normal forces and w only if
 * forces is not 0); fills *res.  Prints the message and returns
 * CLI_EXIT_FAILURE on failure; result_free(res) is then still needed.
 */
int result_read(const char *path, int forces, result *res);

/* Frees what result_read() filled in. */
void result_free(result *res);

/* result_read() for h5in_run_isolated(): reads, checks, forgets. */
typedef struct result_request {
  const char *path;
  int forces;
} result_request;
int result_probe(void *request);

#endif /* ADEM_TOOLS_RESULT_H */
