/* Workbench text: numbers, table rows, comfort bands, word wrap, the parameter file
 * `s` writes, the screen layout and the PSD raster. Pure functions of their inputs,
 * so tests can check them without a terminal. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "doe.h"
#include "tui.h"

/* --------------------------------------------------------------- numbers */

static void trim_zeros(char *buf)
{
  if (!strchr(buf, '.'))
    return;
  size_t n = strlen(buf);
  while (n && buf[n - 1] == '0')
    buf[--n] = '\0';
  if (n && buf[n - 1] == '.')
    buf[--n] = '\0';
}

void rc_tui_fmt_value(double v, char *buf, size_t size)
{
  if (!isfinite(v)) {
    snprintf(buf, size, "-");
    return;
  }
  const double a = fabs(v);
  if (a == 0) {
    snprintf(buf, size, "0");
  } else if (a >= 1e-4 && a < 1e7) {
    int decimals = 5 - ((int)floor(log10(a)) + 1);
    snprintf(buf, size, "%.*f", decimals > 0 ? decimals : 0, v);
    trim_zeros(buf);
  } else {
    char mant[32];
    snprintf(mant, sizeof mant, "%.4e", v);
    char *e = strchr(mant, 'e');
    const char *exp_text = e ? e + 1 : "";
    if (e)
      *e = '\0';
    trim_zeros(mant);
    snprintf(buf, size, "%se%d", mant, atoi(exp_text));
  }
  if (!strcmp(buf, "-0"))
    snprintf(buf, size, "0");
}

static bool reads_back(const char *text, double v)
{
  return strtod(text, NULL) == v;
}

/* Fewest significant digits that read back exactly, written without an exponent
 * when the number is of everyday size (320000, not 3.2e+05). */
void rc_tui_fmt_exact(double v, char *buf, size_t size)
{
  if (!isfinite(v) || v == 0) {
    snprintf(buf, size, "%.17g", v == 0 ? 0.0 : v);
    return;
  }
  int digits = 1;
  char tmp[64];
  for (; digits < 17; ++digits) {
    snprintf(tmp, sizeof tmp, "%.*g", digits, v);
    if (reads_back(tmp, v))
      break;
  }
  const double a = fabs(v);
  if (a >= 1e-5 && a < 1e15) {
    int decimals = digits - 1 - (int)floor(log10(a));
    snprintf(tmp, sizeof tmp, "%.*f", decimals > 0 ? decimals : 0, v);
    if (reads_back(tmp, v)) {
      trim_zeros(tmp);
      snprintf(buf, size, "%s", tmp);
      return;
    }
  }
  snprintf(buf, size, "%.*g", digits, v);
}

const char *rc_tui_fmt_unit(const rc_tui_style *st, const char *unit)
{
  static const struct {
    const char *ascii, *utf8;
  } units[] = {
      {"m/s^2", "m/s\u00b2"},   {"rad/s^2", "rad/s\u00b2"}, {"kg m^2", "kg m\u00b2"},
      {"m^3", "m\u00b3"},
  };
  if (st && st->utf8)
    for (size_t i = 0; i < sizeof units / sizeof units[0]; ++i)
      if (!strcmp(unit, units[i].ascii))
        return units[i].utf8;
  return unit;
}

/* ------------------------------------------------------------- text fit */

static bool continuation(unsigned char c)
{
  return (c & 0xC0) == 0x80;
}

size_t rc_tui_text_width(const char *s)
{
  size_t n = 0;
  for (; *s; ++s)
    n += !continuation((unsigned char)*s);
  return n;
}

/* Bytes of the first `cols` columns of s. */
static size_t prefix_bytes(const char *s, size_t cols)
{
  size_t i = 0, c = 0;
  while (s[i] && c < cols) {
    ++i, ++c;
    while (s[i] && continuation((unsigned char)s[i]))
      ++i;
  }
  return i;
}

