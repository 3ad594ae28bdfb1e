/* ridecomfort core library: the 13-DOF vehicle-seat-occupant model of the paper
 * (../shared/paper), with the conventions of ../shared/spec/MODEL.md.
 *
 * No printing, no exit, no globals. Errors are returned as rc_status; matrices are
 * flat, column-major (LAPACK's order), element (i, j) of an n-row matrix at [i + j*n]. */
#ifndef RC_H
#define RC_H

#include <complex.h>
/* C11's CMPLX, which glibc defines for GCC only (with a builtin): elsewhere (clang)
 * the same value through the layout C11 6.2.5p13 gives a complex (double[2]), so an
 * infinite or NaN part stays as it is, unlike x + I*y. */
#ifndef CMPLX
#define CMPLX(x, y) ((union { double complex z_; double re_im_[2]; }){.re_im_ = {(x), (y)}}.z_)
#endif
#include <stddef.h>

#include "param_table.h"
#include "weighting_table.h"

#define RC_PI 3.14159265358979323846

#ifndef CMPLX
/* C11's CMPLX, which some <complex.h> (clang with older glibc) lack: through a union,
 * which keeps inf and nan parts that x + I * y would mix (issue 10). */
static inline double complex rc_cmplx(double re, double im)
{
  union {
    double complex z;
    double part[2];
  } u = {.part = {re, im}};
  return u.z;
}
#define CMPLX(x, y) rc_cmplx((x), (y))
#endif

/* ---------------------------------------------------------------- errors */

typedef enum {
  RC_OK = 0,
  RC_ERR_NOMEM,
  RC_ERR_SYNTAX,      /* malformed line */
  RC_ERR_UNKNOWN,     /* unknown parameter or factor name */
  RC_ERR_DUPLICATE,   /* name given twice in one file */
  RC_ERR_NUMBER,      /* malformed number */
  RC_ERR_NONFINITE,   /* inf or nan */
  RC_ERR_BOUND,       /* value outside its bound */
  RC_ERR_RANGE,       /* an argument outside its domain (speed <= 0, band, level) */
  RC_ERR_LAPACK,      /* a LAPACK routine failed (singular, no convergence) */
  RC_ERR_EIGEN,       /* eigen-decomposition failed or gave non-finite modes */
  RC_ERR_SOLVE,       /* a linear solve failed (singular or non-finite) */
  RC_ERR_GRID,        /* the frequency integral is not finite */
  RC_ERR_TEXT,        /* a name with a control character or invalid UTF-8 */
  RC_ERR_LENGTH,      /* a name longer than RC_NAME_MAX bytes, or empty */
  RC_ERR_QUOTE,       /* a quoted name not closed, text after it, or a bad escape */
  RC_WARN_TYPICAL,    /* not an error: a value outside the typical range, used */
} rc_status;

const char *rc_strerror(rc_status status);

/* --------------------------------------------------------------- parameters */

enum { RC_BOUND_POSITIVE, RC_BOUND_NONNEG, RC_BOUND_ANY };

#define RC_FACTOR_ENUM(id, name, desc) RC_FACTOR_##id,
typedef enum { RC_FACTOR_TABLE(RC_FACTOR_ENUM) RC_N_FACTORS, RC_FACTOR_NONE = -1 } rc_factor;
#undef RC_FACTOR_ENUM

#define RC_PARAM_FIELD(name, unit, bound, factor, nominal, desc) double name;
typedef struct { RC_PARAM_TABLE(RC_PARAM_FIELD) } rc_params;
#undef RC_PARAM_FIELD

#define RC_PARAM_INDEX(name, unit, bound, factor, nominal, desc) RC_P_##name,
enum { RC_PARAM_TABLE(RC_PARAM_INDEX) RC_N_PARAMS };
#undef RC_PARAM_INDEX

typedef struct {
  const char *name;
  const char *unit;
  int bound;           /* RC_BOUND_* */
  rc_factor factor;    /* DOE group or RC_FACTOR_NONE */
  double nominal;
  const char *description;
  size_t offset;       /* offsetof(rc_params, name) */
} rc_param_info;

