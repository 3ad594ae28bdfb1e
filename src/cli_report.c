/* ridecomfort report: the paper's study of the vehicle in one command, a directory
 * of DOE tables, figures and summary.md. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "buf.h"
#include "cli.h"
#include "cli_figure.h"
#include "gnuplot.h"
#include "provenance.h"
#include "report.h"

#define REPORT_MAX_SPEEDS RC_REPORT_MAX_SPEEDS
/* The audit's full factorial (8192 runs a speed) is on unless --no-audit: at 3 speeds
 * it takes the report from 2.9 to 4.1 s wall on a quiet 2-core machine, within the 5 s
 * target, though it doubles the CPU time (BENCHMARKS.md). */
#define RC_REPORT_AUDIT_DEFAULT 1

/* What the report wrote, for the progress lines and summary.md's file list. */
typedef struct {
  const char *dir;
  size_t done, total;
  char names[64][64];
  size_t n_names;
} report_log;

static void progress(report_log *log, const char *name)
{
  if (log->n_names < sizeof log->names / sizeof log->names[0])
    snprintf(log->names[log->n_names++], sizeof log->names[0], "%s", name);
  fprintf(stderr, "report: %2zu/%zu %s\n", ++log->done, log->total, name);
}

static int write_text(report_log *log, const char *name, rc_buf *b)
{
  char path[4096];
  rc_io_join(path, sizeof path, log->dir, name);
  if (b->failed)
    return rc_error("report: out of memory"), RC_EXIT_FAILURE;
  if (rc_write_file_atomic(path, b->data ? b->data : "", b->length))
    return RC_EXIT_FAILURE;
  progress(log, name);
  return RC_EXIT_OK;
}

static void csv_number(rc_buf *b, double x)
{
  rc_buf_puts(b, ",");
  rc_buf_number(b, x);
}

/* rc_num's shortest text that reads back exactly, as `doe -o` writes responses.csv. */
static void csv_exact(rc_buf *b, double x)
{
  rc_buf_puts(b, ",");
  rc_buf_num(b, x);
}

static void csv_design_header(rc_buf *b, const rc_design *d)
{
  for (size_t c = 0; c < d->n_cols; ++c)
    rc_buf_printf(b, ",%s", d->name[c]);
}

static void csv_levels(rc_buf *b, const rc_design *d, size_t r)
{
  for (size_t c = 0; c < d->n_cols; ++c)
    rc_buf_printf(b, ",%d", (int)d->levels[r * d->n_cols + c]);
}

/* design.csv, responses.csv and effects.csv, with the columns `ridecomfort doe -o`
 * writes (the DOE issue). The fits are left for the last response fitted. */
static int write_doe_tables(report_log *log, rc_fig_study *st, size_t n_speeds)
{
  rc_buf b;
  rc_buf_init(&b);
  const rc_design *d = st[0].d;
  rc_buf_puts(&b, "run,std");   /* std empty when unknown, as `doe -o` writes it */
  csv_design_header(&b, d);
  rc_buf_puts(&b, "\n");
  for (size_t r = 0; r < d->n_runs; ++r) {
    rc_buf_printf(&b, "%zu,", d->run[r]);
    if (d->std[r])
      rc_buf_printf(&b, "%zu", d->std[r]);
    csv_levels(&b, d, r);
    rc_buf_puts(&b, "\n");
  }
  int rc = write_text(log, "design.csv", &b);
  rc_buf_free(&b);

  rc_buf_puts(&b, "run,speed_kmh");
  csv_design_header(&b, d);
  for (size_t k = 0; k < RC_N_RESPONSES; ++k)
    rc_buf_printf(&b, ",%s", rc_response_names[k]);
  rc_buf_puts(&b, "\n");
  for (size_t r = 0; r < d->n_runs; ++r)   /* run by run, as `doe -o` writes it */
    for (size_t v = 0; v < n_speeds; ++v) {
      rc_buf_printf(&b, "%zu", d->run[r]);
      csv_number(&b, st[v].speed_kmh);
      csv_levels(&b, d, r);
      for (size_t k = 0; k < RC_N_RESPONSES; ++k)
        csv_exact(&b, rc_fig_study_y(&st[v], k)[r]);
      rc_buf_puts(&b, "\n");
    }
  if (rc == RC_EXIT_OK)
    rc = write_text(log, "responses.csv", &b);
  rc_buf_free(&b);

  rc_buf_puts(&b, "response,speed_kmh,factor,effect,coefficient,se,t,p,significant\n");
  for (size_t k = 0; k < RC_N_RESPONSES && rc == RC_EXIT_OK; ++k)   /* as `doe -o` */
    for (size_t v = 0; v < n_speeds; ++v) {
      rc_status s = rc_fig_study_fit(&st[v], k);
      if (s != RC_OK) {
        rc_error("report: the analysis failed: %s", rc_strerror(s));
        rc = RC_EXIT_FAILURE;
        break;
      }
      for (size_t c = 0; c < d->n_cols; ++c) {
        int j = rc_doe_fit_find(st[v].fit, (uint64_t)1 << c);
        if (j < 0)
          continue;
        const rc_doe_term *t = &st[v].fit->terms[j];
        rc_buf_printf(&b, "%s", rc_response_names[k]);
        csv_number(&b, st[v].speed_kmh);
        rc_buf_printf(&b, ",%s", d->name[c]);
        csv_exact(&b, t->effect);
        csv_exact(&b, t->coef);
        csv_exact(&b, t->se);
        csv_exact(&b, t->t);
        csv_exact(&b, t->p);
        rc_buf_printf(&b, ",%d\n", t->significant);
      }
    }
  if (rc == RC_EXIT_OK)
    rc = write_text(log, "effects.csv", &b);
  rc_buf_free(&b);
  return rc;
}