void rc_tui_fit(const char *src, size_t width, char *buf, size_t size)
{
  if (!size)
    return;
  size_t n = prefix_bytes(src, width);
  while (n >= size || (n && continuation((unsigned char)src[n])))
    --n;   /* a buffer too small for the text: cut, but never inside a character */
  memcpy(buf, src, n);
  buf[n] = '\0';
  size_t cols = rc_tui_text_width(buf);
  while (cols < width && n + 1 < size)
    buf[n++] = ' ', ++cols;
  buf[n] = '\0';
}

void rc_tui_fit_ellipsis(const rc_tui_style *st, const char *src, size_t width, bool keep_end,
                         char *buf, size_t size)
{
  const size_t w = rc_tui_text_width(src);
  if (w <= width) {
    rc_tui_fit(src, width, buf, size);
    return;
  }
  const char *mark = st && st->utf8 ? "\u2026" : "...";
  const size_t mw = rc_tui_text_width(mark);
  if (width <= mw) {
    rc_tui_fit(mark, width, buf, size);
    return;
  }
  char tmp[1024];
  if (keep_end) {
    const char *tail = src + prefix_bytes(src, w - (width - mw));
    snprintf(tmp, sizeof tmp, "%s%s", mark, tail);
  } else {
    snprintf(tmp, sizeof tmp, "%.*s%s", (int)prefix_bytes(src, width - mw), src, mark);
  }
  rc_tui_fit(tmp, width, buf, size);
}

/* Fit with a mark that the text was cut. */
static void fit_cut(const rc_tui_style *st, const char *src, size_t width, char *buf, size_t size)
{
  if (rc_tui_text_width(src) <= width || width == 0) {
    rc_tui_fit(src, width, buf, size);
    return;
  }
  /* a parenthesis is a detail: "body (sprung) mass" reads "body mass" first */
  const char *open = strstr(src, " ("), *close = open ? strchr(open, ')') : NULL;
  if (close) {
    char shorter[512];
    snprintf(shorter, sizeof shorter, "%.*s%s", (int)(open - src), src, close + 1);
    if (rc_tui_text_width(shorter) <= width) {
      rc_tui_fit(shorter, width, buf, size);
      return;
    }
  }
  const char *mark = st && st->utf8 ? "\u2026" : "~";
  char tmp[512];
  size_t n = prefix_bytes(src, width - 1);
  while (n && src[n - 1] == ' ')   /* "rear suspension…", not "rear suspension …" */
    --n;
  snprintf(tmp, sizeof tmp, "%.*s%s", (int)n, src, mark);
  rc_tui_fit(tmp, width, buf, size);
}

/* Right-align src in width columns. */
static void rjust(const char *src, size_t width, char *buf, size_t size)
{
  const size_t w = rc_tui_text_width(src);
  if (w >= width) {
    rc_tui_fit(src, width, buf, size);
    return;
  }
  snprintf(buf, size, "%*s%s", (int)(width - w), "", src);
}

size_t rc_tui_wrap(const char *text, size_t width, size_t n_lines, char *lines, size_t line_size)
{
  size_t used = 0;
  const char *p = text;
  while (*p == ' ')
    ++p;
  while (*p && used < n_lines) {
    char *line = lines + used * line_size;
    const size_t avail = rc_tui_text_width(p);
    size_t take = prefix_bytes(p, width);
    if (avail > width) {
      /* break at the last blank inside the width, else cut the word */
      size_t brk = take;
      while (brk > 0 && p[brk] != ' ')
        --brk;
      if (brk > 0)
        take = brk;
    }
    const bool last = used + 1 == n_lines;
    const char *rest = p + take;
    while (*rest == ' ')
      ++rest;
    if (last && *rest) {
      /* no more lines: end with "..." inside the width */
      size_t keep = prefix_bytes(p, width > 3 ? width - 3 : 0);
      while (keep > 0 && p[keep - 1] == ' ')
        --keep;
      snprintf(line, line_size, "%.*s...", (int)keep, p);
    } else {
      snprintf(line, line_size, "%.*s", (int)take, p);
    }
    ++used;
    p = rest;
  }
  return used;
}

/* ------------------------------------------------------------- comfort */

