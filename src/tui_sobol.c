/* The Sobol key (issue 14): the core's Sobol study (sensitivity.h, as `ridecomfort
 * sensitivity --method sobol` runs it) of the seat and rail over the 13 factor
 * groups, each uniform on 1 +- the workbench's range, for the current design at the
 * current conditions. It runs on a thread of its own (the evaluations on OpenMP's
 * threads under it) while the workbench goes on taking keys and recomputing; the
 * status line counts its runs, Esc cancels it, and the panel under the ride values
 * shows S1 and ST with their bootstrap intervals, by ST, when it is done. */
#include <config.h>

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_io.h"
#include "sensitivity.h"
#include "tui_app.h"

/* Base samples: N (k + 2) = 7680 evaluations of about 0.3 ms, two to three seconds
 * on two cores (BENCHMARKS.md); the Sobol sequence's own balance wants a power of 2. */
#define SOBOL_N 512
#define SOBOL_K RC_N_FACTORS
#define SOBOL_RUNS ((size_t)SOBOL_N * (SOBOL_K + 2))

/* What a study was run for, and what it found. */
typedef struct {
  rc_params params;
  rc_conditions cond;
  double range;
  rc_sobol_index idx[RC_TUI_N_RESP][SOBOL_K];
  size_t order[RC_TUI_N_RESP][SOBOL_K];   /* by decreasing ST, ties in factor order */
  double seconds;
} sobol_result;

typedef struct {
  pthread_t thread;
  volatile size_t groups_done;   /* base samples evaluated (atomic) */
  volatile bool finished;        /* the thread's last act (release) */
  volatile bool cancel;          /* Esc: the evaluations left fail at once */
  rc_status status;
  rc_sens_model inner;           /* the vehicle's model, wrapped to see cancel */
  sobol_result r;
} sobol_job;

struct rc_tui_sobol {
  sobol_job *job;                /* running, or finished and not yet collected */
  sobol_result last;
  bool have_last;
};

/* --------------------------------------------------------- the thread */

static void on_progress(void *ctx, size_t done, size_t total)
{
  (void)total;
  sobol_job *j = ctx;
  __atomic_store_n(&j->groups_done, done, __ATOMIC_RELAXED);
}

/* The vehicle's evaluation, unless Esc has cancelled the study: then every point
 * left fails at once and rc_sens_evaluate returns. */
static rc_status eval_unless_cancelled(void *ctx, void *work, const double *x, double *y)
{
  sobol_job *j = ctx;
  if (__atomic_load_n(&j->cancel, __ATOMIC_RELAXED))
    return RC_ERR_RANGE;
  return j->inner.eval(j->inner.ctx, work, x, y);
}

static void *work_alloc(void *ctx)
{
  sobol_job *j = ctx;
  return j->inner.work_alloc(j->inner.ctx);
}

/* by decreasing ST, ties in factor order (a stable insertion, as the CLI sorts) */
static void order_by_st(const rc_sobol_index *idx, size_t *order)
{
  for (size_t i = 0; i < SOBOL_K; ++i) {
    size_t at = i;
    while (at > 0 && idx[order[at - 1]].st < idx[i].st) {
      order[at] = order[at - 1];
      --at;
    }
    order[at] = i;
  }
}

static rc_status study(sobol_job *j)
{
  rc_sens_target targets[SOBOL_K];
  rc_sens_input inputs[SOBOL_K];
  for (int f = 0; f < SOBOL_K; ++f) {
    targets[f] = (rc_sens_target){0, f};
    inputs[f] = (rc_sens_input){RC_SENS_UNIFORM, 1 - j->r.range, 1 + j->r.range};
  }
  const rc_sens_vehicle v = {.base = &j->r.params, .k = SOBOL_K, .targets = targets,
                             .inputs = inputs, .cond = j->r.cond,
                             .speeds = &j->r.cond.speed_kmh, .n_speeds = 1};
  rc_status st = rc_sens_vehicle_model(&v, &j->inner);
  if (st != RC_OK)
    return st;
  rc_sens_model m = j->inner;
  m.eval = eval_unless_cancelled;
  m.ctx = j;
  m.work_alloc = j->inner.work_alloc ? work_alloc : NULL;
  double *u = malloc(SOBOL_RUNS * SOBOL_K * sizeof *u);
  double *y = malloc(SOBOL_RUNS * m.n_out * sizeof *y);
  st = u && y ? rc_sens_sobol_points(SOBOL_K, SOBOL_N, u) : RC_ERR_NOMEM;
  rc_sens_run_opts ro;
  rc_sens_run_opts_default(&ro);
  ro.progress = on_progress;
  ro.progress_ctx = j;
  if (st == RC_OK)
    st = rc_sens_evaluate(&m, u, SOBOL_N, SOBOL_K + 2, &ro, y, NULL);
  rc_sobol_opts so;
  rc_sobol_opts_default(&so);   /* the CLI's: 1000 resamples, 95 %, seed 1 */
  static const rc_output outs[RC_TUI_N_RESP] = {RC_OUT_SEAT, RC_OUT_RAIL};
  for (int r = 0; st == RC_OK && r < RC_TUI_N_RESP; ++r) {
    st = rc_sobol_indices(SOBOL_K, SOBOL_N, m.n_out, (size_t)outs[r], y, &so, j->r.idx[r], NULL,
                          NULL);
    order_by_st(j->r.idx[r], j->r.order[r]);
  }
  free(u);
  free(y);
  return st;
}

