/* The workbench's curses front end: the key table (it drives dispatch, the key line,
 * the ? help and ridecomfort(1)), the main loop and the way out on signals. The
 * screen is drawn by tui_draw.c and the panel files, keys and lines are read by
 * tui_prompt.c, edits are in tui_edit.c and files in tui_session.c (all through
 * tui_app.h). State, numbers and layout come from tui_state.c, tui_compute.c and
 * tui_format.c, which have no curses. */
#include <config.h>

#include <curses.h>
#include <errno.h>
#include <langinfo.h>
#include <limits.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "cli_figure.h"
#include "cli_io.h"
#include "tui_app.h"

/* ------------------------------------------------------------- messages */

/* Every message of the session, whole, for the log (L): the status line cuts them. */
void rc_tui_log_message(app *a)
{
  if (!a->message[0])
    return;
  message_log *g = &a->log;
  char stamp[16];
  const time_t t = time(NULL);
  strftime(stamp, sizeof stamp, "%H:%M:%S", localtime(&t));
  snprintf(g->lines[g->next % LOG_LINES], sizeof g->lines[0], "%s %s%s", stamp,
           a->message_error ? "error: " : "", a->message);
  ++g->next;
}

void rc_tui_tell(app *a, bool error, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(a->message, sizeof a->message, fmt, ap);
  va_end(ap);
  a->message_error = error;
}

/* ------------------------------------------------------------ key table */

typedef struct binding {
  int keys[4];               /* 0-terminated */
  const char *help;          /* for ? and the man page */
  next_step (*run)(app *a);
  const char *hint;          /* on the key line, or NULL */
} binding;

/* "Up k", "Enter": the keys of a binding, each name once. */
static void binding_keys(const binding *b, char *buf, size_t size)
{
  buf[0] = '\0';
  const char *seen[4] = {0};
  for (int i = 0; i < 4 && b->keys[i]; ++i) {
    char tmp[8];
    const char *name = rc_tui_key_label(b->keys[i], tmp, sizeof tmp);
    bool dup = false;
    for (int j = 0; j < i; ++j)
      dup |= seen[j] && !strcmp(seen[j], name);
    seen[i] = name == tmp ? NULL : name;
    if (dup)
      continue;
    if (buf[0])
      strncat(buf, " ", size - strlen(buf) - 1);
    strncat(buf, name, size - strlen(buf) - 1);
  }
}

/* ------------------------------------------------------------- computing */

static size_t psd_samples(const app *a)
{
  const int w = a->lay.both_psd ? a->lay.psd.w / 2 : a->lay.psd.w;
  return w > 8 ? (size_t)(2 * w) : 64;
}

/* Everything the screen shows, before the next key is read. */
static bool compute(app *a)
{
  rc_status st = rc_tui_compute_ride(a->model, &a->st);
  if (st != RC_OK) {
    snprintf(a->ride_error, sizeof a->ride_error, "cannot evaluate: %s", rc_strerror(st));
    a->ride_ok = false;
    return false;
  }
  a->ride_ok = true;
  a->pending.recomputed = true;
  rc_tui_compute_psd(a->model, &a->st, psd_samples(a));
  return true;
}

void rc_tui_relayout(app *a)
{
  rc_tui_layout_compute(LINES, COLS, a->show_modes, &a->lay);
}

/* -------------------------------------------------------------- actions */

static next_step act_view(app *a)
{
  a->st.view = a->st.view == RC_TUI_VIEW_DESIGN ? RC_TUI_VIEW_ALL : RC_TUI_VIEW_DESIGN;
  return NEXT_REDRAW;
}

static next_step act_modes(app *a)
{
  a->show_modes = !a->show_modes;
  rc_tui_relayout(a);
  return NEXT_RECOMPUTE;   /* the PSD region changes size */
}

