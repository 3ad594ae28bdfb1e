/* ridecomfort doe audit (issue 14): the fraction's main-effects analysis (by default
 * the paper's 32 runs) against the full factorial of the same factors, for the
 * vehicle at each speed. parse -> run (the full factorial, once) -> audit each
 * response at each speed -> emit. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "audit.h"
#include "buf.h"
#include "cli.h"
#include "cli_io.h"
#include "cli_study.h"

static const char usage[] =
    "Usage: ridecomfort doe audit [MODEL OPTION]... [--factors LIST] [--design KIND]\n"
    "         [--generators GENS] [--speeds LIST] [--response LIST] [--alpha A]\n"
    "         [--method auto|ls|lenth] [--format text|csv|json] [-o FILE] [--threads N]\n"
    "How far a fraction's main-effects analysis (default: the paper's 32-run 2^(13-8))\n"
    "can be trusted for this vehicle: the full 2^n factorial of the same factors (8192\n"
    "runs for 13; every run of the fraction is one of them) is run at each speed\n"
    "(default 30,60,90 km/h) and both are analysed as doe does. For each response and\n"
    "speed it prints the main effects of both with their significance, the bias of\n"
    "each fraction estimate and the aliases that cause it, the Kendall tau of the two\n"
    "rankings, the largest two-factor interactions with their alias chains in the\n"
    "fraction, what a fold-over would change, and one line: the study is or is not\n"
    "reliable, because ...\n\n"
    "Audit options:\n"
    "      --speeds LIST      speeds in km/h (same as --speed)\n"
    "      --response LIST    responses (default seat,rail): seat rail z_b alpha_b\n"
    "                         theta_b z_e alpha_e theta_e\n"
    "      --alpha A          significance level (default 0.05)\n"
    "      --method M         auto (least squares; Lenth when no error df), ls, lenth\n"
    "  -o FILE                write the output to FILE (atomically) instead of stdout\n"
    "      --threads N        OpenMP threads (default: all cores)\n\n";

typedef struct {
  rc_cli_design_opts design;
  rc_cli_analysis_opts an;
  const char *out;
  int threads, speeds_given;
  rc_cli_model *m;
} audit_opts;

static int take_option(void *ctx, int argc, char **argv, int *i)
{
  audit_opts *o = ctx;
  int bad = 0;
  const char *v;
  const int r = rc_cli_study_option(o->m, &o->design, &o->an, &o->speeds_given, argc, argv, i);
  if (r)
    return r;
  if ((v = rc_cli_value("-o", argc, argv, i, &bad)))
    return o->out = v, 1;
  if (!bad && (v = rc_cli_value("--threads", argc, argv, i, &bad)))
    return rc_io_threads(v, &o->threads) ? -1 : 1;
  return bad ? -1 : 0;
}

/* ---------------------------------------------------------------- output */

static void put_term(rc_buf *b, const rc_design *d, uint64_t term)
{
  char name[RC_AUDIT_MAX_COLS * RC_DOE_NAME_MAX];
  rc_design_term_name(d, term, name, sizeof name);
  rc_buf_printf(b, "%s", name);
}

static void put_columns(rc_buf *b, const rc_design *d, uint64_t cols)
{
  if (cols == ((UINT64_C(1) << d->n_cols) - 1))
    rc_buf_printf(b, "every factor");
  else
    put_term(b, d, cols);
}

/* The factors flagged by `pick`, "a, b" or "none". */
static void put_factor_list(rc_buf *b, const rc_audit *a, const rc_design *d, int which)
{
  size_t n = 0;
  double top = fabs(a->factor[a->top_full].full.effect);
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_factor *f = &a->factor[c];
    int hit = which == 0 ? f->frac.significant && !f->full.significant
                         : f->full.significant && !f->frac.significant;
    if (!hit)
      continue;
    rc_buf_printf(b, "%s%s", n++ ? ", " : "", d->name[c]);
    if (which == 1)
      rc_buf_printf(b, " (%.0f %% of the largest)", top > 0 ? 100 * fabs(f->full.effect) / top : 0);
  }
  if (!n)
    rc_buf_printf(b, "none");
}

