/*
 * sweep.c -- reading, checking and expanding adem-sweep's sweep file
 * (the format: sweep.h).
 *
 * Everything that can be wrong with a sweep is found here, before any
 * directory is made or any run started: the syntax of each line, each
 * value (config_set(), the same check adem-deposit makes, so the messages
 * are the same), and -- in sweep_case_config(), which adem-sweep calls for
 * every case before it writes anything -- each expanded case as a whole
 * (config_resolve()).  A value is kept as the text the file gave (or, for
 * a range, the shortest text that reads back as the computed number), so
 * that what a case directory's run.cfg says and what the summary's columns
 * say are the values the run used, digit for digit.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "config.h"
#include "sweep.h"

/* A sweep file is a page of text; anything this large is not one. */
#define SWEEP_FILE_MAX (1024 * 1024)

/* A group name is used in directory listings, CSV cells and messages:
   letters, digits and these [decided here]. */
#define GROUP_NAME_CHARS "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ" \
                         "0123456789_.+-"
#define GROUP_NAME_MAX 64

/* Keys adem-sweep sets itself, for every case. */
static const char *const reserved_keys[] = { "output", "checkpoint", "threads" };

/* ---------------------------------------------------------------- */
/* Small helpers                                                    */
/* ---------------------------------------------------------------- */

/* Strips blanks (and a CR of a CRLF line) at both ends in place. */
static char *trim(char *s)
{
  char *end;
  while (*s == ' ' || *s == '\t' || *s == '\r')
    s++;
  end = s + strlen(s);
  while (end > s && (end[-1] == ' ' || end[-1] == '\t' || end[-1] == '\r'))
    *--end = '\0';
  return s;
}

void sweep_shortest_double(double v, char *text, size_t size)
{
  int digits;
  for (digits = 1; digits <= 17; digits++) {
    snprintf(text, size, "%.*g", digits, v);
    if (strtod(text, NULL) == v)
      return;
  }
}

/* Grows *array (of *count items of item_size) by one zeroed item. */
static void *push(void *array_ptr, size_t *count, size_t item_size)
{
  void **array = array_ptr;
  char *bigger = realloc(*array, (*count + 1) * item_size);
  if (bigger == NULL)
    return NULL;
  memset(bigger + *count * item_size, 0, item_size);
  *array = bigger;
  return bigger + (*count)++ * item_size;
}

static void setting_free(sweep_setting *set)
{
  size_t k;
  for (k = 0; k < set->n_values; k++)
    free(set->values[k]);
  free(set->values);
  free(set->key);
}

void sweep_free(sweep *s)
{
  size_t k, g;
  if (s == NULL)
    return;
  for (k = 0; k < s->n_common; k++)
    setting_free(&s->common[k]);
  free(s->common);
  free(s->common_seeds);
  for (g = 0; g < s->n_groups; g++) {
    for (k = 0; k < s->groups[g].n_own; k++)
      setting_free(&s->groups[g].own[k]);
    free(s->groups[g].own);
    free(s->groups[g].settings);
    free(s->groups[g].seeds);
    free(s->groups[g].name);
  }
  free(s->groups);
  free(s->cases);
  free(s->choices);
  free(s->name);
  free(s->text);
  memset(s, 0, sizeof *s);
}

static int out_of_memory(const char *where)
{
  cli_error("%s: out of memory reading the sweep", where);
  return CLI_EXIT_FAILURE;
}

/* ---------------------------------------------------------------- */
/* Values: one, a list, or a range                                  */
/* ---------------------------------------------------------------- */

/* Appends a copy of text to set's values. */
static int add_value(sweep_setting *set, const char *text, const char *where)
{
  char **slot = push(&set->values, &set->n_values, sizeof *set->values);
  if (slot == NULL || (*slot = strdup(text)) == NULL) {
    if (slot != NULL)
      set->n_values--;
    return out_of_memory(where);
  }
  return 0;
}

