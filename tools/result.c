/*
 * result.c -- adem-deposit's result file (result.h): writing it, and
 * reading it back with every check.
 *
 * Both halves use the names of result.h and nothing else, so that a
 * dataset the writer puts in one place is the one the reader looks for.
 * The writer goes through h5out.h (a file built in memory, written
 * atomically), the reader through h5in.h (nothing read before it is
 * checked).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <adem/adem.h>

#include "cli.h"
#include "h5in.h"
#include "h5out.h"
#include "result.h"

/* ------------------------------------------------------------------ */
/* Writing                                                             */
/* ------------------------------------------------------------------ */

/* Interleaves three SoA arrays into n x 3 rows (malloc'ed; NULL if out
   of memory). */
static double *rows3(const double *const a[3], size_t n)
{
  double *out = malloc((3 * n + 1) * sizeof *out);
  size_t i;
  if (out == NULL)
    return NULL;
  for (i = 0; i < n; i++) {
    out[3 * i] = a[0][i];
    out[3 * i + 1] = a[1][i];
    out[3 * i + 2] = a[2][i];
  }
  return out;
}

/* Indices as the file's unsigned 64-bit integers, ADEM_PACKING_WALL as
   RESULT_WALL (malloc'ed; NULL if out of memory). */
static unsigned long long *to_u64(const size_t *a, size_t n)
{
  unsigned long long *out = malloc((n + 1) * sizeof *out);
  size_t i;
  if (out == NULL)
    return NULL;
  for (i = 0; i < n; i++)
    out[i] = a[i] == ADEM_PACKING_WALL ? RESULT_WALL : (unsigned long long)a[i];
  return out;
}

/* The root attributes: who wrote the file, the configuration, and the
   run's summary. */
static int write_root(hid_t file, const result_contents *c)
{
  const adem_world *w = adem_deposit_world_const(c->dep);
  adem_deposit_progress p = adem_deposit_get_progress(c->dep);
  return h5out_attr_text(file, RESULT_ATTR_CREATOR, RESULT_CREATOR) ||
         h5out_attr_text(file, RESULT_ATTR_VERSION, adem_version()) ||
         h5out_attr_text(file, RESULT_ATTR_COMMIT, adem_version_commit()) ||
         h5out_attr_text(file, RESULT_ATTR_CONFIGURATION, c->configuration) ||
         h5out_attr_text(file, "end", adem_deposit_end_name(p.end)) ||
         h5out_attr_u64(file, "packing", (unsigned long long)
                        adem_deposit_end_is_packing(p.end)) ||
         h5out_attr_text(file, "rebound", adem_rebound_name(c->deposit->rebound)) ||
         h5out_attr_text(file, "restructure",
                         adem_restructure_name(c->deposit->restructure)) ||
         h5out_attr_double(file, "phi_bed", c->phi_bed) ||
         h5out_attr_double(file, "Z_bed", c->Z_bed) ||
         h5out_attr_u64(file, "released", p.released) ||
         h5out_attr_u64(file, "left", p.left) ||
         h5out_attr_u64(file, "reflected", p.reflected) ||
         h5out_attr_u64(file, "held", adem_world_get_view(w).n) ||
         h5out_attr_u64(file, "in_flight", p.in_flight) ||
         h5out_attr_double(file, "time", p.time) ||
         h5out_attr_u64(file, "steps", adem_world_steps(w)) ||
         h5out_attr_double(file, "dt", adem_world_dt(w)) ||
         h5out_attr_u64(file, "seed", c->deposit->seed) ||
         h5out_attr_u64(file, "threads", (unsigned long long)adem_world_get_threads(w)) ||
         h5out_attr_u64(file, "rereleased", p.rereleased) ||
         h5out_attr_double(file, "wall_time", c->wall_time) ||
         h5out_attr_double(file, "steps_flight", p.steps_flight) ||
         h5out_attr_double(file, "steps_bed_stepped", p.steps_bed_stepped) ||
         h5out_attr_double(file, "steps_bed_asleep", p.steps_bed_asleep) ||
         h5out_attr_double(file, "Ad", adem_deposit_adhesion_number(c->world,
                                                                     c->deposit));
}