static void text_audit(rc_buf *b, const rc_audit *a, const rc_design *d, const char *resp,
                       const char *unit, double speed)
{
  rc_buf_printf(b, "\n%s @ %g km/h (effects in %s; * significant)\n", resp, speed, unit);
  rc_buf_printf(b, "  %-8s %11s %11s %11s  %-28s %11s\n", "factor", "full", "fraction", "bias",
                "largest alias (its part)", "fold-over");
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_factor *f = &a->factor[c];
    rc_buf_printf(b, "  %-8s %+10.3e%c %+10.3e%c %+10.3e  ", d->name[c], f->full.effect,
                  f->full.significant ? '*' : ' ', f->frac.effect, f->frac.significant ? '*' : ' ',
                  f->frac.effect - f->full.effect);
    char alias[RC_AUDIT_MAX_COLS * RC_DOE_NAME_MAX + 32] = "";
    if (a->regular && f->n_bias && f->bias[0].contribution != 0) {
      char name[RC_AUDIT_MAX_COLS * RC_DOE_NAME_MAX];
      rc_design_term_name(d, f->bias[0].term, name, sizeof name);
      snprintf(alias, sizeof alias, "%s %+.2e", name, f->bias[0].contribution);
    }
    rc_buf_printf(b, "%-28s %+10.3e%c\n", alias, f->fold.effect, f->fold.significant ? '*' : ' ');
  }
  rc_buf_printf(b, "  Ranking of |main effects| against the full factorial: Kendall tau %.2f "
                "(fold-over %.2f)\n", a->tau_frac, a->tau_fold);
  rc_buf_printf(b, "  Significant in the fraction only: ");
  put_factor_list(b, a, d, 0);
  rc_buf_printf(b, "\n  Significant in the full factorial only: ");
  put_factor_list(b, a, d, 1);
  rc_buf_printf(b, "\n  Largest two-factor interactions (full factorial) and their aliases in "
                "the fraction:\n");
  for (size_t k = 0; k < a->n_top; ++k) {
    const rc_audit_interaction *x = &a->top[k];
    rc_buf_printf(b, "    ");
    put_term(b, d, x->term);
    rc_buf_printf(b, " %+.3e", x->effect);
    for (size_t p = 0; p < x->n_partners; ++p) {
      rc_buf_printf(b, " %s ", x->partners[p].sign > 0 ? "=" : "= -");
      put_term(b, d, x->partners[p].term);
    }
    if (x->n_partners_total > x->n_partners)
      rc_buf_printf(b, " (and %zu more)", x->n_partners_total - x->n_partners);
    if (x->main_col >= 0)
      rc_buf_printf(b, ": biases %s by %+.3e\n", d->name[x->main_col], x->main_sign * x->effect);
    else if (x->n_partners_total)
      rc_buf_printf(b, ": biases no main effect (inflates the fraction's error estimate)\n");
    else
      rc_buf_printf(b, ": clear of every main effect and interaction\n");
  }
  if (a->fold_runs) {
    rc_buf_printf(b, "  Fold-over on ");
    put_columns(b, d, a->fold_cols);
    rc_buf_printf(b, " (%zu runs): %s\n", a->fold_runs,
                  a->fold_changes ? "changes the conclusions (significant factors or the largest)"
                                  : "changes no conclusion");
  } else {
    rc_buf_printf(b, "  Fold-over: adds no run (the design holds every mirror image)\n");
  }
  char line[2048];
  rc_audit_verdict(a, d, resp, speed, line, sizeof line);
  rc_buf_printf(b, "  Verdict: %s.\n", line);
}

static void csv_header(rc_buf *b)
{
  rc_buf_printf(b, "response,speed_kmh,factor,full_effect,full_t,full_significant,"
                "fraction_effect,fraction_t,fraction_significant,bias,foldover_effect,"
                "foldover_significant,reliable\n");
}