extern const rc_param_info rc_param_table[RC_N_PARAMS];

/* Physical ranges of RC_PARAM_RANGES, by parameter index. */
typedef struct {
  const char *name;
  double hard_min, hard_max;        /* refused outside (inclusive bounds) */
  double typical_min, typical_max;  /* warned outside */
} rc_param_range;

extern const rc_param_range rc_param_ranges[RC_N_PARAMS];

void rc_params_default(rc_params *p);
double *rc_params_at(rc_params *p, size_t index);
double rc_params_get(const rc_params *p, size_t index);
/* Index of a parameter name, or -1. */
int rc_params_lookup(const char *name);
/* RC_OK; RC_WARN_TYPICAL (usable, outside the typical range for road vehicles: warn);
 * RC_ERR_NONFINITE or RC_ERR_BOUND (outside its sign bound or hard range: refuse). */
rc_status rc_params_check_value(size_t index, double value);
/* First parameter failing its bound or hard range, in *bad_index; RC_OK when all pass
 * (typical-range warnings are not failures). */
rc_status rc_params_validate(const rc_params *p, size_t *bad_index);

/* Parse a `name = value` parameter file held in memory and apply it on top of *p.
 * On error *p is untouched and err says where. */
typedef struct {
  rc_status status;
  size_t line;          /* 1-based, 0 when not about a line */
  char name[64];        /* the parameter concerned, "" if none */
} rc_parse_error;

rc_status rc_params_parse(const char *text, size_t length, rc_params *p, rc_parse_error *err);
/* Parse one number in the C locale, whole string; RC_ERR_NUMBER / RC_ERR_NONFINITE. */
rc_status rc_parse_double(const char *text, double *value);

/* ----------------------------------------------------------- DOE factors */

typedef struct {
  const char *name;         /* "k_t" */
  const char *description;
} rc_factor_info;

extern const rc_factor_info rc_factor_table[RC_N_FACTORS];

int rc_factor_lookup(const char *name);
/* value = nominal * (1 + range * x) for every parameter of the factor's group
 * (spec 7), taking the nominal from `base` and writing only that group into *out
 * (which may be base). x in [-1, 1], else RC_ERR_RANGE. */
rc_status rc_factor_apply(const rc_params *base, rc_factor factor, double x, double range,
                          rc_params *out);
/* All 13 levels at once; levels[RC_N_FACTORS]. */
rc_status rc_factor_apply_all(const rc_params *base, const double *levels, double range,
                              rc_params *out);
/* Coded level of a factor in `p` relative to `base` (the mean over its group). */
double rc_factor_level(const rc_params *base, const rc_params *p, rc_factor factor,
                       double range);

#define RC_DOE_RANGE 0.3

/* ----------------------------------------------------------------- model */

#define RC_NDOF 13
#define RC_NIN 4
#define RC_NSTATE (2 * RC_NDOF)

/* DOF order of spec section 1: the row order of every matrix. */
enum {
  RC_Z_U1, RC_Z_U2, RC_Z_U3, RC_Z_U4,
  RC_Z_B, RC_ALPHA_B, RC_THETA_B,
  RC_Z_E, RC_ALPHA_E, RC_THETA_E,
  RC_Z_D, RC_Z_H1, RC_Z_H2
};

extern const char *const rc_dof_names[RC_NDOF];
/* The wheels in road-input order (z_r1..z_r4): "front left", "rear left", ... */
extern const char *const rc_wheel_names[RC_NIN];

/* M z'' + C z' + K z = C_t z_r' + K_t z_r (eq. 8, spec 3). Column-major. */
typedef struct {
  double M[RC_NDOF * RC_NDOF];
  double C[RC_NDOF * RC_NDOF];
  double K[RC_NDOF * RC_NDOF];
  double Ct[RC_NDOF * RC_NIN];
  double Kt[RC_NDOF * RC_NIN];
} rc_matrices;

