/*
 * h5out.h -- writing HDF5 files the adem way: built in memory, written
 * atomically.  Tool-internal.
 *
 * HDF5 itself never touches the disk: h5out_create() makes a file with
 * the "core" driver (no backing store); the helpers fill it; h5out_commit()
 * takes the finished image and writes it through cli_atomic (temporary
 * name, fsync, rename).  So every I/O error is met in one place, a failed
 * run never leaves a half-written file under the final name, and HDF5
 * never holds a half-closed file (HDF5 1.10 crashes at exit after an
 * H5Fclose() that failed on a full disk).
 *
 * Every helper returns 0 on success and -1 on failure, so that calls chain
 * with ||; HDF5's automatic error printing should be off
 * (H5Eset_auto2(H5E_DEFAULT, NULL, NULL)), h5out_commit() reports.
 */
#ifndef ADEM_TOOLS_H5OUT_H
#define ADEM_TOOLS_H5OUT_H

#include <stddef.h>

#include <hdf5.h>

/* A new, empty file in memory; negative on failure. */
hid_t h5out_create(void);

/* A group (closed again by the caller with H5Gclose); negative on failure. */
hid_t h5out_group(hid_t loc, const char *name);

/* Scalar attributes of loc (a file, group or dataset).  Text is stored as
   a NUL-terminated string of fixed length (an attribute of that name that
   is already there is replaced); numbers as little-endian IEEE doubles and
   unsigned and signed 64-bit integers. */
int h5out_attr_text(hid_t loc, const char *name, const char *text);
int h5out_attr_double(hid_t loc, const char *name, double value);
int h5out_attr_u64(hid_t loc, const char *name, unsigned long long value);
int h5out_attr_i64(hid_t loc, const char *name, long long value);

/* Datasets of rows x cols values (cols = 1: a 1-D dataset of rows),
   with a "units" attribute (may be NULL) and a "description" (may be NULL). */
int h5out_doubles(hid_t loc, const char *name, const double *data, size_t rows,
                  size_t cols, const char *units, const char *description);
int h5out_u64s(hid_t loc, const char *name, const unsigned long long *data,
               size_t rows, size_t cols, const char *description);

/* A 1-D dataset of size raw bytes (unsigned 8-bit). */
int h5out_bytes(hid_t loc, const char *name, const void *data, size_t size,
                const char *description);

/*
 * Finishes the file and writes it to path atomically; closes the file in
 * every case.  `failed` says whether filling it already failed (then
 * nothing is written).  Prints "<tool>: <opt>: cannot write '<path>': ..."
 * and returns CLI_EXIT_FAILURE on failure, 0 on success.
 */
int h5out_commit(hid_t file, int failed, const char *opt, const char *path);

/*
 * The innermost message on HDF5's current error stack (the error where it
 * started, e.g. "truncated file: eof = 1024, ..."), copied into buf[0 ..
 * size); "no detail from HDF5" if the stack is empty.  For the messages of
 * any tool that reads or writes HDF5 (h5out_commit(), h5in.c).
 */
void h5out_error_detail(char *buf, size_t size);

#endif /* ADEM_TOOLS_H5OUT_H */
