/* The PSD plot's raster: curves of log PSD over log frequency (and time histories)
 * as braille dots, 2 x 4 a cell, or their ASCII stand-ins. Pure, tested without a
 * terminal. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "doe.h"
#include "tui.h"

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

