/* make bench: time of the core evaluation (issue 2's speed targets). */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "audit.h"
#include "breakdown.h"
#include "optimize.h"
#include "rc.h"
#include "drive.h"
#include "sensitivity.h"


static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* CPU seconds of the process, all threads: on a loaded machine wall time says little,
 * and CPU / threads is what a free machine would take. */
static double cpu_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* Issue 13: a drive's whole core work, best of 3 repeats. 600 s of class B at 60 km/h,
 * 1 kHz, seat and rail: synthesis, four modal runs, Wb by FFT, doses. A 1 km measured
 * profile at 0.05 m spacing (its text parsed), at 60 km/h. */
static double drive_once(const rc_params *p, const rc_profile *prof, double T, double *y,
                         double *aw)
{
  const double rate = 1000, v = 60 / 3.6, L = p->l_1 + p->l_2;
  size_t n = (size_t)(T * rate) + 1;
  rc_output outs[2] = {RC_OUT_SEAT, RC_OUT_RAIL};
  rc_profile local;
  double t0 = now();
  if (!prof) {
    rc_synth s = {.gd0 = 64e-6, .waviness = 2, .n_lo = 0.5 / v, .n_hi = 80 / v,
                  .speed_kmh = 60, .coherence = -1, .seed = 1};
    rc_profile_synthesise(&s, -L - 1, v * T + L + 2, v / rate, &local);
  }
  rc_drive_road road = {.speed_kmh = 60, .profile = prof ? prof : &local};
  rc_drive_run(p, &road, outs, 2, rate, n, 1, NULL, y);
  for (int k = 0; k < 2; ++k) {
    rc_dose d;
    rc_timeweight_apply(RC_WEIGHT_WB, y + (size_t)k * n, n, rate, aw);
    rc_dose_compute(aw, n, rate, 1, NULL, &d);
  }
  if (!prof)
    rc_profile_free(&local);
  return now() - t0;
}

static void bench_drive(const rc_params *p)
{
  const size_t n = 600001;
  double *y = malloc(2 * n * sizeof *y), *aw = malloc(n * sizeof *aw), best = INFINITY;
  double cpu = INFINITY;
  for (int rep = 0; rep < 3; ++rep) {
    double c0 = cpu_now();
    best = fmin(best, drive_once(p, NULL, 600, y, aw));
    cpu = fmin(cpu, cpu_now() - c0);
  }
  printf("drive: 600 s class B at 60 km/h, 1 kHz, seat and rail (synthesis, run, Wb, doses): "
         "%.3f s (CPU %.3f s)\n", best, cpu);
  /* 1 km measured: the text of a profile at 0.05 m, parsed, then driven (60 s) */
  size_t rows = 20001, cap = rows * 40;
  char *text = malloc(cap);
  size_t len = 0;
  for (size_t i = 0; i < rows; ++i)
    len += (size_t)snprintf(text + len, cap - len, "%.2f,%.6f,%.6f\n", 0.05 * (double)i,
                            0.01 * sin(0.3 * (double)i * 0.05) + 0.002 * sin(2.1 * (double)i),
                            0.01 * sin(0.31 * (double)i * 0.05));
  best = cpu = INFINITY;
  for (int rep = 0; rep < 3; ++rep) {
    double t0 = now(), c0 = cpu_now();
    rc_profile prof;
    rc_parse_error err;
    rc_profile_parse(text, len, &prof, &err);
    prof.x0 = -(p->l_1 + p->l_2);
    double t = now() - t0 + drive_once(p, &prof, (1000 - 2.8) / (60 / 3.6), y, aw);
    best = fmin(best, t);
    cpu = fmin(cpu, cpu_now() - c0);
    rc_profile_free(&prof);
  }
  printf("drive: 1 km measured profile (0.05 m, parsed) at 60 km/h, 1 kHz: %.3f s (CPU %.3f s)\n",
         best, cpu);
  free(text);
  free(y);
  free(aw);
}