/* /particles: the state of every particle held at the end. */
static int write_particles(hid_t file, const result_contents *c)
{
  adem_world_view view = adem_world_get_view(adem_deposit_world_const(c->dep));
  double *x = rows3(view.x, view.n), *v = rows3(view.v, view.n),
         *om = rows3(view.omega, view.n);
  unsigned long long *Z = to_u64(c->Z_each, view.n);
  hid_t g = -1;
  int failed = !x || !v || !om || !Z || (g = h5out_group(file, RESULT_PARTICLES)) < 0;
  if (!failed)
    failed = h5out_doubles(g, RESULT_POSITION, x, view.n, 3, "m", "centres; x, y "
                           "wrapped into [0, L)") ||
             h5out_doubles(g, RESULT_VELOCITY, v, view.n, 3, "m/s", NULL) ||
             h5out_doubles(g, RESULT_ANGULAR_VELOCITY, om, view.n, 3, "rad/s", NULL) ||
             h5out_doubles(g, RESULT_RADIUS, view.r, view.n, 1, "m", NULL) ||
             h5out_u64s(g, RESULT_COORDINATION, Z, view.n, 1, "particle-particle "
                        "contacts in contact (tensile necks included)");
  if (g >= 0)
    H5Gclose(g);
  free(x);
  free(v);
  free(om);
  free(Z);
  return failed ? -1 : 0;
}

/* /contacts: every pair held in contact, in the order given. */
static int write_contacts(hid_t file, const result_contents *c)
{
  unsigned long long *ci = to_u64(c->ci, c->n_contacts),
                     *cj = to_u64(c->cj, c->n_contacts);
  double *in_contact = malloc((c->n_contacts + 1) * sizeof *in_contact);
  hid_t g = -1;
  size_t k;
  int failed = !ci || !cj || !in_contact ||
               (g = h5out_group(file, RESULT_CONTACTS)) < 0;
  for (k = 0; !failed && k < c->n_contacts; k++)
    in_contact[k] = 1;
  if (!failed)
    failed = h5out_u64s(g, RESULT_CONTACT_I, ci, c->n_contacts, 1, "first particle") ||
             h5out_u64s(g, RESULT_CONTACT_J, cj, c->n_contacts, 1, "second particle; "
                        "18446744073709551615 (2^64 - 1) for the substrate wall") ||
             h5out_doubles(g, RESULT_OVERLAP, c->delta, c->n_contacts, 1, "m",
                           "delta = r_i + r_j - distance (< 0: a neck in tension)") ||
             h5out_doubles(g, RESULT_NORMAL_FORCE, c->F_n, c->n_contacts, 1, "N",
                           "> 0 repulsive, elastic + damping") ||
             h5out_doubles(g, RESULT_IN_CONTACT, in_contact, c->n_contacts, 1, NULL,
                           "1: the model holds the pair in contact (the list "
                           "holds only such pairs)");
  if (g >= 0)
    H5Gclose(g);
  free(ci);
  free(cj);
  free(in_contact);
  return failed ? -1 : 0;
}

/* /analysis: the slab, phi and Z in it, and P(Z) as counts. */
static int write_analysis(hid_t file, const result_contents *c)
{
  unsigned long long hist[RESULT_Z_BINS];
  char description[128];
  hid_t g = h5out_group(file, RESULT_ANALYSIS);
  size_t k;
  int failed;
  if (g < 0)
    return -1;
  for (k = 0; k < RESULT_Z_BINS; k++)
    hist[k] = c->Z_hist[k];
  snprintf(description, sizeof description, "particles in the slab with Z = 0, "
           "1, ...; the last entry counts Z >= %d", RESULT_Z_BINS - 1);
  failed = h5out_attr_double(g, RESULT_ATTR_SLAB_Z_LO, c->slab.z_lo) ||
           h5out_attr_double(g, RESULT_ATTR_SLAB_Z_HI, c->slab.z_hi) ||
           h5out_attr_double(g, RESULT_ATTR_PHI, c->slab_ok ? c->phi : NAN) ||
           h5out_attr_double(g, RESULT_ATTR_Z, c->slab_ok ? c->Z : NAN) ||
           h5out_u64s(g, RESULT_P_Z_COUNTS, hist, RESULT_Z_BINS, 1, description);
  H5Gclose(g);
  return failed ? -1 : 0;
}

