/*
 * h5in.c -- checked readers for HDF5 files that may be hostile (h5in.h).
 *
 * The order of every reader is: check the path to the object, open it,
 * check its type class and shape, close it, allocate, read.  Each step
 * that can fail writes f->error and unwinds what it opened.  HDF5 clears
 * its error stack at the start of every API call, H5?close() included, so
 * the detail of a failed call is taken (h5out_error_detail()) right after
 * it, before anything is closed.
 *
 * The checks are made with HDF5's low-level calls on the open object;
 * the values are then read by name with the high-level H5LT functions
 * (H5LTread_dataset*, H5LTget_attribute*), which do the opening, the
 * read into a native type and the closing in one call (lt_begin(),
 * below, keeps the detail of a failure inside one).  What stays
 * low-level, and why:
 *
 *   - finding an object (open_object()): H5LTfind_dataset looks only at
 *     the direct members of one group and H5LTpath_valid says only
 *     whether a path resolves, not which group on it is missing or is
 *     not a group, which the messages name; H5Lexists asks about one
 *     link, where H5LTfind_attribute walks every attribute of the object;
 *   - the shape of a dataset or attribute: H5LTget_dataset_ndims,
 *     H5LTget_dataset_info and H5LTget_attribute_info give rank 0 both
 *     for a single value (scalar dataspace) and for no value at all
 *     (null dataspace), which a reader must tell apart (an attribute
 *     with a null dataspace "reads" successfully and leaves the buffer
 *     as it was), and they do not give an integer type's sign;
 *   - a variable-length string: H5LTget_attribute_string reads with the
 *     file's type, which for a variable-length string stores a pointer
 *     in the buffer, not the text;
 *   - listing a group (H5Aiterate2, H5Literate): H5LT has no listing.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <hdf5_hl.h>

#include "cli.h"
#include "h5in.h"
#include "h5out.h"

/* The eight bytes every HDF5 file starts with (after any user block). */
static const unsigned char signature[8] = { 0x89, 'H', 'D', 'F', '\r', '\n',
                                            0x1a, '\n' };

/* Room for an object path built from a parent and a link name. */
#define PATH_SIZE 512

/* Writes "'<file>': <message>" into f->error. */
static void fail(h5in_file *f, const char *format, ...)
#if defined(__GNUC__)
  __attribute__((format(printf, 2, 3)))
#endif
  ;

static void fail(h5in_file *f, const char *format, ...)
{
  int used = snprintf(f->error, sizeof f->error, "'%s': ", f->path);
  va_list ap;
  if (used < 0 || (size_t)used >= sizeof f->error)
    return;
  va_start(ap, format);
  vsnprintf(f->error + used, sizeof f->error - (size_t)used, format, ap);
  va_end(ap);
}

/* The same, with ": <HDF5's detail>" appended; call it right after the
   HDF5 call that failed, before any other HDF5 call. */
static void fail_hdf5(h5in_file *f, const char *what, const char *object)
{
  char detail[256];
  h5out_error_detail(detail, sizeof detail);
  fail(f, "%s %s: HDF5 failed: %s", what, object, detail);
}

/*
 * Calls through H5LT.  An H5LT function opens the object it is given by
 * name, makes its calls on it and closes it again, also after a call has
 * failed; and since every HDF5 call, a close included, clears the error
 * stack, the detail of the call that failed inside it (for a damaged
 * dataset "data error detected by Fletcher32 checksum") is gone by the
 * time it returns.  HDF5 hands the stack to its automatic error handler
 * at the moment a public call fails, before anything else can clear it:
 * so for the length of an H5LT call the handler is keep_detail(), which
 * prints nothing and keeps the innermost message of the first failure,
 * and the tool's own handler (none, h5in.h) is put back after it.
 *
 *     lt_call c;
 *     lt_begin(&c);
 *     failed = H5LTread_dataset_double(f->id, name, buf) < 0;
 *     lt_end(&c);
 *     if (failed)
 *       fail_lt(f, &c, "reading dataset", name);
 */
