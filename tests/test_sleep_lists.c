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
 *
 * The same file checks the two arrays the contact loop reads to sum a
 * particle as soon as its slots are evaluated (slot_start, low_partner:
 * lib/integrate.c) against their definitions, after every rebuild of a
 * small deposition without sleeping.
 */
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

/* A small bed of 80 spheres on one thread, sleeping on or off. */
static adem_deposit *small_bed(int sleep, unsigned long seed)
{
  adem_world_def wd = adem_world_def_default();
  adem_deposit_def d = adem_deposit_def_default();
  adem_deposit *dep;
  adem_error err;
  wd.sleep = sleep;
  wd.threads = 1;
  d.N = 80;
  d.H = 25e-6;
  d.seed = seed;
  dep = adem_deposit_alloc(&wd, &d, &err);
  ck_assert_msg(dep != NULL, "%s", err.message);
  return dep;
}

START_TEST(test_refresh_equals_made_anew)
{
  adem_deposit *dep = small_bed(1, 5);
  adem_world *w = adem_deposit_world(dep);
  adem_error err;
  size_t step, flips = 0, incremental = 0;
  int done = 0;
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

/* slot_start and low_partner of world w against their definitions, by
   brute force over the pair list; returns the pairs seen. */
static size_t check_pair_index(const adem_world *w, size_t rebuild)
{
  size_t p, k;
  for (p = 0; p <= w->n; p++) {
    size_t first = w->n_slots;   /* the first slot whose i >= p */
    for (k = 0; k < w->n_slots; k++)
      if (w->slots[k].i >= p) {
        first = k;
        break;
      }
    ck_assert_msg(w->slot_start[p] == first, "rebuild %lu: slot_start[%lu] = %lu, "
                  "the first slot with i >= %lu is %lu", (unsigned long)rebuild,
                  (unsigned long)p, (unsigned long)w->slot_start[p],
                  (unsigned long)p, (unsigned long)first);
  }
  for (p = 0; p < w->n; p++) {
    size_t low = p;
    for (k = 0; k < w->n_slots; k++) {
      if (w->slots[k].j == p && w->slots[k].i < low)
        low = w->slots[k].i;
      /* what the interleaved loop relies on: every slot of p lies
         below slot_start[p + 1] */
      if (w->slots[k].i == p || w->slots[k].j == p)
        ck_assert_msg(k < w->slot_start[p + 1], "rebuild %lu: slot %lu of particle "
                      "%lu is not below slot_start[%lu] = %lu", (unsigned long)rebuild,
                      (unsigned long)k, (unsigned long)p, (unsigned long)(p + 1),
                      (unsigned long)w->slot_start[p + 1]);
    }
    ck_assert_msg(w->low_partner[p] == low, "rebuild %lu: low_partner[%lu] = %lu, "
                  "its lowest partner is %lu", (unsigned long)rebuild, (unsigned long)p,
                  (unsigned long)w->low_partner[p], (unsigned long)low);
  }
  return w->n_slots;
}

START_TEST(test_pair_index)
{
  adem_deposit *dep = small_bed(0, 3);
  adem_world *w = adem_deposit_world(dep);
  adem_error err;
  size_t step, rebuilds = 0, checked = 0, pairs = 0, lower = 0, p;
  int done = 0;
  for (step = 0; !done && step < 1000000; step++) {
    ck_assert_msg(adem_deposit_advance(dep, 1, &err) == ADEM_OK, "%s", err.message);
    done = adem_deposit_get_progress(dep).end != ADEM_DEPOSIT_RUNNING;
    if (w->need_rebuild || w->stats.rebuilds == rebuilds)
      continue;   /* index not current, or not made anew since the last look */
    rebuilds = w->stats.rebuilds;
    pairs += check_pair_index(w, rebuilds);
    for (p = 0; p < w->n; p++)
      lower += w->low_partner[p] < p;
    checked++;
  }
  ck_assert_msg(done, "the deposition did not end");
  /* the checks saw many pair lists, with pairs and lower partners in them */
  ck_assert_msg(checked > 50 && pairs > 1000 && lower > 1000,
                "%lu pair lists checked, %lu pairs, %lu lower partners",
                (unsigned long)checked, (unsigned long)pairs, (unsigned long)lower);
  adem_deposit_free(dep);
}
END_TEST

static Suite *sleep_lists_suite(void)
{
  Suite *s = suite_create("sleep_lists");
  TCase *tc = tcase_create("refresh");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_refresh_equals_made_anew);
  tcase_add_test(tc, test_pair_index);
  suite_add_tcase(s, tc);
  return s;
}

ADEM_TEST_MAIN(sleep_lists_suite)
