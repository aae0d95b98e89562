/*
 * adem-table.c -- the adem-table tool: builds adem's dimensionless JKR
 * look-up table (SI eq. S5 text; doc/model.md §1), reports how accurate it
 * is, writes it to HDF5 or CSV, and prints the dimensional force-overlap
 * curve of one pair of spheres.
 *
 * It is the first thing a new user runs, so the default run (no options)
 * explains itself: what the table is, its measured interpolation error,
 * and the curve's four reference points, exact against interpolated.
 *
 * The curve, in the notation of adem/jkr.h (x = a/a0, d = delta/delta_C,
 * F_hat = F_ne/F_C; S4):
 *
 *     F_hat = 4 x^3 - 4 x^(3/2),    d = 6^(1/3) (2 x^2 - (4/3) x^(1/2)),
 *
 * and the pair scales (S5): F_C = (3/2) pi w R, a0 = (9 pi w R^2/(2 E*))^(1/3),
 * delta_C = a0^2 / (2 6^(1/3) R).
 *
 * Order of work, so that a mistake costs nothing: parse and check every
 * argument (exit 2), then check that every output file can be created
 * (exit 1, nothing written), then build the table, then write.  Files are
 * written atomically (cli.h): a failed run leaves no file under the final
 * name.  The HDF5 file is built in memory (tools/h5out.h) and written the
 * same way as the CSV files, so that all disk I/O goes through one checked
 * path.  With
 * --curve on standard output, the curve is the only thing printed there,
 * so that it can be piped into a plotting program.
 *
 * The --curve rows use adem_jkr_invert(), the exact inversion of S4, not
 * the table: they are the law itself, and need no table to be built.
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "adem/adem.h"
#include "cli.h"
#include "h5out.h"

/* Defaults of the --curve options that are decided here (the others come
   from adem_material_default() and adem_model_default()). */
#define CURVE_DEFAULT_RADIUS     1e-6  /* m; Table S1's r_p */
#define CURVE_DEFAULT_POINTS     61    /* so rows are 0.1 delta_C apart */
#define CURVE_DEFAULT_DELTA_MAX  5.0   /* delta/delta_C; zero load is 1.21 */
#define CURVE_MAX_POINTS         1000000
/* The curve's upper end is capped as the table's is (adem_jkr_table_alloc). */
#define CURVE_MAX_D              1e6

/* Column names, shared by the files and the text output. */
#define TABLE_COLUMNS "delta_over_delta_c,F_over_F_c,a_over_a0"
#define CURVE_COLUMNS \
  "delta_m,delta_over_delta_c,F_ne_N,F_over_F_c,a_m,a_over_a0,held_only"

/* ------------------------------------------------------------------ */
/* Command line                                                        */
/* ------------------------------------------------------------------ */

typedef struct options {
  /* The table. */
  size_t n;                /* knots */
  double d_max;            /* upper end, delta/delta_C */
  const char *output;      /* HDF5 file, or NULL */
  const char *csv;         /* CSV file, or NULL */
  const char *table_opt;   /* a table-only option given (-n, --d-max) */

  /* The dimensional curve. */
  int curve;               /* --curve or --curve-csv given */
  const char *curve_csv;   /* CSV file, or NULL for standard output */
  double r1, r2;           /* radii, m */
  int r2_given, wall;
  adem_material material;  /* both bodies */
  double w;                /* work of adhesion, J/m^2 */
  size_t points;
  double delta_max;        /* upper end in units of delta_C ... */
  double delta_max_m;      /* ... or in metres */
  const char *delta_max_m_text;  /* as given, for messages */
  int delta_max_given, delta_max_m_given;
  const char *curve_opt;   /* a curve-only option that was given */

  int quiet;
  int done;                /* --help or --version was handled */
} options;

enum {
  OPT_D_MAX = CLI_OPT_OWN, OPT_CURVE, OPT_CURVE_CSV, OPT_RADIUS,
  OPT_RADIUS2, OPT_WALL, OPT_E, OPT_NU, OPT_RHO, OPT_W, OPT_POINTS,
  OPT_DELTA_MAX, OPT_DELTA_MAX_M
};

