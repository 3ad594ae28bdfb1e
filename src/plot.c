/* gnuplot scripts from figure descriptions (plot.h). Pure text building. */
#include <config.h>

#include "plot.h"

#include <ctype.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void rc_plot_quote(rc_buf *b, const char *s, int verbatim)
{
  rc_buf_puts(b, "'");
  for (const unsigned char *p = (const unsigned char *)s; *p; ++p) {
    if (*p < 0x20 || *p == 0x7f)
      rc_buf_printf(b, "'.\"\\%03o\".'", *p);
    else if (*p == '\'')
      rc_buf_puts(b, "''");
    else if (verbatim && strchr("^_@&~{}\\", *p)) {
      char esc[2] = {'\\', (char)*p};
      rc_buf_add(b, esc, 2);
    } else
      rc_buf_add(b, (const char *)p, 1);
  }
  rc_buf_puts(b, "'");
}

/* ------------------------------------------------------------ the figure */

int rc_plot_format_of(const char *path)
{
  static const char *const ext[] = {".png", ".svg", ".pdf"};
  size_t n = strlen(path);
  for (int f = 0; f < 3; ++f) {
    if (n <= 4)
      break;
    const char *tail = path + n - 4;
    int same = 1;
    for (int i = 0; i < 4; ++i)
      same &= tolower((unsigned char)tail[i]) == ext[f][i];
    if (same && tail[-1] != '/')
      return f;
  }
  return -1;
}

const char *rc_plot_terminal(rc_plot_format format)
{
  switch (format) {
  case RC_PLOT_SVG: return "svg";
  case RC_PLOT_PDF: return "pdfcairo";
  default: return "pngcairo";
  }
}

static const char *const palette[RC_PLOT_N_COLORS] = {
  "#0072B2", "#D55E00", "#009E73", "#E69F00",
  "#CC79A7", "#56B4E9", "#000000", "#666666", "#BBBBBB",
};

static const char *color_of(rc_plot_color c)
{
  return (unsigned)c < RC_PLOT_N_COLORS ? palette[c] : palette[RC_PLOT_BLACK];
}

/* gnuplot's dash types 1-5 and two patterns of our own (dash, gap, ... in units of
 * the line width): a long dash, and dots far apart, distinct from dt 3. */
static const char *dash_of(int dash)
{
  static const char *const spec[RC_PLOT_N_DASHES] = {"1", "2", "3", "4", "5", "(14,6)",
                                                     "(1,6)"};
  return dash >= 0 && dash < RC_PLOT_N_DASHES ? spec[dash] : spec[0];
}

/* Open markers, so a line under them shows: gnuplot's circle, square, triangle and
 * diamond outlines. */
static int point_type_of(rc_plot_mark mark)
{
  static const int pt[RC_PLOT_N_MARKS] = {0, 6, 4, 8, 12};
  return (unsigned)mark < RC_PLOT_N_MARKS ? pt[mark] : 0;
}

void rc_plot_panel_init(rc_plot_panel *panel)
{
  memset(panel, 0, sizeof *panel);
  panel->xmin = panel->xmax = panel->ymin = panel->ymax = NAN;
  panel->y2min = panel->y2max = NAN;
}

void rc_plot_figure_init(rc_plot_figure *fig, rc_plot_format format, unsigned width,
                         unsigned height)
{
  memset(fig, 0, sizeof *fig);
  fig->format = format;
  fig->width = width;
  fig->height = height;
}

static double font_size(const rc_plot_figure *fig)
{
  return fig->font_size > 0 ? fig->font_size : 12;
}

/* "font ',10.8'": a size relative to the figure's. */
static void put_font(rc_buf *b, const rc_plot_figure *fig, double scale)
{
  rc_buf_puts(b, " font ',");
  rc_buf_number(b, font_size(fig) * scale);
  rc_buf_puts(b, "'");
}

static void put_comment(rc_buf *b, const char *text)
{
  rc_buf_puts(b, "# ");
  for (const char *p = text; *p; ++p)
    rc_buf_add(b, (unsigned char)*p < 0x20 ? " " : p, 1);
  rc_buf_puts(b, "\n");
}

void rc_plot_check_script(rc_plot_format format, rc_buf *out)
{
  const char *term = rc_plot_terminal(format);
  rc_buf_printf(out,
                "if (strstrt(GPVAL_TERMINALS, ' %s ') == 0) {\n"
                "  print 'gnuplot has no %s terminal'\n"
                "  exit status %d\n"
                "}\n",
                term, term, RC_PLOT_EXIT_NO_TERMINAL);
}

