/*
 * adem-collide.c -- the adem-collide tool: one collision of two adhesive
 * spheres, or of a sphere with the substrate wall, head-on or oblique, at
 * one impact speed or over a range of them, run through adem's own world
 * and integrator (adem/world.h, adem/integrate.h).
 *
 * It is the check of the dynamics that a user can run: doc/model.md §1 gives
 * the undamped head-on theory,
 *
 *     dW  = F_C delta_C U_hat(d_break)      energy lost in one make-break
 *                                           cycle (0.935503 F_C delta_C for
 *                                           the default break rule)
 *     v_c = (2 dW / m*)^(1/2)               sticking speed
 *     e(v) = (1 - v_c^2 / v^2)^(1/2)        restitution above v_c,
 *
 * and the tool prints it beside what the simulation measures, together
 * with the contact duration, the largest overlap and force, and where the
 * impact energy went (adem_world_get_energy()).
 *
 * One collision.  The bodies start with their surfaces a small gap apart
 * (COLLIDE_GAP of the smaller radius), no spin, and relative velocity
 *
 *     v_rel = V (sin(angle) t + cos(angle) n),
 *
 * n the unit normal from sphere 1 to sphere 2 (or to the wall) at first
 * touch and t a tangent.  Two spheres move in their centre-of-mass frame
 * (total momentum zero); they are offset along t by gap tan(angle) so that
 * their centres line up along n exactly when the surfaces touch.  The
 * world steps one step at a time; after each step the tool reads the
 * contact list.  The collision ends
 *
 *   - "rebound" when the first contact has broken and the surfaces are
 *     more than delta_C apart and moving apart (after that nothing acts on
 *     them but gravity, which is 0 by default), or
 *   - "stuck" when the contact still holds after the time limit
 *     (COLLIDE_DEFAULT_TIME_LIMIT contact times T after first touch).
 *
 * The restitution coefficient is e_n = v_n,out / v_n,in of the normal
 * relative velocity of the centres; for an oblique impact e_t = v_t,out /
 * v_t,in of the tangential (sliding) velocity of the contact points,
 * spin included, with the sign kept: +1 is a frictionless glance, a
 * negative e_t a contact point that reverses.  "In" is along the normal
 * at first touch, "out" along the line of centres at separation: in an
 * oblique impact of two spheres that line turns while they slide past
 * each other (by 0.06 rad at 60 degrees and 2.5 v_c for the defaults),
 * and the normal force follows it.  Measured in the first-touch frame, an
 * undamped, frictionless glance at 60 degrees and 2.5 v_c would show
 * e_n = 0.48 where the theory at v_n says 0.60; in the separation frame
 * it shows 0.59.
 *
 * Order of work, as in adem-table, so that a mistake costs nothing: parse
 * and check every argument, including each speed's time step against the
 * library's rule (exit 2); check that every output file can be created
 * and that gnuplot is there if a plot is asked for (exit 1, nothing
 * written); then run; then write.
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "adem/adem.h"
#include "cli.h"
#include "collide.h"

enum {
  OPT_WALL = CLI_OPT_OWN, OPT_SPEED, OPT_SPEED_VC, OPT_SPEEDS, OPT_SPEEDS_VC,
  OPT_SPACING, OPT_ANGLE, OPT_RADIUS, OPT_RADIUS2, OPT_E, OPT_NU, OPT_RHO,
  OPT_W, OPT_MU_F, OPT_THETA_CRIT, OPT_ALPHA_N, OPT_E_N, OPT_BREAK_RULE,
  OPT_DT, OPT_DT_PER_T, OPT_GRAVITY, OPT_TIME_LIMIT, OPT_PLOT, OPT_HISTORY
};

static const struct option own_options[] = {
  {"wall",        no_argument,       NULL, OPT_WALL},
  {"speed",       required_argument, NULL, OPT_SPEED},
  {"speed-vc",    required_argument, NULL, OPT_SPEED_VC},
  {"speeds",      required_argument, NULL, OPT_SPEEDS},
  {"speeds-vc",   required_argument, NULL, OPT_SPEEDS_VC},
  {"spacing",     required_argument, NULL, OPT_SPACING},
  {"angle",       required_argument, NULL, OPT_ANGLE},
  {"radius",      required_argument, NULL, OPT_RADIUS},
  {"radius2",     required_argument, NULL, OPT_RADIUS2},
  {"E",           required_argument, NULL, OPT_E},
  {"nu",          required_argument, NULL, OPT_NU},
  {"rho",         required_argument, NULL, OPT_RHO},
  {"w",           required_argument, NULL, OPT_W},
  {"mu-f",        required_argument, NULL, OPT_MU_F},
  {"theta-crit",  required_argument, NULL, OPT_THETA_CRIT},
  {"alpha-n",     required_argument, NULL, OPT_ALPHA_N},
  {"e-n",         required_argument, NULL, OPT_E_N},
  {"break-rule",  required_argument, NULL, OPT_BREAK_RULE},
  {"dt",          required_argument, NULL, OPT_DT},
  {"dt-per-T",    required_argument, NULL, OPT_DT_PER_T},
  {"gravity",     required_argument, NULL, OPT_GRAVITY},
  {"time-limit",  required_argument, NULL, OPT_TIME_LIMIT},
  {"plot",        required_argument, NULL, OPT_PLOT},
  {"history",     required_argument, NULL, OPT_HISTORY},
  {NULL, 0, NULL, 0}
};

/* The shared options adem-collide takes besides -h and -V (cli.h), with
   what they mean here. */
