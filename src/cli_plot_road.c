/* ridecomfort plot drive and plot profile (issue 13): a drive's time history with its
 * events and running r.m.s., and a profile's PSD against the ISO 8608 class bands.
 * Both chart a CSV the commands wrote (drive -o, profile -o), through the pure figure
 * description of plot.h and gnuplot.c. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_figure.h"
#include "cli_io.h"
#include "gnuplot.h"
#include "plot.h"
#include "provenance.h"

#define MAX_POINTS 8000   /* a curve's points after min/max decimation */
#define MAX_EVENTS 64

typedef struct {
  const char *table, *output;
  unsigned width, height;
  int keep_script;
  int argc;        /* plot's command line, for the footer */
  char **argv;
} road_plot_opts;

/* What drive -o and profile -o record of their run (rc_provenance_data_lines): the
 * figure's subtitle and footer. Empty fields: a file written before they did. */
typedef struct {
  char vehicle[RC_FIG_PROVENANCE_SIZE], speed[64], road[512], weighting[16], band[96],
      hash[80], command[RC_PROVENANCE_COMMAND_MAX + 8];
  char subtitle[2048];                          /* markup */
  char footer[RC_FIG_PROVENANCE_SIZE + RC_PROVENANCE_COMMAND_MAX];
} road_meta;

/* The file's record, the subtitle "VEHICLE · 36 km/h · ROAD · W_b · 0.5–80 Hz" (a
 * profile: "ROAD · the road alone: no vehicle, unweighted · fit N1–N2 cycle/m")
 * and the footer: plot's provenance line with the file's parameter hash, then the
 * command that wrote the file. */
static void read_meta(const road_plot_opts *o, const char *text, const char *fit,
                      road_meta *mt)
{
  static const char *const keys[] = {"vehicle", "speed_kmh", "road", "weighting", "band_hz",
                                     "params_sha256", "command"};
  char *const field[] = {mt->vehicle, mt->speed, mt->road, mt->weighting, mt->band, mt->hash,
                         mt->command};
  const size_t size[] = {sizeof mt->vehicle, sizeof mt->speed, sizeof mt->road,
                         sizeof mt->weighting, sizeof mt->band, sizeof mt->hash,
                         sizeof mt->command};
  for (size_t k = 0; k < sizeof keys / sizeof keys[0]; ++k)
    rc_provenance_data_value(text ? text : "", keys[k], field[k], size[k]);
  char veh[sizeof mt->vehicle * 2], road[sizeof mt->road * 2], file[1024];
  rc_fig_verbatim(veh, sizeof veh, mt->vehicle);
  rc_fig_verbatim(road, sizeof road, mt->road);
  const int w = rc_weighting_lookup(mt->weighting);
  double f1, f2;
  if (mt->vehicle[0] && w >= 0 && sscanf(mt->band, "%lf %lf", &f1, &f2) == 2)
    snprintf(mt->subtitle, sizeof mt->subtitle, "%s · %s km/h · %s · %s · %g–%g Hz", veh,
             mt->speed, road, rc_weighting_markups[w], f1, f2);
  else if (!mt->vehicle[0] && mt->road[0])
    snprintf(mt->subtitle, sizeof mt->subtitle, "%s · the road alone: no vehicle, "
             "unweighted%s%s", road, fit ? " · " : "", fit ? fit : "");
  else {
    rc_fig_verbatim(file, sizeof file, o->table);
    snprintf(mt->subtitle, sizeof mt->subtitle, "from %s (its run's vehicle and road not "
             "recorded)", file);
  }
  rc_provenance *pv = malloc(sizeof *pv);
  rc_params none;
  rc_params_default(&none);
  if (!pv) {
    snprintf(mt->footer, sizeof mt->footer, "ridecomfort %s", PACKAGE_VERSION);
    return;
  }
  rc_provenance_init(pv, o->argc, o->argv, &none);
  snprintf(pv->params_sha256, sizeof pv->params_sha256, "%.64s",
           mt->hash[0] ? mt->hash : "not recorded");
  size_t n = rc_provenance_line(mt->footer, sizeof mt->footer, pv);
  if (mt->command[0] && n < sizeof mt->footer)
    snprintf(mt->footer + n, sizeof mt->footer - n, " | data: %s", mt->command);
  free(pv);
}