void rc_model_matrices(const rc_params *p, rc_matrices *m);
/* The seat without its occupant (the seat mass stays): the occupant branches tied to
 * ground instead of z_d, leaving z_h1, z_h2 as decoupled oscillators never excited. */
void rc_model_unload_occupant(rc_matrices *m);

/* Frequency response H(f) = (-w^2 M + j w C + K)^-1 (j w C_t + K_t), 13x4 column-major,
 * by a direct complex solve (LAPACK zgesv). The reference the fast path is tested against. */
rc_status rc_frf_direct(const rc_matrices *m, double f_hz, double complex *H);

/* ---------------------------------------------------------------- outputs */

/* What an output measures, which fixes its unit, how its PSD is formed and whether a
 * frequency weighting means anything for it. */
typedef enum {
  RC_KIND_ACCELERATION,   /* second derivative of a DOF combination, m/s^2 or rad/s^2 */
  RC_KIND_DISPLACEMENT,   /* a deflection (DOFs and road inputs), m */
  RC_KIND_FORCE,          /* (k + c d/dt) of a deflection, N */
  RC_KIND_RATIO,          /* a force over the static wheel load, dimensionless */
  RC_N_KINDS
} rc_output_kind;

extern const char *const rc_output_kind_names[RC_N_KINDS];   /* "acceleration", ... */

/* The output table, the single source of truth for the outputs (spec 4, issue 11):
 * RC_OUTPUT(id, name, unit, kind, description). Adding an output is one row here and
 * one case in rc_output_map_of (model.c); a row in response_table.h makes it a DOE
 * response. */
#define RC_OUTPUT_TABLE(X) \
  X(SEAT,    "seat",    "m/s^2",   RC_KIND_ACCELERATION, "seat") \
  X(RAIL,    "rail",    "m/s^2",   RC_KIND_ACCELERATION, "seat rail") \
  X(Z_B,     "z_b",     "m/s^2",   RC_KIND_ACCELERATION, "body vertical") \
  X(ALPHA_B, "alpha_b", "rad/s^2", RC_KIND_ACCELERATION, "body roll") \
  X(THETA_B, "theta_b", "rad/s^2", RC_KIND_ACCELERATION, "body pitch") \
  X(Z_E,     "z_e",     "m/s^2",   RC_KIND_ACCELERATION, "engine vertical") \
  X(ALPHA_E, "alpha_e", "rad/s^2", RC_KIND_ACCELERATION, "engine roll") \
  X(THETA_E, "theta_e", "rad/s^2", RC_KIND_ACCELERATION, "engine pitch") \
  X(MOUNT_1, "mount_1", "m/s^2",   RC_KIND_ACCELERATION, "front left top mount z_s1") \
  X(MOUNT_2, "mount_2", "m/s^2",   RC_KIND_ACCELERATION, "rear left top mount z_s2") \
  X(MOUNT_3, "mount_3", "m/s^2",   RC_KIND_ACCELERATION, "front right top mount z_s3") \
  X(MOUNT_4, "mount_4", "m/s^2",   RC_KIND_ACCELERATION, "rear right top mount z_s4") \
  X(TYRE_LOAD_1, "tyre_load_1", "N", RC_KIND_FORCE, "dynamic tyre load, front left") \
  X(TYRE_LOAD_2, "tyre_load_2", "N", RC_KIND_FORCE, "dynamic tyre load, rear left") \
  X(TYRE_LOAD_3, "tyre_load_3", "N", RC_KIND_FORCE, "dynamic tyre load, front right") \
  X(TYRE_LOAD_4, "tyre_load_4", "N", RC_KIND_FORCE, "dynamic tyre load, rear right") \
  X(TYRE_LOAD_RATIO_1, "tyre_load_ratio_1", "1", RC_KIND_RATIO, "dynamic over static tyre load, front left") \
  X(TYRE_LOAD_RATIO_2, "tyre_load_ratio_2", "1", RC_KIND_RATIO, "dynamic over static tyre load, rear left") \
  X(TYRE_LOAD_RATIO_3, "tyre_load_ratio_3", "1", RC_KIND_RATIO, "dynamic over static tyre load, front right") \
  X(TYRE_LOAD_RATIO_4, "tyre_load_ratio_4", "1", RC_KIND_RATIO, "dynamic over static tyre load, rear right") \
  X(TRAVEL_1, "travel_1", "m", RC_KIND_DISPLACEMENT, "suspension travel z_s1 - z_u1, front left") \
  X(TRAVEL_2, "travel_2", "m", RC_KIND_DISPLACEMENT, "suspension travel z_s2 - z_u2, rear left") \
  X(TRAVEL_3, "travel_3", "m", RC_KIND_DISPLACEMENT, "suspension travel z_s3 - z_u3, front right") \
  X(TRAVEL_4, "travel_4", "m", RC_KIND_DISPLACEMENT, "suspension travel z_s4 - z_u4, rear right") \
  X(CUSHION,  "cushion",  "m", RC_KIND_DISPLACEMENT, "seat cushion deflection z_d - z_f") \
  X(MOUNT_DEFL_1, "mount_defl_1", "m", RC_KIND_DISPLACEMENT, "engine mount 1 deflection (eq. 3)") \
  X(MOUNT_DEFL_2, "mount_defl_2", "m", RC_KIND_DISPLACEMENT, "engine mount 2 deflection (eq. 3)") \
  X(MOUNT_DEFL_3, "mount_defl_3", "m", RC_KIND_DISPLACEMENT, "engine mount 3 deflection (eq. 3)")

