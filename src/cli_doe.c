/* ridecomfort doe and doe merge: run a two-level design on the model at each speed
 * and analyse it (the paper's section 3, spec 7), or join the slices of a sharded
 * run. The shared study code (designs, analyses, tables) is in cli_study.c. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cli_study.h"

/* ------------------------------------------------------------- settings */

static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
  const unsigned char *p = data;
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= UINT64_C(1099511628211);
  }
  return h;
}

#define FNV_OFFSET UINT64_C(14695981039346656037)

static uint64_t design_hash(const rc_design *d)
{
  uint64_t h = FNV_OFFSET;
  for (size_t c = 0; c < d->n_cols; ++c)
    h = fnv1a(h, d->name[c], strlen(d->name[c]) + 1);
  for (size_t r = 0; r < d->n_runs; ++r) {
    h = fnv1a(h, &d->run[r], sizeof d->run[r]);
    for (size_t c = 0; c < d->n_cols; ++c) {
      char x = d->levels[r * d->n_cols + c] > 0 ? '+' : '-';
      h = fnv1a(h, &x, 1);
    }
  }
  return h;
}

static uint64_t params_hash(const rc_params *p)
{
  uint64_t h = FNV_OFFSET;
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    char buf[64];
    int n = snprintf(buf, sizeof buf, "%s=%.17g;", rc_param_table[i].name, rc_params_get(p, i));
    h = fnv1a(h, buf, (size_t)n);
  }
  return h;
}

/* The settings line (settings.txt beside responses.csv; after the rows of a shard
 * printed on stdout): what a merge must find equal in every shard. */
static void settings_line(rc_buf *b, const rc_design_info *di, const rc_cli_model *m,
                          size_t shard, size_t n_shards)
{
  rc_buf_printf(b, "# ridecomfort doe runs=%zu design=%016llx spec=%s order=%s", di->d->n_runs,
                (unsigned long long)design_hash(di->d), di->spec, di->order);
  if (!strcmp(di->order, "random"))
    rc_buf_printf(b, " seed=%lu", di->seed);
  rc_buf_printf(b, " range=%.10g speeds=", m->range);
  for (size_t k = 0; k < m->n_speeds; ++k)
    rc_buf_printf(b, "%s%.10g", k ? "," : "", m->speeds[k]);
  rc_buf_printf(b, " road=%s gd0=%.10g waviness=%.10g weighting=%s band=%.10g:%.10g params=%016llx",
                m->road, m->cond.gd0, m->cond.waviness, rc_weighting_names[m->cond.weighting],
                m->cond.f1, m->cond.f2, (unsigned long long)params_hash(&m->base));
  char coh[RC_NUM_SIZE];
  rc_buf_printf(b, " coherence=%s", rc_cli_coherence_text(&m->cond, coh));
  if (n_shards > 1)
    rc_buf_printf(b, " shard=%zu/%zu", shard + 1, n_shards);
  rc_buf_printf(b, "\n");
}

static void csv_responses_header(rc_buf *b)
{
  rc_buf_printf(b, "run,speed_kmh");
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    rc_buf_printf(b, ",%s", rc_factor_table[f].name);
  for (int k = 0; k < RC_N_RESPONSES; ++k)
    rc_buf_printf(b, ",%s", rc_response_names[k]);
  rc_buf_printf(b, "\n");
}

static void csv_responses(rc_buf *b, const rc_design *d, const double *resp, const double *speeds,
                          size_t n_speeds, size_t shard, size_t n_shards)
{
  for (size_t r = shard; r < d->n_runs; r += n_shards) {
    double x[RC_N_FACTORS];
    rc_design_factor_levels(d, r, x);
    for (size_t k = 0; k < n_speeds; ++k) {
      rc_buf_printf(b, "%zu,%.10g", d->run[r], speeds[k]);
      for (size_t f = 0; f < RC_N_FACTORS; ++f) {
        rc_buf_printf(b, ",");
        rc_cli_level_text(b, x[f]);
      }
      const double *y = rc_study_at(resp, n_speeds, r, k);
      for (int j = 0; j < RC_N_RESPONSES; ++j) {   /* as report's responses.csv (cli_report.c) */
        rc_buf_puts(b, ",");
        rc_buf_num(b, y[j]);
      }
      rc_buf_printf(b, "\n");
    }
  }
}

/* ------------------------------------------------------------------ doe */