static const struct option own_options[] = {
  {"knots",       required_argument, NULL, 'n'},
  {"d-max",       required_argument, NULL, OPT_D_MAX},
  {"curve",       no_argument,       NULL, OPT_CURVE},
  {"curve-csv",   required_argument, NULL, OPT_CURVE_CSV},
  {"radius",      required_argument, NULL, OPT_RADIUS},
  {"radius2",     required_argument, NULL, OPT_RADIUS2},
  {"wall",        no_argument,       NULL, OPT_WALL},
  {"E",           required_argument, NULL, OPT_E},
  {"nu",          required_argument, NULL, OPT_NU},
  {"rho",         required_argument, NULL, OPT_RHO},
  {"w",           required_argument, NULL, OPT_W},
  {"points",      required_argument, NULL, OPT_POINTS},
  {"delta-max",   required_argument, NULL, OPT_DELTA_MAX},
  {"delta-max-m", required_argument, NULL, OPT_DELTA_MAX_M},
  {NULL, 0, NULL, 0}
};

/* The shared options adem-table takes besides -h and -V (cli.h), with
   what they mean here. */
static const cli_shared_option shared_options[] = {
  {CLI_OPT_OUTPUT, NULL,
   "write the table as HDF5: datasets delta_over_delta_c,\n"
   "F_over_F_c, a_over_a0 (n doubles each) and attributes\n"
   "giving the formula, interpolation, range, measured\n"
   "errors and adem version"},
  {CLI_OPT_CSV, NULL, "write the table as CSV, header line\n" TABLE_COLUMNS},
  {CLI_OPT_QUIET, NULL, "print nothing but errors (a --curve on standard\n"
   "output is still printed)"},
  {0, NULL, NULL}
};

static void print_help(void);

static cli_option_table option_table = {
  .own = own_options, .shared = shared_options,
  .messages = CLI_MESSAGES_SENTENCE, .print_help = print_help,
  .help_column = 23
};

/* The name of option c in messages: "-o/--output", "--csv". */
static const char *opt_name(int c)
{
  return cli_option_name(option_table.long_options, c);
}
static void print_help(void)
{
  adem_material mat = adem_material_default();
  adem_model model = adem_model_default();

  printf(
"Usage: adem-table [OPTION]...\n"
"Build adem's dimensionless JKR look-up table, report its measured accuracy,\n"
"write it to a file, or print the dimensional force-overlap curve of a pair.\n"
"\n"
"The JKR law (doc/model.md §1, SI eqs. S4-S5) is one curve for every pair of\n"
"spheres when the overlap delta, the force F_ne and the contact radius a are\n"
"measured in the pair's scales delta_C, F_C and a0.  With x = a/a0:\n"
"    F_ne/F_C      = 4 x^3 - 4 x^(3/2)\n"
"    delta/delta_C = 6^(1/3) (2 x^2 - (4/3) x^(1/2))\n"
"Run without options to see the table's error and the curve's key points.\n"
"\n");
  /* Split in parts: C99 promises string literals of 4095 characters only. */
  printf(
"The table (dimensionless):\n"
"  -n, --knots N        number of knots, 16 to 10000000 (default %d)\n"
"      --d-max D        upper end in delta/delta_C, 0 < D <= 1e6 (default %g);\n"
"                       the table starts at -1, where a contact breaks\n",
    ADEM_JKR_TABLE_DEFAULT_N, ADEM_JKR_TABLE_DEFAULT_D_MAX);
  cli_print_option_help(&option_table, CLI_OPT_OUTPUT);
  cli_print_option_help(&option_table, CLI_OPT_CSV);
  putchar('\n');
  printf(
"The dimensional curve of one pair: F_ne in N against delta in m, on the\n"
"stable branch from delta = -delta_C upward:\n"
"      --curve          print the curve on standard output (nothing else is\n"
"                       printed there: it can go straight to a plot)\n"
"      --curve-csv FILE write the curve as CSV instead (implies --curve);\n"
"                       columns " "delta_m, delta_over_delta_c, F_ne_N,\n"
"                       F_over_F_c, a_m, a_over_a0, held_only\n"
"      --radius R1      radius of sphere 1, m, > 0 (default %g)\n"
"      --radius2 R2     radius of sphere 2, m, > 0 (default: R1)\n"
"      --wall           sphere 1 against a flat wall of the same material\n"
"                       (R = R1; excludes --radius2)\n"
"      --E E            Young's modulus of both bodies, Pa, > 0 (default %g)\n"
"      --nu NU          Poisson ratio of both bodies, -1 < NU < 0.5\n"
"                       (default %g)\n"
"      --rho RHO        density of both bodies, kg/m^3, > 0 (default %g);\n"
"                       enters only the effective mass m* in the header\n"
"      --w W            work of adhesion, J/m^2, > 0 (default %g); the curve\n"
"                       is laid out in units of delta_C, which w = 0 (plain\n"
"                       Hertz) does not have\n"
"      --points K       number of rows, 2 to %d (default %d)\n"
"      --delta-max D    upper end in units of delta_C, -1 < D <= 1e6\n"
"                       (default %g)\n"
"      --delta-max-m M  upper end in metres instead, -delta_C < M <= 1e6 delta_C\n"
"  Rows are equally spaced in delta.  held_only = 1 marks delta < 0: only a\n"
"  contact already made reaches those rows.  Approaching spheres feel no force\n"
"  until they touch at delta = 0, then snap to F_ne = -(8/9) F_C; the contact\n"
"  then holds in tension down to delta = -delta_C, where it breaks.\n"
"\n", CURVE_DEFAULT_RADIUS, mat.E, mat.nu, mat.rho, model.w,
    CURVE_MAX_POINTS, CURVE_DEFAULT_POINTS, CURVE_DEFAULT_DELTA_MAX);
  printf("Other:\n");
  cli_print_option_help(&option_table, CLI_OPT_QUIET);
  cli_print_option_help(&option_table, CLI_OPT_HELP);
  cli_print_option_help(&option_table, CLI_OPT_VERSION);
  printf(
"\n"
"Output files are written atomically: to a hidden temporary in the same\n"
"directory, renamed into place only when complete.  An existing file of the\n"
"same name is replaced; a failed run leaves none.  Whether each output can be\n"
"created is checked before any work is done.\n"
"\n"
"Exit status:\n"
"  0  success\n"
"  1  failure: an output file cannot be created or written (for instance its\n"
"     directory does not exist), or the table cannot be built\n"
"  2  usage error: unknown option, missing or malformed argument, value out\n"
"     of range, options that exclude each other or do not apply\n"
"\n"
"Examples:\n"
"  adem-table                        the default table: error and key points\n"
"  adem-table -o jkr_table.h5        ... and write it to HDF5\n"
"  adem-table -n 512 --csv t.csv     a coarser table as CSV, for plotting\n"
"  adem-table --curve                two 1 um spheres, default material\n"
"  adem-table --curve --radius 5e-6 --wall --delta-max 20\n"
"  adem-table --curve-csv curve.csv --w 0.01 --delta-max-m 2e-8\n");
}

