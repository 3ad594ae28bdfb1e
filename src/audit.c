/* The fraction audit (issue 14): a fraction's main-effects analysis against the
 * full factorial it is a part of. Every term's full-factorial effect comes from one
 * fast Walsh-Hadamard transform; a regular fraction's estimate of main effect i is
 * then exactly sum over the words w of its defining relation (and I) of
 * sign(w) effect(i * w), which names the terms that bias it. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audit.h"
#include "sensitivity.h"

rc_status rc_audit_effects(size_t n, const double *y, double *effect)
{
  if (n == 0 || n > RC_AUDIT_MAX_COLS)
    return RC_ERR_RANGE;
  const size_t N = (size_t)1 << n;
  memcpy(effect, y, N * sizeof *y);
  /* H[T] = sum_r y_r (-1)^|T & r| */
  for (size_t len = 1; len < N; len <<= 1)
    for (size_t i = 0; i < N; i += 2 * len)
      for (size_t j = i; j < i + len; ++j) {
        double a = effect[j], b = effect[j + len];
        effect[j] = a + b;
        effect[j + len] = a - b;
      }
  /* x_c = +1 where bit c is set: prod x_c = (-1)^|T| (-1)^|T & r| */
  for (size_t t = 0; t < N; ++t)
    effect[t] *= (__builtin_popcountll(t) & 1 ? -2.0 : 2.0) / (double)N;
  return RC_OK;
}

/* Standard-order index of row r: bit c set when column c is at +1. */
static size_t run_key(const rc_design *d, size_t r)
{
  size_t key = 0;
  for (size_t c = 0; c < d->n_cols; ++c)
    if (d->levels[r * d->n_cols + c] > 0)
      key |= (size_t)1 << c;
  return key;
}

/* Main-effects analysis of design d with responses looked up in y_full. */
static rc_status fit_main(const rc_design *d, const double *y_full, const rc_doe_options *opt,
                          rc_audit_est *est, size_t stride)
{
  double *y = malloc(d->n_runs * sizeof *y);
  rc_doe_fit *fit = rc_doe_fit_alloc(d->n_runs, d->n_cols);
  rc_status st = y && fit ? RC_OK : RC_ERR_NOMEM;
  if (st == RC_OK) {
    for (size_t r = 0; r < d->n_runs; ++r)
      y[r] = y_full[run_key(d, r)];
    rc_doe_options o = *opt;
    o.interactions = 0;
    st = rc_doe_fit_compute(fit, d, y, &o);
  }
  for (size_t c = 0; c < d->n_cols && st == RC_OK; ++c) {
    const rc_doe_term *t = &fit->terms[c];   /* main effects come first, in column order */
    rc_audit_est *e = (rc_audit_est *)((char *)est + c * stride);
    e->effect = t->estimable ? t->effect : NAN;
    e->t = t->estimable ? t->t : NAN;
    e->significant = t->estimable && t->significant;
  }
  rc_doe_fit_free(fit);
  free(y);
  return st;
}

/* The fold-over: frac followed by its runs with the signs of `flip` columns reversed
 * (all columns: the full fold-over). */
static rc_design *fold_over(const rc_design *frac, uint64_t flip)
{
  rc_design *f = rc_design_alloc(2 * frac->n_runs, frac->n_cols);
  if (!f)
    return NULL;
  size_t nc = frac->n_cols;
  for (size_t c = 0; c < nc; ++c)
    rc_design_set_name(f, c, frac->name[c]);
  for (size_t r = 0; r < frac->n_runs; ++r)
    for (size_t c = 0; c < nc; ++c) {
      double x = frac->levels[r * nc + c];
      f->levels[r * nc + c] = x;
      f->levels[(frac->n_runs + r) * nc + c] = flip >> c & 1 ? -x : x;
    }
  return f;
}

/* The largest two-factor interactions of the full factorial and their chains in the
 * fraction. */