/* Show a panel under the ride values, or the main effects when it is shown already. */
static next_step toggle_panel(app *a, rc_tui_panel panel)
{
  a->panel = a->panel == panel ? RC_TUI_PANEL_EFFECTS : panel;
  if (a->show_modes) {   /* the panel goes where the modes were */
    a->show_modes = false;
    rc_tui_relayout(a);
    return NEXT_RECOMPUTE;
  }
  return NEXT_REDRAW;
}

static next_step act_triangle(app *a) { return toggle_panel(a, RC_TUI_PANEL_TRIANGLE); }
static next_step act_matrix(app *a) { return toggle_panel(a, RC_TUI_PANEL_MATRIX); }
static next_step act_compare(app *a) { return toggle_panel(a, RC_TUI_PANEL_COMPARE); }
static next_step act_breakdown(app *a) { return toggle_panel(a, RC_TUI_PANEL_BREAKDOWN); }

static next_step act_curve(app *a)
{
  a->psd_resp = a->psd_resp == RC_TUI_SEAT ? RC_TUI_RAIL : RC_TUI_SEAT;
  return NEXT_REDRAW;
}

/* PNG export of the current state (the plotting issue): psd, pareto and effects. */
/* Whether any file an export writes is there already: the plots, and with pins the
 * comparison. */
static bool export_exists(const char *dir, bool pins)
{
  static const char *const plots[] = {"psd.png", "pareto-seat.png", "effects-seat.png"};
  static const char *const compare[] = {"compare.csv", "compare.png", "compare.gp"};
  char path[1200];
  struct stat sb;
  for (size_t k = 0; k < 3; ++k) {
    snprintf(path, sizeof path, "%s/%s", dir, plots[k]);
    if (stat(path, &sb) == 0)
      return true;
    snprintf(path, sizeof path, "%s/%s", dir, compare[k]);
    if (pins && stat(path, &sb) == 0)
      return true;
  }
  return false;
}

static next_step act_export(app *a)
{
  char dir[1024], msg[1024];
  if (!rc_tui_prompt_file(a, "export PNG plots into directory: ", ".", dir, sizeof dir) || !dir[0]) {
    rc_tui_tell(a, false, "no plots exported");
    return NEXT_REDRAW;
  }
  rc_tui_expand_tilde(dir, sizeof dir);
  if (mkdir(dir, 0777) != 0 && errno != EEXIST) {   /* a new directory, as report makes */
    rc_tui_tell(a, true, "%s: %s; no plots exported", dir, strerror(errno));
    return NEXT_REDRAW;
  }
  char abs_dir[PATH_MAX];   /* the message names where they went, whatever the cwd */
  if (realpath(dir, abs_dir) && strlen(abs_dir) < sizeof dir)
    memcpy(dir, abs_dir, strlen(abs_dir) + 1);
  if (export_exists(dir, a->n_pins > 0)) {
    char q[1200];
    snprintf(q, sizeof q, "%s/ has plots: overwrite them? y/n ", dir);
    if (rc_tui_ask(a, q, "yn") != 'y') {
      rc_tui_tell(a, false, "no plots exported");
      return NEXT_REDRAW;
    }
  }
  rc_tui_tell(a, false, "drawing plots into %s ...", dir);
  rc_tui_draw_now(a);
  msg[0] = '\0';
  if (rc_plot_export(&a->st.now.params, &a->st.base.params, &a->st.now.cond, a->st.range, dir,
                     msg, sizeof msg) != RC_EXIT_OK)
    rc_tui_tell(a, true, "%s", msg[0] ? msg : "plot export failed");
  else if (a->n_pins) {   /* the A/B comparison too */
    if (rc_tui_export_compare(a, dir, msg, sizeof msg))
      rc_tui_tell(a, true, "%s", msg);
    else
      rc_tui_tell(a, false, "wrote %s/psd.png, pareto-seat.png, effects-seat.png, compare.csv, "
                  "compare.png (.gp)", dir);
  } else
    rc_tui_tell(a, false, "wrote %s/psd.png, pareto-seat.png, effects-seat.png", dir);
  return NEXT_REDRAW;
}