typedef struct lt_call {
  H5E_auto2_t handler;          /* the tool's automatic error handler */
  void *handler_data;
  char detail[256];             /* HDF5's detail of the first failure, "" if none */
} lt_call;

static herr_t keep_detail(hid_t stack, void *data)
{
  lt_call *c = data;
  (void)stack;   /* the thread's current stack, which h5out_error_detail() reads */
  if (c->detail[0] == '\0')
    h5out_error_detail(c->detail, sizeof c->detail);
  return 0;
}

static void lt_begin(lt_call *c)
{
  c->detail[0] = '\0';
  if (H5Eget_auto2(H5E_DEFAULT, &c->handler, &c->handler_data) < 0) {
    c->handler = NULL;
    c->handler_data = NULL;
  }
  H5Eset_auto2(H5E_DEFAULT, keep_detail, c);
}

static void lt_end(lt_call *c)
{
  H5Eset_auto2(H5E_DEFAULT, c->handler, c->handler_data);
}

/* fail_hdf5() for an H5LT call that failed, with the detail kept. */
static void fail_lt(h5in_file *f, const lt_call *c, const char *what,
                    const char *object)
{
  fail(f, "%s %s: HDF5 failed: %s", what, object,
       c->detail[0] ? c->detail : "no detail from HDF5");
}

/* Plural nouns for what a dataset or attribute holds. */
static const char *class_name(H5T_class_t c)
{
  switch (c) {
  case H5T_INTEGER: return "integers";
  case H5T_FLOAT: return "floating-point numbers";
  case H5T_STRING: return "strings";
  case H5T_BITFIELD: return "bit fields";
  case H5T_OPAQUE: return "opaque data";
  case H5T_COMPOUND: return "compound records";
  case H5T_REFERENCE: return "references";
  case H5T_ENUM: return "enumerated values";
  case H5T_VLEN: return "variable-length sequences";
  case H5T_ARRAY: return "arrays";
  default: return "data of an unknown type";
  }
}

/* ------------------------------------------------------------------ */
/* Opening                                                             */
/* ------------------------------------------------------------------ */

/*
 * Whether the HDF5 signature is at byte 0, 512, 1024, 2048, ... of the
 * file (HDF5 allows a user block of a power of two >= 512 bytes before the
 * superblock).  1 found, 0 not found, -1 a read error (message written).
 */
static int find_signature(h5in_file *f, FILE *fp, off_t size)
{
  off_t offset;
  unsigned char head[8];
  for (offset = 0; offset + 8 <= size; offset = offset ? 2 * offset : 512) {
    if (fseeko(fp, offset, SEEK_SET) != 0 ||
        fread(head, 1, sizeof head, fp) != sizeof head) {
      fail(f, "cannot read: %s",
           ferror(fp) ? strerror(errno) : "unexpected end of file");
      return -1;
    }
    if (memcmp(head, signature, sizeof head) == 0)
      return 1;
  }
  return 0;
}

int h5in_open(h5in_file *f, const char *path)
{
  struct stat st;
  FILE *fp;
  int found;

  f->id = -1;
  f->path = path;
  f->error[0] = '\0';
  /* stat() before fopen(): opening a FIFO would wait for a writer. */
  if (stat(path, &st) != 0) {
    fail(f, "cannot open: %s", strerror(errno));
    return -1;
  }
  if (S_ISDIR(st.st_mode)) {
    fail(f, "is a directory, not an HDF5 file");
    return -1;
  }
  if (!S_ISREG(st.st_mode)) {
    fail(f, "is not a regular file");
    return -1;
  }
  if (st.st_size == 0) {
    fail(f, "is empty (0 bytes): not an HDF5 file");
    return -1;
  }
  if ((fp = fopen(path, "rb")) == NULL) {
    fail(f, "cannot open: %s", strerror(errno));
    return -1;
  }
  found = find_signature(f, fp, st.st_size);
  fclose(fp);
  if (found < 0)
    return -1;
  if (found == 0) {
    fail(f, "is not an HDF5 file (%lld bytes without the HDF5 signature)",
         (long long)st.st_size);
    return -1;
  }
  f->id = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f->id < 0) {
    char detail[256];
    h5out_error_detail(detail, sizeof detail);
    fail(f, "is not a readable HDF5 file (damaged or truncated?): %s", detail);
    return -1;
  }
  return 0;
}

