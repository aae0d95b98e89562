/*
 * adem-analyze -- the packing measures of doc/model.md §9 for an existing
 * HDF5 result of adem-deposit: the volume fraction phi of a slab, the
 * coordination number Z and its distribution P(Z), the wall contacts, the
 * profile phi(z) as CSV, and a histogram of the contact normal forces.
 *
 * adem-deposit measures its packing once, in the default slab.  This tool
 * measures it again from the file, in any slab, so that a result can be
 * looked at in other ways without running the deposition again; with the
 * default slab it gives exactly adem-deposit's numbers (both call the
 * same functions of adem/packing.h on the same doubles).
 *
 * What it reads (tools/result.h: result_read(), which adem-deposit's
 * writer shares the names with):
 *
 *   /                      attribute configuration: the run's 'key = value'
 *                          lines; L (box side, m), r_p (m), w (J/m^2, only
 *                          for --forces) and z_wall (m, 0 if absent)
 *   /particles/position    n x 3 floats, m
 *   /particles/radius      n floats, m
 *   /contacts/i, j         m integers each; j = 2^64 - 1: the substrate
 *   /contacts/in_contact   m floats, 1 for a pair the model holds in contact
 *   /contacts/normal_force m floats, N (only for --forces)
 *   /analysis              optional: adem-deposit's own slab, phi and Z,
 *                          shown beside the new values
 *
 * The file is input and is not trusted (tools/h5in.h): a file that is
 * missing, empty, truncated, not HDF5, written by another program,
 * missing a dataset or attribute, or holding one of the wrong type or
 * shape is refused with a message that names the file, the object and
 * the problem (exit 1); so are values that make no sense (NaN positions,
 * radii <= 0, a centre below the substrate, a contact index out of
 * range, a contact listed twice).  Nothing is computed from a file that
 * failed a check.
 *
 * Order of work: parse and check every option (exit 2), check that the
 * profile CSV can be created (exit 1), read and check the file, measure,
 * then write the CSV (atomically, cli.h) and print.
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <hdf5.h>

#include <adem/adem.h>

#include "cli.h"
#include "h5in.h"
#include "json.h"
#include "result.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The force histogram has about this many bins by default, of a width
   1, 2 or 5 times a power of ten in units of F_C [decided here]: the
   forces of a bed at rest are a small fraction of F_C, so no fixed width
   suits every bed. */
#define FORCE_BINS_TARGET 20
/* More bins than this are surely a mistake in --force-bin [decided here]. */
#define FORCE_BINS_MAX 100000

/* ------------------------------------------------------------------ */
/* Command line                                                        */
/* ------------------------------------------------------------------ */

typedef struct options {
  const char *input;          /* the HDF5 result */
  double z_lo, z_hi;          /* slab ends, m (if given) */
  double z_lo_radii;          /* z_lo = z_wall + this r_p (if given) */
  double z_hi_quantile;       /* z_hi = this quantile of the heights (if given) */
  int z_lo_given, z_hi_given, z_lo_radii_given, z_hi_quantile_given;
  const char *profile_csv;    /* phi(z) as CSV, or NULL */
  double bin;                 /* profile bin width, m; 0: r_p / 2 */
  int forces;                 /* print the force histogram */
  double force_bin;           /* its bin width, units of F_C; 0: automatic */
  int json;
} options;

enum {
  OPT_Z_LO = CLI_OPT_OWN, OPT_Z_HI, OPT_Z_LO_RADII, OPT_Z_HI_QUANTILE,
  OPT_PROFILE_CSV, OPT_BIN, OPT_FORCES, OPT_FORCE_BIN
};

static const struct option own_options[] = {
  {"z-lo",          required_argument, NULL, OPT_Z_LO},
  {"z-hi",          required_argument, NULL, OPT_Z_HI},
  {"z-lo-radii",    required_argument, NULL, OPT_Z_LO_RADII},
  {"z-hi-quantile", required_argument, NULL, OPT_Z_HI_QUANTILE},
  {"profile-csv",   required_argument, NULL, OPT_PROFILE_CSV},
  {"bin",           required_argument, NULL, OPT_BIN},
  {"forces",        no_argument,       NULL, OPT_FORCES},
  {"force-bin",     required_argument, NULL, OPT_FORCE_BIN},
  {NULL, 0, NULL, 0}
};

