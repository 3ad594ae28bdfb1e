/* Analysis of a two-level design as the paper's statistics package did it (spec 7):
 * main-effects least squares on the coded columns, effects = 2 b, t and p from
 * Student's t, the Pareto reference line t(1 - alpha/2, df); Lenth's PSE, ME and
 * SME when no error df is left; level means for main-effects plots. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_cdf.h>

#include "doe.h"
#include "lapack.h"

/* A candidate column counts as estimable when its part orthogonal to the columns
 * already in the model keeps more than this fraction of its squared norm (N for
 * a +-1 column). Exact aliases leave rounding error only (~1e-30 N), partial
 * aliases of a real table at least 1/N^2 or so: this is a numerical-rank test. */
#define RANK_TOL 1e-10

struct rc_doe_work {
  size_t max_runs, max_terms;
  double *X;       /* max_runs x (1 + max_terms), column-major: the model matrix */
  double *Q;       /* orthonormal basis of the model's columns, same shape */
  double *cand;    /* one candidate column, max_runs */
  double *yb;      /* right-hand side / solution, max_runs */
  double *rinv;    /* (1 + max_terms)^2, inverse of R */
  double *scratch; /* max_terms, for Lenth's medians */
  double *effects; /* max_terms */
  double *diag;    /* 1 + max_terms: diagonal of (X'X)^-1 */
  size_t *model;   /* term index of model column k (k = 0 is the intercept) */
  double *work;
  int lwork;
};

void rc_doe_options_default(rc_doe_options *o)
{
  o->alpha = 0.05;
  o->method = RC_DOE_AUTO;
  o->interactions = 0;
}

rc_doe_fit *rc_doe_fit_alloc(size_t n_runs, size_t n_cols)
{
  if (n_runs < 2 || n_cols == 0 || n_cols > RC_DOE_MAX_COLS || n_runs > (size_t)1 << 24)
    return NULL;
  rc_doe_fit *fit = calloc(1, sizeof *fit);
  rc_doe_work *w = calloc(1, sizeof *w);
  if (!fit || !w) {
    free(fit);
    free(w);
    return NULL;
  }
  fit->work = w;
  size_t nt = rc_design_n_terms2(n_cols), np = nt + 1;
  w->max_runs = n_runs;
  w->max_terms = nt;
  fit->terms = calloc(nt, sizeof *fit->terms);
  fit->level_mean = calloc(2 * n_cols, sizeof *fit->level_mean);
  fit->level_n = calloc(2 * n_cols, sizeof *fit->level_n);
  w->X = malloc(n_runs * np * sizeof *w->X);
  w->Q = malloc(n_runs * np * sizeof *w->Q);
  w->cand = malloc(n_runs * sizeof *w->cand);
  w->yb = malloc(n_runs * sizeof *w->yb);
  w->rinv = malloc(np * np * sizeof *w->rinv);
  w->scratch = malloc(nt * sizeof *w->scratch);
  w->effects = malloc(nt * sizeof *w->effects);
  w->model = malloc(np * sizeof *w->model);
  w->diag = malloc(np * sizeof *w->diag);
  if (!fit->terms || !fit->level_mean || !fit->level_n || !w->X || !w->Q || !w->cand ||
      !w->yb || !w->rinv || !w->scratch || !w->effects || !w->model || !w->diag) {
    rc_doe_fit_free(fit);
    return NULL;
  }
  /* workspace query at the largest size: dgels' optimum grows with m and n */
  int m = (int)n_runs, n = (int)(np < n_runs ? np : n_runs), one = 1, lwork = -1, info;
  double query;
  dgels_("N", &m, &n, &one, w->X, &m, w->yb, &m, &query, &lwork, &info, 1);
  w->lwork = info == 0 && query >= 1 ? (int)query : m + n * 64;
  w->work = malloc((size_t)w->lwork * sizeof *w->work);
  if (!w->work) {
    rc_doe_fit_free(fit);
    return NULL;
  }
  return fit;
}