#define RC_OUTPUT_ENUM(id, name, unit, kind, desc) RC_OUT_##id,
typedef enum { RC_OUTPUT_TABLE(RC_OUTPUT_ENUM) RC_N_OUTPUTS } rc_output;
#undef RC_OUTPUT_ENUM

/* The twelve acceleration outputs come first (the 4-poster rig and calibration). */
#define RC_N_ACC_OUTPUTS (RC_OUT_MOUNT_4 + 1)

extern const char *const rc_output_names[RC_N_OUTPUTS];   /* "seat", ..., "mount_defl_3" */
extern const char *const rc_output_units[RC_N_OUTPUTS];   /* "m/s^2", "rad/s^2", "m", "N", "1" */
extern const char *const rc_output_descriptions[RC_N_OUTPUTS];
extern const rc_output_kind rc_output_kinds[RC_N_OUTPUTS];
int rc_output_lookup(const char *name);
/* "seat rail z_b ... mount_defl_3": every output name, space separated. */
const char *rc_output_list(void);

/* An output as the model forms it: y = g (dof . z + road . z_r), with g = k + c d/dt
 * (k = 1, c = 0 but for tyre loads), differentiated twice for an acceleration. */
typedef struct {
  double dof[RC_NDOF];
  double road[RC_NIN];
  double k, c;
} rc_output_map;

/* The map of an output; a tyre-load ratio divides by the static wheel load
 * (rc_static_compute). RC_ERR_LAPACK when the static solve fails. */
rc_status rc_output_map_of(const rc_params *p, rc_output out, rc_output_map *map);
/* The output's combination of DOFs, row[RC_NDOF] (map.dof). */
void rc_output_row(const rc_params *p, rc_output out, double *row);
/* The output's row (1x4) at f from the direct H(f) of rc_frf_direct (13x4): the
 * reference the modal path is tested against. An acceleration's row is the
 * displacement row, as for rc_modal_frf. */
void rc_output_frf_of(const rc_output_map *map, const double complex *H, double f_hz,
                      double complex *h);

/* ------------------------------------------------------- static equilibrium */

#define RC_GRAVITY 9.80665   /* m/s^2, standard gravity */

/* K x = f_g (issue 11): the car at rest on level ground under its own weight.
 * Compressions are positive; a wheel load is the tyre's upward force on the wheel. */
