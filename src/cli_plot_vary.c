/* ridecomfort plot carpet and plot front: the design studies' figures.
 *
 * carpet: a response over a 2-D sweep as filled contours, cells where a
 * --subject-to limit is broken hatched, the current design and (--optimum FILE) an
 * optimum marked. front: the trade-off between two responses, traced by an
 * epsilon-constraint series of optimisations (rc_front), with the current design and
 * the baseline marked. Both describe an rc_plot_figure that gnuplot.c draws. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "cli_figure.h"
#include "cli_vary.h"
#include "gnuplot.h"
#include "optimize.h"
#include "plot.h"

typedef struct {
  int front;                 /* else carpet */
  rc_cli_vary st;
  const char *response;      /* carpet: --response; front: --minimize */
  const char *against;       /* front: --against */
  const char *optimum;       /* carpet: --optimum FILE */
  const char *output;
  double points;             /* front: --points */
  unsigned width, height;
  int keep_script;
  int argc;                  /* the command line as typed, for the footer */
  char **argv;
} plot_vary_opts;

static int plot_vary_option(void *ctx, int argc, char **argv, int *i)
{
  plot_vary_opts *o = ctx;
  int bad = 0;
  const char *v;
  const int r = rc_cli_vary_option(&o->st, argc, argv, i);
  if (r)
    return r;
  if ((v = rc_cli_value(o->front ? "--minimize" : "--response", argc, argv, i, &bad)))
    return o->response = v, 1;
  if (!bad && o->front && (v = rc_cli_value("--against", argc, argv, i, &bad)))
    return o->against = v, 1;
  if (!bad && !o->front && (v = rc_cli_value("--optimum", argc, argv, i, &bad)))
    return o->optimum = v, 1;
  if (!bad && (v = rc_cli_output_file(argc, argv, i, &bad)))
    return o->output = v, 1;
  if (!bad && (v = rc_cli_value("--size", argc, argv, i, &bad)))
    return rc_fig_parse_size(v, &o->width, &o->height) ? -1 : 1;
  if (!bad && !strcmp(argv[*i], "--keep-script"))
    return o->keep_script = 1;
  if (!bad && o->front && (v = rc_cli_value("--points", argc, argv, i, &bad))) {
    if (rc_cli_number("--points", v, &o->points))
      return -1;
    if (!(o->points >= 3 && o->points <= 200 && o->points == floor(o->points))) {
      rc_error("--points: '%s' must be a whole number from 3 to 200", v);
      return -1;
    }
    return 1;
  }
  return bad ? -1 : 0;
}

static const char carpet_usage[] =
    "Usage: ridecomfort plot carpet -o FILE [MODEL OPTION]... --vary NAME=[log:]LO:HI:N\n"
    "         --vary NAME=[log:]LO:HI:N --response RESPONSE [--subject-to 'R<=L']...\n"
    "         [--at SPEED/ROAD[/WEIGHT]]... [--optimum BEST.params]\n"
    "A response over a 2-D grid of designs as filled contours (the carpet plot of ride\n"
    "textbooks, computed), cells where any limit is broken hatched, the current design\n"
    "marked, and the design of a parameter file (as optimize -o writes it) marked as\n"
    "the optimum. Several --at: the worst condition, or the weighted mean.\n\n"
    "      --size WxH         image size in pixels (default 900x700)\n"
    "      --keep-script      also write the gnuplot script beside the image\n\n";

static const char front_usage[] =
    "Usage: ridecomfort plot front -o FILE [MODEL OPTION]... --vary NAME[=LO:HI]...\n"
    "         --minimize RESPONSE --against RESPONSE [--subject-to 'R<=L']...\n"
    "         [--at SPEED/ROAD[/WEIGHT]]... [--points N]\n"
    "The trade-off between two responses, both to be low: N (default 20) designs, each\n"
    "minimising the first with the second held below a bound, the bounds spread from\n"
    "the second's own minimum to its value at the first's optimum (an epsilon-\n"
    "constraint series of optimisations), with the current design (the model options,\n"
    "--level included) and the baseline (without --level) marked.\n\n"
    "      --size WxH         image size in pixels (default 900x700)\n"
    "      --keep-script      also write the gnuplot script beside the image\n\n";