/*
 * linspace(a, b, n): a + (b - a) k/(n - 1), k = 0 ... n - 1, computed as
 * (a (n - 1 - k) + b k)/(n - 1), which gives linspace(0.5, 10, 6) as 0.5,
 * 2.4, 4.3, ... rather than 2.4000000000000004;
 * logspace(a, b, n): a (b/a)^(k/(n - 1)), a and b > 0 (the values
 * themselves, not their logarithms: logspace(1e7, 1e9, 3) is 1e7, 1e8,
 * 1e9).  Both end exactly at a and b, which the formulas give only up to
 * rounding.  `inner` is the text between the parentheses.
 */
static int expand_range(sweep_setting *set, const char *function, char *inner,
                        const char *where, const char *text)
{
  char opt[CONFIG_PATH_MAX + 64], *arg[3], *comma;
  double a, b;
  size_t n, k;
  int count, status, geometric = strcmp(function, "logspace") == 0;
  snprintf(opt, sizeof opt, "%s: %s: %s", where, set->key, function);
  /* three arguments, separated by commas */
  arg[0] = inner;
  for (count = 1; count < 3 && (comma = strchr(arg[count - 1], ',')) != NULL; count++) {
    *comma = '\0';
    arg[count] = comma + 1;
  }
  if (count != 3 || strchr(arg[2], ',') != NULL) {
    cli_error("%s: %s: '%s' is not a range: expected %s(a, b, n), three "
              "values separated by commas", where, set->key, text, function);
    return CLI_EXIT_USAGE;
  }
  for (k = 0; k < 3; k++)
    arg[k] = trim(arg[k]);
  if ((status = cli_parse_double(opt, arg[0], &a)) != 0 ||
      (status = cli_parse_double(opt, arg[1], &b)) != 0 ||
      (status = cli_parse_size(opt, arg[2], &n)) != 0)
    return status;
  if (n < 2) {
    cli_error("%s: %s: '%s': n = %lu, and a range needs n >= 2 values (for one "
              "value, give the value alone)", where, set->key, text, (unsigned long)n);
    return CLI_EXIT_USAGE;
  }
  if (n > SWEEP_MAX_CASES) {
    cli_error("%s: %s: '%s': n = %lu is more than a sweep can run (at most %d "
              "cases)", where, set->key, text, (unsigned long)n, SWEEP_MAX_CASES);
    return CLI_EXIT_USAGE;
  }
  if (geometric && !(a > 0 && b > 0)) {
    cli_error("%s: %s: '%s': logspace needs a > 0 and b > 0 (its values are "
              "spaced evenly in log a ... log b)", where, set->key, text);
    return CLI_EXIT_USAGE;
  }
  for (k = 0; k < n; k++) {
    double t = (double)k / (double)(n - 1), v;
    char value[40];
    if (k == n - 1)
      v = b;
    else if (geometric)
      v = a * pow(b / a, t);
    else   /* the weighted mean rounds better than a + (b - a) t */
      v = (a * (double)(n - 1 - k) + b * (double)k) / (double)(n - 1);
    if (!isfinite(v)) {
      cli_error("%s: %s: '%s': value %lu is not a finite number",
                where, set->key, text, (unsigned long)k + 1);
      return CLI_EXIT_USAGE;
    }
    /* A whole number as digits, so that linspace(20, 40, 3) also gives
       N (a whole-number key, which refuses "2e+01") its 20, 30, 40. */
    if (v == floor(v) && fabs(v) < 1e15)
      snprintf(value, sizeof value, "%.0f", v);
    else
      sweep_shortest_double(v, value, sizeof value);
    if ((status = add_value(set, value, where)) != 0)
      return status;
  }
  return 0;
}

/* Fills set->values from the text of a value: one value, a comma-
   separated list, or linspace(...) / logspace(...). */
