/* The keys that move the cursor and edit the design: moves, nudges, typed values,
 * resets, the baseline, undo and redo, find, and the mouse. */
#include <config.h>

#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "tui_app.h"

static size_t n_rows(const app *a)
{
  return rc_tui_view_rows(a->st.view);
}

static size_t *cursor(app *a)
{
  return &a->st.cursor[a->st.view];
}

next_step rc_tui_act_up(app *a)
{
  if (*cursor(a) > 0)
    --*cursor(a);
  return NEXT_REDRAW;
}

next_step rc_tui_act_down(app *a)
{
  if (*cursor(a) + 1 < n_rows(a))
    ++*cursor(a);
  return NEXT_REDRAW;
}

next_step rc_tui_act_next_section(app *a)
{
  const int sec = rc_tui_view_section(a->st.view, *cursor(a));
  size_t i = *cursor(a);
  while (i + 1 < n_rows(a) && rc_tui_view_section(a->st.view, i) == sec)
    ++i;
  *cursor(a) = i;
  return NEXT_REDRAW;
}

next_step rc_tui_act_prev_section(app *a)
{
  size_t i = *cursor(a);
  /* to the start of this group, or of the previous one when already there */
  if (i > 0 && rc_tui_view_section(a->st.view, i - 1) != rc_tui_view_section(a->st.view, i))
    --i;
  const int sec = rc_tui_view_section(a->st.view, i);
  while (i > 0 && rc_tui_view_section(a->st.view, i - 1) == sec)
    --i;
  *cursor(a) = i;
  return NEXT_REDRAW;
}

static size_t page(const app *a)
{
  return a->lay.table.h > 2 ? (size_t)a->lay.table.h - 2 : 1;
}

next_step rc_tui_act_page_up(app *a)
{
  *cursor(a) = *cursor(a) > page(a) ? *cursor(a) - page(a) : 0;
  return NEXT_REDRAW;
}

next_step rc_tui_act_page_down(app *a)
{
  *cursor(a) = *cursor(a) + page(a) < n_rows(a) ? *cursor(a) + page(a) : n_rows(a) - 1;
  return NEXT_REDRAW;
}

next_step rc_tui_act_first(app *a)
{
  *cursor(a) = 0;
  return NEXT_REDRAW;
}

next_step rc_tui_act_last(app *a)
{
  *cursor(a) = n_rows(a) - 1;
  return NEXT_REDRAW;
}

static next_step nudge(app *a, int steps, double percent)
{
  if (rc_tui_nudge(&a->st, rc_tui_current_row(&a->st), steps, percent, a->message,
                   sizeof a->message) != RC_OK) {
    a->message_error = true;
    return NEXT_REDRAW;
  }
  return NEXT_RECOMPUTE;
}

next_step rc_tui_act_plus(app *a) { return nudge(a, 1, 1); }
next_step rc_tui_act_minus(app *a) { return nudge(a, -1, 1); }
next_step rc_tui_act_plus10(app *a) { return nudge(a, 1, 10); }
next_step rc_tui_act_minus10(app *a) { return nudge(a, -1, 10); }

/* "k_d 39895 -> 39500 N/m": a row's value before and after, as its editor shows it. */
static void row_change_text(const rc_tui_state *before, const rc_tui_state *after, rc_tui_row row,
                            const rc_tui_style *style, char *buf, size_t size)
{
  char from[64], to[64];
  rc_tui_row_edit_text(before, row, from, sizeof from);
  rc_tui_row_edit_text(after, row, to, sizeof to);
  const char *unit = rc_tui_fmt_unit(style, rc_tui_row_unit(row));
  if (row.kind == RC_TUI_ROW_ROAD)
    unit = strlen(to) == 1 ? "" : unit;
  snprintf(buf, size, "%s %s -> %s%s%s", rc_tui_row_name(row), from, to, unit[0] ? " " : "", unit);
}

next_step rc_tui_act_enter(app *a)
{
  const rc_tui_row row = rc_tui_current_row(&a->st);
  char label[64], initial[RC_TUI_LINE_MAX], text[RC_TUI_LINE_MAX];
  const char *unit = rc_tui_fmt_unit(&a->style, rc_tui_row_unit(row));
  snprintf(label, sizeof label, "%s%s%s%s = ", rc_tui_row_name(row), unit[0] ? " (" : "", unit,
           unit[0] ? ")" : "");
  rc_tui_row_edit_text(&a->st, row, initial, sizeof initial);
  if (!rc_tui_prompt(a, label, initial, text, sizeof text))
    return NEXT_REDRAW;
  const rc_tui_state before = a->st;
  if (rc_tui_set_text(&a->st, row, text, a->message, sizeof a->message) != RC_OK) {
    a->message_error = true;
    return NEXT_REDRAW;
  }
  /* say what the text did: "k_t 320000 -> 336000 N/m (+5%: from the baseline)" */
  char change[200];
  const char *how = strchr(text, '%') ? "a change from the baseline"
                    : (text[strspn(text, " ")] == 'L' || text[strspn(text, " ")] == 'l') &&
                            (row.kind == RC_TUI_ROW_FACTOR || row.kind == RC_TUI_ROW_PARAM)
                        ? "a coded level"
                        : "the value";
  row_change_text(&before, &a->st, row, &a->style, change, sizeof change);
  rc_tui_tell(a, false, "%s (%s: %s)", change, text, how);
  return NEXT_RECOMPUTE;
}