void rc_tui_fmt_comfort(double a_rms, size_t width, char *buf, size_t size)
{
  const unsigned bands = rc_comfort_bands(a_rms);
  char full[256] = "", shortened[256] = "";
  int k_last = -1;
  for (int k = 0; k < RC_N_COMFORT; ++k)
    if (bands & (1u << k))
      k_last = k;
  for (int k = 0; k < RC_N_COMFORT; ++k) {
    if (!(bands & (1u << k)))
      continue;
    const char *name = rc_comfort_names[k];
    const char *sep = full[0] ? " / " : "";
    strncat(full, sep, sizeof full - strlen(full) - 1);
    strncat(full, name, sizeof full - strlen(full) - 1);
    /* "a little/fairly uncomfortable": the shared word once, at the end */
    char word[64];
    snprintf(word, sizeof word, "%s", name);
    const char *tail = " uncomfortable";
    const size_t nw = strlen(word), nt = strlen(tail);
    if (k != k_last && nw > nt && !strcmp(word + nw - nt, tail))
      word[nw - nt] = '\0';
    strncat(shortened, full[0] && shortened[0] ? "/" : "", sizeof shortened - strlen(shortened) - 1);
    strncat(shortened, word, sizeof shortened - strlen(shortened) - 1);
  }
  const char *pick = rc_tui_text_width(full) <= width ? full : shortened;
  snprintf(buf, size, "%s", pick);
  if (rc_tui_text_width(buf) > width) {
    char tmp[256];
    snprintf(tmp, sizeof tmp, "%s", buf);
    rc_tui_fit(tmp, width, buf, size);
  }
}

/* ------------------------------------------------------------ table rows */

/* Column widths of a row: name, meaning (what is left), value, unit, change, level. */
enum { W_NAME = 4, W_VALUE = 7, W_UNIT = 5, W_CHANGE = 6, W_LEVEL = 5 };
#define W_FIXED (W_NAME + 1 + 1 + W_VALUE + 1 + W_UNIT + 1 + W_CHANGE + 1 + W_LEVEL)

static void fmt_change(double f, char *buf, size_t size)
{
  if (!isfinite(f)) {
    buf[0] = '\0';
    return;
  }
  const double pct = 100 * f;
  if (fabs(pct) < 0.05)
    snprintf(buf, size, "0.0%%");
  else if (fabs(pct) < 99.95)
    snprintf(buf, size, "%+.1f%%", pct);
  else
    snprintf(buf, size, "%+.0f%%", pct);
}

static void fmt_level(double x, char *buf, size_t size)
{
  if (!isfinite(x))
    buf[0] = '\0';
  else if (fabs(x) < 0.005)
    snprintf(buf, size, "0.00");
  else if (fabs(x) < 9.995)
    snprintf(buf, size, "%+.2f", x);
  else
    snprintf(buf, size, "%+.0f", x);
}

static const char *weighting_text(rc_weighting w)
{
  switch (w) {
  case RC_WEIGHT_WB: return "Wb (BS 6841)";
  case RC_WEIGHT_WK: return "Wk (ISO 2631-1 z)";
  case RC_WEIGHT_WD: return "Wd (ISO 2631-1 x,y)";
  default: return "none (unweighted)";
  }
}

/* The value field of a condition row, spanning value, unit, change and level. */
static void fmt_condition(const rc_tui_state *s, const rc_tui_style *st, rc_tui_row row,
                          char *buf, size_t size)
{
  const rc_conditions *c = &s->now.cond;
  char a[32], b[32];
  switch (row.kind) {
  case RC_TUI_ROW_ROAD: {
    const char k = rc_road_class_of(c->gd0);
    rc_tui_fmt_value(c->gd0 / 1e-6, a, sizeof a);
    int n = snprintf(buf, size, "%s  %se-6 %s", k ? (char[]){k, 0} : "custom", a,
                     rc_tui_fmt_unit(st, "m^3"));
    if (c->waviness != 2 && n > 0 && (size_t)n < size) {
      rc_tui_fmt_value(c->waviness, b, sizeof b);
      snprintf(buf + n, size - (size_t)n, " w %s", b);
    }
    return;
  }
  case RC_TUI_ROW_COHERENCE:
    if (c->coherence_model == RC_COHERENCE_CONSTANT) {
      rc_tui_fmt_value(c->coherence, a, sizeof a);
      snprintf(buf, size, "%s (constant)", a);
    } else {
      snprintf(buf, size, "paper (eq. 14)");
    }
    return;
  case RC_TUI_ROW_WEIGHTING:
    snprintf(buf, size, "%s", weighting_text(c->weighting));
    return;
  case RC_TUI_ROW_BAND:
    rc_tui_fmt_value(c->f1, a, sizeof a);
    rc_tui_fmt_value(c->f2, b, sizeof b);
    snprintf(buf, size, "%s-%s Hz", a, b);
    return;
  default:
    buf[0] = '\0';
  }
}