void rc_doe_fit_free(rc_doe_fit *fit)
{
  if (!fit)
    return;
  rc_doe_work *w = fit->work;
  if (w) {
    free(w->X);
    free(w->Q);
    free(w->cand);
    free(w->yb);
    free(w->rinv);
    free(w->scratch);
    free(w->effects);
    free(w->model);
    free(w->diag);
    free(w->work);
    free(w);
  }
  free(fit->terms);
  free(fit->level_mean);
  free(fit->level_n);
  free(fit);
}

/* ------------------------------------------------------------------ Lenth */

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

static double median_sorted(const double *v, size_t n)
{
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Lenth (1989): s0 = 1.5 median|c|, PSE = 1.5 median{|c| : |c| < 2.5 s0},
 * ME = t(1 - alpha/2, m/3) PSE, SME = t(gamma, m/3) PSE with
 * gamma = (1 + (1 - alpha)^(1/m)) / 2 (spec 7). */
static void lenth(const double *effects, size_t m, double alpha, double *scratch,
                  double *pse, double *me, double *sme, double *sme_t)
{
  *pse = *me = *sme = *sme_t = NAN;
  if (m < 2)
    return;
  for (size_t i = 0; i < m; ++i)
    scratch[i] = fabs(effects[i]);
  qsort(scratch, m, sizeof *scratch, cmp_double);
  double s0 = 1.5 * median_sorted(scratch, m);
  size_t k = 0;
  while (k < m && scratch[k] < 2.5 * s0)
    ++k;
  *pse = k ? 1.5 * median_sorted(scratch, k) : 0;
  double df = m / 3.0;
  double gamma = 0.5 * (1 + pow(1 - alpha, 1.0 / m));
  *me = gsl_cdf_tdist_Pinv(1 - alpha / 2, df) * *pse;
  *sme_t = gsl_cdf_tdist_Pinv(gamma, df);
  *sme = *sme_t * *pse;
}

void rc_doe_lenth(const double *effects, size_t m, double alpha, double *scratch,
                  double *pse, double *me, double *sme)
{
  double sme_t;
  lenth(effects, m, alpha, scratch, pse, me, sme, &sme_t);
}

/* ------------------------------------------------------------ the model */

/* Candidate terms: every main effect, then (on request) every pair in the order
 * (0,1), (0,2), ..., as in rc_design_aliases. */
static size_t list_terms(rc_doe_fit *fit, size_t n_cols, int interactions)
{
  size_t n = 0;
  for (size_t c = 0; c < n_cols; ++c)
    fit->terms[n++].term = UINT64_C(1) << c;
  if (interactions)
    for (size_t a = 0; a < n_cols; ++a)
      for (size_t b = a + 1; b < n_cols; ++b)
        fit->terms[n++].term = UINT64_C(1) << a | UINT64_C(1) << b;
  return n;
}

static void term_column(const rc_design *d, uint64_t term, double *v)
{
  for (size_t r = 0; r < d->n_runs; ++r) {
    double x = 1;
    for (size_t c = 0; c < d->n_cols; ++c)
      if (term >> c & 1)
        x *= d->levels[r * d->n_cols + c];
    v[r] = x;
  }
}

static double dot(const double *a, const double *b, size_t n)
{
  double s = 0;
  for (size_t i = 0; i < n; ++i)
    s += a[i] * b[i];
  return s;
}

/* Earlier model term whose column is most correlated with v (an exact alias has
 * |r| = 1). */
static size_t strongest_alias(const rc_doe_fit *fit, size_t k_model, const rc_design *d,
                              const double *v)
{
  size_t best = 0;
  double best_r = -1;
  rc_doe_work *w = fit->work;
  for (size_t k = 1; k < k_model; ++k) {
    const double *x = w->X + k * d->n_runs;
    double r = fabs(dot(x, v, d->n_runs));
    if (r > best_r) {
      best_r = r;
      best = w->model[k];
    }
  }
  return best;
}

/* Add terms in order while their columns are independent of those already in
 * (Gram-Schmidt, applied twice for accuracy), never beyond N - 1 terms. */
static void choose_model(rc_doe_fit *fit, const rc_design *d)
{
  rc_doe_work *w = fit->work;
  size_t n = d->n_runs;
  for (size_t r = 0; r < n; ++r) {
    w->X[r] = 1;
    w->Q[r] = 1 / sqrt((double)n);
  }
  w->model[0] = SIZE_MAX;
  size_t k = 1;
  for (size_t t = 0; t < fit->n_terms; ++t) {
    rc_doe_term *term = &fit->terms[t];
    double *v = w->cand;
    term_column(d, term->term, v);
    for (int pass = 0; pass < 2; ++pass)
      for (size_t j = 0; j < k; ++j) {
        const double *q = w->Q + j * n;
        double c = dot(q, v, n);
        for (size_t r = 0; r < n; ++r)
          v[r] -= c * q[r];
      }
    double norm2 = dot(v, v, n);
    if (norm2 <= RANK_TOL * n || k >= n) {
      term_column(d, term->term, v);
      term->estimable = 0;
      term->alias_of = strongest_alias(fit, k, d, v);
      continue;
    }
    double inv = 1 / sqrt(norm2);
    for (size_t r = 0; r < n; ++r)
      w->Q[k * n + r] = v[r] * inv;
    term_column(d, term->term, w->X + k * n);
    w->model[k] = t;
    term->estimable = 1;
    term->alias_of = SIZE_MAX;
    ++k;
  }
  fit->n_model = k - 1;
}

/* Invert the upper-triangular R (p x p, leading dimension ld) into rinv. */
static void invert_upper(const double *R, size_t ld, size_t p, double *rinv)
{
  for (size_t j = 0; j < p; ++j) {
    for (size_t i = 0; i < p; ++i)
      rinv[i + j * p] = 0;
    rinv[j + j * p] = 1 / R[j + j * ld];
    for (size_t i = j; i-- > 0;) {
      double s = 0;
      for (size_t l = i + 1; l <= j; ++l)
        s += R[i + l * ld] * rinv[l + j * p];
      rinv[i + j * p] = -s / R[i + i * ld];
    }
  }
}

static void level_means(rc_doe_fit *fit, const rc_design *d, const double *y)
{
  for (size_t c = 0; c < d->n_cols; ++c) {
    double s[2] = {0, 0};
    size_t m[2] = {0, 0};
    for (size_t r = 0; r < d->n_runs; ++r) {
      int hi = d->levels[r * d->n_cols + c] > 0;
      s[hi] += y[r];
      ++m[hi];
    }
    for (int h = 0; h < 2; ++h) {
      fit->level_mean[2 * c + h] = m[h] ? s[h] / m[h] : NAN;
      fit->level_n[2 * c + h] = m[h];
    }
  }
}

static rc_status check_input(const rc_doe_fit *fit, const rc_design *d, const double *y,
                             const rc_doe_options *opt)
{
  const rc_doe_work *w = fit->work;
  if (d->n_runs > w->max_runs || rc_design_n_terms2(d->n_cols) > w->max_terms ||
      d->n_runs < 2 || !(opt->alpha > 0 && opt->alpha < 1))
    return RC_ERR_RANGE;
  for (size_t i = 0; i < d->n_runs * d->n_cols; ++i)
    if (d->levels[i] != 1 && d->levels[i] != -1)
      return RC_ERR_RANGE;
  for (size_t r = 0; r < d->n_runs; ++r)
    if (!isfinite(y[r]))
      return RC_ERR_RANGE;
  return RC_OK;
}

/* Least squares on the chosen columns: coefficients, RSS, and the diagonal of
 * (X'X)^-1 = R^-1 R^-T from dgels' R. */
static rc_status solve(rc_doe_fit *fit, const rc_design *d, const double *y)
{
  double *diag = fit->work->diag;
  rc_doe_work *w = fit->work;
  int m = (int)d->n_runs, p = (int)fit->n_model + 1, one = 1, info;
  memcpy(w->yb, y, d->n_runs * sizeof *y);
  dgels_("N", &m, &p, &one, w->X, &m, w->yb, &m, w->work, &w->lwork, &info, 1);
  if (info != 0)
    return RC_ERR_LAPACK;
  fit->intercept = w->yb[0];
  fit->rss = 0;
  for (int r = p; r < m; ++r)
    fit->rss += w->yb[r] * w->yb[r];
  invert_upper(w->X, (size_t)m, (size_t)p, w->rinv);
  for (int i = 0; i < p; ++i) {
    double s = 0;
    for (int j = i; j < p; ++j)
      s += w->rinv[i + j * p] * w->rinv[i + j * p];
    diag[i] = s;
  }
  for (int k = 1; k < p; ++k) {
    rc_doe_term *t = &fit->terms[w->model[k]];
    t->coef = w->yb[k];
    t->effect = 2 * t->coef;
  }
  return RC_OK;
}

/* A response equal in every run has no effects: exactly zero, not the least-squares
 * roundoff (whose t would be noise over noise, or 0/0). */
static int is_constant(const double *y, size_t n)
{
  for (size_t i = 1; i < n; ++i)
    if (y[i] != y[0])
      return 0;
  return 1;
}

static void zero_effects(rc_doe_fit *fit)
{
  const rc_doe_work *w = fit->work;
  if (fit->method == RC_DOE_LEAST_SQUARES)
    fit->s = 0;
  fit->pse = fit->me = fit->sme = 0;
  for (size_t k = 1; k <= fit->n_model; ++k) {
    rc_doe_term *t = &fit->terms[w->model[k]];
    t->coef = t->effect = t->se = t->t = 0;
    t->p = 1;
    t->significant = 0;
  }
}

rc_status rc_doe_fit_compute(rc_doe_fit *fit, const rc_design *d, const double *y,
                             const rc_doe_options *opt)
{
  rc_status st = check_input(fit, d, y, opt);
  if (st != RC_OK)
    return st;
  rc_doe_work *w = fit->work;
  fit->n_runs = d->n_runs;
  fit->alpha = opt->alpha;
  fit->n_terms = list_terms(fit, d->n_cols, opt->interactions);
  for (size_t t = 0; t < fit->n_terms; ++t) {
    rc_doe_term *term = &fit->terms[t];
    term->coef = term->effect = term->se = term->t = term->p = NAN;
    term->significant = 0;
  }
  choose_model(fit, d);
  level_means(fit, d, y);
  st = solve(fit, d, y);
  if (st != RC_OK)
    return st;
  size_t m = fit->n_model;
  double df_ls = (double)d->n_runs - 1 - (double)m;

  for (size_t k = 1; k <= m; ++k)
    w->effects[k - 1] = fit->terms[w->model[k]].effect;
  lenth(w->effects, m, opt->alpha, w->scratch, &fit->pse, &fit->me, &fit->sme, &fit->sme_t);

  rc_doe_method method = opt->method;
  if (method == RC_DOE_AUTO)
    method = df_ls > 0 ? RC_DOE_LEAST_SQUARES : RC_DOE_LENTH;
  if (method == RC_DOE_LEAST_SQUARES && df_ls <= 0)
    return RC_ERR_RANGE;
  if (method == RC_DOE_LENTH && !(m >= 2 && fit->pse > 0))
    return RC_ERR_RANGE;
  fit->method = method;
  if (method == RC_DOE_LEAST_SQUARES) {
    fit->df = df_ls;
    fit->s = sqrt(fit->rss / df_ls);
  } else {
    fit->df = m / 3.0;
    fit->s = NAN;
  }
  fit->t_crit = gsl_cdf_tdist_Pinv(1 - opt->alpha / 2, fit->df);
  if (is_constant(y, d->n_runs)) {
    zero_effects(fit);
    return RC_OK;
  }
  for (size_t k = 1; k <= m; ++k) {
    rc_doe_term *t = &fit->terms[w->model[k]];
    t->se = method == RC_DOE_LEAST_SQUARES ? fit->s * sqrt(w->diag[k]) : fit->pse / 2;
    t->t = t->coef / t->se;
    t->p = 2 * gsl_cdf_tdist_Q(fabs(t->t), fit->df);
    t->significant = fabs(t->t) > fit->t_crit;
  }
  return RC_OK;
}

int rc_doe_fit_find(const rc_doe_fit *fit, uint64_t term)
{
  for (size_t t = 0; t < fit->n_terms; ++t)
    if (fit->terms[t].term == term)
      return (int)t;
  return -1;
}

/* ---------------------------------------------------------------- summary */

/* Two significant digits without exponents: 0.042, 1.5, 23, 140. */
static void put_num(rc_sink *s, double x, int plus)
{
  double a = fabs(x);
  int decimals = a > 0 && isfinite(a) ? 1 - (int)floor(log10(a)) : 1;
  if (decimals < 0)
    decimals = 0;
  if (decimals > 12)
    decimals = 12;
  rc_sink_printf(s, plus ? "%+.*f" : "%.*f", decimals, x);
}

/* The estimable term after `prev` (SIZE_MAX: the first) in the order of decreasing
 * |t|, ties by term index; SIZE_MAX after the last. */
static size_t next_by_t(const rc_doe_fit *fit, size_t prev)
{
  size_t best = SIZE_MAX;
  for (size_t t = 0; t < fit->n_terms; ++t) {
    const rc_doe_term *x = &fit->terms[t];
    if (!x->estimable)
      continue;
    if (prev != SIZE_MAX) {
      double tp = fabs(fit->terms[prev].t), tx = fabs(x->t);
      if (tx > tp || (tx == tp && t <= prev))
        continue;
    }
    if (best == SIZE_MAX || fabs(x->t) > fabs(fit->terms[best].t))
      best = t;
  }
  return best;
}

size_t rc_doe_summary(const rc_doe_fit *fit, const rc_design *d, const char *response,
                      double speed_kmh, double range, const char *unit, char *buf,
                      size_t size)
{
  return rc_doe_summary_brief(fit, d, response, speed_kmh, range, unit, SIZE_MAX, buf, size);
}

size_t rc_doe_summary_brief(const rc_doe_fit *fit, const rc_design *d, const char *response,
                            double speed_kmh, double range, const char *unit, size_t max_listed,
                            char *buf, size_t size)
{
  rc_sink s;
  rc_sink_init(&s, buf, size);
  rc_sink_printf(&s, "%s", response);
  if (speed_kmh > 0)
    rc_sink_printf(&s, " @ %g km/h", speed_kmh);
  size_t n_sig = 0;
  for (size_t t = 0; t < fit->n_terms; ++t)
    n_sig += fit->terms[t].estimable && fit->terms[t].significant;
  rc_sink_printf(&s, ": %s (alpha %g, ", n_sig ? "significant" : "nothing significant", fit->alpha);
  if (fit->method == RC_DOE_LENTH) {
    rc_sink_printf(&s, "Lenth PSE ");
    put_num(&s, fit->pse, 0);
    rc_sink_printf(&s, ", t crit %.2f)", fit->t_crit);
  } else {
    rc_sink_printf(&s, "t crit %.2f)", fit->t_crit);
  }
  size_t first = next_by_t(fit, SIZE_MAX);
  size_t listed = n_sig ? n_sig : first != SIZE_MAX;
  rc_sink_printf(&s, n_sig ? ": " : "; the largest is ");
  size_t k = first;
  for (size_t i = 0; i < listed; ++i, k = next_by_t(fit, k)) {
    const rc_doe_term *t = &fit->terms[k];
    if (i == max_listed) {
      rc_sink_printf(&s, " and %zu more", listed - i);
      break;
    }
    if (i)
      rc_sink_printf(&s, ", ");
    rc_design_term_put(&s, d, t->term);
    rc_sink_printf(&s, " ");
    put_num(&s, t->effect, 1);
    rc_sink_printf(&s, " (t %.1f)", t->t);
  }
  /* What the strongest significant main effect means: its coefficient is the
   * change from nominal to the + level. */
  k = first;
  for (size_t i = 0; i < n_sig; ++i, k = next_by_t(fit, k)) {
    const rc_doe_term *t = &fit->terms[k];
    if (__builtin_popcountll(t->term) != 1)
      continue;
    rc_sink_printf(&s, "; raising ");
    rc_design_term_put(&s, d, t->term);
    if (range > 0)
      rc_sink_printf(&s, " %g %%", 100 * range);
    else
      rc_sink_printf(&s, " to its + level");
    rc_sink_printf(&s, " %s %s r.m.s. by about ", t->coef >= 0 ? "raises" : "lowers", response);
    put_num(&s, fabs(t->coef), 0);
    if (unit && *unit)
      rc_sink_printf(&s, " %s", unit);
    break;
  }
  return s.len;
}