static int parse_options(int argc, char **argv, options *o)
{
  adem_model model = adem_model_default();
  int c, status = 0;

  memset(o, 0, sizeof *o);
  o->n = ADEM_JKR_TABLE_DEFAULT_N;
  o->d_max = ADEM_JKR_TABLE_DEFAULT_D_MAX;
  o->r1 = CURVE_DEFAULT_RADIUS;
  o->material = adem_material_default();
  o->w = model.w;
  o->points = CURVE_DEFAULT_POINTS;
  o->delta_max = CURVE_DEFAULT_DELTA_MAX;

  while (status == 0 && (c = cli_next_option(argc, argv, &option_table)) != -1) {
    const char *name = opt_name(c);
    switch (c) {
    case 'n':
      status = cli_parse_size_in(name, optarg, 16, 10000000, "the number of "
                             "knots must be in [16, 10000000]", &o->n);
      o->table_opt = name;
      break;
    case OPT_D_MAX:
      status = cli_parse_double_in(name, optarg, 0, 0, 1e6, 1, "the table's upper "
                               "end delta/delta_C must be in (0, 1e6]",
                               &o->d_max);
      o->table_opt = name;
      break;
    case CLI_OPT_OUTPUT:
      status = cli_parse_file_name(name, optarg, &o->output);
      break;
    case CLI_OPT_CSV:
      status = cli_parse_file_name(name, optarg, &o->csv);
      break;
    case OPT_CURVE:
      o->curve = 1;
      break;
    case OPT_CURVE_CSV:
      status = cli_parse_file_name(name, optarg, &o->curve_csv);
      o->curve = 1;
      break;
    case OPT_RADIUS:
      status = cli_parse_double_in(name, optarg, 0, 0, INFINITY, 0, "the radius "
                               "(m) must be > 0 and finite", &o->r1);
      o->curve_opt = name;
      break;
    case OPT_RADIUS2:
      status = cli_parse_double_in(name, optarg, 0, 0, INFINITY, 0, "the radius "
                               "(m) must be > 0 and finite", &o->r2);
      o->r2_given = 1;
      o->curve_opt = name;
      break;
    case OPT_WALL:
      o->wall = 1;
      o->curve_opt = name;
      break;
    case OPT_E:
      status = cli_parse_double_in(name, optarg, 0, 0, INFINITY, 0, "Young's "
                               "modulus (Pa) must be > 0 and finite",
                               &o->material.E);
      o->curve_opt = name;
      break;
    case OPT_NU:
      status = cli_parse_double_in(name, optarg, -1, 0, 0.5, 0, "the Poisson "
                               "ratio must lie in (-1, 0.5)", &o->material.nu);
      o->curve_opt = name;
      break;
    case OPT_RHO:
      status = cli_parse_double_in(name, optarg, 0, 0, INFINITY, 0, "the density "
                               "(kg/m^3) must be > 0 and finite",
                               &o->material.rho);
      o->curve_opt = name;
      break;
    case OPT_W:
      status = cli_parse_double_in(name, optarg, 0, 0, INFINITY, 0, "the work of "
                               "adhesion (J/m^2) must be > 0 and finite: the "
                               "curve is in units of delta_C, which w = 0 "
                               "(Hertz) does not have", &o->w);
      o->curve_opt = name;
      break;
    case OPT_POINTS:
      status = cli_parse_size_in(name, optarg, 2, CURVE_MAX_POINTS, "the number "
                             "of rows must be in [2, 1000000]", &o->points);
      o->curve_opt = name;
      break;
    case OPT_DELTA_MAX:
      status = cli_parse_double_in(name, optarg, -1, 0, CURVE_MAX_D, 1, "the "
                               "upper end delta/delta_C must be in (-1, 1e6]",
                               &o->delta_max);
      o->delta_max_given = 1;
      o->curve_opt = name;
      break;
    case OPT_DELTA_MAX_M:
      /* Its range depends on the pair; checked in curve_upper_end(). */
      status = cli_parse_double(name, optarg, &o->delta_max_m);
      o->delta_max_m_text = optarg;
      o->delta_max_m_given = 1;
      o->curve_opt = name;
      break;
    case CLI_OPT_QUIET:
      o->quiet = 1;
      break;
    case CLI_OPTION_DONE:   /* --help or --version, printed */
      o->done = 1;
      return 0;
    default:   /* CLI_BAD_OPTION: cli_next_option() has said why */
      return CLI_EXIT_USAGE;
    }
  }
  if (status)
    return status;

  if (optind < argc) {
    cli_error("unexpected argument '%s': adem-table takes options only (see "
              "'%s --help')", argv[optind], cli_program());
    return CLI_EXIT_USAGE;
  }
  /* Options that do not apply are refused rather than silently ignored. */
  if (!o->curve && o->curve_opt != NULL) {
    cli_error("%s describes the pair of --curve; it is only used with "
              "--curve or --curve-csv", o->curve_opt);
    return CLI_EXIT_USAGE;
  }
  if (o->curve && o->output == NULL && o->csv == NULL && o->table_opt != NULL) {
    cli_error("%s: no table is built in this run (the --curve rows come from "
              "the exact inversion of S4); add -o or --csv to write one, or "
              "drop %s", o->table_opt, o->table_opt);
    return CLI_EXIT_USAGE;
  }
  if (o->wall && o->r2_given) {
    cli_error("--wall and --radius2 exclude each other: --wall puts sphere 1 "
              "against a flat wall");
    return CLI_EXIT_USAGE;
  }
  if (o->delta_max_given && o->delta_max_m_given) {
    cli_error("--delta-max and --delta-max-m exclude each other: give the "
              "curve's upper end in units of delta_C or in metres");
    return CLI_EXIT_USAGE;
  }
  {
    const int opts[3] = {CLI_OPT_OUTPUT, CLI_OPT_CSV, OPT_CURVE_CSV};
    const char *files[3];
    files[0] = o->output;
    files[1] = o->csv;
    files[2] = o->curve_csv;
    if ((status = cli_check_distinct_files(option_table.long_options, opts,
                                           files, 3)) != 0)
      return status;
  }
  if (!o->r2_given)
    o->r2 = o->r1;
  return 0;
}