static void *run_study(void *arg)
{
  sobol_job *j = arg;
  const double t0 = rc_io_now();
  j->status = study(j);
  j->r.seconds = rc_io_now() - t0;
  __atomic_store_n(&j->finished, true, __ATOMIC_RELEASE);
  return NULL;
}

/* ------------------------------------------------------------ the keys */

static struct rc_tui_sobol *sobol_of(app *a)
{
  if (!a->sobol)
    a->sobol = calloc(1, sizeof *a->sobol);
  return a->sobol;
}

static bool running(const app *a)
{
  return a->sobol && a->sobol->job;
}

/* Whether the last result is for the design, conditions and range now. */
static bool current(const app *a)
{
  const struct rc_tui_sobol *s = a->sobol;
  return s && s->have_last && !memcmp(&s->last.params, &a->st.now.params, sizeof s->last.params) &&
         !memcmp(&s->last.cond, &a->st.now.cond, sizeof s->last.cond) &&
         s->last.range == a->st.range;
}

void rc_tui_sobol_free(app *a)
{
  if (running(a)) {
    __atomic_store_n(&a->sobol->job->cancel, true, __ATOMIC_RELAXED);
    pthread_join(a->sobol->job->thread, NULL);
    free(a->sobol->job);
  }
  free(a->sobol);
  a->sobol = NULL;
}

/* The panel under the ride values (where the modes were too). */
static void show_panel(app *a, bool on)
{
  a->panel = on ? RC_TUI_PANEL_SOBOL : RC_TUI_PANEL_EFFECTS;
  if (a->show_modes) {
    a->show_modes = false;
    rc_tui_layout_compute(LINES, COLS, false, &a->lay);
  }
}

static next_step start(app *a, struct rc_tui_sobol *s)
{
  sobol_job *j = s->job = calloc(1, sizeof *j);
  if (!j) {
    rc_tui_tell(a, true, "out of memory");
    return NEXT_REDRAW;
  }
  j->r.params = a->st.now.params;
  j->r.cond = a->st.now.cond;
  j->r.range = a->st.range;
  if (pthread_create(&j->thread, NULL, run_study, j) != 0) {
    free(j);
    s->job = NULL;
    rc_tui_tell(a, true, "cannot start the Sobol study's thread");
    return NEXT_REDRAW;
  }
  show_panel(a, true);
  rc_tui_tell(a, false, "Sobol study, N = %d (%zu runs), started; keys go on, Esc cancels",
              SOBOL_N, SOBOL_RUNS);
  return NEXT_RECOMPUTE;   /* the panel may take the modes' place: the PSD resized */
}

/* S: the Sobol panel, with a study for the current design when the panel has none
 * (or one for an earlier design); S again hides it. */
next_step rc_tui_act_sobol(app *a)
{
  struct rc_tui_sobol *s = sobol_of(a);
  if (!s) {
    rc_tui_tell(a, true, "out of memory");
    return NEXT_REDRAW;
  }
  const bool shown = a->panel == RC_TUI_PANEL_SOBOL && !a->show_modes;
  if (shown && (s->job || current(a))) {
    show_panel(a, false);
    rc_tui_tell(a, false, "Sobol panel hidden%s; S shows it", s->job ? " (the study goes on)" : "");
    return NEXT_REDRAW;
  }
  if (s->job || current(a)) {
    show_panel(a, true);
    return NEXT_RECOMPUTE;
  }
  return start(a, s);
}

/* Esc: cancel the Sobol study that runs. */
next_step rc_tui_act_sobol_cancel(app *a)
{
  if (!running(a)) {
    rc_tui_tell(a, false, "Esc cancels a Sobol study (S); none runs");
    return NEXT_REDRAW;
  }
  __atomic_store_n(&a->sobol->job->cancel, true, __ATOMIC_RELAXED);   /* ends within a run */
  pthread_join(a->sobol->job->thread, NULL);
  free(a->sobol->job);
  a->sobol->job = NULL;
  rc_tui_tell(a, false, "Sobol study cancelled%s", a->sobol->have_last ? "; the panel keeps the last one" : "");
  return NEXT_REDRAW;
}

