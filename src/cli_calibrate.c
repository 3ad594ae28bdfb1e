/* ridecomfort calibrate: tune the model to 4-poster rig data (paper section 2.5,
 * spec 8). */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "buf.h"
#include "calibrate.h"
#include "cli.h"
#include "cli_rig.h"
#include "fourposter.h"
#include "gnuplot.h"
#include "plot.h"

/* --------------------------------------------------------- measured data */

/* Two columns of a CSV file: '#' lines and blank lines are comments, the first other
 * line names the columns, every later line holds as many numbers (C locale). */
typedef struct {
  size_t n;
  double *a, *b;
  size_t *line;
  size_t header_line;
} columns;

static void columns_free(columns *c)
{
  free(c->a);
  free(c->b);
  free(c->line);
  memset(c, 0, sizeof *c);
}

/* The header's columns name_a and name_b, or a message listing what it names. */
static int find_columns(const char *path, const rc_csv *t, const char *name_a,
                        const char *name_b, size_t *ia, size_t *ib)
{
  int fa = rc_csv_column(t, name_a), fb = rc_csv_column(t, name_b);
  if (fa >= 0 && fb >= 0) {
    *ia = (size_t)fa;
    *ib = (size_t)fb;
    return 0;
  }
  char list[512];
  size_t used = 0;
  list[0] = '\0';
  for (size_t k = 0; k < t->n_cols && used < sizeof list; ++k)
    used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", k ? ", " : "", t->name[k]);
  rc_error("%s:%zu: no column '%s' (the header names: %s)", path, t->header_line,
           fa < 0 ? name_a : name_b, list);
  return -1;
}

/* Row r's two numbers. */
static int column_row(const char *path, const rc_csv *t, size_t r, size_t ia, size_t ib,
                      const char *name_a, const char *name_b, double *va, double *vb)
{
  if (t->n_fields[r] != t->n_cols) {
    rc_error("%s:%zu: %zu fields where the header has %zu", path, t->line[r], t->n_fields[r],
             t->n_cols);
    return -1;
  }
  const char *fa = t->cell[r * t->n_cols + ia], *fb = t->cell[r * t->n_cols + ib];
  rc_status sa = rc_io_number(fa, va), sb = RC_OK;
  if (sa == RC_OK)
    sb = rc_io_number(fb, vb);
  if (sa != RC_OK || sb != RC_OK) {
    rc_error("%s:%zu: column '%s': '%s' is %s", path, t->line[r], sa != RC_OK ? name_a : name_b,
             sa != RC_OK ? fa : fb, rc_strerror(sa != RC_OK ? sa : sb));
    return -1;
  }
  return 0;
}

/* Columns name_a and name_b of the CSV table at path (rc_csv_read). */
static int read_columns(const char *path, const char *name_a, const char *name_b, columns *out)
{
  memset(out, 0, sizeof *out);
  rc_csv t;
  size_t ia = 0, ib = 0;
  int status = rc_csv_read(path, &t);
  if (status == 0 && !t.n_cols) {
    rc_error("%s:%zu: no header line naming the columns", path, t.last_line);
    status = -1;
  }
  if (status == 0)
    status = find_columns(path, &t, name_a, name_b, &ia, &ib);
  if (status == 0) {
    size_t n = t.n_rows ? t.n_rows : 1;
    out->a = malloc(n * sizeof *out->a);
    out->b = malloc(n * sizeof *out->b);
    out->line = malloc(n * sizeof *out->line);
    out->header_line = t.header_line;
    if (!out->a || !out->b || !out->line) {
      rc_error("%s: out of memory", path);
      status = -1;
    }
  }
  for (size_t r = 0; status == 0 && r < t.n_rows; ++r, ++out->n) {
    status = column_row(path, &t, r, ia, ib, name_a, name_b, &out->a[r], &out->b[r]);
    out->line[r] = t.line[r];
  }
  rc_csv_free(&t);
  if (status)
    columns_free(out);
  return status;
}

/* The time column: strictly increasing, and on a uniform grid (within 1 % of a step of
 * t0 + i dt, dt from the whole record, so drift and gaps are caught too). */
static int check_time(const char *path, const columns *c, double *rate)
{
  if (c->n < 2) {
    rc_error("%s:%zu: too short a record: %zu sample%s", path,
             c->n ? c->line[c->n - 1] : c->header_line, c->n, c->n == 1 ? "" : "s");
    return -1;
  }
  for (size_t i = 1; i < c->n; ++i)
    if (!(c->a[i] > c->a[i - 1])) {
      rc_error("%s:%zu: time %.10g does not increase (line %zu has %.10g)", path, c->line[i],
               c->a[i], c->line[i - 1], c->a[i - 1]);
      return -1;
    }
  double t0 = c->a[0], dt = (c->a[c->n - 1] - t0) / (double)(c->n - 1);
  for (size_t i = 1; i < c->n; ++i)
    if (fabs(c->a[i] - (t0 + (double)i * dt)) > 0.01 * dt) {
      rc_error("%s:%zu: time %.10g is off the uniform grid (step %.6g s from %.10g s): "
               "the record must be sampled evenly", path, c->line[i], c->a[i], dt, t0);
      return -1;
    }
  *rate = 1 / dt;
  return 0;
}