/* modes.csv, and the modes' table in the report. */
static int write_modes(report_log *log, const rc_modal *modal, rc_doc *doc)
{
  rc_mode modes[RC_NDOF];
  rc_modal_modes(modal, modes);
  rc_buf b;
  rc_buf_init(&b);
  rc_buf_puts(&b, "mode,damped_hz,natural_hz,damping_ratio,dominant_dof,energy_share\n");
  rc_doc_table(doc, "rrrrlr", "mode\tdamped (Hz)\tnatural (Hz)\tdamping ratio\tdominant DOF\t"
               "energy share");
  for (size_t i = 0; i < RC_NDOF; ++i) {
    const rc_mode *m = &modes[i];
    const char *dof = m->dominant_dof >= 0 && m->dominant_dof < RC_NDOF
                          ? rc_dof_names[m->dominant_dof] : "?";
    rc_buf_printf(&b, "%zu", i + 1);
    csv_exact(&b, m->freq_hz);
    csv_exact(&b, m->natural_hz);
    csv_exact(&b, m->damping_ratio);
    rc_buf_printf(&b, ",%s", dof);
    csv_exact(&b, m->energy_share);
    rc_buf_puts(&b, "\n");
    char damped[16];
    snprintf(damped, sizeof damped, m->freq_hz > 0 ? "%.2f" : "overdamped", m->freq_hz);
    rc_doc_row(doc, "%zu\t%s\t%.2f\t%.3f\t%s\t%.0f %%", i + 1, damped, m->natural_hz,
               m->damping_ratio, dof, 100 * m->energy_share);
  }
  int rc = write_text(log, "modes.csv", &b);
  rc_buf_free(&b);
  return rc;
}

/* "a little uncomfortable, fairly uncomfortable": ISO 2631-1 Annex C's bands overlap. */
static void comfort_words(double a, char *buf, size_t size)
{
  unsigned bands = rc_comfort_bands(a);
  size_t n = 0;
  buf[0] = '\0';
  for (int k = 0; k < RC_N_COMFORT; ++k)
    if (bands & (1u << k))
      n += (size_t)snprintf(buf + n, n < size ? size - n : 0, "%s%s", n ? ", " : "",
                            rc_comfort_names[k]);
}

/* What an Annex C label is attached to (rc_cli_comfort_basis, as eval prints it
 * under its values), as one sentence for the document. */
static const char *comfort_basis(rc_weighting w, char *buf, size_t size)
{
  FILE *f = fmemopen(buf, size, "w");
  buf[0] = '\0';
  if (!f)
    return buf;
  rc_cli_comfort_basis(w, "", f);
  fclose(f);
  buf[size - 1] = '\0';
  for (char *c = buf; *c; ++c)
    if (*c == '\n')
      *c = c[1] ? ' ' : '\0';
  buf[0] = (char)(buf[0] == 'c' ? 'C' : buf[0]);   /* "comfort reactions ..." opens it */
  return buf;
}

/* What the report has to say it from. */
typedef struct {
  rc_doc *doc;
  rc_fig_engine *e;
  rc_fig_study *st;
  const double *speeds;
  size_t n;
  const rc_report_levers *levers;
  const rc_provenance *prov;
  rc_report_audit *audit;   /* NULL: not asked for (--audit) */
  char vehicle[256];
  char prov_line[RC_PROVENANCE_COMMAND_MAX + 256];
} report_ctx;

static const char *road_text(const rc_cli_model *m, char *buf, size_t size)
{
  snprintf(buf, size, "ISO 8608 %s%s (G_d(n0) = %.3g m^3 per cycle/m at n0 = 0.1 cycle/m, "
           "w = %g)", strcmp(m->road, "custom") ? "class " : "", m->road, m->cond.gd0,
           m->cond.waviness);
  return buf;
}

/* The ride at each speed, with ISO 2631-1 Annex C's reaction: the seat's, and the
 * rail's as guidance only (rc_cli_comfort_basis says why). */
static void emit_ride(report_ctx *r)
{
  const rc_cli_model *m = &r->e->o->m;
  const rc_report_levers *L = r->levers;
  const int weighted = m->cond.weighting != RC_WEIGHT_NONE;
  const char *w = rc_weighting_labels[m->cond.weighting];
  char basis[1024];
  rc_doc_heading(r->doc, 3, "The ride");
  if (weighted)
    rc_doc_para(r->doc, "Seat a_w: the %s-weighted r.m.s. of the vertical acceleration at the "
                "seat-occupant interface (z_d, eq. 17), %g-%g Hz; rail a_w: the same at the "
                "seat's mounting point (eq. 4). %s", w, m->cond.f1, m->cond.f2,
                comfort_basis(m->cond.weighting, basis, sizeof basis));
  else
    rc_doc_para(r->doc, "Seat a_w here is unweighted (--weighting none): ISO 2631-1's comfort "
                "reactions apply to weighted values only, so none is given.");
  if (weighted)
    rc_doc_table(r->doc, "rrlrl", "speed (km/h)\tseat a_w (m/s^2)\tcomfort reaction (seat "
                 "surface z_d, %s)\trail a_w (m/s^2)\trail reaction (%s), guidance only", w, w);
  else
    rc_doc_table(r->doc, "rrr", "speed (km/h)\tseat r.m.s. (m/s^2)\trail r.m.s. (m/s^2)");
  for (size_t v = 0; v < r->n; ++v) {
    char words[160], rail[160];
    comfort_words(L->nominal[v].seat, words, sizeof words);
    comfort_words(L->nominal[v].rail, rail, sizeof rail);
    if (weighted)
      rc_doc_row(r->doc, "%g\t%.4f\t%s\t%.4f\t%s (guidance only)", r->speeds[v],
                 L->nominal[v].seat, words, L->nominal[v].rail, rail);
    else
      rc_doc_row(r->doc, "%g\t%.4f\t%.4f", r->speeds[v], L->nominal[v].seat, L->nominal[v].rail);
  }
  if (!weighted)
    return;
  const double calm = rc_comfort_upper[0];   /* "not uncomfortable" below 0.315 m/s^2 */
  const size_t best = L->order[0];
  for (size_t v = 0; v < r->n; ++v) {
    const double seat = L->nominal[v].seat;
    if (seat < calm)
      continue;
    const double need = 100 * (calm / seat - 1);
    const double lever = fmin(rc_report_lever_change(L, best, 0, v),
                              rc_report_lever_change(L, best, 1, v));
    rc_doc_item(r->doc, "At %g km/h the seat is above \"%s\" (%.4f m/s^2, %s-weighted at the "
                "seat surface): it must fall %.1f %% to reach %.3f m/s^2. **Recommendation:** "
                "%s; the strongest lever alone, %s, gives %+.1f %%.", r->speeds[v],
                rc_comfort_names[0], seat, w, -need, calm,
                lever <= need ? "one lever is enough" : "combine levers (below)",
                rc_factor_table[best].name, lever);
  }
  size_t calm_speeds = 0;
  for (size_t v = 0; v < r->n; ++v)
    calm_speeds += L->nominal[v].seat < calm;
  if (calm_speeds == r->n)
    rc_doc_item(r->doc, "The seat is \"%s\" (%s-weighted at the seat surface) at every speed. "
                "**Recommendation:** keep the design; use the levers below only against the "
                "trade-offs.", rc_comfort_names[0], w);
}

