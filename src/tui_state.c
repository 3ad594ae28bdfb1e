/* Workbench state: the design now and its baseline, typed values, edits and
 * undo/redo (the rows are in tui_rows.c, the line editor in tui_line.c). No I/O,
 * no curses. */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "tui.h"

/* ---------------------------------------------------------------- state */

void rc_tui_state_init(rc_tui_state *s, const rc_params *params, const rc_conditions *cond,
                       double range)
{
  memset(s, 0, sizeof *s);
  s->now.params = *params;
  s->now.cond = *cond;
  rc_limits_default(&s->now.limits);
  s->base = s->now;
  s->saved = s->now;
  s->range = range;
}

void rc_tui_state_free(rc_tui_state *s)
{
  free(s->history.undo);
  free(s->history.redo);
  s->history = (rc_tui_history){0};
}

bool rc_tui_unsaved(const rc_tui_state *s)
{
  return memcmp(&s->now, &s->saved, sizeof s->saved) != 0;
}

bool rc_tui_point_same(const rc_tui_point *x, const rc_tui_point *y)
{
  return !memcmp(&x->params, &y->params, sizeof x->params) &&
         x->cond.speed_kmh == y->cond.speed_kmh && x->cond.gd0 == y->cond.gd0 &&
         x->cond.waviness == y->cond.waviness && x->cond.weighting == y->cond.weighting &&
         x->cond.f1 == y->cond.f1 && x->cond.f2 == y->cond.f2 &&
         x->cond.coherence_model == y->cond.coherence_model &&
         x->cond.coherence == y->cond.coherence;
}

rc_tui_row rc_tui_current_row(const rc_tui_state *s)
{
  return rc_tui_view_row(s->view, s->cursor[s->view]);
}

/* -------------------------------------------------------------- history */

static bool push(rc_tui_snapshot **stack, size_t *n, size_t *cap, const rc_tui_snapshot *snap)
{
  if (*n == *cap) {
    size_t new_cap = *cap ? 2 * *cap : 64;
    rc_tui_snapshot *grown = realloc(*stack, new_cap * sizeof **stack);
    if (!grown)
      return false;
    *stack = grown;
    *cap = new_cap;
  }
  (*stack)[(*n)++] = *snap;
  return true;
}

static bool same_snapshot(const rc_tui_snapshot *a, const rc_tui_snapshot *b)
{
  return !memcmp(&a->now, &b->now, sizeof a->now) && !memcmp(&a->base, &b->base, sizeof a->base);
}

/* Move the top of one stack to the other, the current state in its place; the edit's
 * description travels with it (from undo it describes the edit it takes back). */
static bool swap_top(rc_tui_state *s, rc_tui_snapshot **from, size_t *n_from,
                     rc_tui_snapshot **to, size_t *n_to, size_t *cap_to)
{
  if (!*n_from)
    return false;
  rc_tui_snapshot cur = (*from)[*n_from - 1];
  cur.now = s->now;
  cur.base = s->base;
  if (!push(to, n_to, cap_to, &cur))
    return false;
  const rc_tui_snapshot *prev = &(*from)[--*n_from];
  s->last = *prev;
  s->now = prev->now;
  s->base = prev->base;
  s->nudging = false;
  return true;
}

bool rc_tui_undo(rc_tui_state *s)
{
  rc_tui_history *h = &s->history;
  return swap_top(s, &h->undo, &h->n_undo, &h->redo, &h->n_redo, &h->cap_redo);
}

bool rc_tui_redo(rc_tui_state *s)
{
  rc_tui_history *h = &s->history;
  return swap_top(s, &h->redo, &h->n_redo, &h->undo, &h->n_undo, &h->cap_undo);
}