/* --------------------------------------------------------------- calibrate */

static const char calibrate_usage[] =
    "Usage: ridecomfort calibrate (--measured FILE | --measured-psd FILE) [OPTION]...\n"
    "Tune the model to 4-poster rig data: nonlinear least squares (GSL multifit_nlinear)\n"
    "on the log PSD of one output over the sweep band, the free parameters bounded to\n"
    "+-bound of the current vehicle. Prints the misfit before and after, each change, the\n"
    "active bounds and what the data cannot determine (held at its start value, the rest\n"
    "fitted again); -o writes the calibrated vehicle.\n"
    "When the misfit after the fit is above --max-misfit the model does not explain the\n"
    "data: a warning on standard error, exit status 1, and no -o file (--psd and --plot\n"
    "are still written, to see why).\n\n"
    "      --measured FILE      rig record, CSV (the layout fourposter writes); its Welch\n"
    "                           PSD is fitted by the model's, simulated the same way\n"
    "      --measured-psd FILE  a measured PSD instead, CSV freq,PSD ((m/s^2)^2/Hz), fitted\n"
    "                           by the model's slow-sweep prediction\n"
    "      --columns A,B        the columns to read (default time,OUTPUT or freq,OUTPUT)\n"
    "      --output NAME        the measured output (default mount_4)\n"
    "      --free LIST          parameters or DOE factors to fit (default k_sf,k_sr,c_sf,c_sr)\n"
    "      --bound P            each stays within +-P % of its start (default 5)\n"
    "      --fit-band F1:F2     fitted band, Hz (default the sweep band)\n"
    "      --max-iter N         iterations (default 100)\n"
    "      --max-misfit DB      largest r.m.s. misfit after the fit, dB, that counts as the\n"
    "                           model explaining the data (default 3)\n"
    "      --tol T              simulation tolerance (default 1e-7)\n"
    "      --psd FILE           write the measured PSD and the model's, before and after\n"
    "      --plot FILE          draw them (.png, .svg or .pdf, through gnuplot)\n"
    "  -o FILE                  write the calibrated parameter file (ridecomfort-params(5))\n\n";

typedef struct {
  rc_rig_options rig;
  const char *measured, *measured_psd, *columns, *free_list, *psd_path, *out_path, *plot_path;
  rc_output output;
  double bound_pct, f_lo, f_hi, max_iter;
  double max_misfit_db;   /* the verdict's threshold, see MAX_MISFIT_DB */
} calibrate_options;

/* The default verdict: 3 dB r.m.s. of 10 log10(model/measured), the model's PSD off by a
 * factor 2 on average over the band. The whole +-5 % box of the paper's four suspension
 * items moves the rear mount's log PSD by only 0.21-0.28 dB r.m.s. (its 16 corners against
 * the nominal car, default sweep), so a fit left 3 dB away has explained a small part of
 * the misfit at best, and its changes say nothing about the suspension: the data differ
 * in something the free items cannot reach (a sweep law, duration, rate or level other
 * than the rig's: a doubled amplitude is 6 dB, --linear against a log sweep 5 dB). */
#define MAX_MISFIT_DB 3.0

