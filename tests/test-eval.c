/* r.m.s. evaluation (eq. 17, spec 6): grid convergence, exact scalings, an independent
 * brute-force integral from the direct solve, the paper's Table 1, and the conditions'
 * error paths. */
#include <complex.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "rc.h"
#include "fixtures.h"
#include "paper_table1.h"
#include "tap.h"

#define N RC_NDOF
#define TWO_PI 6.28318530717958647692


static rc_status evaluate(const rc_params *p, const rc_conditions *c, unsigned refine,
                          rc_result *r)
{
  rc_eval *ev = rc_eval_alloc();
  rc_modal *md = rc_modal_alloc();
  rc_eval_set_refinement(ev, refine);
  rc_status s = rc_eval_run(ev, md, p, c, r);
  rc_modal_free(md);
  rc_eval_free(ev);
  return s;
}

/* Largest relative difference over the 14 results; *which names it. */
static double result_diff(const rc_result *a, const rc_result *b, const char **which)
{
  double worst = fabs(a->seat_rms / b->seat_rms - 1);
  *which = "seat (weighted)";
  const double rail = fabs(a->rail_rms / b->rail_rms - 1);
  if (rail > worst)
    worst = rail, *which = "rail (weighted)";
  for (int o = 0; o < RC_N_OUTPUTS; ++o) {
    const double d = fabs(a->unweighted[o] / b->unweighted[o] - 1);
    if (d > worst)
      worst = d, *which = rc_output_names[o];
  }
  return worst;
}

/* The issue asks for 1e-4 between the default grid and a 16x finer one; spec 6 asks that
 * refining move no result by more than 1e-6. Both are checked. */
static void check_convergence(void)
{
  rc_params p;
  rc_params_default(&p);
  const double speeds[] = {10, 30, 60, 90, 150};
  double worst_all = 0;
  for (size_t k = 0; k < sizeof speeds / sizeof speeds[0]; ++k) {
    rc_conditions c;
    rc_conditions_default(&c);
    c.speed_kmh = speeds[k];
    rc_result coarse, fine;
    rc_status s1 = evaluate(&p, &c, 1, &coarse), s16 = evaluate(&p, &c, 16, &fine);
    const char *which;
    const double d = result_diff(&coarse, &fine, &which);
    worst_all = fmax(worst_all, d);
    ok(s1 == RC_OK && s16 == RC_OK && d < 1e-4,
       "%g km/h: refinement 16 vs 1, all 12 outputs + weighted seat, rail agree (worst %s %.2g < 1e-4)",
       speeds[k], which, d);
  }
  ok(worst_all < 1e-6, "spec 6: refinement moves no result by more than 1e-6 at 10-150 km/h (worst %.2g)",
       worst_all);

  /* The high-entropy car with a band that does not straddle the 2 Hz break. */
  rc_params he;
  high_entropy(&he);
  rc_conditions c;
  rc_conditions_default(&c);
  c.f1 = 2.7, c.f2 = 47.3, c.speed_kmh = 83.1;
  rc_result coarse, fine;
  evaluate(&he, &c, 1, &coarse);
  evaluate(&he, &c, 16, &fine);
  const char *which;
  const double d = result_diff(&coarse, &fine, &which);
  ok(d < 1e-4, "high-entropy, 83.1 km/h, band 2.7-47.3 Hz: refinement 16 vs 1 (worst %s %.2g < 1e-4)",
     which, d);

  /* Low speed: the rear-wheel delay L/v makes the integrand oscillate with period v/L
   * in f (0.3 Hz at 3 km/h), which a grid fixed per unit of ln f does not resolve. */
  rc_conditions_default(&c);
  c.speed_kmh = 3;
  evaluate(&p, &c, 1, &coarse);
  evaluate(&p, &c, 64, &fine);
  const double dl = result_diff(&coarse, &fine, &which);
  ok(dl < 1e-4, "3 km/h: refinement 64 vs 1 agree (worst %s %.2g < 1e-4)", which,
       dl);
}

