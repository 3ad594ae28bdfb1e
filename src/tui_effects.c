/* The main-effects panel: the 32-run study's factors ranked by the size of their
 * effect on seat and rail, or on any response of the response table (key E); and
 * the selected factor's own effect for the status line. */
#include <config.h>

#include <stdio.h>
#include <string.h>

#include "doe.h"
#include "tui_app.h"

/* The chosen response shown and current: its fit is in RC_TUI_CHOSEN. */
static bool chosen_shown(const app *a)
{
  const rc_tui_effects *e = &a->model->effects;
  return e->chosen >= 0 && e->chosen == a->st.effects_response;
}

/* Seat and rail side by side, largest effect first. */
static void draw_seat_rail(app *a, const rc_tui_rect *r, attr_t old)
{
  const rc_tui_effects *e = &a->model->effects;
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

/* One response over the width: its name and unit, then each factor's effect (five
 * significant digits, as `ridecomfort doe` prints them) and t, largest first. */
static void draw_chosen(app *a, const rc_tui_rect *r, attr_t old)
{
  const rc_tui_effects *e = &a->model->effects;
  const int j = a->st.effects_response;
  rc_tui_putf(r->y + 1, r->x, r->w, A_UNDERLINE, " %s (%s)", rc_response_names[j],
              rc_tui_fmt_unit(&a->style, rc_response_units[j]));
  if (!chosen_shown(a))
    return;   /* fitted after the study: the heading says "updating" */
  for (int i = 0; i < a->lay.effects_rows && i < RC_N_FACTORS; ++i) {
    const int f = e->rank[RC_TUI_CHOSEN][i];
    const bool sig = e->significant[RC_TUI_CHOSEN][f];
    char effect[32];
    snprintf(effect, sizeof effect, "%+.5g", e->effect[RC_TUI_CHOSEN][f]);
    rc_tui_putf(r->y + 2 + i, r->x, r->w, (sig ? A_BOLD : A_NORMAL) | old, "%s%-4s %-11s t %+.1f",
                sig ? "*" : " ", rc_factor_table[f].name, effect, e->t[RC_TUI_CHOSEN][f]);
  }
}

static bool seat_and_rail(int response)
{
  return response == RC_RESP_SEAT || response == RC_RESP_RAIL;
}

void rc_tui_draw_effects(app *a)
{
  const rc_tui_rect *r = &a->lay.effects;
  const rc_tui_effects *e = &a->model->effects;
  const bool updating = e->stale || (!seat_and_rail(a->st.effects_response) && !chosen_shown(a));
  char pct[16];
  rc_tui_fmt_value(100 * a->st.range, pct, sizeof pct);
  rc_tui_putf(r->y, r->x, r->w, a->attrs[ROLE_HEADER], "Main effects %s%s%%  %s",
       a->style.utf8 ? "\u00b1" : "+-", pct, updating ? "updating" : "*: p<0.05");
  if (!e->valid) {
    rc_tui_put(r->y + 1, r->x, r->w, a->attrs[ROLE_ERROR], a->ride_ok ? e->error : "");
    return;
  }
  const attr_t old = e->stale ? A_DIM : A_NORMAL;   /* never stale numbers unmarked */
  if (seat_and_rail(a->st.effects_response))
    draw_seat_rail(a, r, old);
  else
    draw_chosen(a, r, old);
}

/* The selected factor's own effect, whatever its rank: "seat +0.0421 t 5.1
 * significant, rail -0.0012 t 0.3 not significant", the chosen response first when
 * there is one; "" when there is none yet. */
void rc_tui_factor_effect(const app *a, int f, char *buf, size_t size)
{
  const rc_tui_effects *e = &a->model->effects;
  buf[0] = '\0';
  if (!e->valid || f < 0 || f >= RC_N_FACTORS)
    return;
  static const char *const names[RC_TUI_N_RESP] = {"seat", "rail"};
  size_t n = 0;
  if (chosen_shown(a))
    n += (size_t)snprintf(buf, size, "%s %+.5g t %.1f %s, ", rc_response_names[e->chosen],
                          e->effect[RC_TUI_CHOSEN][f], e->t[RC_TUI_CHOSEN][f],
                          e->significant[RC_TUI_CHOSEN][f] ? "significant" : "not significant");
  for (int r = 0; r < RC_TUI_N_RESP && n < size; ++r)
    n += (size_t)snprintf(buf + n, size - n, "%s%s %+.4f t %.1f %s", r ? ", " : "", names[r],
                          e->effect[r][f], e->t[r][f],
                          e->significant[r][f] ? "significant" : "not significant");
  if (e->stale && n < size)
    snprintf(buf + n, size - n, " (updating)");
}

/* Tab in the response prompt: complete over the response table's names. */
static void complete_response(app *a, rc_tui_line *line)
{
  char common[RC_TUI_LINE_MAX];
  if (rc_tui_complete_word(rc_response_names, RC_N_RESPONSES, line->text, common, sizeof common,
                           a->prompt_hint, sizeof a->prompt_hint))
    rc_tui_line_set(line, common);
  else
    snprintf(a->prompt_hint, sizeof a->prompt_hint, "Tab: no response starts with '%s'",
             line->text);
}

/* "one of seat, rail, ...": the response table's names, for a refusal. */
static void response_list(char *buf, size_t size)
{
  size_t n = (size_t)snprintf(buf, size, "one of");
  for (int j = 0; j < RC_N_RESPONSES && n < size; ++j)
    n += (size_t)snprintf(buf + n, size - n, "%s %s", j ? "," : "", rc_response_names[j]);
}

/* E: the response the main effects rank, typed with Tab completion; seat or rail
 * (or an empty line) shows the two of them. The study's runs have every response,
 * so a new one is only fitted, not run. */
next_step rc_tui_act_effects_response(app *a)
{
  char text[RC_TUI_LINE_MAX];
  if (!rc_tui_prompt_with(a, "main effects on (Tab completes): ",
                          rc_response_names[a->st.effects_response], complete_response, text,
                          sizeof text))
    return NEXT_REDRAW;
  const char *name = text + strspn(text, " ");
  for (char *end = text + strlen(text); end > name && end[-1] == ' ';)
    *--end = '\0';
  const int j = name[0] ? rc_response_lookup(name) : RC_RESP_SEAT;
  if (j < 0) {
    char list[1024];
    response_list(list, sizeof list);
    rc_tui_tell(a, true, "%s: no such response; %s", name, list);
    return NEXT_REDRAW;
  }
  a->st.effects_response = j;
  rc_tui_fit_chosen(a->model, &a->st);
  if (seat_and_rail(j))
    rc_tui_tell(a, false, "main effects on seat and rail");
  else
    rc_tui_tell(a, false, "main effects on %s (%s, in %s); E seat goes back",
                rc_response_names[j], rc_response_words[j], rc_response_units[j]);
  const bool modes = a->show_modes;   /* the panel is shown: not the modes, nor another */
  a->panel = RC_TUI_PANEL_EFFECTS;
  a->show_modes = false;
  if (modes)
    rc_tui_relayout(a);
  return modes ? NEXT_RECOMPUTE : NEXT_REDRAW;
}