static const char doe_usage[] =
    "Usage: ridecomfort doe [MODEL OPTION]... [DESIGN OPTION]... [--speeds LIST]\n"
    "         [--alpha A] [--method auto|ls|lenth] [--interactions] [--response LIST]\n"
    "         [--format text|csv|json] [-o DIR [--force]] [--shard K/N] [--threads N]\n"
    "       ridecomfort doe merge [-o FILE] FILE...\n"
    "       ridecomfort doe audit [OPTION]...   (the fraction against the full factorial)\n"
    "Run a two-level design on the model at each speed (default 30,60,90 km/h), print\n"
    "the runs with their seat and rail r.m.s. (like the paper's Table 1) and the\n"
    "main-effects analysis of each response at each speed. -o DIR also writes\n"
    "design.csv, responses.csv and effects.csv there (all eight responses), and\n"
    "settings.txt: the settings line that doe merge compares and analyze reads.\n"
    "DIR is built beside it and renamed into place when complete; an existing DIR\n"
    "must be empty, or --force replaces it whole.\n"
    "csv prints responses.csv, a blank line, then effects.csv; --shard K/N runs the\n"
    "K-th of N interleaved slices of the runs and writes only their responses (and\n"
    "settings.txt; on stdout the settings line ends them), for 'ridecomfort doe\n"
    "merge' to join.\n\n"
    "Analysis options:\n"
    "      --alpha A          significance level (default 0.05)\n"
    "      --method M         auto (least squares; Lenth when no error df), ls, lenth\n"
    "      --interactions     add the estimable two-factor interactions\n";

/* After the --response line. */
static const char doe_run_help[] =
    "Run options:\n"
    "      --speeds LIST      speeds in km/h (same as --speed)\n"
    "      --shard K/N        run only the K-th of N slices (runs K, K+N, ...)\n"
    "      --threads N        OpenMP threads (default: all cores)\n"
    "      --timing           print the time of the runs and of the analysis on stderr\n"
    "      --force            with -o: replace an existing DIR whole\n\n";

typedef struct {
  rc_cli_design_opts design;
  rc_cli_analysis_opts an;
  const char *out_dir;
  size_t shard, n_shards;
  int threads;
  int speeds_given;
  int timing;
  int force;            /* -o DIR: replace an existing DIR */
} doe_opts;

static int doe_option(doe_opts *o, rc_cli_model *m, int argc, char **argv, int *i)
{
  int bad = 0;
  const char *v;
  if (!strcmp(argv[*i], "--timing"))
    return o->timing = 1, 1;
  if (!strcmp(argv[*i], "--force"))
    return o->force = 1, 1;
  const int r = rc_cli_study_option(m, &o->design, &o->an, &o->speeds_given, argc, argv, i);
  if (r)
    return r;
  if ((v = rc_cli_value("-o", argc, argv, i, &bad)))
    return o->out_dir = v, 1;
  if (!bad && (v = rc_cli_value("--shard", argc, argv, i, &bad)))
    return rc_io_shard(v, &o->shard, &o->n_shards) ? -1 : 1;
  if (!bad && (v = rc_cli_value("--threads", argc, argv, i, &bad)))
    return rc_io_threads(v, &o->threads) ? -1 : 1;
  return bad ? -1 : 0;
}

/* The runs as JSON with their responses at each speed. */
static void json_runs_responses(rc_buf *b, const rc_design *d, const double *resp,
                                const double *speeds, size_t n_speeds)
{
  rc_buf_printf(b, "[");
  for (size_t r = 0; r < d->n_runs; ++r) {
    rc_cli_design_json_run_levels(b, d, r);
    rc_buf_printf(b, ", \"responses\": [");
    for (size_t k = 0; k < n_speeds; ++k) {
      const double *y = rc_study_at(resp, n_speeds, r, k);
      rc_buf_printf(b, "%s{\"speed_kmh\": ", k ? ", " : "");
      rc_json_num(b, speeds[k]);
      for (int j = 0; j < RC_N_RESPONSES; ++j) {
        rc_buf_printf(b, ", \"%s\": ", rc_response_names[j]);
        rc_json_num(b, y[j]);
      }
      rc_buf_printf(b, "}");
    }
    rc_buf_printf(b, "]}");
  }
  rc_buf_printf(b, "]");
}

static void json_conditions(rc_buf *b, const rc_cli_model *m)
{
  rc_buf_printf(b, "{\"speeds_kmh\": [");
  for (size_t k = 0; k < m->n_speeds; ++k) {
    rc_buf_printf(b, "%s", k ? ", " : "");
    rc_json_num(b, m->speeds[k]);
  }
  rc_buf_printf(b, "], \"road\": ");
  rc_json_str(b, m->road);
  rc_json_member_num(b, "gd0_m3", m->cond.gd0);
  rc_json_member_num(b, "waviness", m->cond.waviness);
  rc_buf_printf(b, ", \"weighting\": \"%s\", \"band_hz\": [",
                rc_weighting_names[m->cond.weighting]);
  rc_json_num(b, m->cond.f1);
  rc_buf_printf(b, ", ");
  rc_json_num(b, m->cond.f2);
  rc_buf_printf(b, "]");
  rc_json_member_num(b, "range", m->range);
  rc_buf_printf(b, "}");
}


/* ------------------------------------------------------------------ parse */

typedef struct {
  doe_opts *o;
  rc_cli_model *m;
} doe_args;

