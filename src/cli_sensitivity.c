/* ridecomfort sensitivity (issue 14): Sobol indices or Morris screening of the vehicle
 * over ranges of its factor groups or parameters. parse -> run (points, evaluations;
 * or a shard's raw outputs) -> analyse -> emit. The parts: cli_sensitivity.h. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "buf.h"
#include "cli.h"
#include "cli_io.h"
#include "cli_sensitivity.h"

#define MAX_BOUNDS 64

typedef struct {
  const char *inputs, *responses, *out;
  const char *bounds[MAX_BOUNDS];
  size_t n_bounds;
  double normal_sd;         /* 0: uniform */
  int n_given, speeds_given;
  size_t shard, n_shards;
  int threads;
  sens_study s;
} sens_opts;

/* ------------------------------------------------------------- parsing */

static const char usage[] =
    "Usage: ridecomfort sensitivity [MODEL OPTION]... [--method sobol|morris] [-N N]\n"
    "         [--inputs LIST] [--range R | --normal SIGMA] [--bounds NAME=LO:HI]...\n"
    "         [--response LIST] [--speeds LIST] [--bootstrap B] [--seed S] [--levels P]\n"
    "         [--format text|csv|json] [-o FILE] [--shard K/N] [--threads N]\n"
    "       ridecomfort sensitivity merge [--format F] [-o FILE] FILE...\n"
    "Global sensitivity of the ride to the factor groups (default: the 13 DOE factors)\n"
    "or to any parameters, each scaled by a multiplier of its nominal value: uniform\n"
    "on 1 +- R (--range, default the DOE's 0.3), on LO..HI (--bounds), or normal\n"
    "around 1 (--normal SIGMA, production scatter). Sobol: first-order S1 and total\n"
    "ST indices from N (k + 2) evaluations on GSL's Sobol sequence (Saltelli 2010,\n"
    "Jansen), with bootstrap confidence half-widths. Morris: N trajectories of\n"
    "k + 1 points, mu* (importance), mu and sigma (interaction or curvature), in\n"
    "units of the response over the input's whole range. --shard K/N evaluates\n"
    "every N-th base sample and writes its outputs for 'sensitivity merge', which\n"
    "prints the indices of one run, bit for bit.\n\n"
    "Sensitivity options:\n"
    "      --method M         sobol (default) or morris\n"
    "  -N N                   Sobol base samples (default 1024) or Morris\n"
    "                         trajectories (default 40)\n"
    "      --inputs LIST      factor groups or parameter names (default the 13 groups)\n"
    "      --normal SIGMA     multipliers normal(1, SIGMA), 0 < SIGMA <= 0.15\n"
    "      --bounds NAME=LO:HI  one input's multiplier uniform on LO..HI (repeatable)\n"
    "      --response LIST    reported responses (default seat,rail): seat and rail\n"
    "                         weighted, the other outputs unweighted\n"
    "      --speeds LIST      speeds in km/h (same as --speed; default 60)\n"
    "      --bootstrap B      Sobol bootstrap resamples (default 1000; 0 for none)\n"
    "      --seed S           bootstrap and Morris seed (default 1)\n"
    "      --levels P         Morris grid levels, even (default 4)\n"
    "  -o FILE                write the output to FILE (atomically) instead of stdout\n"
    "      --shard K/N        evaluate only slice K of N (base samples K, K+N, ...)\n"
    "      --threads N        OpenMP threads (default: all cores)\n\n";

static int parse_count(const char *opt, const char *v, double lo, double hi, double *out)
{
  if (rc_cli_number(opt, v, out))
    return -1;
  if (!(*out >= lo && *out <= hi && *out == floor(*out))) {
    rc_error("%s: '%s' must be a whole number from %g to %g", opt, v, lo, hi);
    return -1;
  }
  return 0;
}

typedef struct {
  sens_opts *o;
  rc_cli_model *m;
} sens_args;

