/* The frequency figures of plot, report and the workbench: the acceleration PSD
 * (psd), the transmissibility from the wheels (transfer), the road input (road)
 * and the weightings themselves (weighting). Drawn on cli_figure.c's canvas.
 *
 * Style (issue 15): every pair of curves differs in dash, width or marker as well
 * as colour, so a greyscale print keeps them apart; legends sit outside the frame. */
#include <config.h>

#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_figure_priv.h"
#include "cli_plot_breakdown.h"

#define NF RC_FIG_NF

static const rc_output seat_and_rail[2] = {RC_OUT_SEAT, RC_OUT_RAIL};
static const char *const seat_and_rail_words[2] = {"seat", "seat rail"};

/* ------------------------------------------------------------ psd */

static const char *rms_note(rc_fig_canvas *cv, const char *what, double rms)
{
  return rc_fig_text(cv, "%s (%.3f m/s² r.m.s.)", what, rms);
}

/* The PSD of output `out` of `md`, weighted by w (RC_WEIGHT_NONE: unweighted). */
static void psd_curve(const rc_modal *md, const rc_conditions *c, rc_output out, rc_weighting w,
                      const double *f, double *y)
{
  for (size_t i = 0; i < NF; ++i) {
    double g = rc_weighting_magnitude(w, f[i]);
    y[i] = rc_eval_psd(md, c, out, f[i]) * g * g;
  }
}

/* The mode labels' heights (graph y) on the PSD panel: labels whose text would run
 * into each other on the log frequency axis are stacked a row higher
 * (rc_plot_label_rows). A label starts RC_FIG_MARK_OFFSET above its mode and is its
 * shown characters 0.6 of its font wide. The frame is the figure less margins of
 * RC_FIG_MARGIN_CHARS characters across (y label and tics on the left; the
 * cumulative axis on the right: 10 and 21 measured at 900x620) and
 * RC_FIG_MARGIN_LINES lines down (title, a key of up to six rows, tics, x label,
 * footer): a little smaller than gnuplot draws it at 900x620 and 480x360, so the
 * estimate errs towards more room. Rows are 1.6 lines apart, at least 0.055 of the
 * frame, the first a row above the band names at 0.04. */
#define RC_FIG_MARK_OFFSET 1.03
#define RC_FIG_MARK_SCALE 0.8
#define RC_FIG_MARGIN_CHARS 32
#define RC_FIG_MARGIN_LINES 16
static void mark_label_heights(const rc_plot_figure *fig, const rc_conditions *c,
                               const rc_psd_breakdown *pb, double *y)
{
  const double main_font = fig->font_size > 0 ? fig->font_size : 12;
  const double font = main_font * RC_FIG_MARK_SCALE;
  const double points = fig->format == RC_PLOT_SVG ? 1 / 1.25 : 1;   /* per pixel */
  const double frame_w = fmax(50, fig->width * points - RC_FIG_MARGIN_CHARS * 0.6 * main_font);
  const double frame_h = fmax(50, fig->height * points - RC_FIG_MARGIN_LINES * 1.25 * main_font);
  const double decades_per_point = log10(c->f2 / c->f1) / frame_w;
  double start[RC_PSD_MARKS], width[RC_PSD_MARKS];
  size_t row[RC_PSD_MARKS];
  for (size_t k = 0; k < pb->n_marks; ++k) {
    start[k] = log10(pb->mark_hz[k] * RC_FIG_MARK_OFFSET);
    width[k] = (double)rc_plot_shown_chars(pb->mark_text[k]) * 0.6 * font * decades_per_point;
  }
  rc_plot_label_rows(start, width, pb->n_marks, 0.6 * font * decades_per_point, row);
  const double step = fmax(0.055, 1.6 * font / frame_h);
  for (size_t k = 0; k < pb->n_marks; ++k)
    y[k] = 0.04 + step * (double)(row[k] + 1);
}

/* psd --breakdown (issue 15, cli_plot_breakdown.c): the bands shaded and named at
 * the foot, the modes holding most of the seat's mean square marked, the cumulative
 * r.m.s. on the right-hand axis, long-dashed (seat) and dash-dot-dotted (rail): no
 * other curve of the figure has those dashes. */
