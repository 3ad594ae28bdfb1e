/* The files the workbench writes and reads back: the parameter file with its
 * conditions comment, the scenario (baseline, view, row, effects' response) on top,
 * and the options that give `ridecomfort eval` the same conditions. Pure text, no
 * I/O, so tests check them without a terminal. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "doe.h"
#include "tui.h"

/* ------------------------------------------------------- parameter files */

#define CONDITIONS_TAG "# ridecomfort-workbench:"

void rc_tui_fmt_options(const rc_conditions *c, char *buf, size_t size)
{
  char speed[32], road[48], w[48] = "", f1[32], f2[32];
  rc_tui_fmt_exact(c->speed_kmh, speed, sizeof speed);
  const char k = rc_road_class_of(c->gd0);
  if (k && rc_road_class_gd0(k) == c->gd0) {
    snprintf(road, sizeof road, "--road %c", k);
  } else {
    char g[32];
    rc_tui_fmt_exact(c->gd0, g, sizeof g);
    snprintf(road, sizeof road, "--gd0 %s", g);
  }
  if (c->waviness != 2) {
    char ws[32];
    rc_tui_fmt_exact(c->waviness, ws, sizeof ws);
    snprintf(w, sizeof w, " --waviness %s", ws);
  }
  rc_tui_fmt_exact(c->f1, f1, sizeof f1);
  rc_tui_fmt_exact(c->f2, f2, sizeof f2);
  char coh[48] = "";
  if (c->coherence_model == RC_COHERENCE_CONSTANT) {
    char x[32];
    rc_tui_fmt_coherence(c, x, sizeof x);
    snprintf(coh, sizeof coh, " --coherence %s", x);
  }
  snprintf(buf, size, "--speed %s %s%s%s --weighting %s --band %s:%s", speed, road, w, coh,
           rc_weighting_names[c->weighting], f1, f2);
}

void rc_tui_fmt_coherence(const rc_conditions *c, char *buf, size_t size)
{
  if (c->coherence_model == RC_COHERENCE_CONSTANT)
    rc_tui_fmt_exact(c->coherence, buf, size);
  else
    snprintf(buf, size, "paper");
}

/* " speed_kmh=... f2=... coherence=...": the conditions as a comment's key=value pairs. */
static size_t put_conditions(const rc_conditions *c, char *out, size_t cap)
{
  char speed[32], gd0[32], wav[32], f1[32], f2[32], coh[32];
  rc_tui_fmt_exact(c->speed_kmh, speed, sizeof speed);
  rc_tui_fmt_exact(c->gd0, gd0, sizeof gd0);
  rc_tui_fmt_exact(c->waviness, wav, sizeof wav);
  rc_tui_fmt_exact(c->f1, f1, sizeof f1);
  rc_tui_fmt_exact(c->f2, f2, sizeof f2);
  rc_tui_fmt_coherence(c, coh, sizeof coh);
  return (size_t)snprintf(out, cap,
                          " speed_kmh=%s gd0=%s waviness=%s weighting=%s f1=%s f2=%s coherence=%s",
                          speed, gd0, wav, rc_weighting_names[c->weighting], f1, f2, coh);
}

