/*
 * cli.c -- helpers shared by the adem command-line tools; see cli.h for
 * the conventions they implement (exit statuses, message format, strict
 * numbers, atomic output).
 *
 * Why atomic output is built this way: rename(2) within one directory
 * replaces the target in a single step, so the final name holds either
 * the old file or the complete new one, never a partial write.  That is
 * why the temporary lives in the target's own directory (rename across
 * file systems is not atomic, and fails), why the data is fsync'ed before
 * the rename (otherwise a crash can leave the new name pointing at empty
 * blocks), and why the directory is synced after it (to make the rename
 * itself durable).  The temporary starts with a dot so that globs such as
 * "*.h5" do not pick up a file still being written.
 */
#define _POSIX_C_SOURCE 200809L

#include "cli.h"

#include <ctype.h>
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <adem/error.h>
#include <adem/version.h>

static const char *program = "adem";

void cli_set_program(const char *name)
{
  program = name;
}

const char *cli_program(void)
{
  return program;
}

void cli_error(const char *format, ...)
{
  va_list args;
  fprintf(stderr, "%s: ", program);
  va_start(args, format);
  vfprintf(stderr, format, args);
  va_end(args);
  fputc('\n', stderr);
}

void cli_file_error(const char *path, const char *format, ...)
{
  va_list args;
  fprintf(stderr, "%s: '%s': ", program, path);
  va_start(args, format);
  vfprintf(stderr, format, args);
  va_end(args);
  fputc('\n', stderr);
}

/* "<tool>: <opt>: '<text>' <reason>\n"; returns CLI_EXIT_USAGE. */
static int value_error(const char *opt, const char *text, const char *format,
                       ...) CLI_PRINTF(3, 4);

static int value_error(const char *opt, const char *text, const char *format,
                       ...)
{
  va_list args;
  fprintf(stderr, "%s: %s: '%s' ", program, opt, text);
  va_start(args, format);
  vfprintf(stderr, format, args);
  va_end(args);
  fputc('\n', stderr);
  return CLI_EXIT_USAGE;
}

/* ------------------------------------------------------------------ */
/* Strict parsing                                                      */
/* ------------------------------------------------------------------ */

int cli_parse_double(const char *opt, const char *text, double *value)
{
  char *end;
  double v;

  if (text[0] == '\0')
    return value_error(opt, text, "is not a number: the value is empty");
  /* strtod skips leading blanks; a blank here is almost always a quoting
     mistake, so it is refused rather than silently accepted. */
  if (isspace((unsigned char)text[0]))
    return value_error(opt, text, "is not a number: it starts with a blank");
  errno = 0;
  v = strtod(text, &end);
  if (end == text)
    return value_error(opt, text, "is not a number (expected e.g. 2.5 or "
                       "1e-6)");
  if (*end != '\0')
    return value_error(opt, text, "is not a number: unexpected '%s' after "
                       "'%.*s'", end, (int)(end - text), text);
  if (isnan(v))
    return value_error(opt, text, "is not allowed: the value must be a "
                       "finite number");
  if (errno == ERANGE && fabs(v) > 1.0)
    return value_error(opt, text, "is out of range: too large for a double");
  if (errno == ERANGE)
    return value_error(opt, text, "is out of range: too close to zero for a "
                       "double (it would be rounded)");
  if (isinf(v))
    return value_error(opt, text, "is not allowed: the value must be a "
                       "finite number");
  *value = v;
  return 0;
}

int cli_parse_size(const char *opt, const char *text, size_t *value)
{
  const char *p;
  unsigned long v;

  /* strtoul alone would accept " 12", "+12" and even "-12" (negated
     modulo ULONG_MAX + 1), so the syntax is checked first. */
  if (text[0] == '\0')
    return value_error(opt, text, "is not a whole number: the value is "
                       "empty");
  for (p = text; *p != '\0'; p++)
    if (!isdigit((unsigned char)*p))
      return value_error(opt, text, "is not a whole number (digits only, "
                         "e.g. 4096)");
  errno = 0;
  v = strtoul(text, NULL, 10);
  if (errno == ERANGE)
    return value_error(opt, text, "is out of range: too large");
#if ULONG_MAX > SIZE_MAX
  if (v > SIZE_MAX)
    return value_error(opt, text, "is out of range: too large");
#endif
  *value = (size_t)v;
  return 0;
}

int cli_range_error(const char *opt, const char *text, const char *allowed)
{
  return value_error(opt, text, "is out of range: %s", allowed);
}