static int psd_breakdown(rc_fig_canvas *cv, rc_fig_engine *e, rc_plot_panel *p, const double *f)
{
  const rc_bands *bands = e->o->bands.n_bands ? &e->o->bands : NULL;   /* NULL: defaults */
  rc_psd_breakdown *pb = rc_plot_psd_breakdown(e->ev, e->modal, &e->o->m.cond, bands, f, NF,
                                               e->msg, sizeof e->msg);
  if (!pb)
    return RC_EXIT_FAILURE;
  cv->owned = pb;
  p->bands = pb->bands, p->n_bands = pb->n_bands;
  for (size_t k = 0; k < pb->n_bands; ++k)
    rc_fig_label(cv, pb->band_text[k], pb->band_mid[k], 0.04, RC_PLOT_GRAPH_Y, 0)->scale = 0.8;
  double y[RC_PSD_MARKS];
  mark_label_heights(&cv->fig, &e->o->m.cond, pb, y);
  for (size_t k = 0; k < pb->n_marks; ++k) {
    rc_fig_rule(cv, pb->mark_hz[k], 1, RC_PLOT_GREY, RC_PLOT_DOTTED, 1.2);
    rc_fig_label(cv, pb->mark_text[k], pb->mark_hz[k] * RC_FIG_MARK_OFFSET, y[k],
                 RC_PLOT_GRAPH_Y, -1)->scale = RC_FIG_MARK_SCALE;
  }
  static const rc_plot_color col[2] = {RC_PLOT_BLUE, RC_PLOT_VERMILLION};
  static const int dash[2] = {RC_PLOT_LONGDASH, RC_PLOT_DASHDOTDOT};
  for (int o = 0; o < 2; ++o)
    rc_fig_series(cv, RC_PLOT_LINES_Y2, f, pb->cum[o], NF, col[o], dash[o],
                  pb->cum_title[o])->width = 1.6;
  p->y2label = "Cumulative r.m.s. from the band start (m/s²)";
  /* zero a sixth of the way up: the curves rise clear of the labels at the foot */
  p->y2max = 1.5 * pb->cum_top;
  p->y2min = -0.2 * p->y2max;
  return RC_EXIT_OK;
}

/* The PSD axis of a unit: its words and the unit squared per Hz. */
static const char *psd_axis_label(const char *unit)
{
  return !strcmp(unit, "m/s^2")     ? "Acceleration PSD ((m/s²)²/Hz)"
         : !strcmp(unit, "rad/s^2") ? "Angular acceleration PSD ((rad/s²)²/Hz)"
         : !strcmp(unit, "N")       ? "Force PSD (N²/Hz)"
         : !strcmp(unit, "m")       ? "Displacement PSD (m²/Hz)"
                                    : "PSD of a ratio (1/Hz)";
}

/* "tyre_load_1 (1.23e+03 N r.m.s.)": the unweighted r.m.s. in the output's unit. */
static const char *output_rms_note(rc_fig_canvas *cv, rc_output out, const char *what,
                                   double rms)
{
  const char *unit = rc_output_units[out];
  const char *u = !strcmp(unit, "m/s^2") ? " m/s²" : !strcmp(unit, "rad/s^2") ? " rad/s²"
                  : !strcmp(unit, "1")   ? ""
                                         : rc_fig_text(cv, " %s", unit);
  return rc_fig_text(cv, "%s (%.4g%s r.m.s.)", what, rms, u);
}

/* plot psd --output (issue 11): the PSDs of the chosen outputs, one unit. Only seat and
 * rail are weighted (as eval weights them), with their unweighted spectra beside; every
 * other output is drawn weighting-free, with its r.m.s., and the figure carries no
 * comfort band or weighting shading: its subtitle says "unweighted" unless a weighted
 * seat or rail is drawn. */
