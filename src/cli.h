/* Shared command-line layer: subcommand entry points, the model options every
 * computing subcommand accepts, and message helpers. Only the CLI prints. */
#ifndef RC_CLI_H
#define RC_CLI_H

#include <stdio.h>

#include "buf.h"
#include "cli_io.h"
#include "doe.h"
#include "rc.h"


#define RC_MAX_SPEEDS 64
#define RC_MAX_FILES 64
#define RC_MAX_SETS 128

/* What the model options describe: the vehicle and the running conditions. */
typedef struct {
  rc_params base;          /* defaults + files + --set: the DOE/TUI baseline */
  rc_params params;        /* base + --level: what is evaluated */
  rc_conditions cond;      /* speed = speeds[0] */
  double speeds[RC_MAX_SPEEDS];
  size_t n_speeds;
  size_t max_speeds;       /* how many --speed values the command takes (default 1) */
  int vehicle_only;        /* the command has no road or speed: refuse those options */
  char road[16];           /* "B", or "custom" when --gd0 was given */
  int road_given, gd0_given;
  double range;            /* DOE level range, --range, default 0.3 */
  rc_limits limits;        /* working-space and road-holding limits (files, --set) */
  double iri;              /* --iri, m/km; 0 when not given (then gd0 is from it) */
  char name[RC_NAME_MAX + 1];   /* the files' `name =` (the last file's that has one), or "" */
  /* raw options, resolved by rc_cli_model_finish */
  const char *files[RC_MAX_FILES];
  size_t n_files;
  const char *sets[RC_MAX_SETS];
  size_t n_sets;
  const char *levels[RC_MAX_SETS];
  size_t n_levels;
} rc_cli_model;

void rc_cli_model_init(rc_cli_model *m);
/* If argv[*i] is a model option (-p, --set, --level, --speed, --road, --gd0,
 * --waviness, --weighting, --band, --range; "--opt=value" or "--opt value"),
 * consume it (advancing *i past its value) and return 1; return 0 when it is not one;
 * print a message and return -1 when its value is bad. */
int rc_cli_model_option(rc_cli_model *m, int argc, char **argv, int *i);
/* "paper" or the constant of --coherence, for settings lines; buf of RC_NUM_SIZE. */
const char *rc_cli_coherence_text(const rc_conditions *c, char *buf);
/* Load files in order, then --set, then --level; print the first error
 * (`ridecomfort: FILE:LINE: message`) and return RC_EXIT_USAGE, else RC_EXIT_OK. */
int rc_cli_model_finish(rc_cli_model *m);
/* The text of the model options for --help; the vehicle options alone, for the
 * commands that set vehicle_only. */
extern const char rc_cli_model_help[];
extern const char rc_cli_vehicle_help[];

/* A complete parameter file of p (ridecomfort-params(5)), as 'params --dump'
 * prints it: every value in the shortest text that reads back exactly. */
void rc_cli_params_text(rc_buf *b, const rc_params *p);
/* The same, with the vehicle's `name =` line first when name is not NULL or "". */
void rc_cli_params_text_named(rc_buf *b, const rc_params *p, const char *name);

/* Option value helper: for "--name=value" or "--name value" at argv[*i]; returns the
 * value (advancing *i when it was the next argument) or NULL when argv[*i] is not
 * `name`. Prints and sets *bad when the value is missing. */
const char *rc_cli_value(const char *name, int argc, char **argv, int *i, int *bad);
/* The value of -o FILE or its long spelling --output FILE (rc_cli_value). */
const char *rc_cli_output_file(int argc, char **argv, int *i, int *bad);
/* --speeds LIST at argv[*i], the studies' spelling of the model option --speed: 1
 * taken into m, 0 not --speeds, -1 bad. *given is set by it or any --speed option. */
int rc_cli_speeds_option(rc_cli_model *m, int argc, char **argv, int *i, int *given);
/* Appends v to a repeatable option's list of at most max; -1 with one line naming
 * `option` when it is full. */
int rc_cli_push(const char **list, size_t *n, size_t max, const char *option, const char *v);
/* --format text|csv|json, shared by every command that has it. */
typedef enum { RC_FMT_TEXT, RC_FMT_CSV, RC_FMT_JSON } rc_format;
/* Parse a --format value, printing `ridecomfort: --format: ...` when it is bad. */
int rc_cli_format(const char *text, rc_format *format);

/* A subcommand's own options, for rc_cli_parse: 1 when argv[*i] was one (with its
 * value, advancing *i), 0 when it is not, -1 when it is bad (message printed). */
typedef int (*rc_cli_take)(void *ctx, int argc, char **argv, int *i);

/* rc_cli_parse's "all arguments taken, go on". */
#define RC_CLI_CONTINUE (-1)

/* The option loop every subcommand shares, argv[0] being its name: -h/--help prints
 * the NULL-terminated help texts and returns RC_EXIT_OK; --format goes into *format
 * when format is not NULL; every other argument goes to take (which may be NULL).
 * Returns RC_CLI_CONTINUE, or the exit status to return at once (RC_EXIT_USAGE after
 * a message, an unknown option included). */
int rc_cli_parse(int argc, char **argv, const char *const *help, rc_format *format,
                 rc_cli_take take, void *ctx);

/* rc_cli_parse with the model options taken first (into *m), then the command's own;
 * then rc_cli_model_finish. Returns RC_CLI_CONTINUE or the exit status. */
int rc_cli_parse_model(int argc, char **argv, const char *const *help, rc_format *format,
                       rc_cli_model *m, rc_cli_take take, void *ctx);

/* Parse a number for an option, printing `ridecomfort: OPT: 'X' is not a number`. */
int rc_cli_number(const char *option, const char *text, double *value);
/* rc_cli_number within LO..HI (both taken): else -1 after "OPTION: 'TEXT' is outside
 * LO-HI UNIT". */