/* /snapshots/000000, 000001, ...: the positions kept during the run; the
   group only if there is one. */
static int write_snapshots(hid_t file, const result_contents *c)
{
  hid_t g;
  size_t k;
  int failed = 0;
  for (k = 0; !failed && k < c->snaps->count; k++) {
    const snapshot *sn = &c->snaps->items[k];
    char name[64];
    if (k == 0 && (g = h5out_group(file, RESULT_SNAPSHOTS)) >= 0)
      H5Gclose(g);
    snprintf(name, sizeof name, RESULT_SNAPSHOTS "/%06lu", (unsigned long)k);
    failed = (g = h5out_group(file, name)) < 0;
    if (!failed) {
      failed = h5out_attr_u64(g, "step", sn->steps) ||
               h5out_attr_double(g, "time", sn->time) ||
               h5out_doubles(g, RESULT_POSITION, sn->x, sn->n, 3, "m", NULL);
      H5Gclose(g);
    }
  }
  return failed ? -1 : 0;
}

void result_sidecar_path(const char *h5, char *xdmf, size_t size)
{
  const char *dot = strrchr(h5, '.'), *slash = strrchr(h5, '/');
  size_t stem = (dot && (!slash || dot > slash)) ? (size_t)(dot - h5) : strlen(h5);
  snprintf(xdmf, size, "%.*s.xdmf", (int)stem, h5);
}

/* The XDMF sidecar of the result h5 with n particles: /particles as
   points, their radius, coordination and velocity as node values. */
static int write_xdmf(const char *h5, size_t n)
{
  size_t size = strlen(h5) + sizeof ".xdmf";
  char *path = malloc(size);
  const char *slash = strrchr(h5, '/'), *base = slash ? slash + 1 : h5;
  cli_atomic out;
  int status;
  if (path == NULL) {
    cli_error("output: cannot write the XDMF sidecar of '%s': out of memory", h5);
    return CLI_EXIT_FAILURE;
  }
  result_sidecar_path(h5, path, size);
  status = cli_atomic_open(&out, "output", path);
  free(path);
  if (status != 0)
    return status;
  fprintf(out.fp,
    "<?xml version=\"1.0\" ?>\n"
    "<!-- written by adem-deposit: the particles of %s as points -->\n"
    "<Xdmf Version=\"3.0\">\n"
    "  <Domain>\n"
    "    <Grid Name=\"particles\" GridType=\"Uniform\">\n"
    "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%lu\"/>\n"
    "      <Geometry GeometryType=\"XYZ\">\n"
    "        <DataItem Dimensions=\"%lu 3\" NumberType=\"Float\" Precision=\"8\" "
    "Format=\"HDF\">%s:" RESULT_PATH(RESULT_PARTICLES, RESULT_POSITION) "</DataItem>\n"
    "      </Geometry>\n"
    "      <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
    "        <DataItem Dimensions=\"%lu\" NumberType=\"Float\" Precision=\"8\" "
    "Format=\"HDF\">%s:" RESULT_PATH(RESULT_PARTICLES, RESULT_RADIUS) "</DataItem>\n"
    "      </Attribute>\n"
    "      <Attribute Name=\"coordination\" AttributeType=\"Scalar\" Center=\"Node\">\n"
    "        <DataItem Dimensions=\"%lu\" NumberType=\"UInt\" Precision=\"8\" "
    "Format=\"HDF\">%s:" RESULT_PATH(RESULT_PARTICLES, RESULT_COORDINATION) "</DataItem>\n"
    "      </Attribute>\n"
    "      <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n"
    "        <DataItem Dimensions=\"%lu 3\" NumberType=\"Float\" Precision=\"8\" "
    "Format=\"HDF\">%s:" RESULT_PATH(RESULT_PARTICLES, RESULT_VELOCITY) "</DataItem>\n"
    "      </Attribute>\n"
    "    </Grid>\n"
    "  </Domain>\n"
    "</Xdmf>\n",
    base, (unsigned long)n, (unsigned long)n, base, (unsigned long)n, base,
    (unsigned long)n, base, (unsigned long)n, base);
  return cli_atomic_commit(&out);
}

