/*
 * test_slow.c -- the acceptance tests of doc/model.md §10 on full N = 1000
 * depositions (minutes each; the 'slow' suite, which CI runs but
 * ./test.sh does not).
 *
 *   test_slow table_s2   (1) L = 20 r_p and L = 40 r_p (one seed each)
 *                            agree within the seed-to-seed scatter that
 *                            bench/table_s2.sh measured: registered as
 *                            expected to fail (see SCATTER_PHI below);
 *   test_slow u0_10      (2) U0 = 10 m/s gives phi = 0.575 +- 0.02;
 *   test_slow sleep      (4) sleeping (sleep = 1) against exact stepping at
 *                            U0 = 10 m/s, seeds 1-3: the means of phi and
 *                            Z agree within two combined standard errors
 *                            and within 0.005 and 0.05 (doc chapter 7; the
 *                            full study, 5-10 seeds per condition, is
 *                            bench/sleep_equivalence_w30*.sweep);
 *   test_slow absolute   (3) the absolute Table S2 band, phi = 0.149 +-
 *                            0.015 and Z = 2.21 +- 0.15, at L = 20 r_p:
 *                            registered as expected to fail (doc/model.md
 *                            10: a known discrepancy); it prints the
 *                            measured values.  If it ever passes, meson
 *                            reports an unexpected pass and the marking
 *                            must go.
 *
 * Mode (1) leaves its L = 20 r_p measurement in slow_table_s2_L20.txt in
 * the working directory; mode (3) reuses it when present instead of
 * running the same deposition again.  Likewise mode (2) leaves its
 * measurement in slow_u0_10.txt, which mode (4) reuses as its exact seed 1.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <adem/adem.h>

#include "testutil.h"

/*
 * Seed-to-seed scatter of phi and Z (sample standard deviation over the
 * seeds), measured by bench/table_s2.sh (README, "Table S2 as adem
 * measures it"): L = 20 r_p gave 0.0022 and 0.034, L = 40 r_p 0.0059 and
 * 0.086 (3 seeds each); the larger of the two is used for both.
 *
 * Measured with these, test (1) FAILS, and is registered as expected to
 * fail: with N = 1000 the L = 40 r_p bed is only about 10 r_p tall, so
 * the default slab (4 r_p to the 0.9 quantile of the centre heights,
 * doc/model.md §9) reaches into its loose top, and phi comes out 0.209
 * against 0.246 at L = 20 r_p, Z 2.42 against 2.67 (3 seeds each).  phi(z) of the two beds agrees
 * below that top (about 0.24 between 2 and 8 um; adem-analyze
 * --profile-csv).  See the README.
 */
#define SCATTER_PHI 0.0059
#define SCATTER_Z 0.086

typedef struct {
  double phi, Z;
} measure;

static measure deposit_mode(double L, unsigned long seed, double U0, int sleep)
{
  adem_world_def w = adem_world_def_default();
  adem_deposit_def d = adem_deposit_def_default();
  adem_deposit *dep;
  adem_error err;
  const adem_world *world;
  adem_world_view view;
  adem_world_contact *list;
  adem_packing_box box;
  adem_packing_slab slab;
  adem_packing_contacts contacts;
  adem_packing_coordination_stats zs;
  size_t *ci, *cj, n_c, k;
  measure m;

  w.L_x = w.L_y = L;
  w.U0 = d.U0 = U0;
  w.threads = sleep ? 1 : 2;   /* results do not depend on it; sleeping
                                 steps on one thread */
  w.sleep = sleep;
  d.seed = seed;
  dep = adem_deposit_alloc(&w, &d, &err);
  ck_assert_msg(dep != NULL, "%s", err.message);
  while (adem_deposit_get_progress(dep).end == ADEM_DEPOSIT_RUNNING)
    ck_assert_int_eq(adem_deposit_advance(dep, 100000, &err), ADEM_OK);
  ck_assert_msg(adem_deposit_get_progress(dep).end != ADEM_DEPOSIT_TIME_LIMIT,
                "the bed never came to rest");

  world = adem_deposit_world_const(dep);
  view = adem_world_get_view(world);
  n_c = adem_world_get_contacts(world, NULL, 0);
  list = malloc((n_c + 1) * sizeof *list);
  ci = malloc((n_c + 1) * sizeof *ci);
  cj = malloc((n_c + 1) * sizeof *cj);
  adem_world_get_contacts(world, list, n_c);
  for (k = 0; k < n_c; k++) {
    ci[k] = list[k].i;
    cj[k] = list[k].j;
  }
  contacts.n_contacts = n_c;
  contacts.i = ci;
  contacts.j = cj;
  contacts.F_n = NULL;
  box.L_x = box.L_y = L;
  box.z_wall = 0;
  ck_assert_int_eq(adem_packing_default_slab(view.n, view.x[2], view.r, &box, d.r_p,
                                             NULL, &slab, &err), ADEM_OK);
  ck_assert_int_eq(adem_packing_slab_volume_fraction(view.n, view.x[2], view.r, &box,
                                                     &slab, &m.phi, &err), ADEM_OK);
  ck_assert_int_eq(adem_packing_coordination(view.n, view.x[2], &slab, &contacts, NULL,
                                             NULL, 0, &zs, &err), ADEM_OK);
  m.Z = zs.Z;
  free(list);
  free(ci);
  free(cj);
  adem_deposit_free(dep);
  printf("deposition L = %g m, seed %lu, U0 = %g m/s, sleep = %d: phi = %.4f, "
         "Z = %.3f\n", L, seed, U0, sleep, m.phi, m.Z);
  return m;
}

