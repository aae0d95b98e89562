/*
 * config.c -- adem-deposit's configuration: the key table, the parser,
 * resolution of derived defaults, and the printer (see config.h).
 *
 * One table lists every key once, with its type, where it lives in
 * run_config, its unit, and a line of help; parsing, printing and the help
 * text are all driven by it, so a key cannot be parsed but not printed or
 * documented.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "cli.h"
#include "config.h"

typedef enum { T_DOUBLE, T_SIZE, T_ULONG, T_INT, T_STRING, T_CHOICE } key_type;

typedef struct {
  const char *key;
  key_type type;
  size_t offset;          /* in run_config */
  const char *unit;
  const char *help;
  const char *const *choices;  /* T_CHOICE: the names of the enum's values
                                  0, 1, ..., NULL-terminated */
} key_def;

/* T_CHOICE fields are library enums, read and written as int. */
typedef char enum_is_int[sizeof(adem_break_rule) == sizeof(int) &&
                         sizeof(adem_rebound) == sizeof(int) &&
                         sizeof(adem_restructure) == sizeof(int) &&
                         sizeof(adem_rolling_radius) == sizeof(int) ? 1 : -1];

/* In the order of adem_break_rule, adem_rebound, adem_restructure and
   adem_rolling_radius. */
static const char *const break_rules[] = { "displacement", "load", NULL };
static const char *const rebound_rules[] = { "remove", "rerelease", "lid", NULL };
static const char *const restructure_choices[] = { "dynamics", "none", NULL };
static const char *const rolling_radii[] = { "effective", "sphere", NULL };

#define F(member) offsetof(run_config, member)

