/* What the workbench reads: the next key (the keyboard, or the replay's script),
 * key names, lines typed on the status line (with Tab completion of file names),
 * one-key questions, and the full-screen pager. */
#include <config.h>

#include <ctype.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_io.h"
#include "tui_app.h"

static const struct {
  int key;
  const char *name;
} key_names[] = {
    {KEY_UP, "Up"},       {KEY_DOWN, "Down"}, {KEY_LEFT, "Left"}, {KEY_RIGHT, "Right"},
    {KEY_PPAGE, "PgUp"},  {KEY_NPAGE, "PgDn"}, {KEY_HOME, "Home"}, {KEY_END, "End"},
    {'\n', "Enter"},      {'\r', "Enter"},    {KEY_ENTER, "Enter"}, {'\t', "Tab"},
    {KEY_F(1), "F1"},     {KEY_ESC, "Esc"},   {KEY_BACKSPACE, "BS"}, {' ', "Space"},
    {CTRL('r'), "C-r"},   {CTRL('l'), "C-l"}, {CTRL('u'), "C-u"},  {CTRL('w'), "C-w"},
    {CTRL('c'), "C-c"},   {CTRL('g'), "C-g"}, {KEY_DC, "Del"},
};

const char *rc_tui_key_label(int key, char *buf, size_t size)
{
  for (size_t i = 0; i < sizeof key_names / sizeof key_names[0]; ++i)
    if (key_names[i].key == key)
      return key_names[i].name;
  snprintf(buf, size, "%c", key > 32 && key < 127 ? key : '?');
  return buf;
}

int rc_tui_key_named(const char *tok)
{
  for (size_t i = 0; i < sizeof key_names / sizeof key_names[0]; ++i)
    if (!strcmp(tok, key_names[i].name))
      return key_names[i].key;
  return 0;
}

/* ----------------------------------------------------------------- input */

/* The next key: from the script when replaying, else the keyboard. Waits in
 * quarter seconds so a caught signal is seen promptly; a terminal that keeps
 * returning nothing at once has gone away (hang-up without SIGHUP). */
static void close_timing(app *a)
{
  if (!a->timing_open)
    return;
  a->pending.ms = 1e3 * (rc_io_now() - a->pending_t0);
  if (!a->pending.recomputed)
    a->pending.ms_ride = a->pending.ms;
  a->times[a->n_times++] = a->pending;
  a->timing_open = false;
}

int rc_tui_read_key(app *a)
{
  if (a->script) {
    /* key-to-redraw: from taking a key to asking for the next, the screen drawn */
    close_timing(a);
    if (rc_signal_caught())
      return a->quit_signal = rc_signal_caught(), KEY_SIGNAL;
    if (a->at_script >= a->n_script)
      return KEY_SCRIPT_END;
    a->pending = (timing){a->script[a->at_script++], 0, 0, false};
    a->pending_t0 = rc_io_now();
    a->timing_open = true;
    return a->pending.key;
  }
  int fast_errors = 0;
  for (;;) {
    if (rc_signal_caught()) {
      a->quit_signal = rc_signal_caught();
      return KEY_SIGNAL;
    }
    const double t0 = rc_io_now();
    const int k = getch();
    if (k != ERR)
      return k;
    const int news = a->idle_poll ? rc_tui_background_poll(a) : 0;
    if (news) {
      a->background_final = news == 2;
      return KEY_BACKGROUND;
    }
    if (rc_io_now() - t0 < 0.05 && ++fast_errors > 200) {
      a->quit_signal = SIGHUP;
      return KEY_SIGNAL;
    }
  }
}

static bool is_enter(int k)
{
  return k == '\n' || k == '\r' || k == KEY_ENTER;
}

