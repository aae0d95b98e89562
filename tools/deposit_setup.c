/*
 * deposit_setup.c -- adem-deposit's command line and checkpoint file
 * (deposit_setup.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include <adem/adem.h>

#include "cli.h"
#include "config.h"
#include "deposit_setup.h"
#include "h5in.h"
#include "h5out.h"

/* The command line: adem-deposit's own options and the shared ones
   (cli.h).  Long options without a short form get codes above any
   character, so that optopt tells a short option from a long one in
   messages. */
enum { OPT_PRINT_CONFIG = CLI_OPT_OWN, OPT_HELP_CONFIG, OPT_RESUME };

static const struct option own_options[] = {
  { "config", required_argument, NULL, 'c' },
  { "resume", required_argument, NULL, OPT_RESUME },
  { "print-config", no_argument, NULL, OPT_PRINT_CONFIG },
  { "help-config", no_argument, NULL, OPT_HELP_CONFIG },
  { NULL, 0, NULL, 0 }
};

static const cli_shared_option shared_options[] = {
  { CLI_OPT_OUTPUT, NULL, "the HDF5 result (same as output=FILE)" },
  { CLI_OPT_JSON, NULL, "print the summary as JSON on stdout" },
  { CLI_OPT_QUIET, NULL, "no progress line (it is shown only on a terminal)" },
  { 0, NULL, NULL }
};

static void print_help(void);

static cli_option_table option_table = {
  .own = own_options, .shared = shared_options,
  .messages = CLI_MESSAGES_OPTION_FIRST, .print_help = print_help,
  .help_column = 22
};

static void print_help(void)
{
  printf(
    "Usage: adem-deposit [options] [key=value ...]\n"
    "\n"
    "Builds a packing of adhesive spheres by deposition (doc/model.md §8): N\n"
    "spheres released one by one at random (x, y) at height H above a\n"
    "substrate with speed U0, until the bed is at rest.  Then measures the\n"
    "volume fraction phi and coordination number Z of the bulk slab\n"
    "(doc/model.md §9) and writes everything to an HDF5 file with an XDMF\n"
    "sidecar (open the .xdmf in ParaView).\n"
    "\n"
    "With no arguments: the Table S2 case (N = 1000, r_p = 1 um, U0 = 0.5 m/s,\n"
    "w = 30 mJ/m^2, L = 20 r_p, H = 4 L), output adem-deposit.h5.\n"
    "\n"
    "Options:\n"
    "  -c, --config FILE   read 'key = value' lines from FILE (# comments);\n"
    "                      key=value arguments override it\n"
    "      --resume CKPT   continue the run saved in the checkpoint CKPT; only\n"
    "                      output, threads, checkpoint* and snapshot_every may\n"
    "                      be changed (key=value); the result is the same, bit\n"
    "                      for bit, as that of the run never interrupted; later\n"
    "                      checkpoints replace CKPT, which is removed when the\n"
    "                      run is complete (checkpoint=FILE to choose another)\n");
  cli_print_option_help(&option_table, CLI_OPT_OUTPUT);
  printf(
    "      --print-config  print the resolved configuration (every key) in\n"
    "                      the file format and exit without running\n"
    "      --help-config   list every key with unit, default and meaning\n");
  cli_print_option_help(&option_table, CLI_OPT_JSON);
  cli_print_option_help(&option_table, CLI_OPT_QUIET);
  cli_print_option_help(&option_table, CLI_OPT_HELP);
  cli_print_option_help(&option_table, CLI_OPT_VERSION);
  printf(
    "\n"
    "Examples:\n"
    "  adem-deposit                                # Table S2, L = 20 r_p\n"
    "  adem-deposit L=40e-6 seed=2 -o l40.h5       # Table S2, L = 40 r_p\n"
    "  adem-deposit U0=10 -o fast.h5               # a dense packing\n"
    "  adem-deposit --print-config > run.cfg; adem-deposit -c run.cfg\n"
    "\n"
    "Checkpoints: every checkpoint_seconds of wall time (600) or checkpoint_every\n"
    "steps the whole state is written to the checkpoint file (default: the\n"
    "output's name with .ckpt.h5), atomically: the previous one stays intact\n"
    "until the new one is complete.  SIGINT or SIGTERM: the current steps are\n"
    "finished, a checkpoint is written, and the run stops with a message saying\n"
    "how to resume.  After a complete run the checkpoint is removed.  If the run\n"
    "goes unstable (NaN, overlap > 0.5 r_p, speed > 100 U0) it stops and leaves\n"
    "its state in <checkpoint>.failed for inspection.  If a checkpoint cannot be\n"
    "written (disk full, file size limit) the run stops and the last good\n"
    "checkpoint is left as it was; if the result cannot be written at the end,\n"
    "the final state goes to the checkpoint, so that --resume only has to write\n"
    "the result again.  A checkpoint carries checksums: HDF5's Fletcher-32 on\n"
    "every dataset, and the values kept in attributes (which HDF5 does not\n"
    "checksum) again in checksummed datasets, compared on reading.  A damaged\n"
    "checkpoint is refused, never continued from.\n"
    "\n"
    "A sphere that rises above the release height is removed (rebound=remove,\n"
    "an open top), re-released (rerelease) or reflected (lid).  A run that\n"
    "stops at its time limit has formed no packing: the summary, the JSON\n"
    "(\"packing\": false) and the result (attribute packing = 0) say so.\n"
    "\n"
    "restructure=none is the ballistic-deposition limit, a reference and not a\n"
    "model of the paper: each sphere falls straight down from its release spot\n"
    "and is fixed where it first touches the substrate or a fixed sphere; there\n"
    "is no time stepping (the run ends \"placed\", at time 0).\n"
    "\n"
    "Exit status: 0 done; 1 the run or the output failed, or was interrupted\n"
    "(no output file is left behind); 2 bad command line or configuration\n"
    "(nothing was run).\n");
}

