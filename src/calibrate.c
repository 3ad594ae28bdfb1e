/* Calibration to 4-poster data: GSL multifit_nlinear on the log PSD. See calibrate.h. */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multifit_nlinear.h>

#include "calibrate.h"

/* ------------------------------------------------------------------- items */

rc_status rc_cal_item_parse(const char *name, rc_cal_item *item)
{
  memset(item, 0, sizeof *item);
  if (strlen(name) >= sizeof item->name)
    return RC_ERR_UNKNOWN;
  strcpy(item->name, name);
  int p = rc_params_lookup(name);
  if (p >= 0) {
    item->n = 1;
    item->index[0] = (size_t)p;
    return RC_OK;
  }
  int f = rc_factor_lookup(name);
  if (f < 0)
    return RC_ERR_UNKNOWN;
  for (size_t i = 0; i < RC_N_PARAMS && item->n < RC_CAL_MAX_GROUP; ++i)
    if (rc_param_table[i].factor == (rc_factor)f)
      item->index[item->n++] = i;
  return item->n ? RC_OK : RC_ERR_UNKNOWN;
}

void rc_cal_problem_default(rc_cal_problem *pb)
{
  memset(pb, 0, sizeof *pb);
  pb->output = RC_OUT_MOUNT_4;
  rc_sweep_default(&pb->sweep);
  pb->f_lo = pb->sweep.f0;
  pb->f_hi = pb->sweep.f1;
  pb->bound = 0.05;
  pb->tol = 1e-7;
  pb->max_iter = 100;
}

/* ----------------------------------------------------------------- context */

typedef struct {
  const rc_params *start;
  const rc_cal_problem *pb;
  const rc_cal_data *data;
  rc_fourposter *fp;
  /* time series: the model is simulated at rate/decim, with segments nseg/decim, so that
   * its Welch bins and segment times are the measurement's */
  rc_welch *welch;
  size_t decim, n_model, n_use, sub;
  size_t n_record;   /* a measured PSD's record of the sweep, for its Welch weight */
  double *y, *P, *nodes;   /* nodes: the sweep at the model's substeps, computed once */
  /* the points: Welch bin or index into data->f, and ln of the measured PSD */
  size_t n_points;
  size_t *bin;
  double *f, *ln_meas;
  size_t evaluations;
  /* the optimiser's variables: s_j = 1 + bound sin(u_j) for the active j, the others held
   * on a bound (fixed_j = -1 or +1) or, undetermined, at the start (held_j, s_j = 1);
   * act[] lists the active ones */
  double u[RC_CAL_MAX_FREE];
  int fixed[RC_CAL_MAX_FREE], held[RC_CAL_MAX_FREE];
  size_t act[RC_CAL_MAX_FREE], n_act;
  rc_status model_status;   /* why gsl_f failed */
  /* the last residuals gsl_f computed, and where: the Jacobian at that point reuses them */
  double *r_last;
  double u_last[RC_CAL_MAX_FREE];
  int have_last;
} cal_ctx;

static void ctx_free(cal_ctx *c)
{
  rc_fourposter_free(c->fp);
  rc_welch_free(c->welch);
  free(c->y);
  free(c->P);
  free(c->nodes);
  free(c->bin);
  free(c->f);
  free(c->ln_meas);
  free(c->r_last);
}

static int is_pow2(size_t n)
{
  return n >= 8 && (n & (n - 1)) == 0;
}

/* The largest power of two d with rate/d >= 4 f_max (a Nyquist frequency twice the
 * highest input frequency) and nseg/d >= 64: Welch of the decimated model record has the
 * same bins and segment times as the measurement's. */
static size_t decimation(double rate, size_t nseg, double f_max)
{
  size_t d = 1;
  while (nseg / (2 * d) >= 64 && rate / (double)(2 * d) >= 4 * f_max)
    d *= 2;
  return d;
}

/* A measured record: the model simulates the sweep decimated, and the measurement's
 * PSD goes through the same Welch estimator. *max_points: its bins. */