int rc_cli_number_in(const char *option, const char *text, double lo, double hi,
                     const char *unit, double *value);
/* 0 when G_d(n0) is in RC_GD0_MIN..RC_GD0_MAX; else -1 after "OPTION: WHAT is
 * outside the roughness the model takes, ..." (WHAT as given: "'2'") */
int rc_cli_gd0_refused(const char *option, const char *what, double gd0);

/* The names of a table joined for a message: "a, b, c or d" (sep ", ", last " or ")
 * or "a b c d" (both " "). Returns buf. */
const char *rc_cli_list(char *buf, size_t size, const char *const *names, size_t n,
                        const char *sep, const char *last);
/* Help text: head, then the words each after a blank, filled up to width columns,
 * continuation lines indented by indent; ends with a newline. Returns buf. */
const char *rc_cli_wrap(char *buf, size_t size, const char *head, const char *const *words,
                        size_t n, size_t indent, size_t width);
/* The DOE factors' names, "k_t k_sf ... d_e", from rc_factor_table. */
const char *rc_cli_factor_list(void);
/* "1 run", "2 runs": counts in text agree with their noun. */
const char *rc_cli_noun(size_t n, const char *one, const char *many);

/* The limits the triangle exceeds, in words ("front left suspension: 3-sigma travel
 * ... bottoming likely"), joined by sep; the length written (0: none exceeded). */
/* What an ISO 2631-1 Annex C comfort label is attached to: the weighting's note,
 * and the paragraph text output prints under the seat and rail values. */
const char *rc_cli_comfort_weighting_note(rc_weighting w);
void rc_cli_comfort_basis(rc_weighting w, const char *indent, FILE *out);
size_t rc_cli_triangle_warnings(const rc_triangle *t, const rc_limits *l, const char *sep,
                                char *buf, size_t size);

/* Subcommands: each takes argv with argv[0] = the subcommand name. */
int rc_cmd_eval(int argc, char **argv);
int rc_cmd_psd(int argc, char **argv);
int rc_cmd_params(int argc, char **argv);
int rc_cmd_modes(int argc, char **argv);
int rc_cmd_doe(int argc, char **argv), rc_cmd_design(int argc, char **argv), rc_cmd_analyze(int argc, char **argv);
int rc_cmd_doe_audit(int argc, char **argv);   /* cli_audit.c: doe audit */
int rc_cmd_tui(int argc, char **argv);
int rc_cmd_plot(int argc, char **argv), rc_cmd_report(int argc, char **argv);
int rc_cmd_fourposter(int argc, char **argv), rc_cmd_calibrate(int argc, char **argv);
int rc_cmd_validate(int argc, char **argv);
int rc_cmd_optimize(int argc, char **argv), rc_cmd_sweep(int argc, char **argv);
/* plot carpet and plot front (cli_plot_vary.c), which rc_cmd_plot hands on. */
int rc_plot_vary_kind(const char *name);
void rc_plot_vary_kinds(FILE *out);   /* their lines of plot --help */
int rc_cmd_plot_vary(int argc, char **argv);
int rc_cmd_drive(int argc, char **argv), rc_cmd_profile(int argc, char **argv);
/* plot drive, plot profile (cli_plot_road.c): argv[0] "plot", argv[1] the kind. */
int rc_plot_road(int argc, char **argv);
int rc_cmd_sensitivity(int argc, char **argv);   /* cli_sensitivity.c */
/* The DOE design options of doe and design (cli_doe.c), for plot pareto and effects:
 * --factors, --design, --generators, --order, --seed. The option call returns 1
 * consumed, 0 not one, -1 bad (printed); build prints its error or the design's
 * warnings, and returns NULL on a bad design. */
typedef struct {
  const char *factors, *kind, *generators, *order;
  unsigned long seed;
} rc_cli_design_opts;
int rc_cli_design_option(rc_cli_design_opts *o, int argc, char **argv, int *i);
rc_design *rc_cli_design_build(const rc_cli_design_opts *o);

/* One response of a table that `ridecomfort analyze` reads, fitted as analyze fits
 * it (cli_doe.c), for plot pareto and effects. */
typedef struct {
  rc_design *d;                  /* the rows' design */
  rc_doe_fit *fit;
  double *y;                     /* the response of each row */
  char response[RC_DOE_NAME_MAX];
  double speed_kmh;              /* the rows' speed; NAN when the table has none */
  double range;                  /* level step of its settings line; 0 when unknown */
  size_t header_line;
} rc_cli_table;
/* `response` NULL: the first response column. With a speed_kmh column, the rows at
 * speed_kmh: given (speed_given), it must be in the table; else the table's only
 * speed, or speed_kmh (the default) when the table has it. Prints `FILE:LINE:
 * message` and returns RC_EXIT_USAGE (RC_EXIT_FAILURE out of memory); 0 done. */
int rc_cli_table_fit(const char *path, const char *response, double speed_kmh,
                     int speed_given, rc_cli_table *out);
void rc_cli_table_free(rc_cli_table *t);

/* The arguments of a merge subcommand (doe merge, sweep merge, sensitivity merge):
 * -o FILE, --format when with_format, then the files. Help prints usage. Returns
 * RC_CLI_CONTINUE, or the exit status to return (one line on stderr naming
 * `command`, "doe merge"). */
#define RC_MERGE_MAX_FILES 4096
typedef struct {
  const char *out;
  rc_format fmt;           /* RC_FMT_TEXT unless --format */
  const char *files[RC_MERGE_MAX_FILES];
  size_t n_files;
} rc_merge_args;
int rc_cli_merge_args(int argc, char **argv, const char *command, const char *usage,
                      int with_format, rc_merge_args *a);

#endif
