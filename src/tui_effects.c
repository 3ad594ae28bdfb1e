/* The main-effects panel: the 32-run study's factors ranked by the size of their
 * effect, and the selected factor's own effect for the status line. */
#include <config.h>

#include <stdio.h>

#include "tui_app.h"

void rc_tui_draw_effects(app *a)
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

/* The selected factor's own effect, whatever its rank: "seat +0.0421 t 5.1
 * significant, rail -0.0012 t 0.3 not significant"; "" when there is none yet. */
void rc_tui_factor_effect(const app *a, int f, char *buf, size_t size)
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