#define DIFF_LINE 200
static next_step act_diff(app *a)
{
  static char lines[RC_N_PARAMS + 8][DIFF_LINE];
  const size_t n = rc_tui_differences(&a->st, &a->style, &lines[0][0],
                                      sizeof lines / sizeof lines[0], DIFF_LINE);
  char title[1200];
  snprintf(title, sizeof title, "Differs from the baseline (%s), baseline -> now: %zu",
           rc_tui_baseline_label(a), n);
  rc_tui_pager(a, title, &lines[0][0], n, DIFF_LINE, "nothing differs: the design is its baseline");
  return NEXT_REDRAW;
}

static next_step act_pin_diff(app *a)
{
  static char lines[RC_TUI_MAX_PINS * (RC_N_PARAMS + 8)][DIFF_LINE];
  const size_t n = rc_tui_pin_differences(a, &lines[0][0], sizeof lines / sizeof lines[0], DIFF_LINE);
  rc_tui_pager(a, "Differs from the pinned designs, pin -> now", &lines[0][0], n, DIFF_LINE,
        "no design pinned: P pins the current one");
  return NEXT_REDRAW;
}

static next_step act_log(app *a)
{
  static char lines[LOG_LINES][sizeof a->log.lines[0]];
  const message_log *g = &a->log;
  const size_t n = g->next < LOG_LINES ? g->next : LOG_LINES;
  for (size_t i = 0; i < n; ++i)   /* oldest first */
    memcpy(lines[i], g->lines[(g->next - n + i) % LOG_LINES], sizeof lines[i]);
  char title[64];
  snprintf(title, sizeof title, "Messages of this session: %zu", n);
  rc_tui_pager(a, title, &lines[0][0], n, sizeof lines[0], "no messages yet");
  return NEXT_REDRAW;
}

static next_step act_redraw(app *a)
{
  (void)a;
  clearok(curscr, TRUE);
  return NEXT_REDRAW;
}

static next_step act_quit(app *a)
{
  if (!rc_tui_unsaved(&a->st))
    return NEXT_QUIT;
  const int k = rc_tui_ask(a, "Unsaved changes: quit without saving? (y quit, s save and quit, n stay) ",
                    "ysn");
  if (k == 'y' || k == KEY_SIGNAL || k == KEY_SCRIPT_END)
    return NEXT_QUIT;
  if (k == 's' && rc_tui_save(a))
    return NEXT_QUIT;
  return NEXT_REDRAW;
}

/* The key table: the help screen, the key line and ridecomfort(1) come from it. */
static next_step act_help(app *a);

