/*
 * test_sleep_lists.c -- sleeping's lists kept up to date incrementally
 * (lib/sleep.c, world_sleep_refresh()) equal the lists made anew from
 * every particle and slot (world_sleep_lists()), entry for entry.
 *
 * A small bed is deposited with sleeping on, one step at a time; after
 * each step the lists are brought up to date the way the next step does
 * it (only the particles that fell asleep or woke in the step are
 * corrected, with their slots and partners), copied, made anew and
 * compared.  The steps cover the landing of every sphere, so particles
 * fall asleep and wake in every combination, alone and in groups.  This
 * uses the library's private headers and links it statically
 * (tests/meson.build).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <adem/adem.h>

#include "testutil.h"
#include "world_impl.h"

static size_t *copy_list(const size_t *list, size_t n)
{
  size_t *c = malloc((n ? n : 1) * sizeof *c);
  ck_assert_ptr_nonnull(c);
  if (n > 0)   /* (an empty list may be NULL) */
    memcpy(c, list, n * sizeof *c);
  return c;
}

static void assert_same(const char *what, const size_t *a, size_t n_a,
                        const size_t *b, size_t n_b, size_t step)
{
  size_t k;
  ck_assert_msg(n_a == n_b, "step %lu: %s has %lu entries kept up to date, "
                "%lu made anew", (unsigned long)step, what, (unsigned long)n_a,
                (unsigned long)n_b);
  for (k = 0; k < n_a; k++)
    ck_assert_msg(a[k] == b[k], "step %lu: %s[%lu] is %lu kept up to date, "
                  "%lu made anew", (unsigned long)step, what, (unsigned long)k,
                  (unsigned long)a[k], (unsigned long)b[k]);
}

START_TEST(test_refresh_equals_made_anew)
{
  adem_world_def wd = adem_world_def_default();
  adem_deposit_def d = adem_deposit_def_default();
  adem_deposit *dep;
  adem_world *w;
  adem_error err;
  size_t step, flips = 0, incremental = 0;
  int done = 0;
  wd.sleep = 1;
  wd.threads = 1;
  d.N = 80;
  d.H = 25e-6;
  d.seed = 5;
  dep = adem_deposit_alloc(&wd, &d, &err);
  ck_assert_msg(dep != NULL, "%s", err.message);
  w = adem_deposit_world(dep);
  for (step = 0; !done && step < 1000000; step++) {
    size_t *awake, *boundary, *active, n_awake, n_boundary, n_active;
    ck_assert_msg(adem_deposit_advance(dep, 1, &err) == ADEM_OK, "%s", err.message);
    done = adem_deposit_get_progress(dep).end != ADEM_DEPOSIT_RUNNING;
    if (w->need_rebuild)
      continue;   /* the pair index is not current between releases */
    flips += w->n_flipped;
    incremental += !w->sleep_dirty && w->n_flipped > 0;
    ck_assert_int_eq(world_sleep_refresh(w), ADEM_OK);
    awake = copy_list(w->awake, n_awake = w->n_awake);
    boundary = copy_list(w->boundary, n_boundary = w->n_boundary);
    active = copy_list(w->active, n_active = w->n_active);
    ck_assert_int_eq(world_sleep_lists(w), ADEM_OK);
    assert_same("awake", awake, n_awake, w->awake, w->n_awake, step);
    assert_same("boundary", boundary, n_boundary, w->boundary, w->n_boundary, step);
    assert_same("active", active, n_active, w->active, w->n_active, step);
    free(awake);
    free(boundary);
    free(active);
  }
  ck_assert_msg(done, "the deposition did not end");
  /* the incremental path was taken, on many flips */
  ck_assert_msg(incremental > 100 && flips > 200, "%lu incremental refreshes of %lu flips "
                "in %lu steps (%lu asleep at the end, %lu wake-ups)",
                (unsigned long)incremental, (unsigned long)flips, (unsigned long)step,
                (unsigned long)adem_world_asleep(w), (unsigned long)adem_world_wakeups(w));
  adem_deposit_free(dep);
}
END_TEST

/*
 * How far a wake-up spreads (lib/sleep.c): a stack of three sleeping
 * spheres on the substrate, bottom (0), middle (1), top (2).  The top one
 * is woken by hand, so that the middle one has a pair with an awake
 * sphere and is tested every step.  A change of its force beyond the
 * threshold wakes the middle sphere alone; an event of one of its
 * contacts wakes it and the bottom sphere it touches.
 */
static void stack_asleep(adem_world **out)
{
  adem_world_def wd = adem_world_def_default();
  adem_world *w;
  adem_error err;
  const double r = 1e-6;
  double zero[3] = { 0, 0, 0 };
  int k;
  wd.sleep = 1;
  wd.threads = 1;
  w = adem_world_alloc(&wd, &err);
  ck_assert_msg(w != NULL, "%s", err.message);
  for (k = 0; k < 3; k++) {
    double x[3] = { 10e-6, 10e-6, r + k * (2 * r - 1e-9) };
    ck_assert_int_eq(adem_world_add(w, x, zero, NULL, r, &err), ADEM_OK);
  }
  for (k = 0; k < 80 && adem_world_asleep(w) < 3; k++)
    ck_assert_int_eq(adem_integrate_run(w, 1000, &err), ADEM_OK);
  ck_assert_uint_eq(adem_world_asleep(w), 3);
  ck_assert_uint_eq(adem_world_get_stats(w).contacts, 2);
  /* the top sphere awake, by hand; the lists made anew */
  w->sleep[2].asleep = 0;
  w->sleep[2].quiet_since = w->steps;
  w->n_asleep--;
  w->sleep_dirty = 1;
  ck_assert_int_eq(world_sleep_refresh(w), ADEM_OK);
  ck_assert_uint_eq(w->n_boundary, 1);
  ck_assert_uint_eq(w->boundary[0], 1);
  *out = w;
}

START_TEST(test_wake_spreads_on_events_only)
{
  adem_world *w;
  /* a force change: the middle sphere wakes, the bottom one sleeps on */
  stack_asleep(&w);
  w->sleep[1].F_ref[2] += 2 * sqrt(w->sleep_F2);
  world_sleep_update(w);
  ck_assert_msg(!w->sleep[1].asleep, "a force change did not wake the sphere");
  ck_assert_msg(w->sleep[0].asleep, "a force change woke the sphere's contact");
  adem_world_free(w);
  /* an event: both wake */
  stack_asleep(&w);
  w->sleep[1].event = 1;
  world_sleep_update(w);
  ck_assert_msg(!w->sleep[1].asleep, "an event did not wake the sphere");
  ck_assert_msg(!w->sleep[0].asleep, "an event did not wake the sphere's contact");
  adem_world_free(w);
  /* neither: nothing wakes */
  stack_asleep(&w);
  world_sleep_update(w);
  ck_assert(w->sleep[0].asleep && w->sleep[1].asleep);
  adem_world_free(w);
}
END_TEST

static Suite *sleep_lists_suite(void)
{
  Suite *s = suite_create("sleep_lists");
  TCase *tc = tcase_create("refresh");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_refresh_equals_made_anew);
  tcase_add_test(tc, test_wake_spreads_on_events_only);
  suite_add_tcase(s, tc);
  return s;
}

ADEM_TEST_MAIN(sleep_lists_suite)
