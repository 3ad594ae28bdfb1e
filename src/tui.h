/* The workbench (`ridecomfort tui`): an editor of the design that shows the ride on
 * every keystroke.
 *
 * Three layers, so the tests can link all but the last without a terminal:
 *   tui_state.c    the state: design now and baseline, rows, edits, typed values,
 *                  undo/redo, the line editor (no I/O)
 *   tui_compute.c  what the screen shows, from the core library: ride values, PSD
 *                  samples, modes, main effects (no I/O)
 *   tui_format.c   text: numbers, rows, comfort bands, layout from LINES/COLS, the PSD
 *                  raster, the parameter-file text that `s` writes (no I/O)
 *   tui.c          curses: key table, drawing, prompts, files, signals (the only file
 *                  that includes curses) */
#ifndef RC_TUI_H
#define RC_TUI_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "rc.h"

/* ------------------------------------------------------------------ state */

/* A design and where it runs: what undo restores and what the baseline is. */
typedef struct {
  rc_params params;
  rc_conditions cond;
  rc_limits limits;       /* working-space and road-holding limits (the triangle) */
  char name[RC_NAME_MAX + 1];   /* the vehicle's `name =` from its file, or "" */
} rc_tui_point;

/* What a row of the design table edits. */
typedef enum {
  RC_TUI_ROW_FACTOR,     /* a DOE factor group (index: rc_factor) */
  RC_TUI_ROW_PARAM,      /* one parameter (index into rc_param_table) */
  RC_TUI_ROW_SPEED,
  RC_TUI_ROW_ROAD,
  RC_TUI_ROW_COHERENCE,  /* left-right road coherence: the paper's eq. (14) or a constant */
  RC_TUI_ROW_WEIGHTING,
  RC_TUI_ROW_BAND
} rc_tui_row_kind;

typedef struct {
  rc_tui_row_kind kind;
  int index;
} rc_tui_row;

/* A state on the undo (or redo) stack, with what the edit from it did: its row
 * (has_row false for edits of the whole design: R, b, open) and whether it was a
 * nudge, so that consecutive nudges of one row are one step. */
typedef struct {
  rc_tui_point now, base;
  rc_tui_row row;
  bool has_row, nudge;
  char what[40];           /* "reset all", "new baseline", ... when !has_row */
} rc_tui_snapshot;

/* Unlimited undo and redo over the whole session: stacks of snapshots. */
typedef struct {
  rc_tui_snapshot *undo, *redo;
  size_t n_undo, cap_undo, n_redo, cap_redo;
} rc_tui_history;

/* The two editable lists: the design (13 factors in Table 1's order, then speed,
 * road, coherence, weighting, band) and every parameter. */
typedef enum { RC_TUI_VIEW_DESIGN, RC_TUI_VIEW_ALL, RC_TUI_N_VIEWS } rc_tui_view;

#define RC_TUI_DESIGN_ROWS (RC_N_FACTORS + 5)
#define RC_TUI_ALL_ROWS RC_N_PARAMS

size_t rc_tui_view_rows(rc_tui_view view);
rc_tui_row rc_tui_view_row(rc_tui_view view, size_t i);
/* Section of row i, for the h/l jumps: factor groups (tyre and suspension, engine
 * mounts, seat, positions, conditions) or parameter kinds (spec 2). */
int rc_tui_view_section(rc_tui_view view, size_t i);

typedef struct {
  rc_tui_point now, base;
  rc_tui_point saved;       /* what the file on disk holds (its conditions in a comment):
                               unsaved = now differs */
  double range;             /* DOE level range: coded level x is value = base (1 + range x) */
  rc_tui_history history;
  bool nudging;             /* the last edit was a nudge: another of its row merges */
  rc_tui_snapshot last;     /* what the last undo or redo took back or redid */
  rc_tui_view view;
  size_t cursor[RC_TUI_N_VIEWS];
  size_t top[RC_TUI_N_VIEWS];    /* first row shown, kept by the drawing code */
  int effects_response;     /* the main effects' response (rc_response): seat or rail
                               shows both, any other its own ranking (key E) */
} rc_tui_state;

