/* The workbench's screen: the title, the table of rows, the DOE summary, the modes
 * view, the status line and the whole frame (draw), which calls the panel files
 * for their regions. */
#include <config.h>

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tui_app.h"

void rc_tui_put(int y, int x, int width, attr_t attr, const char *text)
{
  char buf[1024];
  if (width <= 0)
    return;
  rc_tui_fit(text, (size_t)width, buf, sizeof buf);
  attron(attr);
  mvaddstr(y, x, buf);
  attroff(attr);
}

void rc_tui_putf(int y, int x, int width, attr_t attr, const char *fmt, ...)
{
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  rc_tui_put(y, x, width, attr, buf);
}

const char *rc_tui_base_name(const char *path)
{
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

static const char *weighting_label(rc_weighting w)
{
  static const char *const labels[] = {"Wb", "Wk", "Wd", "unweighted"};
  return labels[w];
}

/* "start of session", the file it came from, or "set with b". */
const char *rc_tui_baseline_label(const app *a)
{
  return rc_tui_point_same(&a->st.base, &a->first_base) ? a->base_label : "set with b";
}

/* The title keeps [modified], speed, road and the baseline; the file name is what
 * gives way (its start cut first). */
static void draw_title(app *a)
{
  const rc_tui_rect *r = &a->lay.title;
  const rc_conditions *c = &a->st.now.cond;
  char road[16], speed[32], middle[128], right[160], name[1100], line[1600];
  const char k = rc_road_class_of(c->gd0);
  if (k)
    snprintf(road, sizeof road, "road %c", k);
  else
    snprintf(road, sizeof road, "custom road");
  rc_tui_fmt_value(c->speed_kmh, speed, sizeof speed);
  snprintf(middle, sizeof middle, "%s  %s km/h, %s, %s", rc_tui_unsaved(&a->st) ? " [modified]" : "",
           speed, road, weighting_label(c->weighting));
  const size_t n_diff = rc_tui_differences(&a->st, &a->style, NULL, 0, 0);
  char base[1100];
  rc_tui_fit_ellipsis(&a->style, rc_tui_baseline_label(a), 16, true, base, sizeof base);
  for (char *e = base + strlen(base); e > base && e[-1] == ' ';)
    *--e = '\0';
  snprintf(right, sizeof right, "base: %s, %zu diff ", base, n_diff);
  const char *file = a->file[0] ? rc_tui_base_name(a->file) : "shipped SUV";
  const int fixed = (int)(strlen(" ridecomfort  ") + rc_tui_text_width(middle) +
                          rc_tui_text_width(right)) + 1;
  const int room = r->w - fixed;
  rc_tui_fit_ellipsis(&a->style, file, room > 4 ? (size_t)room : 4, true, name, sizeof name);
  for (char *e = name + strlen(name); e > name && e[-1] == ' ';)
    *--e = '\0';
  char left[1400];
  snprintf(left, sizeof left, " ridecomfort  %s%s", name, middle);
  const int pad = r->w - (int)rc_tui_text_width(left) - (int)rc_tui_text_width(right);
  snprintf(line, sizeof line, "%s%*s%s", left, pad > 1 ? pad : 1, "", right);
  rc_tui_put(r->y, r->x, r->w, a->attrs[ROLE_TITLE], line);
}

/* Keep the cursor row on screen. */
static void scroll_to_cursor(app *a, int rows)
{
  rc_tui_state *s = &a->st;
  size_t *top = &s->top[s->view];
  const size_t cur = s->cursor[s->view], n = rc_tui_view_rows(s->view);
  if (rows < 1)
    rows = 1;
  if (cur < *top)
    *top = cur;
  if (cur >= *top + (size_t)rows)
    *top = cur - (size_t)rows + 1;
  if (*top + (size_t)rows > n)
    *top = n > (size_t)rows ? n - (size_t)rows : 0;
}

static void draw_table(app *a)
{
  const rc_tui_rect *r = &a->lay.table;
  rc_tui_state *s = &a->st;
  char buf[1024];
  char label[64];   /* the long list says where in it the cursor is */
  if (s->view == RC_TUI_VIEW_ALL)
    snprintf(label, sizeof label, "all, row %zu of %d", s->cursor[s->view] + 1, RC_TUI_ALL_ROWS);
  else
    snprintf(label, sizeof label, "design factor");
  rc_tui_fmt_row_header(label, (size_t)r->w, buf, sizeof buf);
  rc_tui_put(r->y, r->x, r->w, a->attrs[ROLE_HEADER], buf);
  const int rows = r->h - 1;
  scroll_to_cursor(a, rows);
  const size_t n = rc_tui_view_rows(s->view);
  for (int i = 0; i < rows && s->top[s->view] + (size_t)i < n; ++i) {
    const size_t index = s->top[s->view] + (size_t)i;
    const rc_tui_row row = rc_tui_view_row(s->view, index);
    rc_tui_fmt_row(s, &a->style, row, (size_t)r->w, buf, sizeof buf);
    attr_t at = rc_tui_row_changed(s, row) ? a->attrs[ROLE_CHANGED] : A_NORMAL;
    if (index == s->cursor[s->view])
      at |= a->attrs[ROLE_CURSOR];
    rc_tui_put(r->y + 1 + i, r->x, r->w, at, buf);
  }
}

/* The DOE library writes "m/s^2"; the screen has one style of unit (m/s² in UTF-8). */
static void one_unit_style(const app *a, const char *text, char *out, size_t size)
{
  const char *ascii = "m/s^2", *mine = rc_tui_fmt_unit(&a->style, ascii);
  size_t n = 0;
  for (const char *p = text; *p && n + 1 < size;) {
    if (!strncmp(p, ascii, strlen(ascii))) {
      n += (size_t)snprintf(out + n, size - n, "%s", mine);
      p += strlen(ascii);
    } else {
      out[n++] = *p++;
    }
  }
  out[n < size ? n : size - 1] = '\0';
}

static void draw_summary(app *a)
{
  /* right under the 17 design rows (after a blank line when there is room); the
   * all-parameters view keeps the table's own rows */
  rc_tui_rect area = a->lay.summary;
  if (a->st.view == RC_TUI_VIEW_DESIGN) {
    const int y = a->lay.table.y + 1 + RC_TUI_DESIGN_ROWS +
                  (a->lay.table.h > RC_TUI_DESIGN_ROWS + 1 ? 1 : 0);
    area.h += area.y - y;
    area.y = y;
  }
  const rc_tui_rect *r = &area;
  const rc_tui_effects *e = &a->model->effects;
  char lines[8][512];
  if (!a->ride_ok)
    return;
  if (!e->valid) {
    rc_tui_put(r->y, r->x, r->w, a->attrs[ROLE_ERROR], e->error[0] ? e->error : "main effects: not computed");
    return;
  }
  /* seat first; rail when there is room for both */
  size_t y = 0;
  for (int resp = 0; resp < RC_TUI_N_RESP && y < (size_t)r->h; ++resp) {
    const size_t room = (size_t)r->h - y;
    const size_t want = resp == 0 && r->h >= 6 ? room / 2 : room;
    const size_t n = rc_tui_wrap(e->summary[resp], (size_t)r->w, want < 8 ? want : 8, &lines[0][0],
                                 sizeof lines[0]);
    for (size_t i = 0; i < n; ++i) {
      char shown[600];
      one_unit_style(a, lines[i], shown, sizeof shown);
      rc_tui_put(r->y + (int)(y + i), r->x, r->w, e->stale ? A_DIM : A_NORMAL, shown);
    }
    y += n;
    if (r->h < 6)
      break;
  }
}

static void draw_modes(app *a)
{
  const rc_tui_rect *r = &a->lay.modes;
  rc_tui_put(r->y, r->x, r->w, a->attrs[ROLE_HEADER], "Modes: now and baseline");
  const bool share = r->w >= 36;
  rc_tui_putf(r->y + 1, r->x, r->w, A_UNDERLINE, " # f_n Hz   base  zeta DOF%s", share ? "     energy" : "");
  if (!a->ride_ok)
    return;
  for (int i = 0; i < RC_NDOF && i + 2 < r->h; ++i) {
    const rc_mode *md = &a->model->modes[i], *mb = &a->model->base_modes[i];
    const bool moved = fabs(md->natural_hz - mb->natural_hz) >= 0.005;
    char buf[96];
    int n = snprintf(buf, sizeof buf, "%2d %6.2f %6.2f %5.3f %-7s", i + 1, md->natural_hz,
                     mb->natural_hz, md->damping_ratio, rc_dof_names[md->dominant_dof]);
    if (share && n > 0 && (size_t)n < sizeof buf)   /* 30 columns have no room for it */
      snprintf(buf + n, sizeof buf - (size_t)n, "  %3.0f%%", 100 * md->energy_share);
    rc_tui_put(r->y + 2 + i, r->x, r->w, moved ? a->attrs[ROLE_CHANGED] : A_NORMAL, buf);
  }
}

/* What the condition rows take, for the status line. */
static const char *const condition_help[] = {
    [RC_TUI_ROW_SPEED] = "speed: +/- 1 km/h, >/< 10 km/h, Enter types km/h or +10%",
    [RC_TUI_ROW_ROAD] = "road: +/- next class; Enter types A-H or G_d(n0) in m^3 per cycle/m",
    [RC_TUI_ROW_COHERENCE] = "coherence: Enter types paper (eq. 14) or 0-1 (1: identical tracks); "
                             "+/- 0.01, >/< 0.1",
    [RC_TUI_ROW_WEIGHTING] = "weighting: +/- cycles wb, wk, wd, none (ISO 2631, BS 6841)",
    [RC_TUI_ROW_BAND] = "band of the r.m.s. integral: Enter types F1:F2 in Hz",
};

/* The status line without a message: what the selected row is and takes. */
static void row_help(app *a, char *buf, size_t size)
{
  const rc_tui_row row = rc_tui_current_row(&a->st);
  char members[256] = "", effect[160];
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
    rc_tui_factor_effect(a, row.index, effect, sizeof effect);
    if (effect[0]) {
      snprintf(buf, size, "%s: %s; %s", rc_tui_row_name(row), effect, rc_tui_row_meaning(row));
      return;
    }
    for (size_t i = 0; i < RC_N_PARAMS; ++i)
      if ((int)rc_param_table[i].factor == row.index) {
        strncat(members, " ", sizeof members - strlen(members) - 1);
        strncat(members, rc_param_table[i].name, sizeof members - strlen(members) - 1);
      }
    snprintf(buf, size, "%s: %s, sets%s; level 1 = +%g%%", rc_tui_row_name(row),
             rc_tui_row_meaning(row), members, 100 * a->st.range);
    return;
  case RC_TUI_ROW_PARAM: {
    const rc_param_info *p = &rc_param_table[row.index];
    rc_tui_factor_effect(a, p->factor == RC_FACTOR_NONE ? -1 : (int)p->factor, effect, sizeof effect);
    if (effect[0]) {
      snprintf(buf, size, "%s (in %s): %s; %s", p->name, rc_factor_table[p->factor].name, effect,
               p->description);
      return;
    }
    snprintf(buf, size, "%s: %s, %s%s%s", p->name, p->description, p->unit,
             p->factor != RC_FACTOR_NONE ? "; in factor " : "",
             p->factor != RC_FACTOR_NONE ? rc_factor_table[p->factor].name : "");
    return;
  }
  default:
    snprintf(buf, size, "%s", condition_help[row.kind]);
    return;
  }
}