void rc_tui_fmt_row(const rc_tui_state *s, const rc_tui_style *st, rc_tui_row row, size_t width,
                    char *buf, size_t size)
{
  const size_t meaning_w = width > W_FIXED ? width - W_FIXED : 0;
  char f_name[64], f_mean[512], f_val[64], f_unit[64], f_chg[32], f_lvl[32], t[128];
  const bool condition = row.kind == RC_TUI_ROW_ROAD || row.kind == RC_TUI_ROW_COHERENCE ||
                         row.kind == RC_TUI_ROW_WEIGHTING || row.kind == RC_TUI_ROW_BAND;
  if (condition) {
    /* name and meaning as one field, then the value across the number columns */
    fit_cut(st, rc_tui_row_meaning(row), W_NAME + 1 + meaning_w, f_mean, sizeof f_mean);
    fmt_condition(s, st, row, t, sizeof t);
    fit_cut(st, t, W_VALUE + 1 + W_UNIT + 1 + W_CHANGE + 1 + W_LEVEL, f_val, sizeof f_val);
    snprintf(buf, size, "%s %s", f_mean, f_val);
    return;
  }
  if (row.kind == RC_TUI_ROW_SPEED) {
    fit_cut(st, rc_tui_row_meaning(row), W_NAME + 1 + meaning_w, f_mean, sizeof f_mean);
    f_name[0] = '\0';
  } else {
    rc_tui_fit(rc_tui_row_name(row), W_NAME, f_name, sizeof f_name);
    fit_cut(st, rc_tui_row_meaning(row), meaning_w, f_mean, sizeof f_mean);
  }
  rc_tui_fmt_value(rc_tui_row_value(&s->now, row), t, sizeof t);
  rjust(t, W_VALUE, f_val, sizeof f_val);
  rc_tui_fit(rc_tui_fmt_unit(st, rc_tui_row_unit(row)), W_UNIT, f_unit, sizeof f_unit);
  fmt_change(rc_tui_row_change(s, row), t, sizeof t);
  rjust(t, W_CHANGE, f_chg, sizeof f_chg);
  fmt_level(rc_tui_row_level(s, row), t, sizeof t);
  rjust(t, W_LEVEL, f_lvl, sizeof f_lvl);
  if (row.kind == RC_TUI_ROW_SPEED)
    snprintf(buf, size, "%s %s %s %s %s", f_mean, f_val, f_unit, f_chg, f_lvl);
  else
    snprintf(buf, size, "%s %s %s %s %s %s", f_name, f_mean, f_val, f_unit, f_chg, f_lvl);
}

void rc_tui_fmt_row_header(const char *label, size_t width, char *buf, size_t size)
{
  const size_t meaning_w = width > W_FIXED ? width - W_FIXED : 0;
  char first[256], val[32], chg[32], lvl[32], unit[32];
  rc_tui_fit(label, W_NAME + 1 + meaning_w, first, sizeof first);
  rjust("value", W_VALUE, val, sizeof val);
  rc_tui_fit("", W_UNIT, unit, sizeof unit);
  rjust("change", W_CHANGE, chg, sizeof chg);
  rjust("level", W_LEVEL, lvl, sizeof lvl);
  snprintf(buf, size, "%s %s %s %s %s", first, val, unit, chg, lvl);
}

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

