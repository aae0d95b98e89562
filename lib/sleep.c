/*
 * sleep.c -- sleeping of settled spheres (adem_world_def.sleep; doc
 * chapter 7, "Sleeping").
 *
 * A deposited bed is held by its adhesive necks: once a sphere has landed
 * and its contacts stopped changing, stepping it again only rocks it
 * elastically on its springs.  With sleep = 1 such a sphere is put to
 * sleep: its velocity and spin are zeroed (their kinetic energy is booked
 * as frozen), it is no longer kicked or drifted, and a pair slot between
 * two sleeping spheres is no longer evaluated; its last forces stand.
 *
 * The technique is per-body sleeping with wake-up on contact, as in rigid
 * body engines (Box2D puts whole contact islands to sleep; adem puts single
 * spheres to sleep, since a bed is one island that never rests while it
 * receives spheres).  The criterion is adhesion-aware: a sphere sleeps
 * when, for sleep_window contact times,
 *
 *   - it touches another sphere or the substrate,
 *   - no contact of it was made, broke or slipped (sliding, rolling or
 *     twisting limit),
 *   - its speed and its spin times its radius stayed below sleep_speed U0,
 *   - its total force stayed within sleep_force F_C of its value when the
 *     quiet time began, and its torque within sleep_force F_C r_max (F_C
 *     the pull-off force of two spheres: the scale
 *     of the forces its necks carry, a thousand times its weight for the
 *     defaults, so the weight of the spheres that land above it later does
 *     not count as a change);
 *
 * and it then falls asleep only once it touches the substrate or a
 * sphere that is asleep, so that the sleeping spheres grow from the
 * substrate up, through contacts.  A cluster of spheres that stuck
 * together in flight, or that rebounded, is slow at the top of its arc
 * and feels a steady force there (its weight): it passes every other
 * test, but it stays awake and falls, where it would otherwise hang
 * asleep in mid-air.
 *
 * A sleeping sphere wakes when a contact of it with an awake sphere is
 * made, breaks or slips, or when the force or the torque on it moves more
 * than those thresholds away from what it felt when it fell asleep; the
 * sleeping
 * spheres it touches wake with it (one layer: a wake-up spreads further
 * only through the same tests).  Pairs of one awake and one sleeping
 * sphere are evaluated every step.
 *
 * Lists: which particles are awake, which slots have an awake particle
 * (the only ones evaluated), and which sleeping particles have such a slot
 * (the boundary, whose forces are summed each step to test the wake-up),
 * each sorted by index, so that a run is reproducible bit for bit, and a
 * checkpoint (which holds every particle's world_sleep) resumes exactly.
 * After a rebuild of the pair list (which renumbers the slots) they are
 * made anew from every particle and slot.  Between rebuilds only the
 * particles that fell asleep or woke are noted (flipped), and at the next
 * step only their entries, their slots' and their partners' are
 * corrected, with a binary search and a move of the sorted tail each: the
 * lists come out the same as made anew, at a cost that follows what
 * changed rather than the size of the bed.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "timestep.h"
#include "world_impl.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

void world_sleep_init(adem_world *w)
{
  double T = 0, v = w->def.sleep_speed * w->def.U0, F;
  timestep_contact_time(&w->def, &T, NULL, NULL);
  F = w->widest.F_c > 0 ? w->widest.F_c
                        : w->def.material.rho * (4.0 / 3.0) * M_PI *
                              pow(w->def.r_max, 3) * w->def.gravity;
  F *= w->def.sleep_force;
  w->sleep_v2 = v * v;
  w->sleep_F2 = F * F;
  w->sleep_T2 = F * F * w->def.r_max * w->def.r_max;
  w->sleep_steps = (size_t)ceil(w->def.sleep_window * T / w->def.dt);
  w->sleep_dirty = 1;
}

static int grow_list(size_t **list, size_t *cap, size_t need)
{
  size_t *p;
  if (need <= *cap)
    return 1;
  p = realloc(*list, (need + need / 2 + 16) * sizeof *p);
  if (p == NULL)
    return 0;
  *list = p;
  *cap = need + need / 2 + 16;
  return 1;
}

/* The other particle of the csr entry e of particle p. */
static size_t partner(const adem_world *w, size_t e)
{
  const world_slot *s = &w->slots[w->csr_entry[e] >> 1];
  return (w->csr_entry[e] & 1) ? s->i : s->j;
}