static int split_values(sweep_setting *set, char *text, const char *where)
{
  static const char *const functions[] = { "linspace", "logspace" };
  char *copy, *item, *comma;
  size_t f;
  int status = 0, is_list = strchr(text, ',') != NULL;
  for (f = 0; f < 2; f++) {
    size_t len = strlen(functions[f]);
    if (strncmp(text, functions[f], len) == 0) {
      char *open = text + len;
      while (*open == ' ' || *open == '\t')
        open++;
      if (*open == '(' && text[strlen(text) - 1] == ')') {
        char *inner = strdup(open + 1);
        if (inner == NULL)
          return out_of_memory(where);
        inner[strlen(inner) - 1] = '\0';
        status = expand_range(set, functions[f], inner, where, text);
        free(inner);
        return status;
      }
    }
  }
  if (strpbrk(text, "()[]") != NULL) {
    cli_error("%s: %s: '%s' is not a value, a list or a range: a range is "
              "linspace(a, b, n) or logspace(a, b, n)", where, set->key, text);
    return CLI_EXIT_USAGE;
  }
  if ((copy = strdup(text)) == NULL)
    return out_of_memory(where);
  for (item = copy; status == 0 && item != NULL; item = comma ? comma + 1 : NULL) {
    comma = strchr(item, ',');
    if (comma != NULL)
      *comma = '\0';
    item = trim(item);
    if (*item == '\0' && is_list) {
      cli_error("%s: %s: '%s' has an empty item in its list (values are "
                "separated by single commas)", where, set->key, text);
      status = CLI_EXIT_USAGE;
    } else {
      status = add_value(set, item, where);
    }
  }
  free(copy);
  return status;
}

/* Each value must be one config_set() accepts, and given once. */
static int check_values(const sweep_setting *set, const char *where,
                        const char *text)
{
  run_config scratch = config_default();
  size_t k, j;
  int status;
  for (k = 0; k < set->n_values; k++) {
    if ((status = config_set(&scratch, set->key, set->values[k], where)) != 0)
      return status;
    for (j = 0; j < k; j++)
      if (strcmp(set->values[j], set->values[k]) == 0) {
        cli_error("%s: %s: '%s' gives the value '%s' twice (each value is one "
                  "condition)", where, set->key, text, set->values[k]);
        return CLI_EXIT_USAGE;
      }
  }
  return 0;
}

/*
 * seeds = COUNT (seeds 1 ... COUNT) or seeds = S1, S2, ... (each a whole
 * number that fits adem-deposit's seed, each once).
 */
static int parse_seeds(char *text, const char *where, unsigned long **seeds,
                       size_t *n)
{
  char opt[CONFIG_PATH_MAX + 40];
  sweep_setting list;
  size_t k, v;
  int status;
  snprintf(opt, sizeof opt, "%s: seeds", where);
  memset(&list, 0, sizeof list);
  list.key = (char *)"seeds";   /* only named in messages */
  if (strchr(text, ',') == NULL) {
    if ((status = cli_parse_size(opt, text, &v)) != 0)
      return status;
    if (v < 1 || v > SWEEP_MAX_CASES) {
      char allowed[120];
      snprintf(allowed, sizeof allowed, "a count of seeds must be in [1, %d] "
               "(or give a list: seeds = 1, 5, 9)", SWEEP_MAX_CASES);
      return cli_range_error(opt, text, allowed);
    }
    if ((*seeds = malloc(v * sizeof **seeds)) == NULL)
      return out_of_memory(where);
    for (k = 0; k < v; k++)
      (*seeds)[k] = (unsigned long)k + 1;
    *n = v;
    return 0;
  }
  if (strpbrk(text, "()") != NULL) {
    cli_error("%s: seeds: '%s' is not a count or a list of seeds (ranges are "
              "not for seeds)", where, text);
    return CLI_EXIT_USAGE;
  }
  status = split_values(&list, text, where);
  if (status == 0 && (*seeds = malloc(list.n_values * sizeof **seeds)) == NULL)
    status = out_of_memory(where);
  for (k = 0; status == 0 && k < list.n_values; k++) {
    size_t j;
    status = cli_parse_size(opt, list.values[k], &v);
    if (status == 0 && v > (size_t)(unsigned long)-1)
      status = cli_range_error(opt, list.values[k], "a seed must fit an unsigned long");
    for (j = 0; status == 0 && j < k; j++)
      if ((*seeds)[j] == v) {
        cli_error("%s: seeds: '%s' gives the seed %lu twice", where, text,
                  (unsigned long)v);
        status = CLI_EXIT_USAGE;
      }
    if (status == 0)
      (*seeds)[k] = (unsigned long)v;
  }
  *n = list.n_values;
  for (k = 0; k < list.n_values; k++)
    free(list.values[k]);
  free(list.values);
  if (status != 0) {
    free(*seeds);
    *seeds = NULL;
    *n = 0;
  }
  return status;
}

