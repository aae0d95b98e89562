/*
 * integrate.c -- forces and velocity-Verlet time stepping of a world.
 *
 * doc/model.md §7 (SI S1); the scheme and why the contact histories use the
 * half-step velocities are in adem/integrate.h.  One step:
 *
 *   1. kick    v += F dt/(2m),  Omega += T dt/(2I)        (parallel over particles)
 *   2. drift   x += v dt, x and y wrapped into the box     (parallel over particles)
 *   3. rebuild the pair list if some particle moved > skin/2   (serial, O(N))
 *   4. forces  every pair slot evaluates its contact        (parallel over slots)
 *   5. gather  each particle sums its slots in slot order,
 *              adds its wall contact and gravity            (parallel over particles)
 *   6. kick    v += F dt/(2m),  Omega += T dt/(2I)
 *
 * Steps 4-6 are interleaved (eval_gather_range()): a particle is summed
 * and kicked as soon as its last slot is evaluated, while the slots are
 * still in the cache.
 *
 * On several threads a whole adem_integrate_run() is one parallel region
 * (run_threaded()), with barriers between the steps that read what other
 * threads wrote; each thread kicks, drifts, sums and kicks again its own
 * share of the particles.  On one thread no parallel region is entered at
 * all (run_threads()).  Step 4 goes a block of slots at a time through
 * contact_block.c.
 *
 * Steps 4 and 5 are what makes the result independent of the number of
 * threads: in 4 every slot writes only itself; in 5 every particle writes
 * only itself and adds its contributions in a fixed order.  Event counts
 * are integer reductions, which are exact in any order.
 *
 * Each contact's arithmetic and bookkeeping is in contact_block.c (a
 * block of slots at a time) and contact_slot.c (one slot: the pairs the
 * blocks do not take, and the wall contacts).
 */
#include <math.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "adem/integrate.h"
#include "error_priv.h"
#include "hot.h"
#include "timestep.h"
#include "world_impl.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---------------------------------------------------------------- */
/* The time step (the rule itself is in timestep.c)                 */
/* ---------------------------------------------------------------- */

adem_status adem_integrate_contact_time(const adem_world_def *def, double *T,
                                        double *dt_default, adem_error *err)
{
  adem_world_def d = *def;
  adem_status status;
  d.dt = 0;   /* not read here */
  if ((status = world_def_check_fields(&d, err)))
    return status;
  return timestep_contact_time(&d, T, dt_default, err);
}

adem_status adem_integrate_dt_check(const adem_world_def *def, double dt,
                                    adem_error *err)
{
  adem_world_def d = *def;
  adem_status status;
  d.dt = 0;   /* not read here */
  if ((status = world_def_check_fields(&d, err)))
    return status;
  return timestep_check(&d, dt, err);
}

/* ---------------------------------------------------------------- */
/* Forces                                                           */
/* ---------------------------------------------------------------- */

/* Worlds of fewer particles than this step on one thread: below it the
   barriers of a parallel run cost more than they save [decided here,
   measured on 2 cores].  Results do not depend on it, since nothing's
   result depends on the threads. */
#define MIN_PARALLEL_ITEMS 64

/*
 * How many threads adem_integrate_run() steps world w on.  One means no
 * parallel region at all, not a region of one thread: libgomp allocates,
 * sets up and frees a team for every region it enters, even with if(0) or
 * one thread (a futex system call and heap work each time: when each loop
 * of a step was its own region, measured at three system calls a step,
 * and, with malloc_consolidate(), a fifth of the samples of perf on a
 * deposition of N = 100 on one thread).
 */
static int run_threads(const adem_world *w)
{
#ifdef _OPENMP
  int t = w->def.threads > 0 ? w->def.threads : omp_get_max_threads();
  return w->n >= MIN_PARALLEL_ITEMS ? t : 1;
#else
  (void)w;
  return 1;
#endif
}

