/* The figures of plot, report and the workbench (cli_figure.h): the canvas the
 * builders draw on, the words every title shares, the kinds table, the options,
 * and the drawing. The builders live by family: cli_plot_freq.c (psd, transfer,
 * road, weighting), cli_plot_speed.c (speed), cli_plot_doe.c (pareto, effects),
 * cli_plot_sens.c (sensitivity, effects-map).
 *
 * Each kind computes its curves from the core (and the DOE library) into a canvas,
 * describes them as an rc_plot_figure (plot.h) and hands that to rc_gnuplot_draw
 * (gnuplot.c), which writes the image atomically. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "cli_figure_priv.h"
#include "cli_plot_breakdown.h"
#include "doe.h"
#include "gnuplot.h"
#include "plot.h"
#include "provenance.h"

/* ------------------------------------------------------------ the canvas */

#define FULL(cv, array, count) ((cv)->count >= sizeof (cv)->array / sizeof (cv)->array[0])

double *rc_fig_curve(rc_fig_canvas *cv, double **x)
{
  size_t k = cv->n_curves < RC_FIG_MAX_CURVES ? cv->n_curves++ : RC_FIG_MAX_CURVES - 1;
  if (x)
    *x = cv->x[k];
  return cv->y[k];
}

const char *rc_fig_text(rc_fig_canvas *cv, const char *fmt, ...)
{
  size_t k = cv->n_text < sizeof cv->text / sizeof cv->text[0] ? cv->n_text++ : cv->n_text - 1;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(cv->text[k], RC_FIG_MAX_TEXT, fmt, ap);
  va_end(ap);
  return cv->text[k];
}

/* Panels take their series, bands, rules and labels from the canvas's arrays,
 * added while the panel is the last one begun. */
rc_plot_panel *rc_fig_panel(rc_fig_canvas *cv, const char *title, const char *xlabel,
                                  const char *ylabel)
{
  if (FULL(cv, panels, n_panels))
    cv->n_panels--;   /* the last panel is begun again */
  rc_plot_panel *p = &cv->panels[cv->n_panels++];
  rc_plot_panel_init(p);
  p->title = title;
  p->xlabel = xlabel;
  p->ylabel = ylabel;
  p->series = &cv->series[cv->n_series];
  p->rules = &cv->rules[cv->n_rules];
  p->labels = &cv->labels[cv->n_labels];
  cv->fig.panels = cv->panels;
  cv->fig.n_panels = cv->n_panels;
  return p;
}

rc_plot_panel *rc_fig_panel_now(rc_fig_canvas *cv)
{
  return &cv->panels[cv->n_panels - 1];
}

rc_plot_series *rc_fig_series(rc_fig_canvas *cv, rc_plot_style style, const double *x,
                                  const double *y, size_t n, rc_plot_color color,
                                  int dash, const char *title)
{
  rc_plot_series *s = &cv->spare_series;
  if (!FULL(cv, series, n_series)) {
    s = &cv->series[cv->n_series++];
    rc_fig_panel_now(cv)->n_series++;
  }
  memset(s, 0, sizeof *s);
  s->style = style;
  s->x = x;
  s->y = y;
  s->n = n;
  s->color = color;
  s->dash = dash;
  s->width = 2;
  s->title = title;
  return s;
}

void rc_fig_rule(rc_fig_canvas *cv, double at, int vertical, rc_plot_color color, int dash,
                     double width)
{
  if (FULL(cv, rules, n_rules))
    return;
  cv->rules[cv->n_rules++] = (rc_plot_rule){at, vertical, color, dash, width};
  rc_fig_panel_now(cv)->n_rules++;
}

rc_plot_label *rc_fig_label(rc_fig_canvas *cv, const char *t, double x, double y, int graph,
                                int align)
{
  rc_plot_label *l = &cv->spare_label;
  if (!FULL(cv, labels, n_labels)) {
    l = &cv->labels[cv->n_labels++];
    rc_fig_panel_now(cv)->n_labels++;
  }
  *l = (rc_plot_label){t, 0, x, y, graph, align, RC_PLOT_BLACK, 0};
  return l;
}

