/*
 * error_priv.h -- how the library's files fill in an adem_error (error.c);
 * not installed.
 *
 * Every set-up function that validates its input reports through these,
 * so that each message has the form adem/error.h promises.  A check of one
 * parameter's rule calls adem_error_range() or adem_error_set_field(),
 * which name the parameter at fault (err->field), the rule it broke
 * (err->rule) and what the rule allows (err->allowed) as the check states
 * them; adem_error_set() names none.  err may always be NULL.
 */
#ifndef ADEM_ERROR_PRIV_H
#define ADEM_ERROR_PRIV_H

#include "adem/error.h"

#if defined(__GNUC__)
#define ADEM_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define ADEM_PRINTF(fmt, args)
#endif

/*
 * A failure that is no one parameter's rule (a NULL pointer, memory,
 * parameters that contradict each other, a damaged file): writes the
 * formatted message into *err (if err is not NULL), with err->field and
 * err->allowed "" and err->rule ADEM_RULE_NONE, and returns status.
 */
adem_status adem_error_set(adem_error *err, adem_status status,
                           const char *format, ...) ADEM_PRINTF(3, 4);

/*
 * A parameter that broke its rule, for a value that is not a double or a
 * rule worded otherwise than "is out of range": the message is format's
 * text, ": " and allowed ("wall = 2 is out of range" and "it must be 0 (no
 * substrate) or 1"; "x[3] = nan is not finite" and "particle coordinates
 * must be finite"), where format starts with "<field> = <value>".  field,
 * rule and allowed (the rule in words, not a format) are copied into err.
 * Returns ADEM_EINVAL.
 */
adem_status adem_error_set_field(adem_error *err, const char *field,
                                 adem_rule rule, const char *allowed,
                                 const char *format, ...) ADEM_PRINTF(5, 6);

/*
 * A double parameter out of its range: the message "<object>.<field> =
 * <value> is out of range: <allowed>" (object may be NULL: "<field> =
 * ..."), with err->field, err->rule and err->allowed set; allowed is a
 * printf format ("%s must be %s").  Returns ADEM_EINVAL.
 */
adem_status adem_error_range(adem_error *err, const char *object,
                             const char *field, double value, adem_rule rule,
                             const char *allowed, ...) ADEM_PRINTF(6, 7);

/* Marks *err (if not NULL) as success with an empty message; returns ADEM_OK. */
adem_status adem_error_clear(adem_error *err);

#endif /* ADEM_ERROR_PRIV_H */