typedef struct {
  double x[RC_NDOF];          /* static displacement from the unloaded springs, m or rad */
  double wheel_load[RC_NIN];  /* N */
  double tyre_defl[RC_NIN];   /* tyre compression, m */
  double susp_defl[RC_NIN];   /* suspension compression, -(z_s - z_u), m */
  double seat_sag;            /* cushion compression under seat and occupant, m */
  double mount_defl[3];       /* engine mount compressions, m */
  double weight;              /* total weight, N */
  double front_share;         /* share of the weight on the front axle, 0..1 */
  double left_share;          /* share on the left wheels */
} rc_static;

/* LAPACK dposv (K is positive definite); RC_ERR_LAPACK when it is not. */
rc_status rc_static_compute(const rc_params *p, rc_static *st);
/* P(dynamic load > static load) for a Gaussian dynamic load of r.m.s. `ratio_rms` times
 * the static load: the Gaussian lift-off probability Q(1 / ratio_rms). */
double rc_liftoff_probability(double ratio_rms);

/* ------------------------------------------------------------ modal form */

/* The state-space form of spec 8, x = (z, z' - M^-1 C_t z_r), x' = A x + B z_r,
 * diagonalised once: A = V diag(lambda) V^-1. Speed, road and weighting change only
 * the input spectrum, so one rc_modal serves every condition. */
typedef struct rc_modal rc_modal;

rc_modal *rc_modal_alloc(void);
void rc_modal_free(rc_modal *modal);
rc_status rc_modal_compute(const rc_params *p, rc_modal *modal);
/* The output's row (1x4) at f, from the modal sum: for an acceleration the row of its
 * displacement (multiply by -(2 pi f)^2), for the other kinds the output itself,
 * road input and tyre gain k + j w c included. */
void rc_modal_frf(const rc_modal *modal, rc_output out, double f_hz, double complex *h);
/* State matrices of spec 8, A (26x26) and B (26x4), column-major. */
void rc_modal_state_space(const rc_matrices *m, double *A, double *B);

typedef struct {
  double freq_hz;        /* damped natural frequency, Im(lambda)/2pi; 0 if overdamped */
  double natural_hz;     /* |lambda| / 2 pi */
  double damping_ratio;  /* -Re(lambda)/|lambda| */
  int dominant_dof;      /* DOF with the largest kinetic energy share */
  double energy_share;   /* that share, 0..1 */
} rc_mode;

/* The 13 modes, sorted by natural frequency. */
void rc_modal_modes(const rc_modal *modal, rc_mode *modes);

/* ------------------------------------------------------------------- road */

#define RC_ROAD_N0 0.1     /* reference spatial frequency, cycle/m */

/* ISO 8608 class geometric mean G_d(n0) in m^3 (per cycle/m): 16e-6 * 4^k, A..H. */
double rc_road_class_gd0(char road_class);
/* Class letter whose geometric mean is gd0, or 0. */
char rc_road_class_of(double gd0);
/* Class letter whose range holds gd0 (a factor 2 either side of its geometric mean,
 * lower bound included; A and H are open-ended, ISO 8608), or 0 for gd0 <= 0,
 * infinite or NaN. */
char rc_road_class_range(double gd0);

/* Left-right coherence: eq. (14) of the paper, or a constant (issue 11). */
typedef enum { RC_COHERENCE_PAPER = 0, RC_COHERENCE_CONSTANT } rc_coherence_model;

typedef struct {
  double speed_kmh;
  double gd0;         /* G_d(n0), m^3 per cycle/m */
  double waviness;    /* w, 2 by default */
  double wheelbase;   /* L = l_1 + l_2, m */
  rc_coherence_model coherence_model;   /* zero (the paper's) unless set */
  double coherence;   /* the constant, 0..1, for RC_COHERENCE_CONSTANT */
} rc_road;