/* ------------------------------------------------------------------ */
/* The default report: accuracy and reference points                   */
/* ------------------------------------------------------------------ */

/* The four reference points of doc/model.md §1, exact. */
typedef struct reference_point {
  const char *name;
  const char *d_exact_text;  /* the closed form of d, or NULL if d is simple */
  const char *meaning;
  double d, x, F_hat;
} reference_point;

static const reference_point reference_points[] = {
  {"zero load", "2 6^(1/3) / 3", "equilibrium: F_ne = 0, a = a0",
   ADEM_JKR_D_ZERO_LOAD, 1.0, 0.0},
  {"first touch", NULL, "approaching spheres snap into contact here",
   0.0, ADEM_JKR_X_FIRST_TOUCH, -8.0 / 9.0},
  {"maximum tension", "-3^(-2/3)", "the strongest pull, F_ne = -F_C",
   ADEM_JKR_D_MAX_TENSION, ADEM_JKR_X_MAX_TENSION, -1.0},
  {"separation", NULL, "a contact made earlier breaks here",
   -1.0, ADEM_JKR_X_SEPARATION, -5.0 / 9.0},
};

/* The error measure of adem_jkr_table_info, for one value. */
static double table_difference(double table, double exact)
{
  return fabs(table - exact) / fmax(1.0, fabs(exact));
}