static rc_status ctx_init_record(cal_ctx *c, const rc_cal_problem *pb, const rc_cal_data *data,
                                 size_t *max_points)
{
  const size_t nseg = data->nseg;
  if (!is_pow2(nseg) || !(data->rate_hz > 0) || !isfinite(data->rate_hz))
    return RC_ERR_RANGE;
  const size_t n_sweep = rc_sweep_samples(&pb->sweep, data->rate_hz);
  if (data->n < n_sweep)
    return RC_ERR_RANGE;
  const size_t K = rc_welch_segments(nseg, n_sweep);
  if (K == 0)
    return RC_ERR_RANGE;
  c->n_use = (K - 1) * (nseg / 4) + nseg;
  c->decim = decimation(data->rate_hz, nseg, fmax(pb->sweep.f0, pb->sweep.f1));
  c->n_model = c->n_use / c->decim;
  const double rate = data->rate_hz / (double)c->decim;
  c->sub = rc_fourposter_substeps(&pb->sweep, rate, pb->tol);
  const size_t n_nodes = rc_fourposter_nodes(c->n_model, c->sub);
  c->welch = rc_welch_alloc(nseg);
  c->y = malloc(c->n_use * sizeof *c->y);
  c->P = malloc((nseg / 2 + 1) * sizeof *c->P);
  c->nodes = malloc(3 * n_nodes * sizeof *c->nodes);
  if (!c->welch || !c->y || !c->P || !c->nodes)
    return RC_ERR_NOMEM;
  rc_status st = rc_fourposter_input(&pb->sweep, rate, c->n_model, c->sub, c->nodes);
  if (st != RC_OK)
    return st;
  st = rc_welch_psd(c->welch, data->x, c->n_use, data->rate_hz, c->P);
  *max_points = nseg / 2 + 1;
  return st;
}

/* A measured PSD: its points, and the record length its Welch segments imply. */
static rc_status ctx_init_psd(cal_ctx *c, const rc_cal_problem *pb, const rc_cal_data *data,
                              size_t *max_points)
{
  if (!data->f || !data->psd || data->nf == 0)
    return RC_ERR_RANGE;
  if (data->nseg > 0) {
    if (!(data->rate_hz > 0) || !isfinite(data->rate_hz))
      return RC_ERR_RANGE;
    c->n_record = rc_sweep_samples(&pb->sweep, data->rate_hz);
    if (rc_welch_segments(data->nseg, c->n_record) == 0)
      return RC_ERR_RANGE;
  }
  *max_points = data->nf;
  return RC_OK;
}

/* The bins fitted: inside [f_lo, f_hi], a positive PSD, and with a Welch record only
 * those the estimator weighs at least half fully. */
static rc_status ctx_select_bins(cal_ctx *c, const rc_cal_problem *pb, const rc_cal_data *data,
                                 size_t max_points)
{
  c->bin = malloc(max_points * sizeof *c->bin);
  c->f = malloc(max_points * sizeof *c->f);
  c->ln_meas = malloc(max_points * sizeof *c->ln_meas);
  c->r_last = malloc(max_points * sizeof *c->r_last);
  if (!c->bin || !c->f || !c->ln_meas || !c->r_last)
    return RC_ERR_NOMEM;
  const rc_sweep *sw = &pb->sweep;
  const double sweep_lo = fmin(sw->f0, sw->f1), sweep_hi = fmax(sw->f0, sw->f1);
  const size_t n_rec = data->x ? c->n_use : c->n_record;
  const int welch = data->nseg > 0;
  const double interior =
      welch ? rc_welch_time_weight(data->nseg, n_rec, data->rate_hz, 0.5 * sw->duration) : 0;
  for (size_t k = 0; k < max_points; ++k) {
    const double f = data->x ? (double)k * data->rate_hz / (double)data->nseg : data->f[k];
    const double P = data->x ? c->P[k] : data->psd[k];
    if (!(f >= pb->f_lo && f <= pb->f_hi && P > 0 && isfinite(P)))
      continue;
    /* A record's Welch PSD sees the sweep's ends with little or no weight (the first and
     * last segments taper, trailing samples are dropped): there the measurement is noise
     * the model does not have. */
    if (welch && !(f >= sweep_lo && f <= sweep_hi &&
                   rc_welch_time_weight(data->nseg, n_rec, data->rate_hz,
                                        rc_sweep_time(sw, f)) >= 0.5 * interior))
      continue;
    c->bin[c->n_points] = k;
    c->f[c->n_points] = f;
    c->ln_meas[c->n_points] = log(P);
    ++c->n_points;
  }
  return c->n_points ? RC_OK : RC_ERR_RANGE;
}