/* Grid convergence: the default grid against a 16x finer one, worst output. */
static void print_convergence(const rc_params *p, const rc_conditions *c)
{
  static const double speeds[] = {10, 30, 60, 90, 150};
  rc_modal *modal = rc_modal_alloc();
  rc_eval *coarse = rc_eval_alloc(), *fine = rc_eval_alloc();
  rc_eval_set_refinement(fine, 16);
  printf("grid convergence, default vs 16x finer grid (relative change):\n");
  printf("  speed km/h   seat (Wb)   rail (Wb)   worst unweighted output\n");
  rc_modal_compute(p, modal);
  for (size_t s = 0; s < sizeof speeds / sizeof speeds[0]; ++s) {
    rc_conditions cs = *c;
    rc_result a, b;
    cs.speed_kmh = speeds[s];
    rc_eval_modal(coarse, modal, &cs, &a);
    rc_eval_modal(fine, modal, &cs, &b);
    double worst = 0;
    for (int o = 0; o < RC_N_OUTPUTS; ++o)
      worst = fmax(worst, fabs(a.unweighted[o] / b.unweighted[o] - 1));
    printf("  %10g   %9.1e   %9.1e   %9.1e\n", speeds[s], fabs(a.seat_rms / b.seat_rms - 1),
           fabs(a.rail_rms / b.rail_rms - 1), worst);
  }
  rc_eval_free(coarse);
  rc_eval_free(fine);
  rc_modal_free(modal);
}

/* Issue 14: Sobol with N = 1024 over the 13 groups at 60 km/h (15 360 evaluations,
 * bootstrap 1000 for seat and rail), on all OpenMP threads. Target <= 5 s on 2 cores. */
static void bench_sobol(const rc_params *p)
{
  const double speed = 60;
  const size_t n = 1024, k = RC_N_FACTORS, g = k + 2;
  rc_sens_target tg[RC_N_FACTORS];
  rc_sens_input in[RC_N_FACTORS];
  for (size_t f = 0; f < k; ++f) {
    tg[f] = (rc_sens_target){0, (int)f};
    in[f] = (rc_sens_input){RC_SENS_UNIFORM, 1 - RC_DOE_RANGE, 1 + RC_DOE_RANGE};
  }
  rc_sens_vehicle v = {.base = p, .k = k, .targets = tg, .inputs = in, .speeds = &speed,
                       .n_speeds = 1};
  rc_conditions_default(&v.cond);
  rc_sens_model m;
  double *u = malloc(n * g * k * sizeof *u), *y = malloc(n * g * RC_N_OUTPUTS * sizeof *y);
  rc_sens_run_opts ro;
  rc_sens_run_opts_default(&ro);
  rc_sobol_opts so;
  rc_sobol_opts_default(&so);
  rc_sobol_index idx[RC_N_FACTORS];
  double c0 = cpu_now(), t0 = now();
  int ok = u && y && rc_sens_vehicle_model(&v, &m) == RC_OK &&
           rc_sens_sobol_points(k, n, u) == RC_OK &&
           rc_sens_evaluate(&m, u, n, g, &ro, y, NULL) == RC_OK;
  double t1 = now();
  for (int o = 0; ok && o < 2; ++o)
    ok = rc_sobol_indices(k, n, m.n_out, (size_t)o, y, &so, idx, NULL, NULL) == RC_OK;
  double t2 = now();
  printf("Sobol N = 1024, 13 groups, 60 km/h (15360 evaluations): %.2f s wall, %.2f s CPU "
         "(evaluations %.2f s, indices + 1000 bootstraps for seat and rail %.2f s wall)%s\n",
         t2 - t0, cpu_now() - c0, t1 - t0, t2 - t1, ok ? "" : " FAILED");
  free(u);
  free(y);
}

/* Issue 15: the breakdown's cost against one evaluation: seat alone at 60 km/h, and
 * what report needs, seat and rail at 30, 60 and 90 km/h with the claim's verdict
 * (the three default bands each converged on its own grid; best of 7). */