static const binding bindings[] = {
    {{KEY_UP, 'k'}, "move up", rc_tui_act_up, NULL},
    {{KEY_DOWN, 'j'}, "move down", rc_tui_act_down, NULL},
    {{KEY_LEFT, 'h'}, "previous group of rows", rc_tui_act_prev_section, NULL},
    {{KEY_RIGHT, 'l'}, "next group of rows", rc_tui_act_next_section, NULL},
    {{KEY_PPAGE}, "page up", rc_tui_act_page_up, NULL},
    {{KEY_NPAGE}, "page down", rc_tui_act_page_down, NULL},
    {{KEY_HOME, 'g'}, "first row", rc_tui_act_first, NULL},
    {{KEY_END, 'G'}, "last row", rc_tui_act_last, NULL},
    {{'+', '='}, "raise 1 % (speed 1 km/h)", rc_tui_act_plus, "+/- 1%"},
    {{'-', '_'}, "lower 1 % (speed 1 km/h)", rc_tui_act_minus, NULL},
    {{'>', '.'}, "raise 10 % (10 km/h)", rc_tui_act_plus10, ">/< 10%"},
    {{'<', ','}, "lower 10 % (10 km/h)", rc_tui_act_minus10, NULL},
    {{'\n', '\r', KEY_ENTER}, "type a value", rc_tui_act_enter, "Enter type"},
    {{'r'}, "reset the row to baseline", rc_tui_act_reset_row, NULL},
    {{'R'}, "reset all to baseline", rc_tui_act_reset_all, NULL},
    {{'b'}, "make this the baseline", rc_tui_act_baseline, NULL},
    {{'u'}, "undo", rc_tui_act_undo, "u undo"},
    {{CTRL('r')}, "redo", rc_tui_act_redo, "C-r redo"},
    {{'a', '\t'}, "all parameters / design", act_view, "a all"},
    {{'/'}, "find by name or meaning", rc_tui_act_find, "/ find"},
    {{'n'}, "next match of the find", rc_tui_act_find_next, NULL},
    {{'m'}, "modes / effects and PSD", act_modes, "m modes"},
    {{'t'}, "triangle / main effects", act_triangle, NULL},
    {{'E'}, "main effects on a response", rc_tui_act_effects_response, NULL},
    {{'x'}, "speeds x roads matrix", act_matrix, NULL},
    {{'c'}, "seat / rail (PSD, matrix)", act_curve, NULL},
    {{'w'}, "where a_w comes from", act_breakdown, NULL},
    {{'P'}, "pin the design for A/B", rc_tui_act_pin, NULL},
    {{'v'}, "compare with the pinned", act_compare, NULL},
    {{'D'}, "differences from pinned", act_pin_diff, NULL},
    {{'e'}, "drive a bump or pothole", rc_tui_act_event, NULL},
    {{'A'}, "audit the 32-run study", rc_tui_act_audit, NULL},
    {{'S'}, "Sobol indices, in background", rc_tui_act_sobol, NULL},
    {{KEY_ESC}, "cancel the Sobol study", rc_tui_act_sobol_cancel, NULL},
    {{' '}, "mark/unmark a factor for O", rc_tui_act_mark, NULL},
    {{'O'}, "optimize seat within limits", rc_tui_act_optimize, NULL},
    {{'s'}, "save a parameter file", rc_tui_act_save, "s save"},
    {{'o'}, "open a parameter file", rc_tui_act_open, NULL},
    {{'p'}, "export PNG plots", act_export, NULL},
    {{'d'}, "differences from baseline", act_diff, "d diff"},
    {{'L'}, "message log, in full", act_log, NULL},
    {{'?', KEY_F(1)}, "this help", act_help, "? help"},
    {{CTRL('l')}, "redraw the screen", act_redraw, NULL},
    {{'q'}, "quit (asks if unsaved)", act_quit, "q quit"},
};
static const size_t n_bindings = sizeof bindings / sizeof bindings[0];

void rc_tui_draw_keys(app *a)
{
  const rc_tui_rect *r = &a->lay.keys;
  if (a->prompt_label && a->prompt_hint[0]) {   /* Tab's candidates */
    char cut[1024];
    rc_tui_fit_ellipsis(&a->style, a->prompt_hint, (size_t)r->w, false, cut, sizeof cut);
    rc_tui_put(r->y, r->x, r->w, a->attrs[ROLE_KEY], cut);
    return;
  }
  char line[1024] = "";
  size_t used = 0;
  for (size_t i = 0; i < n_bindings; ++i) {
    if (!bindings[i].hint)
      continue;
    char item[64];
    snprintf(item, sizeof item, "%s%s", used ? "  " : "", bindings[i].hint);
    if (used + strlen(item) > (size_t)r->w)
      break;
    strcat(line, item);
    used += strlen(item);
  }
  rc_tui_put(r->y, r->x, r->w, a->attrs[ROLE_KEY], line);
}

/* Typed values and the cycling rows, under the key list of the help screen. */
static const char *const help_notes[] = {
    "Enter offers the value: type to replace it, or arrows to edit it. It takes",
    "39500 or =39500 (the value, in the row's unit), +5% or -12% (a change from the",
    "baseline; a bare +5 is refused as ambiguous),",
    "L0.5 (coded level: baseline x (1 + range x 0.5), range 0.3 unless --range);",
    "road: A-H or G_d(n0) in m^3 per cycle/m; weighting: wb wk wd none; band: F1:F2",
    "in Hz. Esc cancels.",
    "Nudges step 1 % of the baseline value; speed steps 1 and 10 km/h.",
    "Bold rows differ from the baseline; the dim PSD curve is the baseline.",
};