static int cal_option(void *ctx, int argc, char **argv, int *i)
{
  calibrate_options *o = ctx;
  int bad = 0;
  const char *v;
  int r = rc_rig_option(&o->rig, argc, argv, i);
  if (r)
    return r;
  if ((v = rc_cli_value("--measured-psd", argc, argv, i, &bad)))
    return o->measured_psd = v, 1;
  if ((v = rc_cli_value("--measured", argc, argv, i, &bad)))
    return o->measured = v, 1;
  if ((v = rc_cli_value("--columns", argc, argv, i, &bad)))
    return o->columns = v, 1;
  if ((v = rc_cli_value("--free", argc, argv, i, &bad)))
    return o->free_list = v, 1;
  if ((v = rc_cli_value("--psd", argc, argv, i, &bad)))
    return o->psd_path = v, 1;
  if ((v = rc_cli_value("-o", argc, argv, i, &bad)))
    return o->out_path = v, 1;
  if ((v = rc_cli_value("--plot", argc, argv, i, &bad))) {
    if (rc_plot_format_of(v) < 0) {
      rc_error("--plot: '%s' does not end in .png, .svg or .pdf", v);
      return -1;
    }
    return o->plot_path = v, 1;
  }
  if ((v = rc_cli_value("--output", argc, argv, i, &bad))) {
    int k = rc_output_lookup(v);
    if (k < 0 || k >= RC_N_ACC_OUTPUTS) {
      rc_error("--output: '%s' is not an acceleration output", v);
      return -1;
    }
    o->output = (rc_output)k;
    return 1;
  }
  if ((v = rc_cli_value("--bound", argc, argv, i, &bad))) {
    char num[64];
    size_t len = strlen(v);
    if (len && v[len - 1] == '%')
      --len;
    if (len >= sizeof num) {
      rc_error("--bound: '%s' is not a percentage", v);
      return -1;
    }
    memcpy(num, v, len);
    num[len] = '\0';
    if (rc_cli_number("--bound", num, &o->bound_pct))
      return -1;
    if (!(o->bound_pct > 0 && o->bound_pct < 100)) {
      rc_error("--bound: '%s' must be between 0 and 100 %%", v);
      return -1;
    }
    return 1;
  }
  if ((v = rc_cli_value("--fit-band", argc, argv, i, &bad))) {
    if (rc_rig_parse_pair("--fit-band", v, &o->f_lo, &o->f_hi))
      return -1;
    if (!(o->f_lo < o->f_hi)) {
      rc_error("--fit-band: '%s' is empty", v);
      return -1;
    }
    return 1;
  }
  if ((v = rc_cli_value("--max-misfit", argc, argv, i, &bad)))
    return rc_rig_parse_nonneg("--max-misfit", v, &o->max_misfit_db, 1) ? -1 : 1;
  if ((v = rc_cli_value("--max-iter", argc, argv, i, &bad))) {
    if (rc_rig_parse_nonneg("--max-iter", v, &o->max_iter, 1))
      return -1;
    if (o->max_iter != floor(o->max_iter) || o->max_iter > 100000) {
      rc_error("--max-iter: '%s' is not a whole number up to 100000", v);
      return -1;
    }
    return 1;
  }
  return bad ? -1 : 0;
}

static int parse_free(const char *list, rc_cal_problem *pb)
{
  pb->n_free = 0;
  for (const char *p = list; *p;) {
    const char *comma = strchr(p, ',');
    size_t len = comma ? (size_t)(comma - p) : strlen(p);
    char name[32];
    if (len == 0 || len >= sizeof name) {
      rc_error("--free: '%s' is not a list of names", list);
      return -1;
    }
    memcpy(name, p, len);
    name[len] = '\0';
    if (pb->n_free == RC_CAL_MAX_FREE) {
      rc_error("--free: more than %d names", RC_CAL_MAX_FREE);
      return -1;
    }
    if (rc_cal_item_parse(name, &pb->free[pb->n_free]) != RC_OK) {
      rc_error("--free: '%s' is neither a parameter nor a DOE factor; see 'ridecomfort "
               "params'", name);
      return -1;
    }
    ++pb->n_free;
    p += len;
    if (*p == ',' && *++p == '\0') {
      rc_error("--free: '%s' ends in a comma", list);
      return -1;
    }
  }
  return 0;
}

/* --columns A,B, or the defaults. */
static int column_names(const calibrate_options *o, char *a, char *b, size_t size)
{
  if (!o->columns) {
    snprintf(a, size, "%s", o->measured ? "time" : "freq");
    snprintf(b, size, "%s", rc_output_names[o->output]);
    return 0;
  }
  const char *comma = strchr(o->columns, ',');
  if (!comma || comma == o->columns || !comma[1] || strchr(comma + 1, ',') ||
      (size_t)(comma - o->columns) >= size || strlen(comma + 1) >= size) {
    rc_error("--columns: '%s' is not two names A,B", o->columns);
    return -1;
  }
  memcpy(a, o->columns, (size_t)(comma - o->columns));
  a[comma - o->columns] = '\0';
  snprintf(b, size, "%s", comma + 1);
  return 0;
}

/* The measured PSD file: frequency increasing, PSD finite and >= 0. */
static int check_psd(const char *path, const columns *c)
{
  if (c->n < 2) {
    rc_error("%s:%zu: too short a spectrum: %zu point%s", path,
             c->n ? c->line[c->n - 1] : c->header_line, c->n, c->n == 1 ? "" : "s");
    return -1;
  }
  for (size_t i = 0; i < c->n; ++i) {
    if (i > 0 && !(c->a[i] > c->a[i - 1])) {
      rc_error("%s:%zu: frequency %.10g does not increase", path, c->line[i], c->a[i]);
      return -1;
    }
    if (!(c->b[i] >= 0)) {
      rc_error("%s:%zu: PSD %.10g is negative", path, c->line[i], c->b[i]);
      return -1;
    }
  }
  return 0;
}

/* The verdict: does the model, calibrated, explain the data (see MAX_MISFIT_DB)? */
static int explained(const calibrate_options *o, const rc_cal_result *r)
{
  return 10 / log(10) * r->misfit_after <= o->max_misfit_db;
}

/* 10 log10(x) per natural-log unit: misfits are r.m.s. of ln(model/measured). */
#define DB_PER_NEPER (10 / log(10))

