/* The fraction audit (issue 14): how far a two-level fraction's main-effects analysis
 * (by default the paper's 32 runs) can be trusted, judged against the full 2^n
 * factorial over the same columns. Core library: no I/O.
 *
 * The full factorial's responses are in standard order: run r has column c at +1
 * when bit c of r is set (rc_design_full's order), so every run of the fraction is
 * one of them and nothing is evaluated twice. */
#ifndef RC_AUDIT_H
#define RC_AUDIT_H

#include <stddef.h>
#include <stdint.h>

#include "doe.h"

#define RC_AUDIT_MAX_COLS 16      /* 2^16 runs */
#define RC_AUDIT_TOP 5            /* interactions reported */
#define RC_AUDIT_MAX_CHAIN 16     /* alias partners kept for one interaction */
#define RC_AUDIT_MAX_BIAS 3       /* largest alias contributions kept for one main effect */

/* Effect of every term T (a bit mask over n columns) of a full 2^n factorial:
 * effect[T] = (2 / 2^n) sum_r y_r prod_{c in T} x_c(r), by the fast Walsh-Hadamard
 * transform (effect[0] = 2 x mean). RC_ERR_RANGE for n = 0 or n > RC_AUDIT_MAX_COLS. */
rc_status rc_audit_effects(size_t n, const double *y, double *effect);

typedef struct {
  uint64_t term;
  int sign;          /* relative to the interaction the chain is listed for */
} rc_audit_alias;

typedef struct {
  uint64_t term;                /* a two-factor interaction */
  double effect;                /* its effect in the full factorial */
  size_t n_partners;            /* other members of its alias chain in the fraction */
  rc_audit_alias partners[RC_AUDIT_MAX_CHAIN];
  size_t n_partners_total;      /* including those not kept */
  int main_col;                 /* a main effect in the chain (it biases it), else -1 */
  int main_sign;
} rc_audit_interaction;

typedef struct {
  uint64_t term;                /* an alias of the main effect (i * word) */
  double contribution;          /* sign(word) x its full-factorial effect */
} rc_audit_bias_term;

/* One analysis (the fraction, its fold-over, the full factorial) of one factor. */
typedef struct {
  double effect, t;
  int significant;
} rc_audit_est;

typedef struct {
  rc_audit_est full, frac, fold;
  /* frac.effect - full.effect as the sum of aliased terms (regular fractions):
   * the largest contributions, and their total */
  size_t n_bias;
  rc_audit_bias_term bias[RC_AUDIT_MAX_BIAS];
  double bias_total;
} rc_audit_factor;

typedef struct {
  size_t n_cols, frac_runs, full_runs;
  int regular;                  /* the fraction is a regular fraction: biases exact */
  rc_audit_factor factor[RC_AUDIT_MAX_COLS];
  double tau_frac, tau_fold;    /* Kendall tau-b of |effects| against the full factorial */
  size_t n_false, n_missed;     /* significant in the fraction only / important, missed */
  int top_frac, top_full;       /* columns of the largest |effect| */
  size_t n_top;
  rc_audit_interaction top[RC_AUDIT_TOP];
  uint64_t fold_cols;           /* the columns the fold-over reversed (all: a full fold-over) */
  size_t fold_runs;             /* 0 when it adds no run (a full factorial): fold = frac */
  int fold_changes;             /* the fold-over's significant set or top factor differs */
  int reliable;
} rc_audit;

/* A full factorial main effect counts as important when it is significant in the
 * full factorial and at least this share of the largest |main effect|. */
#define RC_AUDIT_IMPORTANT 0.1

/* Audit the fraction `frac` (columns -1/+1, any order of runs; every run must be a run
 * of the full factorial, i.e. all levels +-1) against y_full (2^n_cols responses in
 * standard order over frac's columns): the main-effects analysis of each (opt: alpha,
 * method) and of the full fold-over (frac with its mirror image), Kendall tau, the
 * largest two-factor interactions and their alias chains in the fraction, the alias
 * terms that bias each main effect, and the verdict:
 *   reliable = no factor significant in the fraction but not in the full factorial
 *   (or with the other sign), no important factor missed, the same largest factor.
 * RC_ERR_RANGE for a design outside these rules; RC_ERR_NOMEM; the fit's status. */
rc_status rc_audit_run(const rc_design *frac, const double *y_full, const rc_doe_options *opt,
                       rc_audit *out);

/* What an audit compares the fraction with: the full factorial over frac's columns
 * (*full, standard order) and its responses at every speed of s (*responses, malloc'd,
 * rc_study_at's layout; free it). The one place doe audit, the report and the
 * workbench build it. *bad_row as rc_study_run; on failure *full and *responses are
 * NULL. */
rc_status rc_audit_full_factorial(const rc_design *frac, const rc_study *s, rc_design **full,
                                  double **responses, size_t *bad_row);
/* y_full for rc_audit_run: response j at speed k of every run (rc_study_at). */
void rc_audit_response(const double *responses, size_t n_runs, size_t n_speeds, size_t k,
                       int j, double *y_full);

/* The manager's line, e.g. "the 32-run study is reliable for this car at 60 km/h
 * (seat), because ...". speed_kmh <= 0 leaves out the speed. As snprintf. */
size_t rc_audit_verdict(const rc_audit *a, const rc_design *frac, const char *response,
                        double speed_kmh, char *buf, size_t size);

#endif
