/* The figures of plot, report and the workbench's export (cli_figure.c and the
 * files of each family, cli_plot_freq.c, cli_plot_speed.c, cli_plot_doe.c,
 * cli_plot_sens.c): each kind computes its curves from the core into a canvas,
 * describes them as an rc_plot_figure (plot.h) and hands that to rc_gnuplot_draw
 * (gnuplot.c). */
#ifndef RC_CLI_FIGURE_H
#define RC_CLI_FIGURE_H

#include "breakdown.h"
#include "cli.h"
#include "doe.h"
#include "plot.h"

/* The kinds of figure, in the order plot --help lists them. */
enum {
  RC_FIG_PSD, RC_FIG_TRANSFER, RC_FIG_ROAD, RC_FIG_SPEED, RC_FIG_PARETO, RC_FIG_EFFECTS,
  RC_FIG_WEIGHTING, RC_FIG_SENSITIVITY, RC_FIG_EFFECTS_MAP, RC_FIG_BREAKDOWN, RC_FIG_N_KINDS
};

typedef struct {
  int kind;
  const char *output;
  unsigned width, height;   /* 0: the kind's default */
  int keep_script;
  int in_phase;             /* transfer: all four wheels together */
  size_t response;          /* pareto, effects */
  const char *response_name;   /* --response as given (a table's column) */
  const char *table;        /* pareto, effects: --table FILE.csv */
  int speed_given, range_given;   /* --speed, --range were given */
  const char *model_arg;    /* the first model option besides --speed and --range */
  rc_cli_design_opts design;   /* pareto, effects: the DOE's design options */
  const char *design_arg;   /* the first of them given, or NULL (the paper's design) */
  char design_word[64];     /* its name */
  double v_lo, v_hi;        /* speed */
  rc_cli_model m;           /* the vehicle */
  rc_cli_model b;           /* --baseline: its vehicle options follow the flag */
  int has_baseline;
  int long_names;           /* pareto, effects, sensitivity: factor descriptions */
  int map_st;               /* effects-map: Sobol total-order ST, not the 32-run effect */
  int argc;                 /* the command line, for the provenance footer: the */
  char **argv;              /* first argv rc_fig_common_option sees (plot's, report's) */
  /* issue 15: psd --breakdown (bands, modes, cumulative r.m.s.) and --bands */
  int breakdown;
  const char *bands_text;   /* --bands as given; NULL: the default bands */
  rc_bands bands;           /* parsed once --band is known; n_bands 0 (rc_fig_opts_init):
                             * the defaults */
  /* issue 11: plot psd --output NAME[,NAME...]: any output psd takes, up to
   * RC_FIG_PSD_OUTPUTS of one unit; n_outputs 0: seat and rail */
  rc_output outputs[RC_N_OUTPUTS];
  size_t n_outputs;
} rc_fig_opts;

/* Default size of PDF and SVG figures: a report column, 16 cm wide and 10 cm high
 * (effects, a grid of 13 panels: 16 cm), with 10 pt text. PDF sizes are in points,
 * SVG's in CSS pixels, 96 an inch. */
#define RC_FIG_COLUMN_WIDTH_CM 16.0
#define RC_FIG_COLUMN_HEIGHT_CM 10.0
#define RC_FIG_COLUMN_EFFECTS_HEIGHT_CM 16.0
#define RC_FIG_COLUMN_FONT 10

/* A design around the vehicle (the paper's 32 runs unless plot's design options
 * say otherwise), run at one speed, fitted for one response. */
typedef struct {
  double speed_kmh;
  rc_design *d;
  rc_doe_fit *fit;
  double *y;                /* response k of row r at y[k * d->n_runs + r] */
} rc_fig_study;


/* Everything a kind needs to compute. Builders print nothing (the workbench calls
 * them with its screen up): a failure leaves its message in msg. */