static int take_option(void *ctx, int argc, char **argv, int *i)
{
  sens_args *a = ctx;
  sens_opts *o = a->o;
  int r = rc_cli_speeds_option(a->m, argc, argv, i, &o->speeds_given);
  if (r)
    return r;
  if ((r = rc_cli_model_option(a->m, argc, argv, i)))
    return r;
  int bad = 0;
  const char *v;
  double x;
  if ((v = rc_cli_value("--method", argc, argv, i, &bad))) {
    if (strcmp(v, "sobol") && strcmp(v, "morris")) {
      rc_error("--method: '%s' is not sobol or morris", v);
      return -1;
    }
    o->s.method = strcmp(v, "sobol") ? METHOD_MORRIS : METHOD_SOBOL;
    return 1;
  }
  if (!bad && (v = rc_cli_value("-N", argc, argv, i, &bad))) {
    if (parse_count("-N", v, 2, 1 << 22, &x))
      return -1;
    o->s.n = (size_t)x;
    o->n_given = 1;
    return 1;
  }
  if (!bad && (v = rc_cli_value("--inputs", argc, argv, i, &bad)))
    return o->inputs = v, 1;
  if (!bad && (v = rc_cli_value("--response", argc, argv, i, &bad)))
    return o->responses = v, 1;
  if (!bad && (v = rc_cli_value("--bounds", argc, argv, i, &bad))) {
    if (o->n_bounds == MAX_BOUNDS) {
      rc_error("--bounds: at most %d", MAX_BOUNDS);
      return -1;
    }
    o->bounds[o->n_bounds++] = v;
    return 1;
  }
  if (!bad && (v = rc_cli_value("--normal", argc, argv, i, &bad))) {
    if (rc_cli_number("--normal", v, &x))
      return -1;
    if (!(x > 0 && x <= 0.15)) {
      rc_error("--normal: '%s' must be in (0, 0.15] (a multiplier within 1 +- 6.5 sigma stays "
               "positive)", v);
      return -1;
    }
    o->normal_sd = x;
    return 1;
  }
  if (!bad && (v = rc_cli_value("--bootstrap", argc, argv, i, &bad))) {
    if (parse_count("--bootstrap", v, 0, 100000, &x))
      return -1;
    o->s.sobol.n_boot = (size_t)x;
    return 1;
  }
  if (!bad && (v = rc_cli_value("--seed", argc, argv, i, &bad))) {
    if (parse_count("--seed", v, 0, 4294967295.0, &x))
      return -1;
    o->s.sobol.seed = (unsigned long)x;
    return 1;
  }
  if (!bad && (v = rc_cli_value("--levels", argc, argv, i, &bad))) {
    if (parse_count("--levels", v, 2, 1000, &x))
      return -1;
    if ((unsigned)x % 2) {
      rc_error("--levels: '%s' must be even (Morris' step p / (2 (p - 1)))", v);
      return -1;
    }
    o->s.levels = (unsigned)x;
    return 1;
  }
  if (!bad && (v = rc_cli_value("-o", argc, argv, i, &bad)))
    return o->out = v, 1;
  if (!bad && (v = rc_cli_value("--shard", argc, argv, i, &bad)))
    return rc_io_shard(v, &o->shard, &o->n_shards) ? -1 : 1;
  if (!bad && (v = rc_cli_value("--threads", argc, argv, i, &bad)))
    return rc_io_threads(v, &o->threads) ? -1 : 1;
  return bad ? -1 : 0;
}

/* A shard: its points' outputs, exactly (rc_num reads back to the same double), then
 * the settings line. */
static int emit_shard(const sens_study *s, const double *y, size_t shard, size_t n_shards,
                      const char *out)
{
  rc_buf b = {0};
  size_t g = group_size(s), n_out = s->n_speeds * RC_N_OUTPUTS;
  rc_buf_printf(&b, "point");
  for (size_t sp = 0; sp < s->n_speeds; ++sp)
    for (int j = 0; j < RC_N_OUTPUTS; ++j)
      rc_buf_printf(&b, ",%s@%g", rc_output_names[j], s->speeds[sp]);
  rc_buf_printf(&b, "\n");
  for (size_t grp = shard; grp < s->n; grp += n_shards)
    for (size_t q = grp * g; q < (grp + 1) * g; ++q) {
      rc_buf_printf(&b, "%zu", q);
      for (size_t o = 0; o < n_out; ++o) {
        rc_buf_printf(&b, ",");
        rc_buf_num(&b, y[q * n_out + o]);
      }
      rc_buf_printf(&b, "\n");
    }
  rc_sens_cli_settings_line(&b, s, shard, n_shards);
  int rc = rc_io_emit(&b, out) ? RC_EXIT_FAILURE : RC_EXIT_OK;
  rc_buf_free(&b);
  return rc;
}

/* ---------------------------------------------------------------- run */