static int take_doe_option(void *ctx, int argc, char **argv, int *i)
{
  doe_args *a = ctx;
  return doe_option(a->o, a->m, argc, argv, i);
}

/* What doe prints on stdout: the responses analysed there, in --response order. */
typedef struct {
  rc_format fmt;
  int sel[RC_N_RESPONSES];
  size_t n_sel;
} doe_show;

/* The options, the model (the paper's three speeds by default) and the responses
 * shown: RC_CLI_CONTINUE, or the exit status. */
static int doe_parse(int argc, char **argv, doe_opts *o, rc_cli_model *m, doe_show *show)
{
  rc_cli_model_init(m);
  m->max_speeds = RC_MAX_SPEEDS;
  *o = (doe_opts){.an = {.alpha = 0.05}, .n_shards = 1};
  *show = (doe_show){.fmt = RC_FMT_TEXT, .sel = {RC_RESP_SEAT, RC_RESP_RAIL}, .n_sel = 2};
  doe_args a = {o, m};
  static char responses[512];   /* --response's line, from the response table */
  rc_cli_wrap(responses, sizeof responses,
              "      --response LIST    responses analysed on stdout (default seat,rail):",
              rc_response_names, RC_N_RESPONSES, 25, 84);
  const char *const help[] = {doe_usage, responses, doe_run_help, rc_cli_design_help,
                              rc_cli_model_help, NULL};
  const int status = rc_cli_parse(argc, argv, help, &show->fmt, take_doe_option, &a);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (!o->speeds_given) {
    /* the paper's three speeds (section 3) */
    static const double paper_speeds[] = {30, 60, 90};
    m->n_speeds = 3;
    memcpy(m->speeds, paper_speeds, sizeof paper_speeds);
    m->cond.speed_kmh = m->speeds[0];
  }
  if (rc_cli_model_finish(m) != RC_EXIT_OK)
    return RC_EXIT_USAGE;
  if (o->an.responses &&
      rc_cli_responses_select(o->an.responses, rc_response_names, RC_N_RESPONSES, show->sel,
                              &show->n_sel, "", rc_response_list()))
    return RC_EXIT_USAGE;
  return RC_CLI_CONTINUE;
}

/* -------------------------------------------------------------------- run */

/* Every run of the design (this shard's) at every speed into *resp (malloc'd),
 * with progress on a terminal; *t_run its time. */
static int doe_run(const doe_opts *o, const rc_cli_model *m, const rc_design *d, double **resp,
                   double *t_run)
{
  *resp = malloc(d->n_runs * m->n_speeds * RC_N_RESPONSES * sizeof **resp);
  if (!*resp) {
    rc_error("doe: out of memory");
    return RC_EXIT_FAILURE;
  }
  rc_study s;
  rc_io_progress ps;
  rc_cli_study_begin(&s, &ps, m, o->threads, "ridecomfort doe", "runs");
  s.shard = o->shard;
  s.n_shards = o->n_shards;
  size_t bad_row = 0;
  *t_run = rc_io_now();
  rc_status st = rc_study_run(d, &s, *resp, &bad_row);
  *t_run = rc_io_now() - *t_run;
  rc_io_progress_end(&ps);
  if (st == RC_ERR_RANGE || st == RC_ERR_UNKNOWN)
    rc_error("doe: %s", rc_strerror(st));
  else if (st != RC_OK)
    rc_error("doe: run %zu: %s", d->run[bad_row], rc_strerror(st));
  return st == RC_OK ? RC_EXIT_OK : RC_EXIT_FAILURE;
}

/* ---------------------------------------------------------------- analyse */

/* What the analysis builds: stdout's text, and with -o the files. */
typedef struct {
  rc_buf out;               /* stdout: text, or JSON, or the CSV's responses */
  rc_buf shown_effects;     /* CSV on stdout: the effects of the responses shown */
  rc_buf effects;           /* effects.csv: every response */
  size_t n_analyses;
  int first_json;
} doe_texts;

static void doe_texts_free(doe_texts *t)
{
  rc_buf_free(&t->out);
  rc_buf_free(&t->shown_effects);
  rc_buf_free(&t->effects);
}

/* Whether response j is shown on stdout. */
static int doe_shown(const doe_show *show, int j)
{
  for (size_t k = 0; k < show->n_sel; ++k)
    if (show->sel[k] == j)
      return 1;
  return 0;
}

/* The analysis of response j at speed k into the texts it belongs to. */
static void doe_emit_analysis(doe_texts *tx, const doe_show *show, const rc_cli_analysis *a,
                              const rc_design *d, const rc_alias *al, double range, int shown)
{
  rc_cli_analysis_csv(&tx->effects, a, d);
  if (!shown)
    return;
  if (show->fmt == RC_FMT_CSV) {
    rc_cli_analysis_csv(&tx->shown_effects, a, d);
  } else if (show->fmt == RC_FMT_TEXT) {
    rc_cli_analysis_text(&tx->out, a, d, al, range);
  } else {
    rc_buf_printf(&tx->out, "%s", tx->first_json ? "" : ", ");
    tx->first_json = 0;
    rc_cli_analysis_json(&tx->out, a, d, range);
  }
}