static void draw_status(app *a)
{
  const rc_tui_rect *r = &a->lay.status;
  if (a->prompt_label) {
    const rc_tui_line *l = a->prompt_line;
    const int lw = (int)rc_tui_text_width(a->prompt_label);
    rc_tui_put(r->y, r->x, r->w, A_NORMAL, a->prompt_label);
    /* show the end of a long line: the part around the cursor */
    const int room = r->w - lw - 1;
    char before[RC_TUI_LINE_MAX];
    snprintf(before, sizeof before, "%.*s", (int)l->pos, l->text);
    const int cur = (int)rc_tui_text_width(before);
    const int skip = cur > room ? cur - room : 0;
    const char *p = l->text;
    for (int k = 0; k < skip && *p; ++k)
      for (++p; ((unsigned char)*p & 0xC0) == 0x80; ++p)
        ;
    rc_tui_put(r->y, r->x + lw, room, a->prompt_offered ? A_REVERSE : A_UNDERLINE, p);
    move(r->y, r->x + lw + cur - skip);
    return;
  }
  char buf[512], cut[1024];
  const char *text = a->message;
  if (!a->message[0]) {
    row_help(a, buf, sizeof buf);
    text = buf;
  }
  /* a long message ends in an ellipsis; L shows it whole */
  rc_tui_fit_ellipsis(&a->style, text, (size_t)r->w, false, cut, sizeof cut);
  rc_tui_put(r->y, r->x, r->w,
      !a->message[0] ? A_NORMAL : a->message_error ? a->attrs[ROLE_ERROR] : A_BOLD, cut);
}