static void csv_audit(rc_buf *b, const rc_audit *a, const rc_design *d, const char *resp,
                      double speed)
{
  char n[6][RC_NUM_SIZE], sp[RC_NUM_SIZE];
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_factor *f = &a->factor[c];
    rc_buf_printf(b, "%s,%s,%s,%s,%s,%d,%s,%s,%d,%s,%s,%d,%d\n", resp, rc_num(sp, speed), d->name[c],
                  rc_num(n[0], f->full.effect), rc_num(n[1], f->full.t), f->full.significant,
                  rc_num(n[2], f->frac.effect), rc_num(n[3], f->frac.t), f->frac.significant,
                  rc_num(n[4], f->frac.effect - f->full.effect), rc_num(n[5], f->fold.effect),
                  f->fold.significant, a->reliable);
  }
}

static void json_term(rc_buf *b, const rc_design *d, uint64_t term)
{
  char name[RC_AUDIT_MAX_COLS * RC_DOE_NAME_MAX];
  rc_design_term_name(d, term, name, sizeof name);
  rc_json_str(b, name);
}

static void json_audit(rc_buf *b, const rc_audit *a, const rc_design *d, const char *resp,
                       double speed, int first)
{
  char line[2048];
  rc_audit_verdict(a, d, resp, speed, line, sizeof line);
  rc_buf_printf(b, "%s{\"response\": \"%s\", \"speed_kmh\": ", first ? "" : ", ", resp);
  rc_json_num(b, speed);
  rc_buf_printf(b, ", \"reliable\": %s, \"verdict\": ", a->reliable ? "true" : "false");
  rc_json_str(b, line);
  rc_buf_printf(b, ", \"kendall_tau\": ");
  rc_json_num(b, a->tau_frac);
  rc_buf_printf(b, ", \"kendall_tau_foldover\": ");
  rc_json_num(b, a->tau_fold);
  rc_buf_printf(b, ", \"foldover\": {\"columns\": ");
  json_term(b, d, a->fold_cols);
  rc_buf_printf(b, ", \"runs\": %zu, \"changes_conclusions\": %s}, \"factors\": [", a->fold_runs,
                a->fold_changes ? "true" : "false");
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_factor *f = &a->factor[c];
    const rc_audit_est *e[3] = {&f->full, &f->frac, &f->fold};
    const char *key[3] = {"full", "fraction", "foldover"};
    rc_buf_printf(b, "%s{\"factor\": \"%s\"", c ? ", " : "", d->name[c]);
    for (int k = 0; k < 3; ++k) {
      rc_buf_printf(b, ", \"%s\": {\"effect\": ", key[k]);
      rc_json_num(b, e[k]->effect);
      rc_buf_printf(b, ", \"t\": ");
      rc_json_num(b, e[k]->t);
      rc_buf_printf(b, ", \"significant\": %s}", e[k]->significant ? "true" : "false");
    }
    rc_buf_printf(b, ", \"bias_aliases\": [");
    for (size_t k = 0; a->regular && k < f->n_bias; ++k) {
      rc_buf_printf(b, "%s{\"term\": ", k ? ", " : "");
      json_term(b, d, f->bias[k].term);
      rc_buf_printf(b, ", \"contribution\": ");
      rc_json_num(b, f->bias[k].contribution);
      rc_buf_printf(b, "}");
    }
    rc_buf_printf(b, "]}");
  }
  rc_buf_printf(b, "], \"interactions\": [");
  for (size_t k = 0; k < a->n_top; ++k) {
    const rc_audit_interaction *x = &a->top[k];
    rc_buf_printf(b, "%s{\"term\": ", k ? ", " : "");
    json_term(b, d, x->term);
    rc_buf_printf(b, ", \"effect\": ");
    rc_json_num(b, x->effect);
    rc_buf_printf(b, ", \"aliases\": [");
    for (size_t p = 0; p < x->n_partners; ++p) {
      rc_buf_printf(b, "%s{\"term\": ", p ? ", " : "");
      json_term(b, d, x->partners[p].term);
      rc_buf_printf(b, ", \"sign\": %d}", x->partners[p].sign);
    }
    rc_buf_printf(b, "], \"biases\": ");
    if (x->main_col >= 0)
      rc_json_str(b, d->name[x->main_col]);
    else
      rc_buf_printf(b, "null");
    rc_buf_printf(b, "}");
  }
  rc_buf_printf(b, "]}");
}