#ifdef _OPENMP
/* The first particle p whose work before it, slot_start[p] + p (a slot
   and a particle counted alike), reaches work. */
static long first_with_work(const adem_world *w, size_t work)
{
  long a = 0, b = (long)w->n;   /* the answer is in [a, b] */
  while (a < b) {
    long m = a + (b - a) / 2;
    if (w->slot_start[m] + (size_t)m >= work)
      b = m;
    else
      a = m + 1;
  }
  return a;
}

/*
 * The share [*lo, *hi) of the particles that the calling thread takes
 * inside a parallel region: contiguous, with about equal work, a
 * particle's work being its own slots (those whose i it is) and its own
 * kicks and sum.  Made anew after each rebuild of the pair list (older
 * particles, lower in the bed, have more slots of their own).
 */
static void thread_share(const adem_world *w, long *lo, long *hi)
{
  const size_t t = (size_t)omp_get_thread_num(), n_t = (size_t)omp_get_num_threads();
  const size_t total = w->n_slots + w->n;
  *lo = first_with_work(w, total / n_t * t + total % n_t * t / n_t);
  *hi = t + 1 == n_t ? (long)w->n
                     : first_with_work(w, total / n_t * (t + 1) + total % n_t * (t + 1) / n_t);
}
#endif

/*
 * Step 4 on slots [first, last) of the pair list, events added into *ev.
 * dt = 0 evaluates without advancing histories.
 *
 * The slots go BLOCK at a time through contact_block.c, which runs the
 * laws on several contacts at once.  Built with -DADEM_NO_BLOCKS, the
 * library runs instead the loop below on one slot at a time: the
 * reference that the blocked loop is tested against (tests/meson.build),
 * with the same results to the last bit.
 */
static inline void eval_slots(adem_world *w, size_t first, size_t last, double dt,
                              world_events *ev)
{
  /* counted here, where they can stay in registers */
  world_events slot_ev = { 0, 0, 0 };
  size_t k;
#ifndef ADEM_NO_BLOCKS
  for (k = first; k < last; k += BLOCK)
    world_eval_block(w, (long)k, (long)(k + BLOCK < last ? k + BLOCK : last), dt,
                     &slot_ev);
#else
  for (k = first; k < last; k++) {
    world_slot *s = &w->slots[k];
    double d[3], reach, dist,
           dist2 = world_slot_separation(w, s, d, &reach);
    if (dist2 < 0)
      continue;   /* apart and not bonded */
    dist = sqrt(dist2);
    if (!(dist > 0))
      continue;   /* coincident centres: no normal; the instability check reports it */
    world_eval_pair(w, s, d, dist, dt, &slot_ev);
  }
#endif
  ev->made += slot_ev.made;
  ev->broken += slot_ev.broken;
  ev->slips += slot_ev.slips;
}

/*
 * v += F (1/m) dt/2 on items [lo, hi): a half kick of one component.
 * Separate arrays that the compiler may assume apart (restrict), so that
 * it vectorises the loop; the arithmetic per item is as written.
 */
static inline void half_kick(double *restrict v, const double *restrict F,
                             const double *restrict inv_m, double half_dt,
                             long lo, long hi)
{
  long p;
  for (p = lo; p < hi; p++)
    v[p] += F[p] * inv_m[p] * half_dt;
}

/* The half kick of velocities and angular velocities, items [lo, hi). */
static void kick_range(adem_world *w, double half_dt, long lo, long hi)
{
  int c;
  for (c = 0; c < 3; c++) {
    half_kick(w->v[c], w->force[c], w->inv_m, half_dt, lo, hi);
    half_kick(w->omega[c], w->torque[c], w->inv_I, half_dt, lo, hi);
  }
}

/* Step 5 on particle p, events added into *ev: sum its slots in order
   (w's pair list and index, passed as read once), add its wall contact
   and gravity. */