int cli_parse_double_in(const char *opt, const char *text, double lo,
                        int lo_inclusive, double hi, int hi_inclusive,
                        const char *rule, double *value)
{
  double v;
  int status = cli_parse_double(opt, text, &v);
  if (status)
    return status;
  if (!(lo_inclusive ? v >= lo : v > lo) || !(hi_inclusive ? v <= hi : v < hi))
    return cli_range_error(opt, text, rule);
  *value = v;
  return 0;
}

int cli_parse_size_in(const char *opt, const char *text, size_t lo, size_t hi,
                      const char *rule, size_t *value)
{
  size_t v;
  int status = cli_parse_size(opt, text, &v);
  if (status)
    return status;
  if (v < lo || v > hi)
    return cli_range_error(opt, text, rule);
  *value = v;
  return 0;
}

int cli_library_range_error(const char *opt, const char *text,
                            const adem_error *err)
{
  if (err->allowed[0] != '\0')
    return cli_range_error(opt, text, err->allowed);
  cli_error("%s: '%s': %s", opt, text, err->message);
  return CLI_EXIT_USAGE;
}

int cli_parse_file_name(const char *opt, const char *text, const char **value)
{
  if (text[0] == '\0') {
    cli_error("%s: '' is not a file name", opt);
    return CLI_EXIT_USAGE;
  }
  *value = text;
  return 0;
}

/* ------------------------------------------------------------------ */
/* Atomic output                                                       */
/* ------------------------------------------------------------------ */

/* "<tool>: [<opt>: ]cannot write '<path>': <reason>"; returns FAILURE. */
static int write_error(const char *opt, const char *path, const char *format,
                       ...) CLI_PRINTF(3, 4);

static int write_error(const char *opt, const char *path, const char *format,
                       ...)
{
  va_list args;
  fprintf(stderr, "%s: ", program);
  if (opt != NULL)
    fprintf(stderr, "%s: ", opt);
  fprintf(stderr, "cannot write '%s': ", path);
  va_start(args, format);
  vfprintf(stderr, format, args);
  va_end(args);
  fputc('\n', stderr);
  return CLI_EXIT_FAILURE;
}

/* The directory part of path, for messages and syncing: "." if none. */
static char *directory_of(const char *path)
{
  const char *slash = strrchr(path, '/');
  size_t len;
  char *dir;
  if (slash == NULL)
    return strdup(".");
  len = (slash == path) ? 1 : (size_t)(slash - path);  /* "/x" -> "/" */
  dir = malloc(len + 1);
  if (dir != NULL) {
    memcpy(dir, path, len);
    dir[len] = '\0';
  }
  return dir;
}

void cli_report_bad_option(int argc, char **argv, int missing_argument,
                           const char *short_options, cli_messages messages)
{
  const char *given = (optind > 0 && optind <= argc) ? argv[optind - 1] : "?";
  /* A known option that takes no argument, given one: "--wall=1".  (':'
     is in the string as getopt's own flag, never an option.)  given is
     the offending word only once getopt has moved past it: always for a
     long option, not for "-zq", whose letter is optopt. */
  int takes_none = optopt >= 256 || (optopt != 0 && optopt != ':' &&
                                     strchr(short_options, optopt));
  if (messages == CLI_MESSAGES_OPTION_FIRST) {
    if (missing_argument)
      cli_error("%s: missing argument (see --help)", given);
    else if (takes_none)
      cli_error("%s: the option takes no argument (see --help)", given);
    else if (optopt != 0)
      cli_error("-%c: unknown option (see --help)", optopt);
    else
      cli_error("%s: unknown or ambiguous option (see --help)", given);
  } else if (missing_argument) {
    cli_error("option '%s' requires an argument (see '%s --help')", given,
              cli_program());
  } else if (takes_none) {
    cli_error("option '%s' does not take an argument (see '%s --help')",
              given, cli_program());
  } else if (optopt != 0) {
    cli_error("unknown option '-%c' (see '%s --help')", optopt,
              cli_program());
  } else {
    cli_error("unknown or ambiguous option '%s' (see '%s --help')", given,
              cli_program());
  }
}

/* ------------------------------------------------------------------ */
/* The option table                                                    */
/* ------------------------------------------------------------------ */

/* A shared option: its getopt declaration and its --help line. */
typedef struct shared_option {
  const char *name;
  int code;
  int has_arg;
  const char *arg;    /* NULL for an option without an argument */
  const char *help;
} shared_option;

/* The options several tools take, each declared once (cli.h).  A tool may
   give its own help text for one, saying what it means there. */