/* ----------------------------------------------------------- differences */

static void add_line(char *lines, size_t max, size_t line_size, size_t n, const char *text)
{
  if (n < max)
    snprintf(lines + n * line_size, line_size, "%s", text);
}

size_t rc_tui_differences(const rc_tui_state *s, const rc_tui_style *st, char *lines,
                          size_t max, size_t line_size)
{
  size_t n = 0;
  char buf[256], a[32], b[32], chg[32];
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    const double vb = rc_params_get(&s->base.params, i), vn = rc_params_get(&s->now.params, i);
    if (vb == vn)
      continue;
    rc_tui_fmt_exact(vb, a, sizeof a);
    rc_tui_fmt_exact(vn, b, sizeof b);
    fmt_change(vb != 0 ? vn / vb - 1 : NAN, chg, sizeof chg);
    snprintf(buf, sizeof buf, "%-5s %12s -> %-12s %-8s %7s  %s", rc_param_table[i].name, a, b,
             rc_tui_fmt_unit(st, rc_param_table[i].unit), chg, rc_param_table[i].description);
    add_line(lines, max, line_size, n++, buf);
  }
  static const rc_tui_row_kind conds[] = {RC_TUI_ROW_SPEED, RC_TUI_ROW_ROAD, RC_TUI_ROW_COHERENCE,
                                          RC_TUI_ROW_WEIGHTING, RC_TUI_ROW_BAND};
  rc_tui_state base_only = *s;
  base_only.now = s->base;
  for (size_t k = 0; k < sizeof conds / sizeof conds[0]; ++k) {
    const rc_tui_row row = {conds[k], 0};
    if (!rc_tui_row_changed(s, row))
      continue;
    rc_tui_row_edit_text(&base_only, row, a, sizeof a);
    rc_tui_row_edit_text(s, row, b, sizeof b);
    snprintf(buf, sizeof buf, "%-5s %12s -> %-12s %-8s %7s  %s", rc_tui_row_name(row), a, b,
             rc_tui_fmt_unit(st, rc_tui_row_unit(row)), "", rc_tui_row_meaning(row));
    add_line(lines, max, line_size, n++, buf);
  }
  return n;
}

/* ---------------------------------------------------------------- layout */

/* 80 x 24: the design table (49 columns: 32 of numbers, 17 of meaning) on the left
 * with the effects summary under it; ride, main effects and PSD on the right (30
 * columns). Wider screens give the meanings their full length first (36), then the
 * right side the rest; taller screens give the PSD and the ranking more rows. */
enum { LEFT_MIN = 49, LEFT_MAX = W_FIXED + 36, RIGHT_MIN = 30, RIDE_H = 8, RIDE_H_MODES = 5 };

void rc_tui_layout_compute(int lines, int cols, bool show_modes, rc_tui_layout *l)
{
  memset(l, 0, sizeof *l);
  if (lines < RC_TUI_MIN_LINES || cols < RC_TUI_MIN_COLS) {
    l->too_small = true;
    return;
  }
  const int body_y = 1, body_h = lines - 3;
  l->title = (rc_tui_rect){0, 0, 1, cols};
  l->status = (rc_tui_rect){lines - 2, 0, 1, cols};
  l->keys = (rc_tui_rect){lines - 1, 0, 1, cols};

  int left_w = cols - 1 - RIGHT_MIN;
  if (left_w > LEFT_MAX)
    left_w = LEFT_MAX;
  if (left_w < LEFT_MIN)
    left_w = LEFT_MIN;
  const int right_x = left_w + 1, right_w = cols - right_x;

  int summary_h = body_h - (RC_TUI_DESIGN_ROWS + 1);
  summary_h = summary_h < 2 ? 2 : summary_h > 6 ? 6 : summary_h;
  l->table = (rc_tui_rect){body_y, 0, body_h - summary_h, left_w};
  l->summary = (rc_tui_rect){body_y + body_h - summary_h, 0, summary_h, left_w};

  const int ride_h = show_modes ? RIDE_H_MODES : RIDE_H;
  l->ride = (rc_tui_rect){body_y, right_x, ride_h, right_w};
  const int rest_y = body_y + ride_h, rest_h = body_h - ride_h;
  if (show_modes) {
    l->modes = (rc_tui_rect){rest_y, right_x, rest_h, right_w};
    return;
  }
  int eff_h = rest_h - 7 - (rest_h - 13) / 2;
  const int eff_max = 2 + RC_N_FACTORS;
  eff_h = eff_h < 6 ? 6 : eff_h > eff_max ? eff_max : eff_h;
  l->effects = (rc_tui_rect){rest_y, right_x, eff_h, right_w};
  l->effects_rows = eff_h - 2;
  l->psd = (rc_tui_rect){rest_y + eff_h, right_x, rest_h - eff_h, right_w};
  l->both_psd = right_w >= 2 * 36 + 1;
}