static const key_def keys[] = {
  /* the particles */
  { "N", T_SIZE, F(deposit.N), "", "number of spheres released (Table S1: 1000)", NULL },
  { "r_p", T_DOUBLE, F(deposit.r_p), "m", "sphere radius (Table S1: 1e-6)", NULL },
  { "rho", T_DOUBLE, F(world.material.rho), "kg/m^3", "density (Table S1: 2500)", NULL },
  { "E", T_DOUBLE, F(world.material.E), "Pa", "Young's modulus (doc/model.md §11: 1e8)", NULL },
  { "nu", T_DOUBLE, F(world.material.nu), "", "Poisson ratio, in (-1, 0.5) (doc/model.md §11: 0.33)", NULL },
  /* the contacts */
  { "w", T_DOUBLE, F(world.model.w), "J/m^2", "work of adhesion, 2 gamma (Table S1: 0.030)", NULL },
  { "mu_f", T_DOUBLE, F(world.model.mu_f), "", "sliding friction coefficient (SI: 0.3)", NULL },
  { "theta_crit", T_DOUBLE, F(world.model.theta_crit), "rad", "critical rolling angle (SI: 0.01)", NULL },
  { "alpha_n", T_DOUBLE, F(world.model.alpha_n), "", "normal damping coefficient (doc/model.md §2: 0.4); or give e_n", NULL },
  { "e_n", T_DOUBLE, F(e_n), "", "restitution coefficient in (0, 1], mapped to alpha_n by Marshall's fit (adem's own non-adhesive collisions then rebound a little faster, e.g. 0.93 for e_n = 0.9: doc chapter 3); 0: use alpha_n", NULL },
  { "wall_w", T_DOUBLE, F(world.wall_w), "J/m^2", "work of adhesion with the substrate; -1: the same as w (doc/model.md §6); 0: a Hertz (non-adhesive) wall, off which a cohesive bed can bounce (the quiet rest rule may then end a run in flight: set rest_energy_fraction)", NULL },
  { "break_rule", T_CHOICE, F(world.model.break_rule), "", "when a contact breaks: displacement (at -delta_C, default) or load (at F = -F_C)", break_rules },
  /* the box and the protocol */
  { "rolling_radius", T_CHOICE, F(world.model.rolling_radius), "", "R of the rolling law: effective (R* = r_p/2 for equal spheres, the SI, default) or sphere (2 R* = r_p; a named hypothesis, not the SI)", rolling_radii },
  { "U0", T_DOUBLE, F(deposit.U0), "m/s", "release speed (Table S2: 0.5)", NULL },
  { "L", T_DOUBLE, F(L), "m", "box side, periodic in x and y; 0: 20 r_p (Table S1)", NULL },
  { "H", T_DOUBLE, F(deposit.H), "m", "release height above the substrate; 0: 4 L (Table S1)", NULL },
  { "g", T_DOUBLE, F(world.gravity), "m/s^2", "gravity along -z (Table S1: 9.81)", NULL },
  { "dt", T_DOUBLE, F(world.dt), "s", "time step; 0: T/50 (doc/model.md §7)", NULL },
  { "release_interval", T_DOUBLE, F(deposit.release_interval), "s", "time between releases; 0: (H/U0)/50", NULL },
  { "top_gap", T_DOUBLE, F(deposit.top_gap), "m", "least gap between the bed's top and the release height; 0: 4 r_p", NULL },
  { "rest_window", T_DOUBLE, F(deposit.rest_window), "s", "quiet time that means at rest; 0: 100 oscillation periods", NULL },
  { "rest_energy_fraction", T_DOUBLE, F(deposit.rest_energy_fraction), "", "at rest when kinetic energy < this * N m U0^2 / 2 (1e-6)", NULL },
  { "rebound", T_CHOICE, F(deposit.rebound), "", "a sphere that rises above the release height: remove (it leaves: an open top, default), rerelease (put back at once at the release height, moving down at U0) or lid (reflected, speed kept)", rebound_rules },
  { "restructure", T_CHOICE, F(deposit.restructure), "", "dynamics (the contact laws move the spheres, default) or none (the ballistic-deposition limit: each sphere fixed where it first touches; no dynamics)", restructure_choices },
  { "rest_in_flight", T_DOUBLE, F(deposit.rest_in_flight), "", "at rest only while at most this fraction of the spheres are in flight (not joined to the substrate through contacts); 0: all must have landed (0.01)", NULL },
  { "time_limit", T_DOUBLE, F(deposit.time_limit), "s", "simulated time at which the run stops anyway; 0: 2 (N interval + H/U0) + 10 windows + 4 (2 H/g)^(1/2)", NULL },
  { "sleep", T_INT, F(world.sleep), "", "1: settled spheres sleep (not moved; pairs of two sleepers not evaluated; one thread); 0: every sphere stepped (0)", NULL },
  { "sleep_speed", T_DOUBLE, F(world.sleep_speed), "", "a sphere may sleep below this speed (and spin times radius), as a fraction of U0 (0.05)", NULL },
  { "sleep_force", T_DOUBLE, F(world.sleep_force), "", "a sleeping sphere wakes when its force changes by this fraction of the pull-off force F_C, or its torque by this times F_C r_p (0.05)", NULL },
  { "sleep_window", T_DOUBLE, F(world.sleep_window), "", "quiet time before a sphere sleeps, in contact times T (20)", NULL },
  { "seed", T_ULONG, F(deposit.seed), "", "seed of the random generator (1)", NULL },
  { "skin", T_DOUBLE, F(world.skin), "m", "Verlet skin of the pair list; 0: 0.1 r_p, 0.2 r_p with sleep=1 (the skin changes no result, only the cost)", NULL },
  { "threads", T_INT, F(world.threads), "", "OpenMP threads; 0: OpenMP's default; results do not depend on it", NULL },
  /* the output */
  { "output", T_STRING, F(output), "", "HDF5 result file (an XDMF sidecar is written beside it)", NULL },
  { "snapshot_every", T_SIZE, F(snapshot_every), "steps", "write a snapshot of positions every this many steps; 0: none", NULL },
  /* checkpoints (may change on --resume) */
  { "checkpoint", T_STRING, F(checkpoint), "", "checkpoint file (HDF5); default: the output's name with .ckpt.h5", NULL },
  { "checkpoint_every", T_SIZE, F(checkpoint_every), "steps", "write a checkpoint every this many steps; 0: by wall time only", NULL },
  { "checkpoint_seconds", T_DOUBLE, F(checkpoint_seconds), "s", "write a checkpoint every this many wall-clock seconds (600); 0: by steps only", NULL },
  { "unchecked_dt", T_INT, F(world.unchecked_dt), "", "1: accept a dt that cannot resolve a contact (only to test the instability guard)", NULL },
};

