/* The workbench's curses front end: the key table, drawing, prompts, files and the
 * way out on signals. The only file that includes curses. State, numbers and layout
 * come from tui_state.c, tui_compute.c and tui_format.c. */
#include <config.h>

#include <ctype.h>
#include <curses.h>
#include <dirent.h>
#include <errno.h>
#include <langinfo.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli_figure.h"
#include "cli_io.h"
#include "tui_app.h"


/* ------------------------------------------------------------- messages */

/* Every message of the session, whole, for the log (L): the status line cuts them. */
static void log_message(app *a)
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

/* --------------------------------------------------------------- drawing */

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

static const char *base_name(const char *path)
{
  const char *slash = strrchr(path, '/');
  return slash ? slash + 1 : path;
}

static const char *weighting_label(rc_weighting w)
{
  static const char *const labels[] = {"Wb", "Wk", "Wd", "unweighted"};
  return labels[w];
}

static bool same_point(const rc_tui_point *x, const rc_tui_point *y)
{
  return !memcmp(&x->params, &y->params, sizeof x->params) &&
         x->cond.speed_kmh == y->cond.speed_kmh && x->cond.gd0 == y->cond.gd0 &&
         x->cond.waviness == y->cond.waviness && x->cond.weighting == y->cond.weighting &&
         x->cond.f1 == y->cond.f1 && x->cond.f2 == y->cond.f2 &&
         x->cond.coherence_model == y->cond.coherence_model &&
         x->cond.coherence == y->cond.coherence;
}