/* What was fitted to what, and how the fit went. */
static void report_head(FILE *out, const calibrate_options *o, const rc_cal_problem *pb,
                        const rc_cal_data *data, const rc_cal_result *r, int good)
{
  fprintf(out, "calibrate: %s against %s, %zu points in %g-%g Hz, log PSD\n",
          rc_output_names[pb->output], o->measured ? o->measured : o->measured_psd,
          r->n_points, pb->f_lo, pb->f_hi);
  fprintf(out, "model: %s\n", rc_rig_load_text(&o->rig));
  if (o->measured)
    fprintf(out, "measured: %zu samples at %.6g Hz; Welch PSD, Hann, %zu-sample segments "
            "(%.6g s), 75 %% overlap; the model's simulated the same way\n", data->n,
            data->rate_hz, data->nseg, (double)data->nseg / data->rate_hz);
  else if (data->nseg)
    fprintf(out, "measured PSD: %zu points, read as a Welch PSD of the sweep record with "
            "%.6g s segments (its spacing), 75 %% overlap\n", data->nf,
            (double)data->nseg / data->rate_hz);
  else
    fprintf(out, "measured PSD: %zu points, unevenly spaced: read as normalised to the "
            "sweep's %g s\n", data->nf, pb->sweep.duration);
  fprintf(out, "fit: %zu iterations, %zu model runs, %s%s\n", r->iterations, r->evaluations,
          r->converged ? "converged" : "NOT converged (raise --max-iter)",
          good ? "" : ", but the model does not explain the data (see the verdict)");
  fprintf(out, "misfit, r.m.s. of 10 log10(model/measured): %.3f dB before, %.3f dB after\n",
          DB_PER_NEPER * r->misfit_before, DB_PER_NEPER * r->misfit_after);
}

/* One free item's row: its members, start and calibrated values, change, 1-sigma. */
static void report_item(FILE *out, const rc_cal_problem *pb, const rc_cal_result *r,
                        const rc_params *start, size_t j)
{
  const rc_cal_item *it = &pb->free[j];
  char members[64] = "";
  size_t used = 0;
  for (size_t m = 0; m < it->n && used < sizeof members; ++m)
    used += (size_t)snprintf(members + used, sizeof members - used, "%s%s", m ? " " : "",
                             rc_param_table[it->index[m]].name);
  double v0 = rc_params_get(start, it->index[0]), v1 = rc_params_get(&r->fitted, it->index[0]);
  char unc[32];
  if (isinf(r->uncertainty[j]))
    snprintf(unc, sizeof unc, "inf");
  else
    snprintf(unc, sizeof unc, "%.3f %%", 100 * r->uncertainty[j]);
  const char *note = r->at_bound[j] > 0   ? "at upper bound"
                     : r->at_bound[j] < 0 ? "at lower bound"
                                          : "";
  /* an undetermined item is held at its start (rc_cal_result), never on a bound */
  double change = 100 * (r->scale[j] - 1);
  if (fabs(change) < 5e-4)
    change = 0;   /* no "-0.000 %" */
  char line[256];
  int len = snprintf(line, sizeof line, "%-6s %-14s %14.6g %14.6g %+8.3f %% %9s  %s%s%s",
                     it->name, members, v0, v1, change, unc, note,
                     *note && r->undetermined[j] ? "; " : "",
                     r->undetermined[j] ? "UNDETERMINED, held at start" : "");
  while (len > 0 && (size_t)len < sizeof line && line[len - 1] == ' ')
    line[--len] = '\0';
  fprintf(out, "%s\n", line);
}

/* What the data cannot place: the items held, and the weakest direction. */
static void report_undetermined(FILE *out, const calibrate_options *o, const rc_cal_problem *pb,
                                const rc_cal_result *r)
{
  const size_t p = pb->n_free, held = p - r->n_fitted;
  if (!held)
    return;
  const char *them = held > 1 ? "them" : "it";
  fprintf(out, "undetermined:");
  for (size_t j = 0; j < p; ++j)
    if (r->undetermined[j])
      fprintf(out, " %s", pb->free[j].name);
  fprintf(out, " -- the data cannot place %s within +-%g %% (1-sigma wider than the bound, "
          "or no sensitivity): %s at %s start value%s, ", them, o->bound_pct,
          held > 1 ? "held" : "it is held", held > 1 ? "their" : "its", held > 1 ? "s" : "");
  if (r->n_fitted)
    fprintf(out, "the others fitted again with %s held", them);
  else
    fprintf(out, "nothing fitted: the calibrated vehicle is the start");
  fprintf(out, "; drop %s from --free or free a combination instead.\n", them);
  /* the weakest direction names what the data do not see */
  fprintf(out, "weakest direction (singular value %.3g):", r->singular[p - 1]);
  for (size_t j = 0; j < p; ++j)
    if (fabs(r->direction[j + (p - 1) * p]) >= 0.1)
      fprintf(out, " %+.2f %s", r->direction[j + (p - 1) * p], pb->free[j].name);
  fprintf(out, "\n");
}

