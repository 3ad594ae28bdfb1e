/* Figures as data, and the gnuplot script that draws them.
 *
 * Pure: no I/O, no process, no dependence on the core library. A figure is one or
 * more panels of series (lines, points, bars, shaded areas) plus bands, reference
 * lines and labels; rc_plot_script() turns it into a self-contained gnuplot script
 * whose data travel inline as data blocks ($name << EOD ... EOD). Numbers are written
 * in the C locale whatever LC_NUMERIC says; every string is quoted so that gnuplot
 * neither substitutes nor interprets it (see rc_plot_quote). gnuplot.c runs it. */
#ifndef RC_PLOT_H
#define RC_PLOT_H

#include <stddef.h>

#include "buf.h"

/* Append `s` as a gnuplot string expression. Single quotes, because gnuplot runs
 * `backquoted` shell commands inside double-quoted strings; a quote is doubled, and
 * control characters (which a single-quoted string cannot hold) are spliced in as
 * octal escapes of a double-quoted piece ('a'."\012".'b'). With `verbatim`, the
 * characters of gnuplot's enhanced-text markup (^ _ @ & ~ { } \) are also escaped so
 * they print as typed; without it the text is markup ("k_{sr}", "m/s^2"). */
void rc_plot_quote(rc_buf *b, const char *s, int verbatim);

/* ------------------------------------------------------------ the figure */

typedef enum { RC_PLOT_PNG, RC_PLOT_SVG, RC_PLOT_PDF } rc_plot_format;

/* Format from the file name's extension (.png, .svg, .pdf, any case), or -1. */
int rc_plot_format_of(const char *path);
/* The gnuplot terminal for a format: "pngcairo", "svg", "pdfcairo". */
const char *rc_plot_terminal(rc_plot_format format);

/* Colours: Okabe & Ito's palette, distinguishable with colour-blindness and in grey. */
typedef enum {
  RC_PLOT_BLUE, RC_PLOT_VERMILLION, RC_PLOT_GREEN, RC_PLOT_ORANGE,
  RC_PLOT_PURPLE, RC_PLOT_SKY, RC_PLOT_BLACK, RC_PLOT_GREY, RC_PLOT_LIGHTGREY,
  RC_PLOT_N_COLORS
} rc_plot_color;

/* Dash patterns (gnuplot's dt 1 to 5, then two of our own), so that curves stay
 * apart in greyscale and for readers who cannot tell the colours apart. */
enum {
  RC_PLOT_SOLID, RC_PLOT_DASHED, RC_PLOT_DOTTED, RC_PLOT_DASHDOT, RC_PLOT_DASHDOTDOT,
  RC_PLOT_LONGDASH, RC_PLOT_SPARSEDOT, RC_PLOT_N_DASHES
};

/* Point markers drawn along a line (every few points), a third way besides colour
 * and dash to tell curves apart. */
typedef enum {
  RC_PLOT_MARK_NONE, RC_PLOT_MARK_CIRCLE, RC_PLOT_MARK_SQUARE, RC_PLOT_MARK_TRIANGLE,
  RC_PLOT_MARK_DIAMOND, RC_PLOT_N_MARKS
} rc_plot_mark;

typedef enum {
  RC_PLOT_LINES,
  RC_PLOT_LINESPOINTS,
  RC_PLOT_POINTS,
  RC_PLOT_HBARS,      /* horizontal bars from 0 to x at height y */
  RC_PLOT_AREA,       /* shaded area between y and y2 */
  RC_PLOT_IMAGE,      /* a heat map: cells at (x, y) of a regular grid, value y2, on the
                       * panel's diverging palette from -1 to +1 */
  RC_PLOT_VBOXES,     /* vertical boxes at x, `width` x units wide, from y2 up to y,
                       * filled with gnuplot pattern `dash` (1..7: hatching that survives
                       * greyscale; 0: solid); stacked bars: y2 is the y below */
  RC_PLOT_LINES_Y2,   /* lines against the right-hand axis (the panel's y2 fields) */
} rc_plot_style;