/* One-sided temporal displacement PSD at one wheel, m^2/Hz (spec 5). */
double rc_road_psd(const rc_road *road, double f_hz);
/* Coherence between left and right tracks, eq. (14). */
double rc_road_coherence(double f_hz);
/* The coherence the road uses at f: eq. (14) or its constant. */
double rc_road_coherence_of(const rc_road *road, double f_hz);
/* Response PSD of an output with wheel-input row h (1x4), spec 5, two-track form. */
double rc_road_response_psd(const rc_road *road, const double complex *h, double f_hz);

/* -------------------------------------------------------------- weighting */

#define RC_WEIGHTING_ENUM(id, name, label, markup) RC_WEIGHT_##id,
typedef enum { RC_WEIGHTING_TABLE(RC_WEIGHTING_ENUM) RC_N_WEIGHTINGS } rc_weighting;
#undef RC_WEIGHTING_ENUM

extern const char *const rc_weighting_names[RC_N_WEIGHTINGS];   /* "wb", "wk", "wd", "none" */
extern const char *const rc_weighting_labels[RC_N_WEIGHTINGS];  /* "Wb", ..., "none" */
extern const char *const rc_weighting_markups[RC_N_WEIGHTINGS]; /* "W_b", ..., "unweighted" */
int rc_weighting_lookup(const char *name);
/* Complex W(j 2 pi f) of ISO 2631 / ISO 8041 (spec 6); 1 for none. */
double complex rc_weighting_response(rc_weighting w, double f_hz);
double rc_weighting_magnitude(rc_weighting w, double f_hz);
/* |We(j 2 pi f)|: ISO 2631-1's weighting for rotational vibration at the seat (ISO 8041
 * Table 3: band limits 0.4 and 100 Hz, a-v transition f3 = f4 = 1 Hz, Q4 = 0.63, no
 * upward step, K = 1), in rad/s^2 per rad/s^2. Not a --weighting choice: Wb, Wk and Wd
 * are for translation, We for roll and pitch. */
double rc_weighting_rotational_magnitude(double f_hz);

/* ISO 2631-1 Annex C comfort reactions; bands overlap, so a value may fall in several. */
#define RC_COMFORT_COUNT(words, lower, upper) +1
#define RC_N_COMFORT (0 RC_COMFORT_TABLE(RC_COMFORT_COUNT))
extern const char *const rc_comfort_names[RC_N_COMFORT];
extern const double rc_comfort_lower[RC_N_COMFORT];
extern const double rc_comfort_upper[RC_N_COMFORT];
/* Bit k set when value is inside band k. */
unsigned rc_comfort_bands(double a_rms);

/* --------------------------------------------------------------- evaluate */

typedef struct {
  double speed_kmh;
  double gd0;              /* m^3 per cycle/m */
  double waviness;
  rc_weighting weighting;  /* for seat and rail */
  double f1, f2;           /* band, Hz */
  rc_coherence_model coherence_model;   /* RC_COHERENCE_PAPER (eq. 14) by default */
  double coherence;        /* the constant, 0..1, for RC_COHERENCE_CONSTANT */
} rc_conditions;

/* The roughness G_d(n0) the model takes, m^3 per cycle/m: from far below class A's
 * geometric mean (16e-6) to about four times class H's (0.262), the roughest road
 * ISO 8608 classifies. Beyond, a ride model's numbers describe no road (and near
 * 1e300 they overflow). */
#define RC_GD0_MIN 1e-9
#define RC_GD0_MAX 1.0

void rc_conditions_default(rc_conditions *c);   /* 60 km/h, class B, w 2, Wb, 0.5-80 Hz */
/* RC_ERR_RANGE unless speed, G_d(n0) (RC_GD0_MIN..RC_GD0_MAX), waviness, weighting,
 * band and coherence are each in the model's range. */
rc_status rc_conditions_check(const rc_conditions *c);
/* What rc_conditions_check refuses, in words ("the speed must be 1 to 1000 km/h"):
 * the first condition out of its range, or NULL when all are in range. */
const char *rc_conditions_problem(const rc_conditions *c);