void snapshots_free(snapshots *s)
{
  size_t k;
  for (k = 0; k < s->count; k++)
    free(s->items[k].x);
  free(s->items);
}

/* The configuration as one text attribute: the --print-config text. */
char *config_text(const run_config *cfg)
{
  char *text = NULL;
  size_t size = 0;
  FILE *fp = open_memstream(&text, &size);
  if (fp == NULL)
    return NULL;
  config_print(cfg, fp);
  fclose(fp);
  return text;
}

/* ---------------------------------------------------------------- */
/* Checkpoints                                                      */
/* ---------------------------------------------------------------- */

/*
 * A checkpoint is an HDF5 file holding the configuration text, the
 * library's state (adem_deposit_save()) under the group /state, and the
 * snapshots taken so far.  Each array of the state is written under its
 * own name: one of rank 0 as an attribute of its group, any other as a
 * dataset, so that h5dump or h5py read every field (doc/C-reliability.md
 * lists them).  It is written like every output: in memory, then
 * atomically over the previous checkpoint, which therefore stays intact
 * until the new one is complete.
 *
 * Nothing damaged is continued from.  Every dataset carries HDF5's
 * Fletcher-32 checksum (h5out.h), which HDF5 checks as it reads; an
 * attribute carries none, so every value kept in one is written a second
 * time as text in a dataset: the configuration attribute as
 * /configuration_text (what --resume reads), and the rank-0 arrays of the
 * state -- the definitions of the world, model and deposition, the
 * counters -- as /state_scalars_text (scalars_text() below).  Reading
 * rebuilds that text from the attributes it read and refuses the file if
 * the two differ, naming the first attribute that does.
 */

/* The group that holds the library's state. */
#define STATE_GROUP "/state"
/* The checksummed copy of the state's attributes. */
#define SCALARS_TEXT "/state_scalars_text"

/*
 * The layout of the checkpoint file, its root attribute checkpoint_format
 * (the library's state within it has its own version, /state's
 * format_version).  Format 2 is the one with /state_scalars_text; a file
 * without checkpoint_format is of format 1, which has no such copy, and is
 * refused, as its attributes cannot be checked.
 */
#define CHECKPOINT_FORMAT 2u

/* Opens (creating it and its parents as needed) the group path, an
   absolute path; negative on failure. */
static hid_t open_group_path(hid_t file, const char *path)
{
  char prefix[512];
  size_t k, len = strlen(path);
  if (len >= sizeof prefix)
    return -1;
  for (k = 1; k <= len; k++) {
    if (k < len && path[k] != '/')
      continue;
    memcpy(prefix, path, k);
    prefix[k] = '\0';
    if (H5Lexists(file, prefix, H5P_DEFAULT) <= 0) {
      hid_t g = h5out_group(file, prefix);
      if (g < 0)
        return -1;
      H5Gclose(g);
    }
  }
  return H5Gopen2(file, path, H5P_DEFAULT);
}