char *rc_tui_file_text(const rc_tui_point *p, const char *origin)
{
  static const char *const section[] = {"masses and inertias", "stiffness", "damping",
                                        "geometry"};
  const size_t cap = 8192;
  char *out = malloc(cap);
  if (!out)
    return NULL;
  char opts[256];
  rc_tui_fmt_options(&p->cond, opts, sizeof opts);
  size_t n = (size_t)snprintf(
      out, cap,
      "# ridecomfort parameter file, written by the workbench%s%s.\n"
      "# SI units (ridecomfort-params(5)). The ride on the screen when it was saved:\n"
      "#   ridecomfort eval -p FILE %s\n" CONDITIONS_TAG,
      origin && *origin ? " from " : "", origin && *origin ? origin : "", opts);
  n += put_conditions(&p->cond, out + n, cap - n);
  if (n < cap)
    out[n++] = '\n';
  if (p->name[0] && n < cap) {   /* the vehicle's name, as the file gave it (issue 15) */
    char v[RC_NAME_MAX * 2 + 3];
    rc_params_name_value(p->name, v);
    n += (size_t)snprintf(out + n, cap - n, "\nname = %s\n", v);
  }
  int last = -1;
  for (size_t i = 0; i < RC_N_PARAMS && n < cap; ++i) {
    const int sec = rc_tui_view_section(RC_TUI_VIEW_ALL, i);
    if (sec != last)
      n += (size_t)snprintf(out + n, cap - n, "\n# %s\n", section[sec]);
    last = sec;
    char v[32];
    rc_tui_fmt_exact(rc_params_get(&p->params, i), v, sizeof v);
    if (n < cap)
      n += (size_t)snprintf(out + n, cap - n, "%-4s = %s\n", rc_param_table[i].name, v);
  }
  /* the triangle's limits (ridecomfort-params(5)), which eval -p reads too */
  if (n < cap)
    n += (size_t)snprintf(out + n, cap - n, "\n# limits of working space and road holding\n");
  rc_limits limits = p->limits;
  for (size_t i = 0; i < RC_N_LIMITS && n < cap; ++i) {
    char v[32];
    rc_tui_fmt_exact(*rc_limits_at(&limits, i), v, sizeof v);
    n += (size_t)snprintf(out + n, cap - n, "%s = %s\n", rc_limit_table[i].name, v);
  }
  if (n >= cap) {   /* cannot happen with 60 short lines; never write a cut file */
    free(out);
    return NULL;
  }
  return out;
}

/* The key=value pairs of the first line that starts with tag; false when none. */
typedef struct {
  char key[32], val[64];
} tag_pair;

static size_t tag_pairs(const char *text, const char *tag, tag_pair *pairs, size_t max)
{
  const char *line = text;
  while ((line = strstr(line, tag)) && line != text && line[-1] != '\n')
    line += strlen(tag);
  if (!line)
    return 0;
  const char *p = line + strlen(tag);
  size_t n = 0;
  while (*p && *p != '\n' && n < max) {
    while (*p == ' ')
      ++p;
    size_t k = 0, v = 0;
    tag_pair *t = &pairs[n];
    while (*p && *p != '=' && *p != ' ' && *p != '\n' && k + 1 < sizeof t->key)
      t->key[k++] = *p++;
    t->key[k] = '\0';
    if (*p != '=')
      break;
    ++p;
    while (*p && *p != ' ' && *p != '\n' && v + 1 < sizeof t->val)
      t->val[v++] = *p++;
    t->val[v] = '\0';
    ++n;
  }
  return n;
}

/* Conditions from pairs; false unless all six are there and valid. */
static bool pairs_conditions(const tag_pair *pairs, size_t n, rc_conditions *c)
{
  rc_conditions r = *c;
  int seen = 0;
  for (size_t i = 0; i < n; ++i) {
    const char *key = pairs[i].key, *val = pairs[i].val;
    double x;
    if (!strcmp(key, "coherence")) {   /* optional: files before it are the paper's */
      if (!strcmp(val, "paper")) {
        r.coherence_model = RC_COHERENCE_PAPER, r.coherence = 0;
      } else if (rc_parse_double(val, &x) == RC_OK && x >= 0 && x <= 1) {
        r.coherence_model = RC_COHERENCE_CONSTANT, r.coherence = x;
      } else {
        return false;
      }
      continue;
    }
    if (!strcmp(key, "weighting")) {
      const int w = rc_weighting_lookup(val);
      if (w < 0)
        return false;
      r.weighting = (rc_weighting)w;
      seen |= 1;
      continue;
    }
    static const char *const names[] = {"speed_kmh", "gd0", "waviness", "f1", "f2"};
    double *const at[] = {&r.speed_kmh, &r.gd0, &r.waviness, &r.f1, &r.f2};
    for (int j = 0; j < 5; ++j)
      if (!strcmp(key, names[j])) {
        if (rc_parse_double(val, &x) != RC_OK)
          return false;
        *at[j] = x;
        seen |= 2 << j;
      }
  }
  if (seen != 63 || rc_conditions_check(&r) != RC_OK)
    return false;
  *c = r;
  return true;
}