void rc_tui_state_init(rc_tui_state *s, const rc_params *params, const rc_conditions *cond,
                       double range);
void rc_tui_state_free(rc_tui_state *s);
bool rc_tui_unsaved(const rc_tui_state *s);
/* The same design at the same conditions (the limits aside). */
bool rc_tui_point_same(const rc_tui_point *x, const rc_tui_point *y);
rc_tui_row rc_tui_current_row(const rc_tui_state *s);

/* Edits. Each validates the whole new point (bounds, conditions) and on success
 * pushes the old state onto the undo stack, clears redo and returns RC_OK; on failure
 * nothing changes and msg (if not NULL) says why in one line. */
rc_status rc_tui_nudge(rc_tui_state *s, rc_tui_row row, int steps, double percent,
                       char *msg, size_t msg_size);
/* A typed value: a number in the row's unit, "+5%" / "-12%" (change from the
 * baseline), "L0.5" (coded level, value = base (1 + range L)); for the road a class
 * letter A-H or G_d(n0) in m^3, the weighting by name, the band as "F1-F2" in Hz. */
rc_status rc_tui_set_text(rc_tui_state *s, rc_tui_row row, const char *text, char *msg,
                          size_t msg_size);
rc_status rc_tui_reset_row(rc_tui_state *s, rc_tui_row row, char *msg, size_t msg_size);
rc_status rc_tui_reset_all(rc_tui_state *s);
rc_status rc_tui_make_baseline(rc_tui_state *s);
/* Replace the current point as one undoable edit (open a file, restore a recovery). */
rc_status rc_tui_replace(rc_tui_state *s, const rc_tui_point *now, char *msg, size_t msg_size);
/* The same for an edit of the whole design that undo names by `what` (an optimum). */
rc_status rc_tui_apply(rc_tui_state *s, const rc_tui_point *now, const char *what, char *msg,
                       size_t msg_size);
/* Undo and redo; s->last says which edit, with its row, for the message. */
bool rc_tui_undo(rc_tui_state *s);
bool rc_tui_redo(rc_tui_state *s);
/* Whether a row sets parameter param (its own, or one of its factor's group). */
bool rc_tui_row_has_param(rc_tui_row row, size_t param);
/* Where a row is: its view and index there. */
void rc_tui_row_place(rc_tui_row row, rc_tui_view *view, size_t *index);

/* Values a row shows: physical value (group mean for a factor), its change from the
 * baseline as a fraction, and the coded level (NaN where none applies). */
double rc_tui_row_value(const rc_tui_point *p, rc_tui_row row);
double rc_tui_row_change(const rc_tui_state *s, rc_tui_row row);
double rc_tui_row_level(const rc_tui_state *s, rc_tui_row row);
bool rc_tui_row_changed(const rc_tui_state *s, rc_tui_row row);
/* Name, unit and one-line meaning of a row, from the parameter and factor tables. */
const char *rc_tui_row_name(rc_tui_row row);
const char *rc_tui_row_unit(rc_tui_row row);
const char *rc_tui_row_meaning(rc_tui_row row);
/* The text the line editor starts with for a row (its value, exactly). */
void rc_tui_row_edit_text(const rc_tui_state *s, rc_tui_row row, char *buf, size_t size);

/* The single-line editor of the prompt: bytes (UTF-8 kept whole when moving). */
#define RC_TUI_LINE_MAX 256
typedef struct {
  char text[RC_TUI_LINE_MAX];
  size_t length, pos;
} rc_tui_line;

void rc_tui_line_set(rc_tui_line *l, const char *text);
bool rc_tui_line_insert(rc_tui_line *l, char c);
void rc_tui_line_backspace(rc_tui_line *l);
void rc_tui_line_delete(rc_tui_line *l);
void rc_tui_line_left(rc_tui_line *l);
void rc_tui_line_right(rc_tui_line *l);
void rc_tui_line_home(rc_tui_line *l);
void rc_tui_line_end(rc_tui_line *l);
void rc_tui_line_kill(rc_tui_line *l);         /* Ctrl-U: clear */
void rc_tui_line_kill_word(rc_tui_line *l);    /* Ctrl-W: the word before the cursor */