/* Every response at every speed: those shown on stdout, and all of them for
 * effects.csv with -o. RC_EXIT_USAGE after a message when a fit fails. */
static int doe_analyse(const doe_opts *o, const rc_cli_model *m, const rc_design *d,
                       const double *resp, const doe_show *show, doe_texts *tx)
{
  double *y = malloc(d->n_runs * sizeof *y);
  rc_doe_fit *fit = rc_doe_fit_alloc(d->n_runs, d->n_cols);
  size_t nt = rc_design_n_terms2(d->n_cols), n_chains;
  rc_alias *al = malloc(nt * sizeof *al);
  int rc = RC_EXIT_OK;
  if (!y || !fit || !al || rc_design_aliases(d, al, &n_chains) != RC_OK) {
    rc_error("doe: out of memory");
    rc = RC_EXIT_FAILURE;
  }
  rc_doe_options opt;
  rc_cli_analysis_fit_options(&o->an, &opt);
  for (int j = 0; j < RC_N_RESPONSES && rc == RC_EXIT_OK; ++j) {
    const int shown = doe_shown(show, j);
    for (size_t k = 0; k < m->n_speeds && rc == RC_EXIT_OK && (shown || o->out_dir); ++k) {
      for (size_t r = 0; r < d->n_runs; ++r)
        y[r] = rc_study_at(resp, m->n_speeds, r, k)[j];
      rc_status st = rc_doe_fit_compute(fit, d, y, &opt);
      if (st != RC_OK) {
        char what[64];
        snprintf(what, sizeof what, "%s @ %g km/h", rc_response_names[j], m->speeds[k]);
        rc_cli_fit_error(what, st, &opt);
        rc = RC_EXIT_USAGE;
        break;
      }
      rc_cli_analysis a = {rc_response_names[j], rc_response_units[j], m->speeds[k], fit};
      ++tx->n_analyses;
      doe_emit_analysis(tx, show, &a, d, al, m->range, shown);
    }
  }
  free(al);
  rc_doe_fit_free(fit);
  free(y);
  return rc;
}

/* ------------------------------------------------------------------- emit */

/* --timing: the runs' and the analysis's times on stderr. */
static void doe_timing(const doe_opts *o, const rc_design *d, size_t n_speeds, double t_run,
                       size_t n_analyses, double t_analysis)
{
  int threads = o->threads;
#ifdef _OPENMP
  if (!threads)
    threads = omp_get_max_threads();
#else
  threads = 1;
#endif
  rc_error("timing: %zu %s x %zu %s in %.2f ms (%d %s); %zu %s and output in %.2f ms",
           d->n_runs, rc_cli_noun(d->n_runs, "run", "runs"), n_speeds,
           rc_cli_noun(n_speeds, "speed", "speeds"), 1e3 * t_run, threads,
           rc_cli_noun((size_t)threads, "thread", "threads"), n_analyses,
           rc_cli_noun(n_analyses, "analysis", "analyses"), 1e3 * t_analysis);
}

/* -o DIR (opened before the runs): design.csv, responses.csv, effects.csv (NULL
 * for a shard: none) and settings.txt, then DIR renamed into place. */
static int doe_write_dir(rc_io_outdir *od, const rc_design *d, const rc_buf *responses,
                         const rc_buf *effects, const rc_buf *settings)
{
  rc_buf design = {0};
  rc_cli_design_csv(&design, d);
  const rc_io_file files[] = {{"design.csv", &design}, {"responses.csv", responses},
                              {"settings.txt", settings}, {"effects.csv", effects}};
  int rc = RC_EXIT_OK;
  for (size_t k = 0; k < (effects ? 4u : 3u) && rc == RC_EXIT_OK; ++k)
    if (rc_io_emit_in(od->tmp, files[k].name, files[k].text))
      rc = RC_EXIT_FAILURE;
  if (rc == RC_EXIT_OK)
    rc = rc_io_outdir_commit(od, "doe");
  rc_buf_free(&design);
  return rc;
}

/* Shard mode: only this slice's responses, for doe merge. */
static int doe_shard_output(const doe_opts *o, rc_io_outdir *od, const rc_design_info *di,
                            const rc_cli_model *m, const double *resp)
{
  rc_buf b = {0}, set = {0};
  csv_responses_header(&b);
  csv_responses(&b, di->d, resp, m->speeds, m->n_speeds, o->shard, o->n_shards);
  settings_line(&set, di, m, o->shard, o->n_shards);
  int rc;
  if (o->out_dir) {
    rc = doe_write_dir(od, di->d, &b, NULL, &set);
  } else {
    /* on stdout the slice ends with its settings line, for doe merge */
    rc_buf_printf(&b, "%s", set.data ? set.data : "");
    rc = rc_io_emit(&b, NULL) ? RC_EXIT_FAILURE : RC_EXIT_OK;
  }
  rc_buf_free(&set);
  rc_buf_free(&b);
  return rc;
}