int result_write(const char *path, const result_contents *c)
{
  hid_t file = h5out_create();
  int failed = file < 0 || write_root(file, c) || write_particles(file, c) ||
               write_contacts(file, c) || write_analysis(file, c) ||
               write_snapshots(file, c),
      status;
  if ((status = h5out_commit(file, failed, "output", path)) != 0)
    return status;
  status = write_xdmf(path,
                      adem_world_get_view(adem_deposit_world_const(c->dep)).n);
  if (status != 0)
    remove(path);   /* a result without its sidecar is not left either */
  return status;
}

/* ------------------------------------------------------------------ */
/* Reading                                                             */
/* ------------------------------------------------------------------ */

void result_free(result *res)
{
  free(res->creator);
  free(res->version);
  free(res->configuration);
  free(res->x);
  free(res->z);
  free(res->r);
  free(res->ci);
  free(res->cj);
  free(res->F_n);
}

/*
 * Finds the line "key = value" in the configuration text (blanks around
 * '=' free, '#' starts a comment) and points *value at the value, *len
 * its length.  Returns the number of such lines (0, 1, or more).
 */
static int config_find(const char *text, const char *key, const char **value,
                       size_t *len)
{
  const char *line = text;
  size_t key_len = strlen(key);
  int found = 0;
  while (*line) {
    const char *end = strchr(line, '\n'), *p = line, *v, *e;
    if (end == NULL)
      end = line + strlen(line);
    while (p < end && (*p == ' ' || *p == '\t'))
      p++;
    /* The key, then blanks or '=' at once: "L" must not match "L_x". */
    if ((size_t)(end - p) > key_len && strncmp(p, key, key_len) == 0 &&
        (p[key_len] == ' ' || p[key_len] == '\t' || p[key_len] == '=')) {
      const char *q = p + key_len;
      while (q < end && (*q == ' ' || *q == '\t'))
        q++;
      if (q < end && *q == '=') {
        v = q + 1;
        while (v < end && (*v == ' ' || *v == '\t'))
          v++;
        e = v;
        while (e < end && *e != '#')
          e++;
        while (e > v && (e[-1] == ' ' || e[-1] == '\t' || e[-1] == '\r'))
          e--;
        if (found++ == 0) {
          *value = v;
          *len = (size_t)(e - v);
        }
      }
    }
    line = *end ? end + 1 : end;
  }
  return found;
}

/*
 * The value of `key` in the configuration as a finite number; with
 * positive = 1 it must also be > 0.  `meaning` names it in
 * messages.  If the key is absent: with required = 0 *value is left as
 * it is and 0 returned; else a message and -1.
 */