/* One array of the state, written under /state. */
static int write_state_array(hid_t file, const adem_state_array *a)
{
  char path[512];
  const char *leaf = strrchr(a->name, '/');
  hid_t g;
  int failed;
  if (leaf == NULL) {
    snprintf(path, sizeof path, "%s", STATE_GROUP);
    leaf = a->name;
  } else {
    snprintf(path, sizeof path, "%s/%.*s", STATE_GROUP, (int)(leaf - a->name),
             a->name);
    leaf++;
  }
  if ((g = open_group_path(file, path)) < 0)
    return -1;
  if (a->rank == 0) {
    switch (a->type) {
    case ADEM_STATE_F64:
      failed = h5out_attr_double(g, leaf, *(const double *)a->data);
      break;
    case ADEM_STATE_U64:
      failed = h5out_attr_u64(g, leaf, *(const unsigned long long *)a->data);
      break;
    case ADEM_STATE_TEXT:
      failed = h5out_attr_text(g, leaf, a->data);
      break;
    default:
      failed = -1;
    }
  } else {
    switch (a->type) {
    case ADEM_STATE_F64:
      failed = h5out_doubles(g, leaf, a->data, a->rows, a->cols, a->units, NULL);
      break;
    case ADEM_STATE_U64:
      failed = a->cols != 1 ? -1 : h5out_u64s(g, leaf, a->data, a->rows, 1, NULL);
      break;
    case ADEM_STATE_BYTES:
      failed = h5out_bytes(g, leaf, a->data, a->rows, NULL);
      break;
    default:
      failed = -1;
    }
  }
  H5Gclose(g);
  return failed ? -1 : 0;
}

/* qsort() order of rank-0 arrays: by name. */
static int by_name(const void *a, const void *b)
{
  const adem_state_array *const *x = a, *const *y = b;
  return strcmp((*x)->name, (*y)->name);
}

/* One value of the text: exact, and one line whatever it holds. */
static void print_scalar(FILE *fp, const adem_state_array *a)
{
  const unsigned char *t;
  double d;
  switch (a->type) {
  case ADEM_STATE_F64:
    d = *(const double *)a->data;
    if (isnan(d)) {   /* %a does not show a NaN's payload; its bits do */
      unsigned long long bits;
      memcpy(&bits, &d, sizeof bits);
      fprintf(fp, "nan(0x%016llx)", bits);
    } else {
      fprintf(fp, "%a", d);
    }
    break;
  case ADEM_STATE_U64:
    fprintf(fp, "%llu", *(const unsigned long long *)a->data);
    break;
  case ADEM_STATE_TEXT:
    fputc('"', fp);
    for (t = a->data; *t != '\0'; t++)
      if (*t < 0x20 || *t >= 0x7f || *t == '"' || *t == '\\')
        fprintf(fp, "\\x%02x", *t);
      else
        fputc(*t, fp);
    fputc('"', fp);
    break;
  default:
    fprintf(fp, "(%s)", adem_state_type_name(a->type));
  }
}

/*
 * The canonical text of the state's rank-0 arrays, the ones a checkpoint
 * keeps in attributes: a line "name = value" for each, in strcmp() order
 * of the names (so that it does not depend on the order in which HDF5
 * lists a group's attributes), doubles in %a (hexadecimal: every bit of
 * the binary64, so the text is as exact as the attribute), integers in
 * decimal, texts in double quotes with '"', '\' and every byte outside
 * printable ASCII as \xHH.  For example
 *
 *     world/def/model/w = 0x1.eb851eb851eb8p-6
 *     world/steps = 120000
 *
 * malloc'ed; NULL if out of memory.
 */
static char *scalars_text(const adem_state *state)
{
  size_t n = adem_state_count(state), k, m = 0;
  const adem_state_array **scalars = malloc((n + 1) * sizeof *scalars);
  char *text = NULL;
  size_t size = 0;
  FILE *fp;
  if (scalars == NULL)
    return NULL;
  for (k = 0; k < n; k++)
    if (adem_state_get(state, k)->rank == 0)
      scalars[m++] = adem_state_get(state, k);
  qsort(scalars, m, sizeof *scalars, by_name);
  if ((fp = open_memstream(&text, &size)) != NULL) {
    for (k = 0; k < m; k++) {
      fprintf(fp, "%s = ", scalars[k]->name);
      print_scalar(fp, scalars[k]);
      fputc('\n', fp);
    }
    if (fclose(fp) != 0) {
      free(text);
      text = NULL;
    }
  }
  free(scalars);
  return text;
}

