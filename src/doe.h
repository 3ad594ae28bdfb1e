/* Design of experiments (spec section 7, the paper's section 3): two-level designs,
 * their alias structure, and the main-effects analysis the paper's statistics
 * package did. Part of the core library: no I/O, no globals.
 *
 * Levels are coded -1 / +1. A design is a flat row-major table, one run a row:
 * element (run r, column c) of an n_cols-column design at levels[r * n_cols + c].
 * Terms (main effects, interactions, defining words) are bit masks over the
 * design's columns: bit c set when column c takes part. */
#ifndef RC_DOE_H
#define RC_DOE_H

#include <stddef.h>
#include <stdint.h>

#include "buf.h"
#include "rc.h"
#include "response_table.h"

#define RC_DOE_MAX_COLS 64    /* a term is a 64-bit mask over columns */
#define RC_DOE_NAME_MAX 32

/* The paper's 2^(13-8) resolution IV design (spec 7): basic factors A..E are
 * k_t k_sf k_sr c_sf c_sr, the other eight are generated. */
#define RC_DOE_PAPER_GENERATORS \
  "k_e=ACE,c_e=BCE,k_d=ABC,c_d=CDE,l_d=ABCDE,d_d=ABE,l_e=ACD,d_e=ADE"
#define RC_DOE_PAPER_RUNS 32

/* ---------------------------------------------------------------- designs */

typedef struct {
  size_t n_runs, n_cols;
  double *levels;                  /* row-major, levels[r * n_cols + c] */
  size_t *run;                     /* run number of each row as printed (1-based) */
  size_t *std;                     /* standard-order number of each row, 1-based; 0 unknown */
  char (*name)[RC_DOE_NAME_MAX];   /* column names */
  rc_factor *factor;               /* column's model factor, RC_FACTOR_NONE when not one */
} rc_design;

/* Constructors come in two kinds, each in one style. Those that can fail only for
 * memory (alloc, copy) return the design or NULL, as gsl_matrix_alloc does. Those
 * that build a design from a specification (full, fractional, paper) can fail for
 * what they are given: they return an rc_status, write the design to *out (NULL on
 * failure) and, where a token can be at fault, name it in an rc_design_error. Every
 * design is released with rc_design_free. */

/* All levels -1, run[r] = r + 1, std unknown, names empty. n_cols <= RC_DOE_MAX_COLS. */
rc_design *rc_design_alloc(size_t n_runs, size_t n_cols);
void rc_design_free(rc_design *d);
rc_design *rc_design_copy(const rc_design *d);
/* Name column c (truncated to RC_DOE_NAME_MAX - 1), resolving it to a model factor. */
void rc_design_set_name(rc_design *d, size_t col, const char *name);
/* Column named `name`, or -1. */
int rc_design_column(const rc_design *d, const char *name);
/* The model's 13 coded levels of row r: a factor not in the design stays at 0
 * (its nominal). levels13[RC_N_FACTORS]. */
void rc_design_factor_levels(const rc_design *d, size_t r, double *levels13);

/* Where a design specification went wrong: err->name holds the offending token. */
typedef rc_parse_error rc_design_error;

/* Full factorial 2^n over the named columns, in standard (Yates) order: column 0
 * changes fastest. n <= 20. RC_ERR_DUPLICATE / RC_ERR_RANGE. */
rc_status rc_design_full(const char *const *names, size_t n, rc_design **out,
                         rc_design_error *err);

/* Regular fraction from generators "name=WORD,..." (commas or blanks between them).
 * The basic factors are the columns not generated, lettered A, B, ... in column
 * order, skipping I (the identity) as statistics packages do. WORD is letters of
 * basic factors ("ACE"), or names joined by '*' ("k_t*c_sf*c_sr"), either with an
 * optional leading '-'. Columns stay in `names` order; runs in standard order of
 * the basic factors. Errors: RC_ERR_SYNTAX, RC_ERR_UNKNOWN (a name or letter),
 * RC_ERR_DUPLICATE (a column generated twice), RC_ERR_RANGE (word of a generated
 * column, or more than 20 basic factors). */
