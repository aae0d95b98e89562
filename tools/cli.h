/*
 * cli.h -- small helpers shared by the adem command-line tools
 * (adem-table, adem-collide, adem-deposit, adem-analyze, adem-sweep).
 * Tool-internal: nothing here is library API and nothing is installed.
 *
 * Every adem tool behaves the same way, and these helpers are how:
 *
 *   - Exit status: CLI_EXIT_OK (0) on success, CLI_EXIT_FAILURE (1) when
 *     the work itself failed (a file could not be written, ...), and
 *     CLI_EXIT_USAGE (2) for a bad command line.
 *   - Messages go to stderr as "<tool>: <message>".  A message about an
 *     argument names the option, the value given and what is allowed:
 *
 *         adem-table: --radius: '-3' is out of range: the radius (m) must
 *         be > 0 and finite
 *
 *   - The options several tools take (-h, -V, -q, -o, --json, --csv) are
 *     declared once, here and in cli.c, with one meaning in every tool;
 *     -h and -V are handled here too (cli_option_table below).
 *   - Numbers are parsed strictly: the whole argument must be a number,
 *     finite and representable.  "1e-6m", "", " 3", "nan", "inf" and
 *     "1e999" are all refused, never read as something else.
 *   - Output files appear atomically: each is written under a temporary
 *     name in the same directory (".<name>.tmpXXXXXX") and renamed over
 *     the final name only when complete and synced.  A reader never sees
 *     half a file, and a failed run leaves no file under the final name
 *     (an existing file of that name is replaced only on success).
 *
 * The functions that can fail print their own message and return the exit
 * status to use (0 on success), so a tool can write
 *
 *     if ((status = cli_parse_double("--radius", optarg, &r)) != 0)
 *       return status;
 *
 * Requires POSIX (mkstemp, fsync, rename); the tools are built with
 * _POSIX_C_SOURCE 200809L.
 */
#ifndef ADEM_TOOLS_CLI_H
#define ADEM_TOOLS_CLI_H

#include <getopt.h>
#include <stddef.h>
#include <stdio.h>

#if defined(__GNUC__)
#define CLI_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define CLI_PRINTF(fmt, args)
#endif

/* Exit statuses shared by all adem tools. */
enum {
  CLI_EXIT_OK = 0,       /* success */
  CLI_EXIT_FAILURE = 1,  /* the work failed: I/O, out of memory, ... */
  CLI_EXIT_USAGE = 2     /* bad command line: unknown option, bad value */
};

/*
 * The tool's name, used as the prefix of every message ("adem-table").
 * Set it once at the start of main(); the default is "adem".  The string
 * is not copied and must outlive every later call.
 */
void cli_set_program(const char *name);
const char *cli_program(void);

/* Prints "<tool>: <message>\n" on stderr. */
void cli_error(const char *format, ...) CLI_PRINTF(1, 2);

/* Prints "<tool>: '<path>': <message>\n" on stderr: a message about the
   content of an input file. */
void cli_file_error(const char *path, const char *format, ...)
  CLI_PRINTF(2, 3);

/* ------------------------------------------------------------------ */
/* Strict parsing of option values                                     */
/* ------------------------------------------------------------------ */

/*
 * Parses text as a finite double (strtod syntax: "2.5", "-1e-6", "0x1p3").
 * Refuses an empty string, leading blanks, trailing characters, NaN, an
 * infinity, and values strtod reports out of range (ERANGE: overflow, and
 * underflow to zero or into the subnormals).  On failure prints
 * "<tool>: <opt>: '<text>' is not a number (...)" and returns
 * CLI_EXIT_USAGE, leaving *value untouched; 0 on success.
 */
int cli_parse_double(const char *opt, const char *text, double *value);

/*
 * Parses text as a non-negative decimal integer that fits a size_t: digits
 * only, no sign, no blanks, no exponent ("4096", not "4.096e3").  Failure
 * as for cli_parse_double().
 */
int cli_parse_size(const char *opt, const char *text, size_t *value);