/* One line of a scalars_text(): its length, and its name and value (the
   parts before and after " = "; a line without one is all name). */
typedef struct {
  size_t len;
  int name_len, value_len;
  const char *value;
} scalar_line;

static scalar_line split_line(const char *line)
{
  scalar_line l;
  size_t k;
  l.len = strcspn(line, "\n");
  l.name_len = (int)l.len;
  l.value = line + l.len;
  l.value_len = 0;
  for (k = 0; k + 3 <= l.len; k++)
    if (memcmp(line + k, " = ", 3) == 0) {
      l.name_len = (int)k;
      l.value = line + k + 3;
      l.value_len = (int)(l.len - k - 3);
      break;
    }
  return l;
}

/*
 * Compares the text rebuilt from the attributes read (`read`) with the
 * checksummed copy (`copy`), both in scalars_text() order; on the first
 * line that differs leaves a message naming the attribute in f->error and
 * returns -1.
 */
static int check_scalars(h5in_file *f, const char *read, const char *copy)
{
  const char *r = read, *c = copy;
  while (*r != '\0' || *c != '\0') {
    scalar_line lr = split_line(r), lc = split_line(c);
    int order;
    if (lr.len == lc.len && strncmp(r, c, lr.len) == 0) {
      r += lr.len + (r[lr.len] == '\n');
      c += lc.len + (c[lc.len] == '\n');
      continue;
    }
    /* The first difference: the same name with another value, or an
       attribute that only one of the two has (the one whose name comes
       first: the other text, sorted, has passed it). */
    order = *r == '\0' ? 1 : *c == '\0' ? -1
          : strncmp(r, c, (size_t)(lr.name_len < lc.name_len ? lr.name_len
                                                             : lc.name_len));
    if (order == 0 && lr.name_len != lc.name_len)
      order = lr.name_len < lc.name_len ? -1 : 1;
    if (order == 0)
      snprintf(f->error, sizeof f->error, "'%s': attribute %s/%.*s is '%.*s', "
               "but its checksummed copy in %s says '%.*s': the file was "
               "damaged or edited after it was written (HDF5 checksums "
               "datasets, not attributes)", f->path, STATE_GROUP, lr.name_len,
               r, lr.value_len, lr.value, SCALARS_TEXT, lc.value_len, lc.value);
    else if (order < 0)
      snprintf(f->error, sizeof f->error, "'%s': attribute %s/%.*s is not in "
               "the checksummed copy %s: the file was damaged or edited after "
               "it was written", f->path, STATE_GROUP, lr.name_len, r,
               SCALARS_TEXT);
    else
      snprintf(f->error, sizeof f->error, "'%s': attribute %s/%.*s, listed in "
               "the checksummed copy %s, is missing: the file was damaged or "
               "edited after it was written", f->path, STATE_GROUP,
               lc.name_len, c, SCALARS_TEXT);
    return -1;
  }
  return 0;
}