#define N_KEYS (sizeof keys / sizeof keys[0])

run_config config_default(void)
{
  run_config c;
  memset(&c, 0, sizeof c);
  c.world = adem_world_def_default();
  c.deposit = adem_deposit_def_default();
  c.L = 0;
  c.e_n = 0;
  strcpy(c.output, "adem-deposit.h5");
  c.snapshot_every = 0;
  c.checkpoint[0] = '\0';
  c.checkpoint_every = 0;
  c.checkpoint_seconds = 600;   /* [decided here]: lose at most 10 minutes */
  return c;
}

static const key_def *find_key(const char *key)
{
  size_t k;
  for (k = 0; k < N_KEYS; k++)
    if (strcmp(keys[k].key, key) == 0)
      return &keys[k];
  return NULL;
}

int config_set(run_config *cfg, const char *key, const char *value,
               const char *where)
{
  const key_def *def = find_key(key);
  char opt[160];
  void *field;
  if (def == NULL) {
    cli_error("%s: unknown key '%.60s' (adem-deposit --help-config lists the keys)",
              where, key);
    return CLI_EXIT_USAGE;
  }
  snprintf(opt, sizeof opt, "%s: %s", where, key);
  field = (char *)cfg + def->offset;
  switch (def->type) {
  case T_DOUBLE:
    if (cli_parse_double(opt, value, (double *)field))
      return CLI_EXIT_USAGE;
    break;
  case T_SIZE:
    if (cli_parse_size(opt, value, (size_t *)field))
      return CLI_EXIT_USAGE;
    break;
  case T_ULONG: {
    size_t v;
    if (cli_parse_size(opt, value, &v))
      return CLI_EXIT_USAGE;
    if (v > (size_t)(unsigned long)-1)
      return cli_range_error(opt, value, "the seed must fit an unsigned long");
    *(unsigned long *)field = (unsigned long)v;
    break;
  }
  case T_INT: {
    size_t v;
    if (cli_parse_size(opt, value, &v))
      return CLI_EXIT_USAGE;
    if (v > 4096) {
      char allowed[80];   /* threads and unchecked_dt share the type */
      snprintf(allowed, sizeof allowed, "%s must be in [0, 4096]", def->key);
      return cli_range_error(opt, value, allowed);
    }
    *(int *)field = (int)v;
    break;
  }
  case T_STRING:
    if (value[0] == '\0')
      return cli_range_error(opt, value, "a file name must not be empty");
    if (strlen(value) >= CONFIG_PATH_MAX)
      return cli_range_error(opt, "...", "the path is too long");
    if (strpbrk(value, "#\n") != NULL)
      return cli_range_error(opt, value, "a file name must not contain '#' or a "
                             "newline (the configuration format could not hold it)");
    /* The parser trims blanks around a value, so such a name would not read
       back from --print-config as itself (-o passes it untrimmed). */
    if (strchr(" \t\r", value[0]) != NULL ||
        strchr(" \t\r", value[strlen(value) - 1]) != NULL)
      return cli_range_error(opt, value, "a file name must not begin or end with "
                             "a blank (the configuration format could not hold it)");
    strcpy((char *)field, value);
    break;
  case T_CHOICE: {
    char allowed[160];
    int c;
    for (c = 0; def->choices[c] != NULL; c++)
      if (strcmp(value, def->choices[c]) == 0) {
        memcpy(field, &c, sizeof c);
        break;
      }
    if (def->choices[c] != NULL)
      break;
    snprintf(allowed, sizeof allowed, "%s must be", key);
    for (c = 0; def->choices[c] != NULL; c++)
      snprintf(allowed + strlen(allowed), sizeof allowed - strlen(allowed), "%s '%s'",
               c == 0 ? "" : def->choices[c + 1] == NULL ? " or" : ",",
               def->choices[c]);
    return cli_range_error(opt, value, allowed);
  }
  }
  if (strcmp(key, "alpha_n") == 0)
    cfg->alpha_n_set = 1;
  if (strcmp(key, "e_n") == 0)
    cfg->e_n_set = 1;
  return 0;
}