/* ----------------------------------------------------------------- compute */

enum { RC_TUI_SEAT, RC_TUI_RAIL, RC_TUI_N_RESP };
/* The fits of the main effects: seat and rail always, then the chosen response. */
enum { RC_TUI_CHOSEN = RC_TUI_N_RESP, RC_TUI_N_FITS };
#define RC_TUI_PSD_MAX 1024

typedef struct {
  bool valid;                              /* computed (for this state unless stale) */
  bool stale;                              /* the state changed since: being redone */
  size_t n_runs;
  double effect[RC_TUI_N_FITS][RC_N_FACTORS];   /* mean at +1 minus mean at -1 */
  double t[RC_TUI_N_FITS][RC_N_FACTORS];         /* the effect's t statistic */
  bool significant[RC_TUI_N_FITS][RC_N_FACTORS];
  int rank[RC_TUI_N_FITS][RC_N_FACTORS];        /* factors by |effect|, largest first */
  int chosen;        /* the response fitted in RC_TUI_CHOSEN (rc_response), -1: none */
  char summary[RC_TUI_N_RESP][512];              /* the DOE library's one-line summary */
  char error[128];                               /* why not valid, "" if valid */
} rc_tui_effects;

/* The conditions matrix (issue 16): seat and rail r.m.s. now and at the baseline
 * for speeds x road classes, at the current weighting, band and coherence. */
#define RC_TUI_MATRIX_SPEEDS 3
#define RC_TUI_MATRIX_ROADS 3
extern const double rc_tui_matrix_speeds[RC_TUI_MATRIX_SPEEDS];   /* 30, 60, 90 km/h */
extern const char rc_tui_matrix_roads[RC_TUI_MATRIX_ROADS];       /* 'B', 'C', 'D' */

typedef struct {
  bool valid;          /* every cell computed for the current state */
  size_t done;         /* cells done so far (a key interrupts, the next update goes on) */
  double now[RC_TUI_N_RESP][RC_TUI_MATRIX_SPEEDS][RC_TUI_MATRIX_ROADS];
  double base[RC_TUI_N_RESP][RC_TUI_MATRIX_SPEEDS][RC_TUI_MATRIX_ROADS];
  char error[128];
} rc_tui_matrix;

/* Everything the screen shows that the core computes. Owns its workspaces. */
typedef struct {
  rc_eval *ev;
  rc_modal *modal_now, *modal_base;
  struct rc_tui_doe *doe;
  rc_result now, base;
  rc_mode modes[RC_NDOF];
  rc_mode base_modes[RC_NDOF];             /* of the baseline, for the modes view */
  rc_tui_effects effects;
  rc_triangle tri_now, tri_base;           /* road holding and working space (issue 11) */
  rc_tui_matrix matrix;
  /* PSD samples: log-spaced over the band, unweighted acceleration PSD */
  size_t n_psd;
  double psd_f[RC_TUI_PSD_MAX];
  double psd_now[RC_TUI_N_RESP][RC_TUI_PSD_MAX];
  double psd_base[RC_TUI_N_RESP][RC_TUI_PSD_MAX];
  rc_tui_point base_done;                  /* the baseline the results are for */
  bool base_valid;
} rc_tui_model;

rc_tui_model *rc_tui_model_alloc(void);
void rc_tui_model_free(rc_tui_model *m);
/* Ride values of now (and of the baseline when it changed); marks the effects stale. */
rc_status rc_tui_compute_ride(rc_tui_model *m, const rc_tui_state *s);
/* PSD samples at n log-spaced frequencies over the current band (n <= RC_TUI_PSD_MAX). */
void rc_tui_compute_psd(rc_tui_model *m, const rc_tui_state *s, size_t n);
/* The 32-run main-effects study around the current point at its conditions: seat,
 * rail and s->effects_response when it is another. */
rc_status rc_tui_compute_effects(rc_tui_model *m, const rc_tui_state *s);
/* Fit s->effects_response from the runs of the last study (no new runs), when it is
 * not seat or rail and the study is current; else effects.chosen = -1. */