static int config_number(const char *path, const char *configuration,
                         const char *key, const char *meaning, int required,
                         int positive, double *value)
{
  const char *v = NULL;
  size_t len = 0;
  char text[64], *end;
  double x;
  int count = config_find(configuration, key, &v, &len);
  if (count == 0) {
    if (!required)
      return 0;
    cli_file_error(path, "attribute '" RESULT_ATTR_CONFIGURATION "' of / has no '%s = ...' line "
               "(%s)", key, meaning);
    return -1;
  }
  if (count > 1) {
    cli_file_error(path, "attribute '" RESULT_ATTR_CONFIGURATION "' of / sets %s %d times",
               key, count);
    return -1;
  }
  if (len == 0 || len >= sizeof text) {
    cli_file_error(path, "attribute '" RESULT_ATTR_CONFIGURATION "' of /: '%s = %.*s' is not a "
               "number (%s)", key, (int)(len < 40 ? len : 40), v, meaning);
    return -1;
  }
  memcpy(text, v, len);
  text[len] = '\0';
  x = strtod(text, &end);
  if (*end != '\0' || !isfinite(x)) {
    cli_file_error(path, "attribute '" RESULT_ATTR_CONFIGURATION "' of /: '%s = %s' is not a "
               "number (%s)", key, text, meaning);
    return -1;
  }
  if (positive && !(x > 0)) {
    cli_file_error(path, "attribute '" RESULT_ATTR_CONFIGURATION "' of /: '%s = %s' is out of "
               "range: %s must be > 0", key, text, meaning);
    return -1;
  }
  *value = x;
  return 0;
}

/* After a failed read: says who wrote the file, which explains most
   failures of a file from another program. */
static void explain_origin(const result *res, const char *path)
{
  if (res->creator == NULL)
    cli_error("'%s' has no 'creator' attribute: it is probably not an "
              "adem-deposit result", path);
  else if (strcmp(res->creator, RESULT_CREATOR) != 0)
    cli_error("'%s' was written by '%s', not by adem-deposit", path,
              res->creator);
}

/* Checks positions and radii; a message and -1 on the first bad value. */
static int check_particles(const char *path, result *res)
{
  size_t k;
  for (k = 0; k < res->n; k++) {
    const double *p = &res->x[3 * k];
    if (!isfinite(p[0]) || !isfinite(p[1]) || !isfinite(p[2])) {
      cli_file_error(path, "dataset " RESULT_PATH(RESULT_PARTICLES, RESULT_POSITION) "[%lu] = (%g, %g, %g) is "
                 "not finite", (unsigned long)k, p[0], p[1], p[2]);
      return -1;
    }
    if (p[2] < res->z_wall) {
      cli_file_error(path, "dataset " RESULT_PATH(RESULT_PARTICLES, RESULT_POSITION) "[%lu] has z = %g m, below "
                 "the substrate at z_wall = %g m", (unsigned long)k, p[2],
                 res->z_wall);
      return -1;
    }
    if (!(res->r[k] > 0) || !isfinite(res->r[k])) {
      cli_file_error(path, "dataset " RESULT_PATH(RESULT_PARTICLES, RESULT_RADIUS) "[%lu] = %g is not a radius "
                 "(it must be > 0 and finite, m)", (unsigned long)k, res->r[k]);
      return -1;
    }
    res->z[k] = p[2];
  }
  return 0;
}

/*
 * Checks the contact list and keeps the pairs held in contact: i < n;
 * j < n, j != i, or the wall; in_contact 0 or 1; normal forces finite.
 */
static int check_contacts(const char *path, result *res, size_t m_all,
                          const unsigned long long *i,
                          const unsigned long long *j,
                          const double *in_contact, const double *F_n)
{
  size_t c, m = 0;
  for (c = 0; c < m_all; c++) {
    if (i[c] >= (unsigned long long)res->n) {
      cli_file_error(path, "dataset " RESULT_PATH(RESULT_CONTACTS, RESULT_CONTACT_I) "[%lu] = %llu is out of range: "
                 "there are %lu particles (indices 0 to n - 1)",
                 (unsigned long)c, i[c], (unsigned long)res->n);
      return -1;
    }
    if (j[c] != RESULT_WALL && j[c] >= (unsigned long long)res->n) {
      cli_file_error(path, "dataset " RESULT_PATH(RESULT_CONTACTS, RESULT_CONTACT_J) "[%lu] = %llu is out of range: "
                 "there are %lu particles (indices 0 to n - 1; %llu for the "
                 "wall)", (unsigned long)c, j[c], (unsigned long)res->n,
                 RESULT_WALL);
      return -1;
    }
    if (j[c] == i[c]) {
      cli_file_error(path, "contact %lu (datasets " RESULT_PATH(RESULT_CONTACTS, RESULT_CONTACT_I) ", " RESULT_CONTACT_J ") joins particle "
                 "%llu to itself", (unsigned long)c, i[c]);
      return -1;
    }
    if (!(in_contact[c] == 0 || in_contact[c] == 1)) {
      cli_file_error(path, "dataset " RESULT_PATH(RESULT_CONTACTS, RESULT_IN_CONTACT) "[%lu] = %g: expected 0 "
                 "or 1", (unsigned long)c, in_contact[c]);
      return -1;
    }
    if (F_n && !isfinite(F_n[c])) {
      cli_file_error(path, "dataset " RESULT_PATH(RESULT_CONTACTS, RESULT_NORMAL_FORCE) "[%lu] = %g is not "
                 "finite", (unsigned long)c, F_n[c]);
      return -1;
    }
    if (in_contact[c] == 1) {
      res->ci[m] = (size_t)i[c];
      res->cj[m] = j[c] == RESULT_WALL ? ADEM_PACKING_WALL : (size_t)j[c];
      if (F_n)
        res->F_n[m] = F_n[c];
      m++;
    }
  }
  res->m = m;
  return 0;
}