static const char road_plot_usage[] =
    "Usage: ridecomfort plot drive --table FILE.csv -o IMAGE [--size WxH] [--keep-script]\n"
    "       ridecomfort plot profile --table FILE.csv -o IMAGE [--size WxH] [--keep-script]\n"
    "drive: the weighted seat and rail accelerations of a 'ridecomfort drive -o' file\n"
    "against time, its events marked where the front (solid) and rear (dashed) axles\n"
    "meet them, and their 1 s running r.m.s. with its maximum (MTVV).\n"
    "profile: the left and right PSD of a 'ridecomfort profile -o' file against the\n"
    "ISO 8608 class bounds (w = 2, G_d per cycle/m).\n";

/* One numeric column of a CSV, named; prints FILE:LINE: field and returns -1 when a
 * cell is not a finite number. */
static int column(const rc_csv *t, const char *path, const char *name, double **out)
{
  int c = rc_csv_column(t, name);
  if (c < 0) {
    rc_error("%s:%zu: no column '%s'", path, t->header_line, name);
    return -1;
  }
  double *v = malloc((t->n_rows ? t->n_rows : 1) * sizeof *v);
  if (!v) {
    rc_error("out of memory");
    return -1;
  }
  for (size_t r = 0; r < t->n_rows; ++r) {
    const char *cell = t->cell[r * t->n_cols + (size_t)c];
    if (!cell || rc_parse_double(cell, &v[r]) != RC_OK) {
      rc_error("%s:%zu: %s: '%s' is not a finite number", path, t->line[r], name,
               cell ? cell : "");
      free(v);
      return -1;
    }
  }
  *out = v;
  return 0;
}

/* Min/max decimation: buckets of the record, each drawn by its smallest and largest
 * value in time order, so that no peak is lost. Returns the points written. */
static size_t decimate(const double *x, const double *y, size_t n, double *dx, double *dy)
{
  if (n <= MAX_POINTS) {
    memcpy(dx, x, n * sizeof *x);
    memcpy(dy, y, n * sizeof *y);
    return n;
  }
  size_t buckets = MAX_POINTS / 2, m = 0;
  for (size_t b = 0; b < buckets; ++b) {
    size_t i0 = b * n / buckets, i1 = (b + 1) * n / buckets, lo = i0, hi = i0;
    for (size_t i = i0; i < i1; ++i) {
      if (y[i] < y[lo])
        lo = i;
      if (y[i] > y[hi])
        hi = i;
    }
    size_t first = lo < hi ? lo : hi, second = lo < hi ? hi : lo;
    dx[m] = x[first];
    dy[m++] = y[first];
    dx[m] = x[second];
    dy[m++] = y[second];
  }
  return m;
}

/* "# event SPEC front T s rear T s" lines of a drive file's text. */
static size_t read_events(const char *text, char (*spec)[64], double *front, double *rear)
{
  size_t n = 0;
  for (const char *line = text; line && *line && n < MAX_EVENTS;) {
    if (sscanf(line, "# event %63s front %lf s rear %lf s", spec[n], &front[n], &rear[n]) == 3)
      ++n;
    line = strchr(line, '\n');
    line = line ? line + 1 : NULL;
  }
  return n;
}

static int draw(rc_plot_figure *fig, const road_plot_opts *o)
{
  char msg[4096];
  if (rc_gnuplot_draw(fig, o->output, o->keep_script, msg, sizeof msg)) {
    rc_error("%s", msg);
    return RC_EXIT_FAILURE;
  }
  return RC_EXIT_OK;
}