/* ---------------------------------------------------------------- */
/* Lines                                                            */
/* ---------------------------------------------------------------- */

/* "[group NAME]": starts a new group. */
static int group_line(sweep *s, char *text, unsigned long number, const char *where)
{
  size_t len = strlen(text), k;
  char shown[80], *inner, *name;
  sweep_group *g;
  snprintf(shown, sizeof shown, "%s", text);
  inner = NULL;
  if (len >= 2 && text[len - 1] == ']') {
    text[len - 1] = '\0';
    inner = trim(text + 1);
  }
  if (inner == NULL || strncmp(inner, "group", 5) != 0 ||
      (inner[5] != ' ' && inner[5] != '\t')) {
    cli_error("%s: '%s' is not a group line: expected '[group NAME]'", where, shown);
    return CLI_EXIT_USAGE;
  }
  name = trim(inner + 5);
  if (*name == '\0' || strlen(name) > GROUP_NAME_MAX ||
      strspn(name, GROUP_NAME_CHARS) != strlen(name)) {
    cli_error("%s: group name '%.80s' is not allowed: a name is 1 to %d letters, "
              "digits or '_', '.', '+', '-'", where, name, GROUP_NAME_MAX);
    return CLI_EXIT_USAGE;
  }
  for (k = 0; k < s->n_groups; k++)
    if (strcmp(s->groups[k].name, name) == 0) {
      cli_error("%s: group '%s' already began on line %lu (a group is given "
                "once)", where, name, s->groups[k].line);
      return CLI_EXIT_USAGE;
    }
  if ((g = push(&s->groups, &s->n_groups, sizeof *s->groups)) == NULL ||
      (g->name = strdup(name)) == NULL)
    return out_of_memory(where);
  g->line = number;
  return 0;
}

/* "key = value" in the common part (group == NULL) or in a group. */
static int key_line(sweep *s, sweep_group *group, char *text, unsigned long number,
                    const char *where)
{
  sweep_setting **list_ptr, *set;
  size_t *count, k;
  char *eq = strchr(text, '='), *key, *value;
  const char *part = group ? "this group" : "this file";
  int status;
  if (eq == NULL) {
    cli_error("%s: '%.60s' is not 'key = value' (or '[group NAME]')", where, text);
    return CLI_EXIT_USAGE;
  }
  *eq = '\0';
  key = trim(text);
  value = trim(eq + 1);
  if (*key == '\0') {
    cli_error("%s: '= %.60s' has no key before '='", where, value);
    return CLI_EXIT_USAGE;
  }
  if (strcmp(key, "seed") == 0) {
    cli_error("%s: key 'seed' is not for a sweep file: use seeds (a count, "
              "seeds = 3 for seeds 1, 2, 3, or a list, seeds = 1, 5, 9)", where);
    return CLI_EXIT_USAGE;
  }
  for (k = 0; k < sizeof reserved_keys / sizeof reserved_keys[0]; k++)
    if (strcmp(key, reserved_keys[k]) == 0) {
      cli_error("%s: key '%s' is not for a sweep file: adem-sweep sets it for "
                "every case (each case runs alone on one thread, its files in "
                "OUT/cases/ID/)", where, key);
      return CLI_EXIT_USAGE;
    }
  if (strcmp(key, "seeds") == 0) {
    unsigned long *line = group ? &group->seeds_line : &s->common_seeds_line;
    if (*line != 0) {
      cli_error("%s: key 'seeds' given twice in %s (first on line %lu)", where,
                part, *line);
      return CLI_EXIT_USAGE;
    }
    *line = number;
    return group ? parse_seeds(value, where, &group->seeds, &group->n_seeds)
                 : parse_seeds(value, where, &s->common_seeds, &s->n_common_seeds);
  }
  list_ptr = group ? &group->own : &s->common;
  count = group ? &group->n_own : &s->n_common;
  for (k = 0; k < *count; k++)
    if (strcmp((*list_ptr)[k].key, key) == 0) {
      cli_error("%s: key '%s' given twice in %s (first on line %lu)", where, key,
                part, (*list_ptr)[k].line);
      return CLI_EXIT_USAGE;
    }
  if ((set = push(list_ptr, count, sizeof **list_ptr)) == NULL ||
      (set->key = strdup(key)) == NULL)
    return out_of_memory(where);
  set->line = number;
  if ((status = split_values(set, value, where)) != 0 ||
      (status = check_values(set, where, value)) != 0)
    return status;
  return 0;
}