/* The head of stdout, before the analyses: the runs and their responses. */
static void doe_emit_head(doe_texts *tx, const doe_show *show, const rc_design_info *di,
                          const rc_cli_model *m, const double *resp)
{
  tx->first_json = 1;
  rc_cli_effects_csv_header(&tx->effects);
  rc_cli_effects_csv_header(&tx->shown_effects);
  if (show->fmt == RC_FMT_TEXT) {
    rc_design_info_text(&tx->out, di);
    rc_cli_design_text_table(&tx->out, di->d, resp, m->speeds, m->n_speeds);
  } else if (show->fmt == RC_FMT_JSON) {
    rc_buf_printf(&tx->out, "{\"design\": ");
    rc_design_info_json(&tx->out, di);
    rc_buf_printf(&tx->out, ", \"conditions\": ");
    json_conditions(&tx->out, m);
    rc_buf_printf(&tx->out, ", \"runs\": ");
    json_runs_responses(&tx->out, di->d, resp, m->speeds, m->n_speeds);
    rc_buf_printf(&tx->out, ", \"analyses\": [");
  }
}

/* The whole study: analyse, then write -o DIR and stdout. */
static int doe_report(const doe_opts *o, rc_io_outdir *od, const rc_cli_model *m,
                      const rc_design_info *di, const double *resp, const doe_show *show,
                      double t_run)
{
  doe_texts tx = {0};
  rc_buf responses = {0}, settings = {0};
  doe_emit_head(&tx, show, di, m, resp);
  double t_analysis = rc_io_now();
  int rc = doe_analyse(o, m, di->d, resp, show, &tx);
  t_analysis = rc_io_now() - t_analysis;
  if (rc == RC_EXIT_OK && o->timing)
    doe_timing(o, di->d, m->n_speeds, t_run, tx.n_analyses, t_analysis);
  csv_responses_header(&responses);
  csv_responses(&responses, di->d, resp, m->speeds, m->n_speeds, 0, 1);
  settings_line(&settings, di, m, 0, 1);
  if (show->fmt == RC_FMT_JSON)
    rc_buf_printf(&tx.out, "]}\n");
  if (show->fmt == RC_FMT_CSV)
    rc_buf_printf(&tx.out, "%s\n%s", responses.data ? responses.data : "",
                  tx.shown_effects.data ? tx.shown_effects.data : "");
  if (rc == RC_EXIT_OK && o->out_dir)
    rc = doe_write_dir(od, di->d, &responses, &tx.effects, &settings);
  if (rc == RC_EXIT_OK)
    rc = rc_io_emit(&tx.out, NULL) ? RC_EXIT_FAILURE : RC_EXIT_OK;
  doe_texts_free(&tx);
  rc_buf_free(&responses);
  rc_buf_free(&settings);
  return rc;
}

static int doe_merge(int argc, char **argv);

int rc_cmd_doe(int argc, char **argv)
{
  if (argc > 1 && !strcmp(argv[1], "merge"))
    return doe_merge(argc - 1, argv + 1);
  if (argc > 1 && !strcmp(argv[1], "audit")) {
    char name[] = "doe audit";   /* argv[0] of the sub-command names it in messages */
    argv[1] = name;
    return rc_cmd_doe_audit(argc - 1, argv + 1);
  }
  doe_opts o;
  rc_cli_model m;
  doe_show show;
  int rc = doe_parse(argc, argv, &o, &m, &show);
  if (rc != RC_CLI_CONTINUE)
    return rc;
  rc_design_info di;
  if (rc_design_info_build(&o.design, &di)) {
    rc_design_info_free(&di);
    return RC_EXIT_USAGE;
  }
  rc_design_info_warn(&di, &o.design);
  rc_io_outdir od = {0};   /* -o DIR checked before the runs */
  rc = o.out_dir ? rc_io_outdir_open(&od, "doe", o.out_dir, o.force) : RC_EXIT_OK;
  double *resp = NULL, t_run = 0;
  if (rc == RC_EXIT_OK)
    rc = doe_run(&o, &m, di.d, &resp, &t_run);
  if (rc == RC_EXIT_OK)
    rc = o.n_shards > 1 ? doe_shard_output(&o, &od, &di, &m, resp)
                        : doe_report(&o, &od, &m, &di, resp, &show, t_run);
  rc_io_outdir_close(&od);
  free(resp);
  rc_design_info_free(&di);
  return rc;
}

/* ---------------------------------------------------------------- merge */