rc_status rc_design_fractional(const char *const *names, size_t n, const char *generators,
                               rc_design **out, rc_design_error *err);

/* The paper's design (all 13 factors, RC_DOE_PAPER_GENERATORS), standard order. */
rc_status rc_design_paper(rc_design **out);
/* 1 when the rows of d are the runs of the paper's design, in any order
 * (and its columns are the 13 factors in any order). */
int rc_design_is_paper(const rc_design *d);
/* Standard-order number of each of Table 1's runs 1..32 (spec 7), index run - 1. */
extern const size_t rc_design_paper_order[RC_DOE_PAPER_RUNS];

typedef enum { RC_ORDER_STD, RC_ORDER_PAPER, RC_ORDER_RANDOM } rc_order;
/* Reorder the rows and renumber run[] 1..n in the new order. STD needs std[]
 * known, PAPER the paper's design (else RC_ERR_RANGE); RANDOM shuffles
 * reproducibly from `seed` with GSL's Mersenne Twister. */
rc_status rc_design_order(rc_design *d, rc_order order, unsigned long seed);

/* ----------------------------------------------------- design properties */

typedef struct {
  int balanced;            /* every column sums to zero */
  size_t unbalanced_col;   /* first column that does not, else SIZE_MAX */
  long col_sum;            /* its sum */
  int orthogonal;          /* every pair of columns has a zero dot product */
  size_t n_nonorth;        /* pairs that do not */
  size_t nonorth_a, nonorth_b;  /* the first such pair (a < b), else SIZE_MAX */
  long dot;                /* its dot product */
  /* A single entry whose sign change makes the table balanced and orthogonal
   * (a misprint, as in Table 1's run 13), else SIZE_MAX. */
  size_t suspect_row, suspect_col;
  int distinct;            /* no run repeated */
  size_t rank;             /* GF(2) rank of the columns modulo the constant */
  int regular;             /* a regular fraction: distinct runs, n_runs = 2^rank */
  size_t n_words;          /* words of the defining relation (besides I), 2^(n_cols-rank)-1 */
  int resolution;          /* length of its shortest word; 0 when there is none */
  size_t n_words4;         /* words of length 4 */
  size_t n_chains_2fi;     /* alias chains that hold a two-factor interaction */
  size_t n_2fi_aliased;    /* two-factor interactions aliased with another main/2FI term */
  size_t n_2fi_with_main;  /* two-factor interactions aliased with a main effect */
} rc_design_props;

rc_status rc_design_check(const rc_design *d, rc_design_props *props);

/* A word of the defining relation: the product of its columns is `sign` in every run. */
typedef struct {
  uint64_t cols;
  int sign;
} rc_word;

/* Words of exactly `length` columns, in lexicographic column order. Stores at most
 * `max` and returns how many there are (possibly more than max). */
size_t rc_design_words(const rc_design *d, size_t length, rc_word *words, size_t max);

/* The whole defining relation, enumerated from a basis of its words (the GF(2)
 * null space of the columns), so the cost is 2^(n_cols - rank), not 2^n_cols.
 * pattern[k], k = 0..n_cols (n_cols + 1 entries), gets the number of words of
 * length k (the word length pattern A_k); the first `max` words, by increasing
 * length and within a length in rc_design_words' order, go to `words` (may be
 * NULL). *n_words gets their number (rc_design_props.n_words). RC_ERR_RANGE when
 * there are more than 2^RC_DOE_RELATION_BITS - 1 words to enumerate (pattern and
 * words untouched); RC_ERR_NOMEM. */
#define RC_DOE_RELATION_BITS 20
rc_status rc_design_relation(const rc_design *d, size_t *pattern, rc_word *words, size_t max,
                             size_t *n_words);

/* Alias chains among main effects and two-factor interactions (full aliasing: equal
 * columns up to sign). Every one of the n_cols + n_cols(n_cols-1)/2 terms appears
 * once, grouped by chain; chains are numbered by their first term (main effects
 * first, then pairs (0,1), (0,2), ...), and `sign` is relative to that first term. */