void h5in_close(h5in_file *f)
{
  if (f->id >= 0)
    H5Fclose(f->id);
  f->id = -1;
}

/* ------------------------------------------------------------------ */
/* Finding objects                                                     */
/* ------------------------------------------------------------------ */

/* The kind of object an id is, as a word for messages. */
static const char *kind_name(H5I_type_t t)
{
  switch (t) {
  case H5I_GROUP: return "a group";
  case H5I_DATASET: return "a dataset";
  case H5I_DATATYPE: return "a named datatype";
  default: return "not a group or dataset";
  }
}

/*
 * Opens `object` after checking that each group on its path exists and is
 * a group.  `what` names it in messages ("dataset"); want is the kind it
 * must be (H5I_DATASET, H5I_GROUP), or H5I_BADID for any.  Returns the
 * open object (close with H5Oclose) or -1 with the message written;
 * *missing (if not NULL) is set to 1 when the failure is that something
 * does not exist.
 */
static hid_t open_object(h5in_file *f, const char *object, const char *what,
                         H5I_type_t want, int *missing)
{
  char prefix[PATH_SIZE];
  size_t len = strlen(object), k;
  htri_t exists;
  hid_t id;
  H5I_type_t got;

  if (missing)
    *missing = 0;
  if (len == 0 || len >= sizeof prefix || object[0] != '/') {
    fail(f, "%s '%s': not an absolute path", what, object);
    return -1;
  }
  /* Every proper prefix ending before a '/' must be a group. */
  for (k = 1; k < len; k++) {
    if (object[k] != '/')
      continue;
    memcpy(prefix, object, k);
    prefix[k] = '\0';
    exists = H5Lexists(f->id, prefix, H5P_DEFAULT);
    if (exists < 0) {
      fail_hdf5(f, "looking for group", prefix);
      return -1;
    }
    if (exists == 0) {
      if (missing)
        *missing = 1;
      fail(f, "%s %s is missing (there is no group %s)", what, object, prefix);
      return -1;
    }
    if ((id = H5Oopen(f->id, prefix, H5P_DEFAULT)) < 0) {
      fail_hdf5(f, "opening group", prefix);
      return -1;
    }
    got = H5Iget_type(id);
    H5Oclose(id);
    if (got != H5I_GROUP) {
      fail(f, "%s is %s, not a group (looking for %s %s)", prefix,
           kind_name(got), what, object);
      return -1;
    }
  }
  if (len > 1) {
    exists = H5Lexists(f->id, object, H5P_DEFAULT);
    if (exists < 0) {
      fail_hdf5(f, "looking for", object);
      return -1;
    }
    if (exists == 0) {
      if (missing)
        *missing = 1;
      fail(f, "%s %s is missing", what, object);
      return -1;
    }
  }
  if ((id = H5Oopen(f->id, object, H5P_DEFAULT)) < 0) {
    /* A link that exists but leads nowhere: a dangling soft link, or an
       external link to a file that is not there. */
    fail_hdf5(f, "opening", object);
    return -1;
  }
  got = H5Iget_type(id);
  if (want != H5I_BADID && got != want) {
    H5Oclose(id);
    fail(f, "%s is %s, not %s", object, kind_name(got), kind_name(want));
    return -1;
  }
  return id;
}

int h5in_exists(h5in_file *f, const char *object)
{
  int missing;
  hid_t id = open_object(f, object, "object", H5I_BADID, &missing);
  if (id < 0)
    return missing ? 0 : -1;
  H5Oclose(id);
  return 1;
}

/* ------------------------------------------------------------------ */
/* Attributes                                                          */
/* ------------------------------------------------------------------ */

/*
 * Checks that attribute `name` of `object` exists and holds one value of
 * class `want`.  Returns 0 with the attribute's file type in *type
 * (H5Tclose), the attribute itself closed again, or -1 with the message
 * written.
 */
