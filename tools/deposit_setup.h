/*
 * deposit_setup.h -- adem-deposit's parts outside the run (tool-internal):
 * the command line, read into the run's configuration, and the
 * checkpoint file, written during a run and read back by --resume.
 * Apart from adem-deposit.c, fuzz/fuzz_args.c links them, so that the
 * fuzz target tests the tool's own parsing.
 */
#ifndef ADEM_TOOLS_DEPOSIT_SETUP_H
#define ADEM_TOOLS_DEPOSIT_SETUP_H

#include <stddef.h>

#include <adem/adem.h>

#include "config.h"

/* What the command line asks for besides the configuration. */
typedef struct deposit_options {
  int print_config, quiet, json;
  const char *resume;          /* --resume CHECKPOINT, or NULL */
  int done;                    /* --help, --help-config or --version was
                                  handled: exit with CLI_EXIT_OK */
} deposit_options;

/* Positions kept every snapshot_every steps, for the result file. */
typedef struct {
  size_t steps;
  double time;
  size_t n;
  double *x;        /* n x 3 */
} snapshot;

typedef struct {
  snapshot *items;
  size_t count, cap;
} snapshots;

/* Frees the snapshots and their positions. */
void snapshots_free(snapshots *s);

/* The resolved configuration as text, as --print-config prints it
   (malloc'ed; NULL if out of memory). */
char *config_text(const run_config *cfg);

/* What a checkpoint holds, read back. */
typedef struct {
  char *configuration;
  adem_state *state;           /* the library's state (adem_deposit_load()) */
  snapshots snaps;
} checkpoint;

void checkpoint_free(checkpoint *c);

/*
 * Writes the checkpoint of the run to cfg->checkpoint, atomically (the
 * previous one stays intact until the new one is complete).  0, or
 * CLI_EXIT_FAILURE with the message printed.
 */
int write_checkpoint(const run_config *cfg, const adem_deposit *dep,
                     const snapshots *snaps);

/* Reads and checks the checkpoint at path into *c (all of it, or nothing:
   checkpoint_free() is safe either way): its format, every dataset's
   checksum, and the attributes under /state against their checksummed
   copy.  0, or CLI_EXIT_FAILURE with the message printed ("--resume:
   ..."). */
int read_checkpoint(const char *path, checkpoint *c);

/* read_checkpoint() for h5in_run_isolated(): path is the file's. */
int probe_checkpoint(void *path);

/*
 * Parses the command line: -c FILE, --resume CKPT (read into *ckpt, its
 * configuration into *cfg), then every key=value argument and -o, then
 * resolves *cfg.  --help, --help-config and --version print and set
 * o->done.  Returns 0, or CLI_EXIT_USAGE / CLI_EXIT_FAILURE with the
 * message printed.  *o and *ckpt must start zeroed, *cfg at
 * config_default().
 */
int deposit_parse_options(int argc, char **argv, run_config *cfg,
                          deposit_options *o, checkpoint *ckpt);

#endif /* ADEM_TOOLS_DEPOSIT_SETUP_H */
