/* A/B comparison (issue 16): up to three pinned designs (P pins the current one)
 * beside the current design, all at the current conditions, so that what differs is
 * the vehicle: the ride values and the triangle side by side (v), every parameter
 * that differs (D), and the comparison as CSV and as a PNG of the seat PSDs overlaid
 * (written with the PNG export). */
#include <config.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_figure_priv.h"
#include "cli_io.h"
#include "gnuplot.h"
#include "tui_app.h"

/* The quantities a column shows, each as the screen and the CSV name it. */
typedef struct {
  const char *label, *csv, *unit;
  double scale;   /* from SI to the unit shown */
} compare_row;

static const compare_row rows[] = {
    {"seat", "seat_rms", "m/s^2", 1},
    {"rail", "rail_rms", "m/s^2", 1},
    {"tyre 3s", "worst_tyre_load_ratio_3sigma", "1", 1},
    {"travel", "worst_travel_3sigma", "mm", 1e3},
    {"cushion", "cushion_3sigma", "mm", 1e3},
    {"sag", "static_seat_sag", "mm", 1e3},
};
enum { N_ROWS = sizeof rows / sizeof rows[0] };

static double row_value(size_t i, const rc_result *r, const rc_triangle *t)
{
  switch (i) {
  case 0: return r->seat_rms;
  case 1: return r->rail_rms;
  case 2: return t->tyre_ratio3[t->worst_tyre];
  case 3: return t->travel3[t->worst_travel];
  case 4: return t->cushion3;
  default: return t->seat_sag;
  }
}

void rc_tui_pins_free(app *a)
{
  for (size_t i = 0; i < a->n_pins; ++i)
    rc_modal_free(a->pins[i].modal);
  a->n_pins = 0;
}

/* Evaluate the pins at the current conditions (their modal forms are kept). */
void rc_tui_pins_compute(app *a)
{
  for (size_t i = 0; i < a->n_pins; ++i) {
    rc_tui_pin *p = &a->pins[i];
    rc_conditions c = a->st.now.cond;
    if (p->valid && !memcmp(&c, &p->at, sizeof c))
      continue;
    if (rc_eval_modal(a->model->ev, p->modal, &c, &p->result) != RC_OK)
      continue;
    rc_triangle_of(&p->result, rc_modal_static(p->modal), &p->point.limits, &p->tri);
    p->at = c;
    p->valid = true;
  }
}

/* P: pin the current design; a fourth pin replaces the oldest. */
next_step rc_tui_act_pin(app *a)
{
  if (a->n_pins == RC_TUI_MAX_PINS) {
    rc_modal_free(a->pins[0].modal);
    memmove(&a->pins[0], &a->pins[1], (RC_TUI_MAX_PINS - 1) * sizeof a->pins[0]);
    --a->n_pins;
  }
  rc_tui_pin *p = &a->pins[a->n_pins];
  memset(p, 0, sizeof *p);
  p->point = a->st.now;
  if (!(p->modal = rc_modal_alloc()) || rc_modal_compute(&p->point.params, p->modal) != RC_OK) {
    rc_modal_free(p->modal);
    rc_tui_tell(a, true, "cannot pin this design: its modal form failed");
    return NEXT_REDRAW;
  }
  static int serial;
  snprintf(p->label, sizeof p->label, "%c", 'A' + serial++ % 26);
  ++a->n_pins;
  rc_tui_pins_compute(a);
  rc_tui_tell(a, false, "pinned this design as %s (%zu of %d); v compares, D lists what differs",
              p->label, a->n_pins, RC_TUI_MAX_PINS);
  return NEXT_REDRAW;
}

