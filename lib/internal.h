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

/*
 * ADEM_FLATTEN on a hot loop asks the compiler to inline every call in it,
 * recursively, including calls into the other files of the library when
 * it is built with link-time optimisation (meson's b_lto, on by default).
 * The contact loop then runs the pure laws of jkr.c, friction.c and
 * rolling.c as one straight piece of code: no calls, no output structs in
 * memory, and the laws' diagnostics that the loop does not read are never
 * computed.  Measured on the settled Table S2 packing (bench/steps.sh):
 * 347 -> 248 ns per particle-step.  Without the attribute the results are
 * the same, only slower.
 */
#if defined(__GNUC__)
#define ADEM_FLATTEN __attribute__((flatten))
#else
#define ADEM_FLATTEN
#endif

/* Writes a formatted message into *err (if err is not NULL) and returns status. */
adem_status adem_error_set(adem_error *err, adem_status status,
                           const char *format, ...) ADEM_PRINTF(3, 4);

/* Marks *err (if not NULL) as success with an empty message; returns ADEM_OK. */
adem_status adem_error_clear(adem_error *err);

#endif /* ADEM_INTERNAL_H */
