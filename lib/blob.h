/*
 * blob.h -- a growable byte buffer and a bounds-checked reader, for the
 * checkpoint format (deposit.c, world.c); not installed.
 *
 * A checkpoint stores the exact bytes of the state (doubles bit for bit),
 * so that a resumed run continues exactly as the uninterrupted one would.
 * The reader never reads past the end: a truncated or corrupt checkpoint
 * fails cleanly (blob_get returns 0 and sets failed).
 */
#ifndef ADEM_BLOB_H
#define ADEM_BLOB_H

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  unsigned char *data;
  size_t size, cap;
  int failed;             /* an allocation failed; data is then incomplete */
} blob_writer;

static inline void blob_put(blob_writer *b, const void *p, size_t n)
{
  if (b->failed)
    return;
  if (b->size + n > b->cap) {
    size_t cap = b->cap ? b->cap : 4096;
    unsigned char *q;
    while (cap < b->size + n)
      cap *= 2;
    q = realloc(b->data, cap);
    if (q == NULL) {
      b->failed = 1;
      return;
    }
    b->data = q;
    b->cap = cap;
  }
  if (n > 0)
    memcpy(b->data + b->size, p, n);
  b->size += n;
}

typedef struct {
  const unsigned char *data;
  size_t size, pos;
  int failed;             /* a read ran past the end */
} blob_reader;

/* Copies n bytes into p; returns 1, or 0 (and sets failed) past the end. */
static inline int blob_get(blob_reader *b, void *p, size_t n)
{
  if (b->failed || n > b->size - b->pos) {
    b->failed = 1;
    return 0;
  }
  if (n > 0)
    memcpy(p, b->data + b->pos, n);
  b->pos += n;
  return 1;
}

#endif /* ADEM_BLOB_H */