void rc_tui_draw_compare(app *a, const rc_tui_rect *r)
{
  char speed[32];
  rc_tui_fmt_value(a->st.now.cond.speed_kmh, speed, sizeof speed);
  rc_tui_putf(r->y, r->x, r->w, a->attrs[ROLE_HEADER], "Compare at %s km/h%s", speed,
              a->n_pins ? "" : ": P pins");
  if (!a->n_pins) {
    rc_tui_put(r->y + 1, r->x, r->w, A_NORMAL, "nothing pinned yet: P pins the");
    rc_tui_put(r->y + 2, r->x, r->w, A_NORMAL, "design, up to 3, to compare");
    return;
  }
  enum { LABEL_W = 8 };
  const int col_w = (r->w - LABEL_W) / (1 + (int)a->n_pins);
  rc_tui_put(r->y + 1, r->x, LABEL_W, A_UNDERLINE, "");
  rc_tui_putf(r->y + 1, r->x + LABEL_W, col_w, A_UNDERLINE, "%*s", col_w, "now");
  for (size_t k = 0; k < a->n_pins; ++k)
    rc_tui_putf(r->y + 1, r->x + LABEL_W + (int)(k + 1) * col_w, col_w, A_UNDERLINE, "%*s", col_w,
                a->pins[k].label);
  for (size_t i = 0; i < N_ROWS && 2 + (int)i < r->h; ++i) {
    const int y = r->y + 2 + (int)i;
    const double now = rows[i].scale * row_value(i, &a->model->now, &a->model->tri_now);
    rc_tui_put(y, r->x, LABEL_W, A_BOLD, rows[i].label);
    rc_tui_putf(y, r->x + LABEL_W, col_w, A_NORMAL, "%*.*f", col_w, i < 3 ? 4 : 1, now);
    for (size_t k = 0; k < a->n_pins; ++k) {
      const rc_tui_pin *p = &a->pins[k];
      const double v = rows[i].scale * row_value(i, &p->result, &p->tri);
      /* the pin's colour says whether now is better (green) or worse than it */
      const attr_t at = !p->valid ? A_DIM : now < v * (1 - 5e-4)  ? a->attrs[ROLE_BETTER]
                                          : now > v * (1 + 5e-4) ? a->attrs[ROLE_WORSE]
                                                                  : A_NORMAL;
      rc_tui_putf(y, r->x + LABEL_W + (int)(k + 1) * col_w, col_w, at, "%*.*f", col_w,
                  i < 3 ? 4 : 1, v);
    }
  }
  const int y = r->y + 2 + N_ROWS;
  if (y < r->y + r->h) {
    char line[256] = "differ:";
    for (size_t k = 0; k < a->n_pins; ++k) {
      rc_tui_state vs = a->st;
      vs.base = a->pins[k].point;
      snprintf(line + strlen(line), sizeof line - strlen(line), " %s %zu", a->pins[k].label,
               rc_tui_differences(&vs, &a->style, NULL, 0, 0));
    }
    strncat(line, "  (D lists)", sizeof line - strlen(line) - 1);
    rc_tui_put(y, r->x, r->w, A_NORMAL, line);
  }
  if (y + 1 < r->y + r->h)
    rc_tui_put(y + 1, r->x, r->w, A_NORMAL, "mm; green: now is better");
}

/* D: every parameter and condition where the current design differs from each pin. */
size_t rc_tui_pin_differences(app *a, char *lines, size_t max, size_t line_size)
{
  size_t n = 0;
  for (size_t k = 0; k < a->n_pins && n < max; ++k) {
    rc_tui_state vs = a->st;
    vs.base = a->pins[k].point;
    const size_t d = rc_tui_differences(&vs, &a->style, NULL, 0, 0);
    snprintf(lines + n++ * line_size, line_size, "%s -> now: %zu differ%s", a->pins[k].label, d,
             d ? "" : " (the same design)");
    if (n < max)
      n += rc_tui_differences(&vs, &a->style, lines + n * line_size, max - n, line_size);
    if (n > max)
      n = max;
  }
  return n;
}

/* compare.csv: a quantity a row, now and each pin a column, SI units. */
int rc_tui_write_compare_csv(app *a, const char *path)
{
  rc_tui_pins_compute(a);
  char *csv = malloc(4096);
  if (!csv)
    return ENOMEM;
  size_t n = (size_t)snprintf(csv, 4096, "quantity,unit,now");
  for (size_t k = 0; k < a->n_pins; ++k)
    n += (size_t)snprintf(csv + n, 4096 - n, ",%s", a->pins[k].label);
  n += (size_t)snprintf(csv + n, 4096 - n, "\n");
  for (size_t i = 0; i < N_ROWS && n < 4096; ++i) {
    char v[32];
    n += (size_t)snprintf(csv + n, 4096 - n, "%s,%s,%s", rows[i].csv,
                          rows[i].scale == 1 ? rows[i].unit : "m",
                          rc_num(v, row_value(i, &a->model->now, &a->model->tri_now)));
    for (size_t k = 0; k < a->n_pins && n < 4096; ++k)
      n += (size_t)snprintf(csv + n, 4096 - n, ",%s",
                            rc_num(v, row_value(i, &a->pins[k].result, &a->pins[k].tri)));
    if (n < 4096)
      n += (size_t)snprintf(csv + n, 4096 - n, "\n");
  }
  const int e = n < 4096 ? rc_write_atomic(path, csv, n) : ENOMEM;
  free(csv);
  return e;
}

/* ------------------------------------------------------------ compare.png */

/* A pin's legend words: what differs from the current design, as a figure's
 * baseline says it ("(k_d = 30000 instead of 39500)"). */
static const char *pin_words(rc_fig_canvas *cv, rc_fig_opts *o, const rc_tui_pin *p)
{
  o->b.params = p->point.params;
  const rc_fig_engine e = {.o = o};
  const char *words = rc_fig_baseline_words(cv, &e);
  const char *paren = strchr(words, '(');
  return rc_fig_text(cv, "pin %s %s", p->label, paren ? paren : words);
}

