/*
 * blocked_state.c -- prints, for a table of small depositions, a digest of
 * the complete final state (adem_deposit_save(): every particle, force,
 * contact history and dissipation counter, byte for byte) and the energy
 * balance in hexadecimal floating point.  tests/test_blocked.sh builds it
 * twice, against the library and against the library compiled with
 * -DADEM_NO_BLOCKS (one contact at a time), and wants the same lines.
 *
 * The cases take every branch of the laws between them: snap-in and
 * break-off under both break rules, sliding, rolling and twisting slip,
 * impacts deep enough for the one-contact path (U0 = 8 m/s), Hertz pairs
 * (all on the one-contact path), one and two threads.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include <adem/adem.h>

typedef struct {
  const char *name;
  unsigned long seed;
  size_t N;
  double U0, w, E, mu_f, theta_crit, alpha_n, time_limit, rest_window;
  adem_break_rule rule;
  int threads;
} state_case;

static const state_case cases[] = {
  /* name            seed  N   U0   w     E     mu_f theta  alpha t_lim  rest  rule threads */
  { "default",         7, 60, 0.5, 0.03, 1e8,  0.3, 0.01,  0.4,  0,    0,    ADEM_BREAK_DISPLACEMENT, 1 },
  { "fast, load rule", 3, 60, 8,   0.03, 1e8,  1,   0.05,  0.1,  0,    0,    ADEM_BREAK_LOAD, 1 },
  { "sticky, stiff",  11, 60, 0.5, 0.08, 3e8,  0.1, 0.005, 0.4,  0,    0,    ADEM_BREAK_DISPLACEMENT, 2 },
  { "Hertz pairs",     5, 40, 0.5, 0,    1e8,  0.3, 0.01,  0.9,  6e-4, 1e-5, ADEM_BREAK_DISPLACEMENT, 1 },
};

/* FNV-1a, 64 bits: a digest of the saved state. */
static uint64_t fnv1a(const unsigned char *p, size_t n)
{
  uint64_t h = 14695981039346656037ULL;
  size_t k;
  for (k = 0; k < n; k++)
    h = (h ^ p[k]) * 1099511628211ULL;
  return h;
}

static int run(const state_case *c)
{
  adem_world_def w = adem_world_def_default();
  adem_deposit_def d = adem_deposit_def_default();
  adem_deposit *dep;
  adem_error err;
  adem_world_energy e;
  void *data;
  size_t size;
  w.L_x = w.L_y = 10e-6;
  w.U0 = d.U0 = c->U0;
  w.model.w = c->w;
  w.material.E = w.wall_material.E = c->E;
  w.model.mu_f = c->mu_f;
  w.model.theta_crit = c->theta_crit;
  w.model.alpha_n = c->alpha_n;
  w.model.break_rule = c->rule;
  w.threads = c->threads;
  d.N = c->N;
  d.H = 25e-6;
  d.seed = c->seed;
  d.time_limit = c->time_limit;
  d.rest_window = c->rest_window;
  if ((dep = adem_deposit_alloc(&w, &d, &err)) == NULL) {
    fprintf(stderr, "%s: %s\n", c->name, err.message);
    return 1;
  }
  while (adem_deposit_get_progress(dep).end == ADEM_DEPOSIT_RUNNING)
    if (adem_deposit_advance(dep, 100000, &err)) {
      fprintf(stderr, "%s: %s\n", c->name, err.message);
      adem_deposit_free(dep);
      return 1;
    }
  if (adem_deposit_save(dep, &data, &size, &err)) {
    fprintf(stderr, "%s: %s\n", c->name, err.message);
    adem_deposit_free(dep);
    return 1;
  }
  e = adem_world_get_energy(adem_deposit_world_const(dep));
  printf("%s: %lu steps, state %zu bytes, digest %016llx\n", c->name,
         (unsigned long)adem_world_steps(adem_deposit_world_const(dep)),
         size, (unsigned long long)fnv1a(data, size));
  printf("  energy %a %a %a %a %a\n  dissipated %a %a %a %a %a\n",
         e.kinetic_trans, e.kinetic_rot, e.potential, e.elastic_normal,
         e.elastic_tangential, e.dissipated_damping, e.dissipated_sliding,
         e.dissipated_rolling, e.dissipated_twisting, e.dissipated_make_break);
  free(data);
  adem_deposit_free(dep);
  return 0;
}

int main(void)
{
  size_t k;
  int failed = 0;
  for (k = 0; k < sizeof cases / sizeof cases[0]; k++)
    failed |= run(&cases[k]);
  return failed;
}