/* "z_b" as enhanced-text markup that prints as typed. */
static void plain_markup(char *out, size_t size, const char *s)
{
  size_t n = 0;
  for (; *s && n + 3 < size; ++s) {
    if (strchr("^_@&~{}\\", *s))
      out[n++] = '\\';
    out[n++] = *s;
  }
  out[n] = '\0';
}

/* The vehicle's name as markup that prints as typed. */
static void vehicle_markup(char *out, size_t size, const rc_cli_model *m)
{
  char name[RC_FIG_PROVENANCE_SIZE];
  rc_fig_vehicle_name(name, sizeof name, m);
  plain_markup(out, size, name);
}

static int quantity_of(const char *option, const char *name, size_t *q)
{
  const int k = name ? rc_quantity_lookup(name) : -1;
  if (!name) {
    rc_error("plot: %s RESPONSE is required", option);
    return -1;
  }
  if (k < 0) {
    rc_cli_vary_unknown(option, name);
    return -1;
  }
  *q = (size_t)k;
  return 0;
}

/* The figure's storage. */
typedef struct {
  rc_plot_figure fig;
  rc_plot_panel panel;
  rc_plot_series series[4];
  rc_plot_label labels[4];
  rc_plot_map map;
  char title[2048], xlabel[128], ylabel[128], zlabel[128], legend[4][160];
  double px[4][1], py[4][1];
  double tic_at[2][40];
} figure;

/* 1-2-5 tics on a log axis: gnuplot labels only decades, and a range inside one
 * decade would have none. */
static rc_plot_tics log_tics(figure *f, int axis, double lo, double hi)
{
  rc_plot_tics t = {f->tic_at[axis], NULL, rc_plot_log_tics_125(lo, hi, f->tic_at[axis]), 0};
  return t;
}

static void figure_init(figure *f, const plot_vary_opts *o)
{
  memset(f, 0, sizeof *f);
  rc_plot_figure_init(&f->fig, (rc_plot_format)rc_plot_format_of(o->output),
                      o->width ? o->width : 900, o->height ? o->height : 700);
  rc_plot_panel_init(&f->panel);
  f->panel.series = f->series;
  f->panel.labels = f->labels;
  f->fig.panels = &f->panel;
  f->fig.n_panels = 1;
  f->fig.comment = o->front ? "ridecomfort plot front" : "ridecomfort plot carpet";
}

/* A marked design: one point with its legend entry. */
static void mark(figure *f, double x, double y, rc_plot_color color, const char *what)
{
  const size_t k = f->panel.n_series;
  if (k >= 4)
    return;
  f->px[k][0] = x, f->py[k][0] = y;
  snprintf(f->legend[k], sizeof f->legend[k], "%s", what);
  f->series[k] = (rc_plot_series){f->legend[k], 1, RC_PLOT_POINTS, f->px[k], f->py[k], NULL, 1,
                                  color, RC_PLOT_SOLID, 2.2, RC_PLOT_MARK_NONE};
  f->panel.n_series++;
}

static void axis_label(char *out, size_t size, const rc_opt_var *v)
{
  char name[64];
  plain_markup(name, sizeof name, rc_opt_var_name(v));
  snprintf(out, size, "%s (%s)", name, rc_opt_var_unit(v));
}

static void quantity_label(char *out, size_t size, size_t q, const rc_opt_problem *pb)
{
  char name[64];
  plain_markup(name, sizeof name, rc_quantity_name(q));
  const char *how = q < 2 ? (pb->conds[0].weighting == RC_WEIGHT_NONE ? ", unweighted" :
                             pb->conds[0].weighting == RC_WEIGHT_WB ? ", W_b" :
                             pb->conds[0].weighting == RC_WEIGHT_WK ? ", W_k" : ", W_d") : "";
  snprintf(out, size, "%s r.m.s.%s (%s)", name, how, rc_quantity_unit(q));
}