/* Terminal, output and the settings every panel shares. */
static void put_preamble(rc_buf *b, const rc_plot_figure *fig, const char *output)
{
  const char *term = rc_plot_terminal(fig->format);
  if (fig->comment)
    put_comment(b, fig->comment);
  rc_buf_puts(b, "set encoding utf8\n");
  rc_plot_check_script(fig->format, b);
  rc_buf_printf(b, "set terminal %s size ", term);
  if (fig->format == RC_PLOT_PDF) {
    /* 72 pixels an inch, so that fonts (in points) keep their proportion to
     * the figure in every format. */
    rc_buf_number(b, fig->width / 72.0);
    rc_buf_puts(b, "in,");
    rc_buf_number(b, fig->height / 72.0);
    rc_buf_puts(b, "in");
  } else
    rc_buf_printf(b, "%u,%u", fig->width, fig->height);
  rc_buf_puts(b, " enhanced");
  if (fig->format == RC_PLOT_SVG)
    rc_buf_puts(b, " dynamic background rgb 'white'");
  rc_buf_puts(b, " font 'Helvetica,");
  rc_buf_number(b, font_size(fig));
  /* Scales that make text and lines the same share of the figure in every format
   * as pngcairo draws them (pdfcairo halves fonts by default; svg draws a point as
   * a pixel where pngcairo uses 1.25), judged from renderings of the three. */
  static const char *const scale[] = {
    [RC_PLOT_PNG] = "linewidth 1.25",
    [RC_PLOT_SVG] = "fontscale 1.25 linewidth 1.25",
    [RC_PLOT_PDF] = "fontscale 1 linewidth 0.85",
  };
  rc_buf_printf(b, "' %s rounded\n", scale[fig->format]);
  rc_buf_puts(b, "set output ");
  rc_plot_quote(b, output, 0);
  rc_buf_puts(b, "\n");
  rc_buf_puts(b,
              "set border 31 lw 1\n"
              "set tics front\n"
              "set xtics in mirror\n"
              "set ytics in mirror\n"
              "set style fill solid 1 noborder\n"
              "set style textbox opaque fillcolor rgb 'white' noborder margins 1,1\n"
              "set key box lt 1 lc rgb '#999999' opaque Left reverse samplen 4.5 "
              "spacing 1.15 width 1\n");
}

static void put_data(rc_buf *b, size_t panel, size_t k, const rc_plot_series *s)
{
  rc_buf_printf(b, "$p%zus%zu << EOD\n", panel + 1, k + 1);
  for (size_t i = 0; i < s->n; ++i) {
    rc_buf_number(b, s->x[i]);
    rc_buf_puts(b, " ");
    rc_buf_number(b, s->y[i]);
    if (s->style == RC_PLOT_AREA || s->style == RC_PLOT_IMAGE || s->style == RC_PLOT_VBOXES) {
      rc_buf_puts(b, " ");
      rc_buf_number(b, s->y2[i]);
    }
    rc_buf_puts(b, "\n");
  }
  rc_buf_puts(b, "EOD\n");
}

/* ------------------------------------------------------------ maps */

static void put_text_setting(rc_buf *b, const char *what, const char *text);

/* The edges of cell i of an increasing grid: midway to the neighbours (in ratio on
 * a log axis), the outer cells as wide again. */
static void cell_edges(const double *x, size_t n, int log_axis, size_t i, double *lo, double *hi)
{
  if (n < 2) {
    *lo = x[0] * (log_axis ? 0.5 : 1) - (log_axis ? 0 : 0.5);
    *hi = x[0] * (log_axis ? 2 : 1) + (log_axis ? 0 : 0.5);
    return;
  }
  const size_t a = i > 0 ? i - 1 : 0, b = i + 1 < n ? i + 1 : n - 1;
  if (log_axis) {
    *lo = i > 0 ? sqrt(x[a] * x[i]) : x[i] * sqrt(x[i] / x[i + 1]);
    *hi = i + 1 < n ? sqrt(x[i] * x[b]) : x[i] * sqrt(x[i] / x[i - 1]);
  } else {
    *lo = i > 0 ? 0.5 * (x[a] + x[i]) : x[i] - 0.5 * (x[i + 1] - x[i]);
    *hi = i + 1 < n ? 0.5 * (x[i] + x[b]) : x[i] + 0.5 * (x[i] - x[i - 1]);
  }
}

static void put_cell(rc_buf *b, const rc_plot_map *m, size_t i, size_t j)
{
  double xl, xh, yl, yh;
  cell_edges(m->x, m->nx, m->log_x, i, &xl, &xh);
  cell_edges(m->y, m->ny, m->log_y, j, &yl, &yh);
  /* overlap the neighbours a little: anti-aliased edges would leave hairline seams */
  const double ox = 0.01 * (xh - xl), oy = 0.01 * (yh - yl);
  xl -= ox, xh += ox, yl -= oy, yh += oy;
  const double v[6] = {m->x[i], m->y[j], xl, xh, yl, yh};
  for (int k = 0; k < 6; ++k) {
    rc_buf_number(b, v[k]);
    rc_buf_puts(b, k < 5 ? " " : "");
  }
}

static double map_extreme(const rc_plot_map *m, int top)
{
  double v = top ? -INFINITY : INFINITY;
  for (size_t k = 0; k < m->nx * m->ny; ++k)
    if (isfinite(m->z[k]))
      v = top ? fmax(v, m->z[k]) : fmin(v, m->z[k]);
  return v;
}

/* The map's cells, its hatched cells, and its contour lines (gnuplot contours the
 * grid into a table before any panel is set up). */
