/* The command line of the sensitivity study, shared by design, doe, analyze and the
 * DOE plots: tables of numbers read as designs and responses (cli_table.c), and the
 * design options, a design's text and JSON, and an analysis's text, CSV and JSON
 * (cli_study.c). Each command's own code is in cli_<command>.c. */
#ifndef RC_CLI_STUDY_H
#define RC_CLI_STUDY_H

#include <stdint.h>

#include "buf.h"
#include "cli.h"
#include "cli_io.h"
#include "doe.h"

/* ------------------------------------------------------- tables of numbers */

/* A CSV table of numbers with a header line (rc_csv, each field a number or
 * empty); the settings line, "# ridecomfort doe ...", of the file or of
 * settings.txt beside it. */
typedef struct {
  rc_csv csv;                 /* the file as read */
  char *settings_text;        /* settings.txt beside the file, when read */
  const char *settings;       /* "ridecomfort doe ..." of the settings line, or NULL */
  size_t header_line;
  const char *header_text;    /* the header line as read */
  size_t n_cols, n_rows;
  const char **name;          /* the column names */
  double *v;                  /* n_rows x n_cols, row-major */
  unsigned char *empty;       /* same layout: the field was empty */
  size_t *line;               /* file line of each row */
  const char **raw;           /* each row's text */
} rc_numtable;

/* Read a table whose every field is a number or empty. Prints `FILE:LINE: message`
 * and returns -1. */
int rc_numtable_read(const char *path, rc_numtable *t);
void rc_numtable_free(rc_numtable *t);
int rc_numtable_column(const rc_numtable *t, const char *name);
/* The table's settings: its own "# ridecomfort doe" line, else settings.txt in its
 * directory, else none. A settings.txt without a settings line is an error (-1). */
int rc_numtable_settings(const char *path, rc_numtable *t);
/* The settings line of a text: its first line reading "# ridecomfort doe ..." (or
 * without the "# "), cut in place; NULL when none. */
const char *rc_settings_find(char *text);
/* settings.txt in the directory of `path` (a file name); malloc'd, NULL. */
char *rc_settings_path(const char *path);

/* A table read as a design and responses:
 *   run, std   identifiers (std: the run's standard-order number, design.csv);
 *   speed_kmh  a grouping (one analysis per speed);
 *   a column named after a DOE factor: levels -1/+1, or all 0 (not varied: dropped);
 *   another column: for analyze, a factor when -1/+1 throughout, else a response;
 *   for a design (factors_only), ignored, listed in `ignored`. */
typedef struct {
  rc_numtable t;
  const char *path;
  int run_col, std_col, speed_col;
  size_t n_factors, n_resp, n_ignored;
  int factor_col[RC_DOE_MAX_COLS];
  int resp_col[RC_CSV_MAX_COLS];
  int ignored_col[RC_CSV_MAX_COLS];
} rc_dataset;

int rc_dataset_classify(rc_dataset *ds, int factors_only);
/* A std column: whole numbers from 1 to the number of rows. */
int rc_dataset_check_std(const rc_dataset *ds);
/* One line on stderr naming the columns a design from a file leaves out. */
void rc_dataset_note_ignored(const rc_dataset *ds);
/* A design of the table's rows `rows` (all when NULL), with run numbers from the
 * run column (else the row's position). */
rc_design *rc_dataset_design(const rc_dataset *ds, const size_t *rows, size_t n);

/* ---------------------------------------------------------------- designs */

/* A design and what it is, for headers and settings. */
typedef struct {
  rc_design *d;
  char kind[160];          /* "the paper's 2^(13-8) fractional factorial" */
  char spec[512];          /* settings: "paper", "full:k_t,c_sr", "file:x.csv" */
  char order[16];
  unsigned long seed;
  rc_design_props props;
  int from_file;
  int has_std;             /* the file gave the runs' standard-order numbers */
  size_t *row_line;        /* file line of each run, for a design from a file */
} rc_design_info;

extern const char rc_cli_design_help[];
/* Build the design the options describe, order it and check it; -1 after a message
 * (free di->row_line and di->d either way). */