static void draw_too_small(void)
{
  erase();
  char buf[128];
  snprintf(buf, sizeof buf, "terminal too small: %dx%d, the workbench needs %dx%d", COLS, LINES,
           RC_TUI_MIN_COLS, RC_TUI_MIN_LINES);
  const int w = (int)strlen(buf) < COLS ? (int)strlen(buf) : COLS;
  rc_tui_put(LINES / 2, (COLS - w) / 2 > 0 ? (COLS - w) / 2 : 0, w, A_BOLD, buf);
  if (LINES / 2 + 1 < LINES)
    rc_tui_put(LINES / 2 + 1, 0, COLS, A_NORMAL, "  enlarge it, or q to quit");
}

/* The whole screen, the panels in their regions. */
void rc_tui_draw_now(app *a)
{
  curs_set(a->prompt_label ? 1 : 0);
  if (a->lay.too_small) {
    draw_too_small();
    if (a->prompt_label) {   /* a question still needs a line to be seen on */
      a->lay.status = (rc_tui_rect){LINES - 1, 0, 1, COLS};
      draw_status(a);
    }
    refresh();
    return;
  }
  erase();
  draw_title(a);
  draw_table(a);
  draw_summary(a);
  rc_tui_draw_ride(a, &a->lay.ride);
  if (a->show_modes)
    draw_modes(a);
  else if (a->panel == RC_TUI_PANEL_MATRIX || a->panel == RC_TUI_PANEL_COMPARE ||
           a->panel == RC_TUI_PANEL_EVENT || a->panel == RC_TUI_PANEL_BREAKDOWN ||
           a->panel == RC_TUI_PANEL_SOBOL) {
    const rc_tui_rect *e = &a->lay.effects, *p = &a->lay.psd;
    const rc_tui_rect both = {e->y, e->x, p->y + p->h - e->y, e->w};
    if (a->panel == RC_TUI_PANEL_MATRIX)
      rc_tui_draw_matrix(a, &both);
    else if (a->panel == RC_TUI_PANEL_EVENT)
      rc_tui_draw_event(a, &both);
    else if (a->panel == RC_TUI_PANEL_BREAKDOWN)
      rc_tui_draw_breakdown(a, &both);
    else if (a->panel == RC_TUI_PANEL_SOBOL)
      rc_tui_draw_sobol(a, &both);
    else
      rc_tui_draw_compare(a, &both);
  } else {
    if (a->panel == RC_TUI_PANEL_TRIANGLE)
      rc_tui_draw_triangle(a, &a->lay.effects);
    else
      rc_tui_draw_effects(a);
    rc_tui_draw_psd(a);
  }
  /* the rule between the table and the results */
  const int x = a->lay.ride.x - 1;
  for (int y = a->lay.table.y; y < a->lay.status.y; ++y)
    mvaddch(y, x, ACS_VLINE);
  rc_tui_draw_keys(a);
  draw_status(a);   /* last: it places the cursor when a prompt is open */
  refresh();
}