static rc_status top_interactions(const rc_design *frac, const double *effect, rc_audit *a)
{
  size_t nc = frac->n_cols, nt = rc_design_n_terms2(nc), n_chains;
  rc_alias *al = malloc(nt * sizeof *al);
  if (!al)
    return RC_ERR_NOMEM;
  rc_status st = rc_design_aliases(frac, al, &n_chains);
  a->n_top = 0;
  for (size_t slot = 0; slot < RC_AUDIT_TOP && st == RC_OK; ++slot) {
    /* the next largest |effect| not yet taken, ties to the lower term index */
    uint64_t best = 0;
    for (size_t i = 0; i < nc; ++i)
      for (size_t j = i + 1; j < nc; ++j) {
        uint64_t t = UINT64_C(1) << i | UINT64_C(1) << j;
        int taken = 0;
        for (size_t k = 0; k < a->n_top; ++k)
          taken |= a->top[k].term == t;
        if (!taken && (!best || fabs(effect[t]) > fabs(effect[best])))
          best = t;
      }
    if (!best)
      break;
    rc_audit_interaction *x = &a->top[a->n_top++];
    memset(x, 0, sizeof *x);
    x->term = best;
    x->effect = effect[best];
    x->main_col = -1;
    size_t at = 0;
    while (at < nt && al[at].term != best)
      ++at;
    for (size_t k = 0; k < nt && at < nt; ++k) {
      if (al[k].chain != al[at].chain || k == at)
        continue;
      int sign = al[k].sign * al[at].sign;
      if (__builtin_popcountll(al[k].term) == 1) {
        x->main_col = __builtin_ctzll(al[k].term);
        x->main_sign = sign;
      }
      if (x->n_partners < RC_AUDIT_MAX_CHAIN)
        x->partners[x->n_partners++] = (rc_audit_alias){al[k].term, sign};
      ++x->n_partners_total;
    }
  }
  free(al);
  return st;
}

/* frac estimate of main effect c - its full effect = sum over the words w of
 * sign(w) effect(c * w); keep the largest contributions. */
static rc_status main_biases(const rc_design *frac, const double *effect, rc_audit *a)
{
  size_t nc = frac->n_cols, n_words;
  size_t pattern[RC_AUDIT_MAX_COLS + 1];
  rc_status st = rc_design_relation(frac, pattern, NULL, 0, &n_words);
  if (st != RC_OK)
    return st;
  rc_word *w = malloc((n_words ? n_words : 1) * sizeof *w);
  if (!w)
    return RC_ERR_NOMEM;
  st = rc_design_relation(frac, pattern, w, n_words, &n_words);
  for (size_t c = 0; c < nc && st == RC_OK; ++c) {
    rc_audit_factor *f = &a->factor[c];
    f->n_bias = 0;
    f->bias_total = 0;
    for (size_t k = 0; k < n_words; ++k) {
      uint64_t term = (UINT64_C(1) << c) ^ w[k].cols;
      double contrib = w[k].sign * effect[term];
      f->bias_total += contrib;
      /* insert among the largest |contribution| */
      size_t pos = f->n_bias;
      while (pos > 0 && fabs(f->bias[pos - 1].contribution) < fabs(contrib))
        --pos;
      if (pos >= RC_AUDIT_MAX_BIAS)
        continue;
      size_t last = f->n_bias < RC_AUDIT_MAX_BIAS ? f->n_bias : RC_AUDIT_MAX_BIAS - 1;
      memmove(&f->bias[pos + 1], &f->bias[pos], (last - pos) * sizeof f->bias[0]);
      f->bias[pos] = (rc_audit_bias_term){term, contrib};
      if (f->n_bias < RC_AUDIT_MAX_BIAS)
        ++f->n_bias;
    }
  }
  free(w);
  return st;
}

static double abs_or_zero(double x)
{
  return isfinite(x) ? fabs(x) : 0;
}

