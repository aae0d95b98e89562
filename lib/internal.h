/*
 * internal.h -- helpers shared by the library's source files; not installed.
 */
#ifndef ADEM_INTERNAL_H
#define ADEM_INTERNAL_H

#include "adem/error.h"

#if defined(__GNUC__)
#define ADEM_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define ADEM_PRINTF(fmt, args)
#endif

/* Writes a formatted message into *err (if err is not NULL) and returns status. */
adem_status adem_error_set(adem_error *err, adem_status status,
                           const char *format, ...) ADEM_PRINTF(3, 4);

/* Marks *err (if not NULL) as success with an empty message; returns ADEM_OK. */
adem_status adem_error_clear(adem_error *err);

#endif /* ADEM_INTERNAL_H */