/* "start of session", the file it came from, or "set with b". */
static const char *baseline_label(const app *a)
{
  return same_point(&a->st.base, &a->first_base) ? a->base_label : "set with b";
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
  rc_tui_fit_ellipsis(&a->style, baseline_label(a), 16, true, base, sizeof base);
  for (char *e = base + strlen(base); e > base && e[-1] == ' ';)
    *--e = '\0';
  snprintf(right, sizeof right, "base: %s, %zu diff ", base, n_diff);
  const char *file = a->file[0] ? base_name(a->file) : "shipped SUV";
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

static void draw_effects(app *a)
{
  const rc_tui_rect *r = &a->lay.effects;
  const rc_tui_effects *e = &a->model->effects;
  char pct[16];
  rc_tui_fmt_value(100 * a->st.range, pct, sizeof pct);
  rc_tui_putf(r->y, r->x, r->w, a->attrs[ROLE_HEADER], "Main effects %s%s%%  %s",
       a->style.utf8 ? "\u00b1" : "+-", pct, e->stale ? "updating" : "*: p<0.05");
  if (!e->valid) {
    rc_tui_put(r->y + 1, r->x, r->w, a->attrs[ROLE_ERROR], a->ride_ok ? e->error : "");
    return;
  }
  const attr_t old = e->stale ? A_DIM : A_NORMAL;   /* never stale numbers unmarked */
  const int half = r->w / 2;
  rc_tui_putf(r->y + 1, r->x, half, A_UNDERLINE, " seat %s", rc_tui_fmt_unit(&a->style, "m/s^2"));
  rc_tui_putf(r->y + 1, r->x + half, r->w - half, A_UNDERLINE, " rail %s",
       rc_tui_fmt_unit(&a->style, "m/s^2"));
  for (int i = 0; i < a->lay.effects_rows && i < RC_N_FACTORS; ++i)
    for (int resp = 0; resp < RC_TUI_N_RESP; ++resp) {
      const int f = e->rank[resp][i];
      const bool sig = e->significant[resp][f];
      rc_tui_putf(r->y + 2 + i, r->x + resp * half, half, (sig ? A_BOLD : A_NORMAL) | old, "%s%-4s %+.4f",
           sig ? "*" : " ", rc_factor_table[f].name, e->effect[resp][f]);
    }
}

/* A plot raster at (y, x): the current curve bright, the baseline dim. */
void rc_tui_draw_raster(app *a, const rc_tui_plot *pl, int y, int x)
{
  for (int row = 0; row < pl->h; ++row) {
    for (int col = 0; col < pl->w; ++col) {
      char cell[8];
      rc_tui_plot_cell(pl, &a->style, row, col, cell, sizeof cell);
      const bool now = pl->now[row * pl->w + col];
      attron(now ? a->attrs[ROLE_NOW] : a->attrs[ROLE_BASE]);
      mvaddstr(y + row, x + col, cell);
      attroff(now ? a->attrs[ROLE_NOW] : a->attrs[ROLE_BASE]);
    }
  }
}

static void draw_plot(app *a, const rc_tui_rect *r, int resp)
{
  static const char *const names[RC_TUI_N_RESP] = {"seat", "rail"};
  const rc_tui_model *m = a->model;
  const char *u = a->style.utf8 ? "(m/s\u00b2)\u00b2/Hz" : "(m/s^2)^2/Hz";
  char head[128];
  snprintf(head, sizeof head, "PSD %s %s%s", names[resp], u, a->lay.both_psd ? "" : "  c: other");
  if ((int)rc_tui_text_width(head) > r->w)   /* ASCII units are longer: a shorter hint */
    snprintf(head, sizeof head, "PSD %s %s%s", names[resp], u, a->lay.both_psd ? "" : " c:other");
  rc_tui_put(r->y, r->x, r->w, a->attrs[ROLE_HEADER], head);
  const int label_w = 5, plot_w = r->w - label_w, plot_h = r->h - 2;
  if (plot_w < 4 || plot_h < 1 || !a->ride_ok)
    return;
  rc_tui_plot *pl = &a->plot;
  rc_tui_plot_render(pl, plot_w, plot_h, m->psd_f, m->psd_now[resp], m->psd_base[resp], m->n_psd);
  rc_tui_draw_raster(a, pl, r->y + 1, r->x + label_w);
  /* decade labels at the top and bottom rows, frequency ticks under the plot */
  rc_tui_putf(r->y + 1, r->x, label_w, A_NORMAL, "1e%d", (int)pl->top);
  if (pl->h > 1)
    rc_tui_putf(r->y + pl->h, r->x, label_w, A_NORMAL, "1e%d", (int)(pl->top - pl->decades));
  /* the band's ends, then decades where they do not crowd a label */
  char axis[512], t[32];
  const int aw = plot_w < (int)sizeof axis - 1 ? plot_w : (int)sizeof axis - 1;
  memset(axis, ' ', (size_t)aw);
  axis[aw] = '\0';
  rc_tui_fmt_value(pl->f2, t, sizeof t);
  strncat(t, " Hz", sizeof t - strlen(t) - 1);
  const int end_x = aw - (int)strlen(t);
  char start[32];
  rc_tui_fmt_value(pl->f1, start, sizeof start);
  const size_t n_start = strlen(start) < (size_t)aw ? strlen(start) : (size_t)aw;
  memcpy(axis, start, n_start);
  int free_from = (int)n_start + 1;
  const double ticks[] = {0.1, 1, 10, 100, 1000};
  for (size_t i = 0; i < sizeof ticks / sizeof ticks[0]; ++i) {
    const int x = (int)floor(log(ticks[i] / pl->f1) / log(pl->f2 / pl->f1) * 2 * aw) / 2;
    char tick[16];
    rc_tui_fmt_value(ticks[i], tick, sizeof tick);
    const int n = (int)strlen(tick);
    if (ticks[i] <= pl->f1 || ticks[i] >= pl->f2 || x < free_from || x + n >= end_x)
      continue;
    memcpy(axis + x, tick, (size_t)n);
    free_from = x + n + 1;
  }
  if (end_x >= free_from)
    memcpy(axis + end_x, t, strlen(t));
  rc_tui_put(r->y + r->h - 1, r->x + label_w, plot_w, A_NORMAL, axis);
}

static void draw_psd(app *a)
{
  const rc_tui_rect *r = &a->lay.psd;
  if (a->lay.both_psd) {
    const int half = r->w / 2;
    draw_plot(a, &(rc_tui_rect){r->y, r->x, r->h, half - 1}, RC_TUI_SEAT);
    draw_plot(a, &(rc_tui_rect){r->y, r->x + half, r->h, r->w - half}, RC_TUI_RAIL);
  } else {
    draw_plot(a, r, a->psd_resp);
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

/* The selected factor's own effect, whatever its rank: "seat +0.0421 t 5.1
 * significant, rail -0.0012 t 0.3 not significant"; "" when there is none yet. */
static void factor_effect(const app *a, int f, char *buf, size_t size)
{
  const rc_tui_effects *e = &a->model->effects;
  buf[0] = '\0';
  if (!e->valid || f < 0 || f >= RC_N_FACTORS)
    return;
  static const char *const names[RC_TUI_N_RESP] = {"seat", "rail"};
  size_t n = 0;
  for (int r = 0; r < RC_TUI_N_RESP && n < size; ++r)
    n += (size_t)snprintf(buf + n, size - n, "%s%s %+.4f t %.1f %s", r ? ", " : "", names[r],
                          e->effect[r][f], e->t[r][f],
                          e->significant[r][f] ? "significant" : "not significant");
  if (e->stale && n < size)
    snprintf(buf + n, size - n, " (updating)");
}

static void row_help(app *a, char *buf, size_t size)
{
  const rc_tui_row row = rc_tui_current_row(&a->st);
  char members[256] = "", effect[160];
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
    factor_effect(a, row.index, effect, sizeof effect);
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
    factor_effect(a, p->factor == RC_FACTOR_NONE ? -1 : (int)p->factor, effect, sizeof effect);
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
  case RC_TUI_ROW_SPEED:
    snprintf(buf, size, "speed: +/- 1 km/h, >/< 10 km/h, Enter types km/h or +10%%");
    return;
  case RC_TUI_ROW_ROAD:
    snprintf(buf, size, "road: +/- next class; Enter types A-H or G_d(n0) in m^3 per cycle/m");
    return;
  case RC_TUI_ROW_COHERENCE:
    snprintf(buf, size, "coherence: Enter types paper (eq. 14) or 0-1 (1: identical tracks); "
             "+/- 0.01, >/< 0.1");
    return;
  case RC_TUI_ROW_WEIGHTING:
    snprintf(buf, size, "weighting: +/- cycles wb, wk, wd, none (ISO 2631, BS 6841)");
    return;
  case RC_TUI_ROW_BAND:
    snprintf(buf, size, "band of the r.m.s. integral: Enter types F1:F2 in Hz");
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

/* ------------------------------------------------------------ key table */

typedef struct binding {
  int keys[4];               /* 0-terminated */
  const char *help;          /* for ? and the man page */
  next_step (*run)(app *a);
  const char *hint;          /* on the key line, or NULL */
} binding;

static void draw_keys(app *a);
static next_step act_help(app *a);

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

static const char *key_label(int key, char *buf, size_t size)
{
  for (size_t i = 0; i < sizeof key_names / sizeof key_names[0]; ++i)
    if (key_names[i].key == key)
      return key_names[i].name;
  snprintf(buf, size, "%c", key > 32 && key < 127 ? key : '?');
  return buf;
}

/* "Up k", "Enter": the keys of a binding, each name once. */
static void binding_keys(const binding *b, char *buf, size_t size)
{
  buf[0] = '\0';
  const char *seen[4] = {0};
  for (int i = 0; i < 4 && b->keys[i]; ++i) {
    char tmp[8];
    const char *name = key_label(b->keys[i], tmp, sizeof tmp);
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

static void draw(app *a);
void rc_tui_draw_now(app *a)
{
  draw(a);
}

static void draw(app *a)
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
      draw_effects(a);
    draw_psd(a);
  }
  /* the rule between the table and the results */
  const int x = a->lay.ride.x - 1;
  for (int y = a->lay.table.y; y < a->lay.status.y; ++y)
    mvaddch(y, x, ACS_VLINE);
  draw_keys(a);
  draw_status(a);   /* last: it places the cursor when a prompt is open */
  refresh();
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

static void relayout(app *a)
{
  rc_tui_layout_compute(LINES, COLS, a->show_modes, &a->lay);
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

static int read_key(app *a)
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

/* A line typed on the status line; false when cancelled. */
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

static bool prompt_in(app *a, const char *label, const char *initial, bool files, char *out,
                      size_t size)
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
    draw(a);
    const int k = read_key(a);
    if (k == KEY_SIGNAL || k == KEY_SCRIPT_END || k == KEY_ESC || k == CTRL('g') || k == CTRL('c'))
      break;
    if (is_enter(k)) {
      ok = true;
      break;
    }
    if (files)
      a->prompt_hint[0] = '\0';
    switch (k) {
    case KEY_RESIZE: relayout(a); break;
    case '\t':
      if (files)
        complete_file(a, &line);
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
  return prompt_in(a, label, initial, false, out, size);
}

/* A file name: ~ and Tab completion. */
static bool prompt_file(app *a, const char *label, const char *initial, char *out, size_t size)
{
  return prompt_in(a, label, initial, true, out, size);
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
    draw(a);
    k = read_key(a);
    if (k == KEY_RESIZE) {
      relayout(a);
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
               key_label(*c, name, sizeof name));
    }
    snprintf(hint, sizeof hint, "[%s ignored: answer %s or Esc] ",
             key_label(k, tmp, sizeof tmp), list);
  }
  a->prompt_label = NULL;
  a->prompt_line = NULL;
  return k;
}

/* ----------------------------------------------------------------- files */


/* A parameter file on top of the shipped vehicle, as `-p` reads it, with the
 * conditions the workbench wrote into it when there are any. */
static bool load_file(app *a, const char *path, rc_tui_point *out)
{
  size_t length;
  char *text = rc_read_file(path, &length);
  if (!text) {
    rc_tui_tell(a, true, "%s: %s", path, rc_io_strerror(errno));
    return false;
  }
  rc_tui_point p = {.cond = a->st.now.cond};
  rc_params_default(&p.params);
  rc_limits_default(&p.limits);   /* as -p reads it: what the file does not state is default */
  rc_parse_error err;
  const rc_status s = rc_params_parse_limits(text, length, &p.params, &p.limits, &err);
  if (s != RC_OK) {
    rc_tui_tell(a, true, "%s:%zu: %s%s%s", path, err.line, err.name, err.name[0] ? ": " : "",
         rc_strerror(s));
    free(text);
    return false;
  }
  rc_tui_file_conditions(text, &p.cond);
  free(text);
  *out = p;
  return true;
}

static const char *state_dir(char *buf, size_t size)
{
  const char *xdg = getenv("XDG_STATE_HOME");
  const char *home = getenv("HOME");
  if (xdg && xdg[0] == '/')
    snprintf(buf, size, "%s/ridecomfort", xdg);
  else if (home && home[0])
    snprintf(buf, size, "%s/.local/state/ridecomfort", home);
  else
    return NULL;
  return buf;
}

static void make_dirs(const char *dir)
{
  char path[1024];
  snprintf(path, sizeof path, "%s", dir);
  for (char *p = path + 1; *p; ++p)
    if (*p == '/') {
      *p = '\0';
      mkdir(path, 0777);
      *p = '/';
    }
  mkdir(path, 0700);
}

/* One recovery file a session (its pid and start time in the name), so that two
 * sessions hung up together keep both. */
static const char *recovery_path(const app *a, char *buf, size_t size)
{
  char dir[1024];
  if (!state_dir(dir, sizeof dir))
    return NULL;
  snprintf(buf, size, "%s/recovery-%ld-%ld.params", dir, (long)a->started, (long)getpid());
  return buf;
}

/* Unsaved changes, kept when the session ends by a signal (SSH hang-up). */
static bool write_recovery(app *a, char *path, size_t size)
{
  char dir[1024];
  if (!rc_tui_unsaved(&a->st) || !state_dir(dir, sizeof dir) || !recovery_path(a, path, size))
    return false;
  make_dirs(dir);
  char origin[1100];
  snprintf(origin, sizeof origin, "%s (unsaved, recovered)", a->file[0] ? a->file : "the shipped SUV");
  char *text = rc_tui_scenario_text(&a->st, origin);
  const bool ok = text && rc_write_atomic(path, text, strlen(text)) == 0;
  free(text);
  return ok;
}

static int by_name(const void *x, const void *y)
{
  return strcmp(*(char *const *)x, *(char *const *)y);
}

/* Offer one recovery file: y restores it (u undoes), n discards it, Esc keeps it. */
static void offer_one(app *a, const char *path, size_t i, size_t n)
{
  struct stat sb;
  if (stat(path, &sb) != 0)
    return;
  char when[64], q[400], which[32] = "";
  strftime(when, sizeof when, "%Y-%m-%d %H:%M", localtime(&sb.st_mtime));
  if (n > 1)
    snprintf(which, sizeof which, " (%zu of %zu)", i + 1, n);
  snprintf(q, sizeof q, "Unsaved changes%s from a session ended %s: restore? y/n, Esc later ",
           which, when);
  /* only an answer answers: a stray key must not discard the work */
  const int k = rc_tui_ask(a, q, "yn");
  if (k == 'y') {
    rc_tui_point p;
    if (load_file(a, path, &p) && rc_tui_replace(&a->st, &p, a->message, sizeof a->message) == RC_OK) {
      unlink(path);
      rc_tui_tell(a, false, "restored the unsaved changes (u undoes); they are not saved yet");
    }
  } else if (k == 'n') {
    unlink(path);
    rc_tui_tell(a, false, "discarded the recovery file");
  } else {
    rc_tui_tell(a, false, "recovery file kept: %s", path);
  }
  log_message(a);
}

/* Every session's recovery file, oldest name first (the old single file too). */
static void offer_recovery(app *a)
{
  char dir[1024];
  if (!state_dir(dir, sizeof dir))
    return;
  DIR *d = opendir(dir);
  if (!d)
    return;
  char *paths[64];
  size_t n = 0;
  for (struct dirent *e; n < 64 && (e = readdir(d));) {
    const size_t len = strlen(e->d_name);
    if (strncmp(e->d_name, "recovery", 8) || len < 15 || strcmp(e->d_name + len - 7, ".params"))
      continue;
    char path[1400];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if ((paths[n] = strdup(path)))
      ++n;
  }
  closedir(d);
  qsort(paths, n, sizeof paths[0], by_name);
  for (size_t i = 0; i < n; ++i) {
    if (!a->quit_signal)
      offer_one(a, paths[i], i, n);
    free(paths[i]);
  }
}

/* `tui -p FILE` on a file the workbench saved: its conditions (unless the command
 * line gave some), its baseline, view and selected row, as they were. */
static void reopen_scenario(app *a)
{
  size_t length;
  char *text = rc_read_file(a->file, &length);
  if (!text)
    return;   /* the command line read it already; nothing more to take */
  rc_conditions c = a->st.now.cond;
  if (!a->opt->cond_given && rc_tui_file_conditions(text, &c))
    a->st.now.cond = a->st.base.cond = c;
  if (rc_tui_file_scenario(text, &a->st) && !same_point(&a->st.base, &a->st.now))
    snprintf(a->base_label, sizeof a->base_label, "as saved in %s", base_name(a->file));
  free(text);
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

static void pager(app *a, const char *title, const char *items, size_t n_items, size_t item_size,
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
    const int k = read_key(a);
    switch (k) {
    case KEY_UP: case 'k': top = top ? top - 1 : 0; break;
    case KEY_DOWN: case 'j': ++top; break;
    case KEY_PPAGE: top = top > (size_t)h ? top - (size_t)h : 0; break;
    case KEY_NPAGE: case ' ': top += (size_t)h; break;
    case KEY_HOME: case 'g': top = 0; break;
    case KEY_END: case 'G': top = last_top; break;
    case KEY_RESIZE:
      relayout(a);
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

/* -------------------------------------------------------------- actions */

static size_t n_rows(const app *a)
{
  return rc_tui_view_rows(a->st.view);
}

static size_t *cursor(app *a)
{
  return &a->st.cursor[a->st.view];
}

static next_step act_up(app *a)
{
  if (*cursor(a) > 0)
    --*cursor(a);
  return NEXT_REDRAW;
}

static next_step act_down(app *a)
{
  if (*cursor(a) + 1 < n_rows(a))
    ++*cursor(a);
  return NEXT_REDRAW;
}

static next_step act_next_section(app *a)
{
  const int sec = rc_tui_view_section(a->st.view, *cursor(a));
  size_t i = *cursor(a);
  while (i + 1 < n_rows(a) && rc_tui_view_section(a->st.view, i) == sec)
    ++i;
  *cursor(a) = i;
  return NEXT_REDRAW;
}

static next_step act_prev_section(app *a)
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

static next_step act_page_up(app *a)
{
  *cursor(a) = *cursor(a) > page(a) ? *cursor(a) - page(a) : 0;
  return NEXT_REDRAW;
}

static next_step act_page_down(app *a)
{
  *cursor(a) = *cursor(a) + page(a) < n_rows(a) ? *cursor(a) + page(a) : n_rows(a) - 1;
  return NEXT_REDRAW;
}

static next_step act_first(app *a)
{
  *cursor(a) = 0;
  return NEXT_REDRAW;
}

static next_step act_last(app *a)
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

static next_step act_plus(app *a) { return nudge(a, 1, 1); }
static next_step act_minus(app *a) { return nudge(a, -1, 1); }
static next_step act_plus10(app *a) { return nudge(a, 1, 10); }
static next_step act_minus10(app *a) { return nudge(a, -1, 10); }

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

static next_step act_enter(app *a)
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

static next_step act_reset_row(app *a)
{
  rc_tui_reset_row(&a->st, rc_tui_current_row(&a->st), a->message, sizeof a->message);
  return NEXT_RECOMPUTE;
}

static next_step act_reset_all(app *a)
{
  rc_tui_reset_all(&a->st);
  rc_tui_tell(a, false, "everything back to the baseline (u undoes)");
  return NEXT_RECOMPUTE;
}

static next_step act_baseline(app *a)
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

static next_step act_undo(app *a) { return undo_redo(a, false); }
static next_step act_redo(app *a) { return undo_redo(a, true); }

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

static next_step act_find(app *a)
{
  char what[RC_TUI_LINE_MAX];
  if (!rc_tui_prompt(a, "find (name or meaning): ", a->search, what, sizeof what) || !what[0])
    return NEXT_REDRAW;
  snprintf(a->search, sizeof a->search, "%s", what);
  find_next(a, a->search);
  return NEXT_REDRAW;
}

static next_step act_find_next(app *a)
{
  if (!a->search[0]) {
    rc_tui_tell(a, false, "nothing to find yet: / asks for it");
    return NEXT_REDRAW;
  }
  find_next(a, a->search);
  return NEXT_REDRAW;
}

/* A click on a table row selects it; the wheel moves the cursor (over the table) . */
static next_step mouse(app *a)
{
  MEVENT ev;
  if (getmouse(&ev) != OK || a->lay.too_small)
    return NEXT_NONE;
  if (ev.bstate & BUTTON4_PRESSED)
    return act_up(a);
  if (ev.bstate & BUTTON5_PRESSED)
    return act_down(a);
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

static next_step act_view(app *a)
{
  a->st.view = a->st.view == RC_TUI_VIEW_DESIGN ? RC_TUI_VIEW_ALL : RC_TUI_VIEW_DESIGN;
  return NEXT_REDRAW;
}

static next_step act_modes(app *a)
{
  a->show_modes = !a->show_modes;
  relayout(a);
  return NEXT_RECOMPUTE;   /* the PSD region changes size */
}

/* Show a panel under the ride values, or the main effects when it is shown already. */
static next_step toggle_panel(app *a, rc_tui_panel panel)
{
  a->panel = a->panel == panel ? RC_TUI_PANEL_EFFECTS : panel;
  if (a->show_modes) {   /* the panel goes where the modes were */
    a->show_modes = false;
    relayout(a);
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

static bool save_to(app *a, const char *path)
{
  char *text = rc_tui_scenario_text(&a->st, a->file[0] ? a->file : "the shipped SUV");
  if (!text) {
    rc_tui_tell(a, true, "%s: out of memory; not saved", path);
    return false;
  }
  const int e = rc_write_atomic(path, text, strlen(text));
  free(text);
  if (e) {
    rc_tui_tell(a, true, "%s: %s; not saved", path, strerror(e));
    return false;
  }
  a->st.saved = a->st.now;
  snprintf(a->file, sizeof a->file, "%s", path);
  snprintf(a->written, sizeof a->written, "%s", path);
  char opts[256];
  rc_tui_fmt_options(&a->st.now.cond, opts, sizeof opts);
  rc_tui_tell(a, false, "saved %s: ridecomfort eval -p %s %s", path, path, opts);
  return true;
}

static bool save(app *a)
{
  char path[1024];
  /* never offer to overwrite a shipped vehicle: a new file in the current directory */
  const char *initial = rc_tui_shipped_file(a->file) ? "design.params" : a->file;
  if (!prompt_file(a, "save parameters to: ", initial, path, sizeof path) || !path[0]) {
    rc_tui_tell(a, false, "not saved");
    return false;
  }
  rc_tui_expand_tilde(path, sizeof path);
  struct stat sb;
  if (strcmp(path, a->written) && stat(path, &sb) == 0) {
    char q[1200];
    snprintf(q, sizeof q, "%s exists: overwrite? (y/n) ", path);
    const int k = rc_tui_ask(a, q, "yn");
    if (k != 'y') {
      rc_tui_tell(a, false, "not saved");
      return false;
    }
  }
  return save_to(a, path);
}

static next_step act_save(app *a)
{
  save(a);
  return NEXT_REDRAW;
}

static next_step act_open(app *a)
{
  char path[1024];
  if (rc_tui_unsaved(&a->st)) {
    const int k = rc_tui_ask(a, "Unsaved changes: open another file over them? (u undoes it) y/n ", "yn");
    if (k != 'y') {
      rc_tui_tell(a, false, "nothing opened");
      return NEXT_REDRAW;
    }
  }
  if (!prompt_file(a, "open parameter file: ", "", path, sizeof path) || !path[0])
    return NEXT_REDRAW;
  rc_tui_expand_tilde(path, sizeof path);
  rc_tui_point p;
  if (!load_file(a, path, &p))
    return NEXT_REDRAW;
  if (rc_tui_replace(&a->st, &p, a->message, sizeof a->message) != RC_OK) {
    a->message_error = true;
    return NEXT_REDRAW;
  }
  a->st.saved = p;
  snprintf(a->file, sizeof a->file, "%s", path);
  rc_tui_tell(a, false, "opened %s against the same baseline (b makes it the baseline, u undoes)", path);
  return NEXT_RECOMPUTE;
}

/* PNG export of the current state (the plotting issue): psd, pareto and effects. */
static next_step act_export(app *a)
{
  char dir[1024], msg[1024];
  if (!prompt_file(a, "export PNG plots into directory: ", ".", dir, sizeof dir) || !dir[0]) {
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
  char first[1100];
  struct stat sb;
  snprintf(first, sizeof first, "%s/psd.png", dir);
  if (stat(first, &sb) == 0) {
    char q[1200];
    snprintf(q, sizeof q, "%s/ has plots: overwrite them? y/n ", dir);
    if (rc_tui_ask(a, q, "yn") != 'y') {
      rc_tui_tell(a, false, "no plots exported");
      return NEXT_REDRAW;
    }
  }
  rc_tui_tell(a, false, "drawing plots into %s ...", dir);
  draw(a);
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
           baseline_label(a), n);
  pager(a, title, &lines[0][0], n, DIFF_LINE, "nothing differs: the design is its baseline");
  return NEXT_REDRAW;
}

static next_step act_pin_diff(app *a)
{
  static char lines[RC_TUI_MAX_PINS * (RC_N_PARAMS + 8)][DIFF_LINE];
  const size_t n = rc_tui_pin_differences(a, &lines[0][0], sizeof lines / sizeof lines[0], DIFF_LINE);
  pager(a, "Differs from the pinned designs, pin -> now", &lines[0][0], n, DIFF_LINE,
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
  pager(a, title, &lines[0][0], n, sizeof lines[0], "no messages yet");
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
  if (k == 's' && save(a))
    return NEXT_QUIT;
  return NEXT_REDRAW;
}

/* The key table: the help screen, the key line and ridecomfort(1) come from it. */
static const binding bindings[] = {
    {{KEY_UP, 'k'}, "move up", act_up, NULL},
    {{KEY_DOWN, 'j'}, "move down", act_down, NULL},
    {{KEY_LEFT, 'h'}, "previous group of rows", act_prev_section, NULL},
    {{KEY_RIGHT, 'l'}, "next group of rows", act_next_section, NULL},
    {{KEY_PPAGE}, "page up", act_page_up, NULL},
    {{KEY_NPAGE}, "page down", act_page_down, NULL},
    {{KEY_HOME, 'g'}, "first row", act_first, NULL},
    {{KEY_END, 'G'}, "last row", act_last, NULL},
    {{'+', '='}, "raise 1 % (speed 1 km/h)", act_plus, "+/- 1%"},
    {{'-', '_'}, "lower 1 % (speed 1 km/h)", act_minus, NULL},
    {{'>', '.'}, "raise 10 % (10 km/h)", act_plus10, ">/< 10%"},
    {{'<', ','}, "lower 10 % (10 km/h)", act_minus10, NULL},
    {{'\n', '\r', KEY_ENTER}, "type a value", act_enter, "Enter type"},
    {{'r'}, "reset the row to baseline", act_reset_row, NULL},
    {{'R'}, "reset all to baseline", act_reset_all, NULL},
    {{'b'}, "make this the baseline", act_baseline, NULL},
    {{'u'}, "undo", act_undo, "u undo"},
    {{CTRL('r')}, "redo", act_redo, "C-r redo"},
    {{'a', '\t'}, "all parameters / design", act_view, "a all"},
    {{'/'}, "find by name or meaning", act_find, "/ find"},
    {{'n'}, "next match of the find", act_find_next, NULL},
    {{'m'}, "modes / effects and PSD", act_modes, "m modes"},
    {{'t'}, "triangle / main effects", act_triangle, NULL},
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
    {{'s'}, "save a parameter file", act_save, "s save"},
    {{'o'}, "open a parameter file", act_open, NULL},
    {{'p'}, "export PNG plots", act_export, NULL},
    {{'d'}, "differences from baseline", act_diff, "d diff"},
    {{'L'}, "message log, in full", act_log, NULL},
    {{'?', KEY_F(1)}, "this help", act_help, "? help"},
    {{CTRL('l')}, "redraw the screen", act_redraw, NULL},
    {{'q'}, "quit (asks if unsaved)", act_quit, "q quit"},
};
static const size_t n_bindings = sizeof bindings / sizeof bindings[0];

static void draw_keys(app *a)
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
  pager(a, "ridecomfort workbench: keys", &lines[0][0], n, sizeof lines[0], "");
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
    relayout(a);
    return NEXT_RECOMPUTE;   /* the PSD is sampled to the plot's new width */
  }
  /* too small a window still takes keys: they act, and show when it is enlarged */
  if (key == KEY_MOUSE)
    return mouse(a);
  const binding *b = find_binding(key);
  if (!b) {
    char tmp[8];
    rc_tui_tell(a, false, "%s: no such key; ? lists them", key_label(key, tmp, sizeof tmp));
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
    draw(a);
  }
  if (a->ride_ok && !a->show_modes && a->panel == RC_TUI_PANEL_BREAKDOWN) {
    rc_tui_breakdown_update(a);   /* two breakdowns, when the state changed */
    draw(a);
  }
  if (a->ride_ok && !a->show_modes && a->panel == RC_TUI_PANEL_EVENT) {
    rc_tui_event_update(a);   /* about 20 ms a design, only when it changed */
    draw(a);
  }
  if (a->ride_ok && !a->show_modes && a->panel == RC_TUI_PANEL_COMPARE && a->n_pins) {
    rc_tui_pins_compute(a);   /* at most three evaluations, when the conditions changed */
    draw(a);
  }
}

/* An edit's new numbers, before the next key: the ride values and PSD first (about
 * 1 ms), on the screen at once with the main effects marked as being redone; then
 * the 32-run study (several ms) and the screen again. */
static void update(app *a)
{
  recompute_ride(a);
  draw(a);
  if (a->timing_open)
    a->pending.ms_ride = 1e3 * (rc_io_now() - a->pending_t0);
  if (a->ride_ok && a->model->effects.stale) {
    rc_tui_compute_effects(a->model, &a->st);   /* a failure shows in its region */
    draw(a);
  }
  finish_panels(a);
}

/* --------------------------------------------------------------- replay */

static int script_key(const char *tok)
{
  for (size_t i = 0; i < sizeof key_names / sizeof key_names[0]; ++i)
    if (!strcmp(tok, key_names[i].name))
      return key_names[i].key;
  return 0;
}

/* Whitespace-separated tokens: a key name of the key table (Up, Enter, C-r, ...)
 * or characters typed one by one; '#' starts a comment. */
static bool load_script(app *a, const char *path, char *err, size_t size)
{
  size_t length;
  char *text = rc_read_file(path, &length);
  if (!text) {
    snprintf(err, size, "%s: %s", path, rc_io_strerror(errno));
    return false;
  }
  size_t cap = 256;
  a->script = malloc(cap * sizeof *a->script);
  for (char *line = strtok(text, "\n"); line && a->script; line = strtok(NULL, "\n")) {
    char *hash = strchr(line, '#');
    if (hash)
      *hash = '\0';
    for (char *p = line; *p;) {
      while (*p == ' ' || *p == '\t')
        ++p;
      if (!*p)
        break;
      char tok[128];
      size_t n = 0;
      while (p[n] && p[n] != ' ' && p[n] != '\t' && n + 1 < sizeof tok)
        tok[n] = p[n], ++n;
      tok[n] = '\0';
      p += n;
      const int named = n > 1 ? script_key(tok) : 0;
      for (size_t i = 0; i < (named ? 1 : n); ++i) {
        if (a->n_script == cap) {
          int *grown = realloc(a->script, (cap *= 2) * sizeof *grown);
          if (!grown)
            break;
          a->script = grown;
        }
        a->script[a->n_script++] = named ? named : (unsigned char)tok[i];
      }
    }
  }
  free(text);
  if (!a->script) {
    snprintf(err, size, "%s: out of memory", path);
    return false;
  }
  a->times = calloc(a->n_script + 1, sizeof *a->times);
  return a->times != NULL;
}

static int compare_double(const void *x, const void *y)
{
  const double a = *(const double *)x, b = *(const double *)y;
  return (a > b) - (a < b);
}

/* After the screen is down: per-key times to a file, a summary on stdout. */
static void print_stats(const char *what, double *ms, size_t n)
{
  if (!n)
    return;
  qsort(ms, n, sizeof *ms, compare_double);
  printf("%s median %.2f ms, p95 %.2f ms, max %.2f ms\n", what, ms[n / 2],
         ms[(size_t)(0.95 * (double)(n - 1))], ms[n - 1]);
}

/* The per-key CSV, written whole under a temporary name and renamed: a symlink at
 * the path is replaced, its target never written. */
static void write_timing(const app *a)
{
  const size_t cap = 64 + 48 * a->n_times;
  char *csv = malloc(cap);
  if (!csv)
    return;
  size_t n = (size_t)snprintf(csv, cap, "key,step,ride_ms,ms\n");
  for (size_t i = 0; i < a->n_times && n < cap; ++i) {
    const timing *t = &a->times[i];
    char tmp[8];
    n += (size_t)snprintf(csv + n, cap - n, "%s,%s,%.3f,%.3f\n", key_label(t->key, tmp, sizeof tmp),
                          t->recomputed ? "recompute" : "redraw", t->ms_ride, t->ms);
  }
  const int e = n < cap ? rc_write_atomic(a->opt->timing, csv, n) : ENOMEM;
  if (e)
    rc_error("%s: %s", a->opt->timing, strerror(e));
  free(csv);
}

static void report_times(const app *a)
{
  const size_t n = a->n_times;
  if (!a->times || !n)
    return;
  if (a->opt->timing)
    write_timing(a);
  double *all = malloc(n * sizeof *all), *ride = malloc(n * sizeof *ride),
         *full = malloc(n * sizeof *full);
  size_t n_edits = 0;
  for (size_t i = 0; all && ride && full && i < n; ++i) {
    const timing *t = &a->times[i];
    all[i] = t->ms_ride;
    if (t->recomputed)
      ride[n_edits] = t->ms_ride, full[n_edits++] = t->ms;
  }
  if (all && ride && full) {
    char what[64];
    snprintf(what, sizeof what, "keys %zu: key-to-redraw", n);
    print_stats(what, all, n);
    snprintf(what, sizeof what, "edits %zu: ride values on screen", n_edits);
    print_stats(what, ride, n_edits);
    snprintf(what, sizeof what, "edits %zu: with the 32-run study too", n_edits);
    print_stats(what, full, n_edits);
  }
  free(all);
  free(ride);
  free(full);
}

/* ------------------------------------------------------------------ run */

static void set_attrs(app *a)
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

static void loop(app *a)
{
  for (;;) {
    a->idle_poll = true;
    const int key = read_key(a);
    a->idle_poll = false;
    if (key == KEY_SIGNAL || key == KEY_SCRIPT_END)
      return;
    if (key == KEY_BACKGROUND) {   /* the message is set; progress is not logged */
      draw(a);
      if (a->background_final)
        log_message(a);
      continue;
    }
    const next_step next = dispatch(a, key);
    if (next == NEXT_QUIT)
      return;
    if (next == NEXT_RECOMPUTE)
      update(a);
    else if (next != NEXT_NONE)
      draw(a), finish_panels(a);
    log_message(a);   /* each key's message once, whole */
    if (a->quit_signal)
      return;
  }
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
  a->started = time(NULL);
  rc_tui_state_init(&a->st, base, cond, range);
  a->st.now.limits = a->st.base.limits = opt->limits;
  snprintf(a->base_label, sizeof a->base_label, "session start");
  if (opt->n_files) {
    snprintf(a->file, sizeof a->file, "%s", opt->files[opt->n_files - 1]);
    snprintf(a->base_label, sizeof a->base_label, "%s", base_name(a->file));
    reopen_scenario(a);
  }
  a->first_base = a->st.base;
  a->st.now.params = *params;   /* --level moves the start away from the baseline */
  a->st.saved = a->st.now;
  char err[1100];
  if (opt->replay && !load_script(a, opt->replay, err, sizeof err)) {
    rc_error("%s", err);
    rc_tui_model_free(a->model);
    free(a);
    return RC_EXIT_USAGE;
  }
  a->style.utf8 = !strcmp(nl_langinfo(CODESET), "UTF-8");
  /* the Linux console's fonts have Latin-1 (the superscripts) but no braille */
  const char *term_name = getenv("TERM");
  a->style.no_braille =
      term_name && (!strcmp(term_name, "linux") || !strncmp(term_name, "linux-", 6));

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
    rc_tui_state_free(&a->st);
    rc_tui_model_free(a->model);
    free(a->script);
    free(a->times);
    free(a);
    return RC_EXIT_FAILURE;
  }
  cbreak();
  noecho();
  nonl();
  keypad(stdscr, TRUE);
  /* click selects a row, the wheel moves the cursor; where the terminal reports it */
  mousemask(BUTTON1_PRESSED | BUTTON1_CLICKED | BUTTON4_PRESSED | BUTTON5_PRESSED, NULL);
  mouseinterval(0);
  timeout(250);
  set_attrs(a);
  relayout(a);
  update(a);
  if (!opt->replay)
    offer_recovery(a), update(a);
  loop(a);

  char recovered[1100] = "";
  const int sig = a->quit_signal;
  if (sig && !write_recovery(a, recovered, sizeof recovered))
    recovered[0] = '\0';
  endwin();
  delscreen(screen);
  if (sig && recovered[0] && sig != SIGHUP)
    rc_error("unsaved changes kept in %s; the next start offers them", recovered);
  report_times(a);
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
  if (sig)
    rc_signal_die(sig);
  return sig ? 128 + sig : RC_EXIT_OK;
}