/* Settings without " shard=K/N"; K and N out (1/1 when absent). */
static int split_shard(const char *settings, char *base, size_t size, size_t *k, size_t *n)
{
  snprintf(base, size, "%s", settings);
  *k = *n = 1;
  char *sh = strstr(base, " shard=");
  if (!sh)
    return 0;
  unsigned long kk, nn;
  if (sscanf(sh, " shard=%lu/%lu", &kk, &nn) != 2)
    return -1;
  *k = kk;
  *n = nn;
  char *end = strchr(sh + 1, ' ');
  memmove(sh, end ? end : sh + strlen(sh), strlen(end ? end : sh + strlen(sh)) + 1);
  return 0;
}

static const char merge_usage[] =
    "Usage: ridecomfort doe merge [-o FILE] FILE...\n"
    "Join the responses.csv slices of 'ridecomfort doe --shard K/N' into the\n"
    "responses.csv of one run, refusing duplicate runs, missing runs and slices run\n"
    "with different settings. Each FILE's settings are read from settings.txt in\n"
    "its directory (as 'doe -o DIR' writes it), else from a '# ridecomfort doe' line\n"
    "in FILE (files of earlier versions, shards printed on stdout).\n\n"
    "  -o FILE    write the merged table to FILE and its settings to settings.txt in\n"
    "             FILE's directory (refused when that holds other settings), so that\n"
    "             analyze and doe merge read them back; on stdout only the table\n\n";

/* The merged table on stdout, or to OUT with its settings in settings.txt beside
 * it (doe -o's layout). A settings.txt there with other settings belongs to
 * another study: refused before anything is written. */
static int merge_write(const char *out, const char *header, const char **rows, size_t n,
                       const char *settings)
{
  rc_buf b = {0}, set = {0};
  rc_buf_printf(&b, "%s\n", header);
  for (size_t i = 0; i < n; ++i)
    rc_buf_printf(&b, "%s\n", rows[i]);
  rc_buf_printf(&set, "# %s\n", settings);
  int rc = RC_EXIT_OK;
  char *sp = NULL;
  if (out && strcmp(out, "-")) {
    sp = rc_settings_path(out);
    size_t length;
    char *old = sp ? rc_read_file(sp, &length) : NULL;
    const char *line = old ? rc_settings_find(old) : NULL;
    if (!sp) {
      rc_error("doe merge: out of memory");
      rc = RC_EXIT_FAILURE;
    } else if (!old && errno != ENOENT) {
      rc_error("%s: %s", sp, rc_io_strerror(errno));
      rc = RC_EXIT_USAGE;
    } else if (old && (!line || strcmp(line, settings))) {
      rc_error("%s: holds the settings of another study; write the merged file in "
               "another directory", sp);
      rc = RC_EXIT_USAGE;
    }
    free(old);
  }
  if (rc == RC_EXIT_OK && sp && rc_io_emit(&set, sp))
    rc = RC_EXIT_FAILURE;
  if (rc == RC_EXIT_OK && rc_io_emit(&b, out))
    rc = RC_EXIT_FAILURE;
  free(sp);
  rc_buf_free(&set);
  rc_buf_free(&b);
  return rc;
}

/* The study the slices make up: its settings (those of the first slice, without
 * shard=), its runs and speeds, and each (run, speed)'s row once found. */
typedef struct {
  const char *const *files;
  rc_numtable *t;               /* each file's table */
  char base[2048];              /* the first slice's settings without shard= */
  size_t n_shards, runs, n_speeds;
  double speeds[RC_MAX_SPEEDS];
  unsigned char *shard_seen;
  const char **slot;            /* raw line of (run, speed) */
  size_t *slot_file, *slot_line, *slot_row;
} merge_study;

static void merge_free(merge_study *s, size_t n_files)
{
  for (size_t f = 0; s->t && f < n_files; ++f)
    rc_numtable_free(&s->t[f]);
  free(s->t);
  free(s->shard_seen);
  free(s->slot);
  free(s->slot_file);
  free(s->slot_line);
  free(s->slot_row);
}

/* The study from the first slice's settings line: runs= and speeds=. */
static int merge_begin(merge_study *s, size_t n_shards)
{
  s->n_shards = n_shards;
  const char *rs = strstr(s->base, " runs=");
  const char *sp = strstr(s->base, " speeds=");
  unsigned long r;
  if (!rs || sscanf(rs, " runs=%lu", &r) != 1 || !sp || r == 0) {
    rc_error("%s: settings line without runs= and speeds=", s->files[0]);
    return RC_EXIT_USAGE;
  }
  s->runs = r;
  for (const char *p = sp + 8; *p && *p != ' ' && s->n_speeds < RC_MAX_SPEEDS;) {
    char *end;
    s->speeds[s->n_speeds++] = strtod(p, &end);
    p = *end == ',' ? end + 1 : end;
    if (end == p && *p != ',')
      break;
  }
  const size_t n = s->runs * s->n_speeds;
  s->shard_seen = calloc(n_shards, 1);
  s->slot = calloc(n, sizeof *s->slot);
  s->slot_file = calloc(n, sizeof *s->slot_file);
  s->slot_line = calloc(n, sizeof *s->slot_line);
  s->slot_row = calloc(n, sizeof *s->slot_row);
  if (!s->shard_seen || !s->slot || !s->slot_file || !s->slot_line || !s->slot_row) {
    rc_error("doe merge: out of memory");
    return RC_EXIT_FAILURE;
  }
  return RC_EXIT_OK;
}