/* Tab in a file prompt: complete the name, listing the candidates on the key line. */
static void complete_file(app *a, rc_tui_line *line)
{
  char path[RC_TUI_LINE_MAX];
  snprintf(path, sizeof path, "%s", line->text);
  const size_t n = rc_tui_complete_path(path, sizeof path, a->prompt_hint, sizeof a->prompt_hint);
  if (!n)
    snprintf(a->prompt_hint, sizeof a->prompt_hint, "Tab: no file name starts with '%s'",
             line->text);
  rc_tui_line_set(line, path);
}

/* A line typed on the status line; Tab runs complete (when not NULL), which may set
 * a->prompt_hint for the key line. False when cancelled. */
bool rc_tui_prompt_with(app *a, const char *label, const char *initial, rc_tui_completer complete,
                        char *out, size_t size)
{
  rc_tui_line line;
  rc_tui_line_set(&line, initial);
  a->prompt_label = label;
  a->prompt_line = &line;
  bool ok = false;
  /* The initial text is offered as a whole: typing replaces it (so "Enter -20% Enter"
   * types a change), any editing key keeps it to edit. */
  bool offered = initial && initial[0];
  for (;;) {
    a->prompt_offered = offered;
    rc_tui_draw_now(a);
    const int k = rc_tui_read_key(a);
    if (k == KEY_SIGNAL || k == KEY_SCRIPT_END || k == KEY_ESC || k == CTRL('g') || k == CTRL('c'))
      break;
    if (is_enter(k)) {
      ok = true;
      break;
    }
    if (complete)
      a->prompt_hint[0] = '\0';
    switch (k) {
    case KEY_RESIZE: rc_tui_relayout(a); break;
    case '\t':
      if (complete)
        complete(a, &line);
      break;
    case KEY_BACKSPACE: case 127: case CTRL('h'): rc_tui_line_backspace(&line); break;
    case KEY_DC: case CTRL('d'): rc_tui_line_delete(&line); break;
    case KEY_LEFT: case CTRL('b'): rc_tui_line_left(&line); break;
    case KEY_RIGHT: case CTRL('f'): rc_tui_line_right(&line); break;
    case KEY_HOME: case CTRL('a'): rc_tui_line_home(&line); break;
    case KEY_END: case CTRL('e'): rc_tui_line_end(&line); break;
    case CTRL('u'): rc_tui_line_kill(&line); break;
    case CTRL('w'): rc_tui_line_kill_word(&line); break;
    default:
      if (k >= 32 && k < 256 && k != 127) {
        if (offered)
          rc_tui_line_kill(&line);
        rc_tui_line_insert(&line, (char)k);
      }
    }
    offered = false;
  }
  a->prompt_label = NULL;
  a->prompt_line = NULL;
  a->prompt_offered = false;
  a->prompt_hint[0] = '\0';
  snprintf(out, size, "%s", line.text);
  return ok;
}

bool rc_tui_prompt(app *a, const char *label, const char *initial, char *out, size_t size)
{
  return rc_tui_prompt_with(a, label, initial, NULL, out, size);
}

/* A file name: ~ and Tab completion. */
bool rc_tui_prompt_file(app *a, const char *label, const char *initial, char *out, size_t size)
{
  return rc_tui_prompt_with(a, label, initial, complete_file, out, size);
}

/* A one-key answer on the status line: only a key of `answers` (case-insensitive),
 * Esc, a signal or the script's end returns; any other key is swallowed with a hint,
 * so nothing typed behind a question runs as a command. Esc returns KEY_ESC. */