static rc_status ctx_init(cal_ctx *c, const rc_params *start, const rc_cal_problem *pb,
                          const rc_cal_data *data)
{
  memset(c, 0, sizeof *c);
  c->start = start;
  c->pb = pb;
  c->data = data;
  rc_status st = rc_sweep_check(&pb->sweep);
  if (st != RC_OK)
    return st;
  if (pb->sweep.f0 == pb->sweep.f1 || !(pb->f_lo < pb->f_hi) || !(pb->tol > 0) ||
      (int)pb->output < 0 || pb->output >= RC_N_ACC_OUTPUTS)
    return RC_ERR_RANGE;
  c->fp = rc_fourposter_alloc();
  if (!c->fp)
    return RC_ERR_NOMEM;
  size_t max_points = 0;
  st = data->x ? ctx_init_record(c, pb, data, &max_points) : ctx_init_psd(c, pb, data, &max_points);
  if (st == RC_OK)
    st = ctx_select_bins(c, pb, data, max_points);
  if (st != RC_OK || !data->x)
    return st;
  /* the model side: decimated record, segments nseg/decim */
  rc_welch_free(c->welch);
  c->welch = rc_welch_alloc(data->nseg / c->decim);
  return c->welch ? RC_OK : RC_ERR_NOMEM;
}

/* ln S_model at the points for parameters p. */
static rc_status model_log_psd(cal_ctx *c, const rc_params *p, double *out)
{
  const rc_cal_problem *pb = c->pb;
  ++c->evaluations;
  rc_fourposter_set_unloaded(c->fp, pb->unloaded);
  rc_status st = rc_fourposter_setup(c->fp, p, &pb->output, 1);
  if (st != RC_OK)
    return st;
  if (c->data->x) {
    double rate = c->data->rate_hz / (double)c->decim;
    st = rc_fourposter_response(c->fp, c->nodes, rate, c->n_model, c->sub, c->y);
    if (st == RC_OK)
      st = rc_welch_psd(c->welch, c->y, c->n_model, rate, c->P);
    if (st != RC_OK)
      return st;
    for (size_t i = 0; i < c->n_points; ++i)
      out[i] = log(c->P[c->bin[i]]);
  } else {
    st = rc_fourposter_predict(c->fp, 0, &pb->sweep, c->data->rate_hz, c->data->nseg,
                               c->n_record, c->f, c->n_points, out);
    if (st != RC_OK)
      return st;
    for (size_t i = 0; i < c->n_points; ++i)
      out[i] = log(out[i]);
  }
  for (size_t i = 0; i < c->n_points; ++i)
    if (!isfinite(out[i]))
      return RC_ERR_RANGE;
  return RC_OK;
}

/* Parameters for scales s[n_free]: every member of item j is start * s_j. */
static void apply_scales(const cal_ctx *c, const double *s, rc_params *p)
{
  *p = *c->start;
  for (size_t j = 0; j < c->pb->n_free; ++j)
    for (size_t m = 0; m < c->pb->free[j].n; ++m) {
      size_t i = c->pb->free[j].index[m];
      *rc_params_at(p, i) = rc_params_get(c->start, i) * s[j];
    }
}

static rc_status residuals_at(cal_ctx *c, const double *s, double *r)
{
  rc_params p;
  apply_scales(c, s, &p);
  rc_status st = model_log_psd(c, &p, r);
  if (st != RC_OK)
    return st;
  for (size_t i = 0; i < c->n_points; ++i)
    r[i] -= c->ln_meas[i];
  return RC_OK;
}

/* The bound by a transformation: s = 1 + bound sin(u), inside the bounds for every u,
 * at a bound with zero slope. x holds the active u; NULL takes them from c->u. */
static void scales_of(const cal_ctx *c, const gsl_vector *x, double *s)
{
  const double b = c->pb->bound;
  for (size_t j = 0; j < c->pb->n_free; ++j)
    s[j] = c->held[j] ? 1 : c->fixed[j] ? 1 + b * c->fixed[j] : 1 + b * sin(c->u[j]);
  for (size_t a = 0; x && a < c->n_act; ++a)
    s[c->act[a]] = 1 + b * sin(gsl_vector_get(x, a));
}

