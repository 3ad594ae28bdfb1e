/* The PSD plot under the main effects: seat or rail (both when there is room), the
 * current curve bright and the baseline dim, with decade and frequency labels. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tui_app.h"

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

void rc_tui_draw_psd(app *a)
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
