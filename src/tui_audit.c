/* The audit key (issue 14): the fraction audit of `doe audit` (audit.h) for the
 * current design at the current conditions, in the background: the full 2^13
 * factorial runs on a thread of its own while the workbench goes on taking keys, the
 * status line shows its progress, and the manager's line for seat and rail comes up
 * when it is done (L keeps them whole). A again while it runs drops it. */
#include <config.h>

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audit.h"
#include "tui_app.h"

struct rc_tui_audit_job {
  pthread_t thread;
  volatile size_t done, total;   /* runs, from the study's progress */
  volatile bool finished;
  bool dropped;                  /* A again: the result is not wanted */
  rc_params params;
  rc_conditions cond;
  double range;
  rc_status status;
  char verdict[RC_TUI_N_RESP][512];
};

static void on_progress(void *ctx, size_t done, size_t total)
{
  struct rc_tui_audit_job *j = ctx;
  __atomic_store_n(&j->total, total, __ATOMIC_RELAXED);
  __atomic_store_n(&j->done, done, __ATOMIC_RELAXED);
}

/* The full factorial of the paper's 13 columns, then the audit of the 32 runs in it. */
static rc_status audit(struct rc_tui_audit_job *j)
{
  rc_design *frac = NULL, *full = NULL;
  double *resp = NULL, *y = NULL;
  rc_status st = rc_design_paper(&frac);
  rc_study s;
  rc_study_init(&s, &j->params, &j->cond.speed_kmh, 1);
  s.cond = j->cond;
  s.range = j->range;
  s.progress = on_progress;
  s.progress_ctx = j;
  size_t bad = 0;
  if (st == RC_OK)
    st = rc_audit_full_factorial(frac, &s, &full, &resp, &bad);
  if (st == RC_OK && !(y = malloc(full->n_runs * sizeof *y)))
    st = RC_ERR_NOMEM;
  static const int responses[RC_TUI_N_RESP] = {RC_RESP_SEAT, RC_RESP_RAIL};
  static const char *const names_resp[RC_TUI_N_RESP] = {"seat", "rail"};
  for (int r = 0; st == RC_OK && r < RC_TUI_N_RESP; ++r) {
    rc_audit_response(resp, full->n_runs, 1, 0, responses[r], y);
    rc_doe_options opt;
    rc_doe_options_default(&opt);
    rc_audit a;
    st = rc_audit_run(frac, y, &opt, &a);
    if (st == RC_OK)
      rc_audit_verdict(&a, frac, names_resp[r], j->cond.speed_kmh, j->verdict[r],
                       sizeof j->verdict[r]);
  }
  free(resp);
  free(y);
  rc_design_free(frac);
  rc_design_free(full);
  return st;
}

static void *run_audit(void *arg)
{
  struct rc_tui_audit_job *j = arg;
  j->status = audit(j);
  __atomic_store_n(&j->finished, true, __ATOMIC_RELEASE);
  return NULL;
}

static void end_job(app *a)
{
  pthread_join(a->audit_job->thread, NULL);
  free(a->audit_job);
  a->audit_job = NULL;
}

void rc_tui_audit_free(app *a)
{
  if (a->audit_job)
    end_job(a);
}

/* A: start the audit, or drop the one that runs. */
next_step rc_tui_act_audit(app *a)
{
  if (a->audit_job) {
    a->audit_job->dropped = true;
    rc_tui_tell(a, false, "audit dropped (it ends in the background)");
    return NEXT_REDRAW;
  }
  struct rc_tui_audit_job *j = a->audit_job = calloc(1, sizeof *j);
  if (!j) {
    rc_tui_tell(a, true, "out of memory");
    return NEXT_REDRAW;
  }
  j->params = a->st.now.params;
  j->cond = a->st.now.cond;
  j->range = a->st.range;
  if (pthread_create(&j->thread, NULL, run_audit, j) != 0) {
    free(j);
    a->audit_job = NULL;
    rc_tui_tell(a, true, "cannot start the audit's thread");
    return NEXT_REDRAW;
  }
  rc_tui_tell(a, false, "audit of the 32-run study against the full 8192 started; keys go on");
  return NEXT_REDRAW;
}

/* Called while waiting for a key: 1 when the status line has progress, 2 when it has
 * the verdict (for the message log), 0 for nothing new. */
int rc_tui_audit_poll(app *a)
{
  struct rc_tui_audit_job *j = a->audit_job;
  if (!j)
    return 0;
  if (!__atomic_load_n(&j->finished, __ATOMIC_ACQUIRE)) {
    const size_t done = __atomic_load_n(&j->done, __ATOMIC_RELAXED),
                 total = __atomic_load_n(&j->total, __ATOMIC_RELAXED);
    if (j->dropped)
      return 0;
    rc_tui_tell(a, false, "audit: full factorial %zu/%zu runs; A drops it", done, total ? total : 8192);
    return 1;
  }
  const bool dropped = j->dropped;
  if (!dropped && j->status != RC_OK)
    rc_tui_tell(a, true, "audit failed: %s", rc_strerror(j->status));
  else if (!dropped)
    rc_tui_tell(a, false, "%s; %s (L: whole)", j->verdict[RC_TUI_SEAT], j->verdict[RC_TUI_RAIL]);
  end_job(a);
  return dropped ? 0 : 2;
}