static int gsl_f(const gsl_vector *x, void *data, gsl_vector *f)
{
  cal_ctx *c = data;
  double s[RC_CAL_MAX_FREE];
  scales_of(c, x, s);
  c->have_last = 0;
  rc_status st = residuals_at(c, s, f->data);
  if (st != RC_OK) {
    c->model_status = st;
    return GSL_EDOM;
  }
  memcpy(c->r_last, f->data, c->n_points * sizeof *c->r_last);
  for (size_t a = 0; a < c->n_act; ++a)
    c->u_last[a] = gsl_vector_get(x, a);
  c->have_last = 1;
  return GSL_SUCCESS;
}

static int at_last(const cal_ctx *c, const gsl_vector *x)
{
  if (!c->have_last)
    return 0;
  for (size_t a = 0; a < c->n_act; ++a)
    if (gsl_vector_get(x, a) != c->u_last[a])
      return 0;
  return 1;
}

/* Forward differences in u: the residuals are smooth in the parameters (fixed steps, no
 * adaptivity), so a step of 1e-6 rad (a scale change of 1e-6 bound) is accurate to ~1e-6. */
static int gsl_df(const gsl_vector *x, void *data, gsl_matrix *J)
{
  cal_ctx *c = data;
  const size_t n = c->n_points;
  const double h = 1e-6;
  double *r0 = malloc(2 * n * sizeof *r0), *r1 = r0 ? r0 + n : NULL;
  double s[RC_CAL_MAX_FREE];
  if (!r0)
    return GSL_ENOMEM;
  rc_status st = RC_OK;
  scales_of(c, x, s);
  if (at_last(c, x))
    memcpy(r0, c->r_last, n * sizeof *r0);
  else
    st = residuals_at(c, s, r0);
  for (size_t a = 0; a < c->n_act && st == RC_OK; ++a) {
    size_t j = c->act[a];
    double keep = s[j];
    s[j] = 1 + c->pb->bound * sin(gsl_vector_get(x, a) + h);
    st = residuals_at(c, s, r1);
    for (size_t i = 0; st == RC_OK && i < n; ++i)
      gsl_matrix_set(J, i, a, (r1[i] - r0[i]) / h);
    s[j] = keep;
  }
  free(r0);
  if (st != RC_OK)
    c->model_status = st;
  return st == RC_OK ? GSL_SUCCESS : GSL_EDOM;
}

/* Within 1e-4 bound of a bound: sin u within 1e-4 of +-1. */
static int near_bound(double u)
{
  double sn = sin(u);
  return sn >= 1 - 1e-4 ? 1 : sn <= -1 + 1e-4 ? -1 : 0;
}

/* Trust-region Levenberg-Marquardt on the active variables until converged (xtol 1e-5 in
 * u: a scale to ~1e-5 bound), out of iterations, or one of them reaches a bound; there the
 * slope of s(u) vanishes and convergence would be only linear, so the caller fixes it. */
