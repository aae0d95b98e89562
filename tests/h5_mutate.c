/*
 * h5_mutate.c -- damages an HDF5 file in one named way, for the hostile-
 * input tests of adem-analyze (test_adem_analyze.sh) and adem-deposit
 * --resume (test_failures.sh).  Uses HDF5 only.
 *
 *     h5_mutate FILE delete OBJECT            remove a dataset, group or
 *                                             root attribute ("@name")
 *     h5_mutate FILE set DATASET K VALUE      set the K-th value (row-major)
 *                                             of a dataset; VALUE is read as
 *                                             a double ("nan", "-1e-6") for
 *                                             a float dataset and as an
 *                                             unsigned integer otherwise
 *     h5_mutate FILE replace DATASET TYPE ROWS COLS
 *                                             replace a dataset by one of
 *                                             TYPE f64 or i32, ROWS x COLS
 *                                             (COLS = 1: 1-D), all ones
 *     h5_mutate FILE mkgroup OBJECT           replace a dataset by a group
 *     h5_mutate FILE text NAME TEXT           set root attribute NAME to TEXT
 *     h5_mutate FILE number NAME VALUE        set root attribute NAME to a
 *                                             double (a text replaced by a
 *                                             number: the wrong type)
 *     h5_mutate FILE attr OBJECT NAME VALUE   set the existing numeric
 *                                             attribute NAME of the group or
 *                                             dataset OBJECT to VALUE, kept in
 *                                             its type: read as a double for a
 *                                             float attribute, as an unsigned
 *                                             integer otherwise
 *     h5_mutate FILE flipraw DATASET K        invert byte K of the dataset's
 *                                             stored data (its first chunk)
 *                                             behind HDF5's back, as a bad
 *                                             disk would: any checksum is
 *                                             left as it was
 *     h5_mutate FILE new                      create FILE afresh: a valid
 *                                             HDF5 file from "another
 *                                             program" (/data/temperature)
 *
 * FILE is changed in place (the test works on a copy).  Exit status 0 on
 * success, 1 with a message on any failure.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

static int die(const char *what)
{
  fprintf(stderr, "h5_mutate: %s failed\n", what);
  return 1;
}

/* Writes a scalar root attribute, replacing one of the same name. */
static int root_attr(hid_t file, const char *name, hid_t type, const void *value)
{
  hid_t space = H5Screate(H5S_SCALAR), a;
  int failed;
  if (H5Aexists(file, name) > 0 && H5Adelete(file, name) < 0)
    return -1;
  a = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  failed = a < 0 || H5Awrite(a, type, value) < 0;
  if (a >= 0)
    H5Aclose(a);
  H5Sclose(space);
  return failed ? -1 : 0;
}

/* A new dataset of rows x cols ones. */
static int make_dataset(hid_t file, const char *name, const char *type,
                        hsize_t rows, hsize_t cols)
{
  hsize_t dims[2], k, n = rows * cols;
  int is_float = strcmp(type, "f64") == 0, failed;
  hid_t space, set;
  double *d = malloc((n + 1) * sizeof *d);
  int *i = malloc((n + 1) * sizeof *i);
  if (!d || !i || (!is_float && strcmp(type, "i32") != 0))
    return -1;
  for (k = 0; k < n; k++) {
    d[k] = 1;
    i[k] = 1;
  }
  dims[0] = rows;
  dims[1] = cols;
  space = H5Screate_simple(cols == 1 ? 1 : 2, dims, NULL);
  set = H5Dcreate2(file, name, is_float ? H5T_IEEE_F64LE : H5T_STD_I32LE, space,
                   H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  failed = set < 0 ||
           (n > 0 && H5Dwrite(set, is_float ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT,
                              H5S_ALL, H5S_ALL, H5P_DEFAULT,
                              is_float ? (void *)d : (void *)i) < 0);
  if (set >= 0)
    H5Dclose(set);
  H5Sclose(space);
  free(d);
  free(i);
  return failed ? -1 : 0;
}

/* Sets value k of a dataset, read and written whole. */
static int set_value(hid_t file, const char *name, size_t k, const char *text)
{
  hid_t set = H5Dopen2(file, name, H5P_DEFAULT), type, space;
  hssize_t n;
  int is_float, failed;
  void *buf;
  if (set < 0)
    return -1;
  type = H5Dget_type(set);
  is_float = H5Tget_class(type) == H5T_FLOAT;
  H5Tclose(type);
  space = H5Dget_space(set);
  n = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  if (n <= 0 || k >= (size_t)n) {
    H5Dclose(set);
    return -1;
  }
  buf = malloc((size_t)n * 8);
  if (buf == NULL)
    return -1;
  type = is_float ? H5T_NATIVE_DOUBLE : H5T_NATIVE_ULLONG;
  failed = H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0;
  if (is_float)
    ((double *)buf)[k] = strtod(text, NULL);
  else
    ((unsigned long long *)buf)[k] = strtoull(text, NULL, 10);
  failed = failed || H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0;
  free(buf);
  H5Dclose(set);
  return failed ? -1 : 0;
}

/* The attr operation: a numeric attribute rewritten in place, in the
   type it has, as an editor of the file would leave it. */
static int set_attribute(hid_t file, const char *object, const char *name,
                         const char *text)
{
  hid_t o = H5Oopen(file, object, H5P_DEFAULT), a, type;
  double d = strtod(text, NULL);
  unsigned long long u = strtoull(text, NULL, 10);
  int failed;
  if (o < 0)
    return -1;
  if ((a = H5Aopen(o, name, H5P_DEFAULT)) < 0) {
    H5Oclose(o);
    return -1;
  }
  type = H5Aget_type(a);
  if (H5Tget_class(type) == H5T_FLOAT)
    failed = H5Awrite(a, H5T_NATIVE_DOUBLE, &d) < 0;
  else if (H5Tget_class(type) == H5T_INTEGER)
    failed = H5Awrite(a, H5T_NATIVE_ULLONG, &u) < 0;
  else
    failed = 1;
  H5Tclose(type);
  H5Aclose(a);
  H5Oclose(o);
  return failed ? -1 : 0;
}

/* The flipraw operation: where HDF5 stored the first chunk (or the
   contiguous data) of DATASET, then one byte changed with plain stdio. */
static int flip_raw(const char *path, const char *name, unsigned long long k)
{
  hid_t file, set, dcpl;
  haddr_t where = HADDR_UNDEF;
  hsize_t size = 0;
  FILE *fp;
  int byte;

  file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0)
    return die("H5Fopen");
  set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set < 0)
    return die("H5Dopen2");
  dcpl = H5Dget_create_plist(set);
  if (H5Pget_layout(dcpl) == H5D_CHUNKED) {
    hsize_t offset[2];
    unsigned mask;
    hid_t space = H5Dget_space(set);
    if (space < 0 || H5Dget_chunk_info(set, space, 0, offset, &mask, &where, &size) < 0)
      return die("H5Dget_chunk_info");
    H5Sclose(space);
  } else {
    where = H5Dget_offset(set);
    size = H5Dget_storage_size(set);
  }
  H5Pclose(dcpl);
  H5Dclose(set);
  H5Fclose(file);
  if (where == HADDR_UNDEF || k >= size)
    return die("flipraw: no such stored byte");
  fp = fopen(path, "r+b");
  if (fp == NULL || fseek(fp, (long)(where + k), SEEK_SET) != 0 ||
      (byte = fgetc(fp)) == EOF || fseek(fp, (long)(where + k), SEEK_SET) != 0 ||
      fputc(byte ^ 0xff, fp) == EOF || fclose(fp) != 0)
    return die("flipraw: rewriting the byte");
  return 0;
}