/* The shared options adem-analyze takes besides -h and -V (cli.h), with
   what they mean here. */
static const cli_shared_option shared_options[] = {
  {CLI_OPT_JSON, NULL, "print the results as JSON (numbers exact: the\n"
   "shortest decimal that reads back as the double)"},
  {0, NULL, NULL}
};

static void print_help(void);

static cli_option_table option_table = {
  .own = own_options, .shared = shared_options,
  .messages = CLI_MESSAGES_SENTENCE, .print_help = print_help,
  .help_column = 25
};

static void print_help(void)
{
  printf(
"Usage: adem-analyze [OPTION]... RESULT.h5\n"
"Measure the packing in an HDF5 result of adem-deposit (doc/model.md §9): the\n"
"volume fraction phi of a slab z_lo <= z <= z_hi, the coordination number Z\n"
"(particle-particle contacts per particle whose centre is in the slab, JKR\n"
"necks in tension included) with its distribution P(Z), and the contacts\n"
"with the substrate.\n"
"\n"
"The slab (default: doc/model.md §9, as adem-deposit measures it):\n"
"      --z-lo Z           bottom of the slab, m\n"
"      --z-lo-radii K     bottom at z_wall + K r_p, K >= 0 (default %g)\n"
"      --z-hi Z           top of the slab, m (> --z-lo if both are given)\n"
"      --z-hi-quantile Q  top at the Q quantile of the centre heights,\n"
"                         0 < Q <= 1 (default %g; GSL's quantile)\n"
"  r_p and the box side L come from the file's configuration attribute.\n"
"\n", ADEM_PACKING_SLAB_BOTTOM_RADII, ADEM_PACKING_SLAB_TOP_QUANTILE);
  printf(
"More output:\n"
"      --profile-csv FILE write the profile phi(z) as CSV: bins from the\n"
"                         substrate to above the highest sphere; columns\n"
"                         z_lo_m,z_hi_m,z_mid_over_r_p,phi\n"
"      --bin DZ           the profile's bin width, m, > 0 (default r_p/2)\n"
"      --forces           a histogram of the particle-particle normal forces\n"
"                         F_n/F_C, F_C = (3/2) pi w R with R = r_p/2 (S5);\n"
"                         F_n < 0 is a neck in tension\n"
"      --force-bin W      its bin width in units of F_C, > 0 (default: 1, 2\n"
"                         or 5 times a power of ten, for %d bins or fewer)\n",
    FORCE_BINS_TARGET);
  cli_print_option_help(&option_table, CLI_OPT_JSON);
  cli_print_option_help(&option_table, CLI_OPT_HELP);
  cli_print_option_help(&option_table, CLI_OPT_VERSION);
  printf(
"\n"
"Exit status:\n"
"  0  success\n"
"  1  the file cannot be used (missing, not HDF5, truncated, not an\n"
"     adem-deposit result, a dataset missing or malformed, values that\n"
"     make no sense), the slab is empty, or the CSV cannot be written\n"
"  2  usage error: unknown option, malformed or out-of-range value,\n"
"     options that exclude each other, not exactly one RESULT.h5\n"
"\n"
"Examples:\n"
"  adem-analyze run.h5                       phi, Z, P(Z) in the default slab\n"
"  adem-analyze --z-lo 6e-6 --z-hi 12e-6 run.h5\n"
"  adem-analyze --z-lo-radii 2 --z-hi-quantile 0.8 --json run.h5\n"
"  adem-analyze --profile-csv phi.csv --bin 2.5e-7 --forces run.h5\n");
}

/* Parses the command line; returns 0, CLI_EXIT_USAGE, or -1 for --help
   or --version (done, exit 0). */