/* A contact as an unordered pair, for finding one listed twice. */
typedef struct pair_key {
  unsigned long long lo, hi;  /* the two ends, lo < hi (the wall is 2^64-1) */
  size_t c;                   /* its index in the file */
} pair_key;

static int pair_compare(const void *a, const void *b)
{
  const pair_key *p = a, *q = b;
  if (p->lo != q->lo)
    return p->lo < q->lo ? -1 : 1;
  if (p->hi != q->hi)
    return p->hi < q->hi ? -1 : 1;
  return p->c < q->c ? -1 : p->c > q->c;
}

/*
 * Each contact must be listed once (adem/packing.h): a pair listed twice
 * would count twice in Z.  Sorts the pairs, O(m log m), and compares
 * neighbours.  Call after check_contacts() (i != j).
 */
static int check_duplicates(const char *path, size_t m_all,
                            const unsigned long long *i,
                            const unsigned long long *j)
{
  pair_key *keys = malloc((m_all + 1) * sizeof *keys);
  size_t c;
  int failed = 0;
  if (keys == NULL) {
    cli_error("out of memory checking the contacts of '%s'", path);
    return -1;
  }
  for (c = 0; c < m_all; c++) {
    keys[c].lo = i[c] < j[c] ? i[c] : j[c];
    keys[c].hi = i[c] < j[c] ? j[c] : i[c];
    keys[c].c = c;
  }
  qsort(keys, m_all, sizeof *keys, pair_compare);
  for (c = 1; c < m_all && !failed; c++)
    if (keys[c].lo == keys[c - 1].lo && keys[c].hi == keys[c - 1].hi) {
      if (keys[c].hi == RESULT_WALL)
        cli_file_error(path, "contacts %lu and %lu (datasets " RESULT_PATH(RESULT_CONTACTS, RESULT_CONTACT_I) ", " RESULT_CONTACT_J ") both "
                   "join particle %llu to the wall", (unsigned long)keys[c - 1].c,
                   (unsigned long)keys[c].c, keys[c].lo);
      else
        cli_file_error(path, "contacts %lu and %lu (datasets " RESULT_PATH(RESULT_CONTACTS, RESULT_CONTACT_I) ", " RESULT_CONTACT_J ") both "
                   "join particles %llu and %llu", (unsigned long)keys[c - 1].c,
                   (unsigned long)keys[c].c, keys[c].lo, keys[c].hi);
      failed = 1;
    }
  free(keys);
  return failed ? -1 : 0;
}

/* Reads adem-deposit's own analysis, if the file has it; silent if not. */
static void read_stored_analysis(h5in_file *f, result *res)
{
  const char *g = "/" RESULT_ANALYSIS;
  res->stored = h5in_exists(f, g) == 1 &&
                h5in_attr_double(f, g, RESULT_ATTR_SLAB_Z_LO, &res->stored_z_lo) == 0 &&
                h5in_attr_double(f, g, RESULT_ATTR_SLAB_Z_HI, &res->stored_z_hi) == 0 &&
                h5in_attr_double(f, g, RESULT_ATTR_PHI, &res->stored_phi) == 0 &&
                h5in_attr_double(f, g, RESULT_ATTR_Z, &res->stored_Z) == 0;
}