static void check_grid(void)
{
  rc_params p;
  rc_params_default(&p);
  rc_conditions c;
  rc_conditions_default(&c);
  rc_eval *ev = rc_eval_alloc();
  rc_modal *md = rc_modal_alloc();
  rc_result r;
  rc_eval_run(ev, md, &p, &c, &r);
  const double *f, *w;
  const size_t n = rc_eval_grid(ev, &f, &w);
  double s0 = 0, s1 = 0, s2 = 0;
  int inside = 1;
  for (size_t i = 0; i < n; ++i) {
    s0 += w[i], s1 += w[i] * f[i], s2 += w[i] / f[i];
    inside &= f[i] > c.f1 && f[i] < c.f2 && w[i] > 0;
  }
  ok(n > 0 && inside, "quadrature grid: %zu nodes, all inside (0.5, 80) Hz, weights > 0", n);
  is_double_rel(s0, 80 - 0.5, 1e-13, "quadrature: sum w = integral df = 79.5 Hz");
  is_double_rel(s1, (80 * 80 - 0.25) / 2, 1e-13, "quadrature: sum w f = (f2^2 - f1^2) / 2");
  is_double_rel(s2, log(160), 1e-13, "quadrature: sum w / f = ln(f2 / f1)");
  rc_modal_free(md);
  rc_eval_free(ev);
}

static void check_scalings(void)
{
  rc_params p;
  rc_params_default(&p);
  rc_conditions c;
  rc_conditions_default(&c);
  rc_result b, c4;
  evaluate(&p, &c, 1, &b);
  c.gd0 *= 4;   /* one class up: C */
  evaluate(&p, &c, 1, &c4);
  int doubled = fabs(c4.seat_rms / b.seat_rms - 2) < 2e-12 && fabs(c4.rail_rms / b.rail_rms - 2) < 2e-12;
  for (int o = 0; o < RC_N_OUTPUTS; ++o)
    doubled &= fabs(c4.unweighted[o] / b.unweighted[o] - 2) < 2e-12;
  ok(doubled, "class B -> C (G_d(n0) x 4) doubles every r.m.s. (1e-12 rel)");

  rc_conditions_default(&c);
  c.weighting = RC_WEIGHT_NONE;
  rc_result un;
  evaluate(&p, &c, 1, &un);
  is_double_rel(un.seat_rms, un.unweighted[RC_OUT_SEAT], 1e-14,
                "weighting none: seat_rms = unweighted seat r.m.s.");
  is_double_rel(un.rail_rms, un.unweighted[RC_OUT_RAIL], 1e-14,
                "weighting none: rail_rms = unweighted rail r.m.s.");
  is_double_rel(un.unweighted[RC_OUT_Z_B], b.unweighted[RC_OUT_Z_B], 1e-14,
                "unweighted outputs do not depend on the seat weighting");
  ok(b.seat_rms < un.seat_rms, "Wb lowers the seat r.m.s. (%.4f < %.4f m/s^2): |Wb| < 1 off 4-16 Hz",
     b.seat_rms, un.seat_rms);
}

/* A workspace reused across conditions gives what a fresh one gives (cache keys). */
static void check_cache(void)
{
  rc_params p, he;
  rc_params_default(&p);
  high_entropy(&he);
  rc_eval *ev = rc_eval_alloc();
  rc_modal *md = rc_modal_alloc();
  rc_conditions c[5];
  for (int i = 0; i < 5; ++i)
    rc_conditions_default(&c[i]);
  c[1].speed_kmh = 97.3;
  c[2].weighting = RC_WEIGHT_WK;
  c[3].f1 = 1.3, c[3].f2 = 63.7;
  c[4].waviness = 2.35, c[4].gd0 = 3.1e-5;
  const rc_params *vehicle[6] = {&p, &p, &p, &p, &p, &he};
  int order[] = {0, 1, 2, 3, 4, 0, 3, 1, 4, 2};
  int same = 1;
  for (size_t k = 0; k < sizeof order / sizeof order[0]; ++k) {
    const rc_params *v = vehicle[k % 6];
    rc_result reused, fresh;
    rc_eval_run(ev, md, v, &c[order[k]], &reused);
    evaluate(v, &c[order[k]], 1, &fresh);
    const char *which;
    same &= result_diff(&reused, &fresh, &which) == 0;
  }
  ok(same, "one workspace across changing speed, weighting, band, road, vehicle = fresh workspaces (exact)");
  rc_modal_free(md);
  rc_eval_free(ev);
}

/* Brute force: the direct solve of eq. (9), the output rows, the two-track PSD and |W|
 * on a fine log grid, trapezoid in ln f (integral g df = integral g f d ln f). */