static void report_verdict(FILE *out, const calibrate_options *o, const rc_cal_result *r,
                           int good)
{
  if (good)
    fprintf(out, "verdict: the model explains the data: %.3f dB r.m.s. after the fit, within "
            "--max-misfit %g dB\n", DB_PER_NEPER * r->misfit_after, o->max_misfit_db);
  else
    fprintf(out, "verdict: THE MODEL DOES NOT EXPLAIN THE DATA: %.3f dB r.m.s. after the fit "
            "(%.3f before), above --max-misfit %g dB%s%s%s\n", DB_PER_NEPER * r->misfit_after,
            DB_PER_NEPER * r->misfit_before, o->max_misfit_db, o->out_path ? "; " : "",
            o->out_path ? (strcmp(o->out_path, "-") ? o->out_path : "standard output") : "",
            o->out_path ? " not written" : "");
}

static void print_report(FILE *out, const calibrate_options *o, const rc_cal_problem *pb,
                         const rc_cal_data *data, const rc_cal_result *r,
                         const rc_params *start)
{
  const int good = explained(o, r);
  report_head(out, o, pb, data, r, good);
  fprintf(out, "\n%-6s %-14s %14s %14s %9s %9s  %s\n", "free", "parameters", "start",
          "calibrated", "change", "1-sigma", "note");
  for (size_t j = 0; j < pb->n_free; ++j)
    report_item(out, pb, r, start, j);
  fprintf(out, "\ncondition of the fit: %.3g (singular values of d ln PSD / d ln scale:",
          r->condition);
  for (size_t i = 0; i < pb->n_free; ++i)
    fprintf(out, " %.3g", r->singular[i]);
  fprintf(out, ")\nresidual scatter: %.3f dB r.m.s.\n", DB_PER_NEPER * r->residual_sd);
  report_undetermined(out, o, pb, r);
  report_verdict(out, o, r, good);
}

static int write_params(const char *path, const calibrate_options *o, const rc_cal_problem *pb,
                        const rc_cal_result *r)
{
  const double dB = 10 / log(10);
  rc_buf b = {0};
  rc_buf_printf(&b, "# ridecomfort %s parameter file (ridecomfort-params(5)); SI units\n",
                PACKAGE_VERSION);
  rc_buf_printf(&b, "# calibrated by 'ridecomfort calibrate' to %s: %s, %g-%g Hz, +-%g %%;\n",
                o->measured ? o->measured : o->measured_psd, rc_output_names[pb->output],
                pb->f_lo, pb->f_hi, o->bound_pct);
  rc_buf_printf(&b, "# model: %s\n", rc_rig_load_text(&o->rig));
  rc_buf_printf(&b, "# misfit %.3f dB -> %.3f dB r.m.s.;", dB * r->misfit_before,
                dB * r->misfit_after);
  for (size_t j = 0; j < pb->n_free; ++j)
    rc_buf_printf(&b, " %s %+.3f %%%s", pb->free[j].name, 100 * (r->scale[j] - 1),
                  r->undetermined[j] ? " (undetermined, held at start)" : "");
  rc_buf_printf(&b, "\n");
  char num[RC_NUM_SIZE];
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    const rc_param_info *pi = &rc_param_table[i];
    rc_buf_printf(&b, "%-5s = %-22s # %s, %s\n", pi->name,
                  rc_num(num, rc_params_get(&r->fitted, i)),
                  pi->unit, pi->description);
  }
  int st = rc_io_emit(&b, path);
  rc_buf_free(&b);
  return st;
}

/* The fitted points: measured, and the model at the start and calibrated. */
typedef struct {
  size_t n;
  double *f, *measured, *start, *calibrated;
} fit_spectra;

static int fit_spectra_get(fit_spectra *sp, const rc_params *start, const rc_cal_problem *pb,
                           const rc_cal_data *data, const rc_cal_result *r)
{
  size_t max = data->x ? data->nseg / 2 + 1 : data->nf, n1;
  sp->f = malloc(4 * max * sizeof *sp->f);
  if (!sp->f) {
    rc_error("out of memory");
    return -1;
  }
  sp->measured = sp->f + max;
  sp->start = sp->measured + max;
  sp->calibrated = sp->start + max;
  if (rc_cal_spectra(start, pb, data, max, sp->f, sp->measured, sp->start, &sp->n) != RC_OK ||
      rc_cal_spectra(&r->fitted, pb, data, max, sp->f, sp->measured, sp->calibrated, &n1) !=
          RC_OK ||
      n1 != sp->n) {
    rc_error("the model's spectra failed");
    free(sp->f);
    sp->f = NULL;
    return -1;
  }
  return 0;
}