/* Strips leading and trailing blanks in place; returns the start. */
static char *trim(char *s)
{
  char *end;
  while (*s == ' ' || *s == '\t' || *s == '\r')
    s++;
  end = s + strlen(s);
  while (end > s && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r' ||
                     end[-1] == '\n'))
    *--end = '\0';
  return s;
}

/*
 * The parser proper works on text in memory, so that it can be tested and
 * fuzzed without files; config_read_file() only reads the file whole.
 * Lines end at '\n' (a last line without one counts); each is copied out
 * so that the comment and the blanks can be cut off in place.
 */
int config_read_buffer(run_config *cfg, const char *name, const char *data,
                       size_t size)
{
  char *line = NULL, where[CONFIG_PATH_MAX + 32];
  size_t cap = 0, start = 0;
  unsigned char seen[N_KEYS];
  unsigned long number = 0;
  int status = 0;
  memset(seen, 0, sizeof seen);
  while (status == 0 && start < size) {
    const char *nl = memchr(data + start, '\n', size - start);
    size_t len = nl ? (size_t)(nl - (data + start)) : size - start;
    char *text, *eq, *key, *value, *hash;
    const key_def *def;
    number++;
    snprintf(where, sizeof where, "%s:%lu", name, number);
    if (len + 1 > cap) {
      char *bigger = realloc(line, len + 1);
      if (bigger == NULL) {
        cli_error("%s: out of memory reading the line", where);
        status = CLI_EXIT_FAILURE;
        break;
      }
      line = bigger;
      cap = len + 1;
    }
    memcpy(line, data + start, len);
    line[len] = '\0';
    start += len + (nl != NULL);
    if (memchr(line, '\0', len) != NULL) {
      cli_error("%s: the line contains a NUL byte: not a text file?", where);
      status = CLI_EXIT_USAGE;
      break;
    }
    hash = strchr(line, '#');
    if (hash != NULL)
      *hash = '\0';
    text = trim(line);
    if (*text == '\0')
      continue;
    eq = strchr(text, '=');
    if (eq == NULL) {
      cli_error("%s: '%.60s' is not 'key = value'", where, text);
      status = CLI_EXIT_USAGE;
      break;
    }
    *eq = '\0';
    key = trim(text);
    value = trim(eq + 1);
    def = find_key(key);
    if (def != NULL) {
      if (seen[def - keys]) {
        cli_error("%s: key '%s' given twice in this file", where, key);
        status = CLI_EXIT_USAGE;
        break;
      }
      seen[def - keys] = 1;
    }
    status = config_set(cfg, key, value, where);
  }
  free(line);
  return status;
}

/* A configuration file is a few kilobytes; anything this large is not one
   (and reading it whole, say -c /dev/zero, would only exhaust memory). */
#define CONFIG_FILE_MAX (1024 * 1024)

int config_read_file(run_config *cfg, const char *path)
{
  char *data;
  size_t size;
  int status = cli_read_file("configuration", "configuration file", path,
                             CONFIG_FILE_MAX, &data, &size);
  if (status != 0)
    return status;
  status = config_read_buffer(cfg, path, data, size);
  free(data);
  return status;
}

int config_set_argument(run_config *cfg, const char *argument)
{
  char buffer[CONFIG_PATH_MAX + 256];
  char *eq;
  if (strlen(argument) >= sizeof buffer) {
    cli_error("command line: argument too long");
    return CLI_EXIT_USAGE;
  }
  strcpy(buffer, argument);
  eq = strchr(buffer, '=');
  if (eq == NULL) {
    cli_error("command line: '%s' is not key=value", argument);
    return CLI_EXIT_USAGE;
  }
  *eq = '\0';
  return config_set(cfg, trim(buffer), trim(eq + 1), "command line");
}

