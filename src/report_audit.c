/* The report's "Can the 32-run study be trusted?" (issue 14 item 4): the fraction
 * audit of `doe audit` (audit.h) at the report's speeds, for seat and rail, with
 * its verdicts and their reasons. The full 2^13 factorial (8192 runs a speed) runs
 * on a thread of its own, started before the report's DOE and joined before its
 * document is written: the report's figures are drawn by one gnuplot at a time,
 * which leaves a core to the audit. */
#include <config.h>

#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "audit.h"
#include "report.h"

static const int audited[RC_REPORT_AUDIT_RESPONSES] = {RC_RESP_SEAT, RC_RESP_RAIL};

struct rc_report_audit {
  pthread_t thread;
  int started;
  rc_params center;
  rc_conditions cond;
  double range;
  double speeds[RC_REPORT_MAX_SPEEDS];
  size_t n;
  rc_design *frac, *full;
  rc_status status;
  size_t failed_run;   /* the full factorial's row that failed; SIZE_MAX: none */
  rc_audit audit[RC_REPORT_AUDIT_RESPONSES][RC_REPORT_MAX_SPEEDS];
};

/* The full factorial over the fraction's columns at every speed (one modal form a
 * run, as doe), then rc_audit_run for each response at each speed. */
static rc_status audit_all(rc_report_audit *j)
{
  rc_status st = rc_design_paper(&j->frac);
  if (st != RC_OK)
    return st;
  rc_study s;
  rc_study_init(&s, &j->center, j->speeds, j->n);
  s.cond = j->cond;
  s.range = j->range;
  double *resp = NULL;
  st = rc_audit_full_factorial(j->frac, &s, &j->full, &resp, &j->failed_run);
  if (st != RC_OK)
    return st;
  j->failed_run = SIZE_MAX;   /* a failure after this is the analysis's */
  const size_t runs = j->full->n_runs;
  double *y = malloc(runs * sizeof *y);
  st = y ? RC_OK : RC_ERR_NOMEM;
  rc_doe_options opt;
  rc_doe_options_default(&opt);   /* doe audit's: alpha 0.05, least squares */
  for (size_t i = 0; i < RC_REPORT_AUDIT_RESPONSES && st == RC_OK; ++i)
    for (size_t k = 0; k < j->n && st == RC_OK; ++k) {
      rc_audit_response(resp, runs, j->n, k, audited[i], y);
      st = rc_audit_run(j->frac, y, &opt, &j->audit[i][k]);
    }
  free(resp);
  free(y);
  return st;
}

static void *audit_thread(void *arg)
{
  rc_report_audit *j = arg;
  j->status = audit_all(j);
  return NULL;
}