static const shared_option shared_options[] = {
  {"help",    CLI_OPT_HELP,    no_argument,       NULL,   "print this help and exit"},
  {"version", CLI_OPT_VERSION, no_argument,       NULL,   "print the version and exit"},
  {"quiet",   CLI_OPT_QUIET,   no_argument,       NULL,   "print nothing but errors"},
  {"output",  CLI_OPT_OUTPUT,  required_argument, "FILE", "write the result to FILE"},
  {"json",    CLI_OPT_JSON,    no_argument,       NULL,
   "print the results as JSON on standard output"},
  {"csv",     CLI_OPT_CSV,     required_argument, "FILE", "write the results as CSV"},
};
#define N_SHARED (sizeof shared_options / sizeof shared_options[0])

static const shared_option *find_shared(int code)
{
  size_t k;
  for (k = 0; k < N_SHARED; k++)
    if (shared_options[k].code == code)
      return &shared_options[k];
  return NULL;
}

/* A mistake in a tool's declaration of its options: a bug of the tool,
   not of its user, found on its first run with any command line. */
static void table_bug(const char *what, const char *name)
{
  fprintf(stderr, "%s: bug in the option table: %s '%s'\n", program, what,
          name);
  abort();
}

/* Appends one option to the table being built. */
static void add_option(cli_option_table *t, size_t *n, size_t *s,
                       const char *name, int has_arg, int val)
{
  size_t k;
  if (*n >= CLI_MAX_OPTIONS)
    table_bug("more than CLI_MAX_OPTIONS options, at", name);
  for (k = 0; k < *n; k++)
    if (strcmp(t->long_options[k].name, name) == 0 ||
        t->long_options[k].val == val)
      table_bug("two options of one name or code:", name);
  t->long_options[*n].name = name;
  t->long_options[*n].has_arg = has_arg;
  t->long_options[*n].flag = NULL;
  t->long_options[*n].val = val;
  (*n)++;
  if (val < 256) {
    t->short_options[(*s)++] = (char)val;
    if (has_arg == required_argument)
      t->short_options[(*s)++] = ':';
    else if (has_arg != no_argument)
      table_bug("an optional argument (not used by adem) for", name);
  }
}

/* The getopt tables of t: its own options, the shared ones it names, -h
   and -V. */
static void build_table(cli_option_table *t)
{
  static const int always[] = { CLI_OPT_HELP, CLI_OPT_VERSION };
  const struct option *o;
  const cli_shared_option *u;
  size_t n = 0, s = 0, k;
  if (t->print_help == NULL)
    table_bug("no print_help for", "--help");
  t->short_options[s++] = ':';   /* a missing argument is ':', not '?' */
  for (o = t->own; o != NULL && o->name != NULL; o++) {
    if (find_shared(o->val) != NULL || (o->val >= 256 && o->val < CLI_OPT_OWN))
      table_bug("an own option with a shared option's code:", o->name);
    add_option(t, &n, &s, o->name, o->has_arg, o->val);
  }
  for (k = 0; k < sizeof always / sizeof always[0]; k++) {
    const shared_option *d = find_shared(always[k]);
    add_option(t, &n, &s, d->name, d->has_arg, d->code);
  }
  for (u = t->shared; u != NULL && u->code != 0; u++) {
    const shared_option *d = find_shared(u->code);
    if (d == NULL)
      table_bug("an unknown shared option code near", n > 0 ?
                t->long_options[n - 1].name : "the start");
    add_option(t, &n, &s, d->name, d->has_arg, d->code);
  }
  memset(&t->long_options[n], 0, sizeof t->long_options[n]);
  t->short_options[s] = '\0';
  t->built = 1;
}

int cli_next_option(int argc, char **argv, cli_option_table *table)
{
  int c;
  if (!table->built)
    build_table(table);
  opterr = 0;  /* every message is ours */
  c = getopt_long(argc, argv, table->short_options, table->long_options, NULL);
  if (c == ':' || c == '?') {
    cli_report_bad_option(argc, argv, c == ':', table->short_options,
                          table->messages);
    return CLI_BAD_OPTION;
  }
  if (c == CLI_OPT_HELP) {
    table->print_help();
    return CLI_OPTION_DONE;
  }
  if (c == CLI_OPT_VERSION) {
    cli_print_version();
    return CLI_OPTION_DONE;
  }
  return c;
}

