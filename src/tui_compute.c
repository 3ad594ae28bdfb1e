/* What the workbench shows, from the core library: the ride now and at the
 * baseline, the PSD samples, the modes, and the paper's 32-run main-effects study
 * around the current design. No I/O, no curses. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "doe.h"
#include "tui.h"

struct rc_tui_doe {
  rc_design *design;       /* the paper's 2^(13-8), standard order */
  rc_doe_fit *fit;
  double responses[RC_DOE_PAPER_RUNS * RC_N_RESPONSES];   /* rc_study_run's layout */
  double y[RC_TUI_N_FITS][RC_DOE_PAPER_RUNS];
};

static void doe_free(struct rc_tui_doe *d)
{
  if (!d)
    return;
  rc_design_free(d->design);
  rc_doe_fit_free(d->fit);
  free(d);
}

static struct rc_tui_doe *doe_alloc(void)
{
  struct rc_tui_doe *d = calloc(1, sizeof *d);
  if (!d)
    return NULL;
  if (rc_design_paper(&d->design) != RC_OK ||
      !(d->fit = rc_doe_fit_alloc(d->design->n_runs, d->design->n_cols))) {
    doe_free(d);
    return NULL;
  }
  return d;
}

rc_tui_model *rc_tui_model_alloc(void)
{
  rc_tui_model *m = calloc(1, sizeof *m);
  if (!m)
    return NULL;
  m->ev = rc_eval_alloc();
  m->modal_now = rc_modal_alloc();
  m->modal_base = rc_modal_alloc();
  m->doe = doe_alloc();
  if (!m->ev || !m->modal_now || !m->modal_base || !m->doe) {
    rc_tui_model_free(m);
    return NULL;
  }
  return m;
}

void rc_tui_model_free(rc_tui_model *m)
{
  if (!m)
    return;
  rc_eval_free(m->ev);
  rc_modal_free(m->modal_now);
  rc_modal_free(m->modal_base);
  doe_free(m->doe);
  free(m);
}

rc_status rc_tui_compute_ride(rc_tui_model *m, const rc_tui_state *s)
{
  if (!m->base_valid || memcmp(&m->base_done, &s->base, sizeof s->base)) {
    rc_status st = rc_eval_run(m->ev, m->modal_base, &s->base.params, &s->base.cond, &m->base);
    if (st != RC_OK)
      return st;
    rc_modal_modes(m->modal_base, m->base_modes);
    rc_triangle_of(&m->base, rc_modal_static(m->modal_base), &s->base.limits, &m->tri_base);
    m->base_done = s->base;
    m->base_valid = true;
  }
  rc_status st = rc_eval_run(m->ev, m->modal_now, &s->now.params, &s->now.cond, &m->now);
  if (st != RC_OK)
    return st;
  rc_modal_modes(m->modal_now, m->modes);
  rc_triangle_of(&m->now, rc_modal_static(m->modal_now), &s->now.limits, &m->tri_now);
  m->effects.stale = true;
  m->matrix.valid = false;   /* redone after the study, cell by cell */
  m->matrix.done = 0;
  m->matrix.error[0] = '\0';   /* until the study has run on this state */
  return RC_OK;
}

/* Both curves on the current band's axis: the baseline at its own conditions. */
void rc_tui_compute_psd(rc_tui_model *m, const rc_tui_state *s, size_t n)
{
  static const rc_output outs[RC_TUI_N_RESP] = {RC_OUT_SEAT, RC_OUT_RAIL};
  if (n > RC_TUI_PSD_MAX)
    n = RC_TUI_PSD_MAX;
  if (n < 2)
    n = 2;
  const double f1 = s->now.cond.f1, f2 = s->now.cond.f2;
  m->n_psd = n;
  for (size_t i = 0; i < n; ++i) {
    const double f = f1 * pow(f2 / f1, (double)i / (n - 1));
    m->psd_f[i] = f;
    for (int r = 0; r < RC_TUI_N_RESP; ++r) {
      m->psd_now[r][i] = rc_eval_psd(m->modal_now, &s->now.cond, outs[r], f);
      m->psd_base[r][i] = rc_eval_psd(m->modal_base, &s->base.cond, outs[r], f);
    }
  }
}

static void rank_factors(const double *effect, int *rank)
{
  for (int i = 0; i < RC_N_FACTORS; ++i)
    rank[i] = i;
  /* insertion sort by |effect|, largest first: 13 entries */
  for (int i = 1; i < RC_N_FACTORS; ++i) {
    const int k = rank[i];
    int j = i;
    while (j > 0 && fabs(effect[rank[j - 1]]) < fabs(effect[k]))
      rank[j] = rank[j - 1], --j;
    rank[j] = k;
  }
}

/* Fit response j of the study's runs into slot r of the effects; seat and rail
 * also get the summary in words. */