static void put_map_data(rc_buf *b, size_t panel, const rc_plot_map *m)
{
  rc_buf_printf(b, "$p%zumap << EOD\n", panel + 1);
  for (size_t j = 0; j < m->ny; ++j)
    for (size_t i = 0; i < m->nx; ++i) {
      put_cell(b, m, i, j);
      rc_buf_puts(b, " ");
      rc_buf_number(b, m->z[i + j * m->nx]);
      rc_buf_puts(b, "\n");
    }
  rc_buf_puts(b, "EOD\n");
  rc_buf_printf(b, "$p%zubroken << EOD\n", panel + 1);
  size_t n_broken = 0;
  for (size_t j = 0; m->broken && j < m->ny; ++j)
    for (size_t i = 0; i < m->nx; ++i)
      if (m->broken[i + j * m->nx]) {
        put_cell(b, m, i, j);
        rc_buf_puts(b, "\n");
        ++n_broken;
      }
  if (!n_broken)
    rc_buf_puts(b, "NaN NaN NaN NaN NaN NaN\n");
  rc_buf_puts(b, "EOD\n");
  rc_buf_printf(b, "$p%zugrid << EOD\n", panel + 1);
  for (size_t j = 0; j < m->ny; ++j) {
    for (size_t i = 0; i < m->nx; ++i) {
      rc_buf_number(b, m->x[i]);
      rc_buf_puts(b, " ");
      rc_buf_number(b, m->y[j]);
      rc_buf_puts(b, " ");
      rc_buf_number(b, m->z[i + j * m->nx]);
      rc_buf_puts(b, "\n");
    }
    rc_buf_puts(b, "\n");
  }
  rc_buf_puts(b, "EOD\n");
  /* contour lines at the edges of the colour bands */
  const size_t levels = m->levels ? m->levels : 10;
  double lo = map_extreme(m, 0), hi = map_extreme(m, 1);
  if (!(hi > lo))
    hi = lo + 1;
  rc_buf_puts(b, "set contour base\nset cntrparam levels discrete ");
  for (size_t k = 1; k < levels; ++k) {
    rc_buf_puts(b, k > 1 ? "," : "");
    rc_buf_number(b, lo + (hi - lo) * (double)k / (double)levels);
  }
  rc_buf_printf(b,
                "\nunset surface\n"
                "set table $p%zucont\nsplot $p%zugrid using 1:2:3 with lines notitle\n"
                "unset table\nunset contour\nset surface\n",
                panel + 1, panel + 1);
}

static void put_map_settings(rc_buf *b, const rc_plot_map *m)
{
  double lo = map_extreme(m, 0), hi = map_extreme(m, 1);
  if (!(hi > lo))
    hi = lo + 1;
  /* viridis (matplotlib's), banded: the colours are the contour intervals */
  rc_buf_printf(b, "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', "
                   "3 '#5ec962', 4 '#fde725')\nset palette maxcolors %zu\nset cbrange [",
                m->levels ? m->levels : 10);
  rc_buf_number(b, lo);
  rc_buf_puts(b, ":");
  rc_buf_number(b, hi);
  rc_buf_puts(b, "]\nset colorbox\n");
  put_text_setting(b, "cblabel", m->zlabel);
}

static void put_map_plot(rc_buf *b, size_t panel, const rc_plot_map *m)
{
  rc_buf_printf(b, "$p%zumap using 1:2:3:4:5:6:7 with boxxyerror fs solid 1 noborder "
                   "lc palette notitle, \\\n     ", panel + 1);
  rc_buf_printf(b, "$p%zucont using 1:2 with lines lc rgb '#1a1a1a' lw 0.7 notitle, \\\n     ",
                panel + 1);
  rc_buf_printf(b, "$p%zubroken using 1:2:3:4:5:6 with boxxyerror fs transparent pattern 4 "
                   "noborder lc rgb '#d0d0d0' title ", panel + 1);
  rc_plot_quote(b, m->broken_title ? m->broken_title : "limit broken", 0);
}

static void put_range(rc_buf *b, const char *axis, double lo, double hi)
{
  rc_buf_printf(b, "set %srange [", axis);
  if (isnan(lo))
    rc_buf_puts(b, "*");
  else
    rc_buf_number(b, lo);
  rc_buf_puts(b, ":");
  if (isnan(hi))
    rc_buf_puts(b, "*");
  else
    rc_buf_number(b, hi);
  rc_buf_puts(b, "]\n");
}

static void put_tics(rc_buf *b, const char *axis, const rc_plot_tics *t)
{
  if (!t->n) {
    rc_buf_printf(b, "set %stics autofreq\n", axis);
    return;
  }
  rc_buf_printf(b, "set %stics %s(", axis, t->no_marks ? "scale 0 " : "");
  for (size_t i = 0; i < t->n; ++i) {
    if (i)
      rc_buf_puts(b, ", ");
    if (t->label && t->label[i]) {
      rc_plot_quote(b, t->label[i], 0);
      rc_buf_puts(b, " ");
    }
    rc_buf_number(b, t->at[i]);
  }
  rc_buf_puts(b, ")\n");
}

static void put_text_setting(rc_buf *b, const char *what, const char *text)
{
  if (!text) {
    rc_buf_printf(b, "unset %s\n", what);
    return;
  }
  rc_buf_printf(b, "set %s ", what);
  rc_plot_quote(b, text, 0);
  rc_buf_puts(b, "\n");
}