/*
 * For a value that parsed but is not allowed: prints
 * "<tool>: <opt>: '<text>' is out of range: <allowed>" and returns
 * CLI_EXIT_USAGE.  `allowed` is a sentence fragment such as "the radius (m)
 * must be > 0 and finite".
 */
int cli_range_error(const char *opt, const char *text, const char *allowed);

/*
 * A number with lo < v < hi; either end is inclusive (lo <= v, v <= hi)
 * if its flag is 1, and an end may be an infinity.  A value that does not
 * parse gets cli_parse_double()'s message, one out of range
 * cli_range_error(opt, text, rule).  *value is set only on success.
 */
int cli_parse_double_in(const char *opt, const char *text, double lo,
                        int lo_inclusive, double hi, int hi_inclusive,
                        const char *rule, double *value);

/* A whole number with lo <= v <= hi; messages as for cli_parse_size() and
   cli_range_error(). */
int cli_parse_size_in(const char *opt, const char *text, size_t lo, size_t hi,
                      const char *rule, size_t *value);

/* A file name: any text but the empty one ("<opt>: '' is not a file
   name", CLI_EXIT_USAGE).  *value points into text. */
int cli_parse_file_name(const char *opt, const char *text, const char **value);

struct adem_error;

/*
 * A value the library refused: "<tool>: <opt>: '<text>' is out of range:
 * <the library's rule>" (err->allowed, adem/error.h), so that the tool
 * and the library state the rule in the same words; a refusal that states
 * no rule gives "<tool>: <opt>: '<text>': <err->message>".  Returns
 * CLI_EXIT_USAGE.
 */
int cli_library_range_error(const char *opt, const char *text,
                            const struct adem_error *err);

/* ------------------------------------------------------------------ */
/* The option table                                                    */
/* ------------------------------------------------------------------ */

/*
 * The options that several tools take with one meaning are declared once,
 * in cli.c's table of shared options, and named here by their codes (the
 * values cli_next_option() returns for them):
 *
 *   code             option              meaning
 *   CLI_OPT_HELP     -h, --help          print the tool's help and exit 0
 *   CLI_OPT_VERSION  -V, --version       print "<tool> (adem) <version>"
 *                                        and exit 0
 *   CLI_OPT_QUIET    -q, --quiet         print nothing but errors (the tool
 *                                        says what it leaves out)
 *   CLI_OPT_OUTPUT   -o, --output FILE   where the tool's result goes
 *   CLI_OPT_JSON     --json              the results as JSON on stdout
 *   CLI_OPT_CSV      --csv FILE          the tool's table as a CSV file
 *
 * Every tool takes -h and -V, and cli_next_option() does what they ask;
 * a tool names the other shared options it takes, with its own help text
 * for each if the shared one does not say enough.  A short option is its
 * letter; a long-only option has a code from 256 up, above any character,
 * so that messages can tell it from a short one.  A tool's own long-only
 * options take codes from CLI_OPT_OWN up.
 */
enum {
  CLI_OPT_HELP = 'h',
  CLI_OPT_VERSION = 'V',
  CLI_OPT_QUIET = 'q',
  CLI_OPT_OUTPUT = 'o',
  CLI_OPT_JSON = 256,
  CLI_OPT_CSV,
  CLI_OPT_OWN = 320    /* the first code of a tool's own long-only options */
};

/*
 * How a tool words a message about an option it could not accept (see
 * cli_report_bad_option()).  CLI_MESSAGES_OPTION_FIRST is adem-deposit's
 * form, the word as given first: "-c: missing argument (see --help)",
 * "--json=1: the option takes no argument (see --help)", "-z: unknown
 * option (see --help)", "--frob: unknown or ambiguous option (see --help)".
 */
typedef enum cli_messages {
  CLI_MESSAGES_SENTENCE = 0,   /* "option '--radius' requires an argument ..." */
  CLI_MESSAGES_OPTION_FIRST
} cli_messages;