static measure deposit(double L, unsigned long seed, double U0)
{
  return deposit_mode(L, seed, U0, 0);
}

/* A measurement kept for another mode of this program, and read back. */
static void keep(const char *path, measure m)
{
  FILE *fp = fopen(path, "w");
  if (fp) {
    fprintf(fp, "%.17g %.17g\n", m.phi, m.Z);
    fclose(fp);
  }
}

static int kept(const char *path, measure *m)
{
  FILE *fp = fopen(path, "r");
  int ok = fp != NULL && fscanf(fp, "%lf %lf", &m->phi, &m->Z) == 2;
  if (fp)
    fclose(fp);
  return ok;
}

static const char *cache = "slow_table_s2_L20.txt";
static const char *cache_u0_10 = "slow_u0_10.txt";

START_TEST(test_table_s2_box_size)
{
  measure a = deposit(20e-6, 1, 0.5), b = deposit(40e-6, 1, 0.5);
  double tol_phi = 2.0 * sqrt(2.0) * SCATTER_PHI, tol_Z = 2.0 * sqrt(2.0) * SCATTER_Z;
  keep(cache, a);
  /* The difference of two independent seeds has std sqrt(2) sigma; two
     of those is the band. */
  ck_assert_msg(fabs(a.phi - b.phi) <= tol_phi,
                "phi(L=20) = %.4f, phi(L=40) = %.4f: differ by more than %.4f",
                a.phi, b.phi, tol_phi);
  ck_assert_msg(fabs(a.Z - b.Z) <= tol_Z,
                "Z(L=20) = %.3f, Z(L=40) = %.3f: differ by more than %.3f",
                a.Z, b.Z, tol_Z);
}
END_TEST

START_TEST(test_u0_10)
{
  measure m = deposit(20e-6, 1, 10.0);
  keep(cache_u0_10, m);
  ck_assert_msg(fabs(m.phi - 0.575) <= 0.02, "phi = %.4f at U0 = 10 m/s, SI: 0.575", m.phi);
}
END_TEST

/* Mean and standard error (sample deviation / sqrt(n)) of n values. */
static void mean_se(const double *v, int n, double *mean, double *se)
{
  double s = 0, q = 0;
  int k;
  for (k = 0; k < n; k++)
    s += v[k];
  *mean = s / n;
  for (k = 0; k < n; k++)
    q += (v[k] - *mean) * (v[k] - *mean);
  *se = sqrt(q / (n - 1) / n);
}