static inline void gather_particle(adem_world *w, const world_slot *slots,
                                   const size_t *csr_start, const size_t *csr_entry,
                                   double dt, long p, world_events *ev)
{
  double F[3] = { 0, 0, 0 }, T[3] = { 0, 0, 0 };
  int c;
  world_sum_slots(slots, csr_start, csr_entry, (size_t)p, F, T);
  if (w->def.wall && world_eval_wall(w, (size_t)p, dt, ev)) {
    const world_slot *s = &w->wall[p];
    for (c = 0; c < 3; c++) {
      F[c] += s->F_i[c];
      T[c] += s->T_i[c];
    }
  }
  F[2] -= w->m[p] * w->def.gravity;
  for (c = 0; c < 3; c++) {
    w->force[c][p] = F[c];
    w->torque[c][p] = T[c];
  }
}

/* Slots evaluated between two looks for particles they complete. */
#define CHUNK_SLOTS (4 * BLOCK)

/* [doc:eval-gather] */
/*
 * Steps 4 and 5 (and 6 if kick is set) on particles [lo, hi) and the
 * slots of the pair list whose i is among them, interleaved: a few blocks
 * of slots, then every particle whose slots are now all evaluated --
 * particle p's slots are those of i = p and those of i < p with j = p,
 * all below slot_start[p + 1] -- while what those slots wrote is still in
 * the cache.  In a large world the pair list is far larger than the
 * cache, and a force sum after a whole pass over it read each slot from
 * memory again.  Each particle still sums its own slots in slot order, so
 * the result is the same, bit for bit.
 *
 * The kick of step 6 changes p's velocity while later slots are being
 * evaluated; none of them reads it, since their i and j are above p.
 *
 * With defer set (a thread's share of a parallel step), a particle with a
 * partner below lo, whose slot another thread evaluates, is left out: the
 * caller sums it after a barrier (gather_deferred()).
 */
static inline void eval_gather_range(adem_world *w, double dt, int kick, long lo,
                                     long hi, int defer, world_events *ev)
{
  const world_slot *slots = w->slots;
  const size_t *csr_start = w->csr_start, *csr_entry = w->csr_entry;
  const size_t *slot_start = w->slot_start, *low_partner = w->low_partner;
  size_t k = slot_start[lo], k_hi = slot_start[hi];
  long p = lo;
  for (;;) {
    size_t end = k + CHUNK_SLOTS < k_hi ? k + CHUNK_SLOTS : k_hi;
    long run = p;   /* the summed particles [run, p) are kicked together */
    eval_slots(w, k, end, dt, ev);
    k = end;
    for (; p < hi && (slot_start[p + 1] <= k || k == k_hi); p++) {
      if (defer && low_partner[p] < (size_t)lo) {
        if (kick)
          kick_range(w, 0.5 * dt, run, p);
        run = p + 1;
        continue;
      }
      gather_particle(w, slots, csr_start, csr_entry, dt, p, ev);
    }
    if (kick)
      kick_range(w, 0.5 * dt, run, p);
    if (k == k_hi)
      return;
  }
}
/* [/doc:eval-gather] */

/* Steps 4-6 on one thread. */
ADEM_HOT static void eval_gather(adem_world *w, double dt, int kick, world_events *ev)
{
  if (w->n > 0)   /* (an empty world may never have had a pair list made) */
    eval_gather_range(w, dt, kick, 0, (long)w->n, 0, ev);
}

/* Keeps the neighbour search out of the flattened (ADEM_HOT) loops. */
#if defined(__GNUC__)
#define ADEM_NOINLINE __attribute__((noinline))
#else
#define ADEM_NOINLINE
#endif

/* Step 3: rebuilds the pair list if some particle moved too far.  Serial. */
/*
 * Rebuilds the pair list if a particle moved more than skin/2 since the
 * last build.  With sleeping, only the awake particles can have moved
 * (the awake list is current: step_sleeping() refreshes it before the
 * drift), so only they are tested: the same decision, for less.
 */