/* Two bindings a line, then the notes; the pager scrolls what a short screen cuts. */
static next_step act_help(app *a)
{
  enum { N_NOTES = sizeof help_notes / sizeof help_notes[0], W = 256 };
  static char lines[(sizeof bindings / sizeof bindings[0] + 1) / 2 + 1 + N_NOTES][2 * W + 2];
  const size_t per_col = (n_bindings + 1) / 2, colw = (size_t)COLS / 2;
  size_t n = 0;
  for (size_t i = 0; i < per_col; ++i, ++n) {
    char cell[2][W];
    for (size_t c = 0; c < 2; ++c) {
      const size_t b = i + c * per_col;
      char keys[64], item[W];
      item[0] = '\0';
      if (b < n_bindings) {
        binding_keys(&bindings[b], keys, sizeof keys);
        snprintf(item, sizeof item, "%-10s %s", keys, bindings[b].help);
      }
      rc_tui_fit_ellipsis(&a->style, item, colw - 1, false, cell[c], sizeof cell[c]);
    }
    snprintf(lines[n], sizeof lines[n], "%s %s", cell[0], cell[1]);
  }
  lines[n++][0] = '\0';
  for (size_t i = 0; i < N_NOTES; ++i)
    snprintf(lines[n++], sizeof lines[0], "%s", help_notes[i]);
  rc_tui_pager(a, "ridecomfort workbench: keys", &lines[0][0], n, sizeof lines[0], "");
  return NEXT_REDRAW;
}

void rc_tui_print_keys(FILE *out)
{
  for (size_t i = 0; i < n_bindings; ++i) {
    char keys[64];
    binding_keys(&bindings[i], keys, sizeof keys);
    fprintf(out, "%s\t%s\n", keys, bindings[i].help);
  }
}

static const binding *find_binding(int key)
{
  for (size_t i = 0; i < n_bindings; ++i)
    for (int j = 0; j < 4 && bindings[i].keys[j]; ++j)
      if (bindings[i].keys[j] == key)
        return &bindings[i];
  return NULL;
}

static next_step dispatch(app *a, int key)
{
  /* the state before the key, for an edit the model refuses (recompute_ride) */
  const rc_tui_history *h = &a->st.history;
  a->before_now = a->st.now;
  a->before_base = a->st.base;
  a->before_n_undo = h->n_undo;
  if (h->n_undo)
    a->before_top = h->undo[h->n_undo - 1];
  a->message[0] = '\0';
  a->message_error = false;
  if (key == KEY_RESIZE) {
    rc_tui_relayout(a);
    return NEXT_RECOMPUTE;   /* the PSD is sampled to the plot's new width */
  }
  /* too small a window still takes keys: they act, and show when it is enlarged */
  if (key == KEY_MOUSE)
    return rc_tui_mouse(a);
  const binding *b = find_binding(key);
  if (!b) {
    char tmp[8];
    rc_tui_tell(a, false, "%s: no such key; ? lists them", rc_tui_key_label(key, tmp, sizeof tmp));
    return NEXT_REDRAW;
  }
  return b->run(a);
}

/* Recompute after an edit; an edit the model cannot evaluate is taken back to the
 * state before the key (a merged nudge step too), so it is nothing to undo or redo. */
static void recompute_ride(app *a)
{
  if (compute(a))
    return;
  char why[160];
  snprintf(why, sizeof why, "%s", a->ride_error);
  rc_tui_history *h = &a->st.history;
  if (a->before_n_undo <= h->n_undo) {
    a->st.now = a->before_now;
    a->st.base = a->before_base;
    h->n_undo = a->before_n_undo;
    if (h->n_undo)
      h->undo[h->n_undo - 1] = a->before_top;
    a->st.nudging = false;
    if (compute(a))
      rc_tui_tell(a, true, "refused: %s; value kept", why);
  }
}