static int check_attr(h5in_file *f, const char *object, const char *name,
                      H5T_class_t want, hid_t *type)
{
  hid_t obj = open_object(f, object, "object", H5I_BADID, NULL), a = -1, space;
  htri_t exists;
  hssize_t count;
  H5T_class_t got;
  char what[PATH_SIZE + 64];

  *type = -1;
  if (obj < 0)
    return -1;
  snprintf(what, sizeof what, "attribute '%s' of %s", name, object);
  exists = H5Aexists(obj, name);
  if (exists < 0) {
    fail_hdf5(f, "looking for", what);
    H5Oclose(obj);
    return -1;
  }
  if (exists == 0) {
    fail(f, "%s is missing", what);
    H5Oclose(obj);
    return -1;
  }
  a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) {
    fail_hdf5(f, "opening", what);
    H5Oclose(obj);
    return -1;
  }
  H5Oclose(obj);
  if ((space = H5Aget_space(a)) < 0) {
    fail_hdf5(f, "reading the shape of", what);
    H5Aclose(a);
    return -1;
  }
  /* A null dataspace counts 0 values, a scalar one 1. */
  count = H5Sget_simple_extent_npoints(space);
  H5Sclose(space);
  if ((*type = H5Aget_type(a)) < 0) {
    fail_hdf5(f, "reading the type of", what);
    H5Aclose(a);
    return -1;
  }
  H5Aclose(a);
  got = H5Tget_class(*type);
  if (got != want) {
    fail(f, "%s holds %s; expected %s", what, class_name(got), class_name(want));
  } else if (count != 1) {
    fail(f, "%s holds %lld values; expected one", what, (long long)count);
  } else {
    return 0;
  }
  H5Tclose(*type);
  *type = -1;
  return -1;
}