void rc_tui_row_place(rc_tui_row row, rc_tui_view *view, size_t *index)
{
  switch (row.kind) {
  case RC_TUI_ROW_PARAM: *view = RC_TUI_VIEW_ALL, *index = (size_t)row.index; return;
  case RC_TUI_ROW_FACTOR: *view = RC_TUI_VIEW_DESIGN, *index = (size_t)row.index; return;
  default:
    *view = RC_TUI_VIEW_DESIGN;
    *index = RC_N_FACTORS + (size_t)(row.kind - RC_TUI_ROW_SPEED);
  }
}

static void say(char *msg, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void say(char *msg, size_t size, const char *fmt, ...)
{
  if (!msg || !size)
    return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, size, fmt, ap);
  va_end(ap);
}

static const char *bound_text(int bound)
{
  return bound == RC_BOUND_POSITIVE ? "> 0" : bound == RC_BOUND_NONNEG ? ">= 0" : "finite";
}

/* Validate a candidate point; on success record the old one for undo (with what
 * the edit was: next's row, nudge and what) and take it. A nudge of the row the
 * last nudge moved replaces that step instead of adding one. */
static rc_status commit(rc_tui_state *s, const rc_tui_snapshot *next, char *msg, size_t size)
{
  size_t bad;
  rc_status st = rc_params_validate(&next->now.params, &bad);
  if (st != RC_OK) {
    const double v = rc_params_get(&next->now.params, bad);
    const int bound = rc_param_table[bad].bound;
    const bool sign_ok = bound == RC_BOUND_POSITIVE ? v > 0 : bound == RC_BOUND_NONNEG ? v >= 0 : 1;
    if (isfinite(v) && sign_ok)   /* the table's hard range (issue 10), not the sign */
      say(msg, size, "%s = %g is outside its allowed range %g..%g %s; value kept",
          rc_param_table[bad].name, v, rc_param_ranges[bad].hard_min,
          rc_param_ranges[bad].hard_max, rc_param_table[bad].unit);
    else
      say(msg, size, "%s must be %s; value kept", rc_param_table[bad].name,
          bound_text(rc_param_table[bad].bound));
    return st;
  }
  st = rc_conditions_check(&next->now.cond);
  if (st != RC_OK) {
    say(msg, size, "%s; value kept", rc_conditions_problem(&next->now.cond));
    return st;
  }
  rc_tui_snapshot cur = *next;
  cur.now = s->now;
  cur.base = s->base;
  if (same_snapshot(&cur, next))
    return RC_OK;   /* nothing changed: nothing to undo */
  const rc_tui_history *h = &s->history;
  const rc_tui_snapshot *top = h->n_undo ? &h->undo[h->n_undo - 1] : NULL;
  const bool merge = next->nudge && s->nudging && top && top->nudge && top->has_row &&
                     top->row.kind == next->row.kind && top->row.index == next->row.index;
  s->nudging = next->nudge;
  if (merge) {
    s->history.n_redo = 0;
    s->now = next->now;
    s->base = next->base;
    return RC_OK;
  }
  if (!push(&s->history.undo, &s->history.n_undo, &s->history.cap_undo, &cur)) {
    say(msg, size, "out of memory; value kept");
    return RC_ERR_NOMEM;
  }
  s->history.n_redo = 0;
  s->now = next->now;
  s->base = next->base;
  return RC_OK;
}

/* ---------------------------------------------------------------- edits */

/* The step a 1 % nudge of a parameter takes: 1 % of its baseline value, so that
 * repeated nudges walk the % column in whole steps; a baseline of 0 borrows the
 * shipped vehicle's value, and 1 % of one unit when that is 0 too. */
static double step_of(const rc_tui_state *s, size_t i)
{
  double b = fabs(rc_params_get(&s->base.params, i));
  if (b == 0)
    b = fabs(rc_param_table[i].nominal);
  return (b == 0 ? 1 : b) / 100;
}