static int parse_options(int argc, char **argv, options *o)
{
  const char *bin_text = NULL, *force_bin_text = NULL;
  int c, status = 0;

  memset(o, 0, sizeof *o);
  while (status == 0 && (c = cli_next_option(argc, argv, &option_table)) != -1) {
    switch (c) {
    case OPT_Z_LO:
      status = cli_parse_double("--z-lo", optarg, &o->z_lo);
      o->z_lo_given = 1;
      break;
    case OPT_Z_HI:
      status = cli_parse_double("--z-hi", optarg, &o->z_hi);
      o->z_hi_given = 1;
      break;
    case OPT_Z_LO_RADII:
      status = cli_parse_double_in("--z-lo-radii", optarg, 0, 1, HUGE_VAL, 1,
                        "the number of radii must be >= 0 and finite",
                        &o->z_lo_radii);
      o->z_lo_radii_given = 1;
      break;
    case OPT_Z_HI_QUANTILE:
      status = cli_parse_double_in("--z-hi-quantile", optarg, 0, 0, 1, 1,
                        "the quantile must be in (0, 1]", &o->z_hi_quantile);
      o->z_hi_quantile_given = 1;
      break;
    case OPT_PROFILE_CSV:
      status = cli_parse_file_name("--profile-csv", optarg, &o->profile_csv);
      break;
    case OPT_BIN:
      status = cli_parse_double_in("--bin", optarg, 0, 0, HUGE_VAL, 1,
                        "the bin width (m) must be > 0 and finite", &o->bin);
      bin_text = optarg;
      break;
    case OPT_FORCES:
      o->forces = 1;
      break;
    case OPT_FORCE_BIN:
      status = cli_parse_double_in("--force-bin", optarg, 0, 0, HUGE_VAL, 1,
                        "the bin width (units of F_C) must be > 0 and finite",
                        &o->force_bin);
      force_bin_text = optarg;
      break;
    case CLI_OPT_JSON:
      o->json = 1;
      break;
    case CLI_OPTION_DONE:   /* --help or --version, printed */
      return -1;
    default:   /* CLI_BAD_OPTION: cli_next_option() has said why */
      return CLI_EXIT_USAGE;
    }
  }
  if (status)
    return status;
  if (o->z_lo_given && o->z_lo_radii_given) {
    cli_error("--z-lo and --z-lo-radii both set the bottom of the slab: give one");
    return CLI_EXIT_USAGE;
  }
  if (o->z_hi_given && o->z_hi_quantile_given) {
    cli_error("--z-hi and --z-hi-quantile both set the top of the slab: give one");
    return CLI_EXIT_USAGE;
  }
  if (o->z_lo_given && o->z_hi_given && !(o->z_lo < o->z_hi)) {
    cli_error("--z-lo %g and --z-hi %g: the slab is empty (--z-lo must be "
              "below --z-hi)", o->z_lo, o->z_hi);
    return CLI_EXIT_USAGE;
  }
  if (bin_text && !o->profile_csv) {
    cli_error("--bin %s: applies only to --profile-csv", bin_text);
    return CLI_EXIT_USAGE;
  }
  if (force_bin_text && !o->forces) {
    cli_error("--force-bin %s: applies only to --forces", force_bin_text);
    return CLI_EXIT_USAGE;
  }
  if (optind >= argc) {
    cli_error("no RESULT.h5 given (see '%s --help')", cli_program());
    return CLI_EXIT_USAGE;
  }
  if (optind + 1 < argc) {
    cli_error("'%s': one RESULT.h5 only (see '%s --help')", argv[optind + 1],
              cli_program());
    return CLI_EXIT_USAGE;
  }
  if (argv[optind][0] == '\0') {
    cli_error("'' is not a file name");
    return CLI_EXIT_USAGE;
  }
  o->input = argv[optind];
  return 0;
}

/* ------------------------------------------------------------------ */
/* Measuring                                                           */
/* ------------------------------------------------------------------ */