/* A key is waiting: the work after the ride values and the study stops for it. The
 * replay never interrupts, so that its timings include the work. */
static bool key_waiting(void *ctx)
{
  const app *a = ctx;
  if (a->script)
    return false;
  nodelay(stdscr, TRUE);
  const int k = getch();
  timeout(250);
  if (k == ERR)
    return false;
  ungetch(k);
  return true;
}

/* What a shown panel computes after the study, interrupted by typing. */
static void finish_panels(app *a)
{
  rc_tui_matrix *x = &a->model->matrix;
  if (a->ride_ok && !a->show_modes && a->panel == RC_TUI_PANEL_MATRIX && !x->valid && !x->error[0]) {
    rc_tui_compute_matrix(a->model, &a->st, key_waiting, a);
    rc_tui_draw_now(a);
  }
  if (a->ride_ok && !a->show_modes && a->panel == RC_TUI_PANEL_BREAKDOWN) {
    rc_tui_breakdown_update(a);   /* two breakdowns, when the state changed */
    rc_tui_draw_now(a);
  }
  if (a->ride_ok && !a->show_modes && a->panel == RC_TUI_PANEL_EVENT) {
    rc_tui_event_update(a);   /* about 20 ms a design, only when it changed */
    rc_tui_draw_now(a);
  }
  if (a->ride_ok && !a->show_modes && a->panel == RC_TUI_PANEL_COMPARE && a->n_pins) {
    rc_tui_pins_compute(a);   /* at most three evaluations, when the conditions changed */
    rc_tui_draw_now(a);
  }
}

/* An edit's new numbers, before the next key: the ride values and PSD first (about
 * 1 ms), on the screen at once with the main effects marked as being redone; then
 * the 32-run study (several ms) and the screen again. */
static void update(app *a)
{
  recompute_ride(a);
  rc_tui_draw_now(a);
  if (a->timing_open)
    a->pending.ms_ride = 1e3 * (rc_io_now() - a->pending_t0);
  if (a->ride_ok && a->model->effects.stale) {
    rc_tui_compute_effects(a->model, &a->st);   /* a failure shows in its region */
    rc_tui_draw_now(a);
  }
  finish_panels(a);
}

/* --------------------------------------------------------------- replay */

/* ------------------------------------------------------------------ run */

static void loop(app *a)
{
  for (;;) {
    a->idle_poll = true;
    const int key = rc_tui_read_key(a);
    a->idle_poll = false;
    if (key == KEY_SIGNAL || key == KEY_SCRIPT_END)
      return;
    if (key == KEY_BACKGROUND) {   /* the message is set; progress is not logged */
      rc_tui_draw_now(a);
      if (a->background_final)
        rc_tui_log_message(a);
      continue;
    }
    const next_step next = dispatch(a, key);
    if (next == NEXT_QUIT)
      return;
    if (next == NEXT_RECOMPUTE)
      update(a);
    else if (next != NEXT_NONE)
      rc_tui_draw_now(a), finish_panels(a);
    rc_tui_log_message(a);   /* each key's message once, whole */
    if (a->quit_signal)
      return;
  }
}

static void app_free(app *a)
{
  rc_tui_pins_free(a);
  rc_tui_optimize_free(a);
  rc_tui_event_free(a);
  rc_tui_audit_free(a);
  rc_tui_sobol_free(a);
  rc_tui_breakdown_free(a);
  rc_tui_state_free(&a->st);
  rc_tui_model_free(a->model);
  free(a->script);
  free(a->times);
  free(a);
}

/* The state the session starts in: the baseline and the design, a scenario's
 * conditions, baseline and view, the replay's script. False after a message. */