static void bench_breakdown(const rc_params *p)
{
  static const double speeds[3] = {30, 60, 90};
  rc_modal *md = rc_modal_alloc();
  rc_eval *ev = rc_eval_alloc();
  rc_breakdown *b = malloc(sizeof *b);
  rc_conditions c;
  rc_conditions_default(&c);
  rc_result r;
  int ok = md && ev && b && rc_modal_compute(p, md) == RC_OK;
  double one = INFINITY, seat = INFINITY, report = INFINITY;
  const int reps = 50;
  for (int rep = 0; ok && rep < 7; ++rep) {
    double t0 = now();
    for (int i = 0; i < reps; ++i) {
      rc_conditions cs = c;
      cs.speed_kmh = speeds[i % 3];   /* a new grid each time, as in report */
      ok &= rc_eval_modal(ev, md, &cs, &r) == RC_OK;
    }
    double t1 = now();
    for (int i = 0; i < reps; ++i)
      ok &= rc_breakdown_compute(ev, md, &c, NULL, RC_OUT_SEAT, b) == RC_OK;
    double t2 = now();
    for (int i = 0; i < reps; ++i) {
      for (int v = 0; v < 3; ++v) {
        rc_conditions cs = c;
        cs.speed_kmh = speeds[v];
        ok &= rc_breakdown_compute(ev, md, &cs, NULL, RC_OUT_SEAT, b) == RC_OK;
        ok &= rc_breakdown_compute(ev, md, &cs, NULL, RC_OUT_RAIL, b) == RC_OK;
      }
      double share[3];
      int holds;
      char verdict[512];
      ok &= rc_breakdown_claim(ev, md, &c, NULL, RC_OUT_SEAT, speeds, 3, share, &holds, verdict,
                               sizeof verdict) == RC_OK;
    }
    double t3 = now();
    one = fmin(one, (t1 - t0) / reps);
    seat = fmin(seat, (t2 - t1) / reps);
    report = fmin(report, (t3 - t2) / reps);
  }
  printf("breakdown (3 bands, modes, wheels, cumulative), seat at 60 km/h: %.1f us "
         "(one evaluation of every output: %.1f us)\n", seat * 1e6, one * 1e6);
  printf("breakdown for report: seat and rail at 30, 60, 90 km/h and the claim's verdict: "
         "%.2f ms%s\n", report * 1e3, ok ? "" : " FAILED");
  free(b);
  rc_eval_free(ev);
  rc_modal_free(md);
}

/* Issue 14: doe audit's core at 30, 60, 90 km/h: the full 2^13 factorial (8192 runs,
 * one modal form a run) and the audit of seat and rail at each speed. Target <= 5 s. */
static void bench_audit(const rc_params *p)
{
  static const double speeds[3] = {30, 60, 90};
  const char *names[RC_N_FACTORS];
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    names[f] = rc_factor_table[f].name;
  rc_design *full = NULL, *frac = NULL;
  rc_study s;
  rc_study_init(&s, p, speeds, 3);
  double *resp = malloc(8192 * 3 * RC_N_RESPONSES * sizeof *resp), *y = malloc(8192 * sizeof *y);
  double c0 = cpu_now(), t0 = now();
  int ok = resp && y && rc_design_full(names, RC_N_FACTORS, &full, NULL) == RC_OK &&
           rc_design_paper(&frac) == RC_OK && rc_study_run(full, &s, resp, NULL) == RC_OK;
  double t1 = now();
  rc_doe_options opt;
  rc_doe_options_default(&opt);
  rc_audit a;
  for (size_t k = 0; ok && k < 3; ++k)
    for (int j = 0; ok && j < 2; ++j) {
      for (size_t r = 0; r < 8192; ++r)
        y[r] = rc_study_at(resp, 3, r, k)[j];
      ok = rc_audit_run(frac, y, &opt, &a) == RC_OK;
    }
  double t2 = now();
  printf("doe audit, paper's fraction vs 2^13 at 3 speeds: %.2f s wall, %.2f s CPU (8192 runs "
         "x 3 speeds %.2f s, 6 audits %.2f s wall)%s\n", t2 - t0, cpu_now() - c0, t1 - t0, t2 - t1,
         ok ? "" : " FAILED");
  rc_design_free(full);
  rc_design_free(frac);
  free(resp);
  free(y);
}