START_TEST(test_sleep_equivalence)
{
  enum { SEEDS = 3 };
  double phi[2][SEEDS], Z[2][SEEDS], m_phi[2], se_phi[2], m_Z[2], se_Z[2], d, two_se;
  int mode, k;
  for (mode = 0; mode < 2; mode++)
    for (k = 0; k < SEEDS; k++) {
      measure m;
      if (mode == 0 && k == 0 && kept(cache_u0_10, &m))
        printf("exact seed 1 measured by 'test_slow u0_10': phi = %.4f, Z = %.3f\n",
               m.phi, m.Z);
      else
        m = deposit_mode(20e-6, (unsigned long)k + 1, 10.0, mode);
      phi[mode][k] = m.phi;
      Z[mode][k] = m.Z;
    }
  for (mode = 0; mode < 2; mode++) {
    mean_se(phi[mode], SEEDS, &m_phi[mode], &se_phi[mode]);
    mean_se(Z[mode], SEEDS, &m_Z[mode], &se_Z[mode]);
  }
  printf("U0 = 10 m/s, seeds 1-3: phi %.4f +- %.4f exact, %.4f +- %.4f sleeping; "
         "Z %.3f +- %.3f exact, %.3f +- %.3f sleeping\n", m_phi[0], se_phi[0], m_phi[1],
         se_phi[1], m_Z[0], se_Z[0], m_Z[1], se_Z[1]);
  d = m_phi[1] - m_phi[0];
  two_se = 2 * sqrt(se_phi[0] * se_phi[0] + se_phi[1] * se_phi[1]);
  ck_assert_msg(fabs(d) <= two_se && fabs(d) <= 0.005,
                "phi: sleeping - exact = %+.4f, two combined se %.4f, tolerance 0.005",
                d, two_se);
  d = m_Z[1] - m_Z[0];
  two_se = 2 * sqrt(se_Z[0] * se_Z[0] + se_Z[1] * se_Z[1]);
  ck_assert_msg(fabs(d) <= two_se && fabs(d) <= 0.05,
                "Z: sleeping - exact = %+.3f, two combined se %.3f, tolerance 0.05",
                d, two_se);
}
END_TEST

START_TEST(test_absolute_table_s2)
{
  measure m;
  if (!kept(cache, &m))
    m = deposit(20e-6, 1, 0.5);
  else
    printf("L = 20 r_p measured by 'test_slow table_s2': phi = %.4f, Z = %.3f\n",
           m.phi, m.Z);
  printf("Table S2 (SI): phi = 0.149, Z = 2.21; adem: phi = %.4f, Z = %.3f\n",
         m.phi, m.Z);
  ck_assert_msg(fabs(m.phi - 0.149) <= 0.015 && fabs(m.Z - 2.21) <= 0.15,
                "outside the Table S2 band (expected, doc/model.md §10): phi = %.4f "
                "(0.149 +- 0.015), Z = %.3f (2.21 +- 0.15)", m.phi, m.Z);
}
END_TEST

int main(int argc, char **argv)
{
  Suite *s = suite_create("slow");
  TCase *tc = tcase_create(argc > 1 ? argv[1] : "none");
  SRunner *runner;
  int failed;
  tcase_set_timeout(tc, 3600);
  if (argc > 1 && strcmp(argv[1], "table_s2") == 0)
    tcase_add_test(tc, test_table_s2_box_size);
  else if (argc > 1 && strcmp(argv[1], "u0_10") == 0)
    tcase_add_test(tc, test_u0_10);
  else if (argc > 1 && strcmp(argv[1], "absolute") == 0)
    tcase_add_test(tc, test_absolute_table_s2);
  else if (argc > 1 && strcmp(argv[1], "sleep") == 0)
    tcase_add_test(tc, test_sleep_equivalence);
  else {
    fprintf(stderr, "usage: %s table_s2|u0_10|sleep|absolute\n", argv[0]);
    return 2;
  }
  suite_add_tcase(s, tc);
  runner = srunner_create(s);
  /* In its own process Check sends a test's duration back packed into 32
     bits of microseconds, and a test that ran longer than 35.8 minutes
     (these, on a loaded machine) then ends in an error instead of its
     verdict; run in this process, nothing is packed.  Meson's timeout
     (tests/meson.build) still bounds the run. */
  srunner_set_fork_status(runner, CK_NOFORK);
  {
    /* The expected failures stay out of Check's summary lines (CI adds
       those up); meson counts them as "Expected Fail". */
    int expected_to_fail = strcmp(argv[1], "absolute") == 0 ||
                           strcmp(argv[1], "table_s2") == 0;
    srunner_run_all(runner, expected_to_fail ? CK_SILENT : CK_VERBOSE);
    if (expected_to_fail)
      printf("%s: %s (registered as expected to fail; see test_slow.c)\n", argv[1],
             srunner_ntests_failed(runner) ? "failed, as measured before"
                                           : "PASSED - remove the should_fail marking");
  }
  failed = srunner_ntests_failed(runner);
  srunner_free(runner);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