ADEM_NOINLINE static adem_status rebuild_if_needed(adem_world *w, adem_error *err)
{
  adem_status status;
  if (!w->need_rebuild &&
      !(w->def.sleep && !w->sleep_dirty && w->n_flipped == 0
            ? adem_cells_needs_rebuild_list(w->cells, w->n, w->awake, w->n_awake,
                                            w->x[0], w->x[1], w->x[2])
            : adem_cells_needs_rebuild(w->cells, w->n, w->x[0], w->x[1], w->x[2])))
    return ADEM_OK;
  if ((status = world_rebuild(w, err))) {
    /* Positions the neighbour search refuses (not finite, through the
       wall) can only come from a step that did not resolve a contact. */
    if (status == ADEM_EINVAL && err != NULL) {
      char detail[ADEM_ERROR_MESSAGE_SIZE];
      memcpy(detail, err->message, sizeof detail);
      return adem_error_set(err, ADEM_EUNSTABLE, "unstable at step %lu: %.150s; "
                            "the time step dt = %g s is likely too large for "
                            "these parameters", (unsigned long)w->steps, detail,
                            w->def.dt);
    }
    return status == ADEM_EINVAL ? ADEM_EUNSTABLE : status;
  }
  return ADEM_OK;
}

/*
 * Steps 3-5 (and 6 if kick is set: see eval_gather_range()).  dt = 0 evaluates the
 * forces of the current state without advancing any history.
 */
static adem_status compute_forces(adem_world *w, double dt, int kick,
                                  adem_error *err)
{
  world_events ev = { 0, 0, 0 };
  adem_status status = rebuild_if_needed(w, err);
  if (status)
    return status;
  eval_gather(w, dt, kick, &ev);
  w->stats.made += ev.made;
  w->stats.broken += ev.broken;
  w->stats.slips += ev.slips;
  return ADEM_OK;
}

/* ---------------------------------------------------------------- */
/* Stepping                                                         */
/* ---------------------------------------------------------------- */

/* [doc:kick-drift] */
/*
 * x += v dt on items [lo, hi) of one axis; with period L > 0 the result is
 * wrapped into [0, L) by at most one period: a particle never crosses a
 * whole box in one step (the pair list would be stale long before).
 */
static inline void drift(double *restrict x, const double *restrict v, double dt,
                         double L, long lo, long hi)
{
  long p;
  if (L > 0)
    for (p = lo; p < hi; p++) {
      double x_new = x[p] + v[p] * dt;
      x[p] = x_new < 0 ? x_new + L : x_new >= L ? x_new - L : x_new;
    }
  else
    for (p = lo; p < hi; p++)
      x[p] += v[p] * dt;
}

/*
 * Steps 1 and 2 on particles [lo, hi): half a kick with the forces of the
 * last evaluation, then the drift with the new velocity, as loops over one
 * array each that the compiler vectorises.
 */
static inline void kick_drift_range(adem_world *w, double dt, long lo, long hi)
{
  kick_range(w, 0.5 * dt, lo, hi);
  drift(w->x[0], w->v[0], dt, w->def.L_x, lo, hi);
  drift(w->x[1], w->v[1], dt, w->def.L_y, lo, hi);
  drift(w->x[2], w->v[2], dt, 0, lo, hi);
}

/* Steps 1 and 2 on one thread. */
ADEM_HOT static void kick_drift(adem_world *w, double dt)
{
  kick_drift_range(w, dt, 0, (long)w->n);
}
/* [/doc:kick-drift] */

#ifdef _OPENMP
/* Step 5 on the particles of [lo, hi) that eval_gather_range() left out
   (defer set): those with a partner below lo. */
static void gather_deferred(adem_world *w, double dt, long lo, long hi,
                            world_events *ev)
{
  long p;
  for (p = lo; p < hi; p++)
    if (w->low_partner[p] < (size_t)lo)
      gather_particle(w, w->slots, w->csr_start, w->csr_entry, dt, p, ev);
}