static int largest(const rc_audit *a, size_t which)
{
  int best = -1;
  double bv = -1;
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_factor *f = &a->factor[c];
    double v = abs_or_zero(which == 0 ? f->full.effect : which == 1 ? f->frac.effect : f->fold.effect);
    if (v > bv) {
      bv = v;
      best = (int)c;
    }
  }
  return best;
}

static int is_false_positive(const rc_audit_factor *f)
{
  return f->frac.significant && (!f->full.significant || (f->frac.effect > 0) != (f->full.effect > 0));
}

static int is_missed(const rc_audit *a, const rc_audit_factor *f)
{
  double top = abs_or_zero(a->factor[a->top_full].full.effect);
  return f->full.significant && fabs(f->full.effect) >= RC_AUDIT_IMPORTANT * top &&
         !f->frac.significant;
}

/* Effects of a deterministic model that are zero come out as rounding noise
 * (1e-16 of the response); set them to zero so that ties rank as ties. */
static void zero_rounding(rc_audit *a)
{
  double scale = 0;
  for (size_t c = 0; c < a->n_cols; ++c)
    scale = fmax(scale, fmax(abs_or_zero(a->factor[c].full.effect),
                             abs_or_zero(a->factor[c].frac.effect)));
  for (size_t c = 0; c < a->n_cols; ++c) {
    rc_audit_est *e[3] = {&a->factor[c].full, &a->factor[c].frac, &a->factor[c].fold};
    for (int k = 0; k < 3; ++k)
      if (fabs(e[k]->effect) < 1e-10 * scale)
        e[k]->effect = 0;
  }
}

static void judge(rc_audit *a)
{
  zero_rounding(a);
  double fr[RC_AUDIT_MAX_COLS], fu[RC_AUDIT_MAX_COLS], fo[RC_AUDIT_MAX_COLS];
  for (size_t c = 0; c < a->n_cols; ++c) {
    fu[c] = abs_or_zero(a->factor[c].full.effect);
    fr[c] = abs_or_zero(a->factor[c].frac.effect);
    fo[c] = abs_or_zero(a->factor[c].fold.effect);
  }
  a->tau_frac = rc_sens_kendall(fr, fu, a->n_cols);
  a->tau_fold = rc_sens_kendall(fo, fu, a->n_cols);
  a->top_full = largest(a, 0);
  a->top_frac = largest(a, 1);
  a->n_false = a->n_missed = 0;
  a->fold_changes = largest(a, 2) != a->top_frac;
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_factor *f = &a->factor[c];
    a->n_false += is_false_positive(f);
    a->n_missed += is_missed(a, f);
    a->fold_changes |= f->fold.significant != f->frac.significant;
  }
  a->reliable = a->n_false == 0 && a->n_missed == 0 && a->top_frac == a->top_full;
}

/* Fold on every column when that gives new runs (a word of odd length), else on the
 * first column of the largest interaction, which de-aliases its chain. */
static uint64_t fold_columns(const rc_design *frac, const rc_audit *a)
{
  size_t pattern[RC_AUDIT_MAX_COLS + 1], n_words;
  if (rc_design_relation(frac, pattern, NULL, 0, &n_words) != RC_OK)
    return ~UINT64_C(0);
  for (size_t len = 1; len <= frac->n_cols; len += 2)
    if (pattern[len])
      return ~UINT64_C(0);
  if (!a->n_top)
    return 1;
  return a->top[0].term & -a->top[0].term;
}