adem_status world_sleep_lists(adem_world *w)
{
  const world_sleep *z = w->sleep;
  size_t p, k, e;
  if (!grow_list(&w->awake, &w->cap_awake, w->n) ||
      !grow_list(&w->boundary, &w->cap_boundary, w->n) ||
      !grow_list(&w->active, &w->cap_active, w->n_slots))
    return ADEM_ENOMEM;
  /* no flip is pending once the lists are made anew */
  for (k = 0; k < w->n_flipped; k++)
    w->flip_mark[w->flipped[k]] = 0;
  w->n_flipped = 0;
  if (w->cap_flipped < w->n || w->flip_mark == NULL) {
    size_t cap = w->n + w->n / 2 + 16;
    size_t *list = realloc(w->flipped, cap * sizeof *list);
    unsigned char *mark;
    if (list == NULL)
      return ADEM_ENOMEM;
    w->flipped = list;
    if ((mark = realloc(w->flip_mark, cap)) == NULL)
      return ADEM_ENOMEM;
    memset(mark, 0, cap);
    w->flip_mark = mark;
    w->cap_flipped = cap;
  }
  w->n_awake = w->n_boundary = 0;
  for (p = 0; p < w->n; p++) {
    if (!z[p].asleep) {
      w->awake[w->n_awake++] = p;
      continue;
    }
    for (e = w->csr_start[p]; e < w->csr_start[p + 1]; e++)
      if (!z[partner(w, e)].asleep) {
        w->boundary[w->n_boundary++] = p;
        break;
      }
  }
  w->n_active = 0;
  for (k = 0; k < w->n_slots; k++)
    if (!z[w->slots[k].i].asleep || !z[w->slots[k].j].asleep)
      w->active[w->n_active++] = k;
  w->sleep_dirty = 0;
  return ADEM_OK;
}

/* Notes that particle p fell asleep or woke (for world_sleep_refresh()).
   The lists were made for the particles there are now (else sleep_dirty
   is set), so flipped and flip_mark hold n entries. */
static void note_flip(adem_world *w, size_t p)
{
  if (w->sleep_dirty)
    return;   /* everything is made anew anyway */
  if (!w->flip_mark[p]) {
    w->flip_mark[p] = 1;
    w->flipped[w->n_flipped++] = p;
  }
}

/* Makes x a member of the sorted list[0 .. *n) or not, as want says. */
static void set_member(size_t *list, size_t *n, size_t x, int want)
{
  size_t lo = 0, hi = *n;
  while (lo < hi) {   /* the first entry >= x */
    size_t mid = lo + (hi - lo) / 2;
    if (list[mid] < x)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo < *n && list[lo] == x) {
    if (!want) {
      memmove(list + lo, list + lo + 1, (*n - lo - 1) * sizeof *list);
      (*n)--;
    }
  } else if (want) {
    memmove(list + lo + 1, list + lo, (*n - lo) * sizeof *list);
    list[lo] = x;
    (*n)++;
  }
}

/* Is particle q on the boundary: asleep, with an awake partner? */
static int on_boundary(const adem_world *w, size_t q)
{
  size_t e;
  if (!w->sleep[q].asleep)
    return 0;
  for (e = w->csr_start[q]; e < w->csr_start[q + 1]; e++)
    if (!w->sleep[partner(w, e)].asleep)
      return 1;
  return 0;
}

adem_status world_sleep_refresh(adem_world *w)
{
  size_t f, e;
  if (w->sleep_dirty || w->need_rebuild)
    return world_sleep_lists(w);
  for (f = 0; f < w->n_flipped; f++) {
    size_t p = w->flipped[f];
    set_member(w->awake, &w->n_awake, p, !w->sleep[p].asleep);
    set_member(w->boundary, &w->n_boundary, p, on_boundary(w, p));
    for (e = w->csr_start[p]; e < w->csr_start[p + 1]; e++) {
      size_t k = w->csr_entry[e] >> 1, q = partner(w, e);
      set_member(w->active, &w->n_active, k,
                 !w->sleep[w->slots[k].i].asleep || !w->sleep[w->slots[k].j].asleep);
      set_member(w->boundary, &w->n_boundary, q, on_boundary(w, q));
    }
  }
  for (f = 0; f < w->n_flipped; f++)
    w->flip_mark[w->flipped[f]] = 0;
  w->n_flipped = 0;
  return ADEM_OK;
}

/* The force on sleeping particle p now: its slots, its frozen wall
   contact and gravity (gather_particle()'s sum without the evaluation). */
static void sleeper_force(const adem_world *w, size_t p, double F[3], double T[3])
{
  int c;
  for (c = 0; c < 3; c++)
    F[c] = T[c] = 0;
  world_sum_slots(w->slots, w->csr_start, w->csr_entry, p, F, T);
  if (w->def.wall && w->wall[p].h.in_contact)
    for (c = 0; c < 3; c++) {
      F[c] += w->wall[p].F_i[c];
      T[c] += w->wall[p].T_i[c];
    }
  F[2] -= w->m[p] * w->def.gravity;
}