/* ---------------------------------------------------------------- */
/* Expansion                                                        */
/* ---------------------------------------------------------------- */

/* What applies in group g: the common settings (its own in their place),
   then its own new keys; and its seeds. */
static int merge_group(sweep *s, sweep_group *g)
{
  size_t k, j, n = 0;
  g->settings = malloc((s->n_common + g->n_own + 1) * sizeof *g->settings);
  if (g->settings == NULL)
    return out_of_memory(s->name);
  for (k = 0; k < s->n_common; k++) {
    g->settings[n] = &s->common[k];
    for (j = 0; j < g->n_own; j++)
      if (strcmp(g->own[j].key, s->common[k].key) == 0)
        g->settings[n] = &g->own[j];
    n++;
  }
  for (j = 0; j < g->n_own; j++) {
    int overrides = 0;
    for (k = 0; k < s->n_common; k++)
      overrides |= strcmp(g->own[j].key, s->common[k].key) == 0;
    if (!overrides)
      g->settings[n++] = &g->own[j];
  }
  g->n_settings = n;
  if (g->seeds_line == 0) {
    static const unsigned long one = 1;
    const unsigned long *from = s->n_common_seeds ? s->common_seeds : &one;
    g->n_seeds = s->n_common_seeds ? s->n_common_seeds : 1;
    if ((g->seeds = malloc(g->n_seeds * sizeof *g->seeds)) == NULL)
      return out_of_memory(s->name);
    memcpy(g->seeds, from, g->n_seeds * sizeof *g->seeds);
  }
  g->n_conditions = 1;
  for (k = 0; k < g->n_settings; k++) {
    if (g->settings[k]->n_values > SWEEP_MAX_CASES / g->n_conditions) {
      g->n_conditions = SWEEP_MAX_CASES + 1;   /* refused by the caller */
      break;
    }
    g->n_conditions *= g->settings[k]->n_values;
  }
  return 0;
}

/* The cartesian product, group by group: the last setting varies fastest,
   then the seed. */
static int expand(sweep *s)
{
  size_t g, total = 0, n_choices = 0, c = 0, cond = 0, at = 0, k;
  for (g = 0; g < s->n_groups; g++) {
    sweep_group *gr = &s->groups[g];
    if (gr->n_conditions > SWEEP_MAX_CASES / gr->n_seeds ||
        gr->n_conditions * gr->n_seeds > SWEEP_MAX_CASES - total) {
      char at_line[32] = "";
      if (gr->line > 0)
        snprintf(at_line, sizeof at_line, ", line %lu", gr->line);
      cli_error("%s: the sweep expands to more than %d cases (at group '%s'%s): "
                "that is not a sweep one would run", s->name, SWEEP_MAX_CASES,
                gr->name, at_line);
      return CLI_EXIT_USAGE;
    }
    total += gr->n_conditions * gr->n_seeds;
    n_choices += gr->n_conditions * gr->n_seeds * gr->n_settings;
  }
  s->cases = malloc((total + 1) * sizeof *s->cases);
  s->choices = malloc((n_choices + 1) * sizeof *s->choices);
  if (s->cases == NULL || s->choices == NULL)
    return out_of_memory(s->name);
  for (g = 0; g < s->n_groups; g++) {
    const sweep_group *gr = &s->groups[g];
    size_t combo, seed;
    for (combo = 0; combo < gr->n_conditions; combo++, cond++) {
      /* combo in mixed radix, the last setting the lowest digit */
      size_t *digits = s->choices + at, rest = combo;
      for (k = gr->n_settings; k-- > 0;) {
        digits[k] = rest % gr->settings[k]->n_values;
        rest /= gr->settings[k]->n_values;
      }
      for (seed = 0; seed < gr->n_seeds; seed++, c++) {
        size_t *mine = s->choices + at;
        if (seed > 0)
          memcpy(mine, digits, gr->n_settings * sizeof *mine);
        s->cases[c].group = g;
        s->cases[c].condition = cond;
        s->cases[c].seed = gr->seeds[seed];
        s->cases[c].choice = mine;
        at += gr->n_settings;
      }
    }
  }
  s->n_cases = total;
  s->n_conditions = cond;
  return 0;
}