static rc_status nudge_road(rc_tui_state *s, rc_tui_snapshot *next, int steps, char *msg,
                            size_t size)
{
  static const char classes[] = "ABCDEFGH";
  /* index of the class whose mean is at or below the current value */
  int k = 0;
  while (k < 7 && rc_road_class_gd0(classes[k + 1]) <= s->now.cond.gd0 * (1 + 1e-12))
    ++k;
  const bool exact = rc_road_class_gd0(classes[k]) == s->now.cond.gd0;
  int to = steps > 0 ? k + steps : k + steps + (exact ? 0 : 1);
  if (to < 0 || to > 7) {
    say(msg, size, "road class %s is the %s", to < 0 ? "A" : "H",
        to < 0 ? "smoothest" : "roughest");
    return RC_ERR_RANGE;
  }
  next->now.cond.gd0 = rc_road_class_gd0(classes[to]);
  return commit(s, next, msg, size);
}

/* A constant coherence steps by 0.01 (0.1 for the big nudge) within 0..1; the paper's
 * eq. (14) is the end below 0: '+' from it goes to 0, '-' from 0 back to it. */
static rc_status nudge_coherence(rc_tui_state *s, rc_tui_snapshot *next, double step, char *msg,
                                 size_t size)
{
  rc_conditions *c = &next->now.cond;
  if (c->coherence_model == RC_COHERENCE_PAPER) {
    if (step < 0) {
      say(msg, size, "coherence: the paper's eq. (14) is the end; + steps a constant from 0");
      return RC_ERR_RANGE;
    }
    c->coherence_model = RC_COHERENCE_CONSTANT;
    c->coherence = 0;
    return commit(s, next, msg, size);
  }
  const double x = round((c->coherence + step) * 100) / 100;
  if (x < 0) {
    c->coherence_model = RC_COHERENCE_PAPER;
    c->coherence = 0;
  } else if (x > 1 && c->coherence >= 1) {
    say(msg, size, "coherence 1 (identical tracks) is the largest");
    return RC_ERR_RANGE;
  } else {
    c->coherence = x > 1 ? 1 : x;
  }
  return commit(s, next, msg, size);
}

rc_status rc_tui_nudge(rc_tui_state *s, rc_tui_row row, int steps, double percent, char *msg,
                       size_t size)
{
  rc_tui_snapshot next = {s->now, s->base, row, true, true, ""};
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
  case RC_TUI_ROW_PARAM:
    for (size_t i = 0; i < RC_N_PARAMS; ++i)
      if (rc_tui_row_has_param(row, i))
        *rc_params_at(&next.now.params, i) += steps * percent * step_of(s, i);
    return commit(s, &next, msg, size);
  case RC_TUI_ROW_SPEED:
    /* whole km/h read better than 1 % of a speed: 1 and 10 km/h steps */
    next.now.cond.speed_kmh += steps * percent;
    if (!(next.now.cond.speed_kmh > 0)) {
      say(msg, size, "speed must be > 0 km/h; value kept");
      return RC_ERR_RANGE;
    }
    return commit(s, &next, msg, size);
  case RC_TUI_ROW_ROAD:
    return nudge_road(s, &next, steps, msg, size);
  case RC_TUI_ROW_COHERENCE:
    return nudge_coherence(s, &next, steps * percent / 100, msg, size);
  case RC_TUI_ROW_WEIGHTING: {
    int w = ((int)s->now.cond.weighting + steps) % RC_N_WEIGHTINGS;
    next.now.cond.weighting = (rc_weighting)(w < 0 ? w + RC_N_WEIGHTINGS : w);
    return commit(s, &next, msg, size);
  }
  case RC_TUI_ROW_BAND:
    say(msg, size, "type the band with Enter, as F1-F2 in Hz");
    return RC_ERR_RANGE;
  }
  return RC_ERR_RANGE;
}

static void trim_copy(const char *text, char *out, size_t size)
{
  while (isspace((unsigned char)*text))
    ++text;
  size_t n = strlen(text);
  while (n && isspace((unsigned char)text[n - 1]))
    --n;
  if (n >= size)
    n = size - 1;
  memcpy(out, text, n);
  out[n] = '\0';
}