/* 1 when the status line has the study's progress, 2 when it is done, else 0. */
static int sobol_poll(app *a)
{
  if (!running(a))
    return 0;
  struct rc_tui_sobol *s = a->sobol;
  sobol_job *j = s->job;
  if (!__atomic_load_n(&j->finished, __ATOMIC_ACQUIRE)) {
    const size_t done = __atomic_load_n(&j->groups_done, __ATOMIC_RELAXED);
    rc_tui_tell(a, false, "Sobol %zu/%zu runs; Esc cancels", done * (SOBOL_K + 2), SOBOL_RUNS);
    return 1;
  }
  pthread_join(j->thread, NULL);
  if (j->status != RC_OK)
    rc_tui_tell(a, true, "Sobol study failed: %s", rc_strerror(j->status));
  else {
    s->last = j->r;
    s->have_last = true;
    const sobol_result *r = &s->last;
    const size_t ts = r->order[RC_TUI_SEAT][0], tr = r->order[RC_TUI_RAIL][0];
    rc_tui_tell(a, false, "Sobol N = %d done in %.1f s: seat led by %s (ST %.4f), rail by %s "
                "(ST %.4f)%s", SOBOL_N, r->seconds, rc_factor_table[ts].name,
                r->idx[RC_TUI_SEAT][ts].st, rc_factor_table[tr].name, r->idx[RC_TUI_RAIL][tr].st,
                a->panel == RC_TUI_PANEL_SOBOL ? "" : "; S shows all");
  }
  free(j);
  s->job = NULL;
  return 2;
}

/* The audit's end first: its verdict is the message logged, and the study's news
 * waits for the next poll (a quarter second) rather than overwrite it. */
int rc_tui_background_poll(app *a)
{
  const int audit = rc_tui_audit_poll(a);
  if (audit == 2)
    return audit;
  const int sobol = sobol_poll(a);
  return sobol ? sobol : audit;
}

/* ----------------------------------------------------------- the panel */

/* One factor's row: S1 and ST with their intervals (S1's where there is room). */
static void draw_index_row(int y, const rc_tui_rect *r, int f, const rc_sobol_index *x,
                           bool wide, attr_t at)
{
  if (wide)
    rc_tui_putf(y, r->x, r->w, at, "%-5s %7.4f ±%.4f %6.4f ±%.4f", rc_factor_table[f].name,
                x->s1, x->s1_conf, x->st, x->st_conf);
  else
    rc_tui_putf(y, r->x, r->w, at, "%-5s %7.4f %6.4f ±%.4f", rc_factor_table[f].name, x->s1,
                x->st, x->st_conf);
}

void rc_tui_draw_sobol(app *a, const rc_tui_rect *r)
{
  static const char *const names[RC_TUI_N_RESP] = {"seat", "rail"};
  const struct rc_tui_sobol *s = a->sobol;
  const int resp = a->psd_resp;
  rc_tui_putf(r->y, r->x, r->w, a->attrs[ROLE_HEADER], "Sobol N=%d ±%g%% %s", SOBOL_N,
              100 * a->st.range, names[resp]);
  int y = r->y + 1;
  const int end = r->y + r->h;
  if (s && s->job) {
    const size_t done = __atomic_load_n(&s->job->groups_done, __ATOMIC_RELAXED);
    rc_tui_putf(y++, r->x, r->w, a->attrs[ROLE_NOW], "running: %zu/%zu runs; Esc", done * (SOBOL_K + 2),
                SOBOL_RUNS);
  }
  if (!s || !s->have_last) {
    if (y < end)
      rc_tui_put(y, r->x, r->w, A_NORMAL, s && s->job ? "S1, ST by factor when done" : "S runs the study");
    return;
  }
  const bool stale = !current(a);
  if (stale && y < end)
    rc_tui_put(y++, r->x, r->w, A_DIM, s->job ? "below: an earlier design" : "earlier design: S reruns");
  const bool wide = r->w >= 36;
  if (y < end)
    rc_tui_put(y++, r->x, r->w, A_UNDERLINE,
               wide ? "input      S1     ±      ST     ±" : "input      S1     ST     ±ST");
  const attr_t at = stale ? A_DIM : A_NORMAL;
  for (int t = 0; t < SOBOL_K && y < end; ++t, ++y) {
    const int f = (int)s->last.order[resp][t];
    if (y == end - 1 && t < SOBOL_K - 1) {   /* the rest will not fit: say how many */
      rc_tui_putf(y, r->x, r->w, A_DIM, "%d more below; a taller window", SOBOL_K - t);
      break;
    }
    draw_index_row(y, r, f, &s->last.idx[resp][f], wide, at);
  }
}