static rc_status fit_active(cal_ctx *c, size_t max_iter, size_t *iters, int *converged)
{
  const size_t n = c->n_points, p = c->n_act;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.trs = gsl_multifit_nlinear_trs_lm;
  params.scale = gsl_multifit_nlinear_scale_more;
  params.solver = gsl_multifit_nlinear_solver_qr;
  gsl_multifit_nlinear_workspace *w =
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, p);
  gsl_vector *x = gsl_vector_alloc(p);
  *converged = 0;
  if (!w || !x) {
    gsl_multifit_nlinear_free(w);
    gsl_vector_free(x);
    return RC_ERR_NOMEM;
  }
  for (size_t a = 0; a < p; ++a)
    gsl_vector_set(x, a, c->u[c->act[a]]);
  gsl_multifit_nlinear_fdf fdf = {.f = gsl_f, .df = gsl_df, .n = n, .p = p, .params = c};
  c->have_last = 0;
  c->model_status = RC_OK;
  rc_status st = RC_OK;
  if (gsl_multifit_nlinear_init(x, &fdf, w) != GSL_SUCCESS)
    st = c->model_status != RC_OK ? c->model_status : RC_ERR_LAPACK;
  while (st == RC_OK && *iters < max_iter) {
    int gs = gsl_multifit_nlinear_iterate(w);
    ++*iters;
    const gsl_vector *pos = gsl_multifit_nlinear_position(w);
    for (size_t a = 0; a < p; ++a)
      c->u[c->act[a]] = gsl_vector_get(pos, a);
    if (gs == GSL_ENOPROG) {   /* no step lowers the misfit: a minimum to rounding */
      *converged = 1;
      break;
    }
    if (gs != GSL_SUCCESS) {
      st = c->model_status != RC_OK ? c->model_status : RC_ERR_LAPACK;
      break;
    }
    int info;
    if (gsl_multifit_nlinear_test(1e-5, 1e-12, 0, &info, w) == GSL_SUCCESS) {
      *converged = 1;
      break;
    }
    int hit = 0;
    for (size_t a = 0; a < p; ++a)
      hit = hit || near_bound(c->u[c->act[a]]);
    if (hit)
      break;
  }
  gsl_multifit_nlinear_free(w);
  gsl_vector_free(x);
  return st;
}

static double sum_squares(const double *r, size_t n)
{
  double ss = 0;
  for (size_t i = 0; i < n; ++i)
    ss += r[i] * r[i];
  return ss;
}

/* A simple active set around the LM: fit the free scales; fix any that reach a bound
 * exactly on it and fit the rest; when converged, release a fixed one if the misfit falls
 * as it moves inward (the optimum is inside after all), and go again. */
static rc_status fit(cal_ctx *c, double *s, double *r, size_t *iters, int *converged)
{
  const size_t p = c->pb->n_free, n = c->n_points;
  const double b = c->pb->bound;
  rc_status st = RC_OK;
  *converged = 0;
  for (size_t round = 0; round < 4 * p + 4 && st == RC_OK; ++round) {
    c->n_act = 0;
    for (size_t j = 0; j < p; ++j)
      if (!c->fixed[j] && !c->held[j])
        c->act[c->n_act++] = j;
    int conv = 1;
    if (c->n_act > 0)
      st = fit_active(c, c->pb->max_iter, iters, &conv);
    if (st != RC_OK)
      break;
    int changed = 0;
    for (size_t j = 0; j < p; ++j)
      if (!c->fixed[j] && !c->held[j] && near_bound(c->u[j])) {
        c->fixed[j] = near_bound(c->u[j]);
        changed = 1;
      }
    if (changed)
      continue;
    if (!conv)
      break;   /* out of iterations */
    scales_of(c, NULL, s);
    st = residuals_at(c, s, r);
    double ss0 = sum_squares(r, n);
    for (size_t j = 0; j < p && st == RC_OK; ++j) {
      if (!c->fixed[j])
        continue;
      double keep = s[j];
      s[j] -= c->fixed[j] * 1e-3 * b;
      st = residuals_at(c, s, r);
      if (st == RC_OK && sum_squares(r, n) < ss0) {
        c->u[j] = c->fixed[j] * asin(1 - 1e-2);   /* back inside, clear of near_bound */
        c->fixed[j] = 0;
        changed = 1;
      }
      s[j] = keep;
    }
    if (!changed) {
      *converged = 1;
      break;
    }
  }
  scales_of(c, NULL, s);
  return st;
}

static double rms(const double *r, size_t n)
{
  double ss = 0;
  for (size_t i = 0; i < n; ++i)
    ss += r[i] * r[i];
  return sqrt(ss / (double)n);
}

/* The analysis of the fit over m of the items, idx[m]: J = dr/d ln(s) at s by central
 * differences (step 1e-4: truncation ~1e-8), its singular values sv[m] (descending) and
 * right singular vectors V (m x m column-major), and for each listed item the 1-sigma
 * uncertainty of its ln(s) and whether the data cannot place it (see calibrate.h). */
typedef struct {
  double sv[RC_CAL_MAX_FREE], V[RC_CAL_MAX_FREE * RC_CAL_MAX_FREE];
  double uncertainty[RC_CAL_MAX_FREE];
  int undetermined[RC_CAL_MAX_FREE];
} cal_analysis;