rc_plot_tics rc_fig_tics(rc_fig_canvas *cv, const double *at, const char *const *label, size_t n)
{
  size_t room = sizeof cv->tic_at / sizeof cv->tic_at[0] - cv->n_tics;
  if (n > room)
    n = room;
  rc_plot_tics t = {&cv->tic_at[cv->n_tics], &cv->tic_label[cv->n_tics], n, 0};
  for (size_t i = 0; i < n; ++i) {
    cv->tic_at[cv->n_tics + i] = at[i];
    cv->tic_label[cv->n_tics + i] = label ? label[i] : NULL;
  }
  cv->n_tics += n;
  return t;
}

rc_plot_tics rc_fig_log_tics(rc_fig_canvas *cv, double lo, double hi)
{
  double at[40];
  return rc_fig_tics(cv, at, NULL, rc_plot_log_tics_125(lo, hi, at));
}

void rc_fig_log_axes(rc_fig_canvas *cv, rc_plot_panel *p, double f1, double f2)
{
  p->logx = p->logy = 1;
  p->ypowers = 1;
  p->grid = 1;
  p->xmin = f1;
  p->xmax = f2;
  p->xtics = rc_fig_log_tics(cv, f1, f2);
}

void rc_fig_clip_log_y(rc_plot_panel *p, double decades)
{
  double top = 0;
  for (size_t k = 0; k < p->n_series; ++k)
    for (size_t i = 0; i < p->series[k].n; ++i)
      if (isfinite(p->series[k].y[i]))
        top = fmax(top, p->series[k].y[i]);
  if (top > 0)
    p->ymin = pow(10, floor(log10(top) - decades));
}

void rc_fig_log_grid(double lo, double hi, double *f, size_t n)
{
  for (size_t i = 0; i < n; ++i)
    f[i] = lo * pow(hi / lo, (double)i / (double)(n - 1));
}


int rc_fig_fail(rc_fig_engine *e, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(e->msg, sizeof e->msg, fmt, ap);
  va_end(ap);
  return RC_EXIT_FAILURE;
}

/* ------------------------------------------------------------ words */

const char *rc_fig_name_markup(rc_fig_canvas *cv, const char *name)
{
  const char *u = strchr(name, '_');
  if (!u)
    return rc_fig_text(cv, "%s", name);
  return rc_fig_text(cv, "%.*s_{%s}", (int)(u - name), name, u + 1);
}

/* The enhanced-text characters escaped, as rc_plot_quote's verbatim does. */
void rc_fig_verbatim(char *out, size_t size, const char *s)
{
  size_t n = 0;
  for (; *s && n + 2 < size; ++s) {
    if (strchr("^_@&~{}\\", *s))
      out[n++] = '\\';
    out[n++] = *s;
  }
  out[n] = '\0';
}

const char *rc_fig_verbatim_markup(rc_fig_canvas *cv, const char *s)
{
  char out[RC_FIG_MAX_TEXT];
  rc_fig_verbatim(out, sizeof out, s);
  return rc_fig_text(cv, "%s", out);
}

const char *rc_fig_factor_markup(rc_fig_canvas *cv, const rc_fig_opts *o, const char *name)
{
  int f = rc_factor_lookup(name);
  if (f < 0)
    return rc_fig_verbatim_markup(cv, name);
  if (o && o->long_names)
    return rc_fig_text(cv, "%s %s", rc_fig_name_markup(cv, name), rc_factor_table[f].description);
  return rc_fig_name_markup(cv, name);
}

int rc_fig_response_lookup(const char *name)
{
  for (size_t i = 0; i < RC_N_RESPONSES; ++i)
    if (!strcmp(name, rc_response_names[i]))
      return (int)i;
  return -1;
}