#define BRUTE_N 20000
static void brute_force(const rc_params *p, const rc_conditions *c, double *seat, double *rail,
                        double *unweighted)
{
  rc_matrices m;
  rc_model_matrices(p, &m);
  const rc_road road = {c->speed_kmh, c->gd0, c->waviness, p->l_1 + p->l_2,
                        c->coherence_model, c->coherence};
  rc_output_map maps[RC_N_OUTPUTS];
  for (int o = 0; o < RC_N_OUTPUTS; ++o)
    rc_output_map_of(p, (rc_output)o, &maps[o]);
  const double la = log(c->f1), h = (log(c->f2) - la) / (BRUTE_N - 1);
  double sw = 0, rw = 0, u[RC_N_OUTPUTS] = {0};
  for (int k = 0; k < BRUTE_N; ++k) {
    const double f = exp(la + k * h), w = TWO_PI * f;
    const double q0 = (k == 0 || k == BRUTE_N - 1 ? 0.5 : 1) * h * f;
    double complex H[N * RC_NIN];
    rc_frf_direct(&m, f, H);
    const double wm = rc_weighting_magnitude(c->weighting, f);
    for (int o = 0; o < RC_N_OUTPUTS; ++o) {
      double complex hr[RC_NIN];
      rc_output_frf_of(&maps[o], H, f, hr);
      const double q = rc_output_kinds[o] == RC_KIND_ACCELERATION ? q0 * w * w * w * w : q0;
      const double s = q * rc_road_response_psd(&road, hr, f);
      u[o] += s;
      if (o == RC_OUT_SEAT)
        sw += s * wm * wm;
      if (o == RC_OUT_RAIL)
        rw += s * wm * wm;
    }
  }
  *seat = sqrt(sw), *rail = sqrt(rw);
  for (int o = 0; o < RC_N_OUTPUTS; ++o)
    unweighted[o] = sqrt(u[o]);
}

static void check_brute_force(const char *set, const rc_params *p, double speed,
                              rc_weighting weighting)
{
  rc_conditions c;
  rc_conditions_default(&c);
  c.speed_kmh = speed;
  c.weighting = weighting;
  rc_result r;
  evaluate(p, &c, 1, &r);
  double seat, rail, u[RC_N_OUTPUTS];
  brute_force(p, &c, &seat, &rail, u);
  const char *wn = rc_weighting_names[weighting];
  is_double_rel(r.seat_rms, seat, 1e-5, "%s, %g km/h, %s: seat r.m.s. = brute-force trapezoid (1e-5)",
                set, speed, wn);
  is_double_rel(r.rail_rms, rail, 1e-5, "%s, %g km/h, %s: rail r.m.s. = brute-force trapezoid (1e-5)",
                set, speed, wn);
  double worst = 0;
  int arg = 0;
  for (int o = 0; o < RC_N_OUTPUTS; ++o) {
    const double d = fabs(r.unweighted[o] / u[o] - 1);
    if (d > worst)
      worst = d, arg = o;
  }
  ok(worst < 1e-5, "%s, %g km/h: %d unweighted r.m.s. = brute force (worst %s %.2g < 1e-5)", set,
     speed, RC_N_OUTPUTS, rc_output_names[arg], worst);
}

/* 3 km/h against the brute force (whose 20000-point grid resolves the 0.3 Hz period of
 * the delay term); the default grid is off by about 5 % there. */
static void check_brute_force_low_speed(const rc_params *p)
{
  rc_conditions c;
  rc_conditions_default(&c);
  c.speed_kmh = 3;
  rc_result r;
  evaluate(p, &c, 1, &r);
  double seat, rail, u[RC_N_OUTPUTS];
  brute_force(p, &c, &seat, &rail, u);
  const double d = fmax(fabs(r.seat_rms / seat - 1), fabs(r.rail_rms / rail - 1));
  ok(d < 1e-5, "default, 3 km/h, wb: seat and rail r.m.s. = brute force (worst %.2g < 1e-5)",
       d);
}