/* Issue 12: a 2-variable optimisation at one condition, a 100 x 100 sweep of every
 * response, a 20-point trade-off front; best of 3 (they are long). */
static void print_design_studies(const rc_params *p, const rc_conditions *c)
{
  rc_opt_var v[2];
  rc_opt_var_lookup("c_sf", &v[0]), rc_opt_var_lookup("k_d", &v[1]);
  rc_opt_var_default_range(&v[0], p, RC_DOE_RANGE), rc_opt_var_default_range(&v[1], p, RC_DOE_RANGE);
  rc_opt_problem pb = {.base = p, .vars = v, .n_vars = 2, .objective = 0, .conds = c, .n_conds = 1};
  static double grid[2][100], out[100 * 100 * RC_N_QUANTITIES];
  rc_sweep_grid(v[0].lo, v[0].hi, 100, 0, grid[0]);
  rc_sweep_grid(v[1].lo, v[1].hi, 100, 0, grid[1]);
  rc_sweep sw = {.base = p, .vars = v, .n_vars = 2, .values = {grid[0], grid[1]}, .n = {100, 100},
                 .conds = c, .n_conds = 1, .shard = 0, .n_shards = 1, .threads = 2};
  /* a real trade-off: the seat against the engine's heave over the dampers */
  rc_opt_var fv[3];
  rc_opt_var_lookup("c_sf", &fv[0]), rc_opt_var_lookup("c_sr", &fv[1]), rc_opt_var_lookup("c_d", &fv[2]);
  for (int i = 0; i < 3; ++i)
    rc_opt_var_default_range(&fv[i], p, RC_DOE_RANGE);
  rc_opt_problem fb = {.base = p, .vars = fv, .n_vars = 3, .objective = 0, .conds = c, .n_conds = 1};
  rc_front_point pts[20];
  double best_opt = 1e9, best_sweep = 1e9, best_front = 1e9;
  double best_sweep_cpu = 1e9, best_opt_cpu = 1e9, best_front_cpu = 1e9;
  size_t opt_evals = 0, front_evals = 0;
  for (int b = 0; b < 3; ++b) {
    rc_opt_result r;
    double t0 = now(), c0 = cpu_now();
    rc_optimize(&pb, &r);
    double t1 = now(), c1 = cpu_now();
    if (c1 - c0 < best_opt_cpu) best_opt_cpu = c1 - c0;
    rc_sweep_run(&sw, out, NULL);
    double t2 = now(), c2 = cpu_now();
    if (c2 - c1 < best_sweep_cpu) best_sweep_cpu = c2 - c1;
    rc_front(&fb, (size_t)rc_quantity_lookup("z_e"), 20, pts, &front_evals);
    double t3 = now(), c3 = cpu_now();
    if (c3 - c2 < best_front_cpu) best_front_cpu = c3 - c2;
    opt_evals = r.evaluations;
    if (t1 - t0 < best_opt) best_opt = t1 - t0;
    if (t2 - t1 < best_sweep) best_sweep = t2 - t1;
    if (t3 - t2 < best_front) best_front = t3 - t2;
  }
  printf("design studies (issue 12), best of 3:\n");
  printf("  optimize seat over c_sf, k_d, one condition: %.3f s, %.3f s of CPU (%zu evaluations)\n",
         best_opt, best_opt_cpu, opt_evals);
  printf("  sweep 100 x 100, every response, 2 threads:  %.3f s (%.3f s of CPU)\n", best_sweep,
         best_sweep_cpu);
  printf("  front seat vs z_e over c_sf, c_sr, c_d, 20 points: %.3f s, %.3f s of CPU "
         "(%zu evaluations)\n", best_front, best_front_cpu, front_evals);
}

/* Median-free but honest: the best of several repeats of `reps` calls, in seconds a call. */
#define BEST_OF 7