/* ------------------------------------------------------------------- run */

/* The fraction must be two-level over model factors, small enough to run in full. */
static int check_fraction(const rc_design *d)
{
  if (d->n_cols > RC_AUDIT_MAX_COLS) {
    rc_error("doe audit: %zu factors: the full factorial would take 2^%zu runs (at most %d "
             "factors)", d->n_cols, d->n_cols, RC_AUDIT_MAX_COLS);
    return -1;
  }
  for (size_t c = 0; c < d->n_cols; ++c)
    if (d->factor[c] == RC_FACTOR_NONE) {
      rc_error("doe audit: column '%s' is not a model factor", d->name[c]);
      return -1;
    }
  for (size_t i = 0; i < d->n_runs * d->n_cols; ++i)
    if (d->levels[i] != 1 && d->levels[i] != -1) {
      rc_error("doe audit: run %zu: levels must be -1 or +1 (a run of the full factorial)",
               d->run[i / d->n_cols]);
      return -1;
    }
  return 0;
}

/* The options and the model, with the paper's 30/60/90 km/h when no speed is given,
 * and the responses selected (seat and rail by default). */
static int audit_parse(int argc, char **argv, audit_opts *o, rc_format *fmt, int *sel,
                       size_t *n_sel)
{
  const char *const help[] = {usage, rc_cli_design_help, rc_cli_model_help, NULL};
  const int status = rc_cli_parse(argc, argv, help, fmt, take_option, o);
  if (status != RC_CLI_CONTINUE)
    return status;
  rc_cli_model *m = o->m;
  if (!o->speeds_given) {
    static const double paper_speeds[] = {30, 60, 90};   /* the paper's, as doe */
    m->n_speeds = 3;
    memcpy(m->speeds, paper_speeds, sizeof paper_speeds);
    m->cond.speed_kmh = m->speeds[0];
  }
  sel[0] = RC_RESP_SEAT, sel[1] = RC_RESP_RAIL, *n_sel = 2;
  if (rc_cli_model_finish(m) != RC_EXIT_OK)
    return RC_EXIT_USAGE;
  if (o->an.responses && rc_cli_responses_select(o->an.responses, rc_response_names,
                                                 RC_N_RESPONSES, sel, n_sel, "",
                                                 rc_response_list()))
    return RC_EXIT_USAGE;
  if (o->an.interactions) {
    rc_error("doe audit: --interactions: the audit compares main-effects analyses");
    return RC_EXIT_USAGE;
  }
  return RC_CLI_CONTINUE;
}

/* The fraction of the design options. */
static int audit_fraction(const audit_opts *o, rc_design **frac)
{
  if (!(*frac = rc_cli_design_build(&o->design)))
    return RC_EXIT_USAGE;
  return check_fraction(*frac) ? RC_EXIT_USAGE : RC_EXIT_OK;
}

/* The full factorial of the fraction's factors and its every run at every speed
 * (rc_study_at's layout), with progress; NULL after a message. */
static double *audit_run_full(const audit_opts *o, const rc_design *frac, rc_design **full)
{
  const rc_cli_model *m = o->m;
  double *resp = NULL;
  rc_study s;
  rc_io_progress ps;
  rc_cli_study_begin(&s, &ps, m, o->threads, "ridecomfort doe audit", "full-factorial runs");
  size_t bad_row = SIZE_MAX;
  const rc_status st = rc_audit_full_factorial(frac, &s, full, &resp, &bad_row);
  rc_io_progress_end(&ps);
  if (st != RC_OK && bad_row != SIZE_MAX)
    rc_error("doe audit: full factorial run %zu: %s", bad_row + 1, rc_strerror(st));
  else if (st != RC_OK)
    rc_error("doe audit: %s", rc_strerror(st));
  return resp;
}