void cli_print_option_help(const cli_option_table *table, int code)
{
  const shared_option *d = find_shared(code);
  const cli_shared_option *u;
  const char *arg, *help, *p;
  int width;
  if (d == NULL)
    table_bug("--help of an unknown shared option code", "?");
  arg = d->arg;
  help = d->help;
  for (u = table->shared; u != NULL && u->code != 0; u++)
    if (u->code == code) {
      if (u->arg != NULL)
        arg = u->arg;
      if (u->help != NULL)
        help = u->help;
    }
  /* "  -o, --output FILE" or "      --json" */
  if (code < 256)
    width = printf("  -%c, --%s", code, d->name);
  else
    width = printf("      --%s", d->name);
  if (arg != NULL)
    width += printf(" %s", arg);
  if (width + 2 > table->help_column) {   /* no room: the text goes below */
    putchar('\n');
    width = 0;
  }
  printf("%*s", table->help_column - width, "");
  for (p = help; *p != '\0'; p++) {
    putchar(*p);
    if (*p == '\n')
      printf("%*s", table->help_column, "");
  }
  putchar('\n');
}

void cli_print_version(void)
{
  printf("%s (adem) %s (commit %s)\n", program, adem_version(),
         adem_version_commit());
}

int cli_check_distinct_files(const struct option *long_options,
                             const int *opts, const char *const *files,
                             size_t n)
{
  size_t i, j;
  for (i = 0; i < n; i++)
    for (j = i + 1; j < n; j++)
      if (files[i] != NULL && files[j] != NULL &&
          strcmp(files[i], files[j]) == 0) {
        /* cli_option_name()'s text is static: two calls in one message
           give two names only because they are kept per option. */
        cli_error("%s and %s name the same file '%s'",
                  cli_option_name(long_options, opts[i]),
                  cli_option_name(long_options, opts[j]), files[i]);
        return CLI_EXIT_USAGE;
      }
  return 0;
}

const char *cli_option_name(const struct option *options, int c)
{
  static char names[CLI_MAX_OPTIONS][40];
  size_t k;
  for (k = 0; options[k].name != NULL; k++)
    if (options[k].val == c) {
      if (k >= CLI_MAX_OPTIONS)
        return options[k].name;   /* without its dashes: rare enough */
      if (c < 256)
        snprintf(names[k], sizeof names[k], "-%c/--%s", c, options[k].name);
      else
        snprintf(names[k], sizeof names[k], "--%s", options[k].name);
      return names[k];
    }
  return "?";
}

static void release(cli_atomic *out)
{
  free(out->path);
  free(out->tmp);
  out->path = out->tmp = NULL;
  out->fp = NULL;
}

