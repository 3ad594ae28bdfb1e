/* The workbench's rows: the design view (13 factors, then the conditions) and the
 * all-parameters view, each row's name, unit, meaning, value, change and level,
 * and the text its editor starts with. No I/O, no curses. */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "tui.h"

/* ------------------------------------------------------------------ rows */

size_t rc_tui_view_rows(rc_tui_view view)
{
  return view == RC_TUI_VIEW_DESIGN ? RC_TUI_DESIGN_ROWS : RC_TUI_ALL_ROWS;
}

rc_tui_row rc_tui_view_row(rc_tui_view view, size_t i)
{
  if (view == RC_TUI_VIEW_ALL)
    return (rc_tui_row){RC_TUI_ROW_PARAM, (int)i};
  if (i < RC_N_FACTORS)
    return (rc_tui_row){RC_TUI_ROW_FACTOR, (int)i};
  static const rc_tui_row_kind tail[] = {RC_TUI_ROW_SPEED, RC_TUI_ROW_ROAD, RC_TUI_ROW_COHERENCE,
                                         RC_TUI_ROW_WEIGHTING, RC_TUI_ROW_BAND};
  return (rc_tui_row){tail[i - RC_N_FACTORS], 0};
}

int rc_tui_view_section(rc_tui_view view, size_t i)
{
  if (view == RC_TUI_VIEW_ALL) {
    /* spec 2's groups, which the table's order follows */
    switch (rc_param_table[i].name[0]) {
    case 'm': case 'I': return 0;
    case 'k': return 1;
    case 'c': return 2;
    default: return 3;
    }
  }
  if (i >= RC_N_FACTORS)
    return 4;   /* running conditions */
  if (i < RC_FACTOR_K_E)
    return 0;   /* tyres and suspension */
  if (i < RC_FACTOR_K_D)
    return 1;   /* engine mounts */
  if (i < RC_FACTOR_L_D)
    return 2;   /* seat */
  return 3;     /* positions */
}

/* The condition rows' name, meaning and unit (the others' come from the tables). */
static const struct {
  const char *name, *meaning, *unit;
} condition_rows[] = {
    [RC_TUI_ROW_SPEED] = {"speed", "vehicle speed", "km/h"},
    [RC_TUI_ROW_ROAD] = {"road", "road (G_d per cycle/m)", "m^3"},
    [RC_TUI_ROW_COHERENCE] = {"coh", "left-right coherence", ""},
    [RC_TUI_ROW_WEIGHTING] = {"weight", "frequency weighting", ""},
    [RC_TUI_ROW_BAND] = {"band", "r.m.s. band", "Hz"},
};

const char *rc_tui_row_name(rc_tui_row row)
{
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR: return rc_factor_table[row.index].name;
  case RC_TUI_ROW_PARAM: return rc_param_table[row.index].name;
  default: return condition_rows[row.kind].name;
  }
}

const char *rc_tui_row_meaning(rc_tui_row row)
{
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR: return rc_factor_table[row.index].description;
  case RC_TUI_ROW_PARAM: return rc_param_table[row.index].description;
  default: return condition_rows[row.kind].meaning;
  }
}

/* The unit of a factor is its parameters' (one group never mixes units). */
const char *rc_tui_row_unit(rc_tui_row row)
{
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
    for (size_t i = 0; i < RC_N_PARAMS; ++i)
      if ((int)rc_param_table[i].factor == row.index)
        return rc_param_table[i].unit;
    return "";
  case RC_TUI_ROW_PARAM: return rc_param_table[row.index].unit;
  default: return condition_rows[row.kind].unit;
  }
}

bool rc_tui_row_has_param(rc_tui_row row, size_t param)
{
  if (row.kind == RC_TUI_ROW_PARAM)
    return (int)param == row.index;
  return row.kind == RC_TUI_ROW_FACTOR && (int)rc_param_table[param].factor == row.index;
}

static bool has_params(rc_tui_row row)
{
  return row.kind == RC_TUI_ROW_FACTOR || row.kind == RC_TUI_ROW_PARAM;
}

