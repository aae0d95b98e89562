/*
 * adem-sweep -- run a parameter study of adem-deposit depositions: read a
 * sweep file (sweep.h), run every case it expands to, and tabulate the
 * results (summary.csv, aggregate.csv, summary.h5).
 *
 * Why it is built this way:
 *
 *   - Each case is one adem-deposit child process on one thread, not a
 *     call into the library.  A case is then exactly what a user gets from
 *     `adem-deposit -c OUT/cases/ID/run.cfg`, with its checkpoints, its
 *     guards and its HDF5 result; a case that crashes or is killed takes
 *     nothing else with it; and independent runs on separate cores scale
 *     better than one run's threads.
 *   - Everything that can be wrong with the sweep file is found before
 *     anything is written: every value (config_set()) and every expanded
 *     case (config_resolve()), so a typo in case 900 does not surface
 *     after 899 runs.
 *   - Nothing is lost or counted twice.  A case is done exactly when its
 *     OUT/cases/ID/result.json exists: the child's JSON summary goes to
 *     result.json.part and is renamed only after the child exited 0.  A
 *     rerun of the same command keeps the done cases, resumes the others
 *     from their checkpoints (adem-deposit --resume, bit for bit the run
 *     never interrupted) and runs the rest.  OUT/cases.txt holds the
 *     expanded case list; a sweep file that no longer expands to it is
 *     refused rather than mixed with the old results.  Every table is
 *     written atomically (cli_atomic, h5out_commit()).
 *   - With MPI, rank 0 hands cases out one at a time to the ranks that
 *     ask (a slow case does not hold up a queue), and the workers run
 *     them as above; OUT must then be on a file system every rank sees.
 *
 * The invariant the tables rest on: a condition's cases are consecutive
 * (sweep.h), so the aggregate is one pass over the summary's rows.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <dirent.h>

#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <hdf5.h>

#ifdef ADEM_SWEEP_MPI
#include <mpi.h>
#endif

#include <adem/adem.h>

#include "cli.h"
#include "config.h"
#include "h5out.h"
#include "sweep.h"

/* How often the scheduler looks at its children (and MPI messages):
   often enough that a finished case is replaced at once on the scale of
   a deposition (0.1 s and up), rarely enough to cost nothing. */
#define POLL_NANOSECONDS 20000000L

/* What a case's run came to, as a code that fits an MPI message: 0 done,
   1 ... 255 adem-deposit's exit status, or one of these. */
enum {
  RUN_SIGNALLED = 256,       /* + the signal that killed it */
  RUN_NOT_KEPT = 512,        /* exited 0, but result.json could not be kept */
  RUN_NOT_STARTED = 513,     /* the child could not be created */
  RUN_INTERRUPTED = 514      /* stopped by a signal to the sweep: to resume */
};

typedef enum { CASE_PENDING, CASE_RUNNING, CASE_DONE, CASE_FAILED } case_status;

typedef struct {
  case_status status;
  char *config;       /* its run.cfg text (config_print()) */
  char *json;         /* done: the result.json text */
  char *tail;         /* failed: the end of its stderr.log */
  int code;           /* failed: the RUN_* code or exit status */
  double wall;        /* seconds this sweep spent on it (0: not run now) */
} case_state;

typedef struct {
  const char *file;               /* the sweep file */
  char out[CONFIG_PATH_MAX];      /* OUT */
  char deposit[CONFIG_PATH_MAX];  /* the adem-deposit executable */
  const char *deposit_from;       /* "--deposit", "ADEM_DEPOSIT" or NULL */
  size_t jobs;
  int quiet, list, stop;          /* stop: --help or --version was printed */
} options;

/* The state of one sweep while it runs. */
typedef struct {
  const sweep *sw;
  const options *o;
  case_state *cases;
  size_t n_done, n_failed, n_running;
  size_t workers;
  double wall_sum;                /* over the cases finished in this run */
  size_t n_timed;
  int tty, line_open;             /* a progress line is on the terminal */
} sweep_run;

static volatile sig_atomic_t interrupted = 0;

static void on_signal(int sig)
{
  interrupted = sig;
}

/* The command line: adem-sweep's own options and the shared ones (cli.h). */
enum { OPT_DEPOSIT = CLI_OPT_OWN, OPT_LIST };

static const struct option own_options[] = {
  { "jobs", required_argument, NULL, 'j' },
  { "deposit", required_argument, NULL, OPT_DEPOSIT },
  { "list", no_argument, NULL, OPT_LIST },
  { NULL, 0, NULL, 0 }
};

static const cli_shared_option shared_options[] = {
  { CLI_OPT_OUTPUT, "DIR", "where everything goes (default: FILE without its\n"
                           "extension, plus .results)" },
  { CLI_OPT_QUIET, NULL, "no progress (a line on a terminal, else a line per\n"
                         "finished case) and no closing line" },
  { 0, NULL, NULL }
};

static void print_help(void);

static cli_option_table option_table = {
  .own = own_options, .shared = shared_options,
  .messages = CLI_MESSAGES_SENTENCE, .print_help = print_help,
  .help_column = 22
};

static void print_help(void)
{
  printf(
    "Usage: adem-sweep [options] FILE\n"
    "\n"
    "Runs a parameter study of adem-deposit depositions: every case the sweep\n"
    "file FILE expands to, each as one single-thread adem-deposit run, -j at a\n"
    "time (or spread over MPI ranks), then tabulates the results.\n"
    "\n"
    "The sweep file has the lines of an adem-deposit configuration ('key =\n"
    "value', '#' comments; adem-deposit --help-config lists the keys), where a\n"
    "value may also be a list or a range:\n"
    "\n"
    "    N     = 30\n"
    "    H     = 20e-6\n"
    "    U0    = 0.5, 1, 2, 4               # a list\n"
    "    w     = linspace(0.01, 0.05, 5)    # 0.01, 0.02, 0.03, 0.04, 0.05\n"
    "    E     = logspace(1e7, 1e9, 3)      # 1e7, 1e8, 1e9 (a geometric range)\n"
    "    seeds = 3                          # seeds 1, 2, 3; or a list: 1, 5, 9\n"
    "\n"
    "    [group lid]                        # an optional named group:\n"
    "    rebound = lid, rerelease           # overrides the keys above for it\n"
    "\n"
    "Ranges include both ends and need n >= 2; logspace's a and b are the\n"
    "values themselves (> 0), not their logarithms.  Keys before the first\n"
    "'[group NAME]' line are common to every group; without group lines there\n"
    "is one group, 'all'.  The cases of a group are every combination of its\n"
    "keys' values (the first key varies slowest), each run with every seed\n"
    "(default: seeds = 1).  A condition is a case without its seed.  seed,\n"
    "output, checkpoint and threads are not allowed: adem-sweep sets them.  Each\n"
    "case gets checkpoint_seconds = %g unless the file sets it.\n"
    "\n", SWEEP_CHECKPOINT_SECONDS);
  /* (two strings: C99 promises only 4095 characters in one) */
  printf("Options:\n");
  cli_print_option_help(&option_table, CLI_OPT_OUTPUT);
  printf(
    "  -j, --jobs N        run N cases at a time (default: every core)\n"
    "      --deposit PATH  the adem-deposit to run (default: $ADEM_DEPOSIT, or\n"
    "                      the adem-deposit beside adem-sweep)\n"
    "      --list          print the cases and exit, running and writing nothing\n");
  cli_print_option_help(&option_table, CLI_OPT_QUIET);
  cli_print_option_help(&option_table, CLI_OPT_HELP);
  cli_print_option_help(&option_table, CLI_OPT_VERSION);
  printf(
    "\n"
    "Outputs, in DIR:\n"
    "  cases/ID/           one directory per case (ID = 0000, 0001, ...): run.cfg\n"
    "                      (the case's adem-deposit configuration), result.h5\n"
    "                      and .xdmf, result.json (adem-deposit --json), and\n"
    "                      stderr.log\n"
    "  summary.csv         one row per case: case, group, every key of the\n"
    "                      resolved configuration, Ad, end, packing (1/0), phi,\n"
    "                      Z, P_Z0 ... P_Z12 (the last is Z >= 12), phi_bed and\n"
    "                      Z_bed (the whole bed, not the slab), released,\n"
    "                      left, held, steps, time (simulated, s), wall_time (s),\n"
    "                      moved_per_step (spheres stepped per step), the\n"
    "                      particle-steps by phase steps_flight,\n"
    "                      steps_bed_stepped and steps_bed_asleep,\n"
    "                      adem_version, adem_commit (the commit of the adem that\n"
    "                      ran the case), status (done, failed or pending)\n"
    "  aggregate.csv       one row per group and condition: the keys that vary,\n"
    "                      n_seeds, n_done, n_packing (runs at rest), n_measured\n"
    "                      (packings with a bulk slab), the mean and standard\n"
    "                      error (sample std / sqrt(n)) of phi and Z over the\n"
    "                      measured packings only -- a run stopped at its time\n"
    "                      limit is never averaged in -- and a note\n"
    "  summary.h5          both tables, a group each (/summary, /aggregate), one\n"
    "                      dataset per column; and the sweep file's text\n"
    "  failures.txt        the end of each failed case's stderr.log\n"
    "  cases.txt           the expanded case list, to recognise the sweep\n"
    "  .lock               held while a sweep runs in DIR: a second one is refused\n"
    "Every table is written under a temporary name and renamed when complete.\n"
    "\n"
    "Resuming: run the same command again after the sweep was stopped (even\n"
    "kill -9): done cases are kept, interrupted ones resume from their\n"
    "checkpoint (cases/ID/result.ckpt.h5), bit for bit, failed and unstarted\n"
    "ones run.  If FILE no longer expands to the cases in DIR, it is refused.\n"
    "SIGINT or SIGTERM: the running cases write a checkpoint and stop.\n"
    "\n"
    "MPI (when built with it): mpirun -n K adem-sweep FILE runs the sweep on K\n"
    "ranks: rank 0 hands the cases out one at a time, the K - 1 others run\n"
    "them (one at a time each).  DIR must be on a file system every rank sees.\n"
    "With one rank, or started without mpirun, the cases run locally (-j).\n"
    "This adem-sweep was built %s MPI.\n"
    "\n"
    "Exit status: 0 every case done; 1 a case failed, the sweep was interrupted\n"
    "or an output could not be written (the tables say which cases are done);\n"
    "2 bad command line or sweep file (nothing was run or written).\n",
#ifdef ADEM_SWEEP_MPI
    "with"
#else
    "without"
#endif
    );
}

