/*
 * params.c -- defaults and validation of material and model parameters.
 *
 * The defaults are doc/model.md §11.  Validation is written as one
 * table of rules per struct so that every rule, its message and its test
 * case line up; each rule states the allowed range in words that appear
 * verbatim in the error message.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include <gsl/gsl_poly.h>

#include "adem/params.h"
#include "error_priv.h"
#include "rules.h"

adem_material adem_material_default(void)
{
  adem_material m;
  m.E = 1e8;     /* Pa, [decided here] doc/model.md §11 */
  m.nu = 0.33;   /* [decided here] doc/model.md §11 */
  m.rho = 2500;  /* kg/m^3, Table S1 */
  return m;
}

adem_model adem_model_default(void)
{
  adem_model m;
  m.w = 0.030;          /* J/m^2, Table S1 */
  m.mu_f = 0.3;         /* SI text */
  m.theta_crit = 0.01;  /* SI text, 0.6-1.0 % */
  m.alpha_n = 0.4;      /* [decided here] doc/model.md §2 */
  m.break_rule = ADEM_BREAK_DISPLACEMENT;
  m.rolling_radius = ADEM_ROLLING_R_EFFECTIVE;   /* the SI */
  return m;
}

static const rule_field material_rules[] = {
  { "E",   offsetof(adem_material, E),   ADEM_RULE_POSITIVE, "Young's modulus (Pa)" },
  { "nu",  offsetof(adem_material, nu),  ADEM_RULE_POISSON,  "the Poisson ratio" },
  { "rho", offsetof(adem_material, rho), ADEM_RULE_POSITIVE, "the density (kg/m^3)" },
};

static const rule_field model_rules[] = {
  { "w",          offsetof(adem_model, w),          ADEM_RULE_NONNEGATIVE,
    "the work of adhesion (J/m^2)" },
  { "mu_f",       offsetof(adem_model, mu_f),       ADEM_RULE_NONNEGATIVE,
    "the sliding friction coefficient" },
  { "theta_crit", offsetof(adem_model, theta_crit), ADEM_RULE_UNIT_OPEN,
    "the critical rolling angle (rad)" },
  { "alpha_n",    offsetof(adem_model, alpha_n),    ADEM_RULE_NONNEGATIVE,
    "the normal damping coefficient" },
};

adem_status adem_material_validate(const adem_material *material,
                                   const char *name, adem_error *err)
{
  if (material == NULL)
    return adem_error_set(err, ADEM_EINVAL, "material is NULL");
  return rules_check(material, material_rules,
                     sizeof material_rules / sizeof material_rules[0],
                     name ? name : "material", err);
}

adem_status adem_model_validate(const adem_model *model, const char *name,
                                adem_error *err)
{
  adem_status status;
  if (model == NULL)
    return adem_error_set(err, ADEM_EINVAL, "model is NULL");
  if (name == NULL)
    name = "model";
  status = rules_check(model, model_rules,
                       sizeof model_rules / sizeof model_rules[0], name, err);
  if (status)
    return status;
  if (model->break_rule != ADEM_BREAK_DISPLACEMENT &&
      model->break_rule != ADEM_BREAK_LOAD) {
    char field[ADEM_ERROR_FIELD_SIZE];
    snprintf(field, sizeof field, "%s.break_rule", name);
    return adem_error_set_field(err, field, ADEM_RULE_CHOICE,
                                "it must be ADEM_BREAK_DISPLACEMENT (0) or "
                                "ADEM_BREAK_LOAD (1)",
                                "%s = %d is not a rule", field,
                                (int)model->break_rule);
  }
  if (model->rolling_radius != ADEM_ROLLING_R_EFFECTIVE &&
      model->rolling_radius != ADEM_ROLLING_R_SPHERE) {
    char field[ADEM_ERROR_FIELD_SIZE];
    snprintf(field, sizeof field, "%s.rolling_radius", name);
    return adem_error_set_field(err, field, ADEM_RULE_CHOICE,
                                "it must be ADEM_ROLLING_R_EFFECTIVE (0) or "
                                "ADEM_ROLLING_R_SPHERE (1)",
                                "%s = %d is not a choice", field,
                                (int)model->rolling_radius);
  }
  return ADEM_OK;
}

/* [doc:alpha-fit] */
adem_status adem_model_alpha_from_restitution(double e_n, double *alpha_n,
                                              adem_error *err)
{
  /* Marshall (2009), coefficients of e^0 ... e^6. */
  static const double c[7] = { 1.2728, -4.2783, 11.087, -22.348,
                               27.467, -18.022, 4.8218 };
  if (!(e_n > 0 && e_n <= 1))
    return adem_error_range(err, NULL, "e_n", e_n, ADEM_RULE_UNIT_HALF_OPEN,
                            "the restitution coefficient must be in (0, 1]");
  *alpha_n = gsl_poly_eval(c, 7, e_n);
  return adem_error_clear(err);
}
/* [/doc:alpha-fit] */