static void put_key(rc_buf *b, const rc_plot_figure *fig, rc_plot_key key)
{
  static const char *const where[] = {
    [RC_PLOT_KEY_TOP_RIGHT] = "inside top right",
    [RC_PLOT_KEY_TOP_LEFT] = "inside top left",
    [RC_PLOT_KEY_BOTTOM_RIGHT] = "inside bottom right",
    [RC_PLOT_KEY_BOTTOM_LEFT] = "inside bottom left",
    [RC_PLOT_KEY_OFF] = NULL,
    [RC_PLOT_KEY_ABOVE] = "outside top center horizontal maxcols 2 maxrows 3",
    [RC_PLOT_KEY_RIGHT] = "outside right top vertical",
  };
  if ((unsigned)key > RC_PLOT_KEY_RIGHT || !where[key]) {
    rc_buf_puts(b, "set key off\n");
    return;
  }
  rc_buf_printf(b, "set key on %s", where[key]);
  put_font(b, fig, 0.9);
  rc_buf_puts(b, "\n");
}

static void put_band(rc_buf *b, const rc_plot_band *band)
{
  const char *x = band->vertical ? "first" : "graph";
  const char *y = band->vertical ? "graph" : "first";
  double lo = band->lo, hi = band->hi;
  rc_buf_printf(b, "set object rect from %s ", x);
  if (band->vertical) {
    rc_buf_number(b, lo);
    rc_buf_printf(b, ", %s 0 to %s ", y, x);
    rc_buf_number(b, hi);
    rc_buf_printf(b, ", %s 1", y);
  } else {
    rc_buf_printf(b, "0, %s ", y);
    rc_buf_number(b, lo);
    rc_buf_printf(b, " to %s 1, %s ", x, y);
    rc_buf_number(b, hi);
  }
  rc_buf_printf(b, " behind fc rgb '%s' fs transparent solid ", color_of(band->color));
  rc_buf_number(b, band->opacity > 0 ? band->opacity : 0.12);
  rc_buf_puts(b, " noborder\n");
}

static void put_rule(rc_buf *b, const rc_plot_rule *r)
{
  if (r->vertical) {
    rc_buf_puts(b, "set arrow from first ");
    rc_buf_number(b, r->at);
    rc_buf_puts(b, ", graph 0 to first ");
    rc_buf_number(b, r->at);
    rc_buf_puts(b, ", graph 1");
  } else {
    rc_buf_puts(b, "set arrow from graph 0, first ");
    rc_buf_number(b, r->at);
    rc_buf_puts(b, " to graph 1, first ");
    rc_buf_number(b, r->at);
  }
  rc_buf_printf(b, " nohead front lc rgb '%s' lw ", color_of(r->color));
  rc_buf_number(b, r->width > 0 ? r->width : 1);
  rc_buf_printf(b, " dt %s\n", dash_of(r->dash));
}

static void put_label(rc_buf *b, const rc_plot_figure *fig, const rc_plot_label *l)
{
  const char *xs = l->graph & RC_PLOT_GRAPH_X ? "graph" : "first";
  const char *ys = l->graph & RC_PLOT_GRAPH_Y ? "graph" : "first";
  rc_buf_puts(b, "set label ");
  rc_plot_quote(b, l->text, l->verbatim);
  rc_buf_printf(b, " at %s ", xs);
  rc_buf_number(b, l->x);
  rc_buf_printf(b, ", %s ", ys);
  rc_buf_number(b, l->y);
  /* on a white box: a curve passing behind a label does not cross out its text */
  rc_buf_printf(b, " %s front boxed tc rgb '%s'",
                l->align < 0 ? "left" : l->align > 0 ? "right" : "center",
                color_of(l->color));
  put_font(b, fig, l->scale > 0 ? l->scale : 1);
  rc_buf_puts(b, "\n");
}

static void put_series(rc_buf *b, size_t panel, size_t k, const rc_plot_series *s)
{
  const char *rgb = color_of(s->color);
  double lw = s->width > 0 ? s->width : 1;
  rc_buf_printf(b, "$p%zus%zu ", panel + 1, k + 1);
  switch (s->style) {
  case RC_PLOT_HBARS:
    /* boxxyerror: centre x/2, half-width |x|/2, half-height 0.32 of the spacing */
    rc_buf_printf(b, "using (0.5*$1):2:(0.5*abs($1)):(0.32) with boxxyerror "
                     "fs solid 0.9 noborder lc rgb '%s'", rgb);
    break;
  case RC_PLOT_IMAGE:
    rc_buf_puts(b, "using 1:2:3 with image");
    break;
  case RC_PLOT_VBOXES:
    /* boxxyerror x y xlow xhigh ylow yhigh: from y2 (column 3) up to y */
    rc_buf_puts(b, "using 1:2:($1-");
    rc_buf_number(b, 0.5 * s->width);
    rc_buf_puts(b, "):($1+");
    rc_buf_number(b, 0.5 * s->width);
    if (s->dash > 0)
      rc_buf_printf(b, "):3:2 with boxxyerror lc rgb '%s' lw 1.5 fs pattern %d border", rgb,
                    s->dash);
    else
      rc_buf_printf(b, "):3:2 with boxxyerror lc rgb '%s' lw 1.5 fs solid 0.85 border", rgb);
    break;
  case RC_PLOT_AREA:
    rc_buf_printf(b, "using 1:2:3 with filledcurves fs transparent solid 0.22 "
                     "noborder lc rgb '%s'", rgb);
    break;
  case RC_PLOT_POINTS:
    rc_buf_printf(b, "using 1:2 with points pt 7 ps ");
    rc_buf_number(b, lw);
    rc_buf_printf(b, " lc rgb '%s'", rgb);
    break;
  default:
    if (s->style == RC_PLOT_LINESPOINTS)
      rc_buf_puts(b, "using 1:2 with linespoints pt 7 ps 1.1 lw ");
    else if (s->mark != RC_PLOT_MARK_NONE)
      /* a marker every n/12 points: a dozen along the curve, whatever its length */
      rc_buf_printf(b, "using 1:2 with linespoints pt %d pi %zu ps 1.2 lw ",
                    point_type_of(s->mark), s->n / 12 > 0 ? s->n / 12 : 1);
    else
      rc_buf_puts(b, "using 1:2 with lines lw ");
    rc_buf_number(b, lw);
    rc_buf_printf(b, " dt %s lc rgb '%s'", dash_of(s->dash), rgb);
  }
  if (s->style == RC_PLOT_LINES_Y2)
    rc_buf_puts(b, " axes x1y2");
  if (s->title) {
    rc_buf_puts(b, " title ");
    rc_plot_quote(b, s->title, s->verbatim);
  } else
    rc_buf_puts(b, " notitle");
}