#define N_PAIRS (RC_N_PARAMS + 16)

bool rc_tui_file_conditions(const char *text, rc_conditions *c)
{
  tag_pair pairs[N_PAIRS];
  const size_t n = tag_pairs(text, CONDITIONS_TAG, pairs, N_PAIRS);
  return n && pairs_conditions(pairs, n, c);
}

#define BASELINE_TAG "# ridecomfort-workbench-baseline:"
#define VIEW_TAG "# ridecomfort-workbench-view:"


char *rc_tui_scenario_text(const rc_tui_state *s, const char *origin)
{
  char *body = rc_tui_file_text(&s->now, origin);
  if (!body)
    return NULL;
  const size_t cap = strlen(body) + 4096;
  char *out = malloc(cap);
  if (!out) {
    free(body);
    return NULL;
  }
  /* the baseline: its conditions and each parameter where it differs from the file's */
  size_t n = (size_t)snprintf(out, cap, "%s\n# the workbench's baseline and view, read back by "
                              "ridecomfort tui -p FILE\n" BASELINE_TAG, body);
  free(body);
  n += put_conditions(&s->base.cond, out + n, cap - n);
  for (size_t i = 0; i < RC_N_PARAMS && n < cap; ++i) {
    const double b = rc_params_get(&s->base.params, i);
    if (b == rc_params_get(&s->now.params, i))
      continue;
    char v[32];
    rc_tui_fmt_exact(b, v, sizeof v);
    n += (size_t)snprintf(out + n, cap - n, " %s=%s", rc_param_table[i].name, v);
  }
  if (n < cap)
    n += (size_t)snprintf(out + n, cap - n, "\n" VIEW_TAG " view=%s row=%zu",
                          s->view == RC_TUI_VIEW_ALL ? "all" : "design", s->cursor[s->view]);
  /* the main effects' response, when it is not the default seat and rail */
  const int j = s->effects_response;
  if (n < cap && j > 0 && j < RC_N_RESPONSES)
    n += (size_t)snprintf(out + n, cap - n, " effects=%s", rc_response_names[j]);
  if (n < cap)
    n += (size_t)snprintf(out + n, cap - n, "\n");
  if (n >= cap) {
    free(out);
    return NULL;
  }
  return out;
}

bool rc_tui_file_scenario(const char *text, rc_tui_state *s)
{
  tag_pair pairs[N_PAIRS];
  bool any = false;
  size_t n = tag_pairs(text, BASELINE_TAG, pairs, N_PAIRS);
  rc_tui_point base = s->now;
  if (n && pairs_conditions(pairs, n, &base.cond)) {
    bool ok = true;
    for (size_t i = 0; i < n && ok; ++i) {
      const int k = rc_params_lookup(pairs[i].key);
      double v;
      if (k < 0)
        continue;   /* a condition */
      ok = rc_parse_double(pairs[i].val, &v) == RC_OK &&
           rc_params_check_value((size_t)k, v) == RC_OK;
      if (ok)
        *rc_params_at(&base.params, (size_t)k) = v;
    }
    if (ok) {
      s->base = base;
      any = true;
    }
  }
  n = tag_pairs(text, VIEW_TAG, pairs, N_PAIRS);
  rc_tui_view view = s->view;
  for (size_t i = 0; i < n; ++i) {
    if (!strcmp(pairs[i].key, "view"))
      view = !strcmp(pairs[i].val, "all") ? RC_TUI_VIEW_ALL : RC_TUI_VIEW_DESIGN;
    const int j = !strcmp(pairs[i].key, "effects") ? rc_response_lookup(pairs[i].val) : -1;
    if (j >= 0) {
      s->effects_response = j;
      any = true;
    }
  }
  for (size_t i = 0; i < n; ++i)
    if (!strcmp(pairs[i].key, "row")) {
      char *end;
      const unsigned long r = strtoul(pairs[i].val, &end, 10);
      if (!*end && r < rc_tui_view_rows(view)) {
        s->view = view;
        s->cursor[view] = r;
        any = true;
      }
    }
  return any;
}