/* The figure with its provenance footer. */
static int draw(figure *f, const plot_vary_opts *o, const rc_cli_model *m)
{
  char msg[4096], footer[RC_FIG_PROVENANCE_SIZE];
  rc_fig_provenance(footer, sizeof footer, o->argc, o->argv, &m->params);
  f->fig.footer = footer;
  if (rc_gnuplot_draw(&f->fig, o->output, o->keep_script, msg, sizeof msg)) {
    rc_error("%s", msg);
    return RC_EXIT_FAILURE;
  }
  return RC_EXIT_OK;
}

/* The design of a parameter file over the baseline, for --optimum. */
static int read_design(const char *path, const rc_params *base, rc_params *p)
{
  size_t length;
  char *text = rc_read_file(path, &length);
  if (!text) {
    rc_error("%s: %s", path, strerror(errno));
    return -1;
  }
  rc_parse_error err;
  *p = *base;
  const rc_status s = rc_params_parse(text, length, p, &err);
  free(text);
  if (s != RC_OK) {
    rc_error("%s:%zu: %s%s%s", path, err.line, err.name, err.name[0] ? ": " : "", rc_strerror(s));
    return -1;
  }
  return 0;
}

/* --------------------------------------------------------------- carpet */

/* A carpet's grid: the variables' values, the response combined over the conditions
 * at each point (x fastest), and the points where a limit breaks. */
typedef struct {
  size_t nx, ny;
  double *x, *y, *z, *out;   /* out: every quantity at every point and condition */
  unsigned char *broken;
  size_t n_broken;
} carpet_grid;

static void carpet_grid_free(carpet_grid *g)
{
  free(g->x), free(g->y), free(g->z), free(g->out), free(g->broken);
}

/* Sweep the grid and combine response q (rc_opt_combine) at each point; mark where
 * any limit breaks at any condition. */
static int carpet_compute(const plot_vary_opts *o, const rc_opt_problem *pb, size_t q,
                          carpet_grid *g)
{
  const size_t np = g->nx * g->ny;
  g->x = malloc(g->nx * sizeof *g->x), g->y = malloc(g->ny * sizeof *g->y);
  g->z = malloc(np * sizeof *g->z);
  g->out = malloc(np * pb->n_conds * RC_N_QUANTITIES * sizeof *g->out);
  g->broken = calloc(np, 1);
  if (!g->x || !g->y || !g->z || !g->out || !g->broken) {
    rc_error("plot carpet: out of memory");
    return RC_EXIT_FAILURE;
  }
  rc_sweep_grid(pb->vars[0].lo, pb->vars[0].hi, g->nx, o->st.log_grid[0], g->x);
  rc_sweep_grid(pb->vars[1].lo, pb->vars[1].hi, g->ny, o->st.log_grid[1], g->y);
  rc_sweep sw = {.base = pb->base, .vars = pb->vars, .n_vars = 2, .values = {g->x, g->y},
                 .n = {g->nx, g->ny}, .conds = pb->conds, .n_conds = pb->n_conds, .n_shards = 1};
  size_t failed = 0;
  const rc_status st = rc_sweep_run(&sw, g->out, &failed);
  if (st != RC_OK) {
    rc_error("plot carpet: point %zu: %s", failed + 1, rc_strerror(st));
    return RC_EXIT_FAILURE;
  }
  g->n_broken = 0;
  for (size_t p = 0; p < np; ++p) {
    const double *row = g->out + p * pb->n_conds * RC_N_QUANTITIES;
    g->z[p] = rc_opt_combine(pb, row, q);
    for (size_t j = 0; j < pb->n_limits; ++j)
      for (size_t k = 0; k < pb->n_conds; ++k) {
        const rc_opt_limit *l = &pb->limits[j];
        const double v = row[k * RC_N_QUANTITIES + l->quantity];
        g->broken[p] |= l->upper ? v > l->limit : v < l->limit;
      }
    g->n_broken += g->broken[p];
  }
  return RC_EXIT_OK;
}