const char *rc_fig_unit_markup(size_t k)
{
  const char *unit = rc_output_units[rc_response_outputs[k]];
  return !strcmp(unit, "m/s^2") ? "m/s²" : !strcmp(unit, "rad/s^2") ? "rad/s²" : unit;
}

const char *rc_fig_road_words(rc_fig_canvas *cv, const rc_cli_model *m)
{
  if (strcmp(m->road, "custom"))
    return rc_fig_text(cv, "class %s road", m->road);
  return rc_fig_text(cv, "road G_d(n_0) = %.3g × 10^{-6} m³", m->cond.gd0 * 1e6);
}

/* Text cut to RC_FIG_VEHICLE_CHARS characters (whole UTF-8 sequences) with "…". */
static void cut_text(char *buf, size_t size, const char *name)
{
  size_t n = 0, chars = 0;
  while (name[n] && chars < RC_FIG_VEHICLE_CHARS)
    if (((unsigned char)name[++n] & 0xc0) != 0x80)
      ++chars;
  snprintf(buf, size, "%.*s%s", (int)n, name, name[n] ? "…" : "");
}

/* The last part of a path, cut by cut_text. */
static void short_file_name(char *buf, size_t size, const char *path)
{
  const char *slash = strrchr(path, '/');
  cut_text(buf, size, slash && slash[1] ? slash + 1 : path);
}

void rc_fig_vehicle_name(char *buf, size_t size, const rc_cli_model *m)
{
  char file[4 * RC_FIG_VEHICLE_CHARS + 8];
  if (m->name[0])   /* the files' `name =` (issue 15) */
    cut_text(file, sizeof file, m->name);
  else if (m->n_files)
    short_file_name(file, sizeof file, m->files[m->n_files - 1]);
  else
    snprintf(file, sizeof file, "default vehicle");
  size_t changes = m->n_sets + m->n_levels;
  if (changes == 1)
    snprintf(buf, size, "%s with %s", file, m->n_sets ? m->sets[0] : m->levels[0]);
  else if (changes > 1)
    snprintf(buf, size, "%s with %zu changes", file, changes);
  else
    snprintf(buf, size, "%s", file);
}

const char *rc_fig_vehicle_words(rc_fig_canvas *cv, const rc_cli_model *m)
{
  char name[RC_FIG_MAX_TEXT];
  rc_fig_vehicle_name(name, sizeof name, m);
  return rc_fig_verbatim_markup(cv, name);
}

const char *rc_fig_subtitle(rc_fig_canvas *cv, const rc_cli_model *m, const char *speed)
{
  const rc_conditions *c = &m->cond;
  return rc_fig_text(cv, "%s · %s · %s · %s · %g–%g Hz", rc_fig_vehicle_words(cv, m),
                     speed ? speed : rc_fig_text(cv, "%g km/h", c->speed_kmh),
                     rc_fig_road_words(cv, m), rc_weighting_markups[c->weighting], c->f1, c->f2);
}

const char *rc_fig_titled_at(rc_fig_canvas *cv, const char *title, const rc_cli_model *m,
                             const char *speed)
{
  return rc_fig_text(cv, "%s\n%s", title, rc_fig_subtitle(cv, m, speed));
}

const char *rc_fig_titled(rc_fig_canvas *cv, const char *title, const rc_cli_model *m)
{
  return rc_fig_titled_at(cv, title, m, NULL);
}

const char *rc_fig_baseline_words(rc_fig_canvas *cv, const rc_fig_engine *e)
{
  const rc_params *now = &e->o->m.params, *base = &e->o->b.params;
  char words[RC_FIG_MAX_TEXT] = "";
  size_t len = 0, shown = 0, more = 0;
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    double b = rc_params_get(base, i), n = rc_params_get(now, i);
    if (b == n)
      continue;
    if (shown == 3) {
      ++more;
      continue;
    }
    len += (size_t)snprintf(words + len, sizeof words - len, "%s%s = %g instead of %g",
                            shown ? ", " : "", rc_fig_name_markup(cv, rc_param_table[i].name),
                            b, n);
    ++shown;
    if (len >= sizeof words)
      break;
  }
  if (!shown)
    return "baseline (the same parameters)";
  if (more)
    return rc_fig_text(cv, "baseline (%s and %zu more)", words, more);
  return rc_fig_text(cv, "baseline (%s)", words);
}