int write_checkpoint(const run_config *cfg, const adem_deposit *dep,
                            const snapshots *snaps)
{
  const adem_world *w = adem_deposit_world_const(dep);
  adem_state *state = NULL;
  size_t k, rows = 0;
  adem_error err;
  hid_t file;
  char *text, *scalars;
  int failed;
  double *times = NULL, *x = NULL;
  unsigned long long *step = NULL, *count = NULL;

  if (adem_deposit_save(dep, &state, &err)) {
    cli_error("checkpoint: %s", err.message);
    return CLI_EXIT_FAILURE;
  }
  for (k = 0; k < snaps->count; k++)
    rows += snaps->items[k].n;
  text = config_text(cfg);
  scalars = scalars_text(state);
  file = h5out_create();
  times = malloc((snaps->count + 1) * sizeof *times);
  step = malloc((snaps->count + 1) * sizeof *step);
  count = malloc((snaps->count + 1) * sizeof *count);
  x = malloc((3 * rows + 1) * sizeof *x);
  failed = file < 0 || !text || !scalars || !times || !step || !count || !x;
  if (!failed) {
    size_t at = 0;
    for (k = 0; k < snaps->count; k++) {
      times[k] = snaps->items[k].time;
      step[k] = snaps->items[k].steps;
      count[k] = snaps->items[k].n;
      memcpy(x + 3 * at, snaps->items[k].x, 3 * snaps->items[k].n * sizeof *x);
      at += snaps->items[k].n;
    }
    failed = h5out_attr_text(file, "creator", "adem-deposit checkpoint") ||
             h5out_attr_u64(file, "checkpoint_format", CHECKPOINT_FORMAT) ||
             h5out_attr_text(file, "adem_version", adem_version()) ||
             h5out_attr_text(file, "configuration", text) ||
             h5out_attr_u64(file, "steps", adem_world_steps(w)) ||
             h5out_attr_double(file, "time", adem_world_time(w)) ||
             /* the text again as a dataset, which HDF5 checksums (an
                attribute it does not): a changed digit is then refused */
             h5out_bytes(file, "configuration_text", text, strlen(text),
                         "the configuration attribute, checksummed") ||
             h5out_bytes(file, SCALARS_TEXT + 1, scalars, strlen(scalars),
                         "every attribute under /state as 'name = value' "
                         "lines (doubles in %a), checksummed") ||
             h5out_u64s(file, "snapshot_step", step, snaps->count, 1, NULL) ||
             h5out_doubles(file, "snapshot_time", times, snaps->count, 1, "s", NULL) ||
             h5out_u64s(file, "snapshot_count", count, snaps->count, 1, NULL) ||
             h5out_doubles(file, "snapshot_position", x, rows, 3, "m",
                           "the snapshots' positions, one after another");
    for (k = 0; !failed && k < adem_state_count(state); k++)
      failed = write_state_array(file, adem_state_get(state, k));
  }
  adem_state_free(state);
  free(text);
  free(scalars);
  free(times);
  free(step);
  free(count);
  free(x);
  if (file < 0) {
    cli_error("checkpoint: cannot create it in memory");
    return CLI_EXIT_FAILURE;
  }
  return h5out_commit(file, failed, "checkpoint", cfg->checkpoint);
}

/* Groups of the state nest this deep at most (world/def/model: 3). */
#define STATE_DEPTH 8

/*
 * Reads every attribute and dataset under the group `group` of the file
 * into *state, named by its path below /state; each is read by the h5in
 * function for its type, with that function's checks.  Integers of one
 * byte are the BYTES arrays, other integers U64, floats F64, strings TEXT.
 */
static int read_state_group(h5in_file *f, const char *group, adem_state *state,
                            int depth)
{
  h5in_member *m = NULL;
  size_t count = 0, k, skip = strlen(STATE_GROUP) + 1;
  char path[512];
  adem_error err;
  int failed;
  if (depth > STATE_DEPTH) {
    snprintf(f->error, sizeof f->error, "'%s': group %s nests deeper than a "
             "checkpoint's state does", f->path, group);
    return -1;
  }
  if (h5in_members(f, group, &m, &count) != 0)
    return -1;
  failed = 0;
  for (k = 0; !failed && k < count; k++) {
    adem_state_array a;
    double d;
    unsigned long long u;
    char *text = NULL;
    void *data = NULL;
    size_t rows = 0, n;
    snprintf(path, sizeof path, "%s/%s", group, m[k].name);
    if (m[k].kind == H5IN_GROUP) {
      failed = read_state_group(f, path, state, depth + 1);
      continue;
    }
    memset(&a, 0, sizeof a);
    a.name = strlen(path) > skip ? path + skip : path;
    a.rows = a.cols = 1;
    if (m[k].kind == H5IN_ATTRIBUTE) {
      a.rank = 0;
      if (m[k].type_class == H5T_STRING) {
        failed = h5in_attr_text(f, group, m[k].name, &text) != 0;
        a.type = ADEM_STATE_TEXT;
        a.data = text;
      } else if (m[k].type_class == H5T_FLOAT) {
        failed = h5in_attr_double(f, group, m[k].name, &d) != 0;
        a.type = ADEM_STATE_F64;
        a.data = &d;
      } else {
        failed = h5in_attr_u64(f, group, m[k].name, &u) != 0;
        a.type = ADEM_STATE_U64;
        a.data = &u;
      }
    } else if (m[k].type_class == H5T_FLOAT) {
      a.type = ADEM_STATE_F64;
      a.rank = m[k].rank == 2 ? 2 : 1;
      a.cols = m[k].rank == 2 ? m[k].cols : 1;
      failed = h5in_doubles(f, path, a.cols, NULL, &rows, (double **)&data) != 0;
      a.rows = rows;
      a.data = data;
    } else {
      unsigned long long *v = NULL;
      a.rank = 1;
      failed = h5in_u64s(f, path, NULL, &rows, &v) != 0;
      a.rows = rows;
      a.data = data = v;
      if (!failed && m[k].type_class == H5T_INTEGER && m[k].type_size == 1) {
        unsigned char *b = (unsigned char *)v;
        a.type = ADEM_STATE_BYTES;
        for (n = 0; n < rows; n++)
          b[n] = (unsigned char)v[n];   /* in place: b[n] is read before written */
      } else {
        a.type = ADEM_STATE_U64;
      }
    }
    if (!failed && adem_state_add(state, &a, &err) != ADEM_OK) {
      snprintf(f->error, sizeof f->error, "'%s': %s", f->path, err.message);
      failed = 1;
    }
    free(text);
    free(data);
  }
  h5in_members_free(m, count);
  return failed ? -1 : 0;
}