static int write_cal_psd(const char *path, const fit_spectra *sp, const char *load)
{
  rc_buf b = {0};
  rc_buf_printf(&b, "# ridecomfort %s calibrate: the fitted points; PSD in (m/s^2)^2/Hz; %s\n",
                PACKAGE_VERSION, load);
  rc_buf_printf(&b, "freq,measured,model_start,model_calibrated\n");
  for (size_t i = 0; i < sp->n; ++i)
    rc_buf_printf(&b, "%.10g,%.9g,%.9g,%.9g\n", sp->f[i], sp->measured[i], sp->start[i],
                  sp->calibrated[i]);
  int st = rc_io_emit(&b, path);
  rc_buf_free(&b);
  return st;
}

/* The whole decades that hold every positive finite y of the series: a log y axis
 * labelled 10^n then has a labelled tic at each end. */
static void decade_range(const rc_plot_series *s, size_t n_series, double *lo, double *hi)
{
  double a = INFINITY, b = 0;
  for (size_t k = 0; k < n_series; ++k)
    for (size_t i = 0; i < s[k].n; ++i)
      if (s[k].y[i] > 0 && isfinite(s[k].y[i])) {
        a = fmin(a, s[k].y[i]);
        b = fmax(b, s[k].y[i]);
      }
  if (!(b > 0)) {
    *lo = *hi = NAN;
    return;
  }
  *lo = pow(10, floor(log10(a)));
  *hi = pow(10, ceil(log10(b)));
  if (*hi <= *lo)
    *hi = *lo * 10;
}

/* The paper's Figure 2: measured and model PSD of the output, log-log, its axes styled
 * as 'plot psd' styles them (1-2-5 frequency tics, 10^n PSD tics). */
static int plot_fit(const char *path, const fit_spectra *sp, const rc_cal_problem *pb)
{
  static const char *const what[RC_N_ACC_OUTPUTS] = {
    "seat", "seat rail", "body heave", "body roll", "body pitch", "engine heave",
    "engine roll", "engine pitch", "front left top mount", "rear left top mount",
    "front right top mount", "rear right top mount"};
  rc_plot_series s[3];
  memset(s, 0, sizeof s);
  const double *y[3] = {sp->measured, sp->start, sp->calibrated};
  static const char *const titles[3] = {"measured", "model, start", "model, calibrated"};
  static const rc_plot_color colors[3] = {RC_PLOT_BLACK, RC_PLOT_SKY, RC_PLOT_VERMILLION};
  for (int k = 0; k < 3; ++k) {
    s[k].title = titles[k];
    s[k].style = RC_PLOT_LINES;
    s[k].x = sp->f;
    s[k].y = y[k];
    s[k].n = sp->n;
    s[k].color = colors[k];
    s[k].dash = k == 1 ? RC_PLOT_DASHED : RC_PLOT_SOLID;
    s[k].width = k == 1 ? 1.5 : 2;
  }
  char title[96];
  snprintf(title, sizeof title, "Acceleration PSD at the %s, rig and model", what[pb->output]);
  rc_plot_panel panel;
  rc_plot_panel_init(&panel);
  panel.title = title;
  panel.xlabel = "Frequency (Hz)";
  panel.ylabel = pb->output >= RC_OUT_ALPHA_B && pb->output <= RC_OUT_THETA_B
                     ? "Acceleration PSD ((rad/s²)²/Hz)"
                 : pb->output >= RC_OUT_ALPHA_E && pb->output <= RC_OUT_THETA_E
                     ? "Acceleration PSD ((rad/s²)²/Hz)"
                     : "Acceleration PSD ((m/s²)²/Hz)";
  panel.logx = panel.logy = 1;
  panel.ypowers = 1;
  panel.xmin = pb->f_lo;
  panel.xmax = pb->f_hi;
  double xt[40];
  panel.xtics.at = xt;
  panel.xtics.n = rc_plot_log_tics_125(pb->f_lo, pb->f_hi, xt);
  decade_range(s, 3, &panel.ymin, &panel.ymax);
  panel.grid = 1;
  panel.key = RC_PLOT_KEY_BOTTOM_RIGHT;
  panel.series = s;
  panel.n_series = 3;
  rc_plot_figure fig;
  rc_plot_figure_init(&fig, (rc_plot_format)rc_plot_format_of(path), 900, 620);
  fig.comment = "ridecomfort calibrate --plot";
  fig.panels = &panel;
  fig.n_panels = 1;
  char msg[512];
  if (rc_gnuplot_draw(&fig, path, 0, msg, sizeof msg)) {
    rc_error("%s", msg);
    return -1;
  }
  return 0;
}

/* ------------------------------------------------------- the command's steps */