static void print_report(const adem_jkr_table *table)
{
  adem_jkr_table_info info = adem_jkr_table_get_info(table);
  adem_material mat = adem_material_default();
  adem_model model = adem_model_default();
  adem_pair pair;
  size_t k;

  printf(
"adem-table %s: the dimensionless JKR look-up table (doc/model.md §1; SI S4-S5)\n"
"\n"
"For every pair of adhesive spheres the JKR force-overlap law is one curve,\n"
"once the overlap delta, the elastic-adhesive force F_ne (> 0 repulsive) and\n"
"the contact radius a are measured in the pair's own scales delta_C, F_C and\n"
"a0.  With x = a/a0 and d = delta/delta_C the curve is (S4)\n"
"\n"
"    F_ne/F_C = 4 x^3 - 4 x^(3/2),    d = 6^(1/3) (2 x^2 - (4/3) x^(1/2)).\n"
"\n"
"adem tabulates F_ne/F_C and a/a0 against d once, before a run, and\n"
"interpolates them with cubic splines (GSL) in u = sqrt(1 + d).  Above the\n"
"table's upper end it uses the exact inversion of S4 instead.\n"
"\n", adem_version());

  printf("Table (all numbers dimensionless)\n");
  printf("  knots                 %lu, on -1 <= d <= %g\n",
         (unsigned long)info.n, info.d_max);
  printf("  max. error, F_ne/F_C  %.2e\n", info.max_error_F);
  printf("  max. error, a/a0      %.2e\n", info.max_error_x);
  printf("  The error is max |table - exact| / max(1, |exact|), measured at the\n"
         "  midpoint of every knot interval, where a spline's error peaks;\n"
         "  doc/model.md §1 asks for at most 1e-8.\n");
  if (fmax(info.max_error_F, info.max_error_x) > 1e-8)
    printf("  Warning: this table is less accurate than that; use more knots "
           "(-n).\n");
  printf("\n");

  printf("Key points of the curve.  exact: closed form (doc/model.md §1);\n"
         "table: interpolated at the exact d; diff: |table - exact| / "
         "max(1, |exact|).\n");
  for (k = 0; k < sizeof reference_points / sizeof reference_points[0]; k++) {
    const reference_point *p = &reference_points[k];
    double F_tab = NAN, x_tab = NAN;
    adem_jkr_table_eval(table, p->d, &F_tab, &x_tab);
    if (p->d_exact_text != NULL)
      printf("\n  %-16s d = %s = %.15g\n", p->name, p->d_exact_text, p->d);
    else
      printf("\n  %-16s d = %g\n", p->name, p->d);
    printf("  %-16s %s%s\n", "", p->meaning,
           p->d > info.d_max ? " (above d_max: exact inversion)" : "");
    printf("                      %19s %19s %9s\n", "exact", "table", "diff");
    printf("    x = a/a0          %19.15f %19.15f %9.1e\n", p->x, x_tab,
           table_difference(x_tab, p->x));
    printf("    F_hat = F_ne/F_C  %19.15f %19.15f %9.1e\n", p->F_hat, F_tab,
           table_difference(F_tab, p->F_hat));
  }

  /* One dimensional example, so that the units are not abstract. */
  if (adem_jkr_pair(CURVE_DEFAULT_RADIUS, &mat, CURVE_DEFAULT_RADIUS, &mat,
                    model.w, &pair, NULL) == ADEM_OK)
    printf("\n"
"For scale: two spheres of radius %g m of the default material (E = %g Pa,\n"
"nu = %g, w = %g J/m^2) have F_C = %.3g N, a0 = %.3g m and\n"
"delta_C = %.3g m.  ",
           CURVE_DEFAULT_RADIUS, mat.E, mat.nu, model.w, pair.F_c, pair.a0,
           pair.delta_c);
  printf(
"'adem-table --curve' prints their curve in N and m;\n"
"-o FILE (HDF5) or --csv FILE writes this table; --help lists every option.\n");
}