int result_read(const char *path, int forces, result *res)
{
  h5in_file f;
  size_t rows, m_all = 0;
  unsigned long long *i = NULL, *j = NULL;
  double *in_contact = NULL, *F_n = NULL;
  int failed = 1;

  memset(res, 0, sizeof *res);
  if (h5in_open(&f, path) != 0) {
    cli_error("%s", f.error);
    return CLI_EXIT_FAILURE;
  }
  /* Optional: who wrote it, for messages and the report. */
  if (h5in_attr_text(&f, "/", RESULT_ATTR_CREATOR, &res->creator) != 0)
    res->creator = NULL;
  if (h5in_attr_text(&f, "/", RESULT_ATTR_VERSION, &res->version) != 0)
    res->version = NULL;

  if (h5in_attr_text(&f, "/", RESULT_ATTR_CONFIGURATION, &res->configuration) != 0 ||
      h5in_doubles(&f, RESULT_PATH(RESULT_PARTICLES, RESULT_POSITION), 3, NULL, &res->n, &res->x) != 0 ||
      h5in_doubles(&f, RESULT_PATH(RESULT_PARTICLES, RESULT_RADIUS), 1, &res->n, &rows, &res->r) != 0 ||
      h5in_u64s(&f, RESULT_PATH(RESULT_CONTACTS, RESULT_CONTACT_I), NULL, &m_all, &i) != 0 ||
      h5in_u64s(&f, RESULT_PATH(RESULT_CONTACTS, RESULT_CONTACT_J), &m_all, &rows, &j) != 0 ||
      h5in_doubles(&f, RESULT_PATH(RESULT_CONTACTS, RESULT_IN_CONTACT), 1, &m_all, &rows,
                   &in_contact) != 0 ||
      (forces &&
       h5in_doubles(&f, RESULT_PATH(RESULT_CONTACTS, RESULT_NORMAL_FORCE), 1, &m_all, &rows, &F_n) != 0)) {
    cli_error("%s", f.error);
    explain_origin(res, path);
    goto done;
  }
  read_stored_analysis(&f, res);

  res->z_wall = 0;
  if (config_number(path, res->configuration, "L", "the box side, m", 1, 1,
                    &res->L) ||
      config_number(path, res->configuration, "r_p", "the particle "
                    "radius, m", 1, 1, &res->r_p) ||
      config_number(path, res->configuration, "z_wall", "the height of "
                    "the substrate, m", 0, 0, &res->z_wall) ||
      (forces &&
       config_number(path, res->configuration, "w", "the work of "
                     "adhesion, J/m^2", 1, 1, &res->w))) {
    explain_origin(res, path);
    goto done;
  }
  res->z = malloc((res->n + 1) * sizeof *res->z);
  res->ci = malloc((m_all + 1) * sizeof *res->ci);
  res->cj = malloc((m_all + 1) * sizeof *res->cj);
  if (forces)
    res->F_n = malloc((m_all + 1) * sizeof *res->F_n);
  if (!res->z || !res->ci || !res->cj || (forces && !res->F_n)) {
    cli_error("out of memory reading '%s'", path);
    goto done;
  }
  if (check_particles(path, res) ||
      check_contacts(path, res, m_all, i, j, in_contact, F_n) ||
      check_duplicates(path, m_all, i, j))
    goto done;
  failed = 0;

done:
  h5in_close(&f);
  free(i);
  free(j);
  free(in_contact);
  free(F_n);
  return failed ? CLI_EXIT_FAILURE : 0;
}

int result_probe(void *request)
{
  const result_request *q = request;
  result res;
  int status = result_read(q->path, q->forces, &res);
  result_free(&res);
  return status;
}