/* The options: RC_CLI_CONTINUE, or the exit status. */
static int cal_parse(int argc, char **argv, rc_cli_model *m, calibrate_options *o)
{
  *o = (calibrate_options){.output = RC_OUT_MOUNT_4, .bound_pct = 5, .max_iter = 100,
                           .max_misfit_db = MAX_MISFIT_DB, .free_list = "k_sf,k_sr,c_sf,c_sr"};
  rc_cli_model_init(m);
  rc_rig_init(&o->rig, 1e-7);
  int status = rc_rig_parse_command(argc, argv, m, cal_option, o, calibrate_usage);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (rc_rig_finish(&o->rig))
    return RC_EXIT_USAGE;
  if (!o->measured == !o->measured_psd) {
    rc_error("calibrate: give one of --measured FILE or --measured-psd FILE");
    return RC_EXIT_USAGE;
  }
  return RC_CLI_CONTINUE;
}

/* Each free quantity can move: it does not start at 0, and no parameter is in two. */
static int cal_check_free(const rc_cal_problem *pb, const rc_params *start, double bound_pct)
{
  for (size_t j = 0; j < pb->n_free; ++j)
    for (size_t k = 0; k < pb->free[j].n; ++k) {
      size_t i = pb->free[j].index[k];
      if (rc_params_get(start, i) == 0) {
        rc_error("--free: %s starts at 0, so +-%g %% leaves it no room", rc_param_table[i].name,
                 bound_pct);
        return RC_EXIT_USAGE;
      }
      for (size_t j2 = 0; j2 < j; ++j2)
        for (size_t k2 = 0; k2 < pb->free[j2].n; ++k2)
          if (pb->free[j2].index[k2] == i) {
            rc_error("--free: %s is in both %s and %s", rc_param_table[i].name,
                     pb->free[j2].name, pb->free[j].name);
            return RC_EXIT_USAGE;
          }
    }
  return RC_EXIT_OK;
}

/* The fitting problem of the options. */
static int cal_problem(const calibrate_options *o, const rc_params *start, rc_cal_problem *pb)
{
  rc_cal_problem_default(pb);
  pb->output = o->output;
  pb->sweep = o->rig.sweep;
  pb->tol = o->rig.tol;
  pb->unloaded = o->rig.unloaded;
  pb->bound = o->bound_pct / 100;
  pb->max_iter = (size_t)o->max_iter;
  pb->f_lo = o->f_lo > 0 ? o->f_lo : fmin(pb->sweep.f0, pb->sweep.f1);
  pb->f_hi = o->f_hi > 0 ? o->f_hi : fmax(pb->sweep.f0, pb->sweep.f1);
  if (parse_free(o->free_list, pb))
    return RC_EXIT_USAGE;
  return cal_check_free(pb, start, o->bound_pct);
}

/* A rig record: sampled evenly, fast enough, as long as the sweep. */
static int cal_record(const char *path, const calibrate_options *o, const rc_cal_problem *pb,
                      columns *c, rc_cal_data *data)
{
  double rate = 0;
  if (check_time(path, c, &rate))
    return RC_EXIT_USAGE;
  const rc_sweep *s = &pb->sweep;
  size_t need = rc_sweep_samples(s, rate);
  data->nseg = rc_rig_segment_samples(rate, o->rig.segment_s);
  data->x = c->b;
  data->n = c->n;
  data->rate_hz = rate;
  if (!(rate > 2 * fmax(s->f0, s->f1))) {
    rc_error("%s:%zu: sampled at %.6g Hz, too slowly for a sweep to %g Hz", path, c->line[1],
             rate, fmax(s->f0, s->f1));
    return RC_EXIT_USAGE;
  }
  if (c->n < need) {
    rc_error("%s:%zu: too short a record: it ends at %.10g s, the %g s sweep at %.10g s", path,
             c->line[c->n - 1], c->a[c->n - 1] - c->a[0], s->duration, s->duration);
    return RC_EXIT_USAGE;
  }
  if (rc_welch_segments(data->nseg, need) == 0) {
    rc_error("--segment: %g s is longer than the %g s sweep", (double)data->nseg / rate,
             s->duration);
    return RC_EXIT_USAGE;
  }
  return RC_EXIT_OK;
}

/* A measured PSD. A Welch PSD's bin spacing is 1/segment: with that segment (and 75 %
 * overlap) the model weighs the sweep in time as the estimate did. An uneven grid:
 * normalised to the sweep's duration. */
static int cal_spectrum(const char *path, const rc_cal_problem *pb, const columns *c,
                        rc_cal_data *data)
{
  if (check_psd(path, c))
    return RC_EXIT_USAGE;
  data->f = c->a;
  data->psd = c->b;
  data->nf = c->n;
  double df = (c->a[c->n - 1] - c->a[0]) / (double)(c->n - 1);
  int even = 1;
  for (size_t i = 1; even && i < c->n; ++i)
    even = fabs(c->a[i] - c->a[i - 1] - df) <= 1e-6 * df;
  if (!even)
    return RC_EXIT_OK;
  data->nseg = (size_t)1 << 16;
  data->rate_hz = (double)data->nseg * df;
  if (rc_welch_segments(data->nseg, rc_sweep_samples(&pb->sweep, data->rate_hz)) == 0) {
    rc_error("%s: its %g Hz spacing means %g s segments, longer than the %g s sweep", path, df,
             1 / df, pb->sweep.duration);
    return RC_EXIT_USAGE;
  }
  return RC_EXIT_OK;
}