/* The weighted seat PSD of one design at the conditions c, on the grid f. */
static void seat_psd(const rc_modal *md, const rc_conditions *c, const double *f, double *y)
{
  for (size_t i = 0; i < RC_FIG_NF; ++i) {
    const double g = rc_weighting_magnitude(c->weighting, f[i]);
    y[i] = rc_eval_psd(md, c, RC_OUT_SEAT, f[i]) * g * g;
  }
}

/* The figure on the canvas of plot's figures (cli_figure_priv.h), in their style
 * (issue 15): a colour and a dash a design (markers would sit on each other: the
 * curves share their grid), the current one wider, the legend above the frame,
 * the title naming vehicle, speed, road, weighting and band, the provenance footer. */
static void compare_figure(app *a, rc_fig_canvas *cv, rc_fig_opts *o)
{
  rc_cli_model *m = &o->m;
  m->params = a->st.now.params;
  m->cond = a->st.now.cond;
  const char road = rc_road_class_of(m->cond.gd0);
  snprintf(m->road, sizeof m->road, road ? "%c" : "custom", road);
  if (a->file[0])
    m->files[m->n_files++] = a->file;
  const rc_conditions *c = &m->cond;
  rc_plot_figure_init(&cv->fig, RC_PLOT_PNG, 900, 620);
  cv->fig.comment = rc_fig_text(cv, "ridecomfort %s workbench compare", PACKAGE_VERSION);
  rc_fig_provenance(cv->provenance, sizeof cv->provenance, 0, NULL, &m->params);
  cv->fig.footer = cv->provenance;
  const bool weighted = c->weighting != RC_WEIGHT_NONE;
  rc_plot_panel *p = rc_fig_panel(
      cv, rc_fig_titled(cv, rc_fig_text(cv, "Seat acceleration PSD (%s): now and the pinned designs",
                                        weighted ? "weighted" : "unweighted"), m),
      "Frequency (Hz)", "Acceleration PSD ((m/s²)²/Hz)");
  rc_fig_log_axes(cv, p, c->f1, c->f2);
  p->key = RC_PLOT_KEY_ABOVE;
  double *f = cv->grid;
  rc_fig_log_grid(c->f1, c->f2, f, RC_FIG_NF);
  static const rc_plot_color color[1 + RC_TUI_MAX_PINS] = {RC_PLOT_BLUE, RC_PLOT_VERMILLION,
                                                           RC_PLOT_GREEN, RC_PLOT_PURPLE};
  static const int dash[1 + RC_TUI_MAX_PINS] = {RC_PLOT_SOLID, RC_PLOT_DASHED, RC_PLOT_DOTTED,
                                                RC_PLOT_DASHDOT};
  for (size_t k = 0; k <= a->n_pins; ++k) {
    const rc_tui_pin *pin = k ? &a->pins[k - 1] : NULL;
    double *y = rc_fig_curve(cv, NULL);
    seat_psd(pin ? pin->modal : a->model->modal_now, c, f, y);
    const double rms = pin ? pin->result.seat_rms : a->model->now.seat_rms;
    rc_plot_series *sr = rc_fig_series(
        cv, RC_PLOT_LINES, f, y, RC_FIG_NF, color[k], dash[k],
        rc_fig_text(cv, "%s: %.4f m/s² r.m.s.", pin ? pin_words(cv, o, pin) : "now", rms));
    sr->width = pin ? 1.6 : 2.4;
  }
  rc_fig_clip_log_y(p, 6);
}

/* compare.png, and its gnuplot script (compare.gp) to restyle and rerun: 0, or 1
 * with a message. */
int rc_tui_write_compare_png(app *a, const char *path, char *msg, size_t size)
{
  rc_tui_pins_compute(a);
  for (size_t k = 0; k < a->n_pins; ++k)
    if (!a->pins[k].valid) {
      snprintf(msg, size, "pin %s could not be evaluated at these conditions", a->pins[k].label);
      return 1;
    }
  rc_fig_canvas *cv = calloc(1, sizeof *cv);
  rc_fig_opts *o = malloc(sizeof *o);
  int rc = 1;
  if (!cv || !o)
    snprintf(msg, size, "out of memory");
  else {
    rc_fig_opts_init(o);
    compare_figure(a, cv, o);
    rc = rc_gnuplot_draw(&cv->fig, path, 1, msg, size);
  }
  free(cv);
  free(o);
  return rc;
}

int rc_tui_export_compare(app *a, const char *dir, char *msg, size_t size)
{
  char path[1100];
  snprintf(path, sizeof path, "%s/compare.csv", dir);
  const int e = rc_tui_write_compare_csv(a, path);
  if (e) {
    snprintf(msg, size, "%s: %s", path, strerror(e));
    return 1;
  }
  snprintf(path, sizeof path, "%s/compare.png", dir);
  return rc_tui_write_compare_png(a, path, msg, size);
}