static void emit_provenance(report_ctx *r)
{
  const rc_provenance *p = r->prov;
  rc_doc_heading(r->doc, 2, "Provenance");
  rc_doc_item(r->doc, "Program: ridecomfort %s", p->version);
  rc_doc_item(r->doc, "Command: `%s`", p->command);
  rc_doc_item(r->doc, "Parameter set: SHA-256 `%s` of its canonical text "
              "(`ridecomfort params --dump` with the same vehicle options, piped through "
              "`awk '!/^#/ && NF && $1 != \"name\" {print $1 \"=\" $3}' | sha256sum`)", p->params_sha256);
  rc_doc_item(r->doc, "Date: %s", p->date);
}

/* The vehicle: its name, conditions and the parameter table (from param_table.h). */
static void emit_vehicle(report_ctx *r)
{
  const rc_cli_model *m = &r->e->o->m;
  char road[256];
  rc_doc_heading(r->doc, 2, "Vehicle: %s", r->vehicle);
  rc_buf src;
  rc_buf_init(&src);
  if (!m->n_files && !m->n_sets && !m->n_levels)
    rc_buf_puts(&src, "the default vehicle (share/vehicles/suv.params)");
  for (size_t i = 0; i < m->n_files; ++i)
    rc_buf_printf(&src, "%s`%s`", i ? ", " : "", m->files[i]);
  for (size_t i = 0; i < m->n_sets; ++i)
    rc_buf_printf(&src, "%s`--set %s`", i || m->n_files ? ", " : "", m->sets[i]);
  for (size_t i = 0; i < m->n_levels; ++i)
    rc_buf_printf(&src, "%s`--level %s`", i || m->n_files || m->n_sets ? ", " : "", m->levels[i]);
  rc_doc_para(r->doc, "Vehicle: %s.  \nRoad: %s.  \nWeighting: %s, band %g-%g Hz.",
              src.data ? src.data : "", road_text(m, road, sizeof road),
              rc_weighting_names[m->cond.weighting], m->cond.f1, m->cond.f2);
  rc_buf_free(&src);
  rc_params nominal;
  rc_params_default(&nominal);
  rc_doc_para(r->doc, "Parameters (**bold**: differs from the default vehicle):");
  rc_doc_table(r->doc, "lrlllr", "name\tvalue\tunit\tmeaning\tDOE factor\tdefault");
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    const rc_param_info *pi = &rc_param_table[i];
    const double v = rc_params_get(&m->params, i), d = rc_params_get(&nominal, i);
    char num[RC_NUM_SIZE], def[RC_NUM_SIZE];
    rc_num(num, v);
    rc_num(def, d);
    const char *mark = v != d ? "**" : "";
    rc_doc_row(r->doc, "%s%s%s\t%s%s%s\t%s\t%s\t%s\t%s", mark, pi->name, mark, mark, num, mark,
               pi->unit, pi->description,
               pi->factor == RC_FACTOR_NONE ? "" : rc_factor_table[pi->factor].name, def);
  }
}

/* The vehicle's own properties: static equilibrium and modes. */
static int emit_properties(report_ctx *r, report_log *log)
{
  const rc_static *st = rc_modal_static(r->e->modal);
  rc_doc_heading(r->doc, 2, "Properties of the vehicle");
  rc_doc_para(r->doc, "At rest (K x = f_g): weight %.0f N, %.1f %% on the front axle, %.1f %% "
              "on the left wheels; static wheel loads %.0f / %.0f / %.0f / %.0f N (%s / %s / "
              "%s / %s); seat sag %.1f mm.", st->weight, 100 * st->front_share,
              100 * st->left_share, st->wheel_load[0], st->wheel_load[1], st->wheel_load[2],
              st->wheel_load[3], rc_wheel_names[0], rc_wheel_names[1], rc_wheel_names[2],
              rc_wheel_names[3], 1e3 * st->seat_sag);
  rc_doc_para(r->doc, "Modes (modes.csv):");
  return write_modes(log, r->e->modal, r->doc);
}

/* A design's resolution as statisticians write it. */
static const char *roman(int resolution)
{
  static const char *const r[] = {"none", "I", "II", "III", "IV", "V", "VI", "VII", "VIII"};
  return resolution >= 0 && resolution <= 8 ? r[resolution] : "over VIII";
}

/* The DOE design and its properties (rc_design_check). */
static void emit_design(report_ctx *r)
{
  const rc_cli_model *m = &r->e->o->m;
  const rc_design *d = r->st[0].d;
  rc_design_props props;
  rc_doc_heading(r->doc, 2, "The experiment");
  if (rc_design_check(d, &props) != RC_OK)
    memset(&props, 0, sizeof props);
  rc_fig_study_fit(&r->st[0], 0);
  rc_doc_para(r->doc, "The paper's 2^(13-8) fractional factorial (generators `%s`), %zu runs "
              "in Table 1's run order, levels +-%g %% around this vehicle, at %s. "
              "Resolution %s, %s, %s: %s (%zu two-factor interactions are aliased with "
              "another term). "
              "Main-effects least squares: %g error degrees of freedom, alpha = %g, t crit = "
              "%.3f.", RC_DOE_PAPER_GENERATORS, d->n_runs, 100 * m->range, rc_cli_noun(r->n, "speed", "speeds"),
              roman(props.resolution), props.balanced ? "balanced" : "not balanced",
              props.orthogonal ? "orthogonal" : "not orthogonal",
              props.n_2fi_with_main ? "some main effects are aliased with two-factor interactions"
                                    : "main effects are clear of each other and of two-factor "
                                      "interactions", props.n_2fi_aliased,
              r->st[0].fit ? r->st[0].fit->df : NAN, r->st[0].fit ? r->st[0].fit->alpha : NAN,
              r->st[0].fit ? r->st[0].fit->t_crit : NAN);
}