typedef struct measures {
  adem_packing_slab slab;
  int slab_default;           /* both ends are doc/model.md §9's */
  double phi;
  adem_packing_coordination_stats zs;
  size_t *Z_hist;             /* Z_max + 1 counts */
  double z_top;               /* top of the highest sphere, m */
  /* The profile, if asked for. */
  size_t n_bins;
  double *profile, dz;
  /* The force histogram, if asked for. */
  double F_C;                 /* N */
  double force_bin;           /* bin width used, units of F_C */
  size_t n_force_bins;
  double *edges;
  size_t *force_hist;
  adem_packing_force_stats fs;
  size_t n_pair_contacts;
} measures;

static void measures_free(measures *ms)
{
  free(ms->Z_hist);
  free(ms->profile);
  free(ms->edges);
  free(ms->force_hist);
}

/* The slab: doc/model.md §9's default, with the ends the options set. */
static int choose_slab(const options *o, const result *res,
                       const adem_packing_box *box, measures *ms)
{
  int need_default = (!o->z_lo_given && !o->z_lo_radii_given) ||
                     (!o->z_hi_given && !o->z_hi_quantile_given);
  char default_note[ADEM_ERROR_MESSAGE_SIZE] = "";
  adem_error err;

  ms->slab_default = !o->z_lo_given && !o->z_lo_radii_given &&
                     !o->z_hi_given && !o->z_hi_quantile_given;
  if (need_default) {
    /* The library's own default slab, so that the numbers are exactly
       adem-deposit's. */
    adem_status s = adem_packing_default_slab(res->n, res->z, res->r, box,
                                              res->r_p, NULL, &ms->slab, &err);
    if (s == ADEM_EDOM && res->n >= ADEM_PACKING_SLAB_MIN_PARTICLES) {
      snprintf(default_note, sizeof default_note, "%s", err.message);
    } else if (s != ADEM_OK) {
      cli_file_error(o->input, "cannot place the default slab: %s", err.message);
      return CLI_EXIT_FAILURE;
    }
  }
  if (o->z_lo_given)
    ms->slab.z_lo = o->z_lo;
  else if (o->z_lo_radii_given)
    ms->slab.z_lo = box->z_wall + o->z_lo_radii * res->r_p;
  if (o->z_hi_given) {
    ms->slab.z_hi = o->z_hi;
  } else if (o->z_hi_quantile_given) {
    double *sorted = malloc((res->n + 1) * sizeof *sorted);
    if (sorted == NULL) {
      cli_error("out of memory sorting the heights");
      return CLI_EXIT_FAILURE;
    }
    if (res->n == 0) {
      free(sorted);
      cli_file_error(o->input, "holds no particles: the quantile of their heights "
                 "is undefined");
      return CLI_EXIT_FAILURE;
    }
    memcpy(sorted, res->z, res->n * sizeof *sorted);
    gsl_sort(sorted, 1, res->n);
    ms->slab.z_hi = gsl_stats_quantile_from_sorted_data(sorted, 1, res->n,
                                                        o->z_hi_quantile);
    free(sorted);
  }
  if (!(ms->slab.z_lo < ms->slab.z_hi)) {
    if (ms->slab_default)
      cli_file_error(o->input, "%s (set the slab with --z-lo, --z-hi)", default_note);
    else
      cli_file_error(o->input, "the slab is empty: z_hi = %g m <= z_lo = %g m "
                 "(%g r_p and %g r_p above the substrate)", ms->slab.z_hi,
                 ms->slab.z_lo, (ms->slab.z_hi - box->z_wall) / res->r_p,
                 (ms->slab.z_lo - box->z_wall) / res->r_p);
    return CLI_EXIT_FAILURE;
  }
  return 0;
}

/*
 * The force histogram of the particle-particle contacts, in units of the
 * pull-off force of a pair of spheres of radius r_p (S5):
 *
 *     F_C = (3/2) pi w R,   R = r_p r_p / (r_p + r_p) = r_p / 2.
 *
 * Bins of width W (units of F_C) at multiples of W, from the one holding
 * the smallest force to the one holding the largest.  W is --force-bin,
 * or the 1-2-5 width that makes about FORCE_BINS_TARGET bins.
 */