/* A title wrapped to the width of its panel (of `cols` across the figure). */
static void put_title(rc_buf *b, const rc_plot_figure *fig, const char *what, const char *text,
                      size_t cols, double scale)
{
  if (!text) {
    put_text_setting(b, what, NULL);
    return;
  }
  rc_buf wrapped;
  rc_buf_init(&wrapped);
  /* 10 % short of the panel's width: gnuplot centres a title on the frame, which the
   * margins push off the figure's centre (a long line ran past the edge) */
  rc_plot_wrap(&wrapped, text,
               rc_plot_title_columns(fig->format, 0.9 * fig->width / (double)cols,
                                     font_size(fig) * scale));
  put_text_setting(b, what, wrapped.failed || !wrapped.data ? text : wrapped.data);
  rc_buf_free(&wrapped);
}

/* The footer's characters a line (its font is 0.68 of the figure's), and its lines. */
static size_t footer_columns(const rc_plot_figure *fig)
{
  /* 5 % short of the average glyph's estimate: a footer is mostly lower case and
   * digits, a little wider on average than 0.6 of the font */
  return rc_plot_title_columns(fig->format, fig->width * 0.95, font_size(fig) * 0.68);
}

static size_t footer_lines(const rc_plot_figure *fig)
{
  rc_buf w;
  rc_buf_init(&w);
  rc_plot_wrap(&w, fig->footer, footer_columns(fig));
  size_t n = 1;
  for (const char *p = w.data; p && *p; ++p)
    n += *p == '\n';
  rc_buf_free(&w);
  return n;
}

/* The footer's line at the bottom left of the figure: small, grey, as typed. Drawn
 * with the first panel (labels at screen coordinates belong to no panel). */
static void put_footer(rc_buf *b, const rc_plot_figure *fig)
{
  if (!fig->footer)
    return;
  rc_buf w;
  rc_buf_init(&w);
  rc_plot_wrap(&w, fig->footer, footer_columns(fig));
  rc_buf_puts(b, "set label 1000 ");
  rc_plot_quote(b, w.data && !w.failed ? w.data : fig->footer, 0);
  rc_buf_free(&w);
  /* the first line's middle, the lines below it above the figure's edge */
  double line = 1.2 * font_size(fig) * 0.68 * (fig->format == RC_PLOT_PDF ? 1 : 1.25);
  rc_buf_puts(b, " at screen 0.008, screen ");
  rc_buf_number(b, (0.6 + (double)(footer_lines(fig) - 1)) * line / fig->height);
  rc_buf_puts(b, " left front noenhanced tc rgb '#555555'");
  put_font(b, fig, 0.68);
  rc_buf_puts(b, "\n");
}

/* Room for the footer under the x label, and for labels in the right margin. A
 * shared-y grid sets its margins in its layout instead. */
static void put_margins(rc_buf *b, const rc_plot_figure *fig, const rc_plot_panel *p)
{
  if (fig->shared_y && fig->cols > 1)
    return;
  if (fig->footer) {
    rc_buf_puts(b, "set bmargin ");
    rc_buf_number(b, (p->xlabel ? 4.3 : 3.3) + 0.75 * (double)(footer_lines(fig) - 1));
    rc_buf_puts(b, "\n");
  }
  int any = 0;   /* an earlier panel may have set one */
  for (size_t i = 0; i < fig->n_panels; ++i)
    any |= fig->panels[i].rmargin > 0;
  if (p->rmargin > 0) {
    rc_buf_puts(b, "set rmargin ");
    rc_buf_number(b, p->rmargin);
    rc_buf_puts(b, "\n");
  } else if (any)
    rc_buf_puts(b, "set rmargin\n");
}

static int uses_y2(const rc_plot_panel *p)
{
  int used = 0;
  for (size_t k = 0; k < p->n_series; ++k)
    used |= p->series[k].style == RC_PLOT_LINES_Y2;
  return used;
}