/* Attributes first (monochrome), colour on top when allowed (not under NO_COLOR). */
void rc_tui_set_attrs(app *a)
{
  attr_t *at = a->attrs;
  at[ROLE_TITLE] = A_REVERSE;
  at[ROLE_HEADER] = A_BOLD;
  at[ROLE_CURSOR] = A_REVERSE;
  at[ROLE_CHANGED] = A_BOLD;
  at[ROLE_ERROR] = A_BOLD;
  at[ROLE_WORSE] = A_BOLD;
  at[ROLE_BETTER] = A_NORMAL;
  at[ROLE_NOW] = A_BOLD;
  at[ROLE_BASE] = A_DIM;
  at[ROLE_KEY] = A_NORMAL;
  const char *no_color = getenv("NO_COLOR");
  if (a->opt->no_color || (no_color && no_color[0]) || !has_colors() || start_color() == ERR)
    return;
  use_default_colors();
  init_pair(1, COLOR_WHITE, COLOR_BLUE);
  init_pair(2, COLOR_CYAN, -1);
  init_pair(3, COLOR_RED, -1);
  init_pair(4, COLOR_GREEN, -1);
  init_pair(5, COLOR_YELLOW, -1);
  at[ROLE_TITLE] = COLOR_PAIR(1) | A_BOLD;
  at[ROLE_HEADER] = COLOR_PAIR(2) | A_BOLD;
  at[ROLE_ERROR] = COLOR_PAIR(3) | A_BOLD;
  at[ROLE_WORSE] = COLOR_PAIR(3);
  at[ROLE_BETTER] = COLOR_PAIR(4);
  at[ROLE_NOW] = COLOR_PAIR(5) | A_BOLD;
}