static void check_acc_psd(void)
{
  rc_params p;
  high_entropy(&p);
  rc_conditions c;
  rc_conditions_default(&c);
  c.speed_kmh = 71.3, c.waviness = 2.2;
  rc_matrices m;
  rc_model_matrices(&p, &m);
  rc_modal *md = rc_modal_alloc();
  rc_modal_compute(&p, md);
  const rc_road road = {c.speed_kmh, c.gd0, c.waviness, p.l_1 + p.l_2, c.coherence_model,
                        c.coherence};
  const double freqs[] = {0.61, 1.7, 2.9, 9.4, 13.1, 57.0};
  double worst = 0;
  for (size_t k = 0; k < sizeof freqs / sizeof freqs[0]; ++k) {
    double complex H[N * RC_NIN];
    rc_frf_direct(&m, freqs[k], H);
    for (int o = 0; o < RC_N_OUTPUTS; ++o) {
      rc_output_map map;
      double complex hr[RC_NIN];
      rc_output_map_of(&p, (rc_output)o, &map);
      rc_output_frf_of(&map, H, freqs[k], hr);
      const double w = TWO_PI * freqs[k];
      const double gain = rc_output_kinds[o] == RC_KIND_ACCELERATION ? w * w * w * w : 1;
      const double want = gain * rc_road_response_psd(&road, hr, freqs[k]);
      worst = fmax(worst, fabs(rc_eval_psd(md, &c, (rc_output)o, freqs[k]) / want - 1));
    }
  }
  ok(worst < 1e-9, "rc_eval_psd = (2 pi f)^4 (accelerations) x two-track PSD of the direct H row, %d outputs, 6 freqs (%.2g < 1e-9)",
     RC_N_OUTPUTS, worst);
  rc_modal_free(md);
}

/* The paper's Table 1 (tests/paper_table1.h) at 60 km/h, class B, Wb, 0.5-80 Hz: run 13's
 * printed d_e is used, since the paper's values were presumably computed from its table. */
#define table1 paper_table1

