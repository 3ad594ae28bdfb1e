/* Workbench text: numbers, table rows, comfort bands, word wrap, the differences
 * from the baseline and the screen layout (the files are in tui_scenario.c, the
 * PSD raster in tui_raster.c). Pure functions of their inputs, so tests can check
 * them without a terminal. */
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