static rc_status fit_response(rc_tui_model *m, const rc_tui_state *s, int r, int j)
{
  struct rc_tui_doe *d = m->doe;
  rc_tui_effects *e = &m->effects;
  for (size_t run = 0; run < d->design->n_runs; ++run)
    d->y[r][run] = d->responses[run * RC_N_RESPONSES + (size_t)j];
  rc_doe_options opt;
  rc_doe_options_default(&opt);
  rc_status st = rc_doe_fit_compute(d->fit, d->design, d->y[r], &opt);
  if (st != RC_OK)
    return st;
  for (size_t c = 0; c < d->design->n_cols; ++c) {
    const rc_factor f = d->design->factor[c];
    const int t = rc_doe_fit_find(d->fit, (uint64_t)1 << c);
    if (f == RC_FACTOR_NONE || t < 0)
      continue;
    e->effect[r][f] = d->fit->terms[t].effect;
    e->t[r][f] = d->fit->terms[t].t;
    e->significant[r][f] = d->fit->terms[t].significant;
  }
  rank_factors(e->effect[r], e->rank[r]);
  if (r >= RC_TUI_N_RESP)
    return RC_OK;
  /* the effects panel ranks them all; at 80x24 the summary's three lines hold the
   * strongest effect and the sentence that says what it means */
  rc_doe_summary_brief(d->fit, d->design, rc_response_names[j], s->now.cond.speed_kmh, s->range,
                       rc_response_units[j], 1, e->summary[r], sizeof e->summary[r]);
  return RC_OK;
}

/* Only the response shown is fitted beyond seat and rail: the runs have them all. */
rc_status rc_tui_fit_chosen(rc_tui_model *m, const rc_tui_state *s)
{
  rc_tui_effects *e = &m->effects;
  const int j = s->effects_response;
  e->chosen = -1;
  if (j == RC_RESP_SEAT || j == RC_RESP_RAIL || j < 0 || j >= RC_N_RESPONSES || !e->valid ||
      e->stale)
    return RC_OK;
  const rc_status st = fit_response(m, s, RC_TUI_CHOSEN, j);
  if (st != RC_OK) {
    snprintf(e->error, sizeof e->error, "main effects: analysis of %s: %s", rc_response_names[j],
             rc_strerror(st));
    e->valid = false;
    return st;
  }
  e->chosen = j;
  return RC_OK;
}

/* The DOE library runs the study (on every core) and fits it, as `ridecomfort doe`
 * does for the paper's design, around the current point instead of the nominal. */
rc_status rc_tui_compute_effects(rc_tui_model *m, const rc_tui_state *s)
{
  struct rc_tui_doe *d = m->doe;
  rc_tui_effects *e = &m->effects;
  e->valid = false;
  e->stale = false;
  e->error[0] = '\0';
  e->chosen = -1;
  e->n_runs = d->design->n_runs;
  rc_study study;
  rc_study_init(&study, &s->now.params, &s->now.cond.speed_kmh, 1);
  study.cond = s->now.cond;
  study.range = s->range;
  size_t failed = 0;
  rc_status st = rc_study_run(d->design, &study, d->responses, &failed);
  if (st != RC_OK) {
    /* e.g. a level that takes a stiffness through zero (range >= 1) */
    snprintf(e->error, sizeof e->error, "main effects: run %zu: %s", failed + 1, rc_strerror(st));
    return st;
  }
  st = fit_response(m, s, RC_TUI_SEAT, RC_RESP_SEAT);
  if (st == RC_OK)
    st = fit_response(m, s, RC_TUI_RAIL, RC_RESP_RAIL);
  if (st != RC_OK) {
    snprintf(e->error, sizeof e->error, "main effects: analysis: %s", rc_strerror(st));
    return st;
  }
  e->valid = true;
  return rc_tui_fit_chosen(m, s);
}

/* ------------------------------------------------------ conditions matrix */

const double rc_tui_matrix_speeds[RC_TUI_MATRIX_SPEEDS] = {30, 60, 90};
const char rc_tui_matrix_roads[RC_TUI_MATRIX_ROADS] = {'B', 'C', 'D'};

/* One cell: the conditions of the design with the cell's speed and road class. */
static rc_status matrix_cell(rc_tui_model *m, const rc_modal *modal, const rc_conditions *c,
                             size_t i, size_t j, double *seat, double *rail)
{
  rc_conditions cell = *c;
  cell.speed_kmh = rc_tui_matrix_speeds[i];
  cell.gd0 = rc_road_class_gd0(rc_tui_matrix_roads[j]);
  cell.waviness = 2;   /* ISO 8608's classes */
  rc_result r;
  const rc_status st = rc_eval_modal(m->ev, modal, &cell, &r);
  *seat = r.seat_rms;
  *rail = r.rail_rms;
  return st;
}

rc_status rc_tui_compute_matrix(rc_tui_model *m, const rc_tui_state *s, bool (*interrupt)(void *),
                                void *ctx)
{
  rc_tui_matrix *x = &m->matrix;
  const size_t n = RC_TUI_MATRIX_SPEEDS * RC_TUI_MATRIX_ROADS;
  x->error[0] = '\0';
  /* the modal forms of now and base are those of the last ride computation */
  for (; x->done < n; ++x->done) {
    if (interrupt && interrupt(ctx))
      return RC_OK;
    const size_t i = x->done / RC_TUI_MATRIX_ROADS, j = x->done % RC_TUI_MATRIX_ROADS;
    rc_status st = matrix_cell(m, m->modal_now, &s->now.cond, i, j, &x->now[RC_TUI_SEAT][i][j],
                               &x->now[RC_TUI_RAIL][i][j]);
    if (st == RC_OK)
      st = matrix_cell(m, m->modal_base, &s->base.cond, i, j, &x->base[RC_TUI_SEAT][i][j],
                       &x->base[RC_TUI_RAIL][i][j]);
    if (st != RC_OK) {
      snprintf(x->error, sizeof x->error, "matrix: %g km/h, road %c: %s", rc_tui_matrix_speeds[i],
               rc_tui_matrix_roads[j], rc_strerror(st));
      return st;
    }
  }
  x->valid = true;
  return RC_OK;
}