/* ---------------------------------------------------------------- */
/* Reading                                                          */
/* ---------------------------------------------------------------- */

int sweep_read_buffer(sweep *s, const char *name, const char *data, size_t size)
{
  char *line = NULL, where[CONFIG_PATH_MAX + 32];
  size_t cap = 0, start = 0, g;
  unsigned long number = 0;
  int status = 0;
  memset(s, 0, sizeof *s);
  s->name = strdup(name);
  s->text = malloc(size + 1);
  if (s->name == NULL || s->text == NULL) {
    sweep_free(s);
    return out_of_memory(name);
  }
  memcpy(s->text, data, size);
  s->text[size] = '\0';
  s->text_size = size;
  while (status == 0 && start < size) {
    const char *nl = memchr(data + start, '\n', size - start);
    size_t len = nl ? (size_t)(nl - (data + start)) : size - start;
    char *text, *hash;
    number++;
    snprintf(where, sizeof where, "%s:%lu", name, number);
    if (len + 1 > cap) {
      char *bigger = realloc(line, len + 1);
      if (bigger == NULL) {
        status = out_of_memory(where);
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
    if ((hash = strchr(line, '#')) != NULL)
      *hash = '\0';
    text = trim(line);
    if (*text == '\0')
      continue;
    if (*text == '[') {
      status = group_line(s, text, number, where);
    } else {
      status = key_line(s, s->n_groups ? &s->groups[s->n_groups - 1] : NULL,
                        text, number, where);
    }
  }
  free(line);
  if (status == 0 && s->n_groups == 0) {
    sweep_group *all = push(&s->groups, &s->n_groups, sizeof *s->groups);
    if (all == NULL || (all->name = strdup("all")) == NULL)
      status = out_of_memory(name);
  }
  for (g = 0; status == 0 && g < s->n_groups; g++)
    status = merge_group(s, &s->groups[g]);
  if (status == 0)
    status = expand(s);
  if (status != 0)
    sweep_free(s);
  return status;
}

int sweep_read_file(sweep *s, const char *path)
{
  char *data;
  size_t size;
  int status;
  memset(s, 0, sizeof *s);
  status = cli_read_file("the sweep file", "sweep file", path, SWEEP_FILE_MAX,
                         &data, &size);
  if (status != 0)
    return status;
  status = sweep_read_buffer(s, path, data, size);
  free(data);
  return status;
}

/* ---------------------------------------------------------------- */
/* Cases                                                            */
/* ---------------------------------------------------------------- */

void sweep_case_id(const sweep *s, size_t c, char *buf, size_t size)
{
  int width = 4;
  size_t largest = s->n_cases ? s->n_cases - 1 : 0;
  while (largest >= 10000 && width < 12) {
    largest /= 10;
    width++;
  }
  snprintf(buf, size, "%0*lu", width, (unsigned long)c);
}

const char *sweep_case_value(const sweep *s, size_t c, const char *key)
{
  const sweep_case *sc = &s->cases[c];
  const sweep_group *g = &s->groups[sc->group];
  size_t k;
  for (k = 0; k < g->n_settings; k++)
    if (strcmp(g->settings[k]->key, key) == 0)
      return g->settings[k]->values[sc->choice[k]];
  return NULL;
}

int sweep_has_key(const sweep *s, const char *key)
{
  size_t g, k;
  for (k = 0; k < s->n_common; k++)
    if (strcmp(s->common[k].key, key) == 0)
      return 1;
  for (g = 0; g < s->n_groups; g++)
    for (k = 0; k < s->groups[g].n_own; k++)
      if (strcmp(s->groups[g].own[k].key, key) == 0)
        return 1;
  return 0;
}

/* The configuration of case c without setting `skip` (none if skip is
   n_settings or more), not yet resolved. */
static int case_build(const sweep *s, size_t c, size_t skip, const char *output,
                      const char *checkpoint, run_config *cfg)
{
  const sweep_case *sc = &s->cases[c];
  const sweep_group *g = &s->groups[sc->group];
  char where[CONFIG_PATH_MAX + 32], number[40];
  size_t k;
  int status;
  *cfg = config_default();
  snprintf(number, sizeof number, "%.17g", SWEEP_CHECKPOINT_SECONDS);
  if ((status = config_set(cfg, "threads", "1", "adem-sweep")) != 0 ||
      (status = config_set(cfg, "checkpoint_seconds", number, "adem-sweep")) != 0)
    return status;
  for (k = 0; k < g->n_settings; k++) {
    if (k == skip)
      continue;
    snprintf(where, sizeof where, "%s:%lu", s->name, g->settings[k]->line);
    if ((status = config_set(cfg, g->settings[k]->key,
                             g->settings[k]->values[sc->choice[k]], where)) != 0)
      return status;
  }
  snprintf(number, sizeof number, "%lu", sc->seed);
  if ((status = config_set(cfg, "seed", number, "adem-sweep")) != 0 ||
      (status = config_set(cfg, "output", output, "adem-sweep")) != 0 ||
      (status = config_set(cfg, "checkpoint", checkpoint, "adem-sweep")) != 0)
    return status;
  return 0;
}

/*
 * config_resolve() with its message suppressed: used to find which
 * settings make a refused case fail, by trying it without each in turn.
 * If stderr cannot be redirected (no descriptor left), the trials print
 * their messages: more text, the same answer.
 */
static int resolve_quietly(run_config *cfg)
{
  int saved, null, status;
  fflush(stderr);
  saved = dup(STDERR_FILENO);
  null = open("/dev/null", O_WRONLY);
  if (saved < 0 || null < 0 || dup2(null, STDERR_FILENO) < 0) {
    if (saved >= 0)
      close(saved);
    if (null >= 0)
      close(null);
    return config_resolve(cfg);
  }
  status = config_resolve(cfg);
  fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  close(null);
  return status;
}

int sweep_case_config(const sweep *s, size_t c, const char *output,
                      const char *checkpoint, run_config *cfg)
{
  const sweep_case *sc = &s->cases[c];
  const sweep_group *g = &s->groups[sc->group];
  run_config trial;
  char id[SWEEP_ID_SIZE], *blame = NULL;
  size_t k, size = 0, n_blamed = 0;
  FILE *text;
  int status;
  if ((status = case_build(s, c, (size_t)-1, output, checkpoint, cfg)) != 0)
    return status;
  if (resolve_quietly(cfg) == 0)
    return 0;
  /* The settings to blame: those without which the case resolves.  For
     one value out of range that is its line; for a combination (alpha_n
     and e_n) each of its lines. */
  text = open_memstream(&blame, &size);
  for (k = 0; text != NULL && k < g->n_settings; k++) {
    if (case_build(s, c, k, output, checkpoint, &trial) != 0 ||
        resolve_quietly(&trial) != 0)
      continue;
    fprintf(text, "%s%s:%lu: %s = %s", n_blamed ? " and " : "", s->name,
            g->settings[k]->line, g->settings[k]->key,
            g->settings[k]->values[sc->choice[k]]);
    n_blamed++;
  }
  if (n_blamed == 0 && text != NULL) {
    /* Nothing alone: name every line of the case. */
    fprintf(text, "%s: the settings", s->name);
    for (k = 0; k < g->n_settings; k++)
      fprintf(text, "%s %s = %s (line %lu)", k ? "," : "", g->settings[k]->key,
              g->settings[k]->values[sc->choice[k]], g->settings[k]->line);
    if (g->n_settings == 0)
      fprintf(text, " (none: the defaults)");
  }
  if (text != NULL)
    fclose(text);
  sweep_case_id(s, c, id, sizeof id);
  cli_error("%s %s refused in case %s (group '%s', seed %lu):",
            blame ? blame : s->name, n_blamed > 1 ? "are together" : "is", id,
            g->name, sc->seed);
  free(blame);
  /* config_resolve()'s own message says why. */
  case_build(s, c, (size_t)-1, output, checkpoint, cfg);
  config_resolve(cfg);
  return CLI_EXIT_USAGE;
}