static rc_status analyse(cal_ctx *c, const double *s, const size_t *idx, size_t m, double sd,
                         cal_analysis *an)
{
  const size_t n = c->n_points;
  const double h = 1e-4;
  gsl_matrix *J = gsl_matrix_alloc(n, m), *V = gsl_matrix_alloc(m, m);
  gsl_vector *S = gsl_vector_alloc(m), *work = gsl_vector_alloc(m);
  double *rp = malloc(2 * n * sizeof *rp), *rm = rp ? rp + n : NULL;
  rc_status st = RC_OK;
  if (!J || !V || !S || !work || !rp)
    st = RC_ERR_NOMEM;
  double sc[RC_CAL_MAX_FREE];
  memcpy(sc, s, c->pb->n_free * sizeof *s);
  for (size_t k = 0; k < m && st == RC_OK; ++k) {
    size_t j = idx[k];
    sc[j] = s[j] * exp(h);
    st = residuals_at(c, sc, rp);
    sc[j] = s[j] * exp(-h);
    if (st == RC_OK)
      st = residuals_at(c, sc, rm);
    sc[j] = s[j];
    for (size_t i = 0; st == RC_OK && i < n; ++i)
      gsl_matrix_set(J, i, k, (rp[i] - rm[i]) / (2 * h));
  }
  if (st == RC_OK && gsl_linalg_SV_decomp(J, V, S, work) != GSL_SUCCESS)
    st = RC_ERR_LAPACK;
  if (st == RC_OK) {
    double s1 = gsl_vector_get(S, 0);
    for (size_t i = 0; i < m; ++i) {
      an->sv[i] = gsl_vector_get(S, i);
      for (size_t k = 0; k < m; ++k)
        an->V[k + i * m] = gsl_matrix_get(V, k, i);
    }
    for (size_t k = 0; k < m; ++k) {
      double var = 0;
      int singular = 0;
      for (size_t i = 0; i < m; ++i) {
        double v = an->V[k + i * m], si = an->sv[i];
        if (si <= 1e-6 * s1) {
          if (fabs(v) >= 0.1)
            singular = 1;
          continue;
        }
        var += v * v / (si * si);
      }
      an->uncertainty[k] = singular ? INFINITY : sd * sqrt(var);
      an->undetermined[k] = singular || !(an->uncertainty[k] <= c->pb->bound);
    }
  }
  gsl_matrix_free(J);
  gsl_matrix_free(V);
  gsl_vector_free(S);
  gsl_vector_free(work);
  free(rp);
  return st;
}

/* After the fit of every item: analyse it; hold the items the data cannot place at their
 * start and fit the others again, analysing them in turn, until none left is
 * undetermined (at most n_free rounds: each holds one more). A held item would otherwise
 * keep whatever value the noise or a bound gave it, and a refit lets the determined ones
 * find their optimum without it. On return s and r are the final scales and residuals. */
static rc_status refit_determined(cal_ctx *c, double *s, double *r, rc_cal_result *res)
{
  const size_t p = c->pb->n_free, n = c->n_points;
  size_t idx[RC_CAL_MAX_FREE], m = 0;
  for (size_t j = 0; j < p; ++j)
    idx[m++] = j;
  rc_status st = residuals_at(c, s, r);
  for (int first = 1; st == RC_OK; first = 0) {
    /* s_r over the points less the fitted items (all of them when none is left) */
    double sd = sqrt(sum_squares(r, n) / (double)(n - m));
    res->residual_sd = sd;
    res->n_fitted = m;
    if (m == 0)
      break;
    cal_analysis an;
    st = analyse(c, s, idx, m, sd, &an);
    if (st != RC_OK)
      break;
    if (first) {   /* the condition of the fit as asked: every item free */
      memcpy(res->singular, an.sv, p * sizeof *an.sv);
      memcpy(res->direction, an.V, p * p * sizeof *an.V);
      res->condition = an.sv[p - 1] > 0 ? an.sv[0] / an.sv[p - 1] : INFINITY;
    }
    size_t kept = 0, held = 0;
    for (size_t k = 0; k < m; ++k) {
      size_t j = idx[k];
      res->uncertainty[j] = an.uncertainty[k];
      if (an.undetermined[k]) {
        c->held[j] = 1;   /* at the start: s_j = 1, off any bound */
        c->fixed[j] = 0;
        c->u[j] = 0;
        ++held;
      } else
        idx[kept++] = j;
    }
    m = kept;
    if (held == 0)
      break;
    if (m > 0) {   /* with its own budget of iterations: the first fit may have used all */
      size_t iters = 0;
      st = fit(c, s, r, &iters, &res->converged);
      res->iterations += iters;
    } else {
      scales_of(c, NULL, s);
    }
    if (st == RC_OK)
      st = residuals_at(c, s, r);
  }
  return st;
}