typedef struct {
  uint64_t term;
  int sign;
  size_t chain;
} rc_alias;

size_t rc_design_n_terms2(size_t n_cols);   /* n + n(n-1)/2 */
rc_status rc_design_aliases(const rc_design *d, rc_alias *out, size_t *n_chains);

/* Term name into buf: "k_t", "k_t*c_sr", "k_t*k_sf*k_sr*k_d". Returns snprintf's count. */
int rc_design_term_name(const rc_design *d, uint64_t term, char *buf, size_t size);
/* The same name appended to a text (summaries, verdicts). */
void rc_design_term_put(rc_sink *s, const rc_design *d, uint64_t term);

/* ---------------------------------------------------------- running a study */

/* The responses of spec 7, in responses.csv's column order: weighted seat and
 * rail r.m.s., then the unweighted r.m.s. of the body and engine accelerations, then
 * the weighting-free road-holding and working-space outputs of issue 11. */
#define RC_RESPONSE_ENUM(id, name, unit, words, output) RC_RESP_##id,
typedef enum { RC_RESPONSE_TABLE(RC_RESPONSE_ENUM) RC_N_RESPONSES } rc_response;
#undef RC_RESPONSE_ENUM

extern const char *const rc_response_names[RC_N_RESPONSES];   /* "seat", ..., "mount_defl_3" */
extern const char *const rc_response_units[RC_N_RESPONSES];   /* the output's unit */
extern const char *const rc_response_words[RC_N_RESPONSES];   /* "seat", "seat rail", ... */
extern const rc_output rc_response_outputs[RC_N_RESPONSES];   /* the output of each */
int rc_response_lookup(const char *name);
/* The response out of an evaluation. */
double rc_response_of(const rc_result *r, rc_response k);

/* Called from one thread while a study runs: runs finished so far of `total`. */
typedef void (*rc_study_progress)(void *ctx, size_t done, size_t total);

typedef struct {
  const rc_params *base;       /* the vehicle the levels scale (spec 7) */
  double range;                /* coded level 1 = +range, RC_DOE_RANGE */
  rc_conditions cond;          /* road, weighting, band; speed taken from speeds[] */
  const double *speeds;        /* km/h */
  size_t n_speeds;
  size_t shard, n_shards;      /* run rows r with r % n_shards == shard; 0, 1 for all */
  int threads;                 /* OpenMP threads, 0 for the default */
  rc_study_progress progress;  /* may be NULL */
  void *progress_ctx;
} rc_study;

void rc_study_init(rc_study *s, const rc_params *base, const double *speeds, size_t n_speeds);

/* Evaluate every row of the design (in the shard) at every speed: one modal form a
 * run, reused across speeds. responses[(row * n_speeds + k) * RC_N_RESPONSES + j]
 * holds response j at speeds[k]; rows outside the shard are set to NAN. Runs in
 * parallel (one workspace a thread); results do not depend on the thread count.
 * RC_ERR_UNKNOWN when a column is not a model factor; RC_ERR_RANGE for bad
 * conditions, levels or shard; otherwise the first failing run's status, its row
 * in *failed_row (may be NULL). */
rc_status rc_study_run(const rc_design *d, const rc_study *s, double *responses,
                       size_t *failed_row);

/* The RC_N_RESPONSES responses of run (row) r at speeds[k] in rc_study_run's
 * responses: rc_study_at(y, n_speeds, r, k)[j] is response j. The one place that
 * knows the layout. */
static inline const double *rc_study_at(const double *responses, size_t n_speeds, size_t r,
                                        size_t k)
{
  return responses + (r * n_speeds + k) * RC_N_RESPONSES;
}

/* --------------------------------------------------------------- analysis */

typedef enum { RC_DOE_AUTO, RC_DOE_LEAST_SQUARES, RC_DOE_LENTH } rc_doe_method;

typedef struct {
  double alpha;            /* significance level, 0.05 */
  rc_doe_method method;    /* AUTO: least squares, Lenth when no error df is left */
  int interactions;        /* add the estimable two-factor interactions */
} rc_doe_options;