static void audit_head(rc_buf *b, rc_format fmt, const rc_design *frac, const rc_design *full,
                       double range)
{
  if (fmt == RC_FMT_TEXT)
    rc_buf_printf(b, "Audit of a %zu-run fraction of %zu factors against the full factorial "
                  "(%zu runs), levels +-%g %%\n", frac->n_runs, frac->n_cols, full->n_runs,
                  100 * range);
  else if (fmt == RC_FMT_CSV)
    csv_header(b);
  else
    rc_buf_printf(b, "{\"fraction_runs\": %zu, \"full_runs\": %zu, \"audits\": [",
                  frac->n_runs, full->n_runs);
}

/* The audit of each selected response at each speed, in the format asked for. */
static int audit_emit(const audit_opts *o, rc_format fmt, const int *sel, size_t n_sel,
                      const rc_design *frac, const rc_design *full, const double *resp)
{
  const rc_cli_model *m = o->m;
  rc_doe_options fit_opt;
  rc_cli_analysis_fit_options(&o->an, &fit_opt);
  double *y = malloc(full->n_runs * sizeof *y);
  rc_buf b;
  rc_buf_init(&b);
  int rc = y ? RC_EXIT_OK : RC_EXIT_FAILURE;
  if (!y)
    rc_error("doe audit: out of memory");
  audit_head(&b, fmt, frac, full, m->range);
  for (size_t j = 0, first = 1; rc == RC_EXIT_OK && j < n_sel; ++j)
    for (size_t k = 0; rc == RC_EXIT_OK && k < m->n_speeds; ++k, first = 0) {
      rc_audit_response(resp, full->n_runs, m->n_speeds, k, sel[j], y);
      rc_audit a;
      const rc_status st = rc_audit_run(frac, y, &fit_opt, &a);
      const char *name = rc_response_names[sel[j]];
      if (st != RC_OK) {
        rc_error("doe audit: %s @ %g km/h: %s", name, m->speeds[k],
                 st == RC_ERR_RANGE ? "the analysis is not possible for this design "
                                      "(no error df and no Lenth PSE)"
                                    : rc_strerror(st));
        rc = st == RC_ERR_RANGE ? RC_EXIT_USAGE : RC_EXIT_FAILURE;
      } else if (fmt == RC_FMT_TEXT)
        text_audit(&b, &a, frac, name, rc_response_units[sel[j]], m->speeds[k]);
      else if (fmt == RC_FMT_CSV)
        csv_audit(&b, &a, frac, name, m->speeds[k]);
      else
        json_audit(&b, &a, frac, name, m->speeds[k], (int)first);
    }
  if (fmt == RC_FMT_JSON)
    rc_buf_printf(&b, "]}\n");
  if (rc == RC_EXIT_OK && rc_io_emit(&b, o->out) != 0)
    rc = RC_EXIT_FAILURE;
  rc_buf_free(&b);
  free(y);
  return rc;
}

int rc_cmd_doe_audit(int argc, char **argv)
{
  rc_cli_model m;
  rc_cli_model_init(&m);
  m.max_speeds = RC_MAX_SPEEDS;
  audit_opts o = {.m = &m, .an = {.alpha = 0.05}};
  rc_format fmt = RC_FMT_TEXT;
  int sel[RC_N_RESPONSES];
  size_t n_sel;
  int rc = audit_parse(argc, argv, &o, &fmt, sel, &n_sel);
  if (rc != RC_CLI_CONTINUE)
    return rc;
  rc_design *frac = NULL, *full = NULL;
  double *resp = NULL;
  rc = audit_fraction(&o, &frac);
  if (rc == RC_EXIT_OK && !(resp = audit_run_full(&o, frac, &full)))
    rc = RC_EXIT_FAILURE;
  if (rc == RC_EXIT_OK)
    rc = audit_emit(&o, fmt, sel, n_sel, frac, full, resp);
  free(resp);
  rc_design_free(full);
  rc_design_free(frac);
  return rc;
}