static double nice_width(double lo, double hi)
{
  double raw = (hi - lo) / FORCE_BINS_TARGET, p, m;
  if (!(raw > 0))   /* every force the same: a bin a tenth of it wide */
    raw = fabs(hi) > 0 ? fabs(hi) / 10 : 0.1;
  p = pow(10, floor(log10(raw)));
  m = raw / p;
  return (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * p;
}

static int force_histogram(const options *o, const result *res, measures *ms)
{
  adem_packing_contacts contacts;
  adem_error err;
  double lo = HUGE_VAL, hi = -HUGE_VAL, k_lo, k_hi;
  size_t c, k;

  ms->F_C = 1.5 * M_PI * res->w * (res->r_p / 2);
  for (c = 0; c < res->m; c++)
    if (res->cj[c] != ADEM_PACKING_WALL) {
      double F = res->F_n[c] / ms->F_C;
      lo = F < lo ? F : lo;
      hi = F > hi ? F : hi;
      ms->n_pair_contacts++;
    }
  if (ms->n_pair_contacts == 0)
    return 0;
  ms->force_bin = o->force_bin > 0 ? o->force_bin : nice_width(lo, hi);
  k_lo = floor(lo / ms->force_bin);
  k_hi = floor(hi / ms->force_bin) + 1;
  if (!(k_hi - k_lo <= FORCE_BINS_MAX)) {
    cli_file_error(o->input, "the forces span %g to %g F_C: %.0f bins of "
               "width %g, more than %d; choose a wider --force-bin",
               lo, hi, k_hi - k_lo, ms->force_bin, FORCE_BINS_MAX);
    return CLI_EXIT_FAILURE;
  }
  ms->n_force_bins = (size_t)(k_hi - k_lo);
  ms->edges = malloc((ms->n_force_bins + 1) * sizeof *ms->edges);
  ms->force_hist = malloc(ms->n_force_bins * sizeof *ms->force_hist);
  if (!ms->edges || !ms->force_hist) {
    cli_error("out of memory for the force histogram");
    return CLI_EXIT_FAILURE;
  }
  for (k = 0; k <= ms->n_force_bins; k++)
    ms->edges[k] = (k_lo + (double)k) * ms->force_bin;
  contacts.n_contacts = res->m;
  contacts.i = res->ci;
  contacts.j = res->cj;
  contacts.F_n = res->F_n;
  if (adem_packing_force_histogram(res->n, &contacts, 0, ms->F_C, ms->edges,
                                   ms->n_force_bins, ms->force_hist, &ms->fs,
                                   &err) != ADEM_OK) {
    cli_file_error(o->input, "force histogram: %s", err.message);
    return CLI_EXIT_FAILURE;
  }
  return 0;
}

static int measure(const options *o, const result *res, measures *ms)
{
  adem_packing_box box;
  adem_packing_contacts contacts;
  adem_error err;
  size_t k;
  int status;

  memset(ms, 0, sizeof *ms);
  box.L_x = box.L_y = res->L;
  box.z_wall = res->z_wall;
  if ((status = choose_slab(o, res, &box, ms)) != 0)
    return status;
  if (adem_packing_slab_volume_fraction(res->n, res->z, res->r, &box, &ms->slab,
                                        &ms->phi, &err) != ADEM_OK) {
    cli_file_error(o->input, "volume fraction: %s", err.message);
    return CLI_EXIT_FAILURE;
  }
  contacts.n_contacts = res->m;
  contacts.i = res->ci;
  contacts.j = res->cj;
  contacts.F_n = res->F_n;
  /* Once for Z_max, then P(Z) in Z_max + 1 exact bins. */
  if (adem_packing_coordination(res->n, res->z, &ms->slab, &contacts, NULL,
                                NULL, 0, &ms->zs, &err) != ADEM_OK) {
    cli_file_error(o->input, "coordination: %s", err.message);
    return CLI_EXIT_FAILURE;
  }
  if ((ms->Z_hist = malloc((ms->zs.Z_max + 1) * sizeof *ms->Z_hist)) == NULL) {
    cli_error("out of memory for P(Z)");
    return CLI_EXIT_FAILURE;
  }
  adem_packing_coordination(res->n, res->z, &ms->slab, &contacts, NULL,
                            ms->Z_hist, ms->zs.Z_max + 1, &ms->zs, &err);
  ms->z_top = res->z_wall;
  for (k = 0; k < res->n; k++)
    if (res->z[k] + res->r[k] > ms->z_top)
      ms->z_top = res->z[k] + res->r[k];

  if (o->profile_csv) {
    double dz = o->bin > 0 ? o->bin : res->r_p / 2;
    if (adem_packing_profile(res->n, res->z, res->r, &box, dz, NULL, 0,
                             &ms->n_bins, NULL, &err) != ADEM_OK) {
      cli_file_error(o->input, "profile: %s", err.message);
      return CLI_EXIT_FAILURE;
    }
    if ((ms->profile = malloc((ms->n_bins + 1) * sizeof *ms->profile)) == NULL) {
      cli_error("out of memory for the profile (%lu bins)",
                (unsigned long)ms->n_bins);
      return CLI_EXIT_FAILURE;
    }
    if (adem_packing_profile(res->n, res->z, res->r, &box, dz, ms->profile,
                             ms->n_bins, &ms->n_bins, &ms->dz, &err) != ADEM_OK) {
      cli_file_error(o->input, "profile: %s", err.message);
      return CLI_EXIT_FAILURE;
    }
  }
  if (o->forces && (status = force_histogram(o, res, ms)) != 0)
    return status;
  return 0;
}

/* ------------------------------------------------------------------ */
/* Output                                                              */
/* ------------------------------------------------------------------ */

static int write_profile(const options *o, const result *res,
                         const measures *ms)
{
  cli_atomic out;
  size_t k;
  int status = cli_atomic_open(&out, "--profile-csv", o->profile_csv);
  if (status)
    return status;
  fprintf(out.fp, "z_lo_m,z_hi_m,z_mid_over_r_p,phi\n");
  for (k = 0; k < ms->n_bins; k++) {
    /* The bins of adem_packing_profile(): z_wall + k dz ... */
    double lo = res->z_wall + (double)k * ms->dz,
           hi = res->z_wall + (double)(k + 1) * ms->dz;
    char a[JSON_NUMBER_SIZE], b[JSON_NUMBER_SIZE], c[JSON_NUMBER_SIZE],
         d[JSON_NUMBER_SIZE];
    fprintf(out.fp, "%s,%s,%s,%s\n", json_exact(a, lo), json_exact(b, hi),
            json_exact(c, (0.5 * (lo + hi) - res->z_wall) / res->r_p),
            json_exact(d, ms->profile[k]));
  }
  return cli_atomic_commit(&out);
}

static void print_json(FILE *out, const options *o, const result *res,
                       const measures *ms)
{
  size_t k;
  fprintf(out, "{\n  \"adem_version\": ");
  json_string(out, adem_version());
  fprintf(out, ",\n  \"file\": ");
  json_string(out, o->input);
  fprintf(out, ",\n  \"creator\": ");
  json_string_or_null(out, res->creator);
  fprintf(out, ",\n  \"N\": %lu,\n  \"r_p\": ", (unsigned long)res->n);
  json_number(out, res->r_p);
  fprintf(out, ",\n  \"L\": ");
  json_number(out, res->L);
  fprintf(out, ",\n  \"z_wall\": ");
  json_number(out, res->z_wall);
  fprintf(out, ",\n  \"z_top\": ");
  json_number(out, ms->z_top);
  fprintf(out, ",\n  \"slab\": [");
  json_number(out, ms->slab.z_lo);
  fprintf(out, ", ");
  json_number(out, ms->slab.z_hi);
  fprintf(out, "],\n  \"slab_over_r_p\": [");
  json_number(out, (ms->slab.z_lo - res->z_wall) / res->r_p);
  fprintf(out, ", ");
  json_number(out, (ms->slab.z_hi - res->z_wall) / res->r_p);
  fprintf(out, "],\n  \"slab_default\": ");
  json_bool(out, ms->slab_default);
  fprintf(out, ",\n");
  fprintf(out, "  \"n_in_slab\": %lu,\n  \"phi\": ",
          (unsigned long)ms->zs.n_in_slab);
  json_number(out, ms->phi);
  fprintf(out, ",\n  \"Z\": ");
  json_number(out, ms->zs.Z);
  fprintf(out, ",\n  \"Z_max\": %lu,\n  \"P_Z_counts\": [",
          (unsigned long)ms->zs.Z_max);
  for (k = 0; k <= ms->zs.Z_max; k++)
    fprintf(out, "%s%lu", k ? ", " : "", (unsigned long)ms->Z_hist[k]);
  fprintf(out, "],\n  \"P_Z\": [");
  for (k = 0; k <= ms->zs.Z_max; k++) {
    fprintf(out, "%s", k ? ", " : "");
    json_number(out, (double)ms->Z_hist[k] / (double)ms->zs.n_in_slab);
  }
  fprintf(out, "],\n  \"contacts\": %lu,\n  \"wall_contacts\": %lu,\n",
          (unsigned long)ms->zs.n_pairs, (unsigned long)ms->zs.n_wall);
  fprintf(out, "  \"stored_analysis\": ");
  if (res->stored) {
    fprintf(out, "{\"slab\": [");
    json_number(out, res->stored_z_lo);
    fprintf(out, ", ");
    json_number(out, res->stored_z_hi);
    fprintf(out, "], \"phi\": ");
    json_number(out, res->stored_phi);
    fprintf(out, ", \"Z\": ");
    json_number(out, res->stored_Z);
    fprintf(out, "}");
  } else {
    fprintf(out, "null");
  }
  if (o->profile_csv) {
    fprintf(out, ",\n  \"profile\": {\"file\": ");
    json_string(out, o->profile_csv);
    fprintf(out, ", \"bins\": %lu, \"dz\": ", (unsigned long)ms->n_bins);
    json_number(out, ms->dz);
    fprintf(out, "}");
  }
  if (o->forces) {
    fprintf(out, ",\n  \"forces\": {\"F_C\": ");
    json_number(out, ms->F_C);
    fprintf(out, ", \"bin\": ");
    json_number(out, ms->force_bin);
    fprintf(out, ", \"pair_contacts\": %lu, \"tensile\": %lu,\n    \"edges\": [",
            (unsigned long)ms->n_pair_contacts, (unsigned long)ms->fs.n_tensile);
    for (k = 0; ms->n_force_bins > 0 && k <= ms->n_force_bins; k++) {
      fprintf(out, "%s", k ? ", " : "");
      json_number(out, ms->edges[k]);
    }
    fprintf(out, "],\n    \"counts\": [");
    for (k = 0; k < ms->n_force_bins; k++)
      fprintf(out, "%s%lu", k ? ", " : "", (unsigned long)ms->force_hist[k]);
    fprintf(out, "]}");
  }
  fprintf(out, "\n}\n");
}

static void print_text(FILE *out, const options *o, const result *res,
                       const measures *ms)
{
  size_t k;
  double n_in = (double)ms->zs.n_in_slab;
  fprintf(out, "adem-analyze %s: %s\n", adem_version(), o->input);
  if (res->creator)
    fprintf(out, "  written by                  %s %s\n", res->creator,
            res->version ? res->version : "(version unknown)");
  fprintf(out, "  particles                   %lu, r_p = %g m, box L = %g m, "
          "substrate at z = %g m\n", (unsigned long)res->n, res->r_p, res->L,
          res->z_wall);
  fprintf(out, "  slab                        %.6g m <= z <= %.6g m\n",
          ms->slab.z_lo, ms->slab.z_hi);
  fprintf(out, "                              = %.4g r_p to %.4g r_p above "
          "the substrate%s\n", (ms->slab.z_lo - res->z_wall) / res->r_p,
          (ms->slab.z_hi - res->z_wall) / res->r_p,
          ms->slab_default ? " (the default of doc/model.md §9)" : "");
  fprintf(out, "  particles in the slab       %lu\n",
          (unsigned long)ms->zs.n_in_slab);
  fprintf(out, "  volume fraction phi         %.6g\n", ms->phi);
  fprintf(out, "  coordination number Z       %.6g\n", ms->zs.Z);
  fprintf(out, "  P(Z)                          Z  particles    P(Z)\n");
  for (k = 0; k <= ms->zs.Z_max; k++)
    fprintf(out, "                              %2lu  %9lu  %6.4f\n",
            (unsigned long)k, (unsigned long)ms->Z_hist[k],
            (double)ms->Z_hist[k] / n_in);
  fprintf(out, "  contacts (whole bed)        %lu particle-particle, %lu with "
          "the wall\n", (unsigned long)ms->zs.n_pairs,
          (unsigned long)ms->zs.n_wall);
  if (res->stored && ms->slab_default)
    fprintf(out, "  the file's own analysis     phi = %.6g, Z = %.6g (%s)\n",
            res->stored_phi, res->stored_Z,
            res->stored_phi == ms->phi && res->stored_Z == ms->zs.Z &&
            res->stored_z_lo == ms->slab.z_lo && res->stored_z_hi == ms->slab.z_hi
                ? "identical" : "different");
  if (o->profile_csv)
    fprintf(out, "  profile phi(z)              %lu bins of %g m (%g r_p) "
            "written to %s\n", (unsigned long)ms->n_bins, ms->dz,
            ms->dz / res->r_p, o->profile_csv);
  if (o->forces) {
    fprintf(out, "  normal forces F_n/F_C       F_C = (3/2) pi w R = %.4g N, "
            "R = r_p/2\n", ms->F_C);
    fprintf(out, "                              %lu particle-particle contacts, "
            "%lu in tension (F_n < 0)\n", (unsigned long)ms->n_pair_contacts,
            (unsigned long)ms->fs.n_tensile);
    fprintf(out, "                              (the wall contacts are not "
            "included)\n");
    if (ms->n_force_bins > 0)
      fprintf(out, "                                  from        to  contacts\n");
    for (k = 0; k < ms->n_force_bins; k++)
      fprintf(out, "                              %8.4g  %8.4g  %8lu\n",
              ms->edges[k], ms->edges[k + 1], (unsigned long)ms->force_hist[k]);
    if (ms->fs.n_below + ms->fs.n_above > 0)
      fprintf(out, "                              (%lu below, %lu above the "
              "bins: rounding at their ends)\n", (unsigned long)ms->fs.n_below,
              (unsigned long)ms->fs.n_above);
  }
}

/* ------------------------------------------------------------------ */

int main(int argc, char **argv)
{
  options o;
  result res;
  result_request request;
  measures ms;
  int status;

  cli_set_program("adem-analyze");
  /* HDF5 prints its error stack by default; failures are reported here. */
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);

  status = parse_options(argc, argv, &o);
  if (status < 0)
    return CLI_EXIT_OK;
  if (status)
    return status;
  if (o.profile_csv &&
      (status = cli_check_writable("--profile-csv", o.profile_csv)) != 0)
    return status;

  /* A damaged file can crash HDF5 itself: read it first in a child
     process (h5in.h), then, if that went well, here. */
  request.path = o.input;
  request.forces = o.forces;
  if ((status = h5in_run_isolated(o.input, result_probe, &request)) != 0)
    return status;
  if ((status = result_read(o.input, o.forces, &res)) != 0) {
    result_free(&res);
    return status;
  }
  status = measure(&o, &res, &ms);
  if (status == 0 && o.profile_csv)
    status = write_profile(&o, &res, &ms);
  if (status == 0) {
    if (o.json)
      print_json(stdout, &o, &res, &ms);
    else
      print_text(stdout, &o, &res, &ms);
    if (fflush(stdout) != 0 || ferror(stdout)) {
      cli_error("cannot write to standard output");
      status = CLI_EXIT_FAILURE;
    }
  }
  measures_free(&ms);
  result_free(&res);
  return status;
}