int rc_design_info_build(const rc_cli_design_opts *o, rc_design_info *di);
void rc_design_info_free(rc_design_info *di);
/* rc_cli_design_warn of a built design: where is its file, or "design". */
void rc_design_info_warn(const rc_design_info *di, const rc_cli_design_opts *o);
/* Balance and orthogonality warnings (least squares still analyses the table). */
void rc_cli_design_warn(const char *where, const rc_design *d, const rc_design_props *p,
                        const size_t *row_line);
/* The header of a design's text: kind, runs, order, then its properties. */
void rc_design_info_text(rc_buf *b, const rc_design_info *di);
void rc_design_info_json(rc_buf *b, const rc_design_info *di);
/* The defining relation and the alias chains of two-factor interactions. */
void rc_cli_design_text_aliases(rc_buf *b, const rc_design *d, const rc_design_props *p);
/* "1", "-1" or "0". */
void rc_cli_level_text(rc_buf *b, double x);
/* design.csv: run, std (empty when unknown), the levels. */
void rc_cli_design_csv(rc_buf *b, const rc_design *d);
/* The runs' table, with the seat and rail responses at each speed when resp. */
void rc_cli_design_text_table(rc_buf *b, const rc_design *d, const double *resp,
                              const double *speeds, size_t n_speeds);
/* `{"run": 3, "std": 1, "levels": {"k_t": -1, ...}` of run r, left open. */
void rc_cli_design_json_run_levels(rc_buf *b, const rc_design *d, size_t r);
void rc_cli_design_json_runs(rc_buf *b, const rc_design *d);

/* --------------------------------------------------------------- analyses */

typedef struct {
  double alpha;
  rc_doe_method method;
  int interactions;
  const char *responses;   /* --response list, or NULL */
} rc_cli_analysis_opts;

/* --alpha, --method, --interactions, --response: 1 consumed, 0 not ours, -1 bad. */
int rc_cli_analysis_option(rc_cli_analysis_opts *o, int argc, char **argv, int *i);
/* The fit options of the analysis options. */
void rc_cli_analysis_fit_options(const rc_cli_analysis_opts *ao, rc_doe_options *opt);

/* The options of a study command (doe, doe audit): --speeds and the model's, the
 * design's and the analysis's options. 1 taken, 0 none of them, -1 bad. */
int rc_cli_study_option(rc_cli_model *m, rc_cli_design_opts *design, rc_cli_analysis_opts *an,
                        int *speeds_given, int argc, char **argv, int *i);
/* A study of the model's base vehicle, range and conditions at its speeds, on
 * `threads` threads, reporting progress through *ps as "TITLE: N/M UNIT" (begun
 * here; the caller ends it after the run). */
void rc_cli_study_begin(rc_study *s, rc_io_progress *ps, const rc_cli_model *m, int threads,
                        const char *title, const char *unit);

/* One analysis: a design, a response at a speed, its fit. */
typedef struct {
  const char *response;
  const char *unit;
  double speed;            /* NAN when the table has no speeds */
  rc_doe_fit *fit;
} rc_cli_analysis;

void rc_cli_analysis_text(rc_buf *b, const rc_cli_analysis *a, const rc_design *d,
                          const rc_alias *al, double range);
void rc_cli_effects_csv_header(rc_buf *b);
void rc_cli_analysis_csv(rc_buf *b, const rc_cli_analysis *a, const rc_design *d);
void rc_cli_analysis_json(rc_buf *b, const rc_cli_analysis *a, const rc_design *d, double range);
/* The message of a failed fit of `what`; returns -1. */
int rc_cli_fit_error(const char *what, rc_status st, const rc_doe_options *o);
/* "(seat rail ... theta_e)": the responses, for messages. */
const char *rc_response_list(void);
/* Parse --response against the available names; all when NULL. A name not there:
 * "AT--response: 'x' is not a response WHERE". */
int rc_cli_responses_select(const char *list, const char *const *names, size_t n, int *sel,
                            size_t *n_sel, const char *at, const char *where);

#endif