/* Slice f's table and settings: the same study as the first, a shard not seen. */
static int merge_open(merge_study *s, size_t f)
{
  const char *path = s->files[f];
  rc_numtable *t = &s->t[f];
  if (rc_numtable_read(path, t) || rc_numtable_settings(path, t))
    return RC_EXIT_USAGE;
  if (!t->settings) {
    rc_error("%s: no settings: settings.txt is missing beside it (doe -o DIR writes it)", path);
    return RC_EXIT_USAGE;
  }
  char base[sizeof s->base];
  size_t k, n;
  if (split_shard(t->settings, f ? base : s->base, sizeof base, &k, &n)) {
    rc_error("%s: bad shard= in the settings line", path);
    return RC_EXIT_USAGE;
  }
  if (n < 1 || k < 1 || k > n) {
    rc_error("%s: shard=%zu/%zu in the settings line is not K/N with 1 <= K <= N", path, k, n);
    return RC_EXIT_USAGE;
  }
  if (f == 0) {
    const int rc = merge_begin(s, n);
    if (rc != RC_EXIT_OK)
      return rc;
  } else if (strcmp(base, s->base) || n != s->n_shards) {
    rc_error("%s: run with other settings than %s (mixed settings)", path, s->files[0]);
    return RC_EXIT_USAGE;
  } else if (strcmp(t->header_text, s->t[0].header_text)) {
    rc_error("%s:%zu: columns differ from %s", path, t->header_line, s->files[0]);
    return RC_EXIT_USAGE;
  }
  if (s->shard_seen[k - 1]++) {
    rc_error("%s: shard %zu/%zu given twice", path, k, s->n_shards);
    return RC_EXIT_USAGE;
  }
  return RC_EXIT_OK;
}

/* Slice f's rows into their (run, speed) slots: each in the study, none twice. */
static int merge_rows(merge_study *s, size_t f)
{
  const char *path = s->files[f];
  const rc_numtable *t = &s->t[f];
  int rcol = rc_numtable_column(t, "run"), scol = rc_numtable_column(t, "speed_kmh");
  if (rcol < 0 || scol < 0) {
    rc_error("%s:%zu: no run and speed_kmh columns", path, t->header_line);
    return RC_EXIT_USAGE;
  }
  for (size_t r = 0; r < t->n_rows; ++r) {
    double run = t->v[r * t->n_cols + (size_t)rcol];
    double sp = t->v[r * t->n_cols + (size_t)scol];
    size_t si = 0;
    while (si < s->n_speeds && s->speeds[si] != sp)
      ++si;
    if (!(run >= 1 && run <= (double)s->runs && run == floor(run)) || si == s->n_speeds) {
      rc_error("%s:%zu: run %g at %g km/h is not in the study (runs 1..%zu)", path, t->line[r],
               run, sp, s->runs);
      return RC_EXIT_USAGE;
    }
    size_t idx = ((size_t)run - 1) * s->n_speeds + si;
    if (s->slot[idx]) {
      rc_error("%s:%zu: run %g at %g km/h is also in %s:%zu (duplicate)", path, t->line[r], run,
               sp, s->files[s->slot_file[idx]], s->slot_line[idx]);
      return RC_EXIT_USAGE;
    }
    s->slot[idx] = t->raw[r];
    s->slot_file[idx] = f;
    s->slot_line[idx] = t->line[r];
    s->slot_row[idx] = r;
  }
  return RC_EXIT_OK;
}

/* Every (run, speed) found, or the first missing one named. */
static int merge_complete(const merge_study *s)
{
  for (size_t idx = 0; idx < s->runs * s->n_speeds; ++idx)
    if (!s->slot[idx]) {
      size_t missing = 0;
      for (size_t k = 0; k < s->n_shards; ++k)
        missing += !s->shard_seen[k];
      rc_error("doe merge: run %zu at %g km/h is missing (%zu of %zu shards given)",
               idx / s->n_speeds + 1, s->speeds[idx % s->n_speeds], s->n_shards - missing,
               s->n_shards);
      return RC_EXIT_USAGE;
    }
  return RC_EXIT_OK;
}

/* The value of `key=` in a settings line, up to the next " name=" (a spec may hold
 * blanks between generators): into buf, "" when absent. */