/* The measured data, read and checked (gnuplot first, when --plot needs it: without
 * it nothing is written). */
static int cal_read(const calibrate_options *o, const rc_cal_problem *pb, columns *c,
                    rc_cal_data *data, double *t_read)
{
  char name_a[64], name_b[64];
  if (column_names(o, name_a, name_b, sizeof name_a))
    return RC_EXIT_USAGE;
  char msg[512];
  if (o->plot_path &&
      rc_gnuplot_check((rc_plot_format)rc_plot_format_of(o->plot_path), msg, sizeof msg)) {
    rc_error("%s", msg);
    return RC_EXIT_FAILURE;
  }
  const char *path = o->measured ? o->measured : o->measured_psd;
  double t0 = rc_io_now();
  if (read_columns(path, name_a, name_b, c))
    return RC_EXIT_USAGE;
  *t_read = rc_io_now() - t0;
  return o->measured ? cal_record(path, o, pb, c, data) : cal_spectrum(path, pb, c, data);
}

/* The fit, timed. */
static int cal_fit(const calibrate_options *o, const rc_params *start, const rc_cal_problem *pb,
                   const rc_cal_data *data, rc_cal_result *r, double *t_fit)
{
  double t0 = rc_io_now();
  rc_status st = rc_calibrate(start, pb, data, r);
  *t_fit = rc_io_now() - t0;
  if (st == RC_ERR_RANGE) {
    rc_error("%s: too few usable points in %g-%g Hz for %zu free quantities",
             o->measured ? o->measured : o->measured_psd, pb->f_lo, pb->f_hi, pb->n_free);
    return RC_EXIT_USAGE;
  }
  if (st != RC_OK) {
    rc_error("calibrate: %s", rc_strerror(st));
    return RC_EXIT_FAILURE;
  }
  return RC_EXIT_OK;
}

/* The report, the spectra (--psd, --plot), the verdict and the calibrated vehicle
 * (-o, only when the model explains the data). */
static int cal_emit(const calibrate_options *o, const rc_params *start, const rc_cal_problem *pb,
                    const rc_cal_data *data, const rc_cal_result *r)
{
  FILE *report = o->out_path && !strcmp(o->out_path, "-") ? stderr : stdout;
  print_report(report, o, pb, data, r, start);
  int status = RC_EXIT_OK;
  fit_spectra sp = {0};
  if ((o->psd_path || o->plot_path) && fit_spectra_get(&sp, start, pb, data, r))
    status = RC_EXIT_FAILURE;
  if (status == RC_EXIT_OK && o->psd_path && write_cal_psd(o->psd_path, &sp, rc_rig_load_text(&o->rig)))
    status = RC_EXIT_FAILURE;
  if (status == RC_EXIT_OK && o->plot_path && plot_fit(o->plot_path, &sp, pb))
    status = RC_EXIT_FAILURE;
  free(sp.f);
  if (status == RC_EXIT_OK && !explained(o, r)) {
    rc_error("calibrate: the model does not explain %s: %.3f dB r.m.s. misfit after the fit, "
             "above --max-misfit %g dB; check the sweep settings (--sweep, --duration, "
             "--log/--linear) and the record's time column and rate%s%s",
             o->measured ? o->measured : o->measured_psd, 10 / log(10) * r->misfit_after,
             o->max_misfit_db, o->out_path ? "; not written: " : "", o->out_path ? o->out_path : "");
    status = RC_EXIT_FAILURE;
  }
  if (status == RC_EXIT_OK && o->out_path && write_params(o->out_path, o, pb, r))
    status = RC_EXIT_FAILURE;
  if (ferror(report))
    status = RC_EXIT_FAILURE;
  return status;
}

int rc_cmd_calibrate(int argc, char **argv)
{
  rc_cli_model m;
  calibrate_options o;
  int status = cal_parse(argc, argv, &m, &o);
  if (status != RC_CLI_CONTINUE)
    return status;
  rc_cal_problem pb;
  status = cal_problem(&o, &m.params, &pb);
  if (status != RC_EXIT_OK)
    return status;
  columns c = {0};
  rc_cal_data data = {0};
  rc_cal_result r;
  double t_read = 0, t_fit = 0;
  status = cal_read(&o, &pb, &c, &data, &t_read);
  if (status == RC_EXIT_OK)
    status = cal_fit(&o, &m.params, &pb, &data, &r, &t_fit);
  if (status == RC_EXIT_OK) {
    status = cal_emit(&o, &m.params, &pb, &data, &r);
    if (o.rig.timing)
      fprintf(stderr, "timing: reading %.3f s, fit %.3f s (%zu model runs, %.1f ms each)\n",
              t_read, t_fit, r.evaluations, 1e3 * t_fit / (double)r.evaluations);
  }
  columns_free(&c);
  return status;
}
