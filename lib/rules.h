/*
 * rules.h -- the rules a scalar parameter can be held to (adem_rule,
 * adem/error.h), tested and worded in one place; not installed.
 *
 * Every validation in the library tests a double against one of these
 * and, if it fails, reports the rule's words through adem_error_range()
 * (error_priv.h).  Each test is written so that NaN fails it.  A struct of
 * doubles is checked against a table of its fields with rules_check():
 *
 *     static const rule_field model_rules[] = {
 *       { "w", offsetof(adem_model, w), ADEM_RULE_NONNEGATIVE,
 *         "the work of adhesion (J/m^2)" }, ...
 *     };
 *     rules_check(model, model_rules, 4, "model", err);
 *
 * gives "model.w = -1 is out of range: the work of adhesion (J/m^2) must
 * be >= 0 and finite".
 */
#ifndef ADEM_RULES_H
#define ADEM_RULES_H

#include <math.h>
#include <stddef.h>

#include "adem/error.h"

/* Does v keep rule?  0 for NaN under every rule, and for ADEM_RULE_NONE,
   CHOICE and RANGE, which are no interval of the doubles. */
static inline int rule_holds(double v, adem_rule rule)
{
  switch (rule) {
  case ADEM_RULE_POSITIVE:       return v > 0 && v < INFINITY;
  case ADEM_RULE_NONNEGATIVE:    return v >= 0 && v < INFINITY;
  case ADEM_RULE_FINITE:         return v > -INFINITY && v < INFINITY;
  case ADEM_RULE_POISSON:        return v > -1 && v < 0.5;
  case ADEM_RULE_UNIT_OPEN:      return v > 0 && v < 1;
  case ADEM_RULE_UNIT_HALF_OPEN: return v > 0 && v <= 1;
  default:                       return 0;
  }
}

/* The interval of rule in words, to follow "must be": "> 0 and finite". */
static inline const char *rule_text(adem_rule rule)
{
  switch (rule) {
  case ADEM_RULE_POSITIVE:       return "> 0 and finite";
  case ADEM_RULE_NONNEGATIVE:    return ">= 0 and finite";
  case ADEM_RULE_FINITE:         return "finite";
  case ADEM_RULE_POISSON:        return "in (-1, 0.5)";
  case ADEM_RULE_UNIT_OPEN:      return "in (0, 1)";
  case ADEM_RULE_UNIT_HALF_OPEN: return "in (0, 1]";
  default:                       return "?";
  }
}

/* One double field of a struct and its rule. */
typedef struct rule_field {
  const char *field;     /* its name, as in the struct and the config file */
  size_t offset;         /* offsetof the double in the struct */
  adem_rule rule;
  const char *meaning;   /* what the field is, with its unit */
} rule_field;

/*
 * Checks the double fields of *object in table order: the first that
 * breaks its rule is reported as "<object_name>.<field> = <value> is out
 * of range: <meaning> must be <rule_text>" (object_name may be NULL) and
 * ADEM_EINVAL returned; ADEM_OK with *err cleared if all hold (error.c).
 */
adem_status rules_check(const void *object, const rule_field *rules,
                        size_t n_rules, const char *object_name,
                        adem_error *err);

#endif /* ADEM_RULES_H */