typedef struct {
  const rc_fig_opts *o;
  rc_modal *modal, *base_modal;   /* the vehicle and the --baseline one */
  rc_eval *ev;
  rc_fig_study *study;               /* the DOE at o->m.cond's speed, when already run */
  const rc_design *design;        /* the DOE's design; NULL: the paper's */
  const rc_cli_table *table;      /* --table: the fitted response to chart instead */
  const char *sens_table;         /* sensitivity --table: a 'sensitivity --format csv' */
  const rc_csv *sens_csv;         /* file, and what it holds */
  char msg[4096];
} rc_fig_engine;

typedef struct rc_fig_canvas rc_fig_canvas;
typedef int (*rc_fig_builder)(rc_fig_canvas *cv, rc_fig_engine *e);

/* The kinds: name, builder, default size, whether it draws a baseline, and the
 * words plot --help gives it (the help's list is printed from this table). */
typedef struct {
  const char *name;
  rc_fig_builder build;
  unsigned width, height;
  int baseline;          /* accepts --baseline */
  const char *summary;
} rc_fig_kind;
extern const rc_fig_kind rc_fig_kinds[RC_FIG_N_KINDS];

#define RC_FIG_PSD_OUTPUTS 4     /* plot psd --output: at most this many curves */
#define RC_FIG_VEHICLE_CHARS 48   /* a longer vehicle name is cut, "..." (plot --help) */
#define RC_FIG_PROVENANCE_SIZE 400

/* The vehicle for titles: its parameter file's name (the last -p, cut to
 * RC_FIG_VEHICLE_CHARS), "default vehicle" without one; "with k_d=30000" for one
 * --set or --level, "with 3 changes" for more. */
void rc_fig_vehicle_name(char *buf, size_t size, const rc_cli_model *m);
/* The footer every figure carries: rc_provenance_line's program version, date (UTC;
 * SOURCE_DATE_EPOCH when set), SHA-256 of the parameter set (the report's) and the
 * command as typed (argv of the subcommand). */
void rc_fig_provenance(char *buf, size_t size, int argc, char *const *argv, const rc_params *p);

/* User text (a file name, a vehicle's name) as enhanced-text markup that prints as
 * typed, into out[size] (cut to fit). */
void rc_fig_verbatim(char *out, size_t size, const char *s);

/* The DOE response named `name` (seat, rail, z_b, ...), or -1. */
int rc_fig_response_lookup(const char *name);

/* `design` (NULL: the paper's, in Table 1's run order) around `center`, run at n
 * speeds at once: st[v] gets the responses at speeds[v]. */
rc_status rc_fig_study_run(rc_fig_study *st, size_t n, const double *speeds,
                           const rc_params *center, const rc_conditions *c, double range,
                           const rc_design *design);
rc_status rc_fig_study_fit(rc_fig_study *st, size_t response);
void rc_fig_study_free(rc_fig_study *st);
/* Response k of each run. */
const double *rc_fig_study_y(const rc_fig_study *st, size_t response);

void rc_fig_opts_init(rc_fig_opts *o);
/* --size WxH. */
int rc_fig_parse_size(const char *v, unsigned *w, unsigned *h);
/* Options shared by plot and report (the model's, -o, --size, --keep-script); 1 when
 * argv[*i] was one, 0 when not, -1 on a bad value. */
int rc_fig_common_option(rc_fig_opts *o, int argc, char **argv, int *i);
/* The engine for the vehicle `now` (and `base` when not NULL). */
int rc_fig_engine_open(rc_fig_engine *e, const rc_fig_opts *o, const rc_params *now,
                       const rc_params *base);
void rc_fig_engine_close(rc_fig_engine *e);
/* Build a figure of `kind` and draw it into `path`: the engine's models are ready.
 * A failure's message is in e->msg. */
int rc_fig_draw(rc_fig_engine *e, int kind, const char *path, unsigned width, unsigned height,
                int keep_script);

/* Workbench export: psd.png (against base), pareto-seat.png, effects-seat.png into
 * dir; 0, or 1 with msg; prints nothing. */
int rc_plot_export(const rc_params *now, const rc_params *base, const rc_conditions *cond,
                   double range, const char *dir, char *msg, size_t msg_size);

#endif