/* "(raising it 30 % raises the r.m.s. by 0.015 to 0.029 m/s^2)": the coefficient
 * b_j is the change from level 0 to +1; its size over the speeds, its sign when the
 * speeds agree. */
static void md_direction(rc_buf *md, double (*b)[RC_DOE_MAX_COLS], size_t n, size_t c,
                         double range, const char *unit)
{
  double lo = INFINITY, hi = 0;
  int up = 0, down = 0;
  for (size_t v = 0; v < n; ++v) {
    lo = fmin(lo, fabs(b[v][c]));
    hi = fmax(hi, fabs(b[v][c]));
    up += b[v][c] > 0;
    down += b[v][c] < 0;
  }
  const char *verb = up && down ? "changes" : up ? "raises" : "lowers";
  if (hi - lo <= 0.05 * hi)
    rc_buf_printf(md, " (raising it %g %% %s the r.m.s. by about %.2g %s)", 100 * range, verb,
                  hi, unit);
  else
    rc_buf_printf(md, " (raising it %g %% %s the r.m.s. by %.2g to %.2g %s)", 100 * range,
                  verb, lo, hi, unit);
}

/* " (at 30 and 90 km/h)": the speeds where factor c is significant. */
static void md_speeds(rc_buf *md, int (*sig)[RC_DOE_MAX_COLS], const double *speeds, size_t n,
                      size_t c)
{
  size_t count = 0, k = 0;
  for (size_t v = 0; v < n; ++v)
    count += (size_t)sig[v][c];
  rc_buf_puts(md, " (at ");
  for (size_t v = 0; v < n; ++v)
    if (sig[v][c]) {
      ++k;
      rc_buf_printf(md, "%s%g", k == 1 ? "" : k == count ? " and " : ", ", speeds[v]);
    }
  rc_buf_puts(md, " km/h)");
}

/* A table of `lead` columns (aligned `lead_align`), then one a speed, "<head>30
 * km/h", each aligned `a`. row is the caller's buffer for the rows, left empty. */
static void speed_table(rc_doc *doc, const double *speeds, size_t n, rc_buf *row,
                        const char *lead_align, const char *lead, char a, const char *head)
{
  char align[REPORT_MAX_SPEEDS + 8];
  size_t used = (size_t)snprintf(align, sizeof align, "%s", lead_align);
  row->length = 0;
  rc_buf_puts(row, lead);
  for (size_t v = 0; v < n && used + 1 < sizeof align; ++v) {
    rc_buf_printf(row, "\t%s%g km/h", head, speeds[v]);
    align[used++] = a;
  }
  align[used] = '\0';
  rc_doc_table(doc, align, "%s", row->data ? row->data : "");
  row->length = 0;
}

/* One response across the speeds: a table of t ranked by the largest |t|, then in
 * words which factors matter at every speed, at some, and which way they act. */
/* One response's analysis at each speed, as the findings read it. */
typedef struct {
  double t[REPORT_MAX_SPEEDS][RC_DOE_MAX_COLS];   /* standardized effects */
  double b[REPORT_MAX_SPEEDS][RC_DOE_MAX_COLS];   /* coefficients: level 0 to +1 */
  int sig[REPORT_MAX_SPEEDS][RC_DOE_MAX_COLS];
  double tcrit[REPORT_MAX_SPEEDS];
  char summary[REPORT_MAX_SPEEDS][1024];          /* rc_doe_summary's sentence */
  size_t order[RC_DOE_MAX_COLS];                  /* factors by the largest |t| at any speed */
  const char *unit;
} findings;

/* Fit response k at every speed into *f and rank its factors. */
static int findings_fit(report_ctx *r, size_t k, findings *f)
{
  const size_t nc = r->st[0].d->n_cols;
  f->unit = rc_output_units[rc_response_outputs[k]];
  for (size_t v = 0; v < r->n; ++v) {
    rc_fig_study *st = &r->st[v];
    if (rc_fig_study_fit(st, k) != RC_OK)
      return rc_error("report: the analysis failed"), RC_EXIT_FAILURE;
    f->tcrit[v] = st->fit->t_crit;
    for (size_t c = 0; c < nc; ++c) {
      const int j = rc_doe_fit_find(st->fit, (uint64_t)1 << c);
      f->t[v][c] = j >= 0 ? st->fit->terms[j].t : NAN;
      f->b[v][c] = j >= 0 ? st->fit->terms[j].coef : NAN;
      f->sig[v][c] = j >= 0 && st->fit->terms[j].significant;
    }
    rc_doe_summary(st->fit, st->d, rc_response_names[k], r->speeds[v], r->e->o->m.range, f->unit,
                   f->summary[v], sizeof f->summary[v]);
  }
  double key[RC_DOE_MAX_COLS];
  for (size_t c = 0; c < nc; ++c) {
    f->order[c] = c;
    key[c] = 0;
    for (size_t v = 0; v < r->n; ++v)
      key[c] = fmax(key[c], isnan(f->t[v][c]) ? 0 : fabs(f->t[v][c]));
  }
  for (size_t i = 1; i < nc; ++i)   /* insertion sort: stable, ties keep design order */
    for (size_t j = i; j > 0 && key[f->order[j]] > key[f->order[j - 1]]; --j) {
      const size_t tmp = f->order[j];
      f->order[j] = f->order[j - 1];
      f->order[j - 1] = tmp;
    }
  return RC_EXIT_OK;
}

/* The table of t by rank, one column a speed, bold where significant, t crit last. */
static void findings_table(report_ctx *r, const findings *f, rc_buf *row)
{
  const rc_design *d = r->st[0].d;
  speed_table(r->doc, r->speeds, r->n, row, "rl", "rank\tfactor", 'r', "t @ ");
  for (size_t i = 0; i < d->n_cols; ++i) {
    const size_t c = f->order[i];
    row->length = 0;
    rc_buf_printf(row, "%zu\t%s", i + 1, d->name[c]);
    for (size_t v = 0; v < r->n; ++v)
      rc_buf_printf(row, f->sig[v][c] ? "\t**%+.2f**" : "\t%+.2f", f->t[v][c]);
    rc_doc_row(r->doc, "%s", row->data);
  }
  row->length = 0;
  rc_buf_puts(row, "\tt crit");
  for (size_t v = 0; v < r->n; ++v)
    rc_buf_printf(row, "\t%.3f", f->tcrit[v]);
  rc_doc_row(r->doc, "%s", row->data);
}