static const cli_shared_option shared_options[] = {
  {CLI_OPT_CSV, NULL,
   "one CSV row per speed, header line\n"
   "v_in_m_s, v_n_in_m_s, v_t_in_m_s, v_over_vc,\n"
   "vn_over_vc, outcome (stuck|rebound), e_n,\n"
   "e_n_jkr_undamped, e_t, contact_time_s, delta_max_m,\n"
   "delta_max_over_delta_c, F_max_N, F_max_over_F_c,\n"
   "the energy fractions f_kin_trans ... f_balance_error,\n"
   "T_s, dt_s, steps, t_end_s; 'nan' where undefined"},
  {CLI_OPT_QUIET, NULL, NULL},
  {0, NULL, NULL}
};

static void print_help(void);

static cli_option_table option_table = {
  .own = own_options, .shared = shared_options,
  .messages = CLI_MESSAGES_SENTENCE, .print_help = print_help,
  .help_column = 23
};

/* The name of option c in messages: "--speed", "--csv". */
static const char *opt_name(int c)
{
  return cli_option_name(option_table.long_options, c);
}

static void print_help(void)
{
  adem_material mat = adem_material_default();
  adem_model model = adem_model_default();

  printf(
"Usage: adem-collide [OPTION]...\n"
"Collide two adhesive spheres (or a sphere and the flat wall), head-on or\n"
"oblique, at one impact speed or a range of them, with adem's JKR contact\n"
"model and integrator.  For each speed it reports whether the bodies stuck or\n"
"rebounded, the restitution coefficient, the contact duration, the largest\n"
"overlap and normal force, and where the impact energy went.\n"
"\n"
"Without damping, friction or obliquity the only loss is the JKR make-break\n"
"cycle, dW = 0.935503 F_C delta_C (doc/model.md §1; 0.462014 F_C delta_C with\n"
"--break-rule load).  So the bodies stick below v_c = (2 dW/m*)^(1/2) and\n"
"above it rebound with e(v) = (1 - v_c^2/v^2)^(1/2).  The tool prints v_c\n"
"and this e(v) (column e_JKR) beside its measurements.\n"
"\n");
  printf(
"The impact (speeds are of the relative velocity of the two bodies):\n"
"      --wall           sphere 1 against a flat wall of the same material,\n"
"                       at rest (doc/model.md §6), instead of two spheres\n"
"      --speed V        impact speed |v_rel|, m/s, > 0 (default %g)\n"
"      --speed-vc X     impact speed in units of the sticking speed v_c\n"
"                       (needs adhesion, w > 0)\n"
"      --speeds V1:V2:N a range: N speeds (2 to %d) from V1 to V2 m/s,\n"
"                       0 < V1 < V2; logarithmically spaced by default\n"
"      --speeds-vc X1:X2:N  the same range in units of v_c\n"
"      --spacing log|lin    spacing of a range (default log: e(v) changes\n"
"                       fastest just above v_c)\n"
"      --angle DEG      obliquity: angle between v_rel and the normal at first\n"
"                       touch, degrees, 0 <= DEG < 90 (default 0, head-on); the\n"
"                       normal part is V cos(DEG), the tangential V sin(DEG)\n"
"\n", COLLIDE_DEFAULT_SPEED, COLLIDE_MAX_SPEEDS);
  printf(
"The bodies and the model (defaults: doc/model.md §11):\n"
"      --radius R1      radius of sphere 1, m, > 0 (default %g)\n"
"      --radius2 R2     radius of sphere 2, m, > 0 (default: R1)\n"
"      --E E            Young's modulus of every body, Pa, > 0 (default %g)\n"
"      --nu NU          Poisson ratio, -1 < NU < 0.5 (default %g)\n"
"      --rho RHO        density, kg/m^3, > 0 (default %g)\n"
"      --w W            work of adhesion, J/m^2, >= 0 (default %g; 0 is plain\n"
"                       Hertz, which has no v_c, F_C or delta_C)\n"
"      --mu-f MU        sliding friction coefficient, >= 0 (default %g)\n"
"      --theta-crit TH  critical rolling angle, rad, 0 < TH < 1 (default %g)\n"
"      --alpha-n A      Marshall's normal damping coefficient, >= 0\n"
"                       (default %g; 0: no damping)\n"
"      --e-n E          or: the restitution coefficient of the equivalent\n"
"                       non-adhesive collision, 0 < E <= 1, mapped to alpha_n\n"
"                       by Marshall's fit (doc/model.md §2); excludes --alpha-n\n"
"      --break-rule R   when a contact breaks: displacement (default: at\n"
"                       delta = -delta_C) or load (at -3^(-2/3) delta_C,\n"
"                       where F = -F_C, as LAMMPS's jkr)\n"
"      --gravity G      gravity along -z, m/s^2, >= 0 (default 0 here, so\n"
"                       that only the contact acts; Table S1's is 9.81)\n"
"\n", COLLIDE_DEFAULT_RADIUS, mat.E, mat.nu, mat.rho, model.w, model.mu_f,
    model.theta_crit, model.alpha_n);
  printf(
"Time stepping:\n"
"      --dt DT          time step, s (default: the library's rule, T/%d, with\n"
"                       T the contact time of doc/model.md §7 at each impact\n"
"                       speed); must be <= T/%d at every speed\n"
"      --dt-per-T F     time step as a fraction of T at each speed,\n"
"                       0 < F <= %g; excludes --dt\n"
"      --time-limit N   give up after N contact times T from first touch\n"
"                       and call the bodies stuck if still in contact,\n"
"                       1 <= N <= %g (default %g)\n"
"\n", ADEM_INTEGRATE_STEPS_PER_CONTACT, ADEM_INTEGRATE_MIN_STEPS_PER_CONTACT,
    1.0 / ADEM_INTEGRATE_MIN_STEPS_PER_CONTACT, COLLIDE_MAX_TIME_LIMIT,
    COLLIDE_DEFAULT_TIME_LIMIT);
  printf(
"Output (a table on standard output, '#' lines for everything but rows):\n");
  cli_print_option_help(&option_table, CLI_OPT_CSV);
  printf(
"      --plot FILE      draw a PNG with gnuplot (must be on PATH): for a range,\n"
"                       e_n (and e_t) against the speed with the undamped\n"
"                       theory; for one speed, the force-overlap loop F_n/F_C\n"
"                       against delta/delta_C over the JKR curve\n"
"      --history FILE   one speed only: CSV of every step, columns\n"
"                       " HISTORY_COLUMNS "\n");
  cli_print_option_help(&option_table, CLI_OPT_QUIET);
  cli_print_option_help(&option_table, CLI_OPT_HELP);
  cli_print_option_help(&option_table, CLI_OPT_VERSION);
  putchar('\n');
  printf(
"What is reported, per speed:\n"
"  outcome    rebound: the first contact broke and the surfaces separated by\n"
"             more than delta_C; stuck: still in contact at the time limit\n"
"  e_n        normal relative speed of the centres out / in (0 if stuck);\n"
"             \"out\" is along the line of centres at separation\n"
"  e_t        oblique impacts: tangential velocity of the contact points\n"
"             (spin included) out / in, sign kept (1 = frictionless glance)\n"
"  t_contact  duration of the first contact, s, to within one time step\n"
"  delta_max, F_max  largest overlap (m, and in delta_C) and largest normal\n"
"             force F_n = elastic + damping (N, and in F_C)\n"
"  energy     at the end, as fractions of the initial kinetic energy:\n"
"             kinetic (translation, rotation), change of potential energy,\n"
"             elastic energy still stored (normal; tangential springs), and\n"
"             dissipated by damping, sliding, rolling, twisting and the\n"
"             make-break cycle.  They sum to 1 + balance error, the\n"
"             integrator's energy error.  elastic_n is counted from the\n"
"             moment of snap-in, so a neck at rest stores a negative amount.\n"
"  Each collision starts with the surfaces %g of the smaller radius apart, in\n"
"  the centre-of-mass frame, without spin.\n"
"\n"
"Accuracy.  Snap-in and break are jumps of the force that a fixed time step\n"
"places only to within one step, and just above v_c the rebound energy is\n"
"the small difference of two larger ones, so there e converges slowly and\n"
"irregularly with dt.  Undamped and head-on, for the defaults: at T/50 e is\n"
"20%% low at 1.05 v_c, within 3%% from 1.25 v_c and 2%% from 2 v_c up; at\n"
"T/200 (--dt-per-T 0.005) within 1.7%% from 1.05 v_c and 0.4%% from 2 v_c;\n"
"at T/1000 within 1%% from 1.05 v_c.  The balance column shows the same\n"
"kind of error.\n"
"\n", COLLIDE_GAP);
  printf(
"Output files are written atomically (to a hidden temporary in the same\n"
"directory, renamed into place when complete); whether each can be created\n"
"is checked before any collision runs.\n"
"\n"
"Exit status:\n"
"  0  success\n"
"  1  failure: an output file cannot be created or written, gnuplot is\n"
"     missing or fails, or a simulation fails\n"
"  2  usage error: unknown option, malformed or out-of-range value, options\n"
"     that exclude each other or do not apply\n"
"\n"
"Examples:\n"
"  adem-collide                          two 1 um spheres at 0.5 m/s\n"
"  adem-collide --speed-vc 2 --alpha-n 0 --mu-f 0    check e = sqrt(3)/2\n"
"  adem-collide --speeds-vc 0.5:5:10 --alpha-n 0 --csv e.csv --plot e.png\n"
"  adem-collide --wall --speeds 0.1:10:30 --plot wall.png\n"
"  adem-collide --angle 30 --speed 2 --plot loop.png\n");
}