/* ------------------------------------------------------------ provenance */

/* The report's provenance line (provenance.h), so a figure and the report it sits in
 * carry the same SHA-256 of the parameter set; the workbench has no command line. */
void rc_fig_provenance(char *buf, size_t size, int argc, char *const *argv, const rc_params *p)
{
  rc_provenance *pv = malloc(sizeof *pv);
  if (!pv) {
    snprintf(buf, size, "ridecomfort %s", PACKAGE_VERSION);
    return;
  }
  rc_provenance_init(pv, argc, argv, p);   /* a bad SOURCE_DATE_EPOCH: date "unknown" */
  if (argc == 0)
    snprintf(pv->command, sizeof pv->command, "ridecomfort (workbench)");
  rc_provenance_line(buf, size, pv);
  free(pv);
}

/* ------------------------------------------------------------ the kinds */

/* plot breakdown (cli_plot_breakdown.c): the band shares at --speed's list, or at
 * the paper's three speeds. */
static int build_breakdown(rc_fig_canvas *cv, rc_fig_engine *e)
{
  const rc_cli_model *m = &e->o->m;
  const double paper[] = RC_PLOT_BREAKDOWN_SPEEDS;
  const int one = m->n_speeds <= 1 && !e->o->speed_given;
  const rc_bands *bands = e->o->bands.n_bands ? &e->o->bands : NULL;   /* NULL: defaults */
  return rc_plot_breakdown_figure(m, one ? paper : m->speeds, one ? 3 : m->n_speeds, bands,
                                  &cv->fig, &cv->owned, e->msg, sizeof e->msg);
}

const rc_fig_kind rc_fig_kinds[RC_FIG_N_KINDS] = {
  [RC_FIG_PSD] = {"psd", rc_fig_build_psd, 900, 620, 1,
             "seat and seat-rail acceleration PSD, weighted and unweighted"},
  [RC_FIG_TRANSFER] = {"transfer", rc_fig_build_transfer, 1300, 560, 1,
                  "|H| from each wheel to seat and rail (--in-phase: all four together)"},
  [RC_FIG_ROAD] = {"road", rc_fig_build_road, 900, 620, 0,
              "the wheel input PSD at the speed and road class, with the class bounds"},
  [RC_FIG_SPEED] = {"speed", rc_fig_build_speed, 900, 620, 1,
               "weighted seat and rail r.m.s. against speed, with the comfort bands"},
  [RC_FIG_PARETO] = {"pareto", rc_fig_build_pareto, 900, 620, 0,
                "standardized effects of the paper's 32-run DOE (its Figure 3a), or\n"
                "             of another design (design options) or of a table (--table)"},
  [RC_FIG_EFFECTS] = {"effects", rc_fig_build_effects, 1500, 700, 0,
                 "main-effects plot of that DOE, a panel a factor (its Figure 3b)"},
  [RC_FIG_WEIGHTING] = {"weighting", rc_fig_build_weighting, 900, 620, 0,
                   "|W(f)| of the weightings Wb, Wk and Wd"},
  [RC_FIG_SENSITIVITY] = {"sensitivity", rc_fig_build_sensitivity, 1000, 700, 0,
                          "Sobol S1 and ST bars with their intervals, computed or read\n"
                          "             from a 'sensitivity --format csv' file (--table)"},
  [RC_FIG_EFFECTS_MAP] = {"effects-map", rc_fig_build_effects_map, 1100, 650, 0,
                          "heat map of the main effects (--measure st: Sobol ST) against\n"
                          "             speed"},
  [RC_FIG_BREAKDOWN] = {"breakdown", build_breakdown, 1100, 620, 0,
                        "band shares of the seat and rail mean squares at each speed"},
};