static int build_psd_outputs(rc_fig_canvas *cv, rc_fig_engine *e, const rc_result *res,
                             const rc_result *bres)
{
  const rc_fig_opts *o = e->o;
  const rc_conditions *c = &o->m.cond;
  int any_weighted = 0;
  for (size_t k = 0; k < o->n_outputs; ++k)
    any_weighted |= c->weighting != RC_WEIGHT_NONE &&
                    (o->outputs[k] == RC_OUT_SEAT || o->outputs[k] == RC_OUT_RAIL);
  rc_cli_model *shown = malloc(sizeof *shown);   /* the subtitle's conditions */
  if (!shown)
    return rc_fig_fail(e, "out of memory");
  *shown = o->m;
  if (!any_weighted)
    shown->cond.weighting = RC_WEIGHT_NONE;
  const char *what = o->n_outputs == 1
                         ? rc_fig_text(cv, "PSD of the %s (%s)", rc_output_descriptions[o->outputs[0]],
                                       rc_fig_verbatim_markup(cv, rc_output_names[o->outputs[0]]))
                         : "PSD of each output";
  rc_plot_panel *p = rc_fig_panel(cv, rc_fig_titled(cv, what, shown), "Frequency (Hz)",
                                  psd_axis_label(rc_output_units[o->outputs[0]]));
  free(shown);
  rc_fig_log_axes(cv, p, c->f1, c->f2);
  p->key = RC_PLOT_KEY_ABOVE;
  double *f = cv->grid;
  rc_fig_log_grid(c->f1, c->f2, f, NF);
  static const rc_plot_color col[RC_FIG_PSD_OUTPUTS] = {RC_PLOT_BLUE, RC_PLOT_VERMILLION,
                                                        RC_PLOT_GREEN, RC_PLOT_PURPLE};
  static const int dash[RC_FIG_PSD_OUTPUTS] = {RC_PLOT_SOLID, RC_PLOT_DASHED, RC_PLOT_DASHDOT,
                                               RC_PLOT_LONGDASH};
  static const int dash_u[2] = {RC_PLOT_DOTTED, RC_PLOT_SPARSEDOT};
  static const rc_plot_mark mark[RC_FIG_PSD_OUTPUTS] = {RC_PLOT_MARK_CIRCLE, RC_PLOT_MARK_SQUARE,
                                                        RC_PLOT_MARK_TRIANGLE, RC_PLOT_MARK_DIAMOND};
  const char *changed = e->base_modal ? rc_fig_baseline_words(cv, e) : NULL;
  size_t companions = 0;
  for (size_t k = 0; k < o->n_outputs; ++k) {
    const rc_output out = o->outputs[k];
    const char *name = rc_fig_verbatim_markup(cv, rc_output_names[out]);
    const int weighted = c->weighting != RC_WEIGHT_NONE && (out == RC_OUT_SEAT || out == RC_OUT_RAIL);
    const rc_weighting w = weighted ? c->weighting : RC_WEIGHT_NONE;
    const char *wl = rc_weighting_markups[c->weighting];
    double *y = rc_fig_curve(cv, NULL);
    psd_curve(e->modal, c, out, w, f, y);
    rc_fig_series(cv, RC_PLOT_LINES, f, y, NF, col[k], dash[k],
                  weighted ? rms_note(cv, rc_fig_text(cv, "%s, %s", name, wl),
                                      out == RC_OUT_SEAT ? res->seat_rms : res->rail_rms)
                           : output_rms_note(cv, out, rc_fig_text(cv, "%s, unweighted", name),
                                             res->unweighted[out]));
    if (weighted) {   /* the unweighted spectrum beside the weighted one, thin */
      double *u = rc_fig_curve(cv, NULL);
      psd_curve(e->modal, c, out, RC_WEIGHT_NONE, f, u);
      rc_fig_series(cv, RC_PLOT_LINES, f, u, NF, col[k], dash_u[companions++ % 2],
                    rc_fig_text(cv, "%s, unweighted", name))->width = 1.3;
    }
    if (e->base_modal) {
      double *b = rc_fig_curve(cv, NULL);
      psd_curve(e->base_modal, c, out, w, f, b);
      const double brms = weighted ? (out == RC_OUT_SEAT ? bres->seat_rms : bres->rail_rms)
                                   : bres->unweighted[out];
      const char *who = rc_fig_text(cv, "%s: %s, %s", k ? "baseline" : changed, name,
                                    weighted ? wl : "unweighted");
      rc_plot_series *s = rc_fig_series(cv, RC_PLOT_LINES, f, b, NF, col[k], dash[k],
                                        weighted ? rms_note(cv, who, brms)
                                                 : output_rms_note(cv, out, who, brms));
      s->width = 1.4;
      s->mark = mark[k];
    }
  }
  rc_fig_clip_log_y(p, 6);
  return RC_EXIT_OK;
}