rc_report_audit *rc_report_audit_start(const rc_params *center, const rc_conditions *c,
                                       double range, const double *speeds, size_t n)
{
  rc_report_audit *j = calloc(1, sizeof *j);
  if (!j || n > RC_REPORT_MAX_SPEEDS) {
    free(j);
    return NULL;
  }
  j->center = *center;
  j->cond = *c;
  j->range = range;
  memcpy(j->speeds, speeds, n * sizeof *speeds);
  j->n = n;
  j->failed_run = SIZE_MAX;
  /* the stop signals stay with the main thread, which waits for gnuplot in ppoll
   * with them open (gnuplot.c): the audit's thread starts with them blocked */
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  sigaddset(&block, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  j->started = pthread_create(&j->thread, NULL, audit_thread, j) == 0;
  pthread_sigmask(SIG_SETMASK, &old, NULL);
  if (!j->started)   /* no thread to be had: the audit runs here, first */
    audit_thread(j);
  return j;
}

rc_status rc_report_audit_wait(rc_report_audit *j, size_t *failed_run)
{
  if (j->started) {
    pthread_join(j->thread, NULL);
    j->started = 0;
  }
  if (failed_run)
    *failed_run = j->failed_run;
  return j->status;
}

void rc_report_audit_free(rc_report_audit *j)
{
  if (!j)
    return;
  if (j->started)
    pthread_join(j->thread, NULL);
  rc_design_free(j->frac);
  rc_design_free(j->full);
  free(j);
}

/* The factors significant in the fraction only (which 0) or in the full factorial
 * only (which 1, with their share of the largest full-factorial effect). */
static void disagreeing(rc_buf *b, const rc_audit *a, const rc_design *d, int which)
{
  const double top = fabs(a->factor[a->top_full].full.effect);
  size_t listed = 0;
  for (size_t c = 0; c < a->n_cols; ++c) {
    const rc_audit_est *full = &a->factor[c].full, *frac = &a->factor[c].frac;
    if (which ? !(full->significant && !frac->significant)
              : !(frac->significant && !full->significant))
      continue;
    rc_buf_printf(b, "%s%s", listed++ ? ", " : "", d->name[c]);
    if (which && top > 0)
      rc_buf_printf(b, " %.0f %%", 100 * fabs(full->effect) / top);
  }
  if (!listed)
    rc_buf_puts(b, "none");
}

void rc_report_audit_emit(rc_doc *doc, const rc_report_audit *j)
{
  const rc_design *d = j->frac;
  const size_t full_runs = j->full->n_runs;
  rc_doc_para(doc, "The paper's %zu runs are 1/%zu of the full factorial of its %zu factors, "
              "and each main effect it estimates is aliased with interactions. Here the "
              "full %zu-run factorial was run around this vehicle (levels +-%g %%) at each "
              "speed and both were analysed as above (main effects, alpha 0.05), as "
              "`ridecomfort doe audit` does. The 32-run study is called reliable when no "
              "factor is significant in it but not in the full factorial (or with the "
              "other sign), it misses no factor the full factorial finds significant with "
              "at least %.0f %% of the largest effect, and both rank the same factor first.",
              d->n_runs, full_runs / d->n_runs, d->n_cols, full_runs, 100 * j->range,
              100 * RC_AUDIT_IMPORTANT);
  rc_doc_table(doc, "lrlrll", "response\tspeed (km/h)\tverdict\tKendall tau\tsignificant "
               "in the 32 runs only\tsignificant in the full factorial only (share of the "
               "largest)");
  rc_buf row;
  rc_buf_init(&row);
  for (size_t i = 0; i < RC_REPORT_AUDIT_RESPONSES; ++i)
    for (size_t k = 0; k < j->n; ++k) {
      const rc_audit *a = &j->audit[i][k];
      row.length = 0;
      rc_buf_printf(&row, "%s\t%g\t%s\t%.2f\t", rc_response_names[audited[i]], j->speeds[k],
                    a->reliable ? "reliable" : "**not reliable**", a->tau_frac);
      disagreeing(&row, a, d, 0);
      rc_buf_puts(&row, "\t");
      disagreeing(&row, a, d, 1);
      rc_doc_row(doc, "%s", row.failed ? "" : row.data);
    }
  rc_buf_free(&row);
  for (size_t i = 0; i < RC_REPORT_AUDIT_RESPONSES; ++i)
    for (size_t k = 0; k < j->n; ++k) {
      char line[2048];
      rc_audit_verdict(&j->audit[i][k], d, rc_response_names[audited[i]], j->speeds[k], line,
                       sizeof line);
      rc_doc_item(doc, "Verdict: %s.", line);
    }
  size_t reliable;
  const size_t all = rc_report_audit_count(j, &reliable);
  rc_doc_para(doc, "**Recommendation:** %s", reliable == all
              ? "the 32-run study can be used for this vehicle at these speeds."
              : reliable == 0
                    ? "do not rely on the 32-run study for this vehicle: run the full "
                      "factorial (`ridecomfort doe --design full`) or a sensitivity study."
                    : "use the 32-run study only where it is reliable above; elsewhere "
                      "confirm its findings with the full factorial (`ridecomfort doe "
                      "--design full`).");
}

size_t rc_report_audit_count(const rc_report_audit *j, size_t *reliable)
{
  size_t n = 0;
  for (size_t i = 0; i < RC_REPORT_AUDIT_RESPONSES; ++i)
    for (size_t k = 0; k < j->n; ++k)
      n += (size_t)j->audit[i][k].reliable;
  *reliable = n;
  return RC_REPORT_AUDIT_RESPONSES * j->n;
}