static double correlation(const double *x, const double *y, int n)
{
  double mx = 0, my = 0, sxy = 0, sxx = 0, syy = 0;
  for (int i = 0; i < n; ++i)
    mx += x[i] / n, my += y[i] / n;
  for (int i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / sqrt(sxx * syy);
}

static void check_table1(void)
{
  ok(RC_N_FACTORS == 13, "13 DOE factors, in Table 1's column order");
  rc_params base, p;
  rc_params_default(&base);
  rc_conditions c;
  rc_conditions_default(&c);   /* 60 km/h, class B, w 2, Wb, 0.5-80 Hz */
  rc_eval *ev = rc_eval_alloc();
  rc_modal *md = rc_modal_alloc();
  double seat[32], rail[32], pseat[32], prail[32], ds = 0, dr = 0, worst_s = 0, worst_r = 0;
  int all_ok = 1;
  for (int run = 0; run < 32; ++run) {
    rc_result r;
    all_ok &= rc_factor_apply_all(&base, table1[run], 0.3, &p) == RC_OK;
    all_ok &= rc_eval_run(ev, md, &p, &c, &r) == RC_OK;
    seat[run] = r.seat_rms, rail[run] = r.rail_rms;
    pseat[run] = table1[run][13], prail[run] = table1[run][14];
    const double es = seat[run] / pseat[run] - 1, er = rail[run] / prail[run] - 1;
    ds += es * es / 32, dr += er * er / 32;
    worst_s = fmax(worst_s, fabs(es)), worst_r = fmax(worst_r, fabs(er));
  }
  ds = sqrt(ds), dr = sqrt(dr);
  const double rs = correlation(seat, pseat, 32), rr = correlation(rail, prail, 32);
  ok(all_ok, "Table 1: all 32 runs applied (range 0.3) and evaluated");
  printf("# Table 1 seat: r.m.s. rel deviation %.4f, worst %.4f, correlation %.4f\n", ds, worst_s, rs);
  printf("# Table 1 rail: r.m.s. rel deviation %.4f, worst %.4f, correlation %.4f\n", dr, worst_r, rr);
  ok(ds < 0.10, "Table 1 seat: r.m.s. relative deviation over 32 runs %.1f %% < 10 %%", 100 * ds);
  ok(dr < 0.10, "Table 1 rail: r.m.s. relative deviation over 32 runs %.1f %% < 10 %%", 100 * dr);
  ok(rs > 0.8, "Table 1 seat: correlation model vs paper across runs %.3f > 0.8", rs);
  ok(rr > 0.8, "Table 1 rail: correlation model vs paper across runs %.3f > 0.8", rr);

  /* Run 13 with the generators' d_e = +1 instead of the printed -1, for the record. */
  double levels[RC_N_FACTORS];
  for (int f = 0; f < RC_N_FACTORS; ++f)
    levels[f] = table1[12][f];
  levels[RC_FACTOR_D_E] = 1;
  rc_result r13;
  rc_factor_apply_all(&base, levels, 0.3, &p);
  rc_eval_run(ev, md, &p, &c, &r13);
  printf("# run 13 (paper seat %.3f rail %.3f): printed d_e = -1 gives %.4f %.4f, d_e = +1 gives %.4f %.4f\n",
         table1[12][13], table1[12][14], seat[12], rail[12], r13.seat_rms, r13.rail_rms);
  rc_modal_free(md);
  rc_eval_free(ev);
}

static void check_conditions(void)
{
  rc_conditions good, c;
  rc_conditions_default(&good);
  is_int(rc_conditions_check(&good), RC_OK, "default conditions accepted");
  ok(good.speed_kmh == 60 && good.gd0 == 64e-6 && good.waviness == 2 &&
         good.weighting == RC_WEIGHT_WB && good.f1 == 0.5 && good.f2 == 80,
     "default conditions: 60 km/h, class B (64e-6), w 2, Wb, 0.5-80 Hz");
  struct {
    const char *what;
    double speed, gd0, waviness, f1, f2;
    int weighting;
  } bad[] = {
    {"speed 0", 0, 64e-6, 2, 0.5, 80, RC_WEIGHT_WB},
    {"speed 0.99 km/h (below the 1 km/h floor)", 0.99, 64e-6, 2, 0.5, 80, RC_WEIGHT_WB},
    {"speed above 1000 km/h", 1000.5, 64e-6, 2, 0.5, 80, RC_WEIGHT_WB},
    {"speed -30", -30, 64e-6, 2, 0.5, 80, RC_WEIGHT_WB},
    {"speed NaN", NAN, 64e-6, 2, 0.5, 80, RC_WEIGHT_WB},
    {"speed inf", INFINITY, 64e-6, 2, 0.5, 80, RC_WEIGHT_WB},
    {"G_d(n0) 0", 60, 0, 2, 0.5, 80, RC_WEIGHT_WB},
    {"G_d(n0) < 0", 60, -64e-6, 2, 0.5, 80, RC_WEIGHT_WB},
    {"G_d(n0) NaN", 60, NAN, 2, 0.5, 80, RC_WEIGHT_WB},
    {"G_d(n0) just past 1 m^3 (4 x class H's mean)", 60, 1.000001, 2, 0.5, 80, RC_WEIGHT_WB},
    {"G_d(n0) 1e307 (every mean square overflows)", 60, 1e307, 2, 0.5, 80, RC_WEIGHT_WB},
    {"G_d(n0) just under 1e-9 m^3", 60, 0.99e-9, 2, 0.5, 80, RC_WEIGHT_WB},
    {"waviness NaN", 60, 64e-6, NAN, 0.5, 80, RC_WEIGHT_WB},
    {"waviness inf", 60, 64e-6, INFINITY, 0.5, 80, RC_WEIGHT_WB},
    {"band f1 = f2", 60, 64e-6, 2, 10, 10, RC_WEIGHT_WB},
    {"band f1 > f2", 60, 64e-6, 2, 80, 0.5, RC_WEIGHT_WB},
    {"band f1 = 0", 60, 64e-6, 2, 0, 80, RC_WEIGHT_WB},
    {"band f1 < 0", 60, 64e-6, 2, -1, 80, RC_WEIGHT_WB},
    {"band f1 NaN", 60, 64e-6, 2, NAN, 80, RC_WEIGHT_WB},
    {"band f2 NaN", 60, 64e-6, 2, 0.5, NAN, RC_WEIGHT_WB},
    {"band f2 inf", 60, 64e-6, 2, 0.5, INFINITY, RC_WEIGHT_WB},
    {"weighting -1", 60, 64e-6, 2, 0.5, 80, -1},
    {"weighting past the last", 60, 64e-6, 2, 0.5, 80, RC_N_WEIGHTINGS},
  };
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    c = good;
    c.speed_kmh = bad[k].speed, c.gd0 = bad[k].gd0, c.waviness = bad[k].waviness;
    c.f1 = bad[k].f1, c.f2 = bad[k].f2, c.weighting = (rc_weighting)bad[k].weighting;
    is_int(rc_conditions_check(&c), RC_ERR_RANGE, "rc_conditions_check rejects %s", bad[k].what);
    /* the words name the condition: "speed ..." -> "the speed must be 1 to 1000 km/h" */
    char field[16];
    snprintf(field, sizeof field, "%.*s", (int)strcspn(bad[k].what, " "), bad[k].what);
    const char *why = rc_conditions_problem(&c);
    ok(why && strstr(why, field), "and says why in words, naming the %s: %s", field,
       why ? why : "(none)");
  }
  ok(rc_conditions_problem(&good) == NULL, "the default conditions have no problem to name");
  {
    /* the words give the range rc.h sets, not a copy that could drift from it */
    char range[64];
    snprintf(range, sizeof range, "%g to %g m^3", RC_GD0_MIN, RC_GD0_MAX);
    c = good;
    c.gd0 = 2 * RC_GD0_MAX;
    const char *why = rc_conditions_problem(&c);
    ok(why && strstr(why, range), "G_d(n0)'s words give RC_GD0_MIN..MAX (%s): %s", range,
       why ? why : "(none)");
  }
  c = good;
  c.gd0 = 1;
  is_int(rc_conditions_check(&c), RC_OK, "rc_conditions_check takes G_d(n0) = 1 m^3, the upper end");
  c.gd0 = 1e-9;
  is_int(rc_conditions_check(&c), RC_OK, "rc_conditions_check takes G_d(n0) = 1e-9 m^3, the lower end");
  /* rc_eval_run passes the rejection on and leaves the result alone. */
  rc_params p;
  rc_params_default(&p);
  c = good;
  c.speed_kmh = 0;
  rc_result r = {.seat_rms = 2.385};
  is_int(evaluate(&p, &c, 1, &r), RC_ERR_RANGE, "rc_eval_run with speed 0 returns RC_ERR_RANGE");
  is_double_abs(r.seat_rms, 2.385, 0, "rc_eval_run on bad conditions leaves the result untouched");
  c = good;
  c.speed_kmh = 1, c.f1 = 0.05, c.f2 = 900;   /* extreme but legal */
  is_int(evaluate(&p, &c, 1, &r), RC_OK, "extreme legal conditions (1 km/h, 0.05-900 Hz) evaluate");
  ok(isfinite(r.seat_rms) && r.seat_rms > 0, "... and give a finite positive seat r.m.s. (%.3g)", r.seat_rms);
}