/* ------------------------------------------------------------------ */
/* Writing the table                                                   */
/* ------------------------------------------------------------------ */

/* Texts stored with the table, so that the file explains itself. */
static const char text_title[] =
  "adem: the dimensionless JKR force-overlap curve (SI eqs. S4-S5, "
  "doc/model.md §1), knots of the look-up table";
static const char text_formula[] =
  "F_ne/F_C = 4 x^3 - 4 x^(3/2); delta/delta_C = 6^(1/3) (2 x^2 - (4/3) "
  "x^(1/2)); x = a/a0 (SI eq. S4). Stable branch x >= 6^(-2/3), on which "
  "delta/delta_C runs over [-1, inf). F_ne > 0 is repulsive.";
static const char text_scales[] =
  "F_C = (3/2) pi w R (N); a0 = (9 pi w R^2 / (2 E*))^(1/3) (m); "
  "delta_C = a0^2 / (2 6^(1/3) R) (m); R effective radius, E* effective "
  "modulus, w work of adhesion (SI eq. S5)";
static const char text_interpolation[] =
  "The knots are exact points of S4, uniform in t = sqrt(a/a0) - 6^(-1/3). "
  "adem interpolates F_over_F_c and a_over_a0 with GSL cubic splines "
  "(gsl_interp_cspline) in u = sqrt(1 + delta/delta_C), which removes the "
  "square-root singularity at separation; its splines run a few knots past "
  "both ends of the range so that the end conditions fall outside it. "
  "Above d_max adem uses the exact inversion of S4, never an extrapolation.";
static const char text_errors[] =
  "max_error_F = max |F_table - F_exact| / max(1, |F_exact|), max_error_x = "
  "max |x_table - x_exact| / max(1, x_exact), measured at the midpoint (in t) "
  "of every knot interval against S4";

/* The units attribute of every dataset: the table is dimensionless. */
static const char text_units[] = "1 (dimensionless)";

/*
 * Writes the table as HDF5.  The file is built in memory and written
 * atomically by h5out (tools/h5out.h), like every adem HDF5 file: HDF5
 * itself never touches the disk, so every I/O error is met in one place
 * and a failed run leaves no file under the final name.
 */
static int write_hdf5(const char *path, const adem_jkr_table *table)
{
  adem_jkr_table_info info = adem_jkr_table_get_info(table);
  const double *d, *F_hat, *x;
  hid_t file = h5out_create();
  int failed = file < 0;

  adem_jkr_table_knots(table, &d, &F_hat, &x);
  if (!failed)
    failed = h5out_doubles(file, "delta_over_delta_c", d, info.n, 1,
                           text_units, "delta/delta_C: normal overlap in "
                           "units of the critical overlap, increasing from "
                           "-1 (separation)")
             || h5out_doubles(file, "F_over_F_c", F_hat, info.n, 1,
                              text_units, "F_ne/F_C: elastic-adhesive normal "
                              "force (> 0 repulsive) in units of the "
                              "pull-off force")
             || h5out_doubles(file, "a_over_a0", x, info.n, 1, text_units,
                              "a/a0: contact radius in units of the "
                              "zero-load contact radius")
             || h5out_attr_text(file, "title", text_title)
             || h5out_attr_text(file, "formula", text_formula)
             || h5out_attr_text(file, "scales", text_scales)
             || h5out_attr_text(file, "interpolation", text_interpolation)
             || h5out_attr_i64(file, "n_points", (long long)info.n)
             || h5out_attr_double(file, "d_min", info.d_min)
             || h5out_attr_double(file, "d_max", info.d_max)
             || h5out_attr_double(file, "max_error_F", info.max_error_F)
             || h5out_attr_double(file, "max_error_x", info.max_error_x)
             || h5out_attr_text(file, "error_definition", text_errors)
             || h5out_attr_text(file, "adem_version", adem_version())
             || h5out_attr_text(file, "creator", "adem-table");
  /* Reports any failure, HDF5's or the disk's. */
  return h5out_commit(file, failed, opt_name(CLI_OPT_OUTPUT), path);
}