bool rc_tui_rect_inside(const rc_tui_rect *r, int lines, int cols)
{
  return r->y >= 0 && r->x >= 0 && r->h >= 0 && r->w >= 0 && r->y + r->h <= lines &&
         r->x + r->w <= cols;
}

bool rc_tui_rect_overlap(const rc_tui_rect *a, const rc_tui_rect *b)
{
  if (!a->h || !a->w || !b->h || !b->w)
    return false;
  return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

/* ------------------------------------------------------------ PSD raster */

/* Braille dot bits (Unicode's numbering): column dx 0..1, row dy 0..3. */
static unsigned char dot_bit(int dx, int dy)
{
  static const unsigned char bits[2][4] = {{0x01, 0x02, 0x04, 0x40}, {0x08, 0x10, 0x20, 0x80}};
  return bits[dx][dy];
}

/* log10 of the samples interpolated linearly in log f, log PSD at frequency f. */
static double sample_log(const double *f, const double *v, size_t n, double at)
{
  if (at <= f[0])
    return v[0] > 0 ? log10(v[0]) : -INFINITY;
  size_t hi = 1;
  while (hi < n - 1 && f[hi] < at)
    ++hi;
  const double a = v[hi - 1] > 0 ? log10(v[hi - 1]) : -INFINITY;
  const double b = v[hi] > 0 ? log10(v[hi]) : -INFINITY;
  if (at >= f[hi])
    return b;
  const double t = (log(at) - log(f[hi - 1])) / (log(f[hi]) - log(f[hi - 1]));
  return a + t * (b - a);
}

/* Dots from row `from` to row `to` of dot column c. */
static void fill_span(rc_tui_plot *pl, unsigned char *cells, int c, int from, int to)
{
  for (int r = from; r <= to; ++r)
    cells[(r / 4) * pl->w + c / 2] |= dot_bit(c % 2, r % 4);
}

static void draw_curve(rc_tui_plot *pl, unsigned char *cells, const double *f, const double *v,
                       size_t n)
{
  const int dots_w = 2 * pl->w, dots_h = 4 * pl->h;
  int prev = -1;
  for (int c = 0; c < dots_w; ++c) {
    const double at = pl->f1 * pow(pl->f2 / pl->f1, (c + 0.5) / dots_w);
    const double y = sample_log(f, v, n, at);
    int row = (int)floor((pl->top - y) / pl->decades * dots_h);
    if (!isfinite(y) || row >= dots_h) {
      prev = -1;   /* below the axis: leave a gap rather than a false floor */
      continue;
    }
    if (row < 0)
      row = 0;
    /* join to the previous column so steep flanks stay continuous */
    int from = row, to = row;
    if (prev >= 0) {
      if (prev < row)
        from = prev + 1;
      else if (prev > row)
        to = prev - 1;
    }
    fill_span(pl, cells, c, from, to);
    prev = row;
  }
}

void rc_tui_plot_render(rc_tui_plot *pl, int w, int h, const double *f, const double *now,
                        const double *base, size_t n)
{
  if (w > 256)
    w = 256;
  if (h > 64)
    h = 64;
  pl->w = w < 1 ? 1 : w;
  pl->h = h < 1 ? 1 : h;
  memset(pl->now, 0, sizeof pl->now);
  memset(pl->base, 0, sizeof pl->base);
  if (n < 2) {
    pl->f1 = pl->f2 = pl->top = pl->decades = NAN;
    return;
  }
  pl->f1 = f[0];
  pl->f2 = f[n - 1];
  double peak = 0;
  for (size_t i = 0; i < n; ++i) {
    if (now[i] > peak)
      peak = now[i];
    if (base && base[i] > peak)
      peak = base[i];
  }
  pl->top = peak > 0 ? ceil(log10(peak)) : 0;
  /* about 5 dot rows a decade at the smallest plot, never under 3 decades */
  pl->decades = pl->h < 8 ? 4 : pl->h < 16 ? 5 : 6;
  if (base)
    draw_curve(pl, pl->base, f, base, n);
  draw_curve(pl, pl->now, f, now, n);
}

void rc_tui_plot_cell(const rc_tui_plot *pl, const rc_tui_style *st, int row, int col, char *buf,
                      size_t size)
{
  const unsigned mask = pl->now[row * pl->w + col] | pl->base[row * pl->w + col];
  if (!mask) {
    snprintf(buf, size, " ");
    return;
  }
  if (st && st->utf8 && !st->no_braille) {
    /* U+2800 + mask in UTF-8: E2 (A0 | mask >> 6) (80 | mask & 3F) */
    snprintf(buf, size, "%c%c%c", 0xE2, 0xA0 | (mask >> 6), 0x80 | (mask & 0x3F));
    return;
  }
  /* ASCII: where in the cell the dots are */
  const bool top = mask & 0x09, upper = mask & 0x12, lower = mask & 0x24, bottom = mask & 0xC0;
  const int parts = top + upper + lower + bottom;
  char c = parts >= 3 ? '|' : top ? '\'' : bottom ? '.' : '-';
  if (parts == 2 && top && bottom)
    c = '|';
  snprintf(buf, size, "%c", c);
}

/* A time history's envelope: each dot column spans the smallest to the largest sample
 * of its share of the record, on a linear axis symmetric about 0. */
static void draw_trace(rc_tui_plot *pl, unsigned char *cells, const double *v, size_t n)
{
  const int dots_w = 2 * pl->w, dots_h = 4 * pl->h;
  for (int c = 0; c < dots_w; ++c) {
    const size_t i0 = (size_t)c * n / (size_t)dots_w, i1 = (size_t)(c + 1) * n / (size_t)dots_w;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = i0; i < (i1 > i0 ? i1 : i0 + 1) && i < n; ++i)
      lo = v[i] < lo ? v[i] : lo, hi = v[i] > hi ? v[i] : hi;
    if (!(hi >= lo))
      continue;
    int top = (int)floor((pl->top - hi) / (2 * pl->top) * dots_h);
    int bottom = (int)floor((pl->top - lo) / (2 * pl->top) * dots_h);
    top = top < 0 ? 0 : top >= dots_h ? dots_h - 1 : top;
    bottom = bottom < 0 ? 0 : bottom >= dots_h ? dots_h - 1 : bottom;
    fill_span(pl, cells, c, top, bottom);
  }
}

void rc_tui_plot_trace(rc_tui_plot *pl, int w, int h, const double *now, const double *base,
                       size_t n)
{
  pl->w = w < 1 ? 1 : w > 256 ? 256 : w;
  pl->h = h < 1 ? 1 : h > 64 ? 64 : h;
  memset(pl->now, 0, sizeof pl->now);
  memset(pl->base, 0, sizeof pl->base);
  pl->f1 = pl->f2 = pl->decades = NAN;
  double peak = 0;
  for (size_t i = 0; i < n; ++i) {
    peak = fabs(now[i]) > peak ? fabs(now[i]) : peak;
    if (base)
      peak = fabs(base[i]) > peak ? fabs(base[i]) : peak;
  }
  pl->top = peak > 0 ? peak : 1;
  if (base)
    draw_trace(pl, pl->base, base, n);
  draw_trace(pl, pl->now, now, n);
}