rc_status rc_audit_run(const rc_design *frac, const double *y_full, const rc_doe_options *opt,
                       rc_audit *a)
{
  size_t nc = frac->n_cols;
  if (nc == 0 || nc > RC_AUDIT_MAX_COLS || frac->n_runs < 2)
    return RC_ERR_RANGE;
  for (size_t i = 0; i < frac->n_runs * nc; ++i)
    if (frac->levels[i] != 1 && frac->levels[i] != -1)
      return RC_ERR_RANGE;
  memset(a, 0, sizeof *a);
  a->n_cols = nc;
  a->frac_runs = frac->n_runs;
  a->full_runs = (size_t)1 << nc;
  rc_design_props props;
  double *effect = malloc(a->full_runs * sizeof *effect);
  const char *names[RC_AUDIT_MAX_COLS];
  for (size_t c = 0; c < nc; ++c)
    names[c] = frac->name[c];
  rc_design *full = NULL, *fold = NULL;
  rc_status st = effect ? rc_design_check(frac, &props) : RC_ERR_NOMEM;
  if (st == RC_OK) {
    a->regular = props.regular;
    st = rc_audit_effects(nc, y_full, effect);
  }
  if (st == RC_OK)
    st = rc_design_full(names, nc, &full, NULL);
  const size_t stride = sizeof(rc_audit_factor);
  if (st == RC_OK)
    st = fit_main(full, y_full, opt, &a->factor[0].full, stride);
  if (st == RC_OK)
    st = fit_main(frac, y_full, opt, &a->factor[0].frac, stride);
  if (st == RC_OK)
    st = top_interactions(frac, effect, a);
  if (st == RC_OK && a->regular)
    st = main_biases(frac, effect, a);
  if (st == RC_OK) {
    a->fold_cols = fold_columns(frac, a) & ((UINT64_C(1) << nc) - 1);
    a->fold_runs = 2 * frac->n_runs;
    fold = fold_over(frac, a->fold_cols);
    rc_design_props fp;
    st = fold ? rc_design_check(fold, &fp) : RC_ERR_NOMEM;
    if (st == RC_OK && fp.distinct) {
      st = fit_main(fold, y_full, opt, &a->factor[0].fold, stride);
    } else if (st == RC_OK) {
      /* the fraction holds every mirror image (a full factorial): nothing to add */
      a->fold_cols = 0;
      a->fold_runs = 0;
      for (size_t c = 0; c < nc; ++c)
        a->factor[c].fold = a->factor[c].frac;
    }
  }
  if (st == RC_OK)
    judge(a);
  rc_design_free(fold);
  rc_design_free(full);
  free(effect);
  return st;
}

/* ---------------------------------------------------------------- verdict */

/* The factors significant in the fraction, "c_sr, k_t and k_d". */
static void put_significant(rc_sink *s, const rc_audit *a, const rc_design *d)
{
  size_t n = 0, total = 0;
  for (size_t c = 0; c < a->n_cols; ++c)
    total += a->factor[c].frac.significant;
  for (size_t c = 0; c < a->n_cols; ++c)
    if (a->factor[c].frac.significant) {
      rc_sink_printf(s, "%s", n == 0 ? "" : n + 1 == total ? " and " : ", ");
      rc_design_term_put(s, d, UINT64_C(1) << c);
      ++n;
    }
}

