/*
 * adem/error.h -- status codes and error messages.
 *
 * Every adem function that can fail returns an adem_status.  Functions
 * that validate input also take an optional `adem_error *` into which
 * they write a sentence naming the offending parameter, its value and the
 * allowed range, e.g.
 *
 *     material.nu = 0.7 is out of range: the Poisson ratio must be in (-1, 0.5)
 *
 * and, when one parameter broke its rule, the parameter, the rule and the
 * rule in words again in fields of their own (adem_error below), so that
 * a caller never has to read the sentence to learn what failed.
 *
 * Passing NULL for the `adem_error *` is always allowed: the status is
 * still returned, the message is simply not written.
 *
 * The library never prints and never calls exit(); reporting is the
 * caller's job (the tools print err.message on stderr).
 */
#ifndef ADEM_ERROR_H
#define ADEM_ERROR_H

#include "adem/export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* [doc:status] */
/* Status codes.  ADEM_OK is zero so that `if (status)` reads "if it failed". */
typedef enum adem_status {
  ADEM_OK = 0,      /* success */
  ADEM_EINVAL,      /* a parameter is invalid (NaN, out of range, inconsistent) */
  ADEM_EDOM,        /* an argument is outside the domain of a function */
  ADEM_ENOMEM,      /* an allocation failed */
  ADEM_EIO,         /* a file could not be read or written */
  ADEM_EFORMAT,     /* a file was read but its content is not what adem expects */
  ADEM_EUNSTABLE    /* the simulation went unstable (NaN, runaway overlap or speed) */
} adem_status;

/* Room for one message; long enough for a key, a value and a range. */
#define ADEM_ERROR_MESSAGE_SIZE 256
/* Room for the name of the parameter at fault and for its rule in words. */
#define ADEM_ERROR_FIELD_SIZE 64
#define ADEM_ERROR_ALLOWED_SIZE 192

/* Which rule a parameter broke (adem_error.rule). */
typedef enum adem_rule {
  ADEM_RULE_NONE = 0,        /* no parameter's rule: another kind of failure */
  ADEM_RULE_POSITIVE,        /* > 0 and finite */
  ADEM_RULE_NONNEGATIVE,     /* >= 0 and finite */
  ADEM_RULE_FINITE,          /* finite */
  ADEM_RULE_POISSON,         /* in (-1, 0.5) */
  ADEM_RULE_UNIT_OPEN,       /* in (0, 1) */
  ADEM_RULE_UNIT_HALF_OPEN,  /* in (0, 1] */
  ADEM_RULE_CHOICE,          /* one of a list of named values */
  ADEM_RULE_RANGE            /* another range, stated in adem_error.allowed */
} adem_rule;

/*
 * The detailed outcome of a failed call: the status again and a message;
 * for a parameter that broke a rule also its name, the rule, and what the
 * rule allows in words, so that a caller can say it in its own terms
 * ("--nu: '0.7' is out of range: the Poisson ratio must be in (-1, 0.5)")
 * without reading the message.  The message of such a failure starts with
 * "<field> = <value>" and ends with ": <allowed>".  A failure that is no
 * one parameter's rule (a NULL pointer, memory, parameters that contradict
 * each other, a file) leaves field and allowed "" and rule ADEM_RULE_NONE.
 */
typedef struct adem_error {
  adem_status status;                     /* same value the function returned */
  char message[ADEM_ERROR_MESSAGE_SIZE];  /* NUL-terminated, no trailing newline */
  char field[ADEM_ERROR_FIELD_SIZE];      /* the parameter at fault as the
                                             message names it: "material.nu",
                                             "gravity", "r[12]"; "" if none */
  adem_rule rule;                         /* the rule it broke; ADEM_RULE_NONE
                                             if field is "" */
  char allowed[ADEM_ERROR_ALLOWED_SIZE];  /* what the rule allows, as the
                                             message ends: "the Poisson ratio
                                             must be in (-1, 0.5)"; "" if the
                                             message states no rule */
} adem_error;
/* [/doc:status] */

/*
 * A short, static, English description of a status code ("invalid
 * parameter", ...).  Never returns NULL; unknown codes give "unknown
 * status".  The string must not be freed.
 */
ADEM_API const char *adem_strerror(adem_status status);

#ifdef __cplusplus
}
#endif

#endif /* ADEM_ERROR_H */
