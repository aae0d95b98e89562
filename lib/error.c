/*
 * error.c -- status strings and the one place where messages are written.
 *
 * Every validation in the library ends in one of the functions declared in
 * error_priv.h.  Each formats the message into the caller's adem_error, if
 * the caller gave one, and returns the status, so that a check reads
 *
 *     if (!(E > 0))
 *       return adem_error_range(err, "material", "E", E, ADEM_RULE_POSITIVE,
 *                               "Young's modulus (Pa) must be > 0 and finite");
 *
 * A check of one parameter's rule names the parameter, the rule and what
 * the rule allows in err->field, err->rule and err->allowed, each given by
 * the check itself: adem_error_range() for a double out of its range,
 * adem_error_set_field() for any other value or wording.  adem_error_set()
 * is for failures that are no one parameter's rule (a NULL pointer, memory,
 * parameters that contradict each other, a damaged file); it leaves field
 * and allowed empty and rule ADEM_RULE_NONE.  No function reads a message
 * back to learn what failed.
 *
 * This is GSL's "one gsl_error() choke point", without the global handler:
 * adem never prints and never aborts.
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "adem/error.h"
#include "error_priv.h"
#include "rules.h"

const char *adem_strerror(adem_status status)
{
  switch (status) {
  case ADEM_OK:      return "success";
  case ADEM_EINVAL:  return "invalid parameter";
  case ADEM_EDOM:    return "argument outside the domain of the function";
  case ADEM_ENOMEM:  return "out of memory";
  case ADEM_EIO:     return "input/output error";
  case ADEM_EFORMAT: return "file content not in the expected format";
  case ADEM_EUNSTABLE: return "the simulation went unstable";
  }
  return "unknown status";
}

/* Clears the parameter fields of *err: a failure of no parameter's rule. */
static void clear_field(adem_error *err)
{
  err->field[0] = '\0';
  err->rule = ADEM_RULE_NONE;
  err->allowed[0] = '\0';
}

/* The status and the message, and no field or rule yet. */
static void set_message(adem_error *err, adem_status status, const char *format,
                        va_list args)
{
  err->status = status;
  vsnprintf(err->message, sizeof err->message, format, args);
  clear_field(err);
}

adem_status adem_error_set(adem_error *err, adem_status status,
                           const char *format, ...)
{
  if (err != NULL) {
    va_list args;
    va_start(args, format);
    set_message(err, status, format, args);
    va_end(args);
  }
  return status;
}

adem_status adem_error_set_field(adem_error *err, const char *field,
                                 adem_rule rule, const char *allowed,
                                 const char *format, ...)
{
  if (err != NULL) {
    va_list args;
    size_t len;
    va_start(args, format);
    set_message(err, ADEM_EINVAL, format, args);
    va_end(args);
    /* The rule in words ends the message, from the caller's text: a long
       rule is cut only where the message's own room ends. */
    len = strlen(err->message);
    snprintf(err->message + len, sizeof err->message - len, ": %s", allowed);
    snprintf(err->field, sizeof err->field, "%s", field);
    err->rule = rule;
    snprintf(err->allowed, sizeof err->allowed, "%s", allowed);
  }
  return ADEM_EINVAL;
}

adem_status adem_error_range(adem_error *err, const char *object,
                             const char *field, double value, adem_rule rule,
                             const char *allowed, ...)
{
  if (err != NULL) {
    va_list args;
    err->status = ADEM_EINVAL;
    clear_field(err);
    if (object != NULL)
      snprintf(err->field, sizeof err->field, "%s.%s", object, field);
    else
      snprintf(err->field, sizeof err->field, "%s", field);
    err->rule = rule;
    va_start(args, allowed);
    vsnprintf(err->allowed, sizeof err->allowed, allowed, args);
    va_end(args);
    snprintf(err->message, sizeof err->message, "%s = %g is out of range: %s",
             err->field, value, err->allowed);
  }
  return ADEM_EINVAL;
}

adem_status adem_error_clear(adem_error *err)
{
  if (err != NULL) {
    err->status = ADEM_OK;
    err->message[0] = '\0';
    clear_field(err);
  }
  return ADEM_OK;
}

adem_status rules_check(const void *object, const rule_field *rules,
                        size_t n_rules, const char *object_name,
                        adem_error *err)
{
  size_t k;
  for (k = 0; k < n_rules; k++) {
    double v = *(const double *)((const char *)object + rules[k].offset);
    if (!rule_holds(v, rules[k].rule))
      return adem_error_range(err, object_name, rules[k].field, v,
                              rules[k].rule, "%s must be %s", rules[k].meaning,
                              rule_text(rules[k].rule));
  }
  return adem_error_clear(err);
}