/* The right-hand axis when a series uses it: the left one stops mirroring (undone
 * after the panel's plot, so the next panel of a multiplot starts clean). */
static void put_y2_axis(rc_buf *b, const rc_plot_panel *p)
{
  if (!uses_y2(p))
    return;
  rc_buf_puts(b, "set ytics nomirror\n");
  if (p->y2min < 0 && p->y2max > 0) {
    /* a range reaching below 0 leaves room under a curve that starts at 0: tics from
     * 0 up, at 1, 2 or 5 times a power of ten, four or more of them */
    const double raw = p->y2max / 4, decade = pow(10, floor(log10(raw)));
    const double step = decade * (raw / decade >= 5 ? 5 : raw / decade >= 2 ? 2 : 1);
    rc_buf_puts(b, "set y2tics 0, ");
    rc_buf_number(b, step);
    rc_buf_puts(b, "\n");
  } else {
    rc_buf_puts(b, "set y2tics\n");
  }
  put_text_setting(b, "y2label", p->y2label);
  put_range(b, "y2", p->y2min, p->y2max);
}

/* Settings a previous panel may have left, back to the defaults. */
static void put_panel_reset(rc_buf *b)
{
  rc_buf_puts(b,
              "unset label\n"
              "unset arrow\n"
              "unset object\n"
              "unset logscale\n"
              "unset grid\n"
              "set border 31 lw 1\n"
              "set xtics in mirror\n"
              "set ytics in mirror\n"
              "set format x '% h'\n"
              "set format y '% h'\n");
}

/* A cell of the grid with only its labels. */
static void put_blank_panel(rc_buf *b, const rc_plot_figure *fig, const rc_plot_panel *p)
{
  rc_buf_puts(b,
              "unset title\n"
              "unset xlabel\n"
              "unset ylabel\n"
              "unset border\n"
              "unset xtics\n"
              "unset ytics\n"
              "set key off\n");
  for (size_t i = 0; i < p->n_labels; ++i)
    put_label(b, fig, &p->labels[i]);
  rc_buf_puts(b, "plot [0:1][0:1] NaN notitle\n");
}

static void put_panel(rc_buf *b, const rc_plot_figure *fig, size_t index,
                      const char *title)
{
  const rc_plot_panel *p = &fig->panels[index];
  int inner = fig->shared_y && fig->cols > 1 && index % fig->cols != 0;
  if (index > 0)
    put_panel_reset(b);
  if (p->blank) {
    put_blank_panel(b, fig, p);
    return;
  }
  put_title(b, fig, "title", title, fig->cols > 1 ? fig->cols : 1, 1);
  put_text_setting(b, "xlabel", p->xlabel);
  put_text_setting(b, "ylabel", inner ? NULL : p->ylabel);
  if (p->logx)
    rc_buf_puts(b, "set logscale x 10\n");
  if (p->logy)
    rc_buf_puts(b, "set logscale y 10\n");
  if (p->logy)
    rc_buf_puts(b, p->ypowers ? "set format y '10^{%T}'\n" : "set format y '%g'\n");
  if (p->logx)
    rc_buf_puts(b, "set format x '%g'\n");
  put_range(b, "x", p->xmin, p->xmax);
  put_range(b, "y", p->ymin, p->ymax);
  put_tics(b, "x", &p->xtics);
  put_tics(b, "y", &p->ytics);
  if (inner)
    rc_buf_puts(b, "set format y ''\n");
  if (p->grid)
    rc_buf_printf(b, "set grid xtics ytics %s%sback "
                  "lt 1 lc rgb '#d9d9d9' lw 0.6, lt 1 lc rgb '#eeeeee' lw 0.5\n",
                  p->logx ? "mxtics " : "", p->logy && !p->ypowers ? "mytics " : "");
  put_key(b, fig, p->key);
  put_margins(b, fig, p);
  if (index == 0)
    put_footer(b, fig);
  put_y2_axis(b, p);
  for (size_t k = 0; k < p->n_series; ++k)
    if (p->series[k].style == RC_PLOT_IMAGE) {
      /* diverging, colour-blind safe (ColorBrewer RdBu), white at 0 */
      rc_buf_puts(b, "set palette defined (-1 '#2166ac', -0.5 '#92c5de', 0 '#f7f7f7', "
                     "0.5 '#f4a582', 1 '#b2182b')\nset cbrange [-1:1]\n");
      put_text_setting(b, "cblabel", p->cblabel);
      break;
    }
  if (p->map)
    put_map_settings(b, p->map);
  for (size_t i = 0; i < p->n_bands; ++i)
    put_band(b, &p->bands[i]);
  for (size_t i = 0; i < p->n_rules; ++i)
    put_rule(b, &p->rules[i]);
  for (size_t i = 0; i < p->n_labels; ++i)
    put_label(b, fig, &p->labels[i]);

  size_t drawn = 0;
  rc_buf_puts(b, "plot ");
  if (p->map)
    put_map_plot(b, index, p->map), ++drawn;
  for (size_t k = 0; k < p->n_series; ++k) {
    if (!p->series[k].n)
      continue;
    if (drawn++)
      rc_buf_puts(b, ", \\\n     ");
    put_series(b, index, k, &p->series[k]);
  }
  if (!drawn)   /* gnuplot refuses a plot of nothing; an empty frame is honest */
    rc_buf_puts(b, "[0:1][0:1] NaN notitle");
  rc_buf_puts(b, "\n");
  if (uses_y2(p))
    rc_buf_puts(b, "unset y2tics\nunset y2label\n");
}