double rc_tui_row_value(const rc_tui_point *p, rc_tui_row row)
{
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
  case RC_TUI_ROW_PARAM: {
    double sum = 0;
    size_t n = 0;
    for (size_t i = 0; i < RC_N_PARAMS; ++i)
      if (rc_tui_row_has_param(row, i))
        sum += rc_params_get(&p->params, i), ++n;
    return n ? sum / n : NAN;
  }
  case RC_TUI_ROW_SPEED: return p->cond.speed_kmh;
  case RC_TUI_ROW_ROAD: return p->cond.gd0;
  case RC_TUI_ROW_COHERENCE:
    return p->cond.coherence_model == RC_COHERENCE_CONSTANT ? p->cond.coherence : NAN;
  case RC_TUI_ROW_WEIGHTING: return p->cond.weighting;
  case RC_TUI_ROW_BAND: return NAN;
  }
  return NAN;
}

/* Mean over the row's parameters of v / v_base - 1 (the % column); NaN when a
 * baseline value is 0 and a fraction means nothing. */
double rc_tui_row_change(const rc_tui_state *s, rc_tui_row row)
{
  if (row.kind == RC_TUI_ROW_SPEED)
    return s->now.cond.speed_kmh / s->base.cond.speed_kmh - 1;
  if (!has_params(row))
    return NAN;
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    if (rc_tui_row_has_param(row, i)) {
      const double b = rc_params_get(&s->base.params, i);
      if (b == 0)
        return NAN;
      sum += rc_params_get(&s->now.params, i) / b - 1, ++n;
    }
  return n ? sum / n : NAN;
}

/* Spec 7: value = base (1 + range x), so x = change / range. */
double rc_tui_row_level(const rc_tui_state *s, rc_tui_row row)
{
  if (!has_params(row))
    return NAN;
  return rc_tui_row_change(s, row) / s->range;
}

bool rc_tui_row_changed(const rc_tui_state *s, rc_tui_row row)
{
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
  case RC_TUI_ROW_PARAM:
    for (size_t i = 0; i < RC_N_PARAMS; ++i)
      if (rc_tui_row_has_param(row, i) && rc_params_get(&s->now.params, i) != rc_params_get(&s->base.params, i))
        return true;
    return false;
  case RC_TUI_ROW_SPEED: return s->now.cond.speed_kmh != s->base.cond.speed_kmh;
  case RC_TUI_ROW_ROAD:
    return s->now.cond.gd0 != s->base.cond.gd0 || s->now.cond.waviness != s->base.cond.waviness;
  case RC_TUI_ROW_COHERENCE:
    return s->now.cond.coherence_model != s->base.cond.coherence_model ||
           s->now.cond.coherence != s->base.cond.coherence;
  case RC_TUI_ROW_WEIGHTING: return s->now.cond.weighting != s->base.cond.weighting;
  case RC_TUI_ROW_BAND: return s->now.cond.f1 != s->base.cond.f1 || s->now.cond.f2 != s->base.cond.f2;
  }
  return false;
}

void rc_tui_row_edit_text(const rc_tui_state *s, rc_tui_row row, char *buf, size_t size)
{
  const rc_conditions *c = &s->now.cond;
  char a[32], b[32];
  switch (row.kind) {
  case RC_TUI_ROW_FACTOR:
  case RC_TUI_ROW_PARAM:
  case RC_TUI_ROW_SPEED:
    rc_tui_fmt_exact(rc_tui_row_value(&s->now, row), buf, size);
    return;
  case RC_TUI_ROW_ROAD: {
    const char k = rc_road_class_of(c->gd0);
    if (k && rc_road_class_gd0(k) == c->gd0)
      snprintf(buf, size, "%c", k);
    else
      rc_tui_fmt_exact(c->gd0, buf, size);
    return;
  }
  case RC_TUI_ROW_COHERENCE:
    rc_tui_fmt_coherence(c, buf, size);
    return;
  case RC_TUI_ROW_WEIGHTING:
    snprintf(buf, size, "%s", rc_weighting_names[c->weighting]);
    return;
  case RC_TUI_ROW_BAND:
    rc_tui_fmt_exact(c->f1, a, sizeof a);
    rc_tui_fmt_exact(c->f2, b, sizeof b);
    snprintf(buf, size, "%s:%s", a, b);
    return;
  }
}