/* The library's state of checkpoint f, or NULL with f->error set. */
static adem_state *read_state(h5in_file *f)
{
  adem_state *state;
  if (h5in_exists(f, STATE_GROUP) == 1) {
    hid_t id = H5Oopen(f->id, STATE_GROUP, H5P_DEFAULT);
    H5I_type_t kind = id >= 0 ? H5Iget_type(id) : H5I_BADID;
    if (id >= 0)
      H5Oclose(id);
    if (kind == H5I_DATASET) {
      snprintf(f->error, sizeof f->error, "'%s' is a checkpoint of an older adem: "
               "its state is one dataset of bytes (%s), a memory image of that "
               "adem's structs; this adem %s reads checkpoints of format %u, "
               "written field by field: resume it with the adem that wrote it",
               f->path, STATE_GROUP, adem_version(), ADEM_STATE_FORMAT);
      return NULL;
    }
  }
  if ((state = adem_state_alloc()) == NULL) {
    snprintf(f->error, sizeof f->error, "out of memory");
    return NULL;
  }
  if (read_state_group(f, STATE_GROUP, state, 0) != 0) {
    adem_state_free(state);
    return NULL;
  }
  return state;
}

void checkpoint_free(checkpoint *c)
{
  free(c->configuration);
  adem_state_free(c->state);
  snapshots_free(&c->snaps);
}

/* read_checkpoint() for h5in_run_isolated(): reads, checks, forgets. */
int probe_checkpoint(void *path)
{
  checkpoint c;
  int status = read_checkpoint(path, &c);
  if (status == 0)
    checkpoint_free(&c);
  return status;
}

/* A dataset of text, as h5out_bytes() writes it, into *text (malloc'ed,
   NUL-terminated); -1 with f->error set. */
static int read_text(h5in_file *f, const char *name, char **text)
{
  unsigned long long *bytes = NULL;
  size_t n = 0, k;
  *text = NULL;
  if (h5in_u64s(f, name, NULL, &n, &bytes) != 0)
    return -1;
  for (k = 0; k < n; k++)
    if (bytes[k] == 0 || bytes[k] > 255) {
      snprintf(f->error, sizeof f->error, "'%s': dataset %s holds %llu at %lu, "
               "not a character of text", f->path, name, bytes[k],
               (unsigned long)k);
      free(bytes);
      return -1;
    }
  if ((*text = malloc(n + 1)) == NULL) {
    snprintf(f->error, sizeof f->error, "out of memory");
    free(bytes);
    return -1;
  }
  for (k = 0; k < n; k++)
    (*text)[k] = (char)bytes[k];
  (*text)[n] = '\0';
  free(bytes);
  return 0;
}

/* Whether f is a checkpoint file of CHECKPOINT_FORMAT; -1 with f->error
   set if not. */