static double dist2(const double a[3], const double b[3])
{
  double d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return d0 * d0 + d1 * d1 + d2 * d2;
}

/* Wakes one particle; its force and torque become those it feels now (if
   the pair list's index is current), for the next half kick. */
static void wake_one(adem_world *w, size_t p)
{
  world_sleep *z = &w->sleep[p];
  z->asleep = 0;
  z->quiet_since = w->steps;
  w->n_asleep--;
  w->wakeups++;
  note_flip(w, p);
  if (!w->need_rebuild) {
    double F[3], T[3];
    int c;
    sleeper_force(w, p, F, T);
    for (c = 0; c < 3; c++) {
      w->force[c][p] = z->F_ref[c] = F[c];
      w->torque[c][p] = z->T_ref[c] = T[c];
    }
  }
}

void world_sleep_wake(adem_world *w, size_t p)
{
  size_t e, k;
  if (!w->sleep[p].asleep)
    return;
  wake_one(w, p);
  /* its sleeping contacts wake with it */
  if (!w->need_rebuild) {
    for (e = w->csr_start[p]; e < w->csr_start[p + 1]; e++) {
      size_t q = partner(w, e);
      if (w->slots[w->csr_entry[e] >> 1].h.in_contact && w->sleep[q].asleep)
        wake_one(w, q);
    }
    return;
  }
  /* the index is out of date (particles added or removed): scan */
  for (k = 0; k < w->n_slots; k++) {
    const world_slot *s = &w->slots[k];
    size_t q = s->i == p ? s->j : s->j == p ? s->i : p;
    if (q != p && s->h.in_contact && w->sleep[q].asleep)
      wake_one(w, q);
  }
}

/* Does particle p touch anything (a pair or its wall in contact)? */
static int touches(const adem_world *w, size_t p)
{
  size_t e;
  if (w->def.wall && w->wall[p].h.in_contact)
    return 1;
  for (e = w->csr_start[p]; e < w->csr_start[p + 1]; e++)
    if (w->slots[w->csr_entry[e] >> 1].h.in_contact)
      return 1;
  return 0;
}

/* Does particle p rest on the substrate or on a sleeping particle? */
static int rests_on_sleeper(const adem_world *w, size_t p)
{
  size_t e;
  if (w->def.wall && w->wall[p].h.in_contact)
    return 1;
  for (e = w->csr_start[p]; e < w->csr_start[p + 1]; e++)
    if (w->slots[w->csr_entry[e] >> 1].h.in_contact && w->sleep[partner(w, e)].asleep)
      return 1;
  return 0;
}

void world_sleep_update(adem_world *w)
{
  size_t a, b;
  /* the boundary first: wake-ups are decided on this step's forces */
  for (b = 0; b < w->n_boundary; b++) {
    size_t q = w->boundary[b];
    world_sleep *z = &w->sleep[q];
    double F[3], T[3];
    if (!z->asleep)
      continue;   /* woken already, as a contact of another */
    sleeper_force(w, q, F, T);
    if (z->event || dist2(F, z->F_ref) > w->sleep_F2 ||
        dist2(T, z->T_ref) > w->sleep_T2)
      world_sleep_wake(w, q);
    z->event = 0;
  }
  for (a = 0; a < w->n_awake; a++) {
    size_t p = w->awake[a];
    world_sleep *z = &w->sleep[p];
    double F[3], T[3], v2 = 0, s2 = 0;
    int c;
    for (c = 0; c < 3; c++) {
      F[c] = w->force[c][p];
      T[c] = w->torque[c][p];
      v2 += w->v[c][p] * w->v[c][p];
      s2 += w->omega[c][p] * w->omega[c][p];
    }
    s2 *= w->r[p] * w->r[p];
    if (z->event || v2 > w->sleep_v2 || s2 > w->sleep_v2 ||
        dist2(F, z->F_ref) > w->sleep_F2 || dist2(T, z->T_ref) > w->sleep_T2 ||
        !touches(w, p)) {
      z->quiet_since = w->steps;
      memcpy(z->F_ref, F, sizeof F);
      memcpy(z->T_ref, T, sizeof T);
    } else if (w->steps - z->quiet_since >= w->sleep_steps && rests_on_sleeper(w, p)) {
      /* asleep: what it still moved with is frozen out */
      w->frozen += 0.5 * w->m[p] * v2 + 0.5 * s2 / (w->r[p] * w->r[p]) / w->inv_I[p];
      for (c = 0; c < 3; c++)
        w->v[c][p] = w->omega[c][p] = 0;
      memcpy(z->F_ref, F, sizeof F);
      memcpy(z->T_ref, T, sizeof T);
      z->asleep = 1;
      w->n_asleep++;
      note_flip(w, p);
    }
    z->event = 0;
  }
}