rc_status rc_tui_fit_chosen(rc_tui_model *m, const rc_tui_state *s);
/* The conditions matrix, cell by cell from the modal forms of the last
 * rc_tui_compute_ride; stops early when interrupt(ctx) says a key is waiting
 * (interrupt may be NULL). RC_OK also when interrupted: matrix.valid says which. */
rc_status rc_tui_compute_matrix(rc_tui_model *m, const rc_tui_state *s, bool (*interrupt)(void *),
                                void *ctx);

/* ------------------------------------------------------------------ format */

typedef struct {
  bool utf8;        /* the locale's character set can show superscripts and braille */
  bool no_braille;  /* but the terminal's font has no braille (the Linux console) */
} rc_tui_style;

/* A number as a ride engineer reads it: 5 significant digits, no exponent between
 * 1e-4 and 1e7, trailing zeros dropped ("320000", "2070.5", "0.0505"). */
void rc_tui_fmt_value(double v, char *buf, size_t size);
/* The shortest text that reads back as exactly v (C locale), for files. */
void rc_tui_fmt_exact(double v, char *buf, size_t size);
/* A unit for the screen: "m/s^2" becomes "m/s²" when utf8. */
const char *rc_tui_fmt_unit(const rc_tui_style *st, const char *unit);
/* Comfort reactions of a weighted r.m.s. (ISO 2631-1 Annex C, bands overlap)
 * joined to fit width columns. */
void rc_tui_fmt_comfort(double a_rms, size_t width, char *buf, size_t size);
/* One row of the design or all-parameters table in exactly width columns. */
void rc_tui_fmt_row(const rc_tui_state *s, const rc_tui_style *st, rc_tui_row row,
                    size_t width, char *buf, size_t size);
/* Column header matching rc_tui_fmt_row, label over the name and meaning. */
void rc_tui_fmt_row_header(const char *label, size_t width, char *buf, size_t size);
/* Display width of UTF-8 text (each code point one column: we only emit those). */
size_t rc_tui_text_width(const char *s);
/* Copy at most width columns of UTF-8 src, padding with spaces to exactly width. */
void rc_tui_fit(const char *src, size_t width, char *buf, size_t size);
/* Fit src in width columns (padded), ending in an ellipsis ("…", "..." in ASCII)
 * when it is cut; keep_end keeps the end instead ("…/long/path/file.params"). */
void rc_tui_fit_ellipsis(const rc_tui_style *st, const char *src, size_t width, bool keep_end,
                         char *buf, size_t size);
/* Greedy word wrap of text into at most n_lines lines of width columns; returns the
 * lines used. The last line ends with "..." when the text did not fit. */
size_t rc_tui_wrap(const char *text, size_t width, size_t n_lines, char *lines,
                   size_t line_size);

/* The parameter file `s` writes: every parameter, exactly, with the conditions in
 * a comment line that the workbench reads back; `ridecomfort eval -p FILE` with the
 * options of the comment reproduces the numbers. malloc'd, NULL when out of memory. */
char *rc_tui_file_text(const rc_tui_point *p, const char *origin);
/* Read the conditions comment of such a file into *c; false when there is none. */
bool rc_tui_file_conditions(const char *text, rc_conditions *c);
/* A scenario: the file text of now, then the baseline (its conditions and every
 * parameter where it differs) and the view and selected row, in comment lines that
 * `tui -p FILE` reads back. malloc'd, NULL when out of memory. */
char *rc_tui_scenario_text(const rc_tui_state *s, const char *origin);
/* Take a scenario's baseline (against s->now, already read from the file) and its
 * view and row into *s; false when the text has neither. */
bool rc_tui_file_scenario(const char *text, rc_tui_state *s);
/* The coherence as --coherence takes it: "paper" or the constant, exactly. */
void rc_tui_fmt_coherence(const rc_conditions *c, char *buf, size_t size);
/* The options that give the same conditions to `ridecomfort eval`. */
void rc_tui_fmt_options(const rc_conditions *c, char *buf, size_t size);

/* Every parameter and condition where now differs from the baseline, one line each
 * ("k_d    39500 -> 39895 N/m  +1.0%"), into lines[max][line_size]; returns how many
 * differ (which may be more than max). */