/* Issue 10: lightly damped designs, converged to 1e-6 against the brute-force reference
 * (direct solve at the points of GSL's adaptive QAG, src/validate.c), with an honest
 * error estimate (at least the true error) and the converged flag. */
static void check_lightly_damped(const char *what, const rc_params *p, double speed)
{
  rc_conditions c;
  rc_conditions_default(&c);
  c.speed_kmh = speed;
  rc_result fast, ref;
  const rc_status s = evaluate(p, &c, 1, &fast);
  const rc_status sr = rc_reference_rms(p, &c, 1e-10, &ref);
  const char *which;
  const double d = result_diff(&fast, &ref, &which);
  ok(s == RC_OK && sr == RC_OK && d < 1e-6,
     "%s, %g km/h: all %d r.m.s. = brute-force QAG reference (worst %s %.2g < 1e-6)", what, speed, RC_N_OUTPUTS + 2,
     which, d);
  /* below 1e-10 the "true error" is the reference's own */
  ok(fast.converged && fast.error_estimate <= 1e-6 && (d < 1e-10 || fast.error_estimate >= d),
     "%s, %g km/h: converged, error estimate %.2g <= 1e-6 and not below the true error %.2g",
     what, speed, fast.error_estimate, d);
}

static void scale_dampers(rc_params *p, double factor)
{
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    if (rc_param_table[i].name[0] == 'c')
      *rc_params_at(p, i) *= factor;
}

static double least_damping(const rc_params *p)
{
  rc_modal *md = rc_modal_alloc();
  rc_mode modes[RC_NDOF];
  rc_modal_compute(p, md);
  rc_modal_modes(md, modes);
  rc_modal_free(md);
  double z = 1;
  for (int k = 0; k < RC_NDOF; ++k)
    z = fmin(z, modes[k].damping_ratio);
  return z;
}