static int check_format(h5in_file *f)
{
  unsigned long long format;
  if (H5Aexists_by_name(f->id, "/", "checkpoint_format", H5P_DEFAULT) <= 0) {
    snprintf(f->error, sizeof f->error, "'%s' is a checkpoint of an older "
             "adem-deposit: it has no attribute checkpoint_format (file format "
             "1), nor a checksummed copy of the attributes under %s; this adem "
             "%s reads checkpoint files of format %u: resume it with the adem "
             "that wrote it", f->path, STATE_GROUP, adem_version(),
             CHECKPOINT_FORMAT);
    return -1;
  }
  if (h5in_attr_u64(f, "/", "checkpoint_format", &format) != 0)
    return -1;
  if (format != CHECKPOINT_FORMAT) {
    snprintf(f->error, sizeof f->error, "'%s' is a checkpoint file of format "
             "%llu; this adem %s reads format %u: resume it with the adem "
             "that wrote it", f->path, format, adem_version(),
             CHECKPOINT_FORMAT);
    return -1;
  }
  return 0;
}

int read_checkpoint(const char *path, checkpoint *c)
{
  h5in_file f;
  char *creator = NULL, *scalars = NULL, *rebuilt = NULL;
  unsigned long long *step = NULL, *count = NULL;
  double *times = NULL, *x = NULL;
  size_t rows, n_snap = 0, n_x = 0, k, at = 0;
  int ok;
  memset(c, 0, sizeof *c);
  if (h5in_open(&f, path) != 0) {
    cli_error("--resume: %s", f.error);
    return CLI_EXIT_FAILURE;
  }
  ok = h5in_attr_text(&f, "/", "creator", &creator) == 0;
  if (ok && strcmp(creator, "adem-deposit checkpoint") != 0) {
    snprintf(f.error, sizeof f.error, "'%s' was written by '%s', not as an "
             "adem-deposit checkpoint", path, creator);
    ok = 0;
  }
  ok = ok && check_format(&f) == 0 &&
       read_text(&f, "/configuration_text", &c->configuration) == 0 &&
       read_text(&f, SCALARS_TEXT, &scalars) == 0 &&
       h5in_u64s(&f, "/snapshot_step", NULL, &n_snap, &step) == 0 &&
       h5in_u64s(&f, "/snapshot_count", &n_snap, &rows, &count) == 0 &&
       h5in_doubles(&f, "/snapshot_time", 1, &n_snap, &rows, &times) == 0 &&
       h5in_doubles(&f, "/snapshot_position", 3, NULL, &n_x, &x) == 0;
  if (ok) {
    c->state = read_state(&f);
    ok = c->state != NULL;
  }
  /* The attributes read against their checksummed copy. */
  if (ok) {
    rebuilt = scalars_text(c->state);
    ok = rebuilt != NULL && check_scalars(&f, rebuilt, scalars) == 0;
  }
  if (ok) {
    c->snaps.items = malloc((n_snap + 1) * sizeof *c->snaps.items);
    ok = c->snaps.items != NULL;
    for (k = 0; ok && k < n_snap; k++) {
      snapshot *sn = &c->snaps.items[k];
      if (count[k] > n_x - at) {
        snprintf(f.error, sizeof f.error, "'%s': the snapshots hold more positions "
                 "than /snapshot_position has", path);
        ok = 0;
        break;
      }
      sn->n = (size_t)count[k];
      sn->steps = (size_t)step[k];
      sn->time = times[k];
      sn->x = malloc((3 * sn->n + 1) * sizeof *sn->x);
      if (sn->x == NULL) {
        ok = 0;
        break;
      }
      memcpy(sn->x, x + 3 * at, 3 * sn->n * sizeof *sn->x);
      at += sn->n;
      c->snaps.count = k + 1;
    }
    c->snaps.cap = n_snap + 1;
  }
  if (!ok)
    cli_error("--resume: %s", f.error[0] ? f.error : "out of memory");
  h5in_close(&f);
  free(creator);
  free(scalars);
  free(rebuilt);
  free(step);
  free(count);
  free(times);
  free(x);
  if (!ok) {
    checkpoint_free(c);
    return CLI_EXIT_FAILURE;
  }
  return 0;
}

/*
 * Keys that may change on --resume: they do not touch the simulation
 * (threads cannot change a result: world.h).  Every other key must be
 * as the checkpoint has it.
 */