/* The map of the grid, and its hatching's legend: "broken: rail <= 0.4". */
static void carpet_map(figure *f, const plot_vary_opts *o, const rc_opt_problem *pb,
                       const carpet_grid *g)
{
  f->map = (rc_plot_map){g->x, g->y, g->nx, g->ny, o->st.log_grid[0], o->st.log_grid[1], g->z,
                         g->broken, f->legend[3], 10, f->zlabel};
  f->panel.map = &f->map;
  size_t n = (size_t)snprintf(f->legend[3], sizeof f->legend[3],
                              g->n_broken ? "broken:" : "no limit broken:");
  for (size_t j = 0; j < pb->n_limits && n < sizeof f->legend[3]; ++j) {
    char name[64];
    plain_markup(name, sizeof name, rc_quantity_name(pb->limits[j].quantity));
    n += (size_t)snprintf(f->legend[3] + n, sizeof f->legend[3] - n, " %s %s %g", name,
                          pb->limits[j].upper ? "≤" : "≥", pb->limits[j].limit);
  }
  if (!pb->n_limits)
    f->map.broken = NULL, f->map.broken_title = "no limit given";
}

/* Labels, title, axes over the grid's extent, and the current design (and --optimum)
 * marked. */
static void carpet_frame(figure *f, const plot_vary_opts *o, const rc_cli_model *m,
                         const rc_opt_problem *pb, size_t q, const carpet_grid *g,
                         const rc_params *opt)
{
  quantity_label(f->zlabel, sizeof f->zlabel, q, pb);
  axis_label(f->xlabel, sizeof f->xlabel, &pb->vars[0]);
  axis_label(f->ylabel, sizeof f->ylabel, &pb->vars[1]);
  char conds[512], name[64], vehicle[2 * RC_FIG_PROVENANCE_SIZE];
  rc_cli_vary_conditions_text(&o->st, pb, conds, sizeof conds);
  plain_markup(name, sizeof name, rc_quantity_name(q));
  vehicle_markup(vehicle, sizeof vehicle, m);
  snprintf(f->title, sizeof f->title, "%s over a %zu x %zu grid\n%s, %s", name, g->nx, g->ny,
           vehicle, conds);
  f->panel.title = f->title;
  f->panel.xlabel = f->xlabel;
  f->panel.ylabel = f->ylabel;
  f->panel.logx = o->st.log_grid[0];
  f->panel.logy = o->st.log_grid[1];
  f->panel.key = RC_PLOT_KEY_ABOVE;   /* a carpet fills its frame: no corner is free */
  const double *x = g->x, *y = g->y;
  if (o->st.log_grid[0])
    f->panel.xtics = log_tics(f, 0, x[0], x[g->nx - 1]);
  if (o->st.log_grid[1])
    f->panel.ytics = log_tics(f, 1, y[0], y[g->ny - 1]);
  f->panel.xmin = x[0], f->panel.xmax = x[g->nx - 1];
  f->panel.ymin = y[0], f->panel.ymax = y[g->ny - 1];
  mark(f, rc_opt_var_value(&pb->vars[0], &m->params), rc_opt_var_value(&pb->vars[1], &m->params),
       RC_PLOT_BLACK, "current design");
  if (opt)
    mark(f, rc_opt_var_value(&pb->vars[0], opt), rc_opt_var_value(&pb->vars[1], opt),
         RC_PLOT_VERMILLION, "optimum (--optimum)");
}