static int plot_drive(const road_plot_opts *o, const rc_csv *t, const char *text,
                      rc_plot_format format)
{
  double *time = NULL, *col[4] = {NULL, NULL, NULL, NULL};
  static const char *const names[4] = {"seat_w", "rail_w", "seat_rms", "rail_rms"};
  int rc = column(t, o->table, "time", &time) ? RC_EXIT_USAGE : RC_EXIT_OK;
  for (int k = 0; k < 4 && rc == RC_EXIT_OK; ++k)
    if (column(t, o->table, names[k], &col[k]))
      rc = RC_EXIT_USAGE;
  double *px = malloc(4 * MAX_POINTS * sizeof *px), *py = malloc(4 * MAX_POINTS * sizeof *py);
  if (rc == RC_EXIT_OK && (!px || !py)) {
    rc_error("out of memory");
    rc = RC_EXIT_FAILURE;
  }
  if (rc == RC_EXIT_OK && t->n_rows < 2) {
    rc_error("%s: fewer than 2 samples", o->table);
    rc = RC_EXIT_USAGE;
  }
  if (rc == RC_EXIT_OK) {
    char spec[MAX_EVENTS][64], title[MAX_EVENTS][96], mtvv_text[2][64];
    double front[MAX_EVENTS], rear[MAX_EVENTS];
    size_t ne = read_events(text, spec, front, rear);
    rc_plot_series series[4];
    rc_plot_rule rules[2 * MAX_EVENTS + 2];
    rc_plot_label labels[MAX_EVENTS + 2];
    size_t np[4], nr = 0, nl = 0;
    static const rc_plot_color colour[2] = {RC_PLOT_BLUE, RC_PLOT_VERMILLION};
    static const char *const who[4] = {"seat", "seat rail", "seat, 1 s running r.m.s.",
                                       "seat rail, 1 s running r.m.s."};
    double mtvv[2] = {0, 0};
    for (int k = 0; k < 4; ++k) {
      np[k] = decimate(time, col[k], t->n_rows, px + k * MAX_POINTS, py + k * MAX_POINTS);
      memset(&series[k], 0, sizeof series[k]);
      series[k] = (rc_plot_series){who[k], 0, RC_PLOT_LINES, px + k * MAX_POINTS,
                                   py + k * MAX_POINTS, NULL, np[k], colour[k % 2],
                                   k % 2 ? RC_PLOT_DASHED : RC_PLOT_SOLID, k < 2 ? 1 : 2,
                                   RC_PLOT_MARK_NONE};
    }
    for (size_t i = 0; i < t->n_rows; ++i)
      for (int k = 0; k < 2; ++k)
        mtvv[k] = fmax(mtvv[k], col[2 + k][i]);
    for (size_t e = 0; e < ne; ++e) {
      rules[nr++] = (rc_plot_rule){front[e], 1, RC_PLOT_GREY, RC_PLOT_SOLID, 1};
      rules[nr++] = (rc_plot_rule){rear[e], 1, RC_PLOT_GREY, RC_PLOT_DASHED, 1};
      snprintf(title[e], sizeof title[e], "%s", spec[e]);
      labels[nl++] = (rc_plot_label){title[e], 1, front[e], 0.97 - 0.05 * (double)(e % 4),
                                     RC_PLOT_GRAPH_Y, -1, RC_PLOT_BLACK, 0.8};
    }
    rc_plot_panel p[2];
    rc_plot_panel_init(&p[0]);
    p[0].title = "Weighted acceleration (front axle: solid, rear axle: dashed at each event)";
    p[0].xlabel = "Time (s)";
    p[0].ylabel = "a_w (m/s²)";
    p[0].grid = 1;
    p[0].key = RC_PLOT_KEY_ABOVE;
    rc_plot_series top[2] = {series[1], series[0]};   /* the seat drawn over the rail */
    p[0].series = top;
    p[0].n_series = 2;
    p[0].rules = rules;
    p[0].n_rules = nr;
    p[0].labels = labels;
    p[0].n_labels = nl;
    p[0].xmin = time[0];
    p[0].xmax = time[t->n_rows - 1];
    rc_plot_rule mrules[2 * MAX_EVENTS + 2];
    memcpy(mrules, rules, nr * sizeof *rules);
    size_t mr = nr;
    rc_plot_label mlabels[2];
    for (int k = 0; k < 2; ++k) {
      mrules[mr++] = (rc_plot_rule){mtvv[k], 0, colour[k], RC_PLOT_DOTTED, 1};
      snprintf(mtvv_text[k], sizeof mtvv_text[k], "MTVV %s %.3g m/s²", k ? "rail" : "seat",
               mtvv[k]);
      mlabels[k] = (rc_plot_label){mtvv_text[k], 0, 0.01 + 0.2 * k, mtvv[k], RC_PLOT_GRAPH_X,
                                   -1, colour[k], 0.8};
    }
    rc_plot_panel_init(&p[1]);
    p[1].title = "Running r.m.s., 1 s (ISO 2631-1 eq. 6)";
    p[1].xlabel = "Time (s)";
    p[1].ylabel = "r.m.s. (m/s²)";
    p[1].grid = 1;
    p[1].key = RC_PLOT_KEY_ABOVE;
    p[1].series = series + 2;
    p[1].n_series = 2;
    p[1].rules = mrules;
    p[1].n_rules = mr;
    p[1].labels = mlabels;
    p[1].n_labels = 2;
    p[1].xmin = p[0].xmin;
    p[1].xmax = p[0].xmax;
    p[1].ymin = 0;
    p[1].ymax = 1.15 * fmax(mtvv[0], mtvv[1]);
    rc_plot_figure fig;
    rc_plot_figure_init(&fig, format, o->width ? o->width : 1100, o->height ? o->height : 800);
    fig.comment = "ridecomfort plot drive";
    road_meta *mt = malloc(sizeof *mt);
    char fig_title[sizeof mt->subtitle + 96];
    if (mt) {
      read_meta(o, text, NULL, mt);
      snprintf(fig_title, sizeof fig_title, "Drive: seat and seat-rail acceleration against time\n%s",
               mt->subtitle);
      fig.title = fig_title;
      fig.footer = mt->footer;
    }
    fig.rows = 2;
    fig.cols = 1;
    fig.panels = p;
    fig.n_panels = 2;
    rc = draw(&fig, o);
    free(mt);
  }
  free(time);
  for (int k = 0; k < 4; ++k)
    free(col[k]);
  free(px);
  free(py);
  return rc;
}