/* A shared option as one tool takes it. */
typedef struct cli_shared_option {
  int code;           /* CLI_OPT_QUIET, ...; 0 ends a list */
  const char *arg;    /* its argument's name in --help ("DIR"), or NULL for
                         the shared one ("FILE") */
  const char *help;   /* what --help says of it, lines separated by '\n',
                         or NULL for the shared text */
} cli_shared_option;

/* Room in a table: options in all (own, shared, -h and -V). */
#define CLI_MAX_OPTIONS 64

/*
 * A tool's options.  The tool fills in the first five fields (designated
 * initializers leave the rest zero); the first cli_next_option() builds
 * short_options and long_options from them, for getopt_long(): the own
 * options, the shared ones named, -h and -V.  Building checks the
 * declaration and stops the program (abort()) on a mistake in it: two
 * options of one name or code, an own option with a shared option's code,
 * an unknown shared code, more than CLI_MAX_OPTIONS options.
 */
typedef struct cli_option_table {
  const struct option *own;          /* the tool's own options, as getopt_long()
                                        takes them, ended by a zero entry */
  const cli_shared_option *shared;   /* the shared options it takes besides
                                        -h and -V, ended by a zero entry;
                                        NULL for none */
  cli_messages messages;
  void (*print_help)(void);          /* prints the tool's --help on stdout */
  int help_column;                   /* where the help text starts in the
                                        --help lines of options */
  int built;
  char short_options[3 * CLI_MAX_OPTIONS + 2];  /* starts with ':' */
  struct option long_options[CLI_MAX_OPTIONS + 1];
} cli_option_table;

/* cli_next_option()'s answer for an option it could not accept. */
#define CLI_BAD_OPTION (-2)
/* cli_next_option()'s answer after -h or -V, which it has handled. */
#define CLI_OPTION_DONE (-3)

/*
 * The next option of argv, from getopt_long() with its own messages off:
 *
 *   - its code (optarg holds its argument);
 *   - -1 when the options end (optind is the first operand);
 *   - CLI_OPTION_DONE after -h/--help (table->print_help() printed the
 *     help) or -V/--version (cli_print_version()): the tool stops there
 *     and exits with CLI_EXIT_OK;
 *   - CLI_BAD_OPTION after printing what was wrong (cli_report_bad_option()
 *     in the table's wording): the tool exits with CLI_EXIT_USAGE.
 *
 * Options are taken in the order given, so "--help --frob" prints the help
 * and "--frob --help" is refused.
 */
int cli_next_option(int argc, char **argv, cli_option_table *table);

/*
 * Prints the --help line(s) of the shared option `code` on stdout, as the
 * table takes it: "  -q, --quiet" or "      --json", the argument's name,
 * then the tool's help text for it (the shared one if the tool gives none;
 * always for -h and -V) from column table->help_column, its further lines
 * indented to that column.  A tool's print_help() calls it where the
 * option belongs in its help.
 */
void cli_print_option_help(const cli_option_table *table, int code);

/* Prints "<tool> (adem) <version>" on stdout, for --version. */
void cli_print_version(void);

/*
 * Refuses two options that name the same output file: files[k] is the
 * file of the option whose val is opts[k] in long_options, NULL if that
 * option was not given.  Prints "<a> and <b> name the same file '<f>'"
 * and returns CLI_EXIT_USAGE for the first such pair; 0 if none.
 */
int cli_check_distinct_files(const struct option *long_options,
                             const int *opts, const char *const *files,
                             size_t n);

/*
 * For a getopt_long() loop that got ':' (missing_argument = 1) or '?'
 * back: prints what was wrong with the option it could not accept --
 * "option '--radius' requires an argument", "option '--wall=1' does not
 * take an argument", "unknown option '-x'", "unknown or ambiguous option
 * '--rad'" -- each with "(see '<tool> --help')"; or, with
 * CLI_MESSAGES_OPTION_FIRST, in that wording.  short_options is the
 * string given to getopt_long() (an option letter in it that getopt
 * refused took no argument).
 */
void cli_report_bad_option(int argc, char **argv, int missing_argument,
                           const char *short_options, cli_messages messages);