typedef struct {
  const char *title;       /* legend entry; NULL: not in the legend */
  int verbatim;            /* title is user text, not markup */
  rc_plot_style style;
  const double *x;
  const double *y;
  const double *y2;        /* RC_PLOT_AREA: the other edge */
  size_t n;
  rc_plot_color color;
  int dash;                /* RC_PLOT_SOLID ... */
  double width;            /* line width multiplier; 0: 1 */
  rc_plot_mark mark;       /* lines: open markers every few points; NONE: plain */
} rc_plot_series;

/* A shaded band across the panel: y from lo to hi (or x, when vertical). */
typedef struct {
  double lo, hi;
  int vertical;
  rc_plot_color color;
  double opacity;          /* 0..1; 0: 0.12 */
} rc_plot_band;

/* A reference line across the panel at y (or x, when vertical). */
typedef struct {
  double at;
  int vertical;
  rc_plot_color color;
  int dash;
  double width;
} rc_plot_rule;

/* Text at a point. Coordinates are data ("first") unless `graph` says otherwise:
 * RC_PLOT_GRAPH_X and/or RC_PLOT_GRAPH_Y put that coordinate in 0..1 of the panel.
 * `align` is -1 left, 0 centre, +1 right of the point. */
enum { RC_PLOT_GRAPH_X = 1, RC_PLOT_GRAPH_Y = 2, RC_PLOT_GRAPH = 3 };

typedef struct {
  const char *text;
  int verbatim;
  double x, y;
  int graph;
  int align;
  rc_plot_color color;
  double scale;            /* font size relative to the figure's; 0: 1 */
} rc_plot_label;

/* Legend placement: inside a corner (where the caller knows no data are), or
 * outside the plot, where it can cover nothing: ABOVE between the title and the
 * frame, in rows; RIGHT in the right margin, a column. */
typedef enum {
  RC_PLOT_KEY_TOP_RIGHT, RC_PLOT_KEY_TOP_LEFT, RC_PLOT_KEY_BOTTOM_RIGHT,
  RC_PLOT_KEY_BOTTOM_LEFT, RC_PLOT_KEY_OFF, RC_PLOT_KEY_ABOVE, RC_PLOT_KEY_RIGHT
} rc_plot_key;

/* Explicit tic marks on an axis. */
typedef struct {
  const double *at;
  const char *const *label;   /* markup; NULL: the number itself */
  size_t n;
  int no_marks;               /* labels only (categories) */
} rc_plot_tics;

/* A map under a panel's series: z on a grid, drawn as filled contours (cells
 * coloured by `levels` bands of a perceptually uniform palette, with contour lines),
 * cells where `broken` is set hatched (a limit broken there), for carpet plots. */
typedef struct {
  const double *x, *y;             /* nx, ny grid coordinates, increasing */
  size_t nx, ny;
  int log_x, log_y;                /* cell edges at geometric, not arithmetic, midpoints */
  const double *z;                 /* z[i + j * nx] */
  const unsigned char *broken;     /* same layout; NULL: none */
  const char *broken_title;        /* legend entry of the hatching */
  size_t levels;                   /* colour bands; 0: 10 */
  const char *zlabel;              /* colour box label (markup) */
} rc_plot_map;

typedef struct {
  int blank;                       /* no frame, axes or data: a cell for labels only
                                    * (in graph coordinates), e.g. a figure's notes */
  const char *title;
  const char *xlabel, *ylabel;
  int logx, logy;
  double xmin, xmax, ymin, ymax;   /* NAN: chosen by gnuplot */
  int ypowers;                     /* log y labelled 10^n */
  rc_plot_tics xtics, ytics;       /* n == 0: automatic */
  int grid;                        /* light grid at the major tics, and at the minor
                                    * ones of a log axis not labelled 10^n */
  rc_plot_key key;
  double rmargin;                  /* right margin in characters (labels placed
                                    * there at graph x > 1); 0: gnuplot's */
  const char *cblabel;             /* RC_PLOT_IMAGE: the colour bar's label */
  const rc_plot_series *series;
  size_t n_series;
  const rc_plot_band *bands;
  size_t n_bands;
  const rc_plot_rule *rules;
  size_t n_rules;
  const rc_plot_label *labels;
  size_t n_labels;
  const rc_plot_map *map;          /* drawn first, under everything else; NULL: none */
  /* the right-hand axis, drawn for RC_PLOT_LINES_Y2 series: its label and range (NAN:
   * chosen by gnuplot) */
  const char *y2label;
  double y2min, y2max;
} rc_plot_panel;