typedef struct {
  double seat_rms;                      /* weighted, m/s^2 */
  double rail_rms;                      /* weighted, m/s^2 */
  double unweighted[RC_N_OUTPUTS];      /* weighting-free r.m.s., in each output's unit */
  /* Estimated relative error of the worst r.m.s. above (embedded Gauss-Kronrod
   * estimates of adaptive panels), and whether it met the goal, 1e-6 (spec 6). An
   * output below 1e-5 of the largest of its kind (a roll that symmetry cancels) is
   * measured against that floor, not its own size. An unconverged result is the
   * best of the bounded effort: say so with the estimate. */
  double error_estimate;
  int converged;
} rc_result;

/* Workspace for evaluation: the quadrature panels of the last four sets of conditions
 * (band, weighting, speed, waviness, wheelbase), and the halves adaptive refinement
 * made of them, with everything on them that does not depend on the vehicle, kept
 * for the next vehicle. Results do not depend on what the workspace evaluated
 * before. It allocates only when a grid grows past any before. One a thread. */
typedef struct rc_eval rc_eval;
rc_eval *rc_eval_alloc(void);
void rc_eval_free(rc_eval *ev);
/* Multiply the grid density by `factor` (1..64), for convergence checks. */
void rc_eval_set_refinement(rc_eval *ev, unsigned factor);

/* r.m.s. of every output (eq. 17) from an already computed modal form. */
rc_status rc_eval_modal(rc_eval *ev, const rc_modal *modal, const rc_conditions *c,
                        rc_result *r);
/* rc_modal_compute + rc_eval_modal. */
rc_status rc_eval_run(rc_eval *ev, rc_modal *modal, const rc_params *p,
                      const rc_conditions *c, rc_result *r);

/* Quadrature grid of the current band: nodes (Hz) and weights (Hz) such that
 * integral g(f) df ~ sum w_i g(f_i). Valid after an evaluation. */
size_t rc_eval_grid(const rc_eval *ev, const double **freq_hz, const double **weight_hz);

/* One-sided PSD of one output at f, unweighted, in its unit squared per Hz:
 * (m/s^2)^2/Hz or (rad/s^2)^2/Hz for accelerations, m^2/Hz, N^2/Hz, 1/Hz. */
double rc_eval_psd(const rc_modal *modal, const rc_conditions *c, rc_output out, double f_hz);
/* The static equilibrium the modal form was computed with. */
const rc_static *rc_modal_static(const rc_modal *modal);

/* ------------------------------------------------------------------ limits */

/* Working-space and road-holding limits a parameter file may state (issue 11), with
 * typical defaults (sources in ridecomfort-params(5)).
 * RC_LIMIT(name, unit, default, description) */
#define RC_LIMIT_TABLE(X) \
  X(limit_travel_front, "m", 0.080, "suspension travel limit, front axle (3-sigma)") \
  X(limit_travel_rear,  "m", 0.090, "suspension travel limit, rear axle (3-sigma)") \
  X(limit_cushion,      "m", 0.040, "seat cushion travel limit (3-sigma)") \
  X(limit_sag,          "m", 0.050, "static seat sag limit") \
  X(limit_tyre_load_ratio, "1", 1.0, "dynamic over static tyre load limit (3-sigma)")

#define RC_LIMIT_FIELD(name, unit, dflt, desc) double name;
typedef struct { RC_LIMIT_TABLE(RC_LIMIT_FIELD) } rc_limits;
#undef RC_LIMIT_FIELD
#define RC_LIMIT_INDEX(name, unit, dflt, desc) RC_L_##name,
enum { RC_LIMIT_TABLE(RC_LIMIT_INDEX) RC_N_LIMITS };
#undef RC_LIMIT_INDEX

typedef struct {
  const char *name, *unit;
  double default_value;
  const char *description;
  size_t offset;
} rc_limit_info;
extern const rc_limit_info rc_limit_table[RC_N_LIMITS];