/* In words: the factors significant at every speed (and which way they act), at some
 * speeds only (which), and never. */
static void findings_words(report_ctx *r, findings *f, rc_buf *row)
{
  static const char *const group[3] = {"Significant at every speed",
                                       "Significant at some speeds only", "Never significant"};
  const rc_design *d = r->st[0].d;
  const size_t n = r->n;
  for (int g = 0; g < 3; ++g) {
    size_t listed = 0;
    row->length = 0;
    rc_buf_printf(row, "%s: ", group[g]);
    for (size_t i = 0; i < d->n_cols; ++i) {
      const size_t c = f->order[i];
      size_t count = 0;
      for (size_t v = 0; v < n; ++v)
        count += (size_t)f->sig[v][c];
      const int in = g == 0 ? count == n : g == 1 ? count > 0 && count < n : count == 0;
      if (!in)
        continue;
      rc_buf_printf(row, "%s%s", listed++ ? ", " : "", d->name[c]);
      if (g == 0)
        md_direction(row, f->b, n, c, r->e->o->m.range, f->unit);
      if (g == 1)
        md_speeds(row, f->sig, r->speeds, n, c);
    }
    rc_buf_puts(row, listed ? "." : "none.");
    rc_doc_item(r->doc, "%s", row->data);
  }
}

/* Each speed's summary sentence and, for seat and rail, its Pareto and main-effects
 * figures. */
static void findings_speeds(report_ctx *r, size_t k, const findings *f)
{
  for (size_t v = 0; v < r->n; ++v) {
    const double speed = r->speeds[v];
    rc_doc_heading(r->doc, 3, "%s at %g km/h", rc_response_words[k], speed);
    rc_doc_para(r->doc, "%s", f->summary[v]);
    if (k >= 2)
      continue;
    char file[64], caption[1024];
    snprintf(file, sizeof file, "pareto-%s-%gkmh.png", rc_response_names[k], speed);
    snprintf(caption, sizeof caption, "Pareto chart of the standardized effects on the %s a_w "
             "at %g km/h, %s: the reference line is t crit at alpha 0.05", rc_response_words[k],
             speed, r->vehicle);
    rc_doc_figure(r->doc, file, caption, r->prov_line);
    snprintf(file, sizeof file, "effects-%s-%gkmh.png", rc_response_names[k], speed);
    snprintf(caption, sizeof caption, "Main effects on the %s a_w at %g km/h, %s: the mean "
             "response at each level of each factor", rc_response_words[k], speed, r->vehicle);
    rc_doc_figure(r->doc, file, caption, r->prov_line);
  }
}

static int emit_findings(report_ctx *r, size_t k)
{
  findings f;
  if (findings_fit(r, k, &f) != RC_EXIT_OK)
    return RC_EXIT_FAILURE;
  rc_doc_heading(r->doc, 2, "%s%s", rc_response_words[k],
                 k < 2 ? " (weighted r.m.s.)" : " (unweighted r.m.s.)");
  rc_doc_para(r->doc, "Standardized effects t, ranked by the largest |t| at any speed; "
              "**bold** is significant.");
  rc_buf row;
  rc_buf_init(&row);
  findings_table(r, &f, &row);
  findings_words(r, &f, &row);
  const int failed = row.failed;
  rc_buf_free(&row);
  findings_speeds(r, k, &f);
  return failed ? RC_EXIT_FAILURE : RC_EXIT_OK;
}

/* The other responses in one table: their significant factors at each speed, by
 * decreasing |t| (effects.csv has every number). */
static int emit_other_responses(report_ctx *r)
{
  rc_doc_heading(r->doc, 2, "The other responses");
  rc_doc_para(r->doc, "Significant factors (alpha 0.05) of every other response of the "
              "experiment, strongest first, with t; effects.csv has every effect.");
  rc_buf row;
  rc_buf_init(&row);
  speed_table(r->doc, r->speeds, r->n, &row, "l", "response", 'l', "");
  for (size_t k = 2; k < RC_N_RESPONSES; ++k) {
    row.length = 0;
    rc_buf_printf(&row, "%s (%s, %s)", rc_response_names[k], rc_response_words[k],
                  rc_output_units[rc_response_outputs[k]]);
    for (size_t v = 0; v < r->n; ++v) {
      if (rc_fig_study_fit(&r->st[v], k) != RC_OK) {
        rc_buf_free(&row);
        return rc_error("report: the analysis failed"), RC_EXIT_FAILURE;
      }
      const rc_doe_fit *fit = r->st[v].fit;
      size_t order[RC_DOE_MAX_COLS], m = 0;
      for (size_t c = 0; c < r->st[v].d->n_cols; ++c) {
        int j = rc_doe_fit_find(fit, (uint64_t)1 << c);
        if (j < 0 || !fit->terms[j].significant)
          continue;
        size_t at = m++;   /* insertion by decreasing |t| */
        for (; at > 0 && fabs(fit->terms[order[at - 1]].t) < fabs(fit->terms[j].t); --at)
          order[at] = order[at - 1];
        order[at] = (size_t)j;
      }
      rc_buf_puts(&row, "\t");
      for (size_t i = 0; i < m; ++i) {
        const rc_doe_term *t = &fit->terms[order[i]];
        size_t c = 0;
        while (c + 1 < r->st[v].d->n_cols && !(t->term >> c & 1))
          ++c;
        rc_buf_printf(&row, "%s%s %+.1f", i ? ", " : "", r->st[v].d->name[c], t->t);
      }
      if (!m)
        rc_buf_puts(&row, "none");
    }
    rc_doc_row(r->doc, "%s", row.data);
  }
  int failed = row.failed;
  rc_buf_free(&row);
  return failed ? (rc_error("report: out of memory"), RC_EXIT_FAILURE) : RC_EXIT_OK;
}