/* Options into the study: inputs, their ranges, responses, speeds, conditions. */
static int build_study(sens_opts *o, const rc_cli_model *m)
{
  sens_study *s = &o->s;
  if (!o->n_given)
    s->n = s->method == METHOD_SOBOL ? 1024 : 40;
  if (rc_sens_cli_parse_inputs(s, o->inputs) || rc_sens_cli_parse_responses(s, o->responses))
    return -1;
  for (size_t i = 0; i < s->k; ++i)
    s->inputs[i] = o->normal_sd > 0 ? (rc_sens_input){RC_SENS_NORMAL, 1, o->normal_sd}
                                    : (rc_sens_input){RC_SENS_UNIFORM, 1 - m->range, 1 + m->range};
  for (size_t i = 0; i < o->n_bounds; ++i)
    if (rc_sens_cli_apply_bounds(s, o->bounds[i]))
      return -1;
  if (s->method == METHOD_MORRIS)
    for (size_t i = 0; i < s->k; ++i)
      if (s->inputs[i].dist == RC_SENS_NORMAL) {
        rc_error("--method morris: --normal is not bounded; Morris steps across a range "
                 "(use --range or --bounds)");
        return -1;
      }
  if (s->n < 2) {
    rc_error("-N: at least 2");
    return -1;
  }
  memcpy(s->speeds, m->speeds, m->n_speeds * sizeof *m->speeds);
  s->n_speeds = m->n_speeds;
  snprintf(s->conditions, sizeof s->conditions,
           "road=%s gd0=%.10g waviness=%.10g weighting=%s band=%.10g:%.10g params=%016llx",
           m->road, m->cond.gd0, m->cond.waviness, rc_weighting_names[m->cond.weighting],
           m->cond.f1, m->cond.f2, (unsigned long long)rc_sens_cli_params_hash(&m->base));
  return 0;
}

int rc_cmd_sensitivity(int argc, char **argv)
{
  if (argc > 1 && !strcmp(argv[1], "merge"))
    return rc_cmd_sensitivity_merge(argc - 1, argv + 1);
  rc_cli_model m;
  rc_cli_model_init(&m);
  m.max_speeds = RC_MAX_SPEEDS;
  sens_opts o = {.n_shards = 1, .s = {.method = METHOD_SOBOL, .levels = 4}};
  rc_sobol_opts_default(&o.s.sobol);
  rc_format fmt = RC_FMT_TEXT;
  sens_args a = {&o, &m};
  const char *const help[] = {usage, rc_cli_model_help, NULL};
  int status = rc_cli_parse(argc, argv, help, &fmt, take_option, &a);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (rc_cli_model_finish(&m) != RC_EXIT_OK || build_study(&o, &m))
    return RC_EXIT_USAGE;
  sens_study *s = &o.s;

  rc_sens_vehicle v = {.base = &m.params, .k = s->k, .targets = s->targets, .inputs = s->inputs,
                       .cond = m.cond, .speeds = s->speeds, .n_speeds = s->n_speeds};
  rc_sens_model model;
  rc_status st = rc_sens_vehicle_model(&v, &model);
  if (st != RC_OK) {
    rc_error("sensitivity: %s", st == RC_ERR_BOUND
                                    ? "the ranges take a parameter outside its bound"
                                    : "the ranges or conditions are out of range");
    return RC_EXIT_USAGE;
  }
  double *u = NULL, *y = NULL;
  int rc = RC_EXIT_FAILURE;
  size_t g = group_size(s), np = s->n * g;
  y = malloc(np * model.n_out * sizeof *y);
  if (!y || rc_sens_cli_points(s, &u) != RC_OK) {
    rc_error("sensitivity: out of memory");
    goto done;
  }
  rc_sens_run_opts ro;
  rc_sens_run_opts_default(&ro);
  ro.shard = o.shard;
  ro.n_shards = o.n_shards;
  ro.threads = o.threads;
  rc_io_progress ps;
  rc_io_progress_begin(&ps, "ridecomfort sensitivity", "samples");
  ro.progress = rc_io_progress_fn;
  ro.progress_ctx = &ps;
  size_t bad = 0;
  st = rc_sens_evaluate(&model, u, s->n, g, &ro, y, &bad);
  rc_io_progress_end(&ps);
  if (st != RC_OK) {
    rc_error("sensitivity: evaluation %zu: %s", bad, rc_strerror(st));
    goto done;
  }
  rc = o.n_shards > 1 ? emit_shard(s, y, o.shard, o.n_shards, o.out)
                      : rc_sens_cli_emit(s, u, y, fmt, o.out);
done:
  free(u);
  free(y);
  return rc;
}