/* Typed value of a parameter row: each parameter of the row gets base_i (1 + f). */
static rc_status set_fraction(rc_tui_state *s, rc_tui_snapshot *next, rc_tui_row row,
                              double f, char *msg, size_t size)
{
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    if (rc_tui_row_has_param(row, i)) {
      const double b = rc_params_get(&s->base.params, i);
      if (b == 0) {
        say(msg, size, "%s is 0 in the baseline: type a value, not a change",
            rc_param_table[i].name);
        return RC_ERR_RANGE;
      }
      *rc_params_at(&next->now.params, i) = b * (1 + f);
    }
  return commit(s, next, msg, size);
}

/* A physical value for a factor scales its group so the mean is v, keeping the
 * baseline's proportions (equal members, as in the shipped vehicle, all become v). */
static rc_status set_physical(rc_tui_state *s, rc_tui_snapshot *next, rc_tui_row row, double v,
                              char *msg, size_t size)
{
  const double mean_base = rc_tui_row_value(&s->base, row);
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    if (rc_tui_row_has_param(row, i))
      *rc_params_at(&next->now.params, i) =
          mean_base != 0 && row.kind == RC_TUI_ROW_FACTOR &&
                  rc_params_get(&s->base.params, i) != mean_base   /* =v exactly v */
              ? rc_params_get(&s->base.params, i) * (v / mean_base)
              : v;
  return commit(s, next, msg, size);
}

static rc_status number_error(const char *text, rc_tui_row row, char *msg, size_t size)
{
  if (row.kind == RC_TUI_ROW_SPEED)
    say(msg, size, "'%s' is not a speed (type 80 km/h as 80, or +10%%); value kept", text);
  else
    say(msg, size, "'%s' is not a value (type a number in %s, +5%%, -12%% or L0.5); value kept",
        text, rc_tui_row_unit(row));
  return RC_ERR_NUMBER;
}

static bool row_may_be_negative(rc_tui_row row)
{
  if (row.kind == RC_TUI_ROW_SPEED)
    return false;
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    if (rc_tui_row_has_param(row, i) && rc_param_table[i].bound != RC_BOUND_POSITIVE &&
        rc_param_table[i].bound != RC_BOUND_NONNEG)
      return true;
  return false;
}

static rc_status set_numeric_row(rc_tui_state *s, rc_tui_snapshot *next, rc_tui_row row,
                                 const char *t, char *msg, size_t size)
{
  const size_t n = strlen(t);
  double v;
  if (n > 1 && t[n - 1] == '%') {
    char num[64];
    if (n - 1 >= sizeof num || (t[0] != '+' && t[0] != '-')) {
      say(msg, size, "a change needs its sign: +%s or -%s (from the baseline); value kept", t, t);
      return RC_ERR_NUMBER;
    }
    memcpy(num, t, n - 1);
    num[n - 1] = '\0';
    if (rc_parse_double(num, &v) != RC_OK)
      return number_error(t, row, msg, size);
    if (row.kind == RC_TUI_ROW_SPEED) {
      next->now.cond.speed_kmh = s->base.cond.speed_kmh * (1 + v / 100);
      return commit(s, next, msg, size);
    }
    return set_fraction(s, next, row, v / 100, msg, size);
  }
  if (t[0] == 'L' || t[0] == 'l') {
    if (row.kind == RC_TUI_ROW_SPEED) {
      say(msg, size, "coded levels are for design factors; type a speed in km/h");
      return RC_ERR_RANGE;
    }
    if (rc_parse_double(t + 1, &v) != RC_OK)
      return number_error(t, row, msg, size);
    return set_fraction(s, next, row, s->range * v, msg, size);
  }
  /* "+5" on a row of 320000 N/m must not silently mean 5 N/m: a sign without % is a
   * change or a value only if said so (+5% from the baseline, =5 the value); a minus
   * is a value where the row can be negative (an offset) */
  if (t[0] == '=')
    ++t;
  else if (t[0] == '+' || (t[0] == '-' && !row_may_be_negative(row))) {
    if (t[0] == '+')
      say(msg, size, "'%s' is ambiguous: type %s%% for a change from the baseline, or =%s (or "
          "%s) for the value; value kept", t, t, t + 1, t + 1);
    else
      say(msg, size, "'%s' is ambiguous: type %s%% for a change from the baseline, or =%s for "
          "the value; value kept", t, t, t);
    return RC_ERR_NUMBER;
  }
  if (rc_parse_double(t, &v) != RC_OK)
    return number_error(t, row, msg, size);
  if (row.kind == RC_TUI_ROW_SPEED) {
    next->now.cond.speed_kmh = v;
    if (!(v > 0)) {
      say(msg, size, "speed must be > 0 km/h; value kept");
      return RC_ERR_RANGE;
    }
    return commit(s, next, msg, size);
  }
  return set_physical(s, next, row, v, msg, size);
}