int config_resolve(run_config *cfg)
{
  adem_error err;
  double r_p = cfg->deposit.r_p, T = 0, dt_default = 0;
  adem_pair pair;
  size_t k;
  if (cfg->alpha_n_set && cfg->e_n_set) {
    cli_error("alpha_n and e_n both given: give one (e_n is mapped to alpha_n)");
    return CLI_EXIT_USAGE;
  }
  if (cfg->e_n_set && cfg->e_n != 0) {
    if (adem_model_alpha_from_restitution(cfg->e_n, &cfg->world.model.alpha_n, &err)) {
      cli_error("%s", err.message);
      return CLI_EXIT_USAGE;
    }
  }
  if (!(r_p > 0 && r_p < 1.0)) {
    cli_error("r_p = %g is out of range: the radius (m) must be in (0, 1)", r_p);
    return CLI_EXIT_USAGE;
  }
  if (cfg->L == 0)
    cfg->L = 20.0 * r_p;                 /* Table S1 */
  if (!(cfg->L > 0 && cfg->L < 1.0)) {
    cli_error("L = %g is out of range: the box side (m) must be in (0, 1) "
              "(or 0: 20 r_p)", cfg->L);
    return CLI_EXIT_USAGE;
  }
  cfg->world.L_x = cfg->world.L_y = cfg->L;
  cfg->world.r_min = cfg->world.r_max = r_p;
  cfg->world.U0 = cfg->deposit.U0;       /* the speed dt must resolve */
  cfg->world.wall_material = cfg->world.material;
  if (!(cfg->checkpoint_seconds >= 0 && cfg->checkpoint_seconds < 1e12)) {
    cli_error("checkpoint_seconds = %g is out of range: it must be >= 0 (0: by "
              "steps only) and finite", cfg->checkpoint_seconds);
    return CLI_EXIT_USAGE;
  }
  if (cfg->checkpoint[0] == '\0') {
    /* <output without .h5>.ckpt.h5, beside the output */
    size_t len = strlen(cfg->output);
    if (len > 3 && strcmp(cfg->output + len - 3, ".h5") == 0)
      len -= 3;
    if (len + 9 >= CONFIG_PATH_MAX) {
      cli_error("output: the path is too long to name a checkpoint beside it");
      return CLI_EXIT_USAGE;
    }
    memcpy(cfg->checkpoint, cfg->output, len);
    strcpy(cfg->checkpoint + len, ".ckpt.h5");
  }
  if (cfg->world.skin == 0)             /* the world's default, made explicit */
    cfg->world.skin = adem_world_default_skin(&cfg->world);
  /* The contact time sets the time step.  For values at the edge of double
     precision (r_p = 1e-300, rho = 1e-300, E = 1e300, ...) it underflows
     to 0 or becomes NaN, and no dt resolves it; say so here, naming the
     values it is made of, rather than let a run start with dt = 0.  The
     pairs it is computed from are formed first, because the library's
     contact-time rule does not check that they can be (their effective
     mass overflows for rho = 1e302, for instance).  Values that are out of
     range in themselves are left to the library's messages below. */
  if (adem_material_validate(&cfg->world.material, "material", NULL) == ADEM_OK &&
      adem_model_validate(&cfg->world.model, "model", NULL) == ADEM_OK &&
      (adem_jkr_pair(r_p, &cfg->world.material, r_p, &cfg->world.material,
                     cfg->world.model.w, &pair, &err) ||
       adem_jkr_pair_wall(r_p, &cfg->world.material, &cfg->world.wall_material,
                          cfg->world.wall_w < 0 ? cfg->world.model.w : cfg->world.wall_w,
                          &pair, &err))) {
    cli_error("two spheres of r_p = %g m, rho = %g kg/m^3, E = %g Pa, nu = %g "
              "are out of the range double precision can handle (%s): change "
              "these values", r_p, cfg->world.material.rho, cfg->world.material.E,
              cfg->world.material.nu, err.message);
    return CLI_EXIT_USAGE;
  }
  if (adem_integrate_contact_time(&cfg->world, &T, &dt_default, &err)) {
    cli_error("%s", err.message);
    return CLI_EXIT_USAGE;
  }
  if (!(dt_default >= DBL_MIN && T < INFINITY)) {
    cli_error("the contact time T = %g s of two spheres of r_p = %g m (rho = %g "
              "kg/m^3, E = %g Pa, nu = %g, w = %g J/m^2, U0 = %g m/s) is not a "
              "usable time scale in double precision (dt = T/%d = %g s): change "
              "these values", T, r_p, cfg->world.material.rho,
              cfg->world.material.E, cfg->world.material.nu, cfg->world.model.w,
              cfg->deposit.U0, ADEM_INTEGRATE_STEPS_PER_CONTACT, dt_default);
    return CLI_EXIT_USAGE;
  }
  if (adem_deposit_def_validate(&cfg->deposit, &cfg->world, &err)) {
    cli_error("%s", err.message);
    return CLI_EXIT_USAGE;
  }
  if (cfg->world.dt == 0)
    cfg->world.dt = dt_default;
  if (adem_deposit_def_resolve(&cfg->deposit, &cfg->world, &err)) {
    cli_error("%s", err.message);
    return CLI_EXIT_USAGE;
  }
  /* A derived value (release_interval = (H/U0)/50, time_limit, ...) can
     still overflow or fall into the subnormals when the values it comes
     from are extreme; such a value could not be read back from
     --print-config (cli_parse_double refuses both), so refuse it here.
     A key whose 0 means "derive it" must not have resolved to 0 either. */
  for (k = 0; k < N_KEYS; k++) {
    static const char *const derived[] = { "L", "H", "dt", "release_interval",
                                           "top_gap", "rest_window", "time_limit",
                                           "skin" };
    size_t d;
    int zero_means_default = 0;
    double v;
    if (keys[k].type != T_DOUBLE)
      continue;
    for (d = 0; d < sizeof derived / sizeof derived[0]; d++)
      zero_means_default |= strcmp(keys[k].key, derived[d]) == 0;
    v = *(const double *)((const char *)cfg + keys[k].offset);
    if (!isfinite(v) || (v != 0 && fabs(v) < DBL_MIN) ||
        (v == 0 && zero_means_default)) {
      cli_error("%s resolved to %g %s from the other values, which is not usable "
                "(not finite, zero, or too small for double precision): give %s "
                "explicitly or change the values it is derived from",
                keys[k].key, v, keys[k].unit, keys[k].key);
      return CLI_EXIT_USAGE;
    }
  }
  return 0;
}