/* [doc:run-threaded] */
/*
 * adem_integrate_run()'s steps on several threads, the whole run one
 * parallel region: the same steps as the loop there, each thread on its
 * share of the particles (kick, drift, forces, kick) and on the slots
 * whose i is in that share, with a barrier wherever a thread reads what
 * another wrote -- after the drift (the rebuild test and the forces read
 * every position) and after the forces (a particle with a partner in a
 * lower share sums a slot that another thread evaluated, and until then
 * that thread reads its velocity).  The second half kick waits for that
 * barrier too, so that no thread writes a velocity another may be
 * reading; the next step's first kick needs none: a thread kicks the
 * particles whose forces it has just summed.  The rebuild runs on one
 * thread, whose status every thread reads after the barrier that ends it,
 * so that all leave the loop together.  A parallel region per loop
 * instead costs a fork and a join each, three a step, and on this
 * project's two-core virtual machine two threads then ran a deposition
 * slower than one.
 */
ADEM_HOT static adem_status run_threaded(adem_world *w, size_t n_steps, int threads,
                                         adem_error *err)
{
  const double dt = w->def.dt;
  adem_status status = ADEM_OK;
  size_t made = 0, broken = 0, slips = 0;
#pragma omp parallel num_threads(threads) reduction(+ : made, broken, slips)
  {
    world_events ev = { 0, 0, 0 };
    long lo, hi;
    size_t step;
    size_t rebuilds = w->stats.rebuilds;
    thread_share(w, &lo, &hi);
    for (step = 0; step < n_steps; step++) {
      kick_drift_range(w, dt, lo, hi);            /* steps 1, 2 */
#pragma omp barrier
#pragma omp single
      status = rebuild_if_needed(w, err);         /* step 3 */
      if (status != ADEM_OK)
        break;   /* every thread, at the same step */
      if (w->stats.rebuilds != rebuilds) {
        /* New shares; the next first kick uses them too, so that each
           thread kicks the particles it summed. */
        rebuilds = w->stats.rebuilds;
        thread_share(w, &lo, &hi);
      }
      eval_gather_range(w, dt, 0, lo, hi, 1, &ev);   /* steps 4, 5 */
#pragma omp barrier
      gather_deferred(w, dt, lo, hi, &ev);        /* step 5 of the rest */
      kick_range(w, 0.5 * dt, lo, hi);            /* step 6 */
#pragma omp master
      {
        w->steps++;
        w->time = (double)w->steps * dt;
      }
    }
    made += ev.made;
    broken += ev.broken;
    slips += ev.slips;
  }
  w->stats.made += made;
  w->stats.broken += broken;
  w->stats.slips += slips;
  return status != ADEM_OK ? status : adem_error_clear(err);
}
/* [/doc:run-threaded] */
#endif

/* kick_range() on particle p alone, the same arithmetic. */
static inline void kick_one(adem_world *w, double half_dt, size_t p)
{
  int c;
  for (c = 0; c < 3; c++) {
    w->v[c][p] += w->force[c][p] * w->inv_m[p] * half_dt;
    w->omega[c][p] += w->torque[c][p] * w->inv_I[p] * half_dt;
  }
}

/* [doc:step-sleeping] */
/*
 * One step with sleeping (def.sleep = 1; sleep.c): the steps of the loop
 * in adem_integrate_run() on the awake particles and the active slots
 * only, the same arithmetic on each.  A sleeping particle is neither
 * kicked nor drifted, and a slot between two sleeping particles keeps the
 * forces of its last evaluation (neither has moved since).  A slot's
 * events mark both its particles, for the sleep and wake tests.
 */