int rc_tui_ask(app *a, const char *question, const char *answers)
{
  const rc_tui_line empty = {"", 0, 0};
  char shown[600], hint[160] = "";
  int k;
  for (;;) {
    snprintf(shown, sizeof shown, "%s%s", hint, question);   /* the hint first: seen at 80 columns */
    a->prompt_label = shown;
    a->prompt_line = &empty;
    rc_tui_draw_now(a);
    k = rc_tui_read_key(a);
    if (k == KEY_RESIZE) {
      rc_tui_relayout(a);
      continue;
    }
    if (k == KEY_ESC || k == KEY_SIGNAL || k == KEY_SCRIPT_END || k == CTRL('c') ||
        k == CTRL('g')) {
      k = k == KEY_SIGNAL || k == KEY_SCRIPT_END ? k : KEY_ESC;
      break;
    }
    if (k > 0 && k < 128 && strchr(answers, tolower(k))) {
      k = tolower(k);
      break;
    }
    char tmp[8], list[64] = "";
    for (const char *c = answers; *c; ++c) {
      char name[8];
      if (*c == '\n')
        continue;   /* Enter is named once, for '\r' */
      snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", c == answers ? "" : "/",
               rc_tui_key_label(*c, name, sizeof name));
    }
    snprintf(hint, sizeof hint, "[%s ignored: answer %s or Esc] ",
             rc_tui_key_label(k, tmp, sizeof tmp), list);
  }
  a->prompt_label = NULL;
  a->prompt_line = NULL;
  return k;
}

/* ----------------------------------------------------------------- pager */

/* A full-screen list (help, differences, message log): j/k, arrows, PgUp/PgDn,
 * Space, g/G scroll; any other key returns. */
/* The pager's screen lines: each item wrapped to the width (a message in full). */
static char *wrap_items(const char *items, size_t n, size_t item_size, size_t width,
                        size_t *n_out)
{
  enum { MAX_WRAP = 8, W = 512 };
  char *out = malloc((n ? n : 1) * MAX_WRAP * W), tmp[MAX_WRAP][W];
  size_t used = 0;
  for (size_t i = 0; out && i < n; ++i) {
    const size_t k = rc_tui_wrap(items + i * item_size, width < W ? width : W - 1, MAX_WRAP,
                                 &tmp[0][0], W);
    for (size_t j = 0; j < k; ++j)
      memcpy(out + used++ * W, tmp[j], W);
  }
  *n_out = used;
  return out;
}

void rc_tui_pager(app *a, const char *title, const char *items, size_t n_items, size_t item_size,
                  const char *empty)
{
  size_t top = 0, n = 0;
  char *lines = wrap_items(items, n_items, item_size, (size_t)COLS, &n);
  for (;;) {
    const int h = LINES - 2 > 1 ? LINES - 2 : 1;
    const size_t last_top = n > (size_t)h ? n - (size_t)h : 0;
    if (top > last_top)
      top = last_top;
    erase();
    char head[512];
    snprintf(head, sizeof head, " %s", title);
    if (n > (size_t)h)
      snprintf(head, sizeof head, " %s; lines %zu-%zu of %zu", title, top + 1,
               top + (size_t)h < n ? top + (size_t)h : n, n);
    rc_tui_put(0, 0, COLS, a->attrs[ROLE_TITLE], head);
    rc_tui_put(LINES - 1, 0, COLS, a->attrs[ROLE_KEY], "j/k Up/Down PgUp/PgDn Space g/G scroll; any other key returns");
    if (!n_items)
      rc_tui_put(2, 1, COLS - 1, A_NORMAL, empty);
    for (int i = 0; lines && i < h && top + (size_t)i < n; ++i)
      rc_tui_put(1 + i, 0, COLS, A_NORMAL, lines + (top + (size_t)i) * 512);
    refresh();
    const int k = rc_tui_read_key(a);
    switch (k) {
    case KEY_UP: case 'k': top = top ? top - 1 : 0; break;
    case KEY_DOWN: case 'j': ++top; break;
    case KEY_PPAGE: top = top > (size_t)h ? top - (size_t)h : 0; break;
    case KEY_NPAGE: case ' ': top += (size_t)h; break;
    case KEY_HOME: case 'g': top = 0; break;
    case KEY_END: case 'G': top = last_top; break;
    case KEY_RESIZE:
      rc_tui_relayout(a);
      free(lines);
      lines = wrap_items(items, n_items, item_size, (size_t)COLS, &n);
      break;
    case KEY_MOUSE: break;
    default:
      free(lines);
      return;
    }
  }
}
