/*
 * bench_steps.c -- the cost of a time step against N, on a settled
 * adhesive packing.
 *
 * Reads the packing of an adem-deposit result (HDF5), tiles it k x k in the
 * periodic plane (the tiles fit together because the packing is periodic,
 * so a k x k tiling is a settled packing of the k L box with k^2 times the
 * spheres), lets it run SETTLE steps, then times STEPS steps and prints
 *
 *     N  threads  steps  wall_s  particle_steps_per_s  ns_per_particle_step
 *     contacts_per_particle  peak_RSS_kB  RSS_bytes_per_particle
 *
 * Tension necks (delta < 0) of the original are not recreated (a tile's
 * particles are added as new, and snap in only where they overlap), so
 * the tiled bed starts with slightly fewer contacts and settles in its
 * first steps; that is why it runs SETTLE steps before timing.
 *
 * ORDER (default "tiles") is the order in which the spheres are added, and
 * so their storage order: "tiles" adds tile after tile, each in the
 * original's order (the order of release: random in x and y); "morton"
 * sorts all of them along a Morton (Z-order) curve through cells of side
 * 2.3 r, so that spheres close in space are close in memory.
 *
 * Usage: bench_steps RESULT.h5 K [STEPS [THREADS [ORDER]]]
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <hdf5.h>

#include <adem/adem.h>

#define SETTLE 2000

/* The Morton key of the cell of side h holding (x, y, z >= 0): the bits
   of the three cell indices interleaved, 21 bits each. */
static unsigned long long morton_key(const double p[3], double h)
{
  unsigned long long key = 0, cell[3];
  int bit, c;
  for (c = 0; c < 3; c++)
    cell[c] = (unsigned long long)(p[c] > 0 ? p[c] / h : 0);
  for (bit = 0; bit < 21; bit++)
    for (c = 0; c < 3; c++)
      key |= ((cell[c] >> bit) & 1ULL) << (3 * bit + c);
  return key;
}

typedef struct {
  unsigned long long key;
  size_t index;   /* into the tiled positions */
} keyed;

static int compare_keyed(const void *a, const void *b)
{
  const keyed *p = a, *q = b;
  if (p->key != q->key)
    return (p->key > q->key) - (p->key < q->key);
  return (p->index > q->index) - (p->index < q->index);
}