void rc_limits_default(rc_limits *l);
int rc_limits_lookup(const char *name);
double *rc_limits_at(rc_limits *l, size_t index);
/* rc_params_parse that also keeps the limits (which may be NULL: then limit lines are
 * checked and dropped, as rc_params_parse does). A limit must be > 0. */
rc_status rc_params_parse_limits(const char *text, size_t length, rc_params *p,
                                 rc_limits *limits, rc_parse_error *err);

/* The vehicle's name a parameter file may give (issue 15): `name = Some Vehicle`, or
 * `name = "Some \"quoted\" # name"` (in quotes a # is text, \" and \\ the only
 * escapes), at most RC_NAME_MAX bytes of UTF-8 without control characters. Text, never
 * a number: it is kept out of rc_params and every numeric path. */
#define RC_NAME_MAX 64
/* rc_params_parse_limits that also keeps the name in name[RC_NAME_MAX + 1] when the
 * file gives one (untouched when it gives none; NULL: checked and dropped). */
rc_status rc_params_parse_named(const char *text, size_t length, rc_params *p,
                                rc_limits *limits, char *name, rc_parse_error *err);
/* The name as a value that reads back to it: bare when it can be, else quoted and
 * escaped; out of RC_NAME_MAX * 2 + 3 bytes. */
void rc_params_name_value(const char *name, char *out);

/* The triangle of one evaluation against the limits: 3-sigma values and verdicts. */
typedef struct {
  double travel3[RC_NIN];        /* 3-sigma suspension travel, m */
  double travel_limit[RC_NIN];   /* the axle's limit */
  double tyre_ratio3[RC_NIN];    /* 3-sigma dynamic/static tyre load */
  double liftoff[RC_NIN];        /* Gaussian P(dynamic load > static) */
  double cushion3;               /* 3-sigma cushion deflection, m */
  double seat_sag;               /* static, m */
  int worst_travel, worst_tyre;  /* wheel index of the worst travel (against its limit)
                                    and of the worst tyre-load ratio */
  unsigned exceeded;             /* bit RC_L_* set when that limit is exceeded */
} rc_triangle;

void rc_triangle_of(const rc_result *r, const rc_static *st, const rc_limits *l,
                    rc_triangle *t);

/* -------------------------------------------------------------- validate */

/* Brute-force reference r.m.s., independent of the modal fast path: the direct solve
 * (rc_frf_direct) at every point of GSL's adaptive QAG integrator on ln f, piecewise
 * between the band, 2 Hz, the damped natural frequencies and the delay's half periods,
 * to rel_tol on each mean square. Slow (up to a second): for tests and validate. */
rc_status rc_reference_rms(const rc_params *p, const rc_conditions *c, double rel_tol,
                           rc_result *r);

/* One known-answer case of `ridecomfort validate`. */
typedef struct {
  const char *name;
  const char *source;     /* where the reference comes from */
  double reference, value;
  double tolerance;       /* relative, or absolute when absolute != 0 */
  int absolute;
  int pass;
} rc_validate_case;

#define RC_VALIDATE_MAX 32
/* Runs every case into cases[RC_VALIDATE_MAX]; returns how many, or 0 on failure
 * to run (out of memory). */
size_t rc_validate_run(rc_validate_case *cases);

/* ------------------------------------------------------ derived checks */

/* A quantity of the whole design outside what road vehicles have (issue 10): a mode's
 * natural frequency or damping ratio, a static tyre or spring compression. Warnings:
 * the design is still evaluated. */
#define RC_HEALTH_MAX 32
typedef struct {
  char quantity[96];   /* "mode 13 (z_d) natural frequency" */
  double value, limit;
  int above;           /* value above limit (else below) */
  const char *unit;    /* "Hz", "m" or "" */
} rc_health_finding;
typedef struct {
  size_t n;
  rc_health_finding findings[RC_HEALTH_MAX];
} rc_health;
/* modes[RC_NDOF] as rc_modal_modes gives them; st may be NULL. */
void rc_health_check(const rc_mode *modes, const rc_static *st, rc_health *h);

#endif
