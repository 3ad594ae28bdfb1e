/* The report's computations and sections besides the DOE (cli_report.c): the levers
 * and their trade-offs (report_levers.c) and the comparison with the paper
 * (report_paper.c). They compute with the core and write into an rc_doc. */
#ifndef RC_REPORT_H
#define RC_REPORT_H

#include "cli_figure.h"
#include "report_doc.h"

#define RC_REPORT_MAX_SPEEDS 8

/* One evaluation of a design: the ride and the triangle against the limits. */
typedef struct {
  double seat, rail;        /* weighted r.m.s., m/s^2 */
  double tyre3;             /* worst 3-sigma dynamic/static tyre load */
  double travel_use[2];     /* worst 3-sigma travel over its limit, front and rear axle */
  double cushion_use;       /* 3-sigma cushion deflection over its limit */
  double sag;               /* static seat sag, m */
  unsigned exceeded;        /* rc_triangle's bits */
} rc_report_point;

/* Each factor moved alone by -range and +range (value = nominal (1 -+ range), the
 * DOE's step) from the vehicle, at every speed: the model run there, not the
 * DOE's fitted effects. */
typedef struct {
  size_t n_speeds;
  double speeds[RC_REPORT_MAX_SPEEDS];
  double range;
  rc_limits limits;
  rc_report_point nominal[RC_REPORT_MAX_SPEEDS];
  rc_report_point at[RC_N_FACTORS][2][RC_REPORT_MAX_SPEEDS];   /* [factor][0: -, 1: +][speed] */
  size_t order[RC_N_FACTORS];   /* strongest first: largest |change of seat at +range| */
} rc_report_levers;

/* Percent change of the seat a_w, factor f moved by +range (up 1) or -range (up 0). */
double rc_report_lever_change(const rc_report_levers *L, size_t f, int up, size_t v);

/* RC_OK, or the model's failure. */
rc_status rc_report_levers_run(rc_report_levers *L, const rc_params *vehicle,
                               const rc_conditions *c, const rc_limits *limits,
                               const double *speeds, size_t n, double range);

/* The executive summary's levers and trade-offs, with a recommendation each. */
void rc_report_levers_emit(rc_doc *doc, const rc_report_levers *L, size_t n_levers);

/* What the report's sections need to know of the run. */
typedef struct {
  const rc_cli_model *m;
  rc_fig_study *st;          /* the DOE at each speed, fitted as needed */
  const double *speeds;
  size_t n;
  const rc_report_levers *levers;
} rc_report_run;

/* "Comparison with the paper": its significant factors (text and Table 1) against
 * this vehicle's, and the differences the model explains. RC_OK or a failure. */
rc_status rc_report_paper_emit(rc_doc *doc, const rc_report_run *r);

/* "Where a_w comes from" (report_breakdown.c): the band, mode and wheel-input split of
 * the seat and rail a_w at each speed, and the paper's secondary-ride claim tested.
 * ev's grid cache is used. RC_OK or the model's failure. */
rc_status rc_report_breakdown_emit(rc_doc *doc, const rc_report_run *r, rc_eval *ev,
                                   const rc_modal *modal);

/* "Can the 32-run study be trusted?" (report_audit.c, issue 14 item 4): the audit of
 * `doe audit` (audit.h), the paper's 32 runs against the full 2^13 factorial around
 * `center`, for seat and rail at each speed. It runs on a thread of its own from
 * rc_report_audit_start (in the caller, when no thread can be made) until
 * rc_report_audit_wait; NULL when out of memory or n > RC_REPORT_MAX_SPEEDS. */
#define RC_REPORT_AUDIT_RESPONSES 2   /* seat, rail: doe audit's default */
typedef struct rc_report_audit rc_report_audit;
rc_report_audit *rc_report_audit_start(const rc_params *center, const rc_conditions *c,
                                       double range, const double *speeds, size_t n);
/* RC_OK, or the audit's failure: *failed_run is the full factorial's row that
 * failed, SIZE_MAX when the run was not the cause. */
rc_status rc_report_audit_wait(rc_report_audit *j, size_t *failed_run);
void rc_report_audit_free(rc_report_audit *j);   /* waits first; NULL: no-op */
/* How many (response, speed) audits there are; *reliable of them say reliable. */
size_t rc_report_audit_count(const rc_report_audit *j, size_t *reliable);
/* The section's text after its heading: what was audited, a table of verdicts with
 * Kendall tau and the factors the two disagree on, each verdict line
 * (rc_audit_verdict, as `doe audit` prints it) and a recommendation. */
void rc_report_audit_emit(rc_doc *doc, const rc_report_audit *j);

#endif