size_t rc_tui_differences(const rc_tui_state *s, const rc_tui_style *st, char *lines,
                          size_t max, size_t line_size);

/* Screen regions, computed from LINES and COLS only. */
typedef struct {
  int y, x, h, w;
} rc_tui_rect;

#define RC_TUI_MIN_LINES 24
#define RC_TUI_MIN_COLS 80

typedef struct {
  bool too_small;
  rc_tui_rect title, table, summary, ride, effects, psd, modes, status, keys;
  int effects_rows;   /* ranked factors shown */
  bool both_psd;      /* room for seat and rail plots side by side */
} rc_tui_layout;

void rc_tui_layout_compute(int lines, int cols, bool show_modes, rc_tui_layout *l);
bool rc_tui_rect_inside(const rc_tui_rect *r, int lines, int cols);
bool rc_tui_rect_overlap(const rc_tui_rect *a, const rc_tui_rect *b);

/* PSD plot raster: w x h cells, log frequency across, log PSD up. A cell holds dot
 * masks (braille numbering, 2 x 4 dots) of the current and the baseline curve. */
typedef struct {
  int w, h;
  double f1, f2, top, decades;     /* axes: f1..f2 Hz; top..top/10^decades */
  unsigned char now[64 * 256], base[64 * 256];   /* [row * w + col] */
} rc_tui_plot;

/* n samples at log-spaced f (ascending); baseline may be NULL. Picks the y range so
 * both curves' peaks show: top = the decade above the largest value. */
void rc_tui_plot_render(rc_tui_plot *pl, int w, int h, const double *f, const double *now,
                        const double *base, size_t n);
/* A time history (n samples, baseline may be NULL) on a linear axis from -top to top,
 * top the largest |value|: each column spans its samples' range. */
void rc_tui_plot_trace(rc_tui_plot *pl, int w, int h, const double *now, const double *base,
                       size_t n);
/* Text of a cell: a braille character (utf8) or an ASCII stand-in. */
void rc_tui_plot_cell(const rc_tui_plot *pl, const rc_tui_style *st, int row, int col,
                      char *buf, size_t size);

/* ------------------------------------------------------------------ files */

/* "~/x" and "~" are the home directory, as a shell reads them (in place). */
void rc_tui_expand_tilde(char *path, size_t size);
/* Tab completion of a file name in place: the longest common start of the names that
 * begin with it (a / after a lone directory). Returns how many names match; when
 * several, matches gets them, two spaces apart. */
size_t rc_tui_complete_path(char *path, size_t size, char *matches, size_t matches_size);
/* Of n names, those that start with prefix: their longest common start into common
 * and, when more than one, their list two spaces apart into matches ("" else).
 * Returns how many match (common is untouched when none does). */
size_t rc_tui_complete_word(const char *const *names, size_t n, const char *prefix, char *common,
                            size_t common_size, char *matches, size_t matches_size);
/* A shipped vehicle file (share/vehicles), or "" (the built-in vehicle). */
bool rc_tui_shipped_file(const char *path);

/* --------------------------------------------------------------- front end */

typedef struct {
  const char *files[64];   /* what the design was read from, for the title */
  size_t n_files;
  bool no_color;
  bool cond_given;         /* speed, road, weighting or band on the command line: they
                              win over a scenario file's */
  const char *replay;      /* key script to replay (benchmark), NULL for the keyboard */
  const char *timing;      /* where the replay writes its key-to-redraw times */
  rc_limits limits;        /* the triangle's limits, from the files and --set */
  const char *name;        /* the files' `name =`, or NULL: kept when saving */
} rc_tui_options;

/* Run the workbench on `params` against the baseline `base` until quit; returns an
 * exit status. Dies of a caught signal after restoring the terminal. */
int rc_tui_run(const rc_params *base, const rc_params *params, const rc_conditions *cond,
               double range, const rc_tui_options *opt);
/* The key table as "KEYS<TAB>what they do" lines (ridecomfort tui --keys). */
void rc_tui_print_keys(FILE *out);

#endif