static bool app_start(app *a, const rc_params *base, const rc_params *params,
                      const rc_conditions *cond, double range)
{
  const rc_tui_options *opt = a->opt;
  a->started = time(NULL);
  rc_tui_state_init(&a->st, base, cond, range);
  a->st.now.limits = a->st.base.limits = opt->limits;
  snprintf(a->st.now.name, sizeof a->st.now.name, "%s", opt->name ? opt->name : "");
  memcpy(a->st.base.name, a->st.now.name, sizeof a->st.base.name);
  snprintf(a->base_label, sizeof a->base_label, "session start");
  if (opt->n_files) {
    snprintf(a->file, sizeof a->file, "%s", opt->files[opt->n_files - 1]);
    snprintf(a->base_label, sizeof a->base_label, "%s", rc_tui_base_name(a->file));
    rc_tui_reopen_scenario(a);
  }
  a->first_base = a->st.base;
  a->st.now.params = *params;   /* --level moves the start away from the baseline */
  a->st.saved = a->st.now;
  char err[1100];
  if (opt->replay && !rc_tui_load_script(a, opt->replay, err, sizeof err)) {
    rc_error("%s", err);
    return false;
  }
  a->style.utf8 = !strcmp(nl_langinfo(CODESET), "UTF-8");
  /* the Linux console's fonts have Latin-1 (the superscripts) but no braille */
  const char *term_name = getenv("TERM");
  a->style.no_braille =
      term_name && (!strcmp(term_name, "linux") || !strncmp(term_name, "linux-", 6));
  return true;
}

/* Curses on the terminal, or NULL after a message. */
static SCREEN *start_screen(app *a)
{
  rc_signals_catch();   /* before curses starts, so it leaves these to us */
  set_escdelay(25);
  /* newterm, not initscr: an unusable terminal is an error message, not an exit */
  SCREEN *screen = newterm(NULL, stdout, stdin);
  const char *cup = screen ? tigetstr("cup") : NULL;
  if (screen && (!cup || cup == (char *)-1)) {   /* a dumb terminal cannot show a screen */
    endwin();
    delscreen(screen);
    screen = NULL;
  }
  if (!screen) {
    const char *term = getenv("TERM");
    rc_error("tui: cannot drive the terminal '%s'; set TERM to its type",
             term && *term ? term : "(TERM unset)");
    return NULL;
  }
  cbreak();
  noecho();
  nonl();
  keypad(stdscr, TRUE);
  /* click selects a row, the wheel moves the cursor; where the terminal reports it */
  mousemask(BUTTON1_PRESSED | BUTTON1_CLICKED | BUTTON4_PRESSED | BUTTON5_PRESSED, NULL);
  mouseinterval(0);
  timeout(250);
  rc_tui_set_attrs(a);
  return screen;
}

int rc_tui_run(const rc_params *base, const rc_params *params, const rc_conditions *cond,
               double range, const rc_tui_options *opt)
{
  app *a = calloc(1, sizeof *a);
  if (!a || !(a->model = rc_tui_model_alloc())) {
    rc_error("out of memory");
    free(a);
    return RC_EXIT_FAILURE;
  }
  a->opt = opt;
  if (!app_start(a, base, params, cond, range)) {
    app_free(a);
    return RC_EXIT_USAGE;
  }
  SCREEN *screen = start_screen(a);
  if (!screen) {
    app_free(a);
    return RC_EXIT_FAILURE;
  }
  rc_tui_relayout(a);
  update(a);
  if (!opt->replay)
    rc_tui_offer_recovery(a), update(a);
  loop(a);

  char recovered[1100] = "";
  const int sig = a->quit_signal;
  if (sig && !rc_tui_write_recovery(a, recovered, sizeof recovered))
    recovered[0] = '\0';
  endwin();
  delscreen(screen);
  if (sig && recovered[0] && sig != SIGHUP)
    rc_error("unsaved changes kept in %s; the next start offers them", recovered);
  rc_tui_report_times(a);
  app_free(a);
  if (sig)
    rc_signal_die(sig);
  return sig ? 128 + sig : RC_EXIT_OK;
}