/* The lines the figure's title takes once wrapped, beyond the first. */
static double title_lines(const rc_plot_figure *fig)
{
  rc_buf w;
  rc_buf_init(&w);
  rc_plot_wrap(&w, fig->title,
               rc_plot_title_columns(fig->format, fig->width, font_size(fig) * 1.15));
  double n = 0;
  for (const char *p = w.data; p && *p; ++p)
    n += *p == '\n';
  rc_buf_free(&w);
  return n;
}

/* Lines beyond the first of the longest x tic label and of the longest panel title
 * once wrapped to its panel: the grid leaves room for them. */
static void extra_lines(const rc_plot_figure *fig, double *tics, double *titles)
{
  *tics = *titles = 0;
  size_t cols = fig->cols ? fig->cols : 1;
  for (size_t i = 0; i < fig->n_panels; ++i) {
    const rc_plot_panel *p = &fig->panels[i];
    for (size_t k = 0; p->xtics.label && k < p->xtics.n; ++k) {
      double n = 0;
      for (const char *c = p->xtics.label[k]; c && *c; ++c)
        n += *c == '\n';
      *tics = fmax(*tics, n);
    }
    if (!p->title)
      continue;
    rc_buf w;
    rc_buf_init(&w);
    rc_plot_wrap(&w, p->title, rc_plot_title_columns(fig->format,
                                                     0.9 * fig->width / (double)cols,
                                                     font_size(fig)));   /* as put_title */
    double n = 0;
    for (const char *c = w.data; c && *c; ++c)
      n += *c == '\n';
    *titles = fmax(*titles, n);
    rc_buf_free(&w);
  }
}

/* Margins and spacing of a shared-y grid, in screen fractions, from the font size
 * (pngcairo draws a point as 1.25 pixels): room for the y tic labels and ylabel on
 * the left only, a panel title above each (of as many lines as the longest), x tic
 * labels of as many lines as the longest, an x label below if any panel has one. */
static void put_shared_layout(rc_buf *b, const rc_plot_figure *fig)
{
  double fs = font_size(fig), w = fig->width, h = fig->height;
  int xlabel = 0;
  for (size_t i = 0; i < fig->n_panels; ++i)
    xlabel |= fig->panels[i].xlabel != NULL;
  double tics, titles;
  extra_lines(fig, &tics, &titles);
  /* in font sizes: a line of text and a little between, measured on pdfcairo;
   * pngcairo and svg set text 1.25 times as tall */
  const double tall = fig->format == RC_PLOT_PDF ? 1 : 1.25;
  const double line = 1.45 * tall, gap = 1.0 * tall;
  double left = 9.0 * fs / w, right = 1 - 1.5 * fs / w;
  double bottom = (line * (1 + tics) + (xlabel ? line : 0) + gap +
                   (fig->footer ? 0.68 * line * (double)footer_lines(fig) + gap : 0)) * fs / h;
  double top = 1 - ((fig->title ? 1.15 * line * (1 + title_lines(fig)) : 0) +
                    line * (1 + titles) + gap) * fs / h;
  rc_buf_puts(b, " margins ");
  rc_buf_number(b, left);
  rc_buf_puts(b, ",");
  rc_buf_number(b, right);
  rc_buf_puts(b, ",");
  rc_buf_number(b, bottom);
  rc_buf_puts(b, ",");
  rc_buf_number(b, top);
  rc_buf_puts(b, " spacing ");
  rc_buf_number(b, 0.6 * fs / w);
  rc_buf_puts(b, ",");
  rc_buf_number(b, (line * (2 + tics + titles) + gap) * fs / h);
}

/* The multiplot's layout and its title, wrapped to the figure's width. */
static void put_multiplot(rc_buf *out, const rc_plot_figure *fig)
{
  size_t cols = fig->cols ? fig->cols : 1;
  size_t rows = fig->rows ? fig->rows : (fig->n_panels + cols - 1) / cols;
  rc_buf_printf(out, "set multiplot layout %zu,%zu rowsfirst", rows, cols);
  if (fig->title) {
    rc_buf wrapped;
    rc_buf_init(&wrapped);
    rc_plot_wrap(&wrapped, fig->title,
                 rc_plot_title_columns(fig->format, fig->width, font_size(fig) * 1.15));
    if (!fig->shared_y)   /* a blank line under it: a key above the frame clears it */
      rc_buf_puts(&wrapped, "\n");
    rc_buf_puts(out, " title ");
    rc_plot_quote(out, wrapped.failed || !wrapped.data ? fig->title : wrapped.data, 0);
    rc_buf_free(&wrapped);
    put_font(out, fig, 1.15);
  }
  if (fig->shared_y)
    put_shared_layout(out, fig);
  rc_buf_puts(out, "\n");
}