/* A variable-length string attribute (checked) as malloc'ed text. */
static char *read_vl_text(h5in_file *f, const char *object, const char *name,
                          hid_t type, const char *what)
{
  hid_t a, mem = -1;
  char *vl = NULL, *buf = NULL;
  if ((a = H5Aopen_by_name(f->id, object, name, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
      (mem = H5Tcopy(H5T_C_S1)) < 0 || H5Tset_size(mem, H5T_VARIABLE) < 0 ||
      H5Tset_cset(mem, H5Tget_cset(type)) < 0 || H5Aread(a, mem, &vl) < 0) {
    fail_hdf5(f, "reading", what);
  } else {
    buf = malloc((vl ? strlen(vl) : 0) + 1);
    if (buf == NULL)
      fail(f, "out of memory reading %s", what);
    else
      strcpy(buf, vl ? vl : "");
    H5free_memory(vl);
  }
  if (mem >= 0)
    H5Tclose(mem);
  if (a >= 0)
    H5Aclose(a);
  return buf;
}

int h5in_attr_text(h5in_file *f, const char *object, const char *name,
                   char **text)
{
  hid_t type;
  char what[PATH_SIZE + 64], *buf = NULL;
  int failed = 1;

  if (check_attr(f, object, name, H5T_STRING, &type) != 0)
    return -1;
  snprintf(what, sizeof what, "attribute '%s' of %s", name, object);
  if (H5Tis_variable_str(type) > 0) {
    failed = (buf = read_vl_text(f, object, name, type, what)) == NULL;
  } else {
    /* A fixed-length string, read as it is stored (H5LT reads with the
       file's type: no conversion) and terminated here: it may be
       NUL-padded, space-padded or full. */
    size_t size = H5Tget_size(type);
    lt_call c;
    if (size == 0) {
      fail_hdf5(f, "reading the size of", what);
    } else if ((buf = malloc(size + 1)) == NULL) {
      fail(f, "out of memory reading %s (%lu bytes)", what, (unsigned long)size);
    } else {
      lt_begin(&c);
      failed = H5LTget_attribute_string(f->id, object, name, buf) < 0;
      lt_end(&c);
      if (failed) {
        fail_lt(f, &c, "reading", what);
      } else {
        buf[size] = '\0';
        if (H5Tget_strpad(type) == H5T_STR_SPACEPAD)
          while (size > 0 && buf[size - 1] == ' ')
            buf[--size] = '\0';
      }
    }
  }
  H5Tclose(type);
  if (failed) {
    free(buf);
    return -1;
  }
  *text = buf;
  return 0;
}

int h5in_attr_double(h5in_file *f, const char *object, const char *name,
                     double *value)
{
  hid_t type;
  double v;
  lt_call c;
  int failed;
  if (check_attr(f, object, name, H5T_FLOAT, &type) != 0)
    return -1;
  H5Tclose(type);
  lt_begin(&c);
  failed = H5LTget_attribute_double(f->id, object, name, &v) < 0;
  lt_end(&c);
  if (failed) {
    char what[PATH_SIZE + 64];
    snprintf(what, sizeof what, "attribute '%s' of %s", name, object);
    fail_lt(f, &c, "reading", what);
    return -1;
  }
  *value = v;
  return 0;
}

int h5in_attr_u64(h5in_file *f, const char *object, const char *name,
                  unsigned long long *value)
{
  hid_t type;
  char what[PATH_SIZE + 64];
  int failed = 0;
  size_t size;
  H5T_sign_t sign;
  lt_call c;
  if (check_attr(f, object, name, H5T_INTEGER, &type) != 0)
    return -1;
  snprintf(what, sizeof what, "attribute '%s' of %s", name, object);
  size = H5Tget_size(type);
  sign = H5Tget_sign(type);
  H5Tclose(type);
  if (size == 0 || size > 8 || sign == H5T_SGN_ERROR) {
    fail(f, "%s holds an integer of %lu bytes; expected at most 64 bits", what,
         (unsigned long)size);
    return -1;
  }
  if (sign == H5T_SGN_NONE) {
    unsigned long long v;
    lt_begin(&c);
    failed = H5LTget_attribute(f->id, object, name, H5T_NATIVE_ULLONG, &v) < 0;
    lt_end(&c);
    if (failed)
      fail_lt(f, &c, "reading", what);
    else
      *value = v;
  } else {
    long long v;
    lt_begin(&c);
    failed = H5LTget_attribute_long_long(f->id, object, name, &v) < 0;
    lt_end(&c);
    if (failed) {
      fail_lt(f, &c, "reading", what);
    } else if (v < 0) {
      fail(f, "%s = %lld is negative; expected a value >= 0", what, v);
      failed = 1;
    } else {
      *value = (unsigned long long)v;
    }
  }
  return failed ? -1 : 0;
}

/* ------------------------------------------------------------------ */
/* Listing a group                                                     */
/* ------------------------------------------------------------------ */

/* What the iterations below collect. */
typedef struct {
  h5in_member *items;
  size_t count, cap;
  int failed;
} member_list;

static int add_member(member_list *l, const char *name, h5in_member_kind kind)
{
  if (l->count == l->cap) {
    size_t cap = l->cap ? 2 * l->cap : 32;
    h5in_member *q = realloc(l->items, cap * sizeof *q);
    if (q == NULL)
      return -1;
    l->items = q;
    l->cap = cap;
  }
  memset(&l->items[l->count], 0, sizeof l->items[l->count]);
  l->items[l->count].kind = kind;
  l->items[l->count].name = malloc(strlen(name) + 1);
  if (l->items[l->count].name == NULL)
    return -1;
  strcpy(l->items[l->count].name, name);
  l->count++;
  return 0;
}

static herr_t list_link(hid_t group, const char *name, const H5L_info_t *info,
                        void *data)
{
  (void)group;
  (void)info;
  if (add_member(data, name, H5IN_LINK) != 0) {
    ((member_list *)data)->failed = 1;
    return -1;
  }
  return 0;
}

static herr_t list_attr(hid_t loc, const char *name, const H5A_info_t *info,
                        void *data)
{
  (void)loc;
  (void)info;
  if (add_member(data, name, H5IN_ATTRIBUTE) != 0) {
    ((member_list *)data)->failed = 1;
    return -1;
  }
  return 0;
}

/* Fills in what a member is: kind, type class, type size, shape. */
static int describe_member(h5in_file *f, hid_t group, const char *path,
                           h5in_member *m)
{
  hid_t id, type = -1, space = -1;
  hsize_t dims[H5S_MAX_RANK];
  int rank = 0, k;
  if (m->kind == H5IN_ATTRIBUTE) {
    if ((id = H5Aopen(group, m->name, H5P_DEFAULT)) < 0) {
      fail_hdf5(f, "opening the attribute", path);
      return -1;
    }
    type = H5Aget_type(id);
    space = H5Aget_space(id);
    H5Aclose(id);
  } else {
    if ((id = H5Oopen(group, m->name, H5P_DEFAULT)) < 0) {
      fail_hdf5(f, "opening", path);
      return -1;
    }
    switch (H5Iget_type(id)) {
    case H5I_GROUP:
      m->kind = H5IN_GROUP;
      H5Oclose(id);
      return 0;
    case H5I_DATASET:
      m->kind = H5IN_DATASET;
      type = H5Dget_type(id);
      space = H5Dget_space(id);
      break;
    default:
      fail(f, "%s is not a group or dataset", path);
      H5Oclose(id);
      return -1;
    }
    H5Oclose(id);
  }
  if (type < 0 || space < 0) {
    fail_hdf5(f, "reading the type and shape of", path);
    if (type >= 0)
      H5Tclose(type);
    if (space >= 0)
      H5Sclose(space);
    return -1;
  }
  m->type_class = H5Tget_class(type);
  m->type_size = H5Tget_size(type);
  if (H5Sget_simple_extent_type(space) == H5S_SIMPLE)
    rank = H5Sget_simple_extent_dims(space, dims, NULL);
  m->rank = rank < 0 ? 0 : rank;
  m->cols = 1;
  for (k = 1; k < rank; k++)
    m->cols *= (size_t)dims[k];
  H5Tclose(type);
  H5Sclose(space);
  return 0;
}

int h5in_members(h5in_file *f, const char *group, h5in_member **members,
                 size_t *count)
{
  hid_t g = open_object(f, group, "group", H5I_GROUP, NULL);
  member_list l = { NULL, 0, 0, 0 };
  hsize_t at = 0;
  size_t k;
  char path[PATH_SIZE];
  int failed;
  *members = NULL;
  *count = 0;
  if (g < 0)
    return -1;
  failed = H5Aiterate2(g, H5_INDEX_NAME, H5_ITER_INC, &at, list_attr, &l) < 0;
  at = 0;
  failed = failed ||
           H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, &at, list_link, &l) < 0;
  if (failed)
    l.failed ? fail(f, "out of memory listing group %s", group)
             : fail_hdf5(f, "listing group", group);
  for (k = 0; !failed && k < l.count; k++) {
    snprintf(path, sizeof path, "%s%s%s", group, strcmp(group, "/") ? "/" : "",
             l.items[k].name);
    failed = describe_member(f, g, path, &l.items[k]) != 0;
  }
  H5Oclose(g);
  if (failed) {
    h5in_members_free(l.items, l.count);
    return -1;
  }
  *members = l.items;
  *count = l.count;
  return 0;
}

void h5in_members_free(h5in_member *members, size_t count)
{
  size_t k;
  if (members == NULL)
    return;
  for (k = 0; k < count; k++)
    free(members[k].name);
  free(members);
}

/* ------------------------------------------------------------------ */
/* Datasets                                                            */
/* ------------------------------------------------------------------ */

/*
 * Checks dataset `name`: its class, rank (1 if cols = 1, else 2 with cols
 * columns) and, if expect_rows is given, its number of rows.  Returns 0
 * with its file type in *type (H5Tclose) and rows in *rows, the dataset
 * itself closed again, or -1 with the message written.
 */
static int check_dataset(h5in_file *f, const char *name, H5T_class_t want,
                         size_t cols, const size_t *expect_rows, hid_t *type,
                         size_t *rows)
{
  hid_t set = open_object(f, name, "dataset", H5I_DATASET, NULL), space;
  hsize_t dims[H5S_MAX_RANK];
  int rank = -1, want_rank = cols == 1 ? 1 : 2, k;
  H5S_class_t shape = H5S_NO_CLASS;
  H5T_class_t got;

  *type = -1;
  if (set < 0)
    return -1;
  if ((*type = H5Dget_type(set)) < 0) {
    fail_hdf5(f, "reading the type of dataset", name);
    H5Dclose(set);
    return -1;
  }
  got = H5Tget_class(*type);
  if (got != want) {
    fail(f, "dataset %s holds %s; expected %s", name, class_name(got),
         class_name(want));
    goto refuse;
  }
  if ((space = H5Dget_space(set)) < 0) {
    fail_hdf5(f, "reading the shape of dataset", name);
    goto refuse;
  }
  shape = H5Sget_simple_extent_type(space);
  if (shape == H5S_SIMPLE)
    rank = H5Sget_simple_extent_dims(space, dims, NULL);
  H5Sclose(space);
  if (shape == H5S_SCALAR) {
    fail(f, "dataset %s is a single value; expected %s", name,
         cols == 1 ? "a 1-D array" : "a 2-D array");
    goto refuse;
  }
  if (shape != H5S_SIMPLE || rank < 0) {
    fail(f, "dataset %s has no values (null dataspace); expected %s", name,
         cols == 1 ? "a 1-D array" : "a 2-D array");
    goto refuse;
  }
  if (rank != want_rank || (rank == 2 && dims[1] != cols)) {
    char text[128] = "";
    size_t used = 0;
    for (k = 0; k < rank && used < sizeof text; k++)
      used += (size_t)snprintf(text + used, sizeof text - used, "%s%llu",
                               k ? " x " : "", (unsigned long long)dims[k]);
    if (cols == 1)
      fail(f, "dataset %s has shape %s; expected a 1-D array", name, text);
    else
      fail(f, "dataset %s has shape %s; expected n x %lu", name, text,
           (unsigned long)cols);
    goto refuse;
  }
  /* Room for rows x cols values of 8 bytes, plus one, in a size_t. */
  if (dims[0] > (hsize_t)((SIZE_MAX / 8 - 1) / cols)) {
    fail(f, "dataset %s has %llu rows: too many to hold in memory", name,
         (unsigned long long)dims[0]);
    goto refuse;
  }
  if (expect_rows && dims[0] != (hsize_t)*expect_rows) {
    fail(f, "dataset %s has %llu rows; expected %lu, as many as the datasets "
         "that go with it", name, (unsigned long long)dims[0],
         (unsigned long)*expect_rows);
    goto refuse;
  }
  *rows = (size_t)dims[0];
  H5Dclose(set);
  return 0;

refuse:
  H5Tclose(*type);
  *type = -1;
  H5Dclose(set);
  return -1;
}

int h5in_doubles(h5in_file *f, const char *name, size_t cols,
                 const size_t *expect_rows, size_t *rows, double **data)
{
  hid_t type;
  size_t n;
  double *buf;
  lt_call c;
  int failed = 0;
  if (cols == 0) {
    fail(f, "dataset %s: asked for 0 columns", name);
    return -1;
  }
  if (check_dataset(f, name, H5T_FLOAT, cols, expect_rows, &type, &n) != 0)
    return -1;
  H5Tclose(type);
  buf = malloc((n * cols + 1) * sizeof *buf);
  if (buf == NULL) {
    fail(f, "out of memory reading dataset %s (%lu values)", name,
         (unsigned long)(n * cols));
    return -1;
  }
  if (n > 0) {
    lt_begin(&c);
    failed = H5LTread_dataset_double(f->id, name, buf) < 0;
    lt_end(&c);
  }
  if (failed) {
    fail_lt(f, &c, "reading dataset", name);
    free(buf);
    return -1;
  }
  *rows = n;
  *data = buf;
  return 0;
}

int h5in_u64s(h5in_file *f, const char *name, const size_t *expect_rows,
              size_t *rows, unsigned long long **data)
{
  hid_t type;
  size_t n, k, size;
  H5T_sign_t sign;
  unsigned long long *buf;
  lt_call c;
  int failed = 0;

  if (check_dataset(f, name, H5T_INTEGER, 1, expect_rows, &type, rows) != 0)
    return -1;
  n = *rows;
  size = H5Tget_size(type);
  sign = H5Tget_sign(type);
  H5Tclose(type);
  if (size == 0 || size > 8 || sign == H5T_SGN_ERROR) {
    fail(f, "dataset %s holds integers of %lu bytes; expected at most 64 bits",
         name, (unsigned long)size);
    return -1;
  }
  /* long long and unsigned long long have the same size (C99 6.2.5), so
     a signed dataset is read as long long into the same buffer, checked
     and reinterpreted value by value. */
  buf = malloc((n + 1) * sizeof *buf);
  if (buf == NULL) {
    fail(f, "out of memory reading dataset %s (%lu values)", name,
         (unsigned long)n);
    return -1;
  }
  if (n > 0 && sign == H5T_SGN_NONE) {
    lt_begin(&c);
    failed = H5LTread_dataset(f->id, name, H5T_NATIVE_ULLONG, buf) < 0;
    lt_end(&c);
    if (failed)
      fail_lt(f, &c, "reading dataset", name);
  } else if (n > 0) {
    long long *s = (long long *)(void *)buf;
    lt_begin(&c);
    failed = H5LTread_dataset(f->id, name, H5T_NATIVE_LLONG, s) < 0;
    lt_end(&c);
    if (failed)
      fail_lt(f, &c, "reading dataset", name);
    for (k = 0; !failed && k < n; k++) {
      long long v = s[k];
      if (v < 0) {
        fail(f, "dataset %s[%lu] = %lld is negative; expected an index >= 0",
             name, (unsigned long)k, v);
        failed = 1;
      } else {
        buf[k] = (unsigned long long)v;
      }
    }
  }
  if (failed) {
    free(buf);
    return -1;
  }
  *data = buf;
  return 0;
}

/* ------------------------------------------------------------------ */
/* A child process as a guard against crashes inside HDF5             */
/* ------------------------------------------------------------------ */

int h5in_run_isolated(const char *path, int (*work)(void *arg), void *arg)
{
  pid_t child, got;
  int wstatus, fds[2], piped;

  /* Nothing buffered may be written twice, once by each process. */
  fflush(stdout);
  fflush(stderr);
  /* The child's messages come back through a pipe and are written here,
     on this process's stderr: whoever reads this process's messages
     (a terminal, or a program that has replaced stderr, as the fuzz
     targets do) sees them.  Without a pipe the child writes directly. */
  piped = pipe(fds) == 0;
  child = fork();
  if (child < 0) {
    if (piped) {
      close(fds[0]);
      close(fds[1]);
    }
    return 0;
  }
  if (child == 0) {
    int status;
    if (piped) {
      FILE *back;
      close(fds[0]);
      back = fdopen(fds[1], "w");
      if (back != NULL)
        stderr = back;   /* glibc lets stderr be assigned */
    }
    status = work(arg);
    fflush(stderr);
    /* _exit(): the parent's atexit handlers (HDF5 registers one) are
       not the child's to run. */
    _exit(status == 0 ? 0 : 1);
  }
  if (piped) {
    char chunk[4096];
    ssize_t n;
    close(fds[1]);
    /* Until the child's end closes (it exits, or dies). */
    while ((n = read(fds[0], chunk, sizeof chunk)) != 0) {
      if (n < 0) {
        if (errno == EINTR)
          continue;
        break;
      }
      fwrite(chunk, 1, (size_t)n, stderr);
    }
    close(fds[0]);
  }
  do
    got = waitpid(child, &wstatus, 0);
  while (got < 0 && errno == EINTR);
  if (got < 0)
    return 0;
  if (WIFEXITED(wstatus))
    return WEXITSTATUS(wstatus) == 0 ? 0 : CLI_EXIT_FAILURE;
  if (WIFSIGNALED(wstatus)) {
    cli_error("'%s': reading it crashed the HDF5 library (%s): the file is "
              "damaged", path, strsignal(WTERMSIG(wstatus)));
    return CLI_EXIT_FAILURE;
  }
  return CLI_EXIT_FAILURE;
}
