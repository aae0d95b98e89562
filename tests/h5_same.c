/*
 * h5_same.c -- are two adem-deposit results the same state, bit for bit?
 * Compares the raw bytes of the datasets that hold the state (not the
 * attributes: wall time and thread count legitimately differ).
 * Usage: h5_same A.h5 B.h5; exit 0 if identical, 1 if not (naming the
 * first dataset that differs), 2 on a read error.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

static const char *const names[] = {
  "/particles/position", "/particles/velocity", "/particles/angular_velocity",
  "/particles/radius", "/particles/coordination", "/contacts/i", "/contacts/j",
  "/contacts/overlap", "/contacts/normal_force",
};

static unsigned char *read_raw(hid_t file, const char *name, size_t *size)
{
  hid_t set = H5Dopen2(file, name, H5P_DEFAULT), type;
  unsigned char *data;
  if (set < 0)
    return NULL;
  type = H5Dget_type(set);
  *size = (size_t)H5Sget_simple_extent_npoints(H5Dget_space(set)) * H5Tget_size(type);
  data = malloc(*size + 1);
  if (data && H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    free(data);
    data = NULL;
  }
  H5Tclose(type);
  H5Dclose(set);
  return data;
}

int main(int argc, char **argv)
{
  hid_t a, b;
  size_t k;
  if (argc != 3) {
    fprintf(stderr, "usage: h5_same A.h5 B.h5\n");
    return 2;
  }
  H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
  a = H5Fopen(argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  b = H5Fopen(argv[2], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (a < 0 || b < 0) {
    fprintf(stderr, "h5_same: cannot open %s\n", a < 0 ? argv[1] : argv[2]);
    return 2;
  }
  for (k = 0; k < sizeof names / sizeof names[0]; k++) {
    size_t sa = 0, sb = 0;
    unsigned char *da = read_raw(a, names[k], &sa), *db = read_raw(b, names[k], &sb);
    int same = da && db && sa == sb && memcmp(da, db, sa) == 0;
    free(da);
    free(db);
    if (!same) {
      printf("differ: %s\n", names[k]);
      return 1;
    }
  }
  printf("identical: %lu datasets\n", (unsigned long)(sizeof names / sizeof names[0]));
  H5Fclose(a);
  H5Fclose(b);
  return 0;
}