int rc_fig_build_psd(rc_fig_canvas *cv, rc_fig_engine *e)
{
  const rc_cli_model *m = &e->o->m;
  const rc_conditions *c = &m->cond;
  rc_result res, bres;
  rc_status s = rc_eval_modal(e->ev, e->modal, c, &res);
  if (s == RC_OK && e->base_modal)
    s = rc_eval_modal(e->ev, e->base_modal, c, &bres);
  if (s != RC_OK)
    return rc_fig_fail(e, "the PSD could not be computed: %s", rc_strerror(s));
  if (e->o->n_outputs)
    return build_psd_outputs(cv, e, &res, &bres);

  const char *wl = rc_weighting_markups[c->weighting];
  int weighted = c->weighting != RC_WEIGHT_NONE;
  rc_plot_panel *p = rc_fig_panel(cv, rc_fig_titled(cv, "Acceleration PSD", m), "Frequency (Hz)",
                                  "Acceleration PSD ((m/s²)²/Hz)");
  rc_fig_log_axes(cv, p, c->f1, c->f2);
  p->key = RC_PLOT_KEY_ABOVE;

  double *f = cv->grid;
  rc_fig_log_grid(c->f1, c->f2, f, NF);
  /* seat solid, rail dashed; the unweighted spectra thin and dotted/dash-dotted */
  static const rc_plot_color col[2] = {RC_PLOT_BLUE, RC_PLOT_VERMILLION};
  static const int dash_w[2] = {RC_PLOT_SOLID, RC_PLOT_DASHED};
  static const int dash_u[2] = {RC_PLOT_DOTTED, RC_PLOT_DASHDOT};
  const double rms[2] = {res.seat_rms, res.rail_rms};
  for (int k = 0; k < 2; ++k) {
    const char *who = seat_and_rail_words[k];
    if (weighted) {
      double *wt = rc_fig_curve(cv, NULL);
      psd_curve(e->modal, c, seat_and_rail[k], c->weighting, f, wt);
      rc_fig_series(cv, RC_PLOT_LINES, f, wt, NF, col[k], dash_w[k],
                    rms_note(cv, rc_fig_text(cv, "%s, %s", who, wl), rms[k]));
    }
    double *un = rc_fig_curve(cv, NULL);
    psd_curve(e->modal, c, seat_and_rail[k], RC_WEIGHT_NONE, f, un);
    rc_fig_series(cv, RC_PLOT_LINES, f, un, NF, col[k], weighted ? dash_u[k] : dash_w[k],
                  weighted ? rc_fig_text(cv, "%s, unweighted", who)
                           : rms_note(cv, rc_fig_text(cv, "%s, unweighted", who), rms[k]))
        ->width = weighted ? 1.3 : 2;
  }
  if (e->base_modal) {
    /* the baseline's curves carry markers: told apart from the vehicle's in grey */
    static const rc_plot_color bcol[2] = {RC_PLOT_SKY, RC_PLOT_ORANGE};
    static const rc_plot_mark mark[2] = {RC_PLOT_MARK_CIRCLE, RC_PLOT_MARK_SQUARE};
    const double brms[2] = {bres.seat_rms, bres.rail_rms};
    const char *changed = rc_fig_baseline_words(cv, e);
    for (int k = 0; k < 2; ++k) {
      double *y = rc_fig_curve(cv, NULL);
      psd_curve(e->base_modal, c, seat_and_rail[k], c->weighting, f, y);
      rc_plot_series *b = rc_fig_series(
          cv, RC_PLOT_LINES, f, y, NF, bcol[k], dash_w[k],
          rms_note(cv, rc_fig_text(cv, "%s: %s, %s", k ? "baseline" : changed,
                                   seat_and_rail_words[k], weighted ? wl : "unweighted"),
                   brms[k]));
      b->width = 1.4;
      b->mark = mark[k];
    }
  }
  rc_fig_clip_log_y(p, 6);
  return e->o->breakdown ? psd_breakdown(cv, e, p, f) : RC_EXIT_OK;
}

/* ------------------------------------------------------------ transfer */

static const char *const wheel_words[RC_NIN] = {
  "front left (1)", "rear left (2)", "front right (3)", "rear right (4)"};

static void transfer_curve(const rc_modal *md, rc_output out, int wheel, const double *f,
                           double *y)
{
  for (size_t i = 0; i < NF; ++i) {
    double complex h[RC_NIN];
    rc_modal_frf(md, out, f[i], h);
    y[i] = wheel >= 0 ? cabs(h[wheel]) : cabs(h[0] + h[1] + h[2] + h[3]);
  }
}

static void transfer_axes(rc_fig_canvas *cv, rc_plot_panel *p, const rc_conditions *c)
{
  rc_fig_log_axes(cv, p, c->f1, c->f2);
  p->key = RC_PLOT_KEY_ABOVE;
}

/* The baseline's curve: the vehicle's dash and colour, thin, with open markers. */
static void transfer_baseline(rc_plot_series *s, rc_plot_mark mark)
{
  s->width = 1.2;
  s->mark = mark;
}