static double wall_clock(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static long peak_rss_kb(void)
{
  FILE *fp = fopen("/proc/self/status", "r");
  char line[256];
  long kb = -1;
  while (fp && fgets(line, sizeof line, fp))
    if (strncmp(line, "VmHWM:", 6) == 0)
      kb = strtol(line + 6, NULL, 10);
  if (fp)
    fclose(fp);
  return kb;
}

/* Reads dataset name (n x cols doubles) into a new array; n from its shape. */
static double *read_doubles(hid_t file, const char *name, size_t cols, size_t *n)
{
  hid_t set = H5Dopen2(file, name, H5P_DEFAULT), space;
  hsize_t dims[2] = { 0, 0 };
  double *data = NULL;
  if (set < 0)
    return NULL;
  space = H5Dget_space(set);
  if (H5Sget_simple_extent_ndims(space) == (cols == 1 ? 1 : 2) &&
      H5Sget_simple_extent_dims(space, dims, NULL) >= 0 &&
      (cols == 1 || dims[1] == cols)) {
    *n = (size_t)dims[0];
    data = malloc((*n * cols + 1) * sizeof *data);
    if (data && H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
      free(data);
      data = NULL;
    }
  }
  H5Sclose(space);
  H5Dclose(set);
  return data;
}

/* The value of "key = value" in the configuration text attribute. */
static double config_value(hid_t file, const char *key)
{
  hid_t attr = H5Aopen(file, "configuration", H5P_DEFAULT), type;
  double value = 0;
  char *text, *line;
  size_t size;
  if (attr < 0)
    return 0;
  type = H5Aget_type(attr);
  size = H5Tget_size(type);
  text = calloc(size + 1, 1);
  if (text && H5Aread(attr, type, text) >= 0)
    for (line = strtok(text, "\n"); line; line = strtok(NULL, "\n")) {
      char k[64];
      double v;
      if (sscanf(line, "%63s = %lf", k, &v) == 2 && strcmp(k, key) == 0)
        value = v;
    }
  free(text);
  H5Tclose(type);
  H5Aclose(attr);
  return value;
}

int main(int argc, char **argv)
{
  hid_t file;
  size_t n = 0, n_r = 0, k, a, b, steps;
  double *x, *r, L, t0, t1;
  int K, threads, morton;
  adem_world_def def = adem_world_def_default();
  adem_world *w;
  adem_error err;
  adem_world_stats stats;

  if (argc < 3) {
    fprintf(stderr, "usage: %s RESULT.h5 K [STEPS [THREADS [tiles|morton]]]\n", argv[0]);
    return 2;
  }
  K = atoi(argv[2]);
  steps = argc > 3 ? (size_t)atol(argv[3]) : 2000;
  threads = argc > 4 ? atoi(argv[4]) : 1;
  morton = argc > 5 && strcmp(argv[5], "morton") == 0;
  if (argc > 5 && !morton && strcmp(argv[5], "tiles") != 0) {
    fprintf(stderr, "%s: ORDER = '%s': must be 'tiles' or 'morton'\n", argv[0], argv[5]);
    return 2;
  }
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  file = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) {
    fprintf(stderr, "%s: cannot open %s as HDF5\n", argv[0], argv[1]);
    return 1;
  }
  x = read_doubles(file, "particles/position", 3, &n);
  r = read_doubles(file, "particles/radius", 1, &n_r);
  L = config_value(file, "L");
  def.U0 = config_value(file, "U0");
  def.dt = config_value(file, "dt");
  H5Fclose(file);
  if (!x || !r || n != n_r || n == 0 || L <= 0 || def.U0 <= 0 || def.dt <= 0 || K < 1) {
    fprintf(stderr, "%s: %s is not an adem-deposit result, or K < 1\n", argv[0], argv[1]);
    return 1;
  }
  def.L_x = def.L_y = K * L;
  def.r_min = def.r_max = r[0];
  def.threads = threads;
  w = adem_world_alloc(&def, &err);
  if (w == NULL) {
    fprintf(stderr, "%s: %s\n", argv[0], err.message);
    return 1;
  }
  {
    size_t total = (size_t)K * (size_t)K * n, q = 0;
    double *all = malloc(3 * total * sizeof *all);
    keyed *order = malloc(total * sizeof *order);
    if (all == NULL || order == NULL) {
      fprintf(stderr, "%s: out of memory\n", argv[0]);
      return 1;
    }
    for (a = 0; a < (size_t)K; a++)
      for (b = 0; b < (size_t)K; b++)
        for (k = 0; k < n; k++, q++) {
          all[3 * q] = x[3 * k] + (double)a * L;
          all[3 * q + 1] = x[3 * k + 1] + (double)b * L;
          all[3 * q + 2] = x[3 * k + 2];
          order[q].index = q;
          order[q].key = morton ? morton_key(all + 3 * q, 2.3 * r[0]) : 0;
        }
    if (morton)
      qsort(order, total, sizeof *order, compare_keyed);
    for (q = 0; q < total; q++) {
      double v[3] = { 0, 0, 0 };
      size_t t = order[q].index;
      if (adem_world_add(w, all + 3 * t, v, NULL, r[t % n], &err)) {
        fprintf(stderr, "%s: %s\n", argv[0], err.message);
        return 1;
      }
    }
    free(all);
    free(order);
  }
  if (adem_integrate_run(w, SETTLE, &err)) {
    fprintf(stderr, "%s: %s\n", argv[0], err.message);
    return 1;
  }
  t0 = wall_clock();
  if (adem_integrate_run(w, steps, &err)) {
    fprintf(stderr, "%s: %s\n", argv[0], err.message);
    return 1;
  }
  t1 = wall_clock();
  stats = adem_world_get_stats(w);
  {
    size_t N = adem_world_get_view(w).n;
    double ps = (double)N * (double)steps / (t1 - t0);
    long rss = peak_rss_kb();
    printf("%8lu %3d %7lu %9.3f %12.4g %9.1f %6.3f %9ld %8.0f %6.3f\n", (unsigned long)N,
           threads, (unsigned long)steps, t1 - t0, ps, 1e9 / ps,
           (2.0 * (double)stats.contacts + (double)stats.wall_contacts) / (double)N,
           rss, 1024.0 * (double)rss / (double)N, (double)stats.pairs / (double)N);
  }
  adem_world_free(w);
  free(x);
  free(r);
  return 0;
}