static rc_status check_problem(const rc_params *start, const rc_cal_problem *pb)
{
  if (pb->n_free == 0 || pb->n_free > RC_CAL_MAX_FREE || !(pb->bound > 0 && pb->bound < 1) ||
      pb->max_iter == 0)
    return RC_ERR_RANGE;
  int used[RC_N_PARAMS] = {0};
  for (size_t j = 0; j < pb->n_free; ++j) {
    if (pb->free[j].n == 0)
      return RC_ERR_RANGE;
    for (size_t m = 0; m < pb->free[j].n; ++m) {
      size_t i = pb->free[j].index[m];
      if (i >= RC_N_PARAMS)
        return RC_ERR_RANGE;
      if (used[i]++)
        return RC_ERR_DUPLICATE;   /* one parameter under two scales: its bound is unclear */
      if (rc_params_get(start, i) == 0)
        return RC_ERR_RANGE;   /* +-bound of 0 is no room at all */
    }
  }
  return RC_OK;
}

rc_status rc_calibrate(const rc_params *start, const rc_cal_problem *pb,
                       const rc_cal_data *data, rc_cal_result *res)
{
  memset(res, 0, sizeof *res);
  res->fitted = *start;
  rc_status st = check_problem(start, pb);
  if (st != RC_OK)
    return st;
  cal_ctx c;
  st = ctx_init(&c, start, pb, data);
  const size_t p = pb->n_free, n = c.n_points;
  if (st == RC_OK && n <= p)
    st = RC_ERR_RANGE;
  if (st != RC_OK) {
    ctx_free(&c);
    return st;
  }
  res->n_points = n;

  double *r = malloc(n * sizeof *r), s[RC_CAL_MAX_FREE];
  if (!r)
    st = RC_ERR_NOMEM;
  for (size_t j = 0; j < p; ++j)
    s[j] = 1;
  if (st == RC_OK)
    st = residuals_at(&c, s, r);
  if (st == RC_OK) {
    res->misfit_before = rms(r, n);
    st = fit(&c, s, r, &res->iterations, &res->converged);
  }
  if (st == RC_OK)
    st = refit_determined(&c, s, r, res);
  if (st == RC_OK) {
    res->misfit_after = rms(r, n);
    for (size_t j = 0; j < p; ++j) {
      res->scale[j] = s[j];
      res->at_bound[j] = c.held[j] ? 0 : c.fixed[j] ? c.fixed[j] : near_bound(c.u[j]);
      res->undetermined[j] = c.held[j];
    }
    apply_scales(&c, s, &res->fitted);
  }
  res->evaluations = c.evaluations;
  free(r);
  ctx_free(&c);
  return st;
}

rc_status rc_cal_spectra(const rc_params *p, const rc_cal_problem *pb, const rc_cal_data *data,
                         size_t max_points, double *f, double *measured, double *model,
                         size_t *n)
{
  *n = 0;
  cal_ctx c;
  rc_status st = ctx_init(&c, p, pb, data);
  double *ln = st == RC_OK ? malloc(c.n_points * sizeof *ln) : NULL;
  if (st == RC_OK && !ln)
    st = RC_ERR_NOMEM;
  if (st == RC_OK)
    st = model_log_psd(&c, p, ln);
  if (st == RC_OK) {
    size_t m = c.n_points < max_points ? c.n_points : max_points;
    for (size_t i = 0; i < m; ++i) {
      f[i] = c.f[i];
      measured[i] = exp(c.ln_meas[i]);
      model[i] = exp(ln[i]);
    }
    *n = m;
  }
  free(ln);
  ctx_free(&c);
  return st;
}