static int key_may_change(const char *line)
{
  static const char *const keys[] = { "output", "threads", "checkpoint",
                                      "checkpoint_every", "checkpoint_seconds",
                                      "snapshot_every" };
  size_t k, len;
  for (k = 0; k < sizeof keys / sizeof keys[0]; k++) {
    len = strlen(keys[k]);
    if (strncmp(line, keys[k], len) == 0 && (line[len] == ' ' || line[len] == '='))
      return 1;
  }
  return 0;
}

/* Compares two resolved configurations line by line (config_print()). */
static int same_run(const run_config *saved, const run_config *now)
{
  char *a = config_text(saved), *b = config_text(now), *la, *lb, *sa, *sb;
  int same = 1;
  if (a == NULL || b == NULL) {
    free(a);
    free(b);
    cli_error("out of memory comparing configurations");
    return 0;
  }
  la = strtok_r(a, "\n", &sa);
  lb = strtok_r(b, "\n", &sb);
  while (la && lb) {
    if (strcmp(la, lb) != 0 && !key_may_change(la)) {
      cli_error("--resume: the checkpoint was made with '%s' but this run has '%s'; "
                "only output, threads, checkpoint, checkpoint_every, "
                "checkpoint_seconds and snapshot_every may change", la, lb);
      same = 0;
      break;
    }
    la = strtok_r(NULL, "\n", &sa);
    lb = strtok_r(NULL, "\n", &sb);
  }
  free(a);
  free(b);
  return same;
}

/* ---------------------------------------------------------------- */
/* The command line                                                 */
/* ---------------------------------------------------------------- */

int deposit_parse_options(int argc, char **argv, run_config *cfg,
                          deposit_options *o, checkpoint *ckpt)
{
  const char *config_file = NULL, *output = NULL;
  run_config saved;
  int c, status, i;
  while ((c = cli_next_option(argc, argv, &option_table)) != -1) {
    switch (c) {
    case 'c': config_file = optarg; break;
    case CLI_OPT_OUTPUT: output = optarg; break;
    case OPT_RESUME: o->resume = optarg; break;
    case OPT_PRINT_CONFIG: o->print_config = 1; break;
    case OPT_HELP_CONFIG: config_print_help(stdout); o->done = 1; return 0;
    case CLI_OPT_JSON: o->json = 1; break;
    case CLI_OPT_QUIET: o->quiet = 1; break;
    case CLI_OPTION_DONE: o->done = 1; return 0;   /* --help, --version */
    default:   /* CLI_BAD_OPTION: cli_next_option() has said why */
      return CLI_EXIT_USAGE;
    }
  }
  if (o->resume) {
    if (config_file) {
      cli_error("--resume and --config: a resumed run takes its configuration "
                "from the checkpoint (key=value may change output, threads, ...)");
      return CLI_EXIT_USAGE;
    }
    /* A damaged file can crash HDF5 itself: read it first in a child
       process (h5in.h), then, if that went well, here. */
    if ((status = h5in_run_isolated(o->resume, probe_checkpoint,
                                    (void *)o->resume)) != 0 ||
        (status = read_checkpoint(o->resume, ckpt)) != 0)
      return status;
    saved = config_default();
    if (config_read_buffer(&saved, o->resume, ckpt->configuration,
                           strlen(ckpt->configuration)) != 0 ||
        config_resolve(&saved) != 0) {
      /* What was valid when it was written is not now: not the user's
         command line at fault, but the file (or another adem's keys). */
      cli_error("--resume '%s': the configuration stored in the checkpoint is "
                "refused (above): the file is damaged or from another adem",
                o->resume);
      return CLI_EXIT_FAILURE;
    }
    /* The run goes on in the file it was resumed from: its later
       checkpoints replace CKPT, and CKPT is removed when the run is
       complete; the file named in the stored configuration (the original,
       if CKPT is a copy) is left alone.  checkpoint=FILE overrides. */
    if ((status = config_set(&saved, "checkpoint", o->resume, "--resume")) != 0)
      return status;
    *cfg = saved;
  } else if (config_file && (status = config_read_file(cfg, config_file)) != 0) {
    return status;
  }
  for (i = optind; i < argc; i++)
    if ((status = config_set_argument(cfg, argv[i])) != 0)
      return status;
  if (output && (status = config_set(cfg, "output", output, "--output")) != 0)
    return status;
  if ((status = config_resolve(cfg)) != 0)
    return status;
  if (o->resume && !same_run(&saved, cfg))
    return CLI_EXIT_USAGE;
  return 0;
}