static rc_status set_road(rc_tui_state *s, rc_tui_snapshot *next, const char *t, char *msg,
                          size_t size)
{
  double v;
  const char k = (char)toupper((unsigned char)t[0]);
  if (t[0] && !t[1] && k >= 'A' && k <= 'H') {
    v = rc_road_class_gd0(k);
  } else if (rc_parse_double(t, &v) != RC_OK || !(v > 0)) {
    say(msg, size, "'%s' is not a road (type a class A-H or G_d(n0) in m^3, e.g. 64e-6); "
        "value kept", t);
    return RC_ERR_NUMBER;
  }
  next->now.cond.gd0 = v;
  return commit(s, next, msg, size);
}

static rc_status set_weighting(rc_tui_state *s, rc_tui_snapshot *next, const char *t, char *msg,
                               size_t size)
{
  char lower[16];
  size_t i = 0;
  for (; t[i] && i + 1 < sizeof lower; ++i)
    lower[i] = (char)tolower((unsigned char)t[i]);
  lower[i] = '\0';
  const int w = t[i] ? -1 : rc_weighting_lookup(lower);
  if (w < 0) {
    say(msg, size, "'%s' is not a weighting (wb, wk, wd or none); value kept", t);
    return RC_ERR_UNKNOWN;
  }
  next->now.cond.weighting = (rc_weighting)w;
  return commit(s, next, msg, size);
}

/* "F1:F2" as --band writes it (or F1-F2, F1,F2, F1 F2) in Hz; strtod keeps
 * exponents like 1e-1 whole. */
static rc_status set_band(rc_tui_state *s, rc_tui_snapshot *next, const char *t, char *msg,
                          size_t size)
{
  char *end;
  const double f1 = strtod(t, &end);
  const char *p = end;
  while (*p == ' ')
    ++p;
  if (end != t && (*p == ':' || *p == '-' || *p == ','))
    ++p;
  char *end2;
  const double f2 = strtod(p, &end2);
  while (*end2 == ' ')
    ++end2;
  if (end == t || end2 == p || *end2 || !isfinite(f1) || !isfinite(f2)) {
    say(msg, size, "'%s' is not a band (type F1-F2 in Hz, e.g. 0.5-80); value kept", t);
    return RC_ERR_NUMBER;
  }
  if (!(f1 > 0 && f1 < f2)) {
    say(msg, size, "band must be 0 < F1 < F2 Hz; value kept");
    return RC_ERR_RANGE;
  }
  next->now.cond.f1 = f1;
  next->now.cond.f2 = f2;
  return commit(s, next, msg, size);
}