/*
 * The name of the option whose val is c in options (ended by a zero
 * entry; a built table's long_options), for messages: "--radius", or
 * "-n/--knots" for one with a short form; "?" if there is none.  The text
 * stays valid until the program ends (at most CLI_MAX_OPTIONS options are
 * named; later ones get their long name alone, without the short form).
 */
const char *cli_option_name(const struct option *options, int c);

/*
 * One output file being written atomically.  Fill it with
 * cli_atomic_open(), write to fp, then end with exactly one of
 * cli_atomic_commit() or cli_atomic_abort().  (A writer that wants a file
 * name, such as HDF5, can build its file in memory and write the image to
 * fp; adem-table does so with HDF5's core driver.)
 */
typedef struct cli_atomic {
  char *path;  /* the final name, as given */
  char *tmp;   /* the temporary name: same directory, ".<base>.tmpXXXXXX" */
  FILE *fp;    /* stream open for writing on tmp */
  const char *opt;  /* the option or key it is for, in messages (may be NULL) */
} cli_atomic;

/*
 * Creates the temporary file next to `path` (mode 0666 less the umask, as
 * for any new file) and opens out->fp on it.  Refuses a path that exists
 * and is not a regular file (a directory, /dev/null, a FIFO: renaming over
 * it would replace it).  A symbolic link at `path` is replaced by the new
 * file, not followed.  On failure prints "<tool>: <opt>: cannot write '<path>':
 * <strerror>" (opt may be NULL), leaves nothing behind, and returns
 * CLI_EXIT_FAILURE with *out cleared (so cli_atomic_abort() on it is
 * harmless).
 */
int cli_atomic_open(cli_atomic *out, const char *opt, const char *path);

/*
 * Finishes the file: flushes and closes the stream (a write error that the
 * stream recorded counts as failure), fsyncs the data, renames the
 * temporary over the final name and syncs the directory.  On failure
 * prints a message naming the path, removes the temporary and returns
 * CLI_EXIT_FAILURE; 0 on success.  Either way *out is released.
 */
int cli_atomic_commit(cli_atomic *out);

/* Gives up: closes the stream, removes the temporary, releases *out.
   Safe to call on a cleared or already released *out. */
void cli_atomic_abort(cli_atomic *out);

/*
 * Checks, before any long work, that `path` can be written: that its
 * directory exists and accepts a new file there, by creating and removing
 * the very temporary that cli_atomic_open() would.  Message and return as
 * for cli_atomic_open(); nothing is left behind either way.
 */
int cli_check_writable(const char *opt, const char *path);

/* ------------------------------------------------------------------ */
/* Other programs (for instance gnuplot, to draw a plot)               */
/* ------------------------------------------------------------------ */

/*
 * Looks for an executable regular file called `name` in the directories
 * of $PATH, in order, as execvp() would (an empty entry is the current
 * directory; an unset PATH means "/usr/local/bin:/usr/bin:/bin").  On
 * success copies its path into path[0 .. size) and returns 1; returns 0
 * if there is none or its path does not fit.  Prints nothing.
 */
int cli_find_program(const char *name, char *path, size_t size);

/*
 * Runs the program at `path` with the NULL-terminated argument list argv
 * (argv[0] is its name), sharing the tool's standard input, output and
 * error, and waits for it.  stdout and stderr are flushed first, so that
 * the two programs' output stays in order.  Returns the program's exit
 * status (0 to 255; 127 if it could not be executed), or -1 if no child
 * could be created or it was killed by a signal.  Prints nothing.
 */
int cli_run_program(const char *path, char *const argv[]);

/*
 * Reads the whole file at path, at most max bytes, into a new buffer
 * (*data, *size bytes, NUL-terminated; free() it).  `what` names the file
 * in messages ("configuration", "the sweep file"), `kind` what a larger
 * file cannot be ("configuration file").  Returns 0, CLI_EXIT_FAILURE
 * (cannot be read, out of memory) or CLI_EXIT_USAGE (larger than max),
 * with a message.
 */
int cli_read_file(const char *what, const char *kind, const char *path,
                  size_t max, char **data, size_t *size);

#endif /* ADEM_TOOLS_CLI_H */