size_t rc_audit_verdict(const rc_audit *a, const rc_design *frac, const char *response,
                        double speed_kmh, char *buf, size_t size)
{
  rc_sink s;
  rc_sink_init(&s, buf, size);
  rc_sink_printf(&s, "the %zu-run study is %sreliable for this car", a->frac_runs, a->reliable ? "" : "not ");
  if (speed_kmh > 0)
    rc_sink_printf(&s, " at %g km/h", speed_kmh);
  rc_sink_printf(&s, " (%s), because ", response);
  size_t n_sig = 0;
  for (size_t c = 0; c < a->n_cols; ++c)
    n_sig += a->factor[c].frac.significant;
  if (a->reliable && n_sig == 0) {
    rc_sink_printf(&s, "like the full %zu-run factorial it finds no factor significant, and both rank ",
        a->full_runs);
    rc_design_term_put(&s, frac, UINT64_C(1) << a->top_full);
    rc_sink_printf(&s, " first");
    return s.len;
  }
  if (a->reliable) {
    rc_sink_printf(&s, "the factors it calls significant (");
    put_significant(&s, a, frac);
    rc_sink_printf(&s, ") are those the full %zu-run factorial finds, with the same signs, and both rank ",
        a->full_runs);
    rc_design_term_put(&s, frac, UINT64_C(1) << a->top_full);
    rc_sink_printf(&s, " first (Kendall tau %.2f)", a->tau_frac);
    if (a->n_top && a->top[0].main_col < 0) {
      rc_sink_printf(&s, "; its largest interaction, ");
      rc_design_term_put(&s, frac, a->top[0].term);
      rc_sink_printf(&s, ", biases no main effect");
    }
    return s.len;
  }
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_factor *f = &a->factor[c];
    if (!is_false_positive(f))
      continue;
    rc_sink_printf(&s, "it calls ");
    rc_design_term_put(&s, frac, UINT64_C(1) << c);
    rc_sink_printf(&s, " significant (%+.2g), which the full %zu-run factorial ", f->frac.effect, a->full_runs);
    if (f->full.significant)
      rc_sink_printf(&s, "finds with the other sign (%+.2g)", f->full.effect);
    else if (f->full.effect == 0)
      rc_sink_printf(&s, "does not (its true effect is 0)");
    else
      rc_sink_printf(&s, "does not (true effect %+.2g)", f->full.effect);
    if (f->n_bias && fabs(f->bias[0].contribution) > 0.1 * fabs(f->frac.effect)) {
      rc_sink_printf(&s, ": its estimate is biased by its alias ");
      rc_design_term_put(&s, frac, f->bias[0].term);
      rc_sink_printf(&s, " (%+.2g)", f->bias[0].contribution);
    }
    return s.len;
  }
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_factor *f = &a->factor[c];
    if (!is_missed(a, f))
      continue;
    double top = fabs(a->factor[a->top_full].full.effect);
    rc_sink_printf(&s, "it misses ");
    rc_design_term_put(&s, frac, UINT64_C(1) << c);
    rc_sink_printf(&s, ", which the full %zu-run factorial finds significant with %.0f %% of the largest "
        "effect (%+.2g)", a->full_runs, 100 * fabs(f->full.effect) / top, f->full.effect);
    return s.len;
  }
  rc_sink_printf(&s, "its largest effect is ");
  rc_design_term_put(&s, frac, UINT64_C(1) << a->top_frac);
  rc_sink_printf(&s, ", but the full %zu-run factorial's is ", a->full_runs);
  rc_design_term_put(&s, frac, UINT64_C(1) << a->top_full);
  return s.len;
}

rc_status rc_audit_full_factorial(const rc_design *frac, const rc_study *s, rc_design **full,
                                  double **responses, size_t *bad_row)
{
  *responses = NULL;
  const char *names[RC_AUDIT_MAX_COLS];
  if (frac->n_cols > RC_AUDIT_MAX_COLS) {
    *full = NULL;
    return RC_ERR_RANGE;
  }
  for (size_t c = 0; c < frac->n_cols; ++c)
    names[c] = frac->name[c];
  rc_status st = rc_design_full(names, frac->n_cols, full, NULL);
  if (st != RC_OK)
    return st;
  double *y = malloc((*full)->n_runs * s->n_speeds * RC_N_RESPONSES * sizeof *y);
  st = y ? rc_study_run(*full, s, y, bad_row) : RC_ERR_NOMEM;
  if (st != RC_OK) {
    free(y);
    rc_design_free(*full);
    *full = NULL;
    return st;
  }
  *responses = y;
  return RC_OK;
}

void rc_audit_response(const double *responses, size_t n_runs, size_t n_speeds, size_t k,
                       int j, double *y_full)
{
  for (size_t r = 0; r < n_runs; ++r)
    y_full[r] = rc_study_at(responses, n_speeds, r, k)[j];
}