static const char *settings_value(const char *settings, const char *key, char *buf,
                                  size_t size)
{
  char pat[32];
  snprintf(pat, sizeof pat, " %s=", key);
  const char *p = strstr(settings, pat);
  buf[0] = '\0';
  if (!p)
    return buf;
  p += strlen(pat);
  const char *end = strstr(p, strcmp(key, "spec") ? " " : " order=");
  size_t n = end ? (size_t)(end - p) : strlen(p);
  snprintf(buf, size, "%.*s", (int)(n < size ? n : size - 1), p);
  return buf;
}

/* The design the settings describe, built again as doe built it (design.csv beside
 * the first slice for a design from a file), and checked against their design=. */
static rc_design *merge_design(const merge_study *s)
{
  char spec[1024], order[32], seed[32], hash[32], path[4096];
  settings_value(s->base, "spec", spec, sizeof spec);
  settings_value(s->base, "order", order, sizeof order);
  settings_value(s->base, "seed", seed, sizeof seed);
  settings_value(s->base, "design", hash, sizeof hash);
  rc_cli_design_opts o = {.order = strcmp(order, "file") ? order : NULL,
                          .seed = strtoul(seed, NULL, 10)};
  char *colon = strchr(spec, ':');
  if (colon) {
    *colon = '\0';
    o.factors = colon + 1;
    char *gens = strchr(colon + 1, ':');
    if (gens) {
      *gens = '\0';
      o.generators = gens + 1;
    }
  }
  o.kind = spec;
  if (!strcmp(spec, "file")) {
    char *sp = rc_settings_path(s->files[0]);   /* .../settings.txt */
    snprintf(path, sizeof path, "%.*sdesign.csv", sp ? (int)(strlen(sp) - 12) : 0, sp ? sp : "");
    free(sp);
    if (access(path, R_OK) != 0)
      return NULL;   /* not known here: each run's levels are checked against its others */
    o.kind = path;
  }
  rc_design_info di;
  rc_design *d = NULL;
  if (rc_design_info_build(&o, &di) == 0) {
    char mine[32];
    snprintf(mine, sizeof mine, "%016llx", (unsigned long long)design_hash(di.d));
    if (!strcmp(mine, hash))
      d = di.d, di.d = NULL;
  }
  rc_design_info_free(&di);
  return d;
}

/* Every row's coded levels: those of its run in the design (when known), and the
 * same at every speed. */
static int merge_levels(const merge_study *s, const rc_design *d)
{
  const rc_numtable *t0 = &s->t[0];
  int col[RC_N_FACTORS];
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    if ((col[f] = rc_numtable_column(t0, rc_factor_table[f].name)) < 0) {
      rc_error("%s:%zu: no %s column", s->files[0], t0->header_line, rc_factor_table[f].name);
      return RC_EXIT_USAGE;
    }
  for (size_t idx = 0; idx < s->runs * s->n_speeds; ++idx) {
    const size_t run = idx / s->n_speeds + 1, first = idx - idx % s->n_speeds;
    const rc_numtable *t = &s->t[s->slot_file[idx]], *tf = &s->t[s->slot_file[first]];
    const double *v = t->v + s->slot_row[idx] * t->n_cols;
    const double *vf = tf->v + s->slot_row[first] * tf->n_cols;
    double want[RC_N_FACTORS];
    size_t row = 0;
    while (d && row < d->n_runs && d->run[row] != run)
      ++row;
    if (d && row < d->n_runs)
      rc_design_factor_levels(d, row, want);
    for (size_t f = 0; f < RC_N_FACTORS; ++f) {
      const double x = v[col[f]], w = d && row < d->n_runs ? want[f] : vf[col[f]];
      if (x != w) {
        rc_error("%s:%zu: run %zu: %s is %g, %s %g", s->files[s->slot_file[idx]],
                 s->slot_line[idx], run, rc_factor_table[f].name, x,
                 d ? "the design has" : "its other rows have", w);
        return RC_EXIT_USAGE;
      }
    }
  }
  return RC_EXIT_OK;
}

static int doe_merge(int argc, char **argv)
{
  rc_merge_args a;
  int rc = rc_cli_merge_args(argc, argv, "doe merge", merge_usage, 0, &a);
  if (rc != RC_CLI_CONTINUE)
    return rc;
  merge_study s = {.files = a.files, .t = calloc(a.n_files, sizeof *s.t)};
  rc = s.t ? RC_EXIT_OK : RC_EXIT_USAGE;
  for (size_t f = 0; f < a.n_files && rc == RC_EXIT_OK; ++f) {
    rc = merge_open(&s, f);
    if (rc == RC_EXIT_OK)
      rc = merge_rows(&s, f);
  }
  if (rc == RC_EXIT_OK)
    rc = merge_complete(&s);
  if (rc == RC_EXIT_OK) {
    rc_design *d = merge_design(&s);
    rc = merge_levels(&s, d);
    rc_design_free(d);
  }
  if (rc == RC_EXIT_OK)
    rc = merge_write(a.out, s.t[0].header_text, s.slot, s.runs * s.n_speeds, s.base);
  merge_free(&s, a.n_files);
  return rc;
}