ADEM_HOT static adem_status step_sleeping(adem_world *w, double dt, adem_error *err)
{
  world_events ev = { 0, 0, 0 };
  size_t a, k, rebuilds = w->stats.rebuilds;
  adem_status status;
  if ((w->sleep_dirty || w->n_flipped > 0) && world_sleep_refresh(w))
    return adem_error_set(err, ADEM_ENOMEM, "out of memory listing the awake particles");
  for (a = 0; a < w->n_awake; a++) {                  /* steps 1, 2 */
    size_t p = w->awake[a];
    kick_one(w, 0.5 * dt, p);
    drift(w->x[0], w->v[0], dt, w->def.L_x, (long)p, (long)p + 1);
    drift(w->x[1], w->v[1], dt, w->def.L_y, (long)p, (long)p + 1);
    drift(w->x[2], w->v[2], dt, 0, (long)p, (long)p + 1);
  }
  if ((status = rebuild_if_needed(w, err)))          /* step 3 */
    return status;
  if (w->stats.rebuilds != rebuilds && world_sleep_lists(w))
    return adem_error_set(err, ADEM_ENOMEM, "out of memory listing the awake particles");
  for (k = 0; k < w->n_active; k += BLOCK) {          /* step 4 */
    size_t last = k + BLOCK < w->n_active ? k + BLOCK : w->n_active;
    world_eval_block_list(w, w->active, (long)k, (long)last, dt, &ev);
  }
  for (a = 0; a < w->n_awake; a++) {                  /* steps 5, 6 */
    long p = (long)w->awake[a];
    size_t events = ev.made + ev.broken + ev.slips;
    gather_particle(w, w->slots, w->csr_start, w->csr_entry, dt, p, &ev);
    if (ev.made + ev.broken + ev.slips != events)
      w->sleep[p].event = 1;
    kick_one(w, 0.5 * dt, (size_t)p);
  }
  w->stats.made += ev.made;
  w->stats.broken += ev.broken;
  w->stats.slips += ev.slips;
  w->stepped += (double)w->n_awake;
  world_sleep_update(w);
  return ADEM_OK;
}
/* [/doc:step-sleeping] */

/* n_steps steps of every particle (def.sleep = 0), on the threads asked
   for. */
static adem_status run_exact(adem_world *w, size_t n_steps, adem_error *err)
{
  const double dt = w->def.dt;
  adem_status status;
  size_t step;
#ifdef _OPENMP
  if (n_steps > 0 && run_threads(w) > 1)
    return run_threaded(w, n_steps, run_threads(w), err);
#endif
  /* [doc:step-loop] */
  for (step = 0; step < n_steps; step++) {
    kick_drift(w, dt);                    /* steps 1, 2 */
    if ((status = compute_forces(w, dt, 1, err)))   /* steps 3-6 */
      return status;
    w->steps++;
    w->time = (double)w->steps * dt;
  }
  /* [/doc:step-loop] */
  return adem_error_clear(err);
}

adem_status adem_integrate_run(adem_world *world, size_t n_steps, adem_error *err)
{
  adem_world *w = world;
  const double dt = w->def.dt;
  adem_status status;
  size_t step;

  /* The first step needs the forces of the initial state (evaluated with
     dt = 0: histories are not advanced).  Later, particles added or moved
     between runs only need the pair list rebuilt: the others' forces are
     still those of the last evaluation, and a new particle's is gravity. */
  if (!w->forces_valid) {
    if ((status = compute_forces(w, 0.0, 0, err)))
      return status;
    w->forces_valid = 1;
  } else if (w->need_rebuild && (status = world_rebuild(w, err))) {
    return status;
  }
  if (w->def.sleep) {
    for (step = 0; step < n_steps; step++) {
      if ((status = step_sleeping(w, dt, err)))
        return status;
      w->steps++;
      w->time = (double)w->steps * dt;
    }
    return adem_error_clear(err);
  }
  {
    size_t first = w->steps;
    status = run_exact(w, n_steps, err);
    w->stepped += (double)(w->steps - first) * (double)w->n;
    return status;
  }
}