static int carpet(plot_vary_opts *o, rc_cli_model *m, const rc_opt_problem *pb)
{
  size_t q;
  if (quantity_of("--response", o->response, &q))
    return RC_EXIT_USAGE;
  if (pb->n_vars != 2) {
    rc_error("plot carpet: give two --vary NAME=LO:HI:N");
    return RC_EXIT_USAGE;
  }
  rc_params opt;
  if (o->optimum && read_design(o->optimum, &m->base, &opt))
    return RC_EXIT_USAGE;
  carpet_grid g = {.nx = o->st.points[0], .ny = o->st.points[1]};
  if (g.nx * g.ny > 1000000) {
    rc_error("plot carpet: %zu points: at most 10^6", g.nx * g.ny);
    return RC_EXIT_USAGE;
  }
  figure *f = calloc(1, sizeof *f);
  int rc = f ? carpet_compute(o, pb, q, &g) : RC_EXIT_FAILURE;
  if (!f)
    rc_error("plot carpet: out of memory");
  if (rc == RC_EXIT_OK) {
    figure_init(f, o);
    carpet_map(f, o, pb, &g);
    carpet_frame(f, o, m, pb, q, &g, o->optimum ? &opt : NULL);
    rc = draw(f, o, m);
  }
  carpet_grid_free(&g);
  free(f);
  return rc;
}

/* ---------------------------------------------------------------- front */

/* (b, a) of a design: a combined as the objective, b as a limit binds (the worst). */
static int design_point(const rc_opt_problem *pb, const rc_params *p, size_t a, size_t b,
                        double *xa, double *xb)
{
  double values[RC_OPT_MAX_CONDS * RC_N_QUANTITIES];
  const rc_status s = rc_opt_evaluate(pb, p, values);
  if (s != RC_OK) {
    rc_error("plot front: %s", rc_strerror(s));
    return -1;
  }
  *xa = rc_opt_combine(pb, values, a);
  *xb = -INFINITY;
  for (size_t k = 0; k < pb->n_conds; ++k)
    *xb = fmax(*xb, values[k * RC_N_QUANTITIES + b]);
  return 0;
}

static int front(plot_vary_opts *o, rc_cli_model *m, rc_opt_problem *pb)
{
  size_t a, b;
  if (quantity_of("--minimize", o->response, &a) || quantity_of("--against", o->against, &b))
    return RC_EXIT_USAGE;
  if (a == b) {
    rc_error("--against: %s is the response minimised; give another", o->against);
    return RC_EXIT_USAGE;
  }
  pb->objective = a;
  const size_t n = o->points > 0 ? (size_t)o->points : 20;
  rc_front_point *pts = calloc(n, sizeof *pts);
  double *fx = malloc(n * sizeof *fx), *fy = malloc(n * sizeof *fy);
  figure *f = calloc(1, sizeof *f);
  if (!pts || !fx || !fy || !f) {
    free(pts), free(fx), free(fy), free(f);
    rc_error("plot front: out of memory");
    return RC_EXIT_FAILURE;
  }
  size_t evals = 0;
  const double t0 = rc_io_now();
  const rc_status s = rc_front(pb, b, n, pts, &evals);
  int rc = RC_EXIT_OK;
  double ca = 0, cb = 0, ba = 0, bb = 0;
  if (s != RC_OK) {
    rc_error("plot front: %s", rc_strerror(s));
    rc = RC_EXIT_FAILURE;
  }
  const int same = !memcmp(&m->base, &m->params, sizeof m->base);
  if (rc == RC_EXIT_OK && (design_point(pb, &m->params, a, b, &ca, &cb) ||
                           (!same && design_point(pb, &m->base, a, b, &ba, &bb))))
    rc = RC_EXIT_FAILURE;
  if (rc == RC_EXIT_OK) {
    size_t shown = 0;
    for (size_t i = 0; i < n; ++i) {
      const int good = pts[i].outcome == RC_OPT_OPTIMUM || pts[i].outcome == RC_OPT_MAXEVAL;
      fx[i] = good ? pts[i].b : NAN, fy[i] = good ? pts[i].a : NAN;
      shown += good;
    }
    if (isatty(2))
      fprintf(stderr, "plot front: %zu optimisations, %zu evaluations, %.2f s\n", n, evals,
              rc_io_now() - t0);
    figure_init(f, o);
    snprintf(f->legend[3], sizeof f->legend[3], "trade-off front (%zu of %zu optima)", shown, n);
    f->series[0] = (rc_plot_series){f->legend[3], 1, RC_PLOT_LINESPOINTS, fx, fy, NULL, n,
                                    RC_PLOT_BLUE, RC_PLOT_SOLID, 2, RC_PLOT_MARK_NONE};
    f->panel.n_series = 1;
    mark(f, cb, ca, RC_PLOT_VERMILLION, same ? "current design (= baseline)" : "current design");
    if (!same)
      mark(f, bb, ba, RC_PLOT_BLACK, "baseline");
    quantity_label(f->xlabel, sizeof f->xlabel, b, pb);
    quantity_label(f->ylabel, sizeof f->ylabel, a, pb);
    char conds[512], an[64], bn[64], vars[256];
    size_t k = 0;
    for (size_t i = 0; i < pb->n_vars && k < sizeof vars; ++i) {
      char v[64];
      plain_markup(v, sizeof v, rc_opt_var_name(&pb->vars[i]));
      k += (size_t)snprintf(vars + k, sizeof vars - k, "%s%s", i ? ", " : "", v);
    }
    rc_cli_vary_conditions_text(&o->st, pb, conds, sizeof conds);
    plain_markup(an, sizeof an, rc_quantity_name(a));
    plain_markup(bn, sizeof bn, rc_quantity_name(b));
    char vehicle[2 * RC_FIG_PROVENANCE_SIZE];
    vehicle_markup(vehicle, sizeof vehicle, m);
    snprintf(f->title, sizeof f->title, "%s against %s over %s\n%s, %s", an, bn, vars, vehicle,
             conds);
    f->panel.title = f->title;
    f->panel.xlabel = f->xlabel;
    f->panel.ylabel = f->ylabel;
    f->panel.grid = 1;
    f->panel.key = RC_PLOT_KEY_ABOVE;
    rc = draw(f, o, m);
  }
  free(pts), free(fx), free(fy), free(f);
  return rc;
}

