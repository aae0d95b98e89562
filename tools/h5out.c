/*
 * h5out.c -- HDF5 files built in memory and written atomically (h5out.h).
 *
 * Text attributes are written with HDF5's high-level H5LT.  Numbers and
 * datasets are not: H5LTset_attribute_double and its kind store the
 * native type, where the files store explicit little-endian types
 * (H5T_IEEE_F64LE, H5T_STD_U64LE) so that they read the same on any
 * machine; and H5LTmake_dataset makes contiguous datasets, where every
 * dataset here is chunked with a Fletcher-32 checksum.
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <stdlib.h>

#include <hdf5_hl.h>

#include "cli.h"
#include "h5out.h"

hid_t h5out_create(void)
{
  hid_t fapl = H5Pcreate(H5P_FILE_ACCESS), file = -1;
  if (fapl < 0)
    return -1;
  if (H5Pset_fapl_core(fapl, 1 << 20, 0) >= 0)
    file = H5Fcreate("adem-memory-image", H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  return file;
}

hid_t h5out_group(hid_t loc, const char *name)
{
  return H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
}

/* A scalar attribute of any type. */
static int attr(hid_t loc, const char *name, hid_t file_type, hid_t mem_type,
                const void *value)
{
  hid_t space = H5Screate(H5S_SCALAR), a;
  int failed;
  if (space < 0)
    return -1;
  a = H5Acreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT);
  failed = a < 0 || H5Awrite(a, mem_type, value) < 0;
  if (a >= 0)
    failed |= H5Aclose(a) < 0;
  failed |= H5Sclose(space) < 0;
  return failed ? -1 : 0;
}

/* A scalar, NUL-terminated fixed-length string of strlen(text) + 1 bytes:
   what H5LTset_attribute_string() makes. */
int h5out_attr_text(hid_t loc, const char *name, const char *text)
{
  return H5LTset_attribute_string(loc, ".", name, text) < 0 ? -1 : 0;
}

int h5out_attr_double(hid_t loc, const char *name, double value)
{
  return attr(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

int h5out_attr_u64(hid_t loc, const char *name, unsigned long long value)
{
  return attr(loc, name, H5T_STD_U64LE, H5T_NATIVE_ULLONG, &value);
}

int h5out_attr_i64(hid_t loc, const char *name, long long value)
{
  return attr(loc, name, H5T_STD_I64LE, H5T_NATIVE_LLONG, &value);
}

/*
 * Every dataset that holds data is chunked and carries HDF5's Fletcher-32
 * checksum, which HDF5 verifies on every read: a result or checkpoint
 * whose bytes were changed on disk (a bad sector, a partial copy) is then
 * refused on reading ("data error detected by Fletcher32 checksum")
 * instead of being read as other numbers.  For a checkpoint this is what
 * makes a damaged state fail loudly: its doubles have no invalid values.
 * Chunks of about CHUNK_BYTES keep the overhead small (one 4-byte sum per
 * chunk) [decided here].
 */
#define CHUNK_BYTES (1u << 20)

static int dataset(hid_t loc, const char *name, hid_t file_type, hid_t mem_type,
                   const void *data, size_t rows, size_t cols, const char *units,
                   const char *description)
{
  hsize_t dims[2], chunk[2];
  hid_t space, set, dcpl;
  int failed;
  dims[0] = rows;
  dims[1] = cols;
  space = H5Screate_simple(cols == 1 ? 1 : 2, dims, NULL);
  if (space < 0)
    return -1;
  dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (dcpl < 0) {
    H5Sclose(space);
    return -1;
  }
  failed = 0;
  if (rows * cols > 0) {   /* an empty dataset has nothing to protect */
    size_t row_bytes = cols * H5Tget_size(file_type);
    chunk[0] = row_bytes < CHUNK_BYTES ? CHUNK_BYTES / row_bytes : 1;
    if (chunk[0] > rows)
      chunk[0] = rows;
    chunk[1] = cols;
    failed = H5Pset_chunk(dcpl, cols == 1 ? 1 : 2, chunk) < 0 ||
             H5Pset_fletcher32(dcpl) < 0;
  }
  set = failed ? -1 : H5Dcreate2(loc, name, file_type, space, H5P_DEFAULT, dcpl,
                                 H5P_DEFAULT);
  failed = set < 0 ||
           (rows * cols > 0 &&
            H5Dwrite(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) ||
           (units && h5out_attr_text(set, "units", units) < 0) ||
           (description && h5out_attr_text(set, "description", description) < 0);
  if (set >= 0)
    failed |= H5Dclose(set) < 0;
  failed |= H5Pclose(dcpl) < 0;
  failed |= H5Sclose(space) < 0;
  return failed ? -1 : 0;
}

int h5out_doubles(hid_t loc, const char *name, const double *data, size_t rows,
                  size_t cols, const char *units, const char *description)
{
  return dataset(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, rows, cols,
                 units, description);
}

int h5out_bytes(hid_t loc, const char *name, const void *data, size_t size,
                const char *description)
{
  return dataset(loc, name, H5T_STD_U8LE, H5T_NATIVE_UCHAR, data, size, 1, NULL,
                 description);
}

int h5out_u64s(hid_t loc, const char *name, const unsigned long long *data,
               size_t rows, size_t cols, const char *description)
{
  return dataset(loc, name, H5T_STD_U64LE, H5T_NATIVE_ULLONG, data, rows, cols,
                 NULL, description);
}

/* Where h5out_error_detail() collects the message. */
typedef struct {
  char *buf;
  size_t size;
} error_detail;

/* Walking upward, entry 0 is the innermost error: where it started. */
static herr_t first_error(unsigned k, const H5E_error2_t *e, void *data)
{
  error_detail *d = data;
  if (k == 0 && e->desc != NULL)
    snprintf(d->buf, d->size, "%s", e->desc);
  return 0;
}

void h5out_error_detail(char *buf, size_t size)
{
  error_detail d;
  if (buf == NULL || size == 0)
    return;
  d.buf = buf;
  d.size = size;
  snprintf(buf, size, "no detail from HDF5");
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, first_error, &d);
}

int h5out_commit(hid_t file, int failed, const char *opt, const char *path)
{
  ssize_t len = -1;
  void *image = NULL;
  cli_atomic out;
  int status;
  char detail[160];
  if (!failed)
    failed = H5Fflush(file, H5F_SCOPE_GLOBAL) < 0 ||
             (len = H5Fget_file_image(file, NULL, 0)) < 0 ||
             (image = malloc((size_t)len)) == NULL ||
             H5Fget_file_image(file, image, (size_t)len) < 0;
  /* Every HDF5 API call clears the error stack, H5Fclose() too: take the
     detail of a failure before closing. */
  if (failed)
    h5out_error_detail(detail, sizeof detail);
  if (H5Fclose(file) < 0 && !failed) {
    h5out_error_detail(detail, sizeof detail);
    failed = 1;
  }
  if (failed) {
    cli_error("%s%scannot write '%s': HDF5 failed: %s", opt ? opt : "",
              opt ? ": " : "", path, detail);
    free(image);
    return CLI_EXIT_FAILURE;
  }
  if ((status = cli_atomic_open(&out, opt, path)) != 0) {
    free(image);
    return status;
  }
  fwrite(image, 1, (size_t)len, out.fp);
  free(image);
  return cli_atomic_commit(&out);
}