void rc_doe_options_default(rc_doe_options *o);

typedef struct {
  uint64_t term;           /* one column: main effect; two: interaction */
  int estimable;           /* 0: fully aliased with term `alias_of`, not in the model */
  size_t alias_of;
  double coef;             /* b_j of y = b0 + sum b_j x_j */
  double effect;           /* 2 b_j */
  double se;               /* standard error of b_j (Lenth: PSE / 2) */
  double t;                /* b_j / se */
  double p;                /* two-sided, Student's t with `df` */
  int significant;         /* |t| > t_crit */
} rc_doe_term;

typedef struct rc_doe_work rc_doe_work;

typedef struct {
  rc_doe_method method;    /* the method used */
  size_t n_runs;
  size_t n_terms;          /* entries of terms[]: main effects, then interactions tried */
  size_t n_model;          /* estimable terms: the model's columns besides the intercept */
  double df;               /* error df N - 1 - n_model (least squares) or m/3 (Lenth) */
  double alpha;
  double t_crit;           /* t(1 - alpha/2, df): the Pareto chart's reference line */
  double intercept;
  double rss, s;           /* residual sum of squares, root mean square error */
  double pse, me, sme;     /* Lenth (1989) on the model's effects; NAN if under 2 */
  double sme_t;            /* t(gamma, m/3) of the SME */
  double *level_mean;      /* mean response at -1 and +1 of column c: [2c], [2c+1] */
  size_t *level_n;         /* runs at each level, same layout */
  rc_doe_term *terms;
  rc_doe_work *work;       /* private */
} rc_doe_fit;

/* Workspace and results for designs of up to n_runs runs and n_cols columns. */
rc_doe_fit *rc_doe_fit_alloc(size_t n_runs, size_t n_cols);
void rc_doe_fit_free(rc_doe_fit *fit);

/* Fit y (one response per row of d) by least squares (LAPACK dgels) on the coded
 * columns, plus two-factor interactions on request; then t, p and the significant
 * set, or Lenth's PSE, ME and SME when the model leaves no error df or method is
 * LENTH. Needs gsl_set_error_handler_off() in the program (GSL's default handler
 * aborts). RC_ERR_RANGE for a size over the allocation, a level not -1/+1, a
 * non-finite y, or alpha outside (0, 1); RC_ERR_LAPACK. */
rc_status rc_doe_fit_compute(rc_doe_fit *fit, const rc_design *d, const double *y,
                             const rc_doe_options *opt);

/* Lenth's method on m contrasts (effects): PSE, ME = t(1-alpha/2, m/3) PSE and
 * SME = t(gamma, m/3) PSE, gamma = (1 + (1-alpha)^(1/m)) / 2. m >= 2; NAN otherwise.
 * `scratch` holds m doubles. */
void rc_doe_lenth(const double *effects, size_t m, double alpha, double *scratch,
                  double *pse, double *me, double *sme);

/* Index in fit->terms of the term, or -1. */
int rc_doe_fit_find(const rc_doe_fit *fit, uint64_t term);

/* One-paragraph summary in words and numbers, e.g.
 *   seat @ 60 km/h: significant (alpha 0.05, t crit 2.10): c_sr +0.042 (t 6.5), ...;
 *   raising c_sr 30 % raises seat r.m.s. by about 0.021 m/s^2
 * Effects are listed by decreasing |t|. speed_kmh <= 0 or NAN leaves out "@ speed";
 * range > 0 is the level step (0.3 = 30 %); unit may be NULL. Writes at most size
 * bytes, NUL-terminated, and returns the length it needed (as snprintf). */
size_t rc_doe_summary(const rc_doe_fit *fit, const rc_design *d, const char *response,
                      double speed_kmh, double range, const char *unit, char *buf,
                      size_t size);
/* The same listing at most max_listed effects, then "and N more" (for a screen). */
size_t rc_doe_summary_brief(const rc_doe_fit *fit, const rc_design *d, const char *response,
                            double speed_kmh, double range, const char *unit, size_t max_listed,
                            char *buf, size_t size);

#endif