void rc_plot_vary_kinds(FILE *out)
{
  fputs("  carpet     a response over a 2-D sweep, limits hatched (plot carpet --help)\n"
        "  front      the trade-off front of two responses (plot front --help)\n", out);
}

int rc_plot_vary_kind(const char *name)
{
  return !strcmp(name, "carpet") || !strcmp(name, "front");
}

int rc_cmd_plot_vary(int argc, char **argv)
{
  /* argv[0] "plot", argv[1] the kind */
  rc_cli_model m;
  plot_vary_opts o;
  memset(&o, 0, sizeof o);
  o.front = !strcmp(argv[1], "front");
  rc_cli_model_init(&m);
  rc_cli_vary_init(&o.st, &m);
  o.st.grid = !o.front;
  const char *const help[] = {o.front ? front_usage : carpet_usage, rc_cli_model_help, NULL};
  /* the command as typed, for the footer: argv is reused below */
  char **typed = malloc((size_t)argc * sizeof *typed);
  if (!typed)
    return rc_error("out of memory"), RC_EXIT_FAILURE;
  memcpy(typed, argv, (size_t)argc * sizeof *typed);
  o.argc = argc;
  o.argv = typed;
  /* the kind is read; the rest parses as a command of its own, named in messages */
  char name[16];
  snprintf(name, sizeof name, "plot %s", o.front ? "front" : "carpet");
  argv[1] = name;
  int status = rc_cli_parse_model(argc - 1, argv + 1, help, NULL, &m, plot_vary_option, &o);
  rc_opt_problem pb;
  if (status != RC_CLI_CONTINUE)
    ;
  else if (!o.output) {
    rc_error("plot: -o FILE is required (.png, .svg or .pdf)");
    status = RC_EXIT_USAGE;
  } else if (rc_plot_format_of(o.output) < 0) {
    rc_error("-o: '%s': the format comes from the extension: .png, .svg or .pdf", o.output);
    status = RC_EXIT_USAGE;
  } else if (rc_cli_vary_finish(&o.st, &pb))
    status = RC_EXIT_USAGE;
  else
    status = o.front ? front(&o, &m, &pb) : carpet(&o, &m, &pb);
  free(typed);
  return status;
}