static void check_issue10_reproducers(void)
{
  rc_params p;
  rc_params_default(&p);
  p.c_s1 = p.c_s3 = 1;   /* failed front dampers: seat Wb was 7 % low */
  check_lightly_damped("c_s1 = c_s3 = 1", &p, 60);
  rc_params_default(&p);
  p.c_e1 = p.c_e2 = p.c_e3 = 10;   /* soft engine mounts: z_e was 7 % high */
  check_lightly_damped("c_e1..3 = 10", &p, 60);
  rc_params_default(&p);
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    if (rc_param_table[i].name[0] == 'c')
      *rc_params_at(&p, i) = 1;   /* every damper at 1 N s/m: seat was 1.31, truth near 6.2 */
  check_lightly_damped("every damper 1 N s/m", &p, 60);
  rc_params_default(&p);
  scale_dampers(&p, 0.02);
  const double z = least_damping(&p);
  ok(z > 0.0005 && z < 0.0015, "dampers x 0.02: least damping ratio %.2g is about 0.1 %%", z);
  check_lightly_damped("dampers x 0.02 (zeta down to 0.1 %)", &p, 60);
  check_lightly_damped("dampers x 0.02 (zeta down to 0.1 %)", &p, 10);
  check_lightly_damped("dampers x 0.02 (zeta down to 0.1 %)", &p, 130);
  rc_params he;
  high_entropy(&he);
  scale_dampers(&he, 0.03);
  check_lightly_damped("high-entropy, dampers x 0.03", &he, 83.1);
}

/* Issue 10 (speed): the adaptive panels against the brute-force reference on lightly
 * damped designs made one mode at a time: the seat-occupant modes at about 1 %
 * damping, the engine mounts at 0.5 %, the tyres and suspension of one corner nearly
 * undamped; and a workspace that evaluated other vehicles first (the halves it keeps
 * must not change a result). */
static void check_adaptive_lightly_damped(void)
{
  rc_params p;
  rc_params_default(&p);
  p.c_d *= 0.02, p.c_h1 *= 0.02, p.c_h2 *= 0.02;
  const double z_seat = least_damping(&p);
  ok(z_seat > 0.003 && z_seat < 0.02, "seat-occupant dampers x 0.02: least damping ratio %.2g is about 1 %%",
     z_seat);
  check_lightly_damped("seat-occupant dampers x 0.02 (zeta about 1 %)", &p, 60);
  check_lightly_damped("seat-occupant dampers x 0.02 (zeta about 1 %)", &p, 25);
  rc_params_default(&p);
  p.c_e1 = p.c_e2 = p.c_e3 = 1.5;
  check_lightly_damped("engine mounts 1.5 N s/m", &p, 90);
  rc_params_default(&p);
  p.c_s1 = 5, p.c_t1 = 0;
  check_lightly_damped("front-left suspension and tyre undamped", &p, 45);

  /* The same designs in one workspace, after one another and after the default car,
   * as a study visits them: each exactly what a fresh workspace gives. */
  rc_eval *ev = rc_eval_alloc();
  rc_modal *md = rc_modal_alloc();
  rc_conditions c;
  rc_conditions_default(&c);
  int same = 1;
  for (int k = 0; k < 6; ++k) {
    rc_params_default(&p);
    if (k % 3 == 1)
      scale_dampers(&p, 0.02);
    if (k % 3 == 2)
      p.c_d *= 0.02, p.c_h1 *= 0.02, p.c_h2 *= 0.02;
    rc_result reused, fresh;
    const char *which;
    same &= rc_eval_run(ev, md, &p, &c, &reused) == RC_OK && evaluate(&p, &c, 1, &fresh) == RC_OK &&
            result_diff(&reused, &fresh, &which) == 0;
  }
  ok(same, "one workspace across default and lightly damped vehicles, twice = fresh workspaces (exact)");
  rc_modal_free(md);
  rc_eval_free(ev);
}

/* A car symmetric left to right on fully coherent tracks: by symmetry no roll is
 * excited (alpha_b = alpha_e = 0) and left and right corners respond alike. Roundoff
 * in the cancelled rolls must neither demand refinement without end nor give NaN. */