static int plot_profile(const road_plot_opts *o, const rc_csv *t, const char *text,
                        rc_plot_format format)
{
  double *n = NULL, *left = NULL, *right = NULL;
  int rc = column(t, o->table, "n", &n) || column(t, o->table, "left", &left) ||
                   column(t, o->table, "right", &right)
               ? RC_EXIT_USAGE
               : RC_EXIT_OK;
  size_t m = t->n_rows;
  if (rc == RC_EXIT_OK && m < 2) {
    rc_error("%s: fewer than 2 PSD bins", o->table);
    rc = RC_EXIT_USAGE;
  }
  if (rc == RC_EXIT_OK) {
    /* class bounds for w = 2: between class k and k + 1 at 32e-6 4^k (n/n0)^-2 */
    enum { NB = 9, NP = 2 };
    double bx[NB][NP], by[NB][NP], lo = n[0] > 0 ? n[0] : n[1], hi = n[m - 1];
    rc_plot_series series[2 + NB];
    rc_plot_label labels[8];
    char names[8][4];
    size_t ns = 0;
    static const rc_plot_color colour[2] = {RC_PLOT_BLUE, RC_PLOT_VERMILLION};
    series[ns++] = (rc_plot_series){"left", 0, RC_PLOT_LINES, n, left, NULL, m, colour[0],
                                    RC_PLOT_SOLID, 1.5, RC_PLOT_MARK_NONE};
    series[ns++] = (rc_plot_series){"right", 0, RC_PLOT_LINES, n, right, NULL, m, colour[1],
                                    RC_PLOT_DASHED, 1.5, RC_PLOT_MARK_NONE};
    for (int k = 0; k < NB; ++k) {
      double g = 8e-6 * pow(4, k);   /* lower bound of class k (A: 8e-6) */
      bx[k][0] = lo;
      bx[k][1] = hi;
      for (int j = 0; j < NP; ++j)
        by[k][j] = g * pow(bx[k][j] / 0.1, -2);
      series[ns++] = (rc_plot_series){k == 0 ? "ISO 8608 class bounds (w = 2)" : NULL, 0,
                                      RC_PLOT_LINES, bx[k], by[k], NULL, NP, RC_PLOT_GREY,
                                      RC_PLOT_DOTTED, 1, RC_PLOT_MARK_NONE};
    }
    double at = hi / 3;   /* class letters near the panel's right edge */
    for (int k = 0; k < 8; ++k) {
      snprintf(names[k], sizeof names[k], "%c", 'A' + k);
      labels[k] = (rc_plot_label){names[k], 1, at, 16e-6 * pow(4, k) * pow(at / 0.1, -2), 0,
                                  0, RC_PLOT_GREY, 1};
    }
    rc_plot_panel p;
    rc_plot_panel_init(&p);
    road_meta *mt = malloc(sizeof *mt);
    char title[sizeof mt->subtitle + 96], fit[96];
    double n1, n2;
    const char *fit_line = text ? strstr(text, "# fit over ") : NULL;
    const int has_fit = fit_line && sscanf(fit_line, "# fit over %lf-%lf", &n1, &n2) == 2;
    if (has_fit)
      snprintf(fit, sizeof fit, "fit %.3g–%.3g cycle/m", n1, n2);
    p.title = "Road profile PSD against the ISO 8608 classes";
    if (mt) {
      read_meta(o, text, has_fit ? fit : NULL, mt);
      snprintf(title, sizeof title, "Road profile PSD against the ISO 8608 classes\n%s",
               mt->subtitle);
      p.title = title;
    }
    p.xlabel = "Spatial frequency n (cycle/m)";
    p.ylabel = "G_d(n) (m³, per cycle/m)";
    p.logx = p.logy = 1;
    p.ypowers = 1;
    p.grid = 1;
    p.xmin = lo;
    p.xmax = hi;
    double top = 0, bottom = INFINITY;
    for (size_t i = 0; i < m; ++i)
      if (n[i] > 0) {
        top = fmax(top, fmax(left[i], right[i]));
        if (left[i] > 0)
          bottom = fmin(bottom, left[i]);
      }
    p.ymax = top * 10;
    p.ymin = fmax(bottom, top * 1e-7) / 10;   /* not the empty bins past the band */
    p.series = series;
    p.n_series = ns;
    p.labels = labels;
    p.n_labels = 8;
    p.key = RC_PLOT_KEY_TOP_RIGHT;
    rc_plot_figure fig;
    rc_plot_figure_init(&fig, format, o->width ? o->width : 900, o->height ? o->height : 650);
    fig.comment = "ridecomfort plot profile";
    fig.footer = mt ? mt->footer : NULL;
    fig.panels = &p;
    fig.n_panels = 1;
    rc = draw(&fig, o);
    free(mt);
  }
  free(n);
  free(left);
  free(right);
  return rc;
}