/* The shortest %g form that reads back as exactly v. */
static void print_double(FILE *out, double v)
{
  char text[64];
  int digits;
  for (digits = 1; digits < 17; digits++) {
    snprintf(text, sizeof text, "%.*g", digits, v);
    if (strtod(text, NULL) == v)
      break;
  }
  if (digits == 17)
    snprintf(text, sizeof text, "%.17g", v);
  fputs(text, out);
}

void config_print(const run_config *cfg, FILE *out)
{
  size_t k;
  fprintf(out, "# adem-deposit configuration (adem %s); every key, resolved.\n",
          adem_version());
  for (k = 0; k < N_KEYS; k++) {
    const void *field = (const char *)cfg + keys[k].offset;
    if (strcmp(keys[k].key, "e_n") == 0)
      continue;   /* resolved into alpha_n */
    fprintf(out, "%-20s = ", keys[k].key);
    switch (keys[k].type) {
    case T_DOUBLE: print_double(out, *(const double *)field); break;
    case T_SIZE:   fprintf(out, "%lu", (unsigned long)*(const size_t *)field); break;
    case T_ULONG:  fprintf(out, "%lu", *(const unsigned long *)field); break;
    case T_INT:    fprintf(out, "%d", *(const int *)field); break;
    case T_STRING: fprintf(out, "%s", (const char *)field); break;
    case T_CHOICE: {
      int c;
      memcpy(&c, field, sizeof c);
      fprintf(out, "%s", keys[k].choices[c]);
      break;
    }
    }
    if (keys[k].unit[0])
      fprintf(out, "   # %s", keys[k].unit);
    fputc('\n', out);
  }
}

void config_print_help(FILE *out)
{
  size_t k;
  fprintf(out, "Configuration keys (file: 'key = value', # comments; command "
               "line: key=value):\n\n");
  for (k = 0; k < N_KEYS; k++)
    fprintf(out, "  %-20s %-8s %s\n", keys[k].key, keys[k].unit, keys[k].help);
}