int rc_fig_parse_size(const char *v, unsigned *w, unsigned *h)
{
  char *end;
  errno = 0;
  unsigned long a = strtoul(v, &end, 10);
  if (end != v && (*end == 'x' || *end == 'X')) {
    const char *second = end + 1;
    unsigned long b = strtoul(second, &end, 10);
    if (!errno && end != second && !*end && *v >= '0' && *v <= '9' && *second >= '0' &&
        *second <= '9' && a >= 100 && b >= 100 && a <= 10000 && b <= 10000) {
      *w = (unsigned)a;
      *h = (unsigned)b;
      return 0;
    }
  }
  rc_error("--size: '%s' is not WIDTHxHEIGHT in pixels, each 100 to 10000", v);
  return -1;
}

/* A vehicle option (-p, --params, --set, --level) goes to the baseline after
 * --baseline; the running conditions always describe the one road both drive. */
static int is_vehicle_option(const char *arg)
{
  static const char *const names[] = {"-p", "--params", "--set", "--level"};
  for (size_t i = 0; i < 4; ++i) {
    size_t n = strlen(names[i]);
    if (!strncmp(arg, names[i], n) && (arg[n] == '\0' || arg[n] == '='))
      return 1;
  }
  return 0;
}

/* Options shared by plot and report; returns 1 when argv[*i] was one, 0 when not,
 * -1 on a bad value. */
int rc_fig_common_option(rc_fig_opts *o, int argc, char **argv, int *i)
{
  int bad = 0;
  const char *v;
  if (!o->argv) {   /* the command line, for the figures' provenance */
    o->argc = argc;
    o->argv = argv;
  }
  rc_cli_model *target = o->has_baseline && is_vehicle_option(argv[*i]) ? &o->b : &o->m;
  int r = rc_cli_model_option(target, argc, argv, i);
  if (r)
    return r;
  if ((v = rc_cli_output_file(argc, argv, i, &bad)))
    return o->output = v, 1;
  if (!bad && (v = rc_cli_value("--size", argc, argv, i, &bad)))
    return rc_fig_parse_size(v, &o->width, &o->height) ? -1 : 1;
  if (!bad && !strcmp(argv[*i], "--keep-script"))
    return o->keep_script = 1;
  if (!bad && (v = rc_cli_value("--gnuplot-timeout", argc, argv, i, &bad))) {
    char m[200];
    int failed = rc_gnuplot_set_timeout("--gnuplot-timeout", v, m, sizeof m);
    if (failed)
      rc_error("%s", m);
    return failed ? -1 : 1;
  }
  return bad ? -1 : 0;
}

void rc_fig_opts_init(rc_fig_opts *o)
{
  memset(o, 0, sizeof *o);
  rc_cli_model_init(&o->m);
  rc_cli_model_init(&o->b);
  o->v_lo = 10;
  o->v_hi = 150;
}

/* A report column's size in the figure's units: points (PDF) or pixels (SVG). */
static void column_size(rc_plot_figure *fig, int kind)
{
  const double unit_per_cm = (fig->format == RC_PLOT_PDF ? 72 : 96) / 2.54;
  double h = kind == RC_FIG_EFFECTS ? RC_FIG_COLUMN_EFFECTS_HEIGHT_CM : RC_FIG_COLUMN_HEIGHT_CM;
  fig->width = (unsigned)lround(RC_FIG_COLUMN_WIDTH_CM * unit_per_cm);
  fig->height = (unsigned)lround(h * unit_per_cm);
  fig->font_size = RC_FIG_COLUMN_FONT;
}

/* Build a figure of `kind` and draw it into `path`: the engine's models are ready.
 * A failure's message is in e->msg. */