static void check_symmetric_car(void)
{
  rc_params p;
  rc_params_default(&p);
  p.d_e = 0, p.d_d = 0, p.b_2 = 0;   /* engine, seat and mount 2 on the centre line */
  rc_conditions c;
  rc_conditions_default(&c);
  c.coherence_model = RC_COHERENCE_CONSTANT, c.coherence = 1;
  rc_eval *ev = rc_eval_alloc();
  rc_modal *md = rc_modal_alloc();
  rc_result r;
  const rc_status s = rc_eval_run(ev, md, &p, &c, &r);
  const size_t n = rc_eval_grid(ev, NULL, NULL);
  ok(s == RC_OK && r.converged && n < 2000,
     "symmetric car, coherence 1: converged (estimate %.2g) on %zu nodes", r.error_estimate, n);
  ok(s == RC_OK && r.unweighted[RC_OUT_ALPHA_B] < 1e-6 * r.unweighted[RC_OUT_THETA_B] &&
         r.unweighted[RC_OUT_ALPHA_E] < 1e-6 * r.unweighted[RC_OUT_THETA_E],
     "symmetric car, coherence 1: roll r.m.s. %.2g, %.2g rad/s^2 = 0 (below 1e-6 of pitch)",
     r.unweighted[RC_OUT_ALPHA_B], r.unweighted[RC_OUT_ALPHA_E]);
  is_double_rel(r.unweighted[RC_OUT_TRAVEL_1], r.unweighted[RC_OUT_TRAVEL_3], 1e-9,
                "symmetric car, coherence 1: front travel left = right");
  is_double_rel(r.unweighted[RC_OUT_TYRE_LOAD_2], r.unweighted[RC_OUT_TYRE_LOAD_4], 1e-9,
                "symmetric car, coherence 1: rear tyre load left = right");
  rc_modal_free(md);
  rc_eval_free(ev);
}

/* Issue 10's derived checks on hand-made modes and statics: each band edge, inside and
 * out. */
static void test_health(void)
{
  rc_mode modes[RC_NDOF];
  for (int k = 0; k < RC_NDOF; ++k)
    modes[k] = (rc_mode){.freq_hz = 1, .natural_hz = 1.0 + k, .damping_ratio = 0.3,
                         .dominant_dof = k, .energy_share = 1};
  rc_static st = {0};
  for (int w = 0; w < RC_NIN; ++w)
    st.tyre_defl[w] = 0.016, st.susp_defl[w] = 0.1;
  rc_health h;
  rc_health_check(modes, &st, &h);
  is_int((int)h.n, 0, "health: 1-13 Hz, zeta 0.3, 16 mm tyres, 100 mm springs: nothing");
  modes[0].natural_hz = 0.4, modes[5].natural_hz = 61.5, modes[7].damping_ratio = 0.011;
  st.tyre_defl[2] = 0.0625, st.susp_defl[3] = 0.2625;
  rc_health_check(modes, &st, &h);
  is_int((int)h.n, 5, "health: five findings");
  ok(h.n == 5 && !h.findings[0].above && h.findings[0].value == 0.4 &&
         strstr(h.findings[0].quantity, "mode 1 (z_u1) natural frequency"),
     "health: mode 1 at 0.4 Hz, below 0.5 Hz (%s)", h.n ? h.findings[0].quantity : "");
  ok(h.n == 5 && h.findings[1].above && h.findings[1].value == 61.5 &&
         strstr(h.findings[1].quantity, "mode 6"), "health: mode 6 at 61.5 Hz, above 50 Hz");
  ok(h.n == 5 && strstr(h.findings[2].quantity, "mode 8") &&
         strstr(h.findings[2].quantity, "undamped") && h.findings[2].value == 0.011,
     "health: mode 8 nearly undamped");
  ok(h.n == 5 && strstr(h.findings[3].quantity, "tyre compression front right") &&
         h.findings[3].limit == 0.05, "health: front right tyre over 50 mm");
  ok(h.n == 5 && strstr(h.findings[4].quantity, "spring compression rear right") &&
         h.findings[4].limit == 0.25, "health: rear right spring over 250 mm");
}

int main(void)
{
  test_health();
  rc_params def, he;
  rc_params_default(&def);
  high_entropy(&he);
  check_convergence();
  check_grid();
  check_scalings();
  check_cache();
  check_acc_psd();
  check_brute_force("default", &def, 30, RC_WEIGHT_WB);
  check_brute_force("default", &def, 60, RC_WEIGHT_WB);
  check_brute_force("default", &def, 90, RC_WEIGHT_WB);
  check_brute_force("high-entropy", &he, 60, RC_WEIGHT_WK);
  check_brute_force_low_speed(&def);
  check_table1();
  check_conditions();
  check_issue10_reproducers();
  check_adaptive_lightly_damped();
  check_symmetric_car();
  return done_testing();
}