static int build_transfer_in_phase(rc_fig_canvas *cv, rc_fig_engine *e, const double *f)
{
  const rc_cli_model *m = &e->o->m;
  static const rc_plot_color col[2] = {RC_PLOT_BLUE, RC_PLOT_VERMILLION};
  static const int dash[2] = {RC_PLOT_SOLID, RC_PLOT_DASHED};
  rc_plot_panel *p = rc_fig_panel(cv, rc_fig_titled(cv, "Transmissibility from all four wheels "
                                                        "in phase", m),
                                  "Frequency (Hz)", "Transmissibility |H| (m/s² per m/s²)");
  transfer_axes(cv, p, &m->cond);
  for (int k = 0; k < 2; ++k) {
    double *y = rc_fig_curve(cv, NULL);
    transfer_curve(e->modal, seat_and_rail[k], -1, f, y);
    rc_fig_series(cv, RC_PLOT_LINES, f, y, NF, col[k], dash[k], seat_and_rail_words[k]);
    if (e->base_modal) {
      y = rc_fig_curve(cv, NULL);
      transfer_curve(e->base_modal, seat_and_rail[k], -1, f, y);
      transfer_baseline(rc_fig_series(cv, RC_PLOT_LINES, f, y, NF, col[k], dash[k],
                                      rc_fig_text(cv, "%s: %s", k ? "baseline" : rc_fig_baseline_words(cv, e),
                                                  seat_and_rail_words[k])),
                        k ? RC_PLOT_MARK_SQUARE : RC_PLOT_MARK_CIRCLE);
    }
  }
  rc_fig_clip_log_y(p, 4);
  return RC_EXIT_OK;
}

int rc_fig_build_transfer(rc_fig_canvas *cv, rc_fig_engine *e)
{
  const rc_cli_model *m = &e->o->m;
  double *f = cv->grid;
  rc_fig_log_grid(m->cond.f1, m->cond.f2, f, NF);
  if (e->o->in_phase)
    return build_transfer_in_phase(cv, e, f);
  /* a colour and a dash a wheel */
  static const rc_plot_color col[RC_NIN] = {RC_PLOT_BLUE, RC_PLOT_VERMILLION, RC_PLOT_GREEN,
                                            RC_PLOT_PURPLE};
  static const int dash[RC_NIN] = {RC_PLOT_SOLID, RC_PLOT_DASHED, RC_PLOT_DASHDOT,
                                   RC_PLOT_DOTTED};
  cv->fig.title = rc_fig_titled(cv, "Transmissibility from each wheel input", m);
  cv->fig.rows = 1;
  cv->fig.cols = 2;
  for (int k = 0; k < 2; ++k) {
    rc_plot_panel *p = rc_fig_panel(cv, rc_fig_text(cv, "to the %s", seat_and_rail_words[k]),
                                    "Frequency (Hz)", "Transmissibility |H| (m/s² per m/s²)");
    transfer_axes(cv, p, &m->cond);
    for (int w = 0; w < RC_NIN; ++w) {
      double *y = rc_fig_curve(cv, NULL);
      transfer_curve(e->modal, seat_and_rail[k], w, f, y);
      rc_fig_series(cv, RC_PLOT_LINES, f, y, NF, col[w], dash[w], wheel_words[w]);
    }
    if (e->base_modal)
      for (int w = 0; w < RC_NIN; ++w) {
        double *y = rc_fig_curve(cv, NULL);
        transfer_curve(e->base_modal, seat_and_rail[k], w, f, y);
        transfer_baseline(rc_fig_series(cv, RC_PLOT_LINES, f, y, NF, col[w], dash[w],
                                        w ? NULL : rc_fig_text(cv, "%s: thin, ○",
                                                               rc_fig_baseline_words(cv, e))),
                          RC_PLOT_MARK_CIRCLE);
      }
    rc_fig_clip_log_y(p, 4);
  }
  return RC_EXIT_OK;
}

/* ------------------------------------------------------------ road */

