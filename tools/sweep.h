/*
 * sweep.h -- the sweep file of adem-sweep: a parameter study of
 * adem-deposit runs, read, checked and expanded into cases.
 * Tool-internal (not library API).
 *
 * The file has the lines of an adem-deposit configuration ("key = value",
 * '#' comments, blank lines), with three additions:
 *
 *     N     = 30                        # one value, as in adem-deposit
 *     U0    = 0.5, 1, 2, 4              # a list: one condition per value
 *     w     = linspace(0.01, 0.05, 5)   # 0.01, 0.02, ..., 0.05
 *     E     = logspace(1e7, 1e9, 3)     # 1e7, 1e8, 1e9 (geometric)
 *     seeds = 3                         # seeds 1, 2, 3 (or a list: 1, 5, 9)
 *
 *     [group lid]                       # a named group of conditions
 *     rebound = lid                     # overrides the line above it, for
 *                                       # this group only
 *
 * Keys before the first "[group NAME]" line are common to every group; a
 * key given in a group overrides the common one there.  Without group
 * lines there is one group, "all".  The cases of a group are the
 * cartesian product of its keys' values, in the order the keys first
 * appear (the first key varies slowest), times its seeds (innermost).  A
 * "condition" is a case without its seed: the runs of one condition differ
 * only in the random generator's seed.
 *
 * Invariants of an expanded sweep: cases are numbered 0, 1, ... in
 * expansion order (groups in file order); the cases of one condition are
 * consecutive, seeds in the order given; conditions are numbered likewise.
 * Every value text was accepted by config_set() for its key when read, so
 * only combinations (config_resolve()) can still be refused, which
 * sweep_case_config() reports naming the lines responsible.
 */
#ifndef ADEM_TOOLS_SWEEP_H
#define ADEM_TOOLS_SWEEP_H

#include <stddef.h>
#include <stdio.h>

#include "config.h"

/* One key's line: its values, as text config_set() accepts. */
typedef struct sweep_setting {
  char *key;
  char **values;           /* n_values texts; a range is expanded here */
  size_t n_values;
  unsigned long line;      /* of the sweep file */
} sweep_setting;

typedef struct sweep_group {
  char *name;
  unsigned long line;      /* of its "[group NAME]" line; 0 for "all" */
  /* What applies in this group: the common settings it does not override,
     with its own in their place, then its own new keys; pointers into
     the sweep's common settings and the group's own. */
  const sweep_setting **settings;
  size_t n_settings;
  unsigned long *seeds;
  size_t n_seeds;
  unsigned long seeds_line;   /* 0: the default, seeds = 1 */
  size_t n_conditions;        /* product of the settings' n_values */
  /* what the file says in this group, before the common part is merged */
  sweep_setting *own;
  size_t n_own;
} sweep_group;

typedef struct sweep_case {
  size_t group;
  size_t condition;           /* global, over all groups */
  unsigned long seed;
  const size_t *choice;       /* per setting of the group: the value used */
} sweep_case;

typedef struct sweep {
  char *name;                 /* the file, for messages */
  char *text;                 /* its whole text, NUL-terminated */
  size_t text_size;
  sweep_setting *common;
  size_t n_common;
  unsigned long common_seeds_line;
  unsigned long *common_seeds;
  size_t n_common_seeds;
  sweep_group *groups;
  size_t n_groups;
  sweep_case *cases;
  size_t n_cases;
  size_t n_conditions;
  size_t *choices;            /* storage of the cases' choice arrays */
} sweep;

/* At most this many cases [decided here: a hundred thousand runs of even
   ten seconds each are eleven days of one core; a larger sweep is more
   likely a mistake, and adem-sweep keeps each case's configuration text,
   about 1.5 kB, in memory]. */
#define SWEEP_MAX_CASES 100000

/*
 * Reads and expands the sweep file at path (at most 1 MiB of text).
 * Every error prints "<tool>: FILE:LINE: ..." naming the key and the
 * value and returns CLI_EXIT_USAGE; an unreadable file gives
 * CLI_EXIT_FAILURE.  On failure *s holds nothing (sweep_free() on it is
 * harmless).  Each value, a range's too, is checked alone (config_set());
 * the values of a case together are checked by sweep_case_config().
 */
int sweep_read_file(sweep *s, const char *path);

/* The same for text in memory; `name` stands for the file in messages. */
int sweep_read_buffer(sweep *s, const char *name, const char *data, size_t size);

void sweep_free(sweep *s);

/*
 * The resolved configuration of case c: adem-deposit's defaults, then
 * threads = 1 and checkpoint_seconds = SWEEP_CHECKPOINT_SECONDS, then the
 * case's settings and seed, output and checkpoint as given, then
 * config_resolve().  If that refuses the case, prints which line of the
 * sweep file is to blame (the settings without which the case would
 * resolve), then config_resolve()'s own message, and returns
 * CLI_EXIT_USAGE.
 */
#define SWEEP_CHECKPOINT_SECONDS 30.0
int sweep_case_config(const sweep *s, size_t c, const char *output,
                      const char *checkpoint, run_config *cfg);

/* The value text case c gives key, or NULL if its group does not set it
   (the seed is not a setting: see sweep_case.seed). */
const char *sweep_case_value(const sweep *s, size_t c, const char *key);

/* Whether key has a setting anywhere in the file (common or a group). */
int sweep_has_key(const sweep *s, const char *key);

/*
 * The id of case c: its number, zero-padded to the width of the largest
 * (at least 4 digits: "0000", "0001", ...), so that the case directories
 * sort in case order.  buf should hold SWEEP_ID_SIZE characters.
 */
#define SWEEP_ID_SIZE 16
void sweep_case_id(const sweep *s, size_t c, char *buf, size_t size);

/* The shortest "%g" text that reads back as exactly v, as config_print()
   writes numbers (so that a range's values read the same in run.cfg). */
void sweep_shortest_double(double v, char *text, size_t size);

#endif /* ADEM_TOOLS_SWEEP_H */