int cli_atomic_open(cli_atomic *out, const char *opt, const char *path)
{
  static const char suffix[] = ".tmpXXXXXX";
  const char *slash = strrchr(path, '/');
  const char *base = (slash != NULL) ? slash + 1 : path;
  size_t dir_len = (size_t)(base - path);  /* including the slash */
  struct stat st;
  mode_t mask;
  int fd;

  out->path = out->tmp = NULL;
  out->fp = NULL;
  out->opt = opt;
  if (base[0] == '\0')
    return write_error(opt, path, "that is a directory name, not a file "
                       "name");
  if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
    return write_error(opt, path, "%s", strerror(EISDIR));
  if (lstat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
    return write_error(opt, path, "it exists and is not a regular file, so "
                       "it is not replaced");

  out->path = strdup(path);
  out->tmp = malloc(strlen(path) + 1 + sizeof suffix);
  if (out->path == NULL || out->tmp == NULL) {
    release(out);
    return write_error(opt, path, "%s", strerror(ENOMEM));
  }
  /* "<dir>/.<base>.tmpXXXXXX" */
  memcpy(out->tmp, path, dir_len);
  out->tmp[dir_len] = '.';
  strcpy(out->tmp + dir_len + 1, base);
  strcat(out->tmp, suffix);

  fd = mkstemp(out->tmp);
  if (fd < 0) {
    int e = errno;
    char *dir = directory_of(path);
    write_error(opt, path, "cannot create a file in directory '%s': %s",
                dir != NULL ? dir : "?", strerror(e));
    free(dir);
    release(out);
    return CLI_EXIT_FAILURE;
  }
  /* mkstemp makes the file 0600; the result should have the permissions
     of any other new file.  umask() can only be read by setting it. */
  mask = umask(0);
  umask(mask);
  if (fchmod(fd, 0666 & ~mask) != 0 || (out->fp = fdopen(fd, "w")) == NULL) {
    int e = errno;
    close(fd);
    unlink(out->tmp);
    release(out);
    return write_error(opt, path, "%s", strerror(e));
  }
  return 0;
}

int cli_atomic_commit(cli_atomic *out)
{
  const char *step = NULL;
  int e = 0;
  char *dir;
  int fd;
  /* A write error is sticky in the stream (ferror), so checking here
     covers every fprintf/fwrite the caller did not check.  Its errno is
     the best guess at the cause if the flush itself succeeds. */
  int earlier = ferror(out->fp), earlier_errno = errno;

  errno = 0;
  if (fflush(out->fp) != 0 || earlier) {
    step = "writing";
    e = (errno != 0 || !earlier) ? errno : earlier_errno;
  } else if (fsync(fileno(out->fp)) != 0) {
    step = "syncing";
    e = errno;
  }
  if (fclose(out->fp) != 0 && step == NULL) {
    step = "closing";
    e = errno;
  }
  out->fp = NULL;
  if (step == NULL && rename(out->tmp, out->path) != 0) {
    step = "renaming the temporary into place";
    e = errno;
  }
  if (step != NULL) {
    write_error(out->opt, out->path, "%s failed: %s", step,
                strerror(e != 0 ? e : EIO));
    cli_atomic_abort(out);
    return CLI_EXIT_FAILURE;
  }

  /* Make the rename durable.  Some file systems cannot sync a directory;
     the file is complete either way, so failure here is not reported. */
  dir = directory_of(out->path);
  if (dir != NULL && (fd = open(dir, O_RDONLY)) >= 0) {
    fsync(fd);
    close(fd);
  }
  free(dir);
  release(out);
  return 0;
}

void cli_atomic_abort(cli_atomic *out)
{
  if (out->fp != NULL)
    fclose(out->fp);
  if (out->tmp != NULL)
    unlink(out->tmp);
  release(out);
}

int cli_check_writable(const char *opt, const char *path)
{
  cli_atomic probe;
  int status = cli_atomic_open(&probe, opt, path);
  if (status == 0)
    cli_atomic_abort(&probe);
  return status;
}

/* ------------------------------------------------------------------ */
/* Other programs                                                      */
/* ------------------------------------------------------------------ */

int cli_find_program(const char *name, char *path, size_t size)
{
  const char *dirs = getenv("PATH"), *p, *end;
  if (dirs == NULL)
    dirs = "/usr/local/bin:/usr/bin:/bin";
  for (p = dirs;; p = end + 1) {
    struct stat st;
    size_t len;
    int n;
    end = strchr(p, ':');
    if (end == NULL)
      end = p + strlen(p);
    len = (size_t)(end - p);
    if (len == 0)
      n = snprintf(path, size, "./%s", name);
    else
      n = snprintf(path, size, "%.*s/%s", (int)len, p, name);
    if (n > 0 && (size_t)n < size && stat(path, &st) == 0
        && S_ISREG(st.st_mode) && access(path, X_OK) == 0)
      return 1;
    if (*end == '\0')
      break;
  }
  if (size > 0)
    path[0] = '\0';
  return 0;
}

int cli_run_program(const char *path, char *const argv[])
{
  pid_t pid;
  int status;
  fflush(stdout);
  fflush(stderr);
  pid = fork();
  if (pid < 0)
    return -1;
  if (pid == 0) {
    execv(path, argv);
    _exit(127);  /* as a shell reports a command it cannot run */
  }
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int cli_read_file(const char *what, const char *kind, const char *path,
                  size_t max, char **data, size_t *size)
{
  FILE *fp = fopen(path, "r");
  int status = 0;
  *data = NULL;
  *size = 0;
  if (fp == NULL) {
    cli_error("cannot read %s '%s': %s", what, path, strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  if ((*data = malloc(max + 1)) == NULL) {
    fclose(fp);
    cli_error("cannot read %s '%s': out of memory", what, path);
    return CLI_EXIT_FAILURE;
  }
  *size = fread(*data, 1, max + 1, fp);
  if (ferror(fp)) {
    cli_error("cannot read %s '%s': %s", what, path, strerror(errno));
    status = CLI_EXIT_FAILURE;
  } else if (*size > max) {
    cli_error("cannot read %s '%s': it is larger than %lu bytes, so not a %s",
              what, path, (unsigned long)max, kind);
    status = CLI_EXIT_USAGE;
  }
  fclose(fp);
  if (status != 0) {
    free(*data);
    *data = NULL;
    return status;
  }
  (*data)[*size] = '\0';
  return 0;
}