/* ---------------- parsing helpers ---------------- */

/* A field of the material: parsed, set, and checked by the library. */
static int parse_material(const char *opt, const char *text, double *field,
                          adem_material *material)
{
  adem_error err;
  double saved = *field;
  int status = cli_parse_double(opt, text, field);
  if (status)
    return status;
  if (adem_material_validate(material, "material", &err)) {
    *field = saved;
    return cli_library_range_error(opt, text, &err);
  }
  return 0;
}

/* Likewise a field of the model. */
static int parse_model(const char *opt, const char *text, double *field,
                       adem_model *model)
{
  adem_error err;
  double saved = *field;
  int status = cli_parse_double(opt, text, field);
  if (status)
    return status;
  if (adem_model_validate(model, "model", &err)) {
    *field = saved;
    return cli_library_range_error(opt, text, &err);
  }
  return 0;
}

/*
 * A range "A:B:N": 0 < A < B (finite), 2 <= N <= COLLIDE_MAX_SPEEDS.
 * `unit` names what A and B are, for messages.
 */
static int parse_range(const char *opt, const char *text, const char *unit,
                       collide_options *o)
{
  char buf[256], label[300];
  char *first, *second;
  double a, b;
  size_t n;
  int status;
  const char *colon1 = strchr(text, ':');
  const char *colon2 = colon1 ? strchr(colon1 + 1, ':') : NULL;
  if (colon1 == NULL || colon2 == NULL || strchr(colon2 + 1, ':') != NULL
      || strlen(text) >= sizeof buf) {
    cli_error("%s: '%s' is not a range: expected FIRST:LAST:COUNT, e.g. "
              "0.5:5:10", opt, text);
    return CLI_EXIT_USAGE;
  }
  strcpy(buf, text);
  first = buf;
  second = buf + (colon1 - text);
  *second++ = '\0';
  buf[colon2 - text] = '\0';
  /* Messages name the option, the whole range and the part that is bad:
     "--speeds '0.1:1:2.5', COUNT: '2.5' is not a whole number". */
  snprintf(label, sizeof label, "%s '%s', FIRST", opt, text);
  if ((status = cli_parse_double(label, first, &a)) != 0)
    return status;
  snprintf(label, sizeof label, "%s '%s', LAST", opt, text);
  if ((status = cli_parse_double(label, second, &b)) != 0)
    return status;
  snprintf(label, sizeof label, "%s '%s', COUNT", opt, text);
  if ((status = cli_parse_size(label, buf + (colon2 - text) + 1, &n)) != 0)
    return status;
  if (!(a > 0 && b > a)) {
    char rule[160];
    snprintf(rule, sizeof rule, "the speeds (%s) must satisfy 0 < FIRST < "
             "LAST", unit);
    return cli_range_error(opt, text, rule);
  }
  if (n < 2 || n > COLLIDE_MAX_SPEEDS)
    return cli_range_error(opt, text, "the count must be in [2, 10000]");
  o->v1 = a;
  o->v2 = b;
  o->n_speeds = n;
  return 0;
}