int rc_plot_road(int argc, char **argv)
{
  road_plot_opts o = {.argc = argc, .argv = argv};
  const char *kind = NULL;
  for (int i = 1; i < argc; ++i) {
    int bad = 0;
    const char *v;
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      fputs(road_plot_usage, stdout);
      return RC_EXIT_OK;
    }
    if (!kind && argv[i][0] != '-') {
      kind = argv[i];
      continue;
    }
    if (!strcmp(argv[i], "--keep-script")) {
      o.keep_script = 1;
      continue;
    }
    if ((v = rc_cli_value("--table", argc, argv, &i, &bad))) {
      o.table = v;
      continue;
    }
    if (!bad && (v = rc_cli_output_file(argc, argv, &i, &bad))) {
      o.output = v;
      continue;
    }
    if (!bad && (v = rc_cli_value("--size", argc, argv, &i, &bad))) {
      unsigned long w, h;
      char x;
      if (sscanf(v, "%lu%c%lu", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w < 100 ||
          h < 100 || w > 10000 || h > 10000) {
        rc_error("--size: '%s' is not WIDTHxHEIGHT in pixels, each 100 to 10000", v);
        return RC_EXIT_USAGE;
      }
      o.width = (unsigned)w;
      o.height = (unsigned)h;
      continue;
    }
    if (!bad)
      rc_error("plot %s: '%s' is not an option here (see 'ridecomfort plot %s --help')", kind,
               argv[i], kind);
    return RC_EXIT_USAGE;
  }
  if (!o.table || !o.output) {
    rc_error("plot %s: needs --table FILE.csv and -o IMAGE", kind);
    return RC_EXIT_USAGE;
  }
  int format = rc_plot_format_of(o.output);
  if (format < 0) {
    rc_error("%s: the image must end in .png, .svg or .pdf", o.output);
    return RC_EXIT_USAGE;
  }
  rc_csv t;
  if (rc_csv_read(o.table, &t))
    return RC_EXIT_USAGE;
  size_t length;
  char *text = rc_read_file(o.table, &length);   /* its comment lines: events, record */
  int rc = !strcmp(kind, "drive") ? plot_drive(&o, &t, text, (rc_plot_format)format)
                                  : plot_profile(&o, &t, text, (rc_plot_format)format);
  free(text);
  rc_csv_free(&t);
  return rc;
}