static int write_csv(const char *path, const adem_jkr_table *table)
{
  adem_jkr_table_info info = adem_jkr_table_get_info(table);
  const double *d, *F_hat, *x;
  cli_atomic out;
  size_t k;
  int status = cli_atomic_open(&out, opt_name(CLI_OPT_CSV), path);
  if (status)
    return status;
  adem_jkr_table_knots(table, &d, &F_hat, &x);
  /* %.17g: every double survives the round trip through text. */
  fprintf(out.fp, "%s\n", TABLE_COLUMNS);
  for (k = 0; k < info.n; k++)
    fprintf(out.fp, "%.17g,%.17g,%.17g\n", d[k], F_hat[k], x[k]);
  return cli_atomic_commit(&out);  /* reports any write error */
}

/* ------------------------------------------------------------------ */
/* The dimensional curve                                               */
/* ------------------------------------------------------------------ */

static int make_pair(const options *o, adem_pair *pair)
{
  adem_error err;
  adem_status s;
  if (o->wall)
    s = adem_jkr_pair_wall(o->r1, &o->material, &o->material, o->w, pair,
                           &err);
  else
    s = adem_jkr_pair(o->r1, &o->material, o->r2, &o->material, o->w, pair,
                      &err);
  if (s) {
    /* The options were checked one by one; this is only a safety net. */
    cli_error("%s", err.message);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

/* The curve's upper end in units of delta_C, checked; 0 or CLI_EXIT_USAGE. */
static int curve_upper_end(const options *o, const adem_pair *pair,
                           double *d_top)
{
  if (o->delta_max_m_given) {
    double d = o->delta_max_m / pair->delta_c;
    if (!(d > -1.0 && d <= CURVE_MAX_D)) {
      char rule[160];
      snprintf(rule, sizeof rule, "the upper end (m) must lie in (-delta_C, "
               "1e6 delta_C] = (%.6g, %.6g] for this pair", -pair->delta_c,
               CURVE_MAX_D * pair->delta_c);
      return cli_range_error(opt_name(OPT_DELTA_MAX_M),
                             o->delta_max_m_text, rule);
    }
    *d_top = d;
  } else {
    *d_top = o->delta_max;
  }
  return 0;
}

/* The '#' lines above the curve: the pair and its scales, with units. */
static void print_pair_header(FILE *fp, const options *o,
                              const adem_pair *pair, double d_top)
{
  fprintf(fp, "# adem-table %s: JKR force-overlap curve of one pair "
          "(doc/model.md §1; SI S3-S5)\n", adem_version());
  if (o->wall)
    fprintf(fp, "# pair: sphere of radius R1 = %g m against a flat wall\n",
            o->r1);
  else
    fprintf(fp, "# pair: spheres of radii R1 = %g m and R2 = %g m\n", o->r1,
            o->r2);
  fprintf(fp, "# both bodies: E = %g Pa, nu = %g, rho = %g kg/m^3; "
          "w = %g J/m^2\n", o->material.E, o->material.nu, o->material.rho,
          o->w);
  fprintf(fp, "#   R       = %.6e m     effective radius, %s\n", pair->R,
          o->wall ? "R = R1 against a wall" : "1/R = 1/R1 + 1/R2");
  fprintf(fp, "#   E*      = %.6e Pa    effective modulus, 1/E* = "
          "(1-nu1^2)/E1 + (1-nu2^2)/E2\n", pair->E_eff);
  fprintf(fp, "#   m*      = %.6e kg    effective mass, %s\n", pair->m_eff,
          o->wall ? "m* = m1 against a wall" : "1/m* = 1/m1 + 1/m2");
  fprintf(fp, "#   F_C     = %.6e N     pull-off force (3/2) pi w R\n",
          pair->F_c);
  fprintf(fp, "#   a0      = %.6e m     contact radius at zero load, "
          "(9 pi w R^2/(2 E*))^(1/3)\n", pair->a0);
  fprintf(fp, "#   delta_C = %.6e m     critical overlap a0^2/(2 6^(1/3) R)\n",
          pair->delta_c);
  fprintf(fp, "# %lu rows, equally spaced in delta from -delta_C to %g "
          "delta_C = %.6e m.\n", (unsigned long)o->points, d_top,
          d_top * pair->delta_c);
  fprintf(fp, "# F_ne > 0 is repulsive.  held_only = 1 (delta < 0): reached "
          "only by a contact\n"
          "# already made; approaching spheres feel no force until delta = "
          "0, then snap\n"
          "# to F_ne = -(8/9) F_C, and the contact holds down to delta = "
          "-delta_C.\n");
}

/*
 * The rows of the curve, as text columns (csv = 0) or CSV (csv = 1).
 * The exact inversion of S4 gives each row; d runs from -1 to d_top.
 */
static void print_curve_rows(FILE *fp, const options *o,
                             const adem_pair *pair, double d_top, int csv)
{
  size_t i, K = o->points;
  if (csv)
    fprintf(fp, "%s\n", CURVE_COLUMNS);
  else
    fprintf(fp, "#%13s %19s %14s %12s %14s %12s %10s\n", "delta_m",
            "delta_over_delta_c", "F_ne_N", "F_over_F_c", "a_m", "a_over_a0",
            "held_only");
  for (i = 0; i < K; i++) {
    /* Written as a weighted mean so that the ends, and d = 0 when it is a
       row, come out exact. */
    double d = ((double)(K - 1 - i) * -1.0 + (double)i * d_top)
               / (double)(K - 1);
    double F_hat = 0, x = 0;
    int held = d < 0;
    adem_jkr_invert(d, &F_hat, &x);  /* d >= -1 by construction */
    if (csv)
      fprintf(fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n",
              d * pair->delta_c, d, F_hat * pair->F_c, F_hat, x * pair->a0, x,
              held);
    else
      fprintf(fp, "%14.6e %19.7g %14.6e %12.7g %14.6e %12.7g %10d\n",
              d * pair->delta_c, d, F_hat * pair->F_c, F_hat, x * pair->a0, x,
              held);
  }
}

static int write_curve(const options *o, const adem_pair *pair, double d_top,
                       int report)
{
  cli_atomic out;
  int status;
  if (o->curve_csv == NULL) {
    print_pair_header(stdout, o, pair, d_top);
    print_curve_rows(stdout, o, pair, d_top, 0);
    return 0;
  }
  if ((status = cli_atomic_open(&out, opt_name(OPT_CURVE_CSV),
                                o->curve_csv)) != 0)
    return status;
  print_curve_rows(out.fp, o, pair, d_top, 1);
  if ((status = cli_atomic_commit(&out)) != 0)
    return status;
  if (report) {
    print_pair_header(stdout, o, pair, d_top);
    printf("Wrote the curve (%lu rows) to '%s' (CSV).\n",
           (unsigned long)o->points, o->curve_csv);
  }
  return 0;
}

/* ------------------------------------------------------------------ */

int main(int argc, char **argv)
{
  options o;
  adem_pair pair;
  adem_jkr_table *table = NULL;
  adem_error err;
  double d_top = 0;
  int want_table, report, status;

  cli_set_program("adem-table");
  /* HDF5 prints its error stack by default; failures are reported here. */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);

  status = parse_options(argc, argv, &o);
  if (status || o.done)
    return status;
  want_table = !o.curve || o.output != NULL || o.csv != NULL;
  /* With --curve on stdout the curve is all that goes there. */
  report = !o.quiet && !(o.curve && o.curve_csv == NULL);

  if (o.curve) {
    if ((status = make_pair(&o, &pair)) != 0
        || (status = curve_upper_end(&o, &pair, &d_top)) != 0)
      return status;
  }
  /* Before any work: can every output be created? */
  if ((o.output && (status = cli_check_writable(opt_name(CLI_OPT_OUTPUT), o.output)))
      || (o.csv && (status = cli_check_writable(opt_name(CLI_OPT_CSV), o.csv)))
      || (o.curve_csv
          && (status = cli_check_writable(opt_name(OPT_CURVE_CSV),
                                           o.curve_csv))))
    return status;

  if (want_table) {
    table = adem_jkr_table_alloc(o.n, o.d_max, &err);
    if (table == NULL) {
      cli_error("cannot build the table: %s", err.message);
      return CLI_EXIT_FAILURE;
    }
    if (report)
      print_report(table);
    if (o.output != NULL && (status = write_hdf5(o.output, table)) == 0
        && report)
      printf("\nWrote the table (%lu points) to '%s' (HDF5).\n",
             (unsigned long)o.n, o.output);
    if (status == 0 && o.csv != NULL
        && (status = write_csv(o.csv, table)) == 0 && report)
      printf("%sWrote the table (%lu points) to '%s' (CSV).\n",
             o.output ? "" : "\n", (unsigned long)o.n, o.csv);
    adem_jkr_table_free(table);
    if (status)
      return status;
  }
  if (o.curve) {
    if (report && want_table)
      printf("\n");
    status = write_curve(&o, &pair, d_top, report);
  }
  if (status == 0 && (fflush(stdout) != 0 || ferror(stdout))) {
    cli_error("cannot write to standard output");
    status = CLI_EXIT_FAILURE;
  }
  return status;
}