int rc_plot_script(const rc_plot_figure *fig, const char *output, rc_buf *out)
{
  put_preamble(out, fig, output);
  for (size_t i = 0; i < fig->n_panels; ++i)
    if (fig->panels[i].map)
      put_map_data(out, i, fig->panels[i].map);
  for (size_t i = 0; i < fig->n_panels; ++i)
    for (size_t k = 0; k < fig->panels[i].n_series; ++k)
      if (fig->panels[i].series[k].n)
        put_data(out, i, k, &fig->panels[i].series[k]);

  /* gnuplot puts a key above the frame over the panel's title: a lone panel with
   * such a key gets its title as the figure's (a multiplot's), on top */
  rc_plot_figure lone;
  if (fig->n_panels == 1 && fig->panels[0].key == RC_PLOT_KEY_ABOVE &&
      (fig->panels[0].title || fig->title)) {
    lone = *fig;
    lone.title = fig->panels[0].title ? fig->panels[0].title : fig->title;
    lone.rows = lone.cols = 1;
    fig = &lone;
  }
  int multi = fig->n_panels > 1 || fig->rows * fig->cols > 1 || fig == &lone;
  if (multi)
    put_multiplot(out, fig);
  for (size_t i = 0; i < fig->n_panels; ++i) {
    const char *title = fig == &lone ? NULL : fig->panels[i].title;
    if (!multi && !title)
      title = fig->title;
    put_panel(out, fig, i, title);
  }
  if (multi)
    rc_buf_puts(out, "unset multiplot\n");
  rc_buf_puts(out, "unset output\n");
  return out->failed ? -1 : 0;
}

char *rc_plot_script_name(const char *image_path)
{
  size_t n = strlen(image_path);
  const char *slash = strrchr(image_path, '/');
  const char *base = slash ? slash + 1 : image_path;
  const char *dot = strrchr(base, '.');
  if (dot && dot > base)   /* ".png" alone is a name, not an extension */
    n = (size_t)(dot - image_path);
  char *name = malloc(n + 4);
  if (!name)
    return NULL;
  memcpy(name, image_path, n);
  memcpy(name + n, ".gp", 4);
  return name;
}

size_t rc_plot_log_tics_125(double lo, double hi, double *at)
{
  size_t n = 0;
  for (double dec = pow(10, floor(log10(lo))); dec <= hi && n < 37; dec *= 10)
    for (int k = 0; k < 3; ++k) {
      const double v = dec * (k == 0 ? 1 : k == 1 ? 2 : 5);
      if (v >= lo * 0.999 && v <= hi * 1.001)
        at[n++] = v;
    }
  return n;
}

/* An average character of Helvetica is about 0.57 of the font size wide, measured on
 * pngcairo (a point a pixel) and pdfcairo renderings; svg scales fonts by 1.25 (its
 * fontscale). 0.6 leaves a little room. */
size_t rc_plot_title_columns(rc_plot_format format, double width, double font_size)
{
  double points = format == RC_PLOT_SVG ? width / 1.25 : width;
  double columns = points / (0.6 * (font_size > 0 ? font_size : 12)) - 2;
  return columns >= 10 ? (size_t)columns : 10;
}

/* Characters as the reader sees them: UTF-8 continuation bytes and markup do
 * not count. */
static size_t shown_length(const char *s, size_t n)
{
  size_t k = 0;
  for (size_t i = 0; i < n; ++i)
    k += ((unsigned char)s[i] & 0xc0) != 0x80 && !strchr("_^{}", s[i]);
  return k;
}

void rc_plot_wrap(rc_buf *out, const char *text, size_t columns)
{
  size_t line = 0;   /* shown characters on the current line */
  const char *p = text;
  while (*p) {
    if (*p == '\n') {
      rc_buf_puts(out, "\n");
      line = 0;
      ++p;
      continue;
    }
    size_t spaces = strspn(p, " "), word = strcspn(p + spaces, " \n");
    size_t shown = shown_length(p + spaces, word);
    if (line > 0 && line + spaces + shown > columns) {
      rc_buf_puts(out, "\n");   /* the spaces at the break are dropped */
      line = 0;
    } else if (line > 0 || spaces) {
      rc_buf_add(out, p, spaces);
      line += spaces;
    }
    rc_buf_add(out, p + spaces, word);
    line += shown;
    p += spaces + word;
  }
}

size_t rc_plot_shown_chars(const char *markup)
{
  return shown_length(markup, strlen(markup));
}

size_t rc_plot_label_rows(const double *start, const double *width, size_t n, double gap,
                          size_t *row)
{
  size_t order[RC_PLOT_ROW_LABELS], rows = 0;
  double row_end[RC_PLOT_ROW_LABELS];
  if (n > RC_PLOT_ROW_LABELS)
    n = RC_PLOT_ROW_LABELS;
  for (size_t k = 0; k < n; ++k) {   /* insertion sort by start: n is a handful */
    size_t j = k;
    for (; j > 0 && start[order[j - 1]] > start[k]; --j)
      order[j] = order[j - 1];
    order[j] = k;
  }
  for (size_t i = 0; i < n; ++i) {
    const size_t k = order[i];
    size_t r = 0;
    while (r < rows && start[k] < row_end[r] + gap)
      ++r;
    if (r == rows)
      ++rows;
    row_end[r] = start[k] + width[k];
    row[k] = r;
  }
  return rows;
}