/* Records which option gave the speeds; two are refused. */
static int set_speed_option(collide_options *o, const char *name)
{
  if (o->speed_opt != NULL && strcmp(o->speed_opt, name) == 0) {
    cli_error("%s is given twice: give one speed or one range", name);
    return CLI_EXIT_USAGE;
  }
  if (o->speed_opt != NULL) {
    cli_error("%s and %s exclude each other: give one speed (--speed, "
              "--speed-vc) or one range (--speeds, --speeds-vc)",
              o->speed_opt, name);
    return CLI_EXIT_USAGE;
  }
  o->speed_opt = name;
  return 0;
}

static int parse_options(int argc, char **argv, collide_options *o)
{
  int c, status = 0;
  double e_n = 0;

  memset(o, 0, sizeof *o);
  o->r1 = COLLIDE_DEFAULT_RADIUS;
  o->material = adem_material_default();
  o->model = adem_model_default();
  o->gravity = 0;
  o->v1 = o->v2 = COLLIDE_DEFAULT_SPEED;
  o->n_speeds = 1;
  o->time_limit = COLLIDE_DEFAULT_TIME_LIMIT;

  while (status == 0 && (c = cli_next_option(argc, argv, &option_table)) != -1) {
    const char *name = opt_name(c);
    switch (c) {
    case OPT_WALL:
      o->wall = 1;
      break;
    case OPT_SPEED:
    case OPT_SPEED_VC:
      if ((status = set_speed_option(o, name)) != 0)
        break;
      status = cli_parse_double_in(name, optarg, 0, 0, INFINITY, 0,
                               c == OPT_SPEED ? "the impact speed (m/s) must "
                               "be > 0 and finite" : "the impact speed (in "
                               "units of v_c) must be > 0 and finite",
                               &o->v1);
      o->v2 = o->v1;
      o->speed_vc = (c == OPT_SPEED_VC);
      break;
    case OPT_SPEEDS:
    case OPT_SPEEDS_VC:
      if ((status = set_speed_option(o, name)) != 0)
        break;
      status = parse_range(name, optarg, c == OPT_SPEEDS ? "m/s"
                           : "in units of v_c", o);
      o->speed_range = 1;
      o->speed_vc = (c == OPT_SPEEDS_VC);
      break;
    case OPT_SPACING:
      if (strcmp(optarg, "log") == 0)
        o->linear = 0;
      else if (strcmp(optarg, "lin") == 0 || strcmp(optarg, "linear") == 0)
        o->linear = 1;
      else
        status = cli_range_error(name, optarg, "the spacing must be 'log' "
                                 "or 'lin'");
      o->spacing_given = 1;
      break;
    case OPT_ANGLE:
      status = cli_parse_double_in(name, optarg, 0, 1, 90, 0, "the angle "
                               "(degrees) must be in [0, 90)", &o->angle);
      break;
    case OPT_RADIUS:
    case OPT_RADIUS2:
      status = cli_parse_double_in(name, optarg, 0, 0, INFINITY, 0, "the radius "
                               "(m) must be > 0 and finite",
                               c == OPT_RADIUS ? &o->r1 : &o->r2);
      if (c == OPT_RADIUS2)
        o->r2_given = 1;
      break;
    case OPT_E:
      status = parse_material(name, optarg, &o->material.E, &o->material);
      break;
    case OPT_NU:
      status = parse_material(name, optarg, &o->material.nu, &o->material);
      break;
    case OPT_RHO:
      status = parse_material(name, optarg, &o->material.rho, &o->material);
      break;
    case OPT_W:
      status = parse_model(name, optarg, &o->model.w, &o->model);
      break;
    case OPT_MU_F:
      status = parse_model(name, optarg, &o->model.mu_f, &o->model);
      break;
    case OPT_THETA_CRIT:
      status = parse_model(name, optarg, &o->model.theta_crit, &o->model);
      break;
    case OPT_ALPHA_N:
      status = parse_model(name, optarg, &o->model.alpha_n, &o->model);
      o->alpha_given = 1;
      break;
    case OPT_E_N: {
      adem_error err;
      double alpha;
      if ((status = cli_parse_double(name, optarg, &e_n)) != 0)
        break;
      if (adem_model_alpha_from_restitution(e_n, &alpha, &err)) {
        status = cli_library_range_error(name, optarg, &err);
        break;
      }
      o->model.alpha_n = alpha;
      o->e_n_given = 1;
      break;
    }
    case OPT_BREAK_RULE:
      if (strcmp(optarg, "displacement") == 0)
        o->model.break_rule = ADEM_BREAK_DISPLACEMENT;
      else if (strcmp(optarg, "load") == 0)
        o->model.break_rule = ADEM_BREAK_LOAD;
      else
        status = cli_range_error(name, optarg, "the break rule must be "
                                 "'displacement' or 'load'");
      break;
    case OPT_DT:
      /* Its upper bound depends on the speed; checked in plan_speeds(). */
      status = cli_parse_double_in(name, optarg, 0, 0, INFINITY, 0, "the time "
                               "step (s) must be > 0 and finite", &o->dt);
      o->dt_text = optarg;
      break;
    case OPT_DT_PER_T:
      status = cli_parse_double_in(name, optarg, 0, 0,
                               1.0 / ADEM_INTEGRATE_MIN_STEPS_PER_CONTACT, 1,
                               "the time step must be in (0, 0.1] contact "
                               "times T (doc/model.md §7: at least 10 steps per "
                               "contact)", &o->dt_per_T);
      break;
    case OPT_GRAVITY: {
      adem_world_def def = adem_world_def_default();
      adem_error err;
      if ((status = cli_parse_double(name, optarg, &def.gravity)) != 0)
        break;
      if (adem_world_def_validate(&def, &err)) {
        status = cli_library_range_error(name, optarg, &err);
        break;
      }
      o->gravity = def.gravity;
      break;
    }
    case OPT_TIME_LIMIT:
      status = cli_parse_double_in(name, optarg, 1, 1, COLLIDE_MAX_TIME_LIMIT, 1,
                               "the time limit must be in [1, 1e6] contact "
                               "times T", &o->time_limit);
      break;
    case CLI_OPT_CSV:
      status = cli_parse_file_name(name, optarg, &o->csv);
      break;
    case OPT_PLOT:
      status = cli_parse_file_name(name, optarg, &o->plot);
      break;
    case OPT_HISTORY:
      status = cli_parse_file_name(name, optarg, &o->history);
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
    cli_error("unexpected argument '%s': adem-collide takes options only "
              "(see '%s --help')", argv[optind], cli_program());
    return CLI_EXIT_USAGE;
  }
  if (o->wall && o->r2_given) {
    cli_error("--wall and --radius2 exclude each other: --wall puts sphere 1 "
              "against a flat wall");
    return CLI_EXIT_USAGE;
  }
  if (o->alpha_given && o->e_n_given) {
    cli_error("--alpha-n and --e-n exclude each other: both set the normal "
              "damping");
    return CLI_EXIT_USAGE;
  }
  if (o->dt > 0 && o->dt_per_T > 0) {
    cli_error("--dt and --dt-per-T exclude each other: both set the time "
              "step");
    return CLI_EXIT_USAGE;
  }
  if (o->spacing_given && !o->speed_range) {
    cli_error("--spacing applies to a range of speeds (--speeds or "
              "--speeds-vc) only");
    return CLI_EXIT_USAGE;
  }
  if (o->history != NULL && o->speed_range) {
    cli_error("--history records one collision: it needs one speed, not the "
              "range of %s", o->speed_opt);
    return CLI_EXIT_USAGE;
  }
  if (o->speed_vc && o->model.w == 0) {
    cli_error("%s: without adhesion (--w 0) there is no sticking speed v_c "
              "to measure speeds in; use %s", o->speed_opt,
              o->speed_range ? "--speeds" : "--speed");
    return CLI_EXIT_USAGE;
  }
  {
    const int opts[3] = {CLI_OPT_CSV, OPT_PLOT, OPT_HISTORY};
    const char *files[3];
    files[0] = o->csv;
    files[1] = o->plot;
    files[2] = o->history;
    if ((status = cli_check_distinct_files(option_table.long_options, opts,
                                           files, 3)) != 0)
      return status;
  }
  if (!o->r2_given)
    o->r2 = o->r1;
  return 0;
}

/* ------------------------------------------------------------------ */

int main(int argc, char **argv)
{
  collide_options o;
  theory th;
  plan *plans = NULL;
  result *res = NULL;
  loop lp = {NULL, NULL, 0, 0};
  cli_atomic hist;
  char gnuplot[4096];
  size_t n = 0, k;
  int status, report;

  cli_set_program("adem-collide");
  status = parse_options(argc, argv, &o);
  if (status || o.done)
    return status;
  report = !o.quiet;
  if ((status = collide_theory(&o, &th)) != 0
      || (status = collide_plan(&o, &th, &plans, &n)) != 0)
    return status;

  /* Before any work: can every output be created, is gnuplot there? */
  if ((o.csv && (status = cli_check_writable(opt_name(CLI_OPT_CSV), o.csv)))
      || (o.plot
          && (status = cli_check_writable(opt_name(OPT_PLOT), o.plot)))
      || (o.history && (status = cli_check_writable(opt_name(OPT_HISTORY),
                                                    o.history)))) {
    free(plans);
    return status;
  }
  if (o.plot && !cli_find_program("gnuplot", gnuplot, sizeof gnuplot)) {
    cli_error("%s: gnuplot is not on PATH, so '%s' cannot be drawn; install "
              "it (Debian: apt-get install gnuplot-nox) or drop --plot",
              opt_name(OPT_PLOT), o.plot);
    free(plans);
    return CLI_EXIT_FAILURE;
  }

  res = calloc(n, sizeof *res);
  if (res == NULL) {
    cli_error("out of memory");
    free(plans);
    return CLI_EXIT_FAILURE;
  }
  hist.fp = NULL;
  if (o.history
      && (status = cli_atomic_open(&hist, opt_name(OPT_HISTORY),
                                   o.history)) != 0)
    goto done;
  if (hist.fp != NULL)
    fprintf(hist.fp, "%s\n", HISTORY_COLUMNS);

  if (report) {
    collide_print_header(stdout, &o, &th, plans, n);
    collide_print_columns(stdout);
  }
  for (k = 0; k < n; k++) {
    status = collide_run(&o, &th, &plans[k], &res[k], hist.fp,
                           (o.plot && n == 1) ? &lp : NULL);
    if (status)
      break;
    if (report) {
      collide_print_row(stdout, &th, &res[k]);
      fflush(stdout);
    }
  }
  if (status) {
    if (hist.fp != NULL)
      cli_atomic_abort(&hist);
    goto done;
  }
  if (report) {
    collide_print_energy(stdout, res, n);
    collide_print_notes(stdout, &th, res, n);
  }
  if (hist.fp != NULL && (status = cli_atomic_commit(&hist)) != 0)
    goto done;
  if (o.csv && (status = collide_write_csv(o.csv, opt_name(CLI_OPT_CSV), &th, res,
                                       n)) != 0)
    goto done;
  if (o.plot
      && (status = collide_write_plot(o.plot, opt_name(OPT_PLOT),
                                        gnuplot, &o, &th, res, n, &lp)) != 0)
    goto done;
  if (report) {
    if (o.csv)
      printf("# wrote %lu row%s to '%s' (CSV)\n", (unsigned long)n,
             n == 1 ? "" : "s", o.csv);
    if (o.history)
      printf("# wrote the step-by-step history to '%s' (CSV)\n", o.history);
    if (o.plot)
      printf("# drew '%s' (PNG, gnuplot)\n", o.plot);
  }
  if (fflush(stdout) != 0 || ferror(stdout)) {
    cli_error("cannot write to standard output");
    status = CLI_EXIT_FAILURE;
  }

done:
  free(lp.delta);
  free(lp.F_n);
  free(res);
  free(plans);
  return status;
}