int rc_fig_draw(rc_fig_engine *e, int kind, const char *path, unsigned width, unsigned height,
                int keep_script)
{
  rc_fig_canvas *cv = calloc(1, sizeof *cv);
  if (!cv)
    return rc_fig_fail(e, "out of memory");
  rc_plot_format format = (rc_plot_format)rc_plot_format_of(path);
  rc_plot_figure_init(&cv->fig, format, width ? width : rc_fig_kinds[kind].width,
                      height ? height : rc_fig_kinds[kind].height);
  if (!width && !height && format != RC_PLOT_PNG)
    column_size(&cv->fig, kind);
  cv->fig.comment = rc_fig_text(cv, "ridecomfort %s plot %s", PACKAGE_VERSION, rc_fig_kinds[kind].name);
  rc_fig_provenance(cv->provenance, sizeof cv->provenance, e->o->argc, e->o->argv,
                    &e->o->m.params);
  cv->fig.footer = cv->provenance;
  e->msg[0] = '\0';
  int rc = rc_fig_kinds[kind].build(cv, e);
  if (rc == RC_EXIT_OK && rc_gnuplot_draw(&cv->fig, path, keep_script, e->msg, sizeof e->msg))
    rc = RC_EXIT_FAILURE;
  free(cv->owned);
  free(cv);
  return rc;
}

/* The engine for the vehicle `now` (and `base` when not NULL). */
int rc_fig_engine_open(rc_fig_engine *e, const rc_fig_opts *o, const rc_params *now,
                       const rc_params *base)
{
  memset(e, 0, sizeof *e);
  e->o = o;
  e->modal = rc_modal_alloc();
  e->ev = rc_eval_alloc();
  if (base)
    e->base_modal = rc_modal_alloc();
  if (!e->modal || !e->ev || (base && !e->base_modal))
    return rc_fig_fail(e, "out of memory");
  rc_status s = rc_modal_compute(now, e->modal);
  if (s == RC_OK && base)
    s = rc_modal_compute(base, e->base_modal);
  if (s != RC_OK)
    return rc_fig_fail(e, "the model could not be solved: %s", rc_strerror(s));
  return RC_EXIT_OK;
}

void rc_fig_engine_close(rc_fig_engine *e)
{
  rc_modal_free(e->modal);
  rc_modal_free(e->base_modal);
  rc_eval_free(e->ev);
}

/* ------------------------------------------------------------ workbench */

int rc_plot_export(const rc_params *now, const rc_params *base, const rc_conditions *cond,
                   double range, const char *dir, char *msg, size_t msg_size)
{
  rc_fig_opts *o = malloc(sizeof *o);
  rc_fig_engine *e = malloc(sizeof *e);
  int rc = RC_EXIT_FAILURE;
  if (!o || !e) {
    snprintf(msg, msg_size, "out of memory");
    goto done;
  }
  rc_fig_opts_init(o);
  o->m.params = *now;
  o->m.cond = *cond;
  o->m.range = range;
  char road = rc_road_class_of(cond->gd0);
  snprintf(o->m.road, sizeof o->m.road, road ? "%c" : "custom", road);
  o->has_baseline = base && memcmp(base, now, sizeof *now);
  if (o->has_baseline)
    o->b.params = *base;
  rc = rc_fig_engine_open(e, o, now, o->has_baseline ? base : NULL);
  static const struct { int kind; const char *name; } figs[] = {
    {RC_FIG_PSD, "psd.png"}, {RC_FIG_PARETO, "pareto-seat.png"}, {RC_FIG_EFFECTS, "effects-seat.png"},
  };
  char path[4096];
  for (size_t i = 0; i < 3 && rc == RC_EXIT_OK; ++i) {
    rc_io_join(path, sizeof path, dir, figs[i].name);
    rc = rc_fig_draw(e, figs[i].kind, path, 0, 0, 0);
  }
  if (rc == RC_EXIT_OK)
    snprintf(msg, msg_size, "plots written: %s/{psd,pareto-seat,effects-seat}.png", dir);
  else
    snprintf(msg, msg_size, "%s", e->msg);
  rc_fig_engine_close(e);
done:
  free(o);
  free(e);
  return rc;
}