/* Every figure of the report, after the DOE at each speed has run. */
static int report_figures(report_log *log, rc_fig_engine *e, rc_fig_opts *po, rc_fig_study *st,
                          const double *speeds, size_t n)
{
  char path[4096], name[64];
  for (size_t v = 0; v < n; ++v) {
    po->m.cond.speed_kmh = speeds[v];
    e->study = &st[v];
    static const struct { int kind; size_t response; const char *fmt; } figs[] = {
      {RC_FIG_PSD, 0, "psd-%gkmh.png"},
      {RC_FIG_PARETO, 0, "pareto-seat-%gkmh.png"},
      {RC_FIG_PARETO, 1, "pareto-rail-%gkmh.png"},
      {RC_FIG_EFFECTS, 0, "effects-seat-%gkmh.png"},
      {RC_FIG_EFFECTS, 1, "effects-rail-%gkmh.png"},
    };
    for (size_t i = 0; i < sizeof figs / sizeof figs[0]; ++i) {
      snprintf(name, sizeof name, figs[i].fmt, speeds[v]);
      rc_io_join(path, sizeof path, log->dir, name);
      po->response = figs[i].response;
      po->breakdown = figs[i].kind == RC_FIG_PSD;   /* bands, modes, cumulative a_w */
      if (rc_fig_draw(e, figs[i].kind, path, po->width, po->height, po->keep_script))
        return rc_error("%s", e->msg), RC_EXIT_FAILURE;
      progress(log, name);
    }
  }
  e->study = NULL;
  po->breakdown = 0;
  po->m.cond.speed_kmh = speeds[n / 2];
  static const struct { int kind; const char *name; } more[] = {
    {RC_FIG_SPEED, "speed.png"}, {RC_FIG_TRANSFER, "transfer.png"}, {RC_FIG_WEIGHTING, "weighting.png"},
    {RC_FIG_BREAKDOWN, "breakdown.png"}, {RC_FIG_EFFECTS_MAP, "effects-map-seat.png"},
  };
  for (size_t i = 0; i < sizeof more / sizeof more[0]; ++i) {
    rc_io_join(path, sizeof path, log->dir, more[i].name);
    if (rc_fig_draw(e, more[i].kind, path, po->width, po->height, po->keep_script))
      return rc_error("%s", e->msg), RC_EXIT_FAILURE;
    progress(log, more[i].name);
  }
  return RC_EXIT_OK;
}

/* The figures of the vehicle itself, captioned. */
static void emit_figures(report_ctx *r)
{
  const rc_cli_model *m = &r->e->o->m;
  const char *w = rc_weighting_labels[m->cond.weighting];
  char caption[1024], file[64];
  rc_doc_heading(r->doc, 2, "Figures of the vehicle");
  snprintf(caption, sizeof caption, "Seat and seat-rail a_w against speed, %s, road %s, %s "
           "weighting, %g-%g Hz", r->vehicle, m->road, w, m->cond.f1, m->cond.f2);
  rc_doc_figure(r->doc, "speed.png", caption, r->prov_line);
  for (size_t v = 0; v < r->n; ++v) {
    snprintf(file, sizeof file, "psd-%gkmh.png", r->speeds[v]);
    snprintf(caption, sizeof caption, "Acceleration PSD of seat and seat rail at %g km/h, %s, "
             "road %s, %s-weighted and unweighted, with the bands' shares of the seat's mean "
             "square, its strongest modes and the cumulative a_w", r->speeds[v], r->vehicle,
             m->road, w);
    rc_doc_figure(r->doc, file, caption, r->prov_line);
  }
  snprintf(caption, sizeof caption, "Transmissibility from each wheel input to the seat, %s",
           r->vehicle);
  rc_doc_figure(r->doc, "transfer.png", caption, r->prov_line);
  rc_doc_figure(r->doc, "weighting.png", "The frequency weightings (ISO 2631 / BS 6841)",
                r->prov_line);
}

/* Where a_w comes from (issue 15 item 1, report_breakdown.c), with its figure. */
static int emit_breakdown(report_ctx *r)
{
  rc_doc_heading(r->doc, 2, "Where a_w comes from");
  rc_report_run run = {&r->e->o->m, r->st, r->speeds, r->n, r->levers};
  rc_status s = rc_report_breakdown_emit(r->doc, &run, r->e->ev, r->e->modal);
  if (s != RC_OK)
    return rc_error("report: the breakdown failed: %s", rc_strerror(s)), RC_EXIT_FAILURE;
  char caption[1024];
  snprintf(caption, sizeof caption, "Band shares of the seat and seat-rail mean square at each "
           "speed, %s, road %s", r->vehicle, r->e->o->m.road);
  rc_doc_figure(r->doc, "breakdown.png", caption, r->prov_line);
  return RC_EXIT_OK;
}

/* "Can the 32-run study be trusted?" (issue 14 item 4): the audit's verdicts
 * (report_audit.c) and the effects map, where the ranking of the factors moves with
 * speed. */
static void emit_trust(report_ctx *r)
{
  const rc_cli_model *m = &r->e->o->m;
  rc_doc_heading(r->doc, 2, "Can the 32-run study be trusted?");
  if (r->audit) {
    rc_report_audit_emit(r->doc, r->audit);
  } else {
    rc_buf list;
    rc_buf_init(&list);
    for (size_t v = 0; v < r->n; ++v)
      rc_buf_printf(&list, "%s%g", v ? "," : "", r->speeds[v]);
    rc_doc_para(r->doc, "The audit against the full 8192-run factorial was left out "
                "(--no-audit): `report` without it adds it here, `ridecomfort doe audit "
                "--speeds %s` gives it alone (each some seconds more at 3 speeds).", list.data ? list.data : "");
    rc_buf_free(&list);
  }
  char caption[1024];
  snprintf(caption, sizeof caption, "Main effects of the paper's 32 runs on the seat a_w "
           "against speed, 10-150 km/h, each speed scaled by its largest |effect| (dots: the "
           "largest), %s, road %s, %s weighting: a dashed line where the largest changes",
           r->vehicle, m->road, rc_weighting_labels[m->cond.weighting]);
  rc_doc_figure(r->doc, "effects-map-seat.png", caption, r->prov_line);
}