int rc_fig_build_road(rc_fig_canvas *cv, rc_fig_engine *e)
{
  const rc_cli_model *m = &e->o->m;
  const rc_conditions *c = &m->cond;
  const rc_params *pp = &m->params;
  rc_road road = {c->speed_kmh, c->gd0, c->waviness, pp->l_1 + pp->l_2, c->coherence_model,
                  c->coherence};
  char cls = rc_road_class_of(c->gd0);
  double *f = cv->grid;
  rc_fig_log_grid(c->f1, c->f2, f, NF);

  rc_plot_panel *p = rc_fig_panel(cv, rc_fig_titled(cv, "Road input PSD at each wheel", m),
                                  "Frequency (Hz)", "Displacement PSD G_d(f) (m²/Hz)");
  rc_fig_log_axes(cv, p, c->f1, c->f2);
  p->key = RC_PLOT_KEY_ABOVE;

  if (cls) {
    /* the class's bounds, a factor 2 either side of its geometric mean 16e-6 4^k m³ */
    double mean = 16e-6 * pow(4, cls - 'A');
    double *lo = rc_fig_curve(cv, NULL), *hi = rc_fig_curve(cv, NULL);
    for (size_t i = 0; i < NF; ++i) {
      rc_road r = road;
      r.gd0 = mean / 2;
      lo[i] = rc_road_psd(&r, f[i]);
      r.gd0 = mean * 2;
      hi[i] = rc_road_psd(&r, f[i]);
    }
    rc_plot_series *area = rc_fig_series(cv, RC_PLOT_AREA, f, lo, NF, RC_PLOT_SKY, 0,
                                         rc_fig_text(cv, "class %c: G_d(n_0) %g–%g × 10^{-6} m³",
                                                     cls, mean / 2 * 1e6, mean * 2 * 1e6));
    area->y2 = hi;
    rc_fig_series(cv, RC_PLOT_LINES, f, lo, NF, RC_PLOT_SKY, RC_PLOT_DOTTED, NULL)->width = 1;
    rc_fig_series(cv, RC_PLOT_LINES, f, hi, NF, RC_PLOT_SKY, RC_PLOT_DOTTED, NULL)->width = 1;
  }
  double *g = rc_fig_curve(cv, NULL);
  for (size_t i = 0; i < NF; ++i)
    g[i] = rc_road_psd(&road, f[i]);
  rc_fig_series(cv, RC_PLOT_LINES, f, g, NF, RC_PLOT_BLUE, RC_PLOT_SOLID,
                rc_fig_text(cv, "G_d(n_0) = %g × 10^{-6} m³, w = %g", c->gd0 * 1e6, c->waviness));
  /* bottom left: under the falling spectra, where no curve is */
  rc_fig_label(cv, rc_fig_text(cv, "G_d(n_0) per cycle/m at n_0 = 0.1 cycle/m; v = %.3g m/s",
                               c->speed_kmh / 3.6),
               0.03, 0.05, RC_PLOT_GRAPH, -1)->scale = 0.85;
  return RC_EXIT_OK;
}

/* ------------------------------------------------------------ weighting */

int rc_fig_build_weighting(rc_fig_canvas *cv, rc_fig_engine *e)
{
  (void)e;
  const double lo = 0.1, hi = 400;
  double *f = cv->grid;
  rc_fig_log_grid(lo, hi, f, NF);
  rc_plot_panel *p = rc_fig_panel(cv, "Frequency weightings of ISO 2631-1 and BS 6841",
                                  "Frequency (Hz)", "Weighting magnitude |W(f)|");
  p->logx = p->logy = 1;
  p->grid = 1;
  p->xmin = lo;
  p->xmax = hi;
  p->ymin = 0.01;
  p->ymax = 2;
  p->xtics = rc_fig_log_tics(cv, lo, hi);
  p->ytics = rc_fig_log_tics(cv, p->ymin, p->ymax);
  p->key = RC_PLOT_KEY_ABOVE;
  static const struct {
    rc_weighting w;
    const char *title;
    rc_plot_color color;
    int dash;
  } curves[] = {
    {RC_WEIGHT_WB, "W_b: vertical, BS 6841 and ISO 2631-4", RC_PLOT_BLUE, RC_PLOT_SOLID},
    {RC_WEIGHT_WK, "W_k: vertical, ISO 2631-1", RC_PLOT_VERMILLION, RC_PLOT_DASHED},
    {RC_WEIGHT_WD, "W_d: horizontal, ISO 2631-1", RC_PLOT_GREEN, RC_PLOT_DASHDOT},
  };
  for (size_t k = 0; k < 3; ++k) {
    double *y = rc_fig_curve(cv, NULL);
    for (size_t i = 0; i < NF; ++i)
      y[i] = rc_weighting_magnitude(curves[k].w, f[i]);
    rc_fig_series(cv, RC_PLOT_LINES, f, y, NF, curves[k].color, curves[k].dash, curves[k].title);
  }
  return RC_EXIT_OK;
}