/* "paper" (eq. 14) or a constant 0..1, as --coherence takes them. */
static rc_status set_coherence(rc_tui_state *s, rc_tui_snapshot *next, const char *t, char *msg,
                               size_t size)
{
  rc_conditions *c = &next->now.cond;
  double v;
  if (!strcasecmp(t, "paper")) {
    c->coherence_model = RC_COHERENCE_PAPER;
    c->coherence = 0;
  } else if (rc_parse_double(t, &v) == RC_OK && v >= 0 && v <= 1) {
    c->coherence_model = RC_COHERENCE_CONSTANT;
    c->coherence = v;
  } else {
    say(msg, size, "'%s' is not a coherence (type paper, or a constant from 0 to 1); value kept",
        t);
    return RC_ERR_NUMBER;
  }
  return commit(s, next, msg, size);
}

rc_status rc_tui_set_text(rc_tui_state *s, rc_tui_row row, const char *text, char *msg,
                          size_t size)
{
  char t[RC_TUI_LINE_MAX];
  trim_copy(text, t, sizeof t);
  if (!t[0]) {
    say(msg, size, "nothing typed; value kept");
    return RC_ERR_NUMBER;
  }
  rc_tui_snapshot next = {s->now, s->base, row, true, false, ""};
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
  case RC_TUI_ROW_PARAM:
  case RC_TUI_ROW_SPEED: return set_numeric_row(s, &next, row, t, msg, size);
  case RC_TUI_ROW_ROAD: return set_road(s, &next, t, msg, size);
  case RC_TUI_ROW_COHERENCE: return set_coherence(s, &next, t, msg, size);
  case RC_TUI_ROW_WEIGHTING: return set_weighting(s, &next, t, msg, size);
  case RC_TUI_ROW_BAND: return set_band(s, &next, t, msg, size);
  }
  return RC_ERR_RANGE;
}

rc_status rc_tui_reset_row(rc_tui_state *s, rc_tui_row row, char *msg, size_t size)
{
  rc_tui_snapshot next = {s->now, s->base, row, true, false, ""};
  rc_conditions *c = &next.now.cond;
  const rc_conditions *b = &s->base.cond;
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
  case RC_TUI_ROW_PARAM:
    for (size_t i = 0; i < RC_N_PARAMS; ++i)
      if (rc_tui_row_has_param(row, i))
        *rc_params_at(&next.now.params, i) = rc_params_get(&s->base.params, i);
    break;
  case RC_TUI_ROW_SPEED: c->speed_kmh = b->speed_kmh; break;
  case RC_TUI_ROW_ROAD: c->gd0 = b->gd0, c->waviness = b->waviness; break;
  case RC_TUI_ROW_COHERENCE: c->coherence_model = b->coherence_model, c->coherence = b->coherence; break;
  case RC_TUI_ROW_WEIGHTING: c->weighting = b->weighting; break;
  case RC_TUI_ROW_BAND: c->f1 = b->f1, c->f2 = b->f2; break;
  }
  return commit(s, &next, msg, size);
}

rc_status rc_tui_reset_all(rc_tui_state *s)
{
  rc_tui_snapshot next = {s->base, s->base, {0, 0}, false, false, "reset all to the baseline"};
  return commit(s, &next, NULL, 0);
}

rc_status rc_tui_make_baseline(rc_tui_state *s)
{
  rc_tui_snapshot next = {s->now, s->now, {0, 0}, false, false, "new baseline"};
  return commit(s, &next, NULL, 0);
}

rc_status rc_tui_apply(rc_tui_state *s, const rc_tui_point *now, const char *what, char *msg,
                       size_t size)
{
  rc_tui_snapshot next = {*now, s->base, {0, 0}, false, false, ""};
  snprintf(next.what, sizeof next.what, "%s", what);
  return commit(s, &next, msg, size);
}

rc_status rc_tui_replace(rc_tui_state *s, const rc_tui_point *now, char *msg, size_t size)
{
  return rc_tui_apply(s, now, "open file", msg, size);
}