typedef struct {
  rc_plot_format format;
  unsigned width, height;      /* pixels (PDF: at 72 per inch) */
  double font_size;            /* points; 0: 12 */
  const char *comment;         /* first-line comment of the script, NULL: none */
  const char *title;           /* over all panels (multiplot); NULL: none */
  const char *footer;          /* small print under the figure, as typed (the
                                * provenance: version, command, date); NULL: none */
  size_t rows, cols;           /* panel grid; 0: one panel */
  int shared_y;                /* panels share the y axis: tic labels and ylabel only
                                * on the first column, panels close together */
  const rc_plot_panel *panels;
  size_t n_panels;
} rc_plot_figure;

/* A panel with every field empty/automatic (NAN ranges). */
void rc_plot_panel_init(rc_plot_panel *panel);
void rc_plot_figure_init(rc_plot_figure *fig, rc_plot_format format, unsigned width,
                         unsigned height);

/* The gnuplot exit status of a script whose terminal is not compiled in: the script
 * checks GPVAL_TERMINALS first, so a gnuplot without cairo fails recognisably. */
#define RC_PLOT_EXIT_NO_TERMINAL 3

/* Append to `out` a script that only checks that gnuplot has the format's terminal
 * (exiting RC_PLOT_EXIT_NO_TERMINAL when not). */
void rc_plot_check_script(rc_plot_format format, rc_buf *out);

/* Append to `out` the complete script drawing `fig` into the file `output`.
 * Returns 0, or -1 when out->failed (no memory). */
int rc_plot_script(const rc_plot_figure *fig, const char *output, rc_buf *out);

/* Titles wrap at spaces to fit their width: the number of characters of a line of
 * a figure `width` wide at `font_size` points in `format` (an average glyph is
 * about 0.6 of the font size wide), and `text` wrapped to lines of at most `columns`
 * characters (enhanced-text markup _ ^ { } not counted, UTF-8 counted as one),
 * appended to out. A word longer than a line is kept whole on a line of its own. */
size_t rc_plot_title_columns(rc_plot_format format, double width, double font_size);
void rc_plot_wrap(rc_buf *out, const char *text, size_t columns);

/* Characters of markup as the reader sees them (UTF-8 sequences one, _ ^ { } none). */
size_t rc_plot_shown_chars(const char *markup);

/* Rows for labels along an axis, so that none covers another (issue 15): label k
 * spans start[k] to start[k] + width[k] (in the axis's own measure: decades of a log
 * axis); taken in order of start, each goes into the lowest row whose last label
 * ends at least `gap` before it starts, else a new row. row[k] gets its row (0 the
 * lowest); returns the rows used. At most RC_PLOT_ROW_LABELS labels. */
#define RC_PLOT_ROW_LABELS 16
size_t rc_plot_label_rows(const double *start, const double *width, size_t n, double gap,
                          size_t *row);

/* "figs/a.png" -> "figs/a.gp": the script's name beside an image. malloc'd; NULL when
 * out of memory. */
char *rc_plot_script_name(const char *image_path);

/* Tics at 1, 2 and 5 of every decade in [lo, hi], the way a ride engineer reads a
 * log frequency axis (0.5, 1, 2, 5 Hz, not only the decades); at[] holds 40 and the
 * count is returned. */
size_t rc_plot_log_tics_125(double lo, double hi, double *at);

#endif