next_step rc_tui_act_reset_row(app *a)
{
  rc_tui_reset_row(&a->st, rc_tui_current_row(&a->st), a->message, sizeof a->message);
  return NEXT_RECOMPUTE;
}

next_step rc_tui_act_reset_all(app *a)
{
  rc_tui_reset_all(&a->st);
  rc_tui_tell(a, false, "everything back to the baseline (u undoes)");
  return NEXT_RECOMPUTE;
}

next_step rc_tui_act_baseline(app *a)
{
  rc_tui_make_baseline(&a->st);
  rc_tui_tell(a, false, "this is the baseline now: changes count from here (u undoes)");
  return NEXT_RECOMPUTE;
}

/* Undo and redo say what they did and put the cursor on its row. */
static next_step undo_redo(app *a, bool redo)
{
  rc_tui_state before = a->st;
  if (!(redo ? rc_tui_redo(&a->st) : rc_tui_undo(&a->st))) {
    rc_tui_tell(a, false, "nothing to %s", redo ? "redo" : "undo");
    return NEXT_REDRAW;
  }
  const rc_tui_snapshot *e = &a->st.last;
  if (!e->has_row) {
    rc_tui_tell(a, false, "%s %s", redo ? "redid" : "undid", e->what);
    return NEXT_RECOMPUTE;
  }
  char change[200];
  row_change_text(&before, &a->st, e->row, &a->style, change, sizeof change);
  rc_tui_tell(a, false, "%s %s", redo ? "redid" : "undid", change);
  rc_tui_view view;
  size_t index;
  rc_tui_row_place(e->row, &view, &index);
  a->st.view = view;
  a->st.cursor[view] = index;
  return NEXT_RECOMPUTE;
}

next_step rc_tui_act_undo(app *a) { return undo_redo(a, false); }
next_step rc_tui_act_redo(app *a) { return undo_redo(a, true); }

/* ---------------------------------------------------------- find, mouse */

static bool contains_nocase(const char *hay, const char *needle)
{
  const size_t n = strlen(needle);
  for (; *hay; ++hay)
    if (!strncasecmp(hay, needle, n))
      return true;
  return false;
}

static bool row_matches(rc_tui_row row, const char *what)
{
  return contains_nocase(rc_tui_row_name(row), what) || contains_nocase(rc_tui_row_meaning(row), what);
}

/* The next row after the cursor whose name or meaning holds what (any case): this
 * view first, wrapping, then the other view. */
static bool find_next(app *a, const char *what)
{
  for (int pass = 0; pass < 2; ++pass) {
    const rc_tui_view view = pass ? (rc_tui_view)!a->st.view : a->st.view;
    const size_t n = rc_tui_view_rows(view), from = pass ? n - 1 : a->st.cursor[view];
    for (size_t k = 1; k <= n; ++k) {
      const size_t i = (from + k) % n;
      if (row_matches(rc_tui_view_row(view, i), what)) {
        a->st.view = view;
        a->st.cursor[view] = i;
        rc_tui_tell(a, false, "/%s: %s, %s (n: next)", what, rc_tui_row_name(rc_tui_view_row(view, i)),
             rc_tui_row_meaning(rc_tui_view_row(view, i)));
        return true;
      }
    }
  }
  rc_tui_tell(a, true, "/%s: no parameter has it in its name or meaning", what);
  return false;
}

next_step rc_tui_act_find(app *a)
{
  char what[RC_TUI_LINE_MAX];
  if (!rc_tui_prompt(a, "find (name or meaning): ", a->search, what, sizeof what) || !what[0])
    return NEXT_REDRAW;
  snprintf(a->search, sizeof a->search, "%s", what);
  find_next(a, a->search);
  return NEXT_REDRAW;
}

next_step rc_tui_act_find_next(app *a)
{
  if (!a->search[0]) {
    rc_tui_tell(a, false, "nothing to find yet: / asks for it");
    return NEXT_REDRAW;
  }
  find_next(a, a->search);
  return NEXT_REDRAW;
}

/* A click on a table row selects it; the wheel moves the cursor (over the table) . */
next_step rc_tui_mouse(app *a)
{
  MEVENT ev;
  if (getmouse(&ev) != OK || a->lay.too_small)
    return NEXT_NONE;
  if (ev.bstate & BUTTON4_PRESSED)
    return rc_tui_act_up(a);
  if (ev.bstate & BUTTON5_PRESSED)
    return rc_tui_act_down(a);
  const rc_tui_rect *r = &a->lay.table;
  const int i = ev.y - (r->y + 1);
  if (!(ev.bstate & (BUTTON1_PRESSED | BUTTON1_CLICKED)) || ev.x >= r->x + r->w || i < 0 ||
      i >= r->h - 1)
    return NEXT_NONE;
  const size_t index = a->st.top[a->st.view] + (size_t)i;
  if (index >= n_rows(a))
    return NEXT_NONE;
  *cursor(a) = index;
  return NEXT_REDRAW;
}