/* The executive summary's line on the audit. */
static void emit_trust_summary(report_ctx *r)
{
  if (!r->audit)
    return;
  size_t reliable, all = rc_report_audit_count(r->audit, &reliable);
  rc_doc_heading(r->doc, 3, "The 32-run study");
  rc_doc_para(r->doc, "Against the full 8192-run factorial, the paper's 32-run study is "
              "reliable for seat and rail in %zu of %zu cases (a response at a speed); "
              "\"Can the 32-run study be trusted?\" gives each verdict and its reasons.",
              reliable, all);
}

static int report_document(report_log *log, report_ctx *r)
{
  const rc_cli_model *m = &r->e->o->m;
  rc_doc_heading(r->doc, 1, "Ride comfort report: %s", r->vehicle);
  rc_doc_para(r->doc, "%s", r->prov_line);
  rc_doc_heading(r->doc, 2, "Executive summary");
  emit_ride(r);
  rc_report_levers_emit(r->doc, r->levers, 3);
  emit_trust_summary(r);
  emit_vehicle(r);
  int rc = emit_properties(r, log);
  emit_design(r);
  for (size_t k = 0; k < 2 && rc == RC_EXIT_OK; ++k)   /* seat and rail in full */
    rc = emit_findings(r, k);
  if (rc == RC_EXIT_OK)
    rc = emit_other_responses(r);
  if (rc == RC_EXIT_OK)
    emit_trust(r);
  if (rc == RC_EXIT_OK)
    rc = emit_breakdown(r);
  rc_report_run run = {m, r->st, r->speeds, r->n, r->levers};
  if (rc == RC_EXIT_OK && rc_report_paper_emit(r->doc, &run) != RC_OK)
    rc = (rc_error("report: the comparison with the paper failed"), RC_EXIT_FAILURE);
  emit_figures(r);
  emit_provenance(r);
  return rc;
}

/* summary.md and report.html from the one document; the file list closes both. */
static int report_write(report_log *log, report_ctx *r)
{
  rc_doc_heading(r->doc, 2, "Files");
  for (size_t i = 0; i < log->n_names; ++i)
    rc_doc_item(r->doc, "[%s](%s)", log->names[i], log->names[i]);
  rc_doc_item(r->doc, "[summary.md](summary.md): this report as text");
  rc_doc_item(r->doc, "[report.html](report.html): this report with its figures, one file");
  rc_buf md, html;
  rc_buf_init(&md);
  rc_buf_init(&html);
  char msg[4200], title[600];
  rc_doc_markdown(r->doc, &md);
  snprintf(title, sizeof title, "Ride comfort report: %s", r->vehicle);
  int rc = rc_doc_failed(r->doc) ? (rc_error("report: out of memory"), RC_EXIT_FAILURE) : RC_EXIT_OK;
  if (rc == RC_EXIT_OK && rc_doc_html(r->doc, title, log->dir, &html, msg, sizeof msg))
    rc = (rc_error("report: report.html: %s", msg), RC_EXIT_FAILURE);
  if (rc == RC_EXIT_OK)
    rc = write_text(log, "report.html", &html);
  if (rc == RC_EXIT_OK)
    rc = write_text(log, "summary.md", &md);
  rc_buf_free(&md);
  rc_buf_free(&html);
  return rc;
}

static const char report_usage[] =
    "Usage: ridecomfort report -o DIR [MODEL OPTION]... [OPTION]...\n"
    "The paper's study of the vehicle in one command: DIR gets the DOE tables\n"
    "(design.csv, responses.csv, effects.csv), Pareto and main-effects plots of seat\n"
    "and rail and a PSD plot at each speed (default 30, 60 and 90 km/h; --speed takes\n"
    "a list), r.m.s. against speed, transmissibility, the weightings, the modes\n"
    "(modes.csv), and the report itself twice: report.html, one self-contained file\n"
    "with every figure inside that prints on A4, and summary.md, the same as text.\n"
    "It opens with an executive summary (the ride and its comfort reaction, the three\n"
    "strongest levers run at +-30 % (the --range step), their trade-offs, a\n"
    "recommendation each), then the vehicle, its parameters, the experiment, the\n"
    "findings, whether the 32-run study can be trusted (the effects map against\n"
    "speed; doe audit's verdicts for seat and rail), the comparison\n"
    "with the paper and the provenance (version, command line, parameter hash, date;\n"
    "the date is SOURCE_DATE_EPOCH when that is set).\n"
    "Needs gnuplot (Debian package " RC_GNUPLOT_PACKAGE ").\n\n"
    "Options:\n"
    "  -o, --output DIR       the directory, built beside it and renamed into place\n"
    "                         when complete; missing parent directories are made; an\n"
    "                         existing DIR must be an empty directory\n"
    "      --force            replace an existing DIR whole (no stale file is left);\n"
    "                         a file or symbolic link named DIR is never replaced\n"
    "      --no-audit         leave out doe audit's verdicts, which run the full 2^13\n"
    "                         factorial (8192 runs a speed) on a thread beside the\n"
    "                         figures and double the report's CPU time (--audit, the\n"
    "                         default, keeps them)\n"
    "      --size WxH         every figure's size in pixels\n"
    "      --keep-script      keep each figure's gnuplot script (.gp) beside it\n"
    "      --gnuplot-timeout S  stop gnuplot after S seconds a figure (default 30;\n"
    "                         also RC_GNUPLOT_TIMEOUT)\n"
    "  -h, --help             show this help and exit\n\n";