/* ---------------------------------------------------------------- */
/* Small helpers                                                    */
/* ---------------------------------------------------------------- */

static double wall_clock(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void pause_briefly(void)
{
  struct timespec t = { 0, POLL_NANOSECONDS };
  nanosleep(&t, NULL);   /* a signal ending it early is what we want */
}

/* OUT/cases/ID/name (name "" for the directory itself). */
static void case_path(const char *out, const char *id, const char *name,
                      char *buf, size_t size)
{
  snprintf(buf, size, "%s/cases/%s%s%s", out, id, name[0] ? "/" : "", name);
}

/*
 * Reads a whole (small) file into a NUL-terminated *text.  Returns 0; -1
 * if it does not exist (nothing printed); CLI_EXIT_FAILURE with a message
 * for any other error.
 */
static int read_text(const char *path, char **text)
{
  FILE *fp = fopen(path, "r");
  char *data = NULL;
  size_t size = 0, cap = 0, got;
  *text = NULL;
  if (fp == NULL) {
    if (errno == ENOENT)
      return -1;
    cli_error("cannot read '%s': %s", path, strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  do {
    if (size + 4096 + 1 > cap) {
      char *bigger = realloc(data, cap = 2 * cap + 4096 + 1);
      if (bigger == NULL) {
        free(data);
        fclose(fp);
        cli_error("cannot read '%s': out of memory", path);
        return CLI_EXIT_FAILURE;
      }
      data = bigger;
    }
    got = fread(data + size, 1, 4096, fp);
    size += got;
  } while (got > 0);
  if (ferror(fp)) {
    cli_error("cannot read '%s': %s", path, strerror(errno));
    free(data);
    fclose(fp);
    return CLI_EXIT_FAILURE;
  }
  fclose(fp);
  data[size] = '\0';
  *text = data;
  return 0;
}

/* Writes text to path atomically (cli_atomic); prints on failure. */
static int write_text(const char *path, const char *text)
{
  cli_atomic out;
  int status;
  if ((status = cli_atomic_open(&out, NULL, path)) != 0)
    return status;
  fputs(text, out.fp);
  return cli_atomic_commit(&out);
}

/* Makes a directory; an existing one is fine. */
static int make_directory(const char *path)
{
  struct stat st;
  if (mkdir(path, 0777) == 0)
    return 0;
  if (errno == EEXIST && stat(path, &st) == 0 && S_ISDIR(st.st_mode))
    return 0;
  cli_error("cannot create the directory '%s': %s", path,
            errno == EEXIST ? "a file of that name is in the way" : strerror(errno));
  return CLI_EXIT_FAILURE;
}

/*
 * Removes the temporaries an interrupted writer left in dir: the
 * ".<name>.tmpXXXXXX" files of cli_atomic (cli.h), which adem-deposit and
 * adem-sweep both write through.  Only ever called on a directory no
 * process of this sweep is writing in.
 */
static int remove_temporaries(const char *dir)
{
  DIR *d = opendir(dir);
  struct dirent *e;
  char path[CONFIG_PATH_MAX + 300];
  int status = 0;
  if (d == NULL) {
    cli_error("cannot list '%s': %s", dir, strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  while ((e = readdir(d)) != NULL) {
    const char *tmp = strstr(e->d_name, ".tmp");
    if (e->d_name[0] != '.' || tmp == NULL || strlen(tmp) != 10)
      continue;
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if (remove(path) != 0 && errno != ENOENT) {
      cli_error("cannot remove the temporary '%s': %s", path, strerror(errno));
      status = CLI_EXIT_FAILURE;
    }
  }
  closedir(d);
  return status;
}

/* ---------------------------------------------------------------- */
/* adem-deposit's JSON summary                                      */
/* ---------------------------------------------------------------- */

/*
 * adem-deposit --json prints one flat object, one "key": value per line
 * (print_summary() in adem-deposit.c); these read just that.  The needle
 * "key": cannot occur inside a JSON string, where every '"' is escaped.
 */
static const char *json_find(const char *json, const char *key)
{
  char needle[64];
  const char *at;
  snprintf(needle, sizeof needle, "\"%s\":", key);
  if ((at = strstr(json, needle)) == NULL)
    return NULL;
  at += strlen(needle);
  while (*at == ' ')
    at++;
  return at;
}

/* Copies the token at `at` (a number, true, false or null) up to the next
   ',', ']', '}' or line end into buf. */
static void json_token_at(const char *at, char *buf, size_t size)
{
  size_t len = strcspn(at, ",]}\n");
  while (len > 0 && at[len - 1] == ' ')
    len--;
  snprintf(buf, size, "%.*s", (int)len, at);
}

/*
 * The value of key as text: a string unescaped (\uXXXX beyond ASCII
 * becomes '?'); a number, true or false as written; null, or a missing
 * key, as "".  For an array, item `index` of it (index -1 otherwise).
 */
static void json_value(const char *json, const char *key, int index, char *buf,
                       size_t size)
{
  const char *at = json_find(json, key);
  size_t n = 0;
  buf[0] = '\0';
  if (at == NULL || size == 0)
    return;
  if (*at == '"') {
    for (at++; *at && *at != '"' && n + 1 < size; at++) {
      char c = *at;
      if (c == '\\' && at[1]) {
        at++;
        switch (*at) {
        case 'n': c = '\n'; break;
        case 't': c = '\t'; break;
        case 'r': c = '\r'; break;
        case 'b': c = '\b'; break;
        case 'f': c = '\f'; break;
        case 'u': {
          static const char hex[] = "0123456789abcdefABCDEF";
          unsigned code = '?';
          if (strspn(at + 1, hex) >= 4 && sscanf(at + 1, "%4x", &code) == 1)
            at += 4;
          c = code < 0x80 ? (char)code : '?';
          break;
        }
        default: c = *at;   /* \" \\ \/ */
        }
      }
      buf[n++] = c;
    }
    buf[n] = '\0';
    return;
  }
  if (*at == '[') {
    const char *close = strchr(at, ']');
    int k;
    if (index < 0 || close == NULL)
      return;
    for (at++, k = 0; k < index; k++) {
      at = strchr(at, ',');
      if (at == NULL || at > close)
        return;
      at++;
    }
    while (*at == ' ')
      at++;
    if (at >= close)
      return;
  }
  json_token_at(at, buf, size);
  if (strcmp(buf, "null") == 0)
    buf[0] = '\0';
}

/* Whether text is a whole adem-deposit summary: an object, closed, with
   its first and last keys (a file cut short fails this). */
static int json_complete(const char *text)
{
  size_t len = strlen(text);
  while (len > 0 && (text[len - 1] == '\n' || text[len - 1] == ' '))
    len--;
  return text[0] == '{' && len > 0 && text[len - 1] == '}' &&
         json_find(text, "adem_version") != NULL && json_find(text, "packing") != NULL &&
         json_find(text, "threads") != NULL;
}

/* ---------------------------------------------------------------- */
/* Running one case                                                 */
/* ---------------------------------------------------------------- */

/*
 * Starts adem-deposit on case `id` of OUT: resumed from its checkpoint if
 * there is one, else from run.cfg:
 *
 *   adem-deposit -c CASE/run.cfg -q --json -o CASE/result.h5 checkpoint=CASE/result.ckpt.h5
 *   adem-deposit --resume CASE/result.ckpt.h5 -q --json -o CASE/result.h5 checkpoint=...
 *
 * (the case's checkpoint_seconds is in run.cfg, and in the checkpoint).
 * Its stdout goes to CASE/result.json.part, its stderr to the end of
 * CASE/stderr.log after a line naming the attempt; stdin is /dev/null.
 * Returns the child's pid, or -1 with a message.
 */
static pid_t case_start(const char *out, const char *id, const char *deposit)
{
  char dir[CONFIG_PATH_MAX], cfg[CONFIG_PATH_MAX + 16], result[CONFIG_PATH_MAX + 16],
       ckpt[CONFIG_PATH_MAX + 16], part[CONFIG_PATH_MAX + 24], log[CONFIG_PATH_MAX + 16],
       ckpt_key[CONFIG_PATH_MAX + 32];
  char *argv[10];
  struct stat st;
  int resume, null_fd, out_fd, log_fd, n = 0;
  pid_t pid;
  time_t now = time(NULL);
  char stamp[64];

  case_path(out, id, "", dir, sizeof dir);
  snprintf(cfg, sizeof cfg, "%s/run.cfg", dir);
  snprintf(result, sizeof result, "%s/result.h5", dir);
  snprintf(ckpt, sizeof ckpt, "%s/result.ckpt.h5", dir);
  snprintf(part, sizeof part, "%s/result.json.part", dir);
  snprintf(log, sizeof log, "%s/stderr.log", dir);
  snprintf(ckpt_key, sizeof ckpt_key, "checkpoint=%s", ckpt);
  if (remove_temporaries(dir) != 0)
    return -1;
  resume = stat(ckpt, &st) == 0;
  argv[n++] = "adem-deposit";
  if (resume) {
    argv[n++] = "--resume";
    argv[n++] = ckpt;
  } else {
    argv[n++] = "-c";
    argv[n++] = cfg;
  }
  argv[n++] = "-q";
  argv[n++] = "--json";
  argv[n++] = "-o";
  argv[n++] = result;
  argv[n++] = ckpt_key;
  argv[n] = NULL;

  null_fd = open("/dev/null", O_RDONLY | O_CLOEXEC);
  out_fd = open(part, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  log_fd = open(log, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (null_fd < 0 || out_fd < 0 || log_fd < 0) {
    cli_error("case %s: cannot open '%s': %s", id,
              null_fd < 0 ? "/dev/null" : out_fd < 0 ? part : log, strerror(errno));
    if (null_fd >= 0)
      close(null_fd);
    if (out_fd >= 0)
      close(out_fd);
    if (log_fd >= 0)
      close(log_fd);
    return -1;
  }
  strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", localtime(&now));
  if (dprintf(log_fd, "--- adem-sweep, %s: %s %s\n", stamp,
              resume ? "resuming from" : "starting from", resume ? ckpt : cfg) < 0) {
    cli_error("case %s: cannot write '%s': %s", id, log, strerror(errno));
    close(null_fd);
    close(out_fd);
    close(log_fd);
    return -1;
  }
  fflush(stdout);
  fflush(stderr);
  pid = fork();
  if (pid == 0) {
    /* The child.  If the sweep dies (kill -9 of it alone), the case gets
       SIGTERM: it writes a checkpoint and stops, instead of running on
       unseen beside the next sweep's copy of it (Linux only). */
#ifdef __linux__
    if (prctl(PR_SET_PDEATHSIG, SIGTERM) != 0)
      dprintf(log_fd, "adem-sweep: prctl(PR_SET_PDEATHSIG): %s (the case will "
              "outlive a killed sweep)\n", strerror(errno));
#endif
    if (dup2(null_fd, STDIN_FILENO) < 0 || dup2(out_fd, STDOUT_FILENO) < 0 ||
        dup2(log_fd, STDERR_FILENO) < 0) {
      dprintf(log_fd, "adem-sweep: dup2: %s\n", strerror(errno));
      _exit(127);
    }
    execv(deposit, argv);
    dprintf(STDERR_FILENO, "adem-sweep: cannot run '%s': %s\n", deposit,
            strerror(errno));
    _exit(127);
  }
  if (pid < 0)
    cli_error("case %s: cannot start adem-deposit: %s", id, strerror(errno));
  close(null_fd);
  close(out_fd);
  close(log_fd);
  return pid;
}

/*
 * After the child of case `id` ended with wait status ws: if it exited 0,
 * its result.json.part becomes result.json (synced first, then renamed,
 * like every atomic output).  Returns the RUN_* code: 0 if the case is
 * done.
 */
static int case_end(const char *out, const char *id, int ws)
{
  char part[CONFIG_PATH_MAX + 24], json[CONFIG_PATH_MAX + 24];
  int fd;
  if (WIFSIGNALED(ws))
    return RUN_SIGNALLED + WTERMSIG(ws);
  if (!WIFEXITED(ws))
    return RUN_SIGNALLED;
  case_path(out, id, "result.json.part", part, sizeof part);
  if (WEXITSTATUS(ws) != 0) {
    /* What a failed run printed, if anything, is no result; should the
       removal fail, the next attempt truncates the file anyway. */
    remove(part);
    return WEXITSTATUS(ws);
  }
  case_path(out, id, "result.json", json, sizeof json);
  if ((fd = open(part, O_RDONLY | O_CLOEXEC)) >= 0) {
    int synced = fsync(fd) == 0;
    if (close(fd) == 0 && synced && rename(part, json) == 0)
      return 0;
  }
  cli_error("case %s: cannot keep its result '%s': %s", id, json, strerror(errno));
  return RUN_NOT_KEPT;
}

/* What a RUN_* code means, for messages. */
static void describe_code(int code, char *buf, size_t size)
{
  if (code >= RUN_SIGNALLED && code < RUN_NOT_KEPT)
    snprintf(buf, size, "killed by signal %d", code - RUN_SIGNALLED);
  else if (code == RUN_NOT_KEPT)
    snprintf(buf, size, "done, but its result.json could not be kept");
  else if (code == RUN_NOT_STARTED)
    snprintf(buf, size, "could not be started");
  else if (code == 127)
    snprintf(buf, size, "exit status 127 (adem-deposit could not be run?)");
  else
    snprintf(buf, size, "exit status %d", code);
}

/*
 * The end of a failed attempt's stderr.log: what follows the last
 * "--- adem-sweep" line, at most its last TAIL_LINES lines.
 */
#define TAIL_LINES 6
static char *log_tail(const char *out, const char *id)
{
  char path[CONFIG_PATH_MAX + 24], *text, *start, *p;
  int lines = 0;
  case_path(out, id, "stderr.log", path, sizeof path);
  if (read_text(path, &text) != 0)
    return strdup("(no stderr.log)");
  start = text;
  for (p = strstr(text, "--- adem-sweep"); p != NULL; p = strstr(p + 1, "--- adem-sweep"))
    if (p == text || p[-1] == '\n') {
      char *eol = strchr(p, '\n');
      start = eol ? eol + 1 : p + strlen(p);
    }
  /* without the blank lines at the end, then back TAIL_LINES lines */
  for (p = start + strlen(start); p > start && (p[-1] == '\n' || p[-1] == ' '); )
    *--p = '\0';
  for (p = start + strlen(start); p > start; p--)
    if (p[-1] == '\n' && ++lines == TAIL_LINES)
      break;
  p = strdup(*p ? p : "(adem-deposit printed nothing)");
  free(text);
  return p;
}

/* ---------------------------------------------------------------- */
/* Progress                                                         */
/* ---------------------------------------------------------------- */

static void format_duration(double s, char *buf, size_t size)
{
  if (s < 90)
    snprintf(buf, size, "%.0f s", s);
  else if (s < 90 * 60)
    snprintf(buf, size, "%.0f min", s / 60);
  else
    snprintf(buf, size, "%.1f h", s / 3600);
}

/* Ends the progress line on the terminal before other output. */
static void close_line(sweep_run *r)
{
  if (r->line_open) {
    fputc('\n', stderr);
    r->line_open = 0;
  }
}

/*
 * On a terminal: the one line "cases done D / total T, running R, failed
 * F, ETA ..." rewritten in place; the ETA is the mean wall time of the
 * cases finished so far times the cases left, shared by the workers.
 * Elsewhere (a log file): one line per finished case, `finished`.
 */
static void report(sweep_run *r, size_t finished)
{
  size_t total = r->sw->n_cases, left = total - r->n_done - r->n_failed;
  char eta[32], id[SWEEP_ID_SIZE];
  if (r->o->quiet)
    return;
  if (r->n_timed > 0)
    format_duration(r->wall_sum / (double)r->n_timed * (double)left /
                    (double)(r->workers ? r->workers : 1), eta, sizeof eta);
  else
    snprintf(eta, sizeof eta, "unknown");
  if (r->tty) {
    fprintf(stderr, "\rcases done %lu / total %lu, running %lu, failed %lu, ETA %s   ",
            (unsigned long)r->n_done, (unsigned long)total,
            (unsigned long)r->n_running, (unsigned long)r->n_failed, eta);
    fflush(stderr);
    r->line_open = 1;
    return;
  }
  if (finished == (size_t)-1)
    return;
  sweep_case_id(r->sw, finished, id, sizeof id);
  if (r->cases[finished].status == CASE_DONE) {
    char phi[32], Z[32];
    json_value(r->cases[finished].json, "phi", -1, phi, sizeof phi);
    json_value(r->cases[finished].json, "Z", -1, Z, sizeof Z);
    fprintf(stderr, "case %s done in %.1f s: phi %s, Z %s (group %s, seed %lu); "
            "%lu / %lu done, %lu failed, ETA %s\n", id, r->cases[finished].wall,
            phi[0] ? phi : "-", Z[0] ? Z : "-",
            r->sw->groups[r->sw->cases[finished].group].name,
            r->sw->cases[finished].seed, (unsigned long)r->n_done,
            (unsigned long)total, (unsigned long)r->n_failed, eta);
  } else if (r->cases[finished].status == CASE_PENDING) {
    fprintf(stderr, "case %s stopped (to resume)\n", id);
  }
}

/*
 * Books the end of case c's run (code: RUN_*; wall: its seconds) in r:
 * done (its result.json read), failed (the tail of its log kept and
 * shown), or back to pending if the sweep was interrupted.
 */
static void record_case(sweep_run *r, size_t c, int code, double wall)
{
  case_state *cs = &r->cases[c];
  char id[SWEEP_ID_SIZE], json[CONFIG_PATH_MAX + 24], what[80];
  sweep_case_id(r->sw, c, id, sizeof id);
  r->n_running--;
  cs->wall = wall;
  if (code == 0) {
    case_path(r->o->out, id, "result.json", json, sizeof json);
    if (read_text(json, &cs->json) == 0 && json_complete(cs->json)) {
      cs->status = CASE_DONE;
      r->n_done++;
      r->wall_sum += wall;
      r->n_timed++;
      report(r, c);
      return;
    }
    free(cs->json);
    cs->json = NULL;
    code = RUN_NOT_KEPT;
  }
  if (code == RUN_INTERRUPTED || (interrupted && code != RUN_NOT_STARTED)) {
    cs->status = CASE_PENDING;
    report(r, c);
    return;
  }
  cs->status = CASE_FAILED;
  cs->code = code;
  free(cs->tail);
  cs->tail = log_tail(r->o->out, id);
  r->n_failed++;
  r->wall_sum += wall;
  r->n_timed++;
  describe_code(code, what, sizeof what);
  close_line(r);
  cli_error("case %s failed (%s); the end of %s/cases/%s/stderr.log:\n%s", id,
            what, r->o->out, id, cs->tail ? cs->tail : "");
  report(r, c);
}

/* The next pending case from `from` on; n_cases if none. */
static size_t next_pending(const sweep_run *r, size_t from)
{
  while (from < r->sw->n_cases && r->cases[from].status != CASE_PENDING)
    from++;
  return from;
}

/* ---------------------------------------------------------------- */
/* The local scheduler: -j workers                                  */
/* ---------------------------------------------------------------- */

typedef struct {
  pid_t pid;       /* 0: a free slot */
  size_t c;
  double start;
} slot;

/*
 * Runs every pending case, r->workers at a time.  The loop polls
 * (waitpid WNOHANG, then a short sleep) rather than blocking, so that a
 * signal to the sweep is seen at once wherever it lands: the running
 * children then get SIGTERM (each writes a checkpoint and stops), no new
 * case starts, and the loop ends when the last child has.
 */
static int run_local(sweep_run *r)
{
  slot *slots = calloc(r->workers, sizeof *slots);
  size_t next = 0, k;
  int forwarded = 0;
  if (slots == NULL) {
    cli_error("out of memory");
    return CLI_EXIT_FAILURE;
  }
  for (;;) {
    int started = 0;
    for (k = 0; k < r->workers && !interrupted; k++) {
      char id[SWEEP_ID_SIZE];
      if (slots[k].pid != 0 || (next = next_pending(r, next)) >= r->sw->n_cases)
        continue;
      sweep_case_id(r->sw, next, id, sizeof id);
      r->cases[next].status = CASE_RUNNING;
      r->n_running++;
      slots[k].c = next;
      slots[k].start = wall_clock();
      slots[k].pid = case_start(r->o->out, id, r->o->deposit);
      if (slots[k].pid < 0) {
        slots[k].pid = 0;
        record_case(r, next, RUN_NOT_STARTED, 0);
      }
      started = 1;
      next++;
    }
    if (started)
      report(r, (size_t)-1);
    if (r->n_running == 0)
      break;
    if (interrupted && !forwarded) {
      /* (kill() can only fail for a child that has just ended: it is
         reaped below) */
      for (k = 0; k < r->workers; k++)
        if (slots[k].pid != 0)
          kill(slots[k].pid, SIGTERM);
      forwarded = 1;
    }
    for (k = 0; k < r->workers; k++) {
      int ws;
      pid_t got;
      char id[SWEEP_ID_SIZE];
      if (slots[k].pid == 0)
        continue;
      got = waitpid(slots[k].pid, &ws, WNOHANG);
      if (got == 0 || (got < 0 && errno == EINTR))
        continue;
      sweep_case_id(r->sw, slots[k].c, id, sizeof id);
      if (got < 0) {
        cli_error("case %s: cannot wait for its adem-deposit: %s", id, strerror(errno));
        record_case(r, slots[k].c, RUN_NOT_STARTED, 0);
      } else {
        record_case(r, slots[k].c, case_end(r->o->out, id, ws),
                    wall_clock() - slots[k].start);
      }
      slots[k].pid = 0;
    }
    pause_briefly();
  }
  free(slots);
  return 0;
}

/* ---------------------------------------------------------------- */
/* The MPI scheduler: rank 0 hands out, the others run              */
/* ---------------------------------------------------------------- */

#ifdef ADEM_SWEEP_MPI
/*
 * The protocol.  A worker sends TAG_ASK with four doubles: the case it
 * has just run (-1 for none), its RUN_* code, its wall time, and 1 if the
 * worker was signalled (then it wants no more work); rank 0 answers
 * TAG_WORK with a case id (text: the directory's name) or "" for "stop".
 * Rank 0 polls (MPI_Iprobe and a short sleep), so that waiting for the
 * workers costs it no core.  MPI calls are not checked one by one: MPI's
 * default error handler (MPI_ERRORS_ARE_FATAL) ends the job with its own
 * message, and every case not yet done is run by the next sweep.
 */
enum { TAG_ASK = 1, TAG_WORK = 2 };

static int run_mpi_master(sweep_run *r, int n_ranks)
{
  int active = n_ranks - 1;
  size_t next = 0;
  while (active > 0) {
    double ask[4];
    char reply[SWEEP_ID_SIZE] = "";
    MPI_Status st;
    int flag = 0;
    MPI_Iprobe(MPI_ANY_SOURCE, TAG_ASK, MPI_COMM_WORLD, &flag, &st);
    if (!flag) {
      pause_briefly();
      continue;
    }
    MPI_Recv(ask, 4, MPI_DOUBLE, st.MPI_SOURCE, TAG_ASK, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (ask[0] >= 0 && (size_t)ask[0] < r->sw->n_cases)
      record_case(r, (size_t)ask[0], (int)ask[1], ask[2]);
    if (!interrupted && ask[3] == 0 &&
        (next = next_pending(r, next)) < r->sw->n_cases) {
      sweep_case_id(r->sw, next, reply, sizeof reply);
      r->cases[next].status = CASE_RUNNING;
      r->n_running++;
      next++;
    } else {
      active--;
    }
    MPI_Send(reply, SWEEP_ID_SIZE, MPI_CHAR, st.MPI_SOURCE, TAG_WORK, MPI_COMM_WORLD);
    report(r, (size_t)-1);
  }
  return 0;
}

static void run_mpi_worker(const char *out, const char *deposit)
{
  double ask[4] = { -1, 0, 0, 0 };
  for (;;) {
    char id[SWEEP_ID_SIZE];
    pid_t pid;
    double start;
    int ws = 0, forwarded = 0;
    ask[3] = interrupted != 0;
    MPI_Send(ask, 4, MPI_DOUBLE, 0, TAG_ASK, MPI_COMM_WORLD);
    MPI_Recv(id, SWEEP_ID_SIZE, MPI_CHAR, 0, TAG_WORK, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    id[SWEEP_ID_SIZE - 1] = '\0';
    if (id[0] == '\0')
      return;
    ask[0] = (double)strtoul(id, NULL, 10);
    start = wall_clock();
    if ((pid = case_start(out, id, deposit)) < 0) {
      ask[1] = RUN_NOT_STARTED;
      ask[2] = 0;
      continue;
    }
    for (;;) {
      pid_t got = waitpid(pid, &ws, WNOHANG);
      if (got == pid)
        break;
      if (got < 0 && errno != EINTR) {
        cli_error("case %s: cannot wait for its adem-deposit: %s", id, strerror(errno));
        ws = -1;
        break;
      }
      if (interrupted && !forwarded) {
        kill(pid, SIGTERM);
        forwarded = 1;
      }
      pause_briefly();
    }
    ask[1] = ws == -1 ? RUN_NOT_STARTED : case_end(out, id, ws);
    if (interrupted && ask[1] != 0)
      ask[1] = RUN_INTERRUPTED;
    ask[2] = wall_clock() - start;
  }
}

/* Whether an MPI launcher (mpirun, mpiexec, srun) started this process:
   only then is MPI initialised, so that a plain `adem-sweep FILE` does
   not depend on an MPI runtime being set up. */
static int launched_by_mpi(void)
{
  return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") ||
         getenv("PMI_RANK") || getenv("PMIX_RANK");
}
#endif

/* ---------------------------------------------------------------- */
/* Tables                                                           */
/* ---------------------------------------------------------------- */

/* A table of text cells, written both as CSV and as HDF5 columns. */
typedef struct {
  size_t n_rows, n_cols;
  char **names;
  char **cells;      /* n_rows x n_cols, row-major; NULL is an empty cell */
} table;

static void table_free(table *t)
{
  size_t k;
  for (k = 0; t->names && k < t->n_cols; k++)
    free(t->names[k]);
  for (k = 0; t->cells && k < t->n_rows * t->n_cols; k++)
    free(t->cells[k]);
  free(t->names);
  free(t->cells);
  memset(t, 0, sizeof *t);
}

static int table_alloc(table *t, size_t n_rows, char **names, size_t n_cols)
{
  size_t k;
  memset(t, 0, sizeof *t);
  t->names = calloc(n_cols + 1, sizeof *t->names);
  t->cells = calloc(n_rows * n_cols + 1, sizeof *t->cells);
  t->n_rows = n_rows;
  t->n_cols = n_cols;
  if (t->names == NULL || t->cells == NULL) {
    table_free(t);
    return -1;
  }
  for (k = 0; k < n_cols; k++)
    if ((t->names[k] = strdup(names[k])) == NULL) {
      table_free(t);
      return -1;
    }
  return 0;
}

/* Sets a cell to a copy of text ("" or NULL: empty); -1 out of memory. */
static int table_set(table *t, size_t row, size_t col, const char *text)
{
  char **cell = &t->cells[row * t->n_cols + col];
  free(*cell);
  *cell = NULL;
  if (text == NULL || text[0] == '\0')
    return 0;
  return (*cell = strdup(text)) == NULL ? -1 : 0;
}

static void csv_cell(FILE *fp, const char *text)
{
  const char *c;
  if (text == NULL)
    return;
  if (strpbrk(text, ",\"\n\r") == NULL) {
    fputs(text, fp);
    return;
  }
  fputc('"', fp);          /* RFC 4180: quoted, '"' doubled */
  for (c = text; *c; c++) {
    if (*c == '"')
      fputc('"', fp);
    fputc(*c, fp);
  }
  fputc('"', fp);
}

/* A header line, then one line per row; empty cells are empty fields. */
static int table_write_csv(const table *t, const char *path)
{
  cli_atomic out;
  size_t r, c;
  int status;
  if ((status = cli_atomic_open(&out, NULL, path)) != 0)
    return status;
  for (c = 0; c < t->n_cols; c++) {
    fputs(c ? "," : "", out.fp);
    csv_cell(out.fp, t->names[c]);
  }
  fputc('\n', out.fp);
  for (r = 0; r < t->n_rows; r++) {
    for (c = 0; c < t->n_cols; c++) {
      fputs(c ? "," : "", out.fp);
      csv_cell(out.fp, t->cells[r * t->n_cols + c]);
    }
    fputc('\n', out.fp);
  }
  return cli_atomic_commit(&out);
}

/* Whether text is a whole finite number (strtod syntax). */
static int is_number(const char *text, double *v)
{
  char *end;
  *v = strtod(text, &end);
  return end != text && *end == '\0' && isfinite(*v);
}

/* A 1-D dataset of fixed-length, NUL-terminated strings. */
static int h5_strings(hid_t loc, const char *name, char *const *cells, size_t rows,
                      size_t stride)
{
  size_t r, width = 1;
  hsize_t dims[1];
  hid_t type, space, set = -1;
  char *data;
  int failed;
  for (r = 0; r < rows; r++)
    if (cells[r * stride] && strlen(cells[r * stride]) + 1 > width)
      width = strlen(cells[r * stride]) + 1;
  if ((data = calloc(rows * width + 1, 1)) == NULL)
    return -1;
  for (r = 0; r < rows; r++)
    if (cells[r * stride])
      memcpy(data + r * width, cells[r * stride], strlen(cells[r * stride]));
  dims[0] = rows;
  type = H5Tcopy(H5T_C_S1);
  space = H5Screate_simple(1, dims, NULL);
  failed = type < 0 || space < 0 || H5Tset_size(type, width) < 0 ||
           H5Tset_strpad(type, H5T_STR_NULLTERM) < 0 ||
           (set = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT)) < 0 ||
           (rows > 0 && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0);
  if (set >= 0)
    failed |= H5Dclose(set) < 0;
  if (space >= 0)
    failed |= H5Sclose(space) < 0;
  if (type >= 0)
    failed |= H5Tclose(type) < 0;
  free(data);
  return failed ? -1 : 0;
}

/*
 * The table as a group of 1-D datasets, one per column, named as the
 * CSV's header; the order is the group's attribute "columns" (HDF5 lists
 * a group's members by name).  A column whose every non-empty cell is a
 * number is written as doubles, its empty cells NaN; a column named in
 * `text_columns`, or holding any other cell, as strings.
 */
static int table_write_h5(const table *t, hid_t file, const char *group,
                          const char *const *text_columns)
{
  hid_t g = h5out_group(file, group);
  double *numbers = malloc((t->n_rows + 1) * sizeof *numbers);
  char *names = NULL;
  size_t size = 0, r, c, k;
  FILE *list = open_memstream(&names, &size);
  int failed = g < 0 || numbers == NULL || list == NULL;
  for (c = 0; !failed && c < t->n_cols; c++) {
    int numeric = 1;
    for (k = 0; text_columns[k] != NULL; k++)
      numeric &= strcmp(t->names[c], text_columns[k]) != 0;
    for (r = 0; numeric && r < t->n_rows; r++) {
      const char *cell = t->cells[r * t->n_cols + c];
      numbers[r] = NAN;
      numeric = cell == NULL || is_number(cell, &numbers[r]);
    }
    fprintf(list, "%s%s", c ? "," : "", t->names[c]);
    failed = numeric ? h5out_doubles(g, t->names[c], numbers, t->n_rows, 1, NULL, NULL)
                     : h5_strings(g, t->names[c], t->cells + c, t->n_rows, t->n_cols);
  }
  if (list != NULL)
    fclose(list);
  if (!failed)
    failed = h5out_attr_text(g, "columns", names ? names : "") ||
             h5out_attr_u64(g, "rows", t->n_rows);
  if (g >= 0)
    H5Gclose(g);
  free(names);
  free(numbers);
  return failed ? -1 : 0;
}

/* ---------------------------------------------------------------- */
/* The summary and the aggregate                                    */
/* ---------------------------------------------------------------- */

/* The keys adem-sweep sets to paths of each case: not columns. */
static int is_path_key(const char *key)
{
  return strcmp(key, "output") == 0 || strcmp(key, "checkpoint") == 0;
}

/*
 * The keys and values of a config_print() text, one "key = value   #
 * unit" line each: keys[k] and values[k] point into text, which is cut
 * up in place.  Returns the number of keys (at most max).
 */
static size_t config_pairs(char *text, char **keys, char **values, size_t max)
{
  size_t n = 0;
  char *line, *save = NULL;
  for (line = strtok_r(text, "\n", &save); line && n < max;
       line = strtok_r(NULL, "\n", &save)) {
    char *eq = strstr(line, " = "), *hash, *end;
    if (line[0] == '#' || eq == NULL)
      continue;
    *eq = '\0';
    end = eq;
    while (end > line && end[-1] == ' ')
      *--end = '\0';
    keys[n] = line;
    values[n] = eq + 3;
    if ((hash = strchr(values[n], '#')) != NULL)
      *hash = '\0';
    end = values[n] + strlen(values[n]);
    while (end > values[n] && end[-1] == ' ')
      *--end = '\0';
    n++;
  }
  return n;
}

/* At most this many configuration keys (config.c has a few dozen) [decided
   here]. */
#define MAX_KEYS 128
/* The result columns: adem-deposit's JSON keys (P_Zk is item k of its
   "P_Z", the fraction of the slab's spheres with Z = k; P_Z12 counts
   Z >= 12), then adem-sweep's status. */
static const char *const result_columns[] = {
  "Ad", "end", "packing", "phi", "Z", "P_Z0", "P_Z1", "P_Z2", "P_Z3", "P_Z4", "P_Z5",
  "P_Z6", "P_Z7", "P_Z8", "P_Z9", "P_Z10", "P_Z11", "P_Z12", "phi_bed", "Z_bed",
  "released", "left",
  "held", "steps", "time", "wall_time", "moved_per_step", "steps_flight",
  "steps_bed_stepped", "steps_bed_asleep", "adem_version", "adem_commit", "status"
};
#define N_RESULT_COLUMNS (sizeof result_columns / sizeof result_columns[0])
static const char *const summary_text_columns[] = { "case", "group", "end",
                                                    "adem_version", "adem_commit",
                                                    "status", NULL };

/*
 * The summary: case, group, every key of the resolved configuration but
 * the paths (config_print() order; then any key the sweep sets that it
 * does not print, e_n), and the results.  n_config is set to the number
 * of configuration columns, which start at column 2.
 */
static int build_summary(const sweep_run *r, table *t, size_t *n_config)
{
  char *names[2 + MAX_KEYS + N_RESULT_COLUMNS], *keys[MAX_KEYS], *values[MAX_KEYS];
  char *first = strdup(r->cases[0].config), cell[256];
  size_t n_pairs, n_names = 0, k, c, g, j;
  int failed = 0;
  if (first == NULL)
    return -1;
  names[n_names++] = "case";
  names[n_names++] = "group";
  n_pairs = config_pairs(first, keys, values, MAX_KEYS);
  if (n_pairs == MAX_KEYS) {   /* config.c has grown: raise MAX_KEYS */
    cli_error("the configuration has more than %d keys, more than the summary "
              "has room for", MAX_KEYS - 1);
    free(first);
    return -1;
  }
  for (k = 0; k < n_pairs; k++)
    if (!is_path_key(keys[k]))
      names[n_names++] = keys[k];
  /* keys the sweep sets but config_print() leaves out (e_n: resolved
     into alpha_n) */
  for (g = 0; g < r->sw->n_groups; g++)
    for (k = 0; k < r->sw->groups[g].n_settings && n_names < 2 + MAX_KEYS; k++) {
      const char *key = r->sw->groups[g].settings[k]->key;
      for (j = 2; j < n_names && strcmp(names[j], key) != 0; j++)
        ;
      if (j == n_names)
        names[n_names++] = (char *)key;
    }
  *n_config = n_names - 2;
  for (k = 0; k < N_RESULT_COLUMNS; k++)
    names[n_names++] = (char *)result_columns[k];
  if (table_alloc(t, r->sw->n_cases, names, n_names) != 0) {
    free(first);
    return -1;
  }
  free(first);
  for (c = 0; !failed && c < r->sw->n_cases; c++) {
    const case_state *cs = &r->cases[c];
    char *text = strdup(cs->config), id[SWEEP_ID_SIZE];
    size_t col = 2 + *n_config;
    if (text == NULL)
      return -1;
    sweep_case_id(r->sw, c, id, sizeof id);
    failed = table_set(t, c, 0, id) ||
             table_set(t, c, 1, r->sw->groups[r->sw->cases[c].group].name);
    n_pairs = config_pairs(text, keys, values, MAX_KEYS);
    for (j = 2; !failed && j < 2 + *n_config; j++) {
      const char *v = NULL;
      for (k = 0; k < n_pairs && v == NULL; k++)
        if (strcmp(keys[k], t->names[j]) == 0)
          v = values[k];
      failed = table_set(t, c, j, v ? v : sweep_case_value(r->sw, c, t->names[j]));
    }
    free(text);
    if (cs->status == CASE_DONE) {
      for (k = 0; !failed && k < N_RESULT_COLUMNS - 1; k++) {
        const char *name = result_columns[k];
        if (strncmp(name, "P_Z", 3) == 0)
          json_value(cs->json, "P_Z", atoi(name + 3), cell, sizeof cell);
        else
          json_value(cs->json, name, -1, cell, sizeof cell);
        if (strcmp(name, "packing") == 0) {
          int packing = strcmp(cell, "true") == 0;
          snprintf(cell, sizeof cell, "%d", packing);
        }
        failed = table_set(t, c, col + k, cell);
      }
    }
    if (!failed)
      failed = table_set(t, c, col + N_RESULT_COLUMNS - 1,
                         cs->status == CASE_DONE ? "done" :
                         cs->status == CASE_FAILED ? "failed" : "pending");
  }
  return failed ? -1 : 0;
}

/* mean and standard error (sample std / sqrt(n)) of x[0 .. n): empty
   texts where they are not defined (n = 0; n = 1 for the error). */
static void mean_stderr(const double *x, size_t n, char *mean, char *err, size_t size)
{
  double m = 0, ss = 0;
  size_t k;
  mean[0] = err[0] = '\0';
  if (n == 0)
    return;
  for (k = 0; k < n; k++)
    m += x[k];
  m /= (double)n;
  sweep_shortest_double(m, mean, size);
  if (n < 2)
    return;
  for (k = 0; k < n; k++)
    ss += (x[k] - m) * (x[k] - m);
  sweep_shortest_double(sqrt(ss / (double)(n - 1)) / sqrt((double)n), err, size);
}

static const char *const aggregate_text_columns[] = { "group", "note", NULL };

/*
 * One row per condition: group, the keys that vary (set in the sweep and
 * not the same in every case), then the counts, phi and Z over the
 * measured packings, and a note: "incomplete" (not every seed done),
 * "no_packing", "no_bulk_slab" (packings too thin to measure), or
 * "one_run_no_stderr", joined by ';'.
 */
static int build_aggregate(const sweep_run *r, const table *s, size_t n_config,
                           table *t)
{
  static const char *const stats[] = { "n_seeds", "n_done", "n_packing", "n_measured",
                                       "phi_mean", "phi_stderr", "Z_mean", "Z_stderr",
                                       "note" };
  char *names[1 + MAX_KEYS + 9];
  size_t varying[MAX_KEYS], n_varying = 0, n_names = 0, k, row, c, first;
  size_t col_status = 0, col_packing = 0, col_phi = 0, col_Z = 0;
  double *phi = malloc((r->sw->n_cases + 1) * sizeof *phi),
         *Z = malloc((r->sw->n_cases + 1) * sizeof *Z);
  int failed = phi == NULL || Z == NULL;
  names[n_names++] = "group";
  for (k = 2; k < 2 + n_config; k++) {
    int differs = 0;
    const char *a = s->cells[k];
    for (c = 1; c < s->n_rows && !differs; c++) {
      const char *b = s->cells[c * s->n_cols + k];
      differs = (a == NULL) != (b == NULL) || (a && strcmp(a, b) != 0);
    }
    if (differs && sweep_has_key(r->sw, s->names[k])) {
      varying[n_varying++] = k;
      names[n_names++] = s->names[k];
    }
  }
  for (k = 0; k < sizeof stats / sizeof stats[0]; k++)
    names[n_names++] = (char *)stats[k];
  for (k = 0; k < s->n_cols; k++) {
    if (strcmp(s->names[k], "status") == 0) col_status = k;
    if (strcmp(s->names[k], "packing") == 0) col_packing = k;
    if (strcmp(s->names[k], "phi") == 0) col_phi = k;
    if (strcmp(s->names[k], "Z") == 0) col_Z = k;
  }
  if (failed || table_alloc(t, r->sw->n_conditions, names, n_names) != 0) {
    free(phi);
    free(Z);
    return -1;
  }
  for (row = 0, first = 0; !failed && row < r->sw->n_conditions; row++) {
    size_t end = first, n_done = 0, n_packing = 0, n = 0, col = 0;
    char text[64], mean[40], err[40], note[80] = "";
    while (end < r->sw->n_cases && r->sw->cases[end].condition == row)
      end++;
    for (c = first; c < end; c++) {
      const char *const *cell = (const char *const *)s->cells + c * s->n_cols;
      double p, z;
      if (cell[col_status] == NULL || strcmp(cell[col_status], "done") != 0)
        continue;
      n_done++;
      if (cell[col_packing] == NULL || strcmp(cell[col_packing], "1") != 0)
        continue;
      n_packing++;
      if (cell[col_phi] && cell[col_Z] && is_number(cell[col_phi], &p) &&
          is_number(cell[col_Z], &z)) {
        phi[n] = p;
        Z[n] = z;
        n++;
      }
    }
    failed = table_set(t, row, col++, s->cells[first * s->n_cols + 1]);
    for (k = 0; !failed && k < n_varying; k++)
      failed = table_set(t, row, col++, s->cells[first * s->n_cols + varying[k]]);
    snprintf(text, sizeof text, "%lu", (unsigned long)(end - first));
    failed = failed || table_set(t, row, col++, text);
    snprintf(text, sizeof text, "%lu", (unsigned long)n_done);
    failed = failed || table_set(t, row, col++, text);
    snprintf(text, sizeof text, "%lu", (unsigned long)n_packing);
    failed = failed || table_set(t, row, col++, text);
    snprintf(text, sizeof text, "%lu", (unsigned long)n);
    failed = failed || table_set(t, row, col++, text);
    mean_stderr(phi, n, mean, err, sizeof mean);
    failed = failed || table_set(t, row, col++, mean) || table_set(t, row, col++, err);
    mean_stderr(Z, n, mean, err, sizeof mean);
    failed = failed || table_set(t, row, col++, mean) || table_set(t, row, col++, err);
    if (n_done < end - first)
      strcat(note, ";incomplete");
    if (n_packing == 0)
      strcat(note, ";no_packing");
    else if (n == 0)
      strcat(note, ";no_bulk_slab");
    else if (n == 1)
      strcat(note, ";one_run_no_stderr");
    failed = failed || table_set(t, row, col++, note[0] ? note + 1 : "");
    first = end;
  }
  free(phi);
  free(Z);
  return failed ? -1 : 0;
}

/* failures.txt: each failed case, its code and the end of its log; or
   no such file when nothing failed. */
static int write_failures(const sweep_run *r)
{
  char path[CONFIG_PATH_MAX + 16], id[SWEEP_ID_SIZE], what[80];
  cli_atomic out;
  size_t c;
  int status;
  snprintf(path, sizeof path, "%s/failures.txt", r->o->out);
  if (r->n_failed == 0) {
    if (remove(path) != 0 && errno != ENOENT) {
      cli_error("cannot remove '%s': %s", path, strerror(errno));
      return CLI_EXIT_FAILURE;
    }
    return 0;
  }
  if ((status = cli_atomic_open(&out, NULL, path)) != 0)
    return status;
  for (c = 0; c < r->sw->n_cases; c++) {
    if (r->cases[c].status != CASE_FAILED)
      continue;
    sweep_case_id(r->sw, c, id, sizeof id);
    describe_code(r->cases[c].code, what, sizeof what);
    fprintf(out.fp, "case %s (group %s, seed %lu): %s; the end of cases/%s/stderr.log:\n%s\n\n",
            id, r->sw->groups[r->sw->cases[c].group].name, r->sw->cases[c].seed,
            what, id, r->cases[c].tail ? r->cases[c].tail : "");
  }
  return cli_atomic_commit(&out);
}

/* summary.h5, summary.csv, aggregate.csv and failures.txt. */
static int write_tables(const sweep_run *r)
{
  table summary, aggregate;
  size_t n_config = 0;
  char path[CONFIG_PATH_MAX + 16];
  hid_t file;
  int status, failed;
  memset(&summary, 0, sizeof summary);
  memset(&aggregate, 0, sizeof aggregate);
  if (build_summary(r, &summary, &n_config) != 0 ||
      build_aggregate(r, &summary, n_config, &aggregate) != 0) {
    table_free(&summary);
    table_free(&aggregate);
    cli_error("out of memory building the tables");
    return CLI_EXIT_FAILURE;
  }
  snprintf(path, sizeof path, "%s/summary.h5", r->o->out);
  file = h5out_create();
  failed = file < 0 ||
           h5out_attr_text(file, "creator", "adem-sweep") ||
           h5out_attr_text(file, "adem_version", adem_version()) ||
           h5out_attr_text(file, "sweep_file", r->sw->name) ||
           h5_strings(file, "sweep_text", &r->sw->text, 1, 1) ||
           h5out_attr_u64(file, "cases", r->sw->n_cases) ||
           h5out_attr_u64(file, "done", r->n_done) ||
           h5out_attr_u64(file, "failed", r->n_failed) ||
           table_write_h5(&summary, file, "summary", summary_text_columns) ||
           table_write_h5(&aggregate, file, "aggregate", aggregate_text_columns);
  if (file < 0) {
    cli_error("cannot create '%s' in memory", path);
    status = CLI_EXIT_FAILURE;
  } else {
    status = h5out_commit(file, failed, NULL, path);
  }
  snprintf(path, sizeof path, "%s/summary.csv", r->o->out);
  if (table_write_csv(&summary, path) != 0)
    status = CLI_EXIT_FAILURE;
  snprintf(path, sizeof path, "%s/aggregate.csv", r->o->out);
  if (table_write_csv(&aggregate, path) != 0)
    status = CLI_EXIT_FAILURE;
  if (write_failures(r) != 0)
    status = CLI_EXIT_FAILURE;
  table_free(&summary);
  table_free(&aggregate);
  return status;
}

/* ---------------------------------------------------------------- */
/* Setting up OUT                                                   */
/* ---------------------------------------------------------------- */

/*
 * Takes OUT/.lock (a POSIX record lock, which the system drops when the
 * process ends, however it ends), so that two sweeps never run the same
 * cases at once.  The descriptor stays open until the sweep ends.
 */
static int lock_out(const char *out)
{
  char path[CONFIG_PATH_MAX + 16];
  struct flock lock;
  int fd;
  snprintf(path, sizeof path, "%s/.lock", out);
  if ((fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0666)) < 0) {
    cli_error("cannot create '%s': %s", path, strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  memset(&lock, 0, sizeof lock);
  lock.l_type = F_WRLCK;
  lock.l_whence = SEEK_SET;
  if (fcntl(fd, F_SETLK, &lock) == 0)
    return 0;
  if (errno == EACCES || errno == EAGAIN) {
    struct flock holder = lock;
    long pid = fcntl(fd, F_GETLK, &holder) == 0 ? (long)holder.l_pid : 0;
    cli_error("another adem-sweep (pid %ld) is running the sweep in '%s': let it "
              "finish, or stop it, then run this again", pid, out);
  } else {
    cli_error("cannot lock '%s': %s", path, strerror(errno));
  }
  close(fd);
  return CLI_EXIT_FAILURE;
}

/* Whether OUT holds anything but the lock (a directory not ours, if it
   has no cases.txt). */
static int has_other_files(const char *out, int *other)
{
  DIR *d = opendir(out);
  struct dirent *e;
  *other = 0;
  if (d == NULL) {
    cli_error("cannot list '%s': %s", out, strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  while ((e = readdir(d)) != NULL)
    if (strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0 &&
        strcmp(e->d_name, ".lock") != 0)
      *other = 1;
  closedir(d);
  return 0;
}

/* The expanded case list: each case's id, group, and run.cfg. */
static char *case_list(const sweep_run *r)
{
  char *text = NULL, id[SWEEP_ID_SIZE];
  size_t size = 0, c;
  FILE *fp = open_memstream(&text, &size);
  if (fp == NULL)
    return NULL;
  fprintf(fp, "# adem-sweep: the cases of '%s', expanded; a rerun must give the same\n",
          r->sw->name);
  for (c = 0; c < r->sw->n_cases; c++) {
    sweep_case_id(r->sw, c, id, sizeof id);
    fprintf(fp, "[case %s] group %s\n%s", id, r->sw->groups[r->sw->cases[c].group].name,
            r->cases[c].config);
  }
  if (fclose(fp) != 0) {
    free(text);
    return NULL;
  }
  return text;
}

/* Says where two case lists first differ, and in which case (line by
   line; the first line, which names the file, is not compared). */
static void say_difference(const char *path, const char *old_text, const char *new_text,
                           const char *file)
{
  const char *a = strchr(old_text, '\n'), *b = strchr(new_text, '\n');
  char in_case[SWEEP_ID_SIZE + 16] = "";
  unsigned long line = 2;
  a = a ? a + 1 : old_text;
  b = b ? b + 1 : new_text;
  while (*a && *b) {
    size_t la = strcspn(a, "\n"), lb = strcspn(b, "\n");
    if (la != lb || memcmp(a, b, la) != 0)
      break;
    if (strncmp(a, "[case ", 6) == 0)
      snprintf(in_case, sizeof in_case, " (case %.*s)", (int)strcspn(a + 6, "]"), a + 6);
    a += la + (a[la] == '\n');
    b += lb + (b[lb] == '\n');
    line++;
  }
  if (*a == '\0')
    a = "(the end of its cases)";
  if (*b == '\0')
    b = "(the end of the cases)";
  cli_error("'%s' holds another sweep: at %s:%lu%s it has '%.*s' where '%s' now "
            "gives '%.*s'; run the sweep it was made for, or give another -o DIR "
            "(or remove it) to start this one", path, path, line, in_case,
            (int)strcspn(a, "\n"), a, file, (int)strcspn(b, "\n"), b);
}

/*
 * Makes OUT (or recognises it as this sweep's), its case directories and
 * their run.cfg, and reads which cases are done already.  Everything is
 * created on the first run; a rerun finds it and changes nothing but what
 * an interrupted run left half done.
 */
static int set_up_out(sweep_run *r)
{
  const char *out = r->o->out;
  char path[CONFIG_PATH_MAX + 64], *list, *old = NULL, id[SWEEP_ID_SIZE];
  size_t c;
  int status, other;
  if ((status = make_directory(out)) != 0 || (status = lock_out(out)) != 0)
    return status;
  if ((list = case_list(r)) == NULL) {
    cli_error("out of memory listing the cases");
    return CLI_EXIT_FAILURE;
  }
  snprintf(path, sizeof path, "%s/cases.txt", out);
  status = read_text(path, &old);
  if (status == -1) {
    if ((status = has_other_files(out, &other)) == 0 && other) {
      cli_error("'%s' exists and is not the directory of a sweep (it has no "
                "cases.txt): give another -o DIR", out);
      status = CLI_EXIT_USAGE;
    }
    if (status == 0)
      status = write_text(path, list);
  } else if (status == 0) {
    const char *a = strchr(old, '\n'), *b = strchr(list, '\n');
    if (a == NULL || b == NULL || strcmp(a, b) != 0) {
      say_difference(path, old, list, r->sw->name);
      status = CLI_EXIT_USAGE;
    }
  }
  free(old);
  free(list);
  if (status != 0)
    return status;
  if ((status = remove_temporaries(out)) != 0)
    return status;
  snprintf(path, sizeof path, "%s/cases", out);
  if ((status = make_directory(path)) != 0)
    return status;
  for (c = 0; c < r->sw->n_cases; c++) {
    case_state *cs = &r->cases[c];
    char json[CONFIG_PATH_MAX + 32], part[CONFIG_PATH_MAX + 32];
    sweep_case_id(r->sw, c, id, sizeof id);
    case_path(out, id, "", path, sizeof path);
    if ((status = make_directory(path)) != 0)
      return status;
    case_path(out, id, "run.cfg", path, sizeof path);
    if (access(path, F_OK) != 0 && (status = write_text(path, cs->config)) != 0)
      return status;
    /* Done: result.json.  Or a result.json.part complete but not renamed
       (the sweep died between the child's exit and the rename): the child
       printed it whole only after its result was written. */
    case_path(out, id, "result.json", json, sizeof json);
    case_path(out, id, "result.json.part", part, sizeof part);
    status = read_text(json, &cs->json);
    if (status == -1) {
      status = read_text(part, &cs->json);
      if (status == 0 && json_complete(cs->json) && rename(part, json) != 0) {
        cli_error("cannot rename '%s' to '%s': %s", part, json, strerror(errno));
        return CLI_EXIT_FAILURE;
      }
    }
    if (status > 0)
      return status;
    if (status == 0 && json_complete(cs->json)) {
      cs->status = CASE_DONE;
      r->n_done++;
    } else {
      free(cs->json);
      cs->json = NULL;
      cs->status = CASE_PENDING;
    }
  }
  return 0;
}

/* ---------------------------------------------------------------- */
/* Options                                                          */
/* ---------------------------------------------------------------- */

/* OUT's default: FILE without its extension, plus ".results". */
static int default_out(const char *file, char *out, size_t size)
{
  const char *slash = strrchr(file, '/'), *base = slash ? slash + 1 : file,
             *dot = strrchr(base, '.');
  size_t stem = dot && dot > base ? (size_t)(dot - file) : strlen(file);
  if (stem + 7 >= size) {
    cli_error("%s: the name is too long to make the output directory's from it: "
              "give -o DIR", file);
    return CLI_EXIT_USAGE;
  }
  snprintf(out, size, "%.*s.results", (int)stem, file);
  if (strcmp(out, file) == 0) {
    cli_error("%s: the default output directory would be the sweep file itself "
              "(its name without the extension, plus .results): give -o DIR", file);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

/* Makes path[0 .. size) absolute (the current directory before it). */
static int absolute_path(char *path, size_t size)
{
  char cwd[CONFIG_PATH_MAX], joined[2 * CONFIG_PATH_MAX + 2];
  if (path[0] == '/')
    return 0;
  if (getcwd(cwd, sizeof cwd) == NULL) {
    cli_error("cannot get the current directory: %s", strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  snprintf(joined, sizeof joined, "%s/%s", cwd, path);
  if (strlen(joined) >= size) {
    cli_error("'%s': the path is too long", joined);
    return CLI_EXIT_FAILURE;
  }
  strcpy(path, joined);
  return 0;
}

/* The adem-deposit to run: --deposit, $ADEM_DEPOSIT, or the one in the
   directory of this executable (/proc/self/exe). */
static int find_deposit(options *o)
{
  struct stat st;
  const char *env = getenv("ADEM_DEPOSIT"), *why = NULL;
  if (o->deposit_from == NULL && env != NULL && env[0] != '\0') {
    if (strlen(env) >= sizeof o->deposit) {
      cli_error("ADEM_DEPOSIT: the path is too long");
      return CLI_EXIT_USAGE;
    }
    strcpy(o->deposit, env);
    o->deposit_from = "ADEM_DEPOSIT";
  }
  if (o->deposit_from == NULL) {
    char self[CONFIG_PATH_MAX];
    ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    char *slash;
    if (len < 0 || (size_t)len >= sizeof self - 1) {
      cli_error("cannot find adem-deposit: cannot read /proc/self/exe (%s): give "
                "--deposit PATH or set ADEM_DEPOSIT", len < 0 ? strerror(errno) :
                "the path is too long");
      return CLI_EXIT_FAILURE;
    }
    self[len] = '\0';
    slash = strrchr(self, '/');
    snprintf(o->deposit, sizeof o->deposit, "%.*s/adem-deposit",
             slash ? (int)(slash - self) : 1, slash ? self : ".");
  }
  if (stat(o->deposit, &st) != 0)
    why = strerror(errno);
  else if (!S_ISREG(st.st_mode))
    why = "not a regular file";
  else if (access(o->deposit, X_OK) != 0)
    why = strerror(errno);
  if (why != NULL) {
    cli_error("%s%scannot run adem-deposit '%s': %s%s",
              o->deposit_from ? o->deposit_from : "", o->deposit_from ? ": " : "",
              o->deposit, why,
              o->deposit_from ? "" : " (it is looked for beside adem-sweep; give "
                                     "--deposit PATH or set ADEM_DEPOSIT)");
    return o->deposit_from ? CLI_EXIT_USAGE : CLI_EXIT_FAILURE;
  }
  /* MPI workers may start in another directory: an absolute path. */
  return absolute_path(o->deposit, sizeof o->deposit);
}

static int parse_options(int argc, char **argv, options *o)
{
  const char *out = NULL;
  long cores = sysconf(_SC_NPROCESSORS_ONLN);
  int c, status;
  o->jobs = cores > 0 ? (size_t)cores : 1;
  while ((c = cli_next_option(argc, argv, &option_table)) != -1) {
    switch (c) {
    case CLI_OPT_OUTPUT: out = optarg; break;
    case 'j':
      if ((status = cli_parse_size("-j/--jobs", optarg, &o->jobs)) != 0)
        return status;
      if (o->jobs < 1 || o->jobs > 4096)
        return cli_range_error("-j/--jobs", optarg, "the number of cases run at a "
                               "time must be in [1, 4096]");
      break;
    case OPT_DEPOSIT:
      if (strlen(optarg) >= sizeof o->deposit || optarg[0] == '\0')
        return cli_range_error("--deposit", optarg, "give the path of an adem-deposit");
      strcpy(o->deposit, optarg);
      o->deposit_from = "--deposit";
      break;
    case OPT_LIST: o->list = 1; break;
    case CLI_OPT_QUIET: o->quiet = 1; break;
    case CLI_OPTION_DONE: o->stop = 1; return 0;   /* --help, --version */
    default:   /* CLI_BAD_OPTION: cli_next_option() has said why */
      return CLI_EXIT_USAGE;
    }
  }
  if (optind != argc - 1) {
    cli_error(optind == argc ? "no sweep file given (see --help)"
                             : "one sweep file, please: '%s' is one too many (see --help)",
              optind < argc ? argv[optind + 1] : "");
    return CLI_EXIT_USAGE;
  }
  o->file = argv[optind];
  if (out != NULL) {
    if (out[0] == '\0' || strlen(out) >= sizeof o->out)
      return cli_range_error("-o/--output", out, "give a directory name");
    strcpy(o->out, out);
  } else if ((status = default_out(o->file, o->out, sizeof o->out)) != 0) {
    return status;
  }
  /* Every case's paths must fit adem-deposit's (CONFIG_PATH_MAX). */
  if (strlen(o->out) + 64 >= CONFIG_PATH_MAX)
    return cli_range_error("-o/--output", "...", "the path is too long");
  return 0;
}

/* ---------------------------------------------------------------- */
/* main                                                             */
/* ---------------------------------------------------------------- */

/* --list: one line per case with its group, seed and the values of the
   keys that have more than one in its group. */
static void print_cases(const sweep *s)
{
  size_t c, k;
  char id[SWEEP_ID_SIZE];
  for (c = 0; c < s->n_cases; c++) {
    const sweep_group *g = &s->groups[s->cases[c].group];
    sweep_case_id(s, c, id, sizeof id);
    printf("%s group=%s seed=%lu", id, g->name, s->cases[c].seed);
    for (k = 0; k < g->n_settings; k++)
      if (g->settings[k]->n_values > 1)
        printf(" %s=%s", g->settings[k]->key, g->settings[k]->values[s->cases[c].choice[k]]);
    putchar('\n');
  }
}

/*
 * Everything before the first case runs, on rank 0 (or alone): the
 * options, the sweep file and every case checked, adem-deposit found,
 * then OUT made or recognised.  Returns 0 to go on, else the exit status
 * (0 with o->stop set after --help, --version or --list).
 */
static int prepare(int argc, char **argv, options *o, sweep *sw, sweep_run *r)
{
  size_t c;
  int status;
  if ((status = parse_options(argc, argv, o)) != 0 || o->stop)
    return status;
  if ((status = sweep_read_file(sw, o->file)) != 0)
    return status;
  r->sw = sw;
  r->o = o;
  r->cases = calloc(sw->n_cases + 1, sizeof *r->cases);
  if (r->cases == NULL) {
    cli_error("out of memory");
    return CLI_EXIT_FAILURE;
  }
  for (c = 0; c < sw->n_cases; c++) {
    run_config cfg;
    char *text = NULL;
    size_t size = 0;
    FILE *fp;
    if ((status = sweep_case_config(sw, c, "result.h5", "result.ckpt.h5", &cfg)) != 0)
      return status;
    if ((fp = open_memstream(&text, &size)) == NULL) {
      cli_error("out of memory");
      return CLI_EXIT_FAILURE;
    }
    config_print(&cfg, fp);
    if (fclose(fp) != 0) {
      free(text);
      cli_error("out of memory");
      return CLI_EXIT_FAILURE;
    }
    r->cases[c].config = text;
  }
  if (o->list) {
    print_cases(sw);
    o->stop = 1;
    return 0;
  }
  if ((status = find_deposit(o)) != 0)
    return status;
  return set_up_out(r);
}

static void free_run(sweep_run *r)
{
  size_t c;
  for (c = 0; r->cases && c < r->sw->n_cases; c++) {
    free(r->cases[c].config);
    free(r->cases[c].json);
    free(r->cases[c].tail);
  }
  free(r->cases);
}

/* After the cases: the tables, and a closing line. */
static int finish(sweep_run *r)
{
  size_t pending = r->sw->n_cases - r->n_done - r->n_failed;
  int status = write_tables(r);
  close_line(r);
  if (interrupted)
    cli_error("interrupted by signal %d: %lu of %lu cases done, %lu to run; the "
              "stopped ones saved a checkpoint: run the same command again to go on",
              (int)interrupted, (unsigned long)r->n_done, (unsigned long)r->sw->n_cases,
              (unsigned long)pending);
  if (!r->o->quiet)
    printf("%lu cases: %lu done, %lu failed, %lu pending; tables in %s/summary.csv, "
           "aggregate.csv, summary.h5\n", (unsigned long)r->sw->n_cases,
           (unsigned long)r->n_done, (unsigned long)r->n_failed, (unsigned long)pending,
           r->o->out);
  if (r->n_failed > 0)
    cli_error("%lu of %lu cases failed: see %s/failures.txt", (unsigned long)r->n_failed,
              (unsigned long)r->sw->n_cases, r->o->out);
  if (status == 0 && (r->n_failed > 0 || pending > 0))
    status = CLI_EXIT_FAILURE;
  return status;
}

/* The sweep on this machine alone: -j local workers. */
static int sweep_locally(int argc, char **argv)
{
  options o;
  sweep sw;
  sweep_run r;
  int status;
  memset(&o, 0, sizeof o);
  memset(&sw, 0, sizeof sw);
  memset(&r, 0, sizeof r);
  status = prepare(argc, argv, &o, &sw, &r);
  if (status == 0 && !o.stop) {
    r.workers = o.jobs;
    r.tty = isatty(STDERR_FILENO);
    report(&r, (size_t)-1);
    status = run_local(&r);
    if (finish(&r) != 0)
      status = CLI_EXIT_FAILURE;
  }
  free_run(&r);
  sweep_free(&sw);
  return status;
}

#ifdef ADEM_SWEEP_MPI
/*
 * The sweep over the ranks of MPI_COMM_WORLD (one rank: locally).  Rank 0
 * checks everything, sets OUT up and says whether to go on; the workers
 * learn OUT (made absolute) and adem-deposit's path from it, and print
 * nothing of their own until a case goes wrong.
 */
static int sweep_with_mpi(int argc, char **argv)
{
  options o;
  sweep sw;
  sweep_run r;
  static char tool[32];
  char paths[2][CONFIG_PATH_MAX];
  int status = 0, rank, n_ranks, go;
  if (MPI_Init(&argc, &argv) != MPI_SUCCESS) {
    cli_error("MPI_Init failed");
    return CLI_EXIT_FAILURE;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &n_ranks);
  if (n_ranks == 1) {
    status = sweep_locally(argc, argv);
    MPI_Finalize();
    return status;
  }
  memset(&o, 0, sizeof o);
  memset(&sw, 0, sizeof sw);
  memset(&r, 0, sizeof r);
  memset(paths, 0, sizeof paths);
  snprintf(tool, sizeof tool, "adem-sweep[%d]", rank);
  if (rank > 0)
    cli_set_program(tool);
  if (rank == 0) {
    status = prepare(argc, argv, &o, &sw, &r);
    r.workers = (size_t)n_ranks - 1;
    r.tty = isatty(STDERR_FILENO);
    strcpy(paths[0], o.out);
    strcpy(paths[1], o.deposit);
    if (status == 0 && !o.stop)
      status = absolute_path(paths[0], sizeof paths[0]);
  }
  go = status == 0 && !o.stop;
  MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (go) {
    MPI_Bcast(paths, 2 * CONFIG_PATH_MAX, MPI_CHAR, 0, MPI_COMM_WORLD);
    if (rank > 0) {
      run_mpi_worker(paths[0], paths[1]);
    } else {
      report(&r, (size_t)-1);
      run_mpi_master(&r, n_ranks);
      status = finish(&r);
    }
  }
  if (rank == 0) {
    free_run(&r);
    sweep_free(&sw);
  }
  MPI_Finalize();
  return status;
}
#endif

int main(int argc, char **argv)
{
  struct sigaction sa;
  cli_set_program("adem-sweep");
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;   /* no SA_RESTART: sleeps end at a signal */
  sigemptyset(&sa.sa_mask);
  if (sigaction(SIGINT, &sa, NULL) != 0 || sigaction(SIGTERM, &sa, NULL) != 0 ||
      sigaction(SIGHUP, &sa, NULL) != 0) {
    cli_error("cannot catch SIGINT and SIGTERM: %s", strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  signal(SIGXFSZ, SIG_IGN);   /* a file too large fails its write instead */
#ifdef ADEM_SWEEP_MPI
  if (launched_by_mpi())
    return sweep_with_mpi(argc, argv);
#else
  {
    /* Started by mpirun without MPI built in, every rank would run the
       whole sweep (the lock would stop all but one). */
    const char *size = getenv("OMPI_COMM_WORLD_SIZE");
    if (size == NULL)
      size = getenv("PMI_SIZE");
    if (size != NULL && atoi(size) > 1) {
      cli_error("started as one of %s MPI ranks, but this adem-sweep was built "
                "without MPI: rebuild with -Dmpi=enabled, or run it alone (-j)", size);
      return CLI_EXIT_USAGE;
    }
  }
#endif
  return sweep_locally(argc, argv);
}