int main(int argc, char **argv)
{
  rc_params p;
  rc_conditions c;
  rc_result r;
  rc_params_default(&p);
  if (argc > 1 && !strcmp(argv[1], "breakdown")) {   /* src/rc-bench breakdown: that alone */
    bench_breakdown(&p);
    return 0;
  }
  rc_conditions_default(&c);
  rc_modal *modal = rc_modal_alloc();
  rc_eval *ev = rc_eval_alloc();
  if (!modal || !ev || rc_eval_run(ev, modal, &p, &c, &r) != RC_OK)
    return 1;
  const double speeds[3] = {30, 60, 90};
  const int reps = 2000;

  double best_one = 1e9, best_modal = 1e9, best_freq = 1e9, best_96 = 1e9;
  for (int b = 0; b < BEST_OF; ++b) {
    double t0 = now();
    for (int i = 0; i < reps; ++i)
      rc_eval_run(ev, modal, &p, &c, &r);
    double t1 = now();
    for (int i = 0; i < reps; ++i)
      rc_modal_compute(&p, modal);
    double t2 = now();
    for (int i = 0; i < reps; ++i)
      rc_eval_modal(ev, modal, &c, &r);
    double t3 = now();
    /* 32 runs x 3 speeds: one modal form per run, reused at each speed */
    for (int run = 0; run < 32; ++run) {
      rc_params q;
      double levels[RC_N_FACTORS];
      for (int f = 0; f < RC_N_FACTORS; ++f)
        levels[f] = (run >> (f % 5)) & 1 ? 1 : -1;
      rc_factor_apply_all(&p, levels, RC_DOE_RANGE, &q);
      rc_modal_compute(&q, modal);
      for (int s = 0; s < 3; ++s) {
        rc_conditions cs = c;
        cs.speed_kmh = speeds[s];
        rc_eval_modal(ev, modal, &cs, &r);
      }
    }
    double t4 = now();
    if ((t1 - t0) / reps < best_one) best_one = (t1 - t0) / reps;
    if ((t2 - t1) / reps < best_modal) best_modal = (t2 - t1) / reps;
    if ((t3 - t2) / reps < best_freq) best_freq = (t3 - t2) / reps;
    if (t4 - t3 < best_96) best_96 = t4 - t3;
  }
  double cpu_modal = 1e9, cpu_freq = 1e9;
  for (int b = 0; b < BEST_OF; ++b) {
    double t0 = cpu_now();
    for (int i = 0; i < reps; ++i)
      rc_modal_compute(&p, modal);
    double t1 = cpu_now();
    for (int i = 0; i < reps; ++i)
      rc_eval_modal(ev, modal, &c, &r);
    double t2 = cpu_now();
    cpu_modal = fmin(cpu_modal, (t1 - t0) / reps);
    cpu_freq = fmin(cpu_freq, (t2 - t1) / reps);
  }
  size_t n = rc_eval_grid(ev, NULL, NULL);
  printf("grid: %zu frequency points over %g-%g Hz\n", n, c.f1, c.f2);
  printf("one evaluation (modal form + all outputs): %.1f us\n", best_one * 1e6);
  printf("  modal form (state space, dgeev, V^-1 B): %.1f us\n", best_modal * 1e6);
  printf("  frequency loop, all outputs:             %.1f us (%.0f ns a point)\n",
         best_freq * 1e6, best_freq * 1e9 / n);
  printf("thread CPU time: modal form %.1f us + frequency loop %.1f us = %.1f us (%d outputs)\n",
         cpu_modal * 1e6, cpu_freq * 1e6, (cpu_modal + cpu_freq) * 1e6, RC_N_OUTPUTS);
  printf("32 runs x 3 speeds (96 evaluations, one modal form a run): %.2f ms\n", best_96 * 1e3);
  print_convergence(&p, &c);
  print_design_studies(&p, &c);
  bench_drive(&p);
  bench_sobol(&p);
  bench_audit(&p);
  bench_breakdown(&p);
  rc_eval_free(ev);
  rc_modal_free(modal);
  return 0;
}