static int parse_report_args(rc_fig_opts *o, int argc, char **argv, int *force,
                             int *speeds_given, int *audit)
{
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      fputs(report_usage, stdout);
      fputs(rc_cli_model_help, stdout);
      return -2;
    }
    if (!strcmp(argv[i], "--force")) {
      *force = 1;
      continue;
    }
    if (!strcmp(argv[i], "--audit") || !strcmp(argv[i], "--no-audit")) {
      *audit = argv[i][2] == 'a';
      continue;
    }
    if (!strncmp(argv[i], "--speed", 7) && (argv[i][7] == '\0' || argv[i][7] == '='))
      *speeds_given = 1;
    int r = rc_fig_common_option(o, argc, argv, &i);
    if (r < 0)
      return RC_EXIT_USAGE;
    if (r > 0)
      continue;
    rc_error("report: unknown option '%s'; see 'ridecomfort report --help'", argv[i]);
    return RC_EXIT_USAGE;
  }
  if (!o->output) {
    rc_error("report: -o DIR is required");
    return RC_EXIT_USAGE;
  }
  int st = rc_cli_model_finish(&o->m);
  if (st == RC_EXIT_OK && rc_conditions_check(&o->m.cond) != RC_OK) {
    rc_error("report: %s", rc_conditions_problem(&o->m.cond));
    st = RC_EXIT_USAGE;
  }
  if (st == RC_EXIT_OK && *speeds_given && o->m.n_speeds > REPORT_MAX_SPEEDS) {
    rc_error("--speed: a report takes at most %d speeds", REPORT_MAX_SPEEDS);
    st = RC_EXIT_USAGE;
  }
  return st;
}

static int report_run(rc_fig_opts *o, rc_fig_engine *e, rc_io_outdir *od, const double *speeds,
                      size_t n, const rc_provenance *prov, int want_audit)
{
  report_log log = {od->tmp, 0, 4 + 5 * n + 5 + 2, {{0}}, 0};
  /* first, so that its full factorial runs while the DOE and the figures are made */
  rc_report_audit *audit = want_audit ? rc_report_audit_start(&o->m.params, &o->m.cond,
                                                              o->m.range, speeds, n) : NULL;
  rc_fig_study st[REPORT_MAX_SPEEDS];
  memset(st, 0, sizeof st);
  rc_report_levers *levers = malloc(sizeof *levers);
  report_ctx *r = calloc(1, sizeof *r);
  int rc = levers && r && (r->doc = rc_doc_alloc()) && (audit || !want_audit)
               ? RC_EXIT_OK : (rc_error("out of memory"), RC_EXIT_FAILURE);
  rc_status s = RC_OK;
  if (rc == RC_EXIT_OK)
    s = rc_fig_study_run(st, n, speeds, &o->m.params, &o->m.cond, o->m.range, NULL);
  if (rc == RC_EXIT_OK && s == RC_OK)
    s = rc_report_levers_run(levers, &o->m.params, &o->m.cond, &o->m.limits, speeds, n,
                             o->m.range);
  if (s != RC_OK) {
    rc_error("report: the design of experiments failed: %s", rc_strerror(s));
    rc = RC_EXIT_FAILURE;
  }
  if (rc == RC_EXIT_OK) {
    *r = (report_ctx){.doc = r->doc, .e = e, .st = st, .speeds = speeds, .n = n,
                      .levers = levers, .prov = prov, .audit = audit};
    rc_provenance_vehicle(r->vehicle, sizeof r->vehicle, &o->m);
    rc_provenance_line(r->prov_line, sizeof r->prov_line, prov);
    rc = write_doe_tables(&log, st, n);
  }
  if (rc == RC_EXIT_OK)
    rc = report_figures(&log, e, o, st, speeds, n);
  size_t bad_run = SIZE_MAX;
  if (rc == RC_EXIT_OK && audit && (s = rc_report_audit_wait(audit, &bad_run)) != RC_OK) {
    if (bad_run != SIZE_MAX)
      rc_error("report: the audit's full factorial failed at run %zu: %s", bad_run + 1,
               rc_strerror(s));
    else
      rc_error("report: the audit failed: %s", rc_strerror(s));
    rc = RC_EXIT_FAILURE;
  }
  if (rc == RC_EXIT_OK)
    rc = report_document(&log, r);
  if (rc == RC_EXIT_OK)
    rc = report_write(&log, r);
  if (r)
    rc_doc_free(r->doc);
  free(r);
  free(levers);
  rc_report_audit_free(audit);
  for (size_t v = 0; v < n; ++v)
    rc_fig_study_free(&st[v]);
  if (rc == RC_EXIT_OK)
    rc = rc_io_outdir_commit(od, "report");
  if (rc == RC_EXIT_OK) {
    char path[4096];
    rc_io_join(path, sizeof path, o->output, "summary.md");
    printf("%s\n", path);
  }
  return rc;
}

int rc_cmd_report(int argc, char **argv)
{
  rc_fig_opts *o = malloc(sizeof *o);
  rc_fig_engine *e = malloc(sizeof *e);
  if (!o || !e) {
    free(o);
    free(e);
    return rc_error("out of memory"), RC_EXIT_FAILURE;
  }
  rc_fig_opts_init(o);
  o->m.max_speeds = RC_MAX_SPEEDS;
  int force = 0, speeds_given = 0, audit = RC_REPORT_AUDIT_DEFAULT;
  int rc = parse_report_args(o, argc, argv, &force, &speeds_given, &audit);
  rc_provenance prov;
  if (rc == RC_EXIT_OK && rc_provenance_init(&prov, argc, argv, &o->m.params)) {
    rc_error("report: SOURCE_DATE_EPOCH: '%s' is not a number of seconds",
             getenv("SOURCE_DATE_EPOCH"));
    rc = RC_EXIT_USAGE;
  }
  if (rc == RC_EXIT_OK && rc_gnuplot_check(RC_PLOT_PNG, e->msg, sizeof e->msg)) {
    rc_error("%s", e->msg);   /* before DIR is made: a failed report leaves nothing */
    rc = RC_EXIT_FAILURE;
  }
  rc_io_outdir od = {0};   /* DIR is built beside it and renamed into place */
  if (rc == RC_EXIT_OK)
    rc = rc_io_outdir_open(&od, "report", o->output, force);
  if (rc == RC_EXIT_OK) {
    static const double paper[3] = {30, 60, 90};
    const double *speeds = speeds_given ? o->m.speeds : paper;
    size_t n = speeds_given ? o->m.n_speeds : 3;
    rc = rc_fig_engine_open(e, o, &o->m.params, NULL);
    if (rc != RC_EXIT_OK)
      rc_error("%s", e->msg);
    else
      rc = report_run(o, e, &od, speeds, n, &prov, audit);
    rc_fig_engine_close(e);
  }
  rc_io_outdir_close(&od);
  free(o);
  free(e);
  return rc == -2 ? RC_EXIT_OK : rc;
}