int main(int argc, char **argv)
{
  hid_t file;
  const char *op;
  int failed = 0;

  if (argc < 3) {
    fprintf(stderr, "usage: h5_mutate FILE OPERATION ... (see the source)\n");
    return 1;
  }
  op = argv[2];
  if (strcmp(op, "new") == 0) {
    hid_t g;
    const char *note = "written by another program";
    hid_t text = H5Tcopy(H5T_C_S1);
    H5Tset_size(text, strlen(note) + 1);
    file = H5Fcreate(argv[1], H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0)
      return die("H5Fcreate");
    g = H5Gcreate2(file, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    failed = g < 0 || make_dataset(file, "/data/temperature", "f64", 10, 1) ||
             root_attr(file, "note", text, note);
    if (g >= 0)
      H5Gclose(g);
    H5Tclose(text);
    return (H5Fclose(file) < 0 || failed) ? die("new") : 0;
  }
  if (strcmp(op, "flipraw") == 0 && argc == 5)
    return flip_raw(argv[1], argv[3], strtoull(argv[4], NULL, 10));
  file = H5Fopen(argv[1], H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0)
    return die("H5Fopen");
  if (strcmp(op, "delete") == 0 && argc == 4) {
    if (argv[3][0] == '@')
      failed = H5Adelete(file, argv[3] + 1) < 0;
    else
      failed = H5Ldelete(file, argv[3], H5P_DEFAULT) < 0;
  } else if (strcmp(op, "set") == 0 && argc == 6) {
    failed = set_value(file, argv[3], (size_t)strtoul(argv[4], NULL, 10),
                       argv[5]) < 0;
  } else if (strcmp(op, "attr") == 0 && argc == 6) {
    failed = set_attribute(file, argv[3], argv[4], argv[5]) < 0;
  } else if (strcmp(op, "replace") == 0 && argc == 7) {
    failed = H5Ldelete(file, argv[3], H5P_DEFAULT) < 0 ||
             make_dataset(file, argv[3], argv[4], strtoull(argv[5], NULL, 10),
                          strtoull(argv[6], NULL, 10)) < 0;
  } else if (strcmp(op, "mkgroup") == 0 && argc == 4) {
    hid_t g;
    failed = H5Ldelete(file, argv[3], H5P_DEFAULT) < 0 ||
             (g = H5Gcreate2(file, argv[3], H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT)) < 0 ||
             H5Gclose(g) < 0;
  } else if (strcmp(op, "text") == 0 && argc == 5) {
    hid_t text = H5Tcopy(H5T_C_S1);
    H5Tset_size(text, strlen(argv[4]) + 1);
    failed = root_attr(file, argv[3], text, argv[4]) < 0;
    H5Tclose(text);
  } else if (strcmp(op, "number") == 0 && argc == 5) {
    double v = strtod(argv[4], NULL);
    failed = root_attr(file, argv[3], H5T_NATIVE_DOUBLE, &v) < 0;
  } else {
    H5Fclose(file);
    fprintf(stderr, "h5_mutate: unknown operation or wrong arguments: %s\n", op);
    return 1;
  }
  if (H5Fclose(file) < 0)
    failed = 1;
  return failed ? die(op) : 0;
}
