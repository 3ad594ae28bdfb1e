/* r.m.s. of the outputs (eq. 17, spec 6): the frequency loop, the hot path.
 *
 * The integral runs over ln f with 31-point Gauss-Kronrod panels (QUADPACK's QK31),
 * adaptive per panel: a base grid that does not depend on the vehicle (broken at 2 Hz,
 * the kink of the coherence of eq. 14), its panels near a lightly damped pole bisected
 * until they resolve the peak, then, round by round, only the panels whose embedded
 * 15-point Gauss estimate is too large for the goal are bisected, each r.m.s. measured
 * against its own magnitude. Everything on a panel that does not depend on the vehicle
 * (nodes, |W|^2, road shape, delay phase) is computed once and kept in the workspace,
 * halves included, so that a study's next vehicle reuses it. Per node the modal sum
 * costs 26 complex divisions and 12 x 26 x 2 complex multiply-adds. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modal_priv.h"

/* Base grid: a panel spans at most 1/RC_GRID_PANELS of ln f and at most
 * 1/RC_GRID_PER_PERIOD periods v/L (Hz) of the rear-wheel delay's oscillation (which
 * binds at low speed and high f). Near a lightly damped pole (zeta <
 * RC_GRID_POLE_ZETA) a panel is bisected until it is at most RC_GRID_POLE_STEP times
 * its distance from the damped frequency, and at most that times the half-power
 * half-width where it holds the peak: so that no peak can hide between the nodes of a
 * panel, whose estimate then decides the rest. Chosen by measured node counts and
 * errors against the brute-force reference (BENCHMARKS.md, test-eval). */
#ifndef RC_GRID_PANELS
#define RC_GRID_PANELS 1.0
#endif
#ifndef RC_GRID_PER_PERIOD
#define RC_GRID_PER_PERIOD 0.2
#endif
#ifndef RC_GRID_POLE_ZETA
#define RC_GRID_POLE_ZETA 0.1
#endif
#ifndef RC_GRID_POLE_STEP
#define RC_GRID_POLE_STEP 8.0
#endif
/* Every evaluation's goal (spec 6): the estimated error of each r.m.s. below
 * RC_EVAL_TOL relative (each mean square within twice that). A mean square below
 * RC_EVAL_FLOOR times the largest of its kind (an r.m.s. below 1e-5 of it: an output
 * near zero, such as a roll that symmetry cancels) is held to that floor instead of
 * its own magnitude, so that roundoff in it cannot demand refinement without end.
 * Bounded effort: at most RC_EVAL_MAX_PANELS panels, each at most RC_EVAL_MAX_DEPTH
 * bisections deep. */
#define RC_EVAL_TOL 1e-6
#define RC_EVAL_FLOOR 1e-10
#ifndef RC_EVAL_MAX_PANELS
#define RC_EVAL_MAX_PANELS 4096
#endif
#define RC_EVAL_MAX_DEPTH 40
/* A grid's panel table (base panels and their halves) is pruned back to the base
 * panels before an evaluation once it holds more than this many panels (2048 x 31
 * nodes x 80 bytes: 5 MB a slot at most between evaluations). */
#define RC_POOL_PANELS 2048
#define RC_BAND_MIN_HZ 0.01
#define RC_BAND_MAX_HZ 1000.0
#define RC_SPEED_MIN_KMH 1.0
#define RC_SPEED_MAX_KMH 1000.0
#define RC_MAX_REFINE 64
/* Grids kept at once: a DOE run visits three speeds, each with its own grid (the
 * delay L/v shapes it), so three and one spare avoid rebuilding at every switch. */
#define RC_EVAL_SLOTS 4

/* Gauss-Kronrod rules on [-1, 1] (Piessens et al., QUADPACK, 1983; 80-digit values
 * by L. W. Fullerton): the Kronrod abscissae x_j, j = 0..m (x_m = 0, the odd j are
 * the Gauss nodes), the Kronrod weights, the Gauss weights of the odd j. QK31 is the
 * rule in use (RC_GK_RULE); QK15 and QK21 stay for the measurements of BENCHMARKS.md
 * (-DRC_GK_RULE=15). tests/test-eval checks the rule in use: its nodes and Kronrod
 * weights by the grid's moments (sum w f^k), its Gauss weights through the error
 * estimates, which must not fall below the true errors against the reference. */
#ifndef RC_GK_RULE
#define RC_GK_RULE 31
#endif
#if RC_GK_RULE == 15
#define RC_GK_HALF 7
static const double gk_x[8] = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
static const double gk_wk[8] = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
static const double gk_wg[4] = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
#elif RC_GK_RULE == 21
#define RC_GK_HALF 10
static const double gk_x[11] = {
    0.995657163025808080735527280689003, 0.973906528517171720077964012084452,
    0.930157491355708226001207180059508, 0.865063366688984510732096688423493,
    0.780817726586416897063717578345042, 0.679409568299024406234327365114874,
    0.562757134668604683339000099272694, 0.433395394129247190799265943165784,
    0.294392862701460198131126603103866, 0.148874338981631210884826001129720, 0.0};
static const double gk_wk[11] = {
    0.011694638867371874278064396062192, 0.032558162307964727478818972459390,
    0.054755896574351996031381300244580, 0.075039674810919952767043140916190,
    0.093125454583697605535065465083366, 0.109387158802297641899210590325805,
    0.123491976262065851077958109831074, 0.134709217311473325928054001771707,
    0.142775938577060080797094273138717, 0.147739104901338491374841515972068,
    0.149445554002916905664936468389821};
static const double gk_wg[5] = {
    0.066671344308688137593568809893332, 0.149451349150580593145776339657697,
    0.219086362515982043995534934228163, 0.269266719309996355091226921569469,
    0.295524224714752870173892994651338};
#elif RC_GK_RULE == 31
#define RC_GK_HALF 15
static const double gk_x[16] = {
    0.998002298693397060285172840152271, 0.987992518020485428489565718586613,
    0.967739075679139134257347978784337, 0.937273392400705904307758947710209,
    0.897264532344081900882509656454496, 0.848206583410427216200648320774217,
    0.790418501442465932967649294817947, 0.724417731360170047416186054613938,
    0.650996741297416970533735895313275, 0.570972172608538847537226737253911,
    0.485081863640239680693655740232351, 0.394151347077563369897207370981045,
    0.299180007153168812166780024266389, 0.201194093997434522300628303394596,
    0.101142066918717499027074231447392, 0.0};
static const double gk_wk[16] = {
    0.005377479872923348987792051430128, 0.015007947329316122538374763075807,
    0.025460847326715320186874001019653, 0.035346360791375846222037948478360,
    0.044589751324764876608227299373280, 0.053481524690928087265343147239430,
    0.062009567800670640285139230960803, 0.069854121318728258709520077099147,
    0.076849680757720378894432777482659, 0.083080502823133021038289247286104,
    0.088564443056211770647275443693774, 0.093126598170825321225486872747346,
    0.096642726983623678505179907627589, 0.099173598721791959332393173484603,
    0.100769845523875595044946662617570, 0.101330007014791549017374792767493};
static const double gk_wg[8] = {
    0.030753241996117268354628393577204, 0.070366047488108124709267416450667,
    0.107159220467171935011869546685869, 0.139570677926154314447804794511028,
    0.166269205816993933553200860481209, 0.186161000015562211026800561866423,
    0.198431485327111576456118326443839, 0.202578241925561272880620199967519};
#endif
#define RC_GK_NODES (2 * RC_GK_HALF + 1)
#if RC_GK_RULE == 31   /* what breakdown.c expects of the panels */
_Static_assert(RC_GK_NODES == RC_EVAL_PANEL_NODES, "modal_priv.h: RC_EVAL_PANEL_NODES");
#endif

/* The integrals of an evaluation: the unweighted mean squares, then seat and rail
 * weighted. */
enum { RC_Q_SEAT_W = RC_N_OUTPUTS, RC_Q_RAIL_W, RC_N_Q };

/* The lightly damped poles: damped frequency and half-power half-width
 * -Re(lambda) / 2 pi, both in Hz. */
typedef struct {
  size_t n;
  double fd[RC_NDOF], half[RC_NDOF];
} pole_set;

/* Everything at one node that does not depend on the vehicle. */
typedef struct {
  double freq, weight;       /* node (Hz) and Kronrod weight (Hz) */
  double omega, w2;          /* 2 pi f, |W|^2 */
  double coh;                /* eq. (14) */
  double acc_road;           /* w^4 G_d(f) / G_d(n0) * weight: road shape and quadrature */
  double disp_road;          /* G_d(f) / G_d(n0) * weight, for deflections and forces */
  double delay_re, delay_im; /* e^{-j w tau} */
  double null_w;             /* 1 - Gauss / Kronrod weight: sum null_w g = K15 - G7 */
} node_data;

/* A panel on [lo, hi] in ln f; its nodes are node[RC_GK_NODES * index ...]. */
typedef struct {
  double lo, hi;
  int child;                 /* the first of its two halves (the next is the second), or -1 */
  unsigned depth;            /* bisections from its base panel */
} panel;

/* The quadrature panels of one set of conditions, base panels first, then the halves
 * made so far, with their node data. */
typedef struct {
  /* cache key */
  double f1, f2, speed_kmh, wheelbase, waviness, coherence;
  rc_weighting weighting;
  rc_coherence_model coherence_model;
  unsigned refine;
  int valid;
  unsigned long last_use;
  double tau;                /* rear-wheel delay L/v, s */
  size_t n_base, n_panels, capacity;
  panel *panels;
  node_data *node;
} grid;

/* What an evaluation keeps per panel in use: the panel, its K15 sums, its estimates. */
typedef struct {
  size_t cap, n;
  int *panel;
  double *sum, *err;         /* RC_N_Q a panel */
} leaf_list;

struct rc_eval {
  unsigned refine;
  unsigned long clock;
  grid slots[RC_EVAL_SLOTS];
  leaf_list leaves, next;
  struct ranked *rank;       /* panels by how far they miss the goal */
  unsigned char *split;      /* which panels a round bisects */
  size_t rank_cap;
  /* the grid of the latest evaluation, as rc_eval_grid gives it */
  size_t out_n, out_cap;
  double *out_freq, *out_weight;
};

/* Room for n panels: only when a grid grows past any before, never per node. */
static int grid_reserve(grid *g, size_t n)
{
  if (n <= g->capacity)
    return 0;
  size_t cap = g->capacity ? g->capacity : 64;
  while (cap < n)
    cap *= 2;
  panel *p = realloc(g->panels, cap * sizeof *p);
  if (!p)
    return -1;
  g->panels = p;
  node_data *d = realloc(g->node, cap * RC_GK_NODES * sizeof *d);
  if (!d)
    return -1;
  g->node = d;
  g->capacity = cap;
  return 0;
}

static int leaves_reserve(leaf_list *l, size_t n)
{
  if (n <= l->cap)
    return 0;
  size_t cap = l->cap ? l->cap : 128;
  while (cap < n)
    cap *= 2;
  int *p = realloc(l->panel, cap * sizeof *p);
  if (!p)
    return -1;
  l->panel = p;
  double *s = realloc(l->sum, cap * RC_N_Q * sizeof *s);
  if (!s)
    return -1;
  l->sum = s;
  double *e = realloc(l->err, cap * RC_N_Q * sizeof *e);
  if (!e)
    return -1;
  l->err = e;
  l->cap = cap;
  return 0;
}

static void leaves_free(leaf_list *l)
{
  free(l->panel);
  free(l->sum);
  free(l->err);
}

rc_eval *rc_eval_alloc(void)
{
  rc_eval *ev = calloc(1, sizeof *ev);
  if (!ev)
    return NULL;
  ev->refine = 1;
  int failed = leaves_reserve(&ev->leaves, 256) | leaves_reserve(&ev->next, 256);
  for (size_t k = 0; k < RC_EVAL_SLOTS; ++k)
    failed |= grid_reserve(&ev->slots[k], 256);
  if (failed) {
    rc_eval_free(ev);
    return NULL;
  }
  return ev;
}

void rc_eval_free(rc_eval *ev)
{
  if (!ev)
    return;
  for (size_t k = 0; k < RC_EVAL_SLOTS; ++k) {
    free(ev->slots[k].panels);
    free(ev->slots[k].node);
  }
  leaves_free(&ev->leaves);
  leaves_free(&ev->next);
  free(ev->rank);
  free(ev->split);
  free(ev->out_freq);
  free(ev->out_weight);
  free(ev);
}

void rc_eval_set_refinement(rc_eval *ev, unsigned factor)
{
  ev->refine = factor < 1 ? 1 : factor > RC_MAX_REFINE ? RC_MAX_REFINE : factor;
  for (size_t k = 0; k < RC_EVAL_SLOTS; ++k)
    ev->slots[k].valid = 0;
  ev->out_n = 0;
}

void rc_conditions_default(rc_conditions *c)
{
  c->speed_kmh = 60;
  c->gd0 = rc_road_class_gd0('B');
  c->waviness = 2;
  c->weighting = RC_WEIGHT_WB;
  c->f1 = 0.5;
  c->f2 = 80;
  c->coherence_model = RC_COHERENCE_PAPER;
  c->coherence = 0;
}

/* The ranges' texts follow the macros above and RC_GD0_MIN/MAX in rc.h. */
const char *rc_conditions_problem(const rc_conditions *c)
{
  if (!(c->speed_kmh >= RC_SPEED_MIN_KMH && c->speed_kmh <= RC_SPEED_MAX_KMH))
    return "the speed must be 1 to 1000 km/h";
  if (!(c->gd0 >= RC_GD0_MIN && c->gd0 <= RC_GD0_MAX))
    return "G_d(n0) must be 1e-09 to 1 m^3 (class A 1.6e-05, H 0.262)";
  if (!isfinite(c->waviness))
    return "the waviness must be a finite number";
  if (c->weighting < 0 || c->weighting >= RC_N_WEIGHTINGS)
    return "the weighting is not one of wb, wk, wd, none";
  if (!(c->f1 >= RC_BAND_MIN_HZ && c->f1 < c->f2 && c->f2 <= RC_BAND_MAX_HZ))
    return "the band must be 0.01 <= F1 < F2 <= 1000 Hz";
  if (c->coherence_model != RC_COHERENCE_PAPER &&
      !(c->coherence_model == RC_COHERENCE_CONSTANT && c->coherence >= 0 && c->coherence <= 1))
    return "the coherence must be paper or 0 to 1";
  return NULL;
}

rc_status rc_conditions_check(const rc_conditions *c)
{
  return rc_conditions_problem(c) ? RC_ERR_RANGE : RC_OK;
}

/* The QK15 nodes of panel i on ln f (integral g df = integral g f d(ln f)) and
 * everything on them that does not depend on the vehicle. */
static void fill_nodes(grid *g, int i)
{
  const panel *p = &g->panels[i];
  const rc_road unit = {g->speed_kmh, 1, g->waviness, g->wheelbase, g->coherence_model,
                        g->coherence};
  const double centre = 0.5 * (p->lo + p->hi), half = 0.5 * (p->hi - p->lo);
  for (int k = 0; k < RC_GK_NODES; ++k) {
    node_data *d = &g->node[(size_t)i * RC_GK_NODES + (size_t)k];
    const int j = k <= RC_GK_HALF ? k : 2 * RC_GK_HALF - k;   /* abscissa index */
    const double f = exp(centre + (k <= RC_GK_HALF ? -half : half) * gk_x[j]);
    const double w = 2 * RC_PI * f, wm = rc_weighting_magnitude(g->weighting, f);
    const double wg = j % 2 ? gk_wg[j / 2] : 0;
    d->freq = f;
    d->weight = half * gk_wk[j] * f;
    d->null_w = 1 - wg / gk_wk[j];
    d->omega = w;
    d->w2 = wm * wm;
    d->coh = rc_road_coherence_of(&unit, f);
    d->disp_road = rc_road_psd(&unit, f) * d->weight;
    d->acc_road = w * w * w * w * d->disp_road;
    d->delay_re = cos(w * g->tau);
    d->delay_im = -sin(w * g->tau);
  }
}

/* Appends the panel [lo, hi] (ln f) with its nodes: its index, or -1 without memory. */
static int grid_add_panel(grid *g, double lo, double hi, unsigned depth)
{
  if (grid_reserve(g, g->n_panels + 1))
    return -1;
  const int i = (int)g->n_panels++;
  g->panels[i] = (panel){lo, hi, -1, depth};
  fill_nodes(g, i);
  return i;
}

/* The two halves of panel i (made once, then kept): the first's index, or -1. */
static int grid_halves(grid *g, int i)
{
  if (g->panels[i].child >= 0)
    return g->panels[i].child;
  const double lo = g->panels[i].lo, hi = g->panels[i].hi, mid = 0.5 * (lo + hi);
  const unsigned depth = g->panels[i].depth + 1;
  const int a = grid_add_panel(g, lo, mid, depth);
  if (a < 0 || grid_add_panel(g, mid, hi, depth) < 0)
    return -1;
  g->panels[i].child = a;
  return a;
}

/* Base panels over [a, b] Hz, each as wide as the log and delay limits allow. */
static int add_segment(grid *g, double a, double b)
{
  const double log_step = exp(1.0 / (RC_GRID_PANELS * (double)g->refine));
  const double lin_step = 1.0 / (g->tau * RC_GRID_PER_PERIOD * (double)g->refine);
  for (double lo = a; lo < b;) {
    double hi = fmin(fmin(lo * log_step, lo + lin_step), b);
    if (hi > b - 1e-12 * b)   /* no sliver panel at the end */
      hi = b;
    if (grid_add_panel(g, log(lo), log(hi), 0) < 0)
      return -1;
    lo = hi;
  }
  return 0;
}

static int build_grid(grid *g, const rc_conditions *c, double wheelbase, unsigned refine)
{
  g->valid = 0;
  g->f1 = c->f1, g->f2 = c->f2, g->weighting = c->weighting;
  g->speed_kmh = c->speed_kmh, g->wheelbase = wheelbase, g->waviness = c->waviness;
  g->coherence_model = c->coherence_model, g->coherence = c->coherence;
  g->refine = refine;
  g->tau = wheelbase / (c->speed_kmh / 3.6);
  g->n_panels = 0;
  const int split = c->f1 < 2 && c->f2 > 2;   /* the kink of the coherence, eq. (14) */
  if (add_segment(g, c->f1, split ? 2 : c->f2) || (split && add_segment(g, 2, c->f2)))
    return -1;
  g->n_base = g->n_panels;
  g->valid = 1;
  return 0;
}

/* Back to the base panels, when the kept halves have grown past the pool's size. */
static void grid_prune(grid *g)
{
  if (g->n_panels <= RC_POOL_PANELS)
    return;
  g->n_panels = g->n_base;
  for (size_t i = 0; i < g->n_base; ++i)
    g->panels[i].child = -1;
}

static int grid_matches(const grid *g, const rc_conditions *c, double wheelbase, unsigned refine)
{
  return g->valid && g->f1 == c->f1 && g->f2 == c->f2 && g->weighting == c->weighting &&
         g->speed_kmh == c->speed_kmh && g->wheelbase == wheelbase &&
         g->waviness == c->waviness && g->coherence_model == c->coherence_model &&
         g->coherence == c->coherence && g->refine == refine;
}

/* The cached grid of these conditions, or the least recently used slot rebuilt. */
static grid *prepare(rc_eval *ev, const rc_conditions *c, double wheelbase, unsigned refine)
{
  grid *oldest = &ev->slots[0];
  for (size_t k = 0; k < RC_EVAL_SLOTS; ++k) {
    grid *g = &ev->slots[k];
    if (grid_matches(g, c, wheelbase, refine)) {
      g->last_use = ++ev->clock;
      grid_prune(g);
      return g;
    }
    if (g->last_use < oldest->last_use)
      oldest = g;
  }
  if (build_grid(oldest, c, wheelbase, refine))
    return NULL;
  oldest->last_use = ++ev->clock;
  return oldest;
}

/* The modal form's lightly damped poles, the ones the base grid would not resolve. */
static void graded_poles(const rc_modal *md, pole_set *poles)
{
  poles->n = 0;
  for (int k = 0; k < RC_NSTATE; ++k) {
    const double re = md->lam_re[k], im = md->lam_im[k];
    if (im > 0 && -re < RC_GRID_POLE_ZETA * hypot(re, im) && poles->n < RC_NDOF) {
      poles->fd[poles->n] = im / (2 * RC_PI);
      poles->half[poles->n] = fmax(-re, 0) / (2 * RC_PI);
      ++poles->n;
    }
  }
}

/* Whether panel i is too wide near one of the poles for its nodes to see the peak. */
static int too_wide_near_pole(const grid *g, int i, const pole_set *poles)
{
  const double lo = exp(g->panels[i].lo), hi = exp(g->panels[i].hi);
  const double step = RC_GRID_POLE_STEP / (double)g->refine;
  for (size_t k = 0; k < poles->n; ++k) {
    const double fd = poles->fd[k];
    const double dist = fd < lo ? lo - fd : fd > hi ? fd - hi : 0;
    if (hi - lo > step * fmax(dist, poles->half[k]))
      return 1;
  }
  return 0;
}

/* Left- and right-track responses of the basis DOFs at node i (spec 5's A_L, A_R),
 * then of the road inputs themselves (z_r1 = 1 and z_r2 = e^{-j w tau} on the left
 * track, z_r3, z_r4 on the right), then of every output as its map over those terms,
 * then the output's two-track PSD factor (spec 5) in psd[RC_N_OUTPUTS]. */
/* Four doubles as one value (GCC and clang vector extensions): the basis lanes. */
typedef double v4 __attribute__((vector_size(4 * sizeof(double))));
typedef double v4u __attribute__((vector_size(4 * sizeof(double)), aligned(sizeof(double))));
_Static_assert(RC_NBASIS_PAD == 12, "the basis sum runs in three vectors of four");
#define v4_all(x) ((v4){(x), (x), (x), (x)})
#define v4_load(p) (*(const v4u *)(const void *)(p))
#define v4_store(p, v) (*(v4u *)(void *)(p) = (v))
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
/* The hot loop, also built for AVX2 + FMA and picked at load time (GNU ifunc). */
__attribute__((target_clones("arch=x86-64-v3", "default"), optimize("fp-contract=fast")))
#endif
static void output_response(const rc_modal *md, double omega, double d_re, double d_im,
                            double coh, double *psd)
{
  double ql_re[RC_NSTATE], ql_im[RC_NSTATE], qr_re[RC_NSTATE], qr_im[RC_NSTATE];
  for (int k = 0; k < RC_NSTATE; ++k) {
    /* 1 / (j w - lambda) */
    const double a = -md->lam_re[k], b = omega - md->lam_im[k];
    const double inv = 1 / (a * a + b * b), g_re = a * inv, g_im = -b * inv;
    /* u_L = Y_1 + Y_2 e^{-j w tau}, u_R = Y_3 + Y_4 e^{-j w tau} */
    const double ul_re = md->y_re[0][k] + md->y_re[1][k] * d_re - md->y_im[1][k] * d_im;
    const double ul_im = md->y_im[0][k] + md->y_re[1][k] * d_im + md->y_im[1][k] * d_re;
    const double ur_re = md->y_re[2][k] + md->y_re[3][k] * d_re - md->y_im[3][k] * d_im;
    const double ur_im = md->y_im[2][k] + md->y_re[3][k] * d_im + md->y_im[3][k] * d_re;
    ql_re[k] = g_re * ul_re - g_im * ul_im;
    ql_im[k] = g_re * ul_im + g_im * ul_re;
    qr_re[k] = g_re * ur_re - g_im * ur_im;
    qr_im[k] = g_re * ur_im + g_im * ur_re;
  }
  /* All basis lanes in one pass over the modes, in vectors of four: twelve
   * independent accumulators a side stay in registers, so that the sums are bound
   * by the multiply-adds, not by the latency of one chain of adds. */
  v4 lr0 = {0}, li0 = {0}, rr0 = {0}, ri0 = {0}, lr1 = {0}, li1 = {0}, rr1 = {0}, ri1 = {0};
  v4 lr2 = {0}, li2 = {0}, rr2 = {0}, ri2 = {0};
  for (int k = 0; k < RC_NSTATE; ++k) {
    const double *vr = md->v_re[k], *vi = md->v_im[k];
    const v4 qlr = v4_all(ql_re[k]), qli = v4_all(ql_im[k]);
    const v4 qrr = v4_all(qr_re[k]), qri = v4_all(qr_im[k]);
#define RC_BASIS_BLOCK(c, LR, LI, RR, RI)                                                  \
  do {                                                                                     \
    const v4 a = v4_load(vr + 4 * (c)), b = v4_load(vi + 4 * (c));                         \
    LR += a * qlr - b * qli, LI += a * qli + b * qlr;                                      \
    RR += a * qrr - b * qri, RI += a * qri + b * qrr;                                      \
  } while (0)
    RC_BASIS_BLOCK(0, lr0, li0, rr0, ri0);
    RC_BASIS_BLOCK(1, lr1, li1, rr1, ri1);
    RC_BASIS_BLOCK(2, lr2, li2, rr2, ri2);
#undef RC_BASIS_BLOCK
  }
  double tl_re[RC_NCOEF + 1], tl_im[RC_NCOEF + 1], tr_re[RC_NCOEF + 1], tr_im[RC_NCOEF + 1];
  v4_store(tl_re, lr0), v4_store(tl_im, li0), v4_store(tr_re, rr0), v4_store(tr_im, ri0);
  v4_store(tl_re + 4, lr1), v4_store(tl_im + 4, li1), v4_store(tr_re + 4, rr1), v4_store(tr_im + 4, ri1);
  v4_store(tl_re + 8, lr2), v4_store(tl_im + 8, li2), v4_store(tr_re + 8, rr2), v4_store(tr_im + 8, ri2);
  static const double left[RC_NIN] = {1, 1, 0, 0};
  for (int j = 0; j < RC_NIN; ++j) {   /* after the basis: overwrites its padding lane */
    const double re = j % 2 ? d_re : 1, im = j % 2 ? d_im : 0;   /* rear: delayed */
    tl_re[RC_NBASIS + j] = left[j] * re, tl_im[RC_NBASIS + j] = left[j] * im;
    tr_re[RC_NBASIS + j] = (1 - left[j]) * re, tr_im[RC_NBASIS + j] = (1 - left[j]) * im;
  }
  double al_re[RC_NOUT_PAD], al_im[RC_NOUT_PAD], ar_re[RC_NOUT_PAD], ar_im[RC_NOUT_PAD];
  for (int o = 0; o < RC_NOUT_PAD; o += 4) {
    double a_lr[4] = {0}, a_li[4] = {0}, a_rr[4] = {0}, a_ri[4] = {0};
    const int *terms = md->lane_terms[o / 4];
    for (int n = 0; n < md->lane_n_terms[o / 4]; ++n) {
      const int t = terms[n];
      const double *cf = md->out_coef[t] + o;
      const double xlr = tl_re[t], xli = tl_im[t], xrr = tr_re[t], xri = tr_im[t];
      for (int l = 0; l < 4; ++l) {
        a_lr[l] += cf[l] * xlr, a_li[l] += cf[l] * xli;
        a_rr[l] += cf[l] * xrr, a_ri[l] += cf[l] * xri;
      }
    }
    for (int l = 0; l < 4; ++l)
      al_re[o + l] = a_lr[l], al_im[o + l] = a_li[l], ar_re[o + l] = a_rr[l], ar_im[o + l] = a_ri[l];
  }
  /* spec 5: |A_L|^2 + |A_R|^2 + 2 coh Re(A_L conj A_R), which is at least
   * (1 - coh)(|A_L|^2 + |A_R|^2) >= 0: a negative value is roundoff in an output
   * that cancels (a roll of a symmetric car on coherent tracks), and is zero. */
  for (int o = 0; o < RC_N_OUTPUTS; ++o)
    psd[o] = fmax(0, al_re[o] * al_re[o] + al_im[o] * al_im[o] + ar_re[o] * ar_re[o] +
                         ar_im[o] * ar_im[o] +
                         2 * coh * (al_re[o] * ar_re[o] + al_im[o] * ar_im[o]));
}

/* Error estimate of one panel's K15 sum `kronrod` of a positive integrand, from
 * |K15 - G7| = |difference|, scaled as QUADPACK's QK15 does: the Kronrod result is
 * far more accurate than the Gauss one it is compared with. */
static double panel_error(double kronrod, double difference)
{
  const double d = fabs(difference), k = fabs(kronrod);
  if (!(k > 0 && d > 0))
    return d;
  const double x = 200 * d / k;
  return x < 1 ? k * x * sqrt(x) : k;   /* k min(1, x^1.5) */
}

/* Per output, the road factor of its integrand (w^4 for an acceleration, else
 * |k + j w c|^2 for a deflection or a force) and the row whose PSD it uses. */
typedef struct {
  double acc[RC_N_OUTPUTS], kk[RC_N_OUTPUTS], cc[RC_N_OUTPUTS];
  int src[RC_N_OUTPUTS];
} output_factors;

static void output_factors_of(const rc_modal *md, output_factors *of)
{
  for (int o = 0; o < RC_N_OUTPUTS; ++o) {
    const int acc = rc_output_kinds[o] == RC_KIND_ACCELERATION;
    of->acc[o] = acc;
    of->kk[o] = acc ? 0 : md->out_k[o] * md->out_k[o];
    of->cc[o] = acc ? 0 : md->out_c[o] * md->out_c[o];
    of->src[o] = md->psd_source[o] >= 0 ? md->psd_source[o] : o;
  }
}

/* One panel: the K15 sum of each integral and its error estimate. */
static void eval_panel(const rc_modal *md, const output_factors *of, const node_data *nd,
                       double *sum, double *err)
{
  double k15[RC_N_Q] = {0}, null[RC_N_Q] = {0};
  for (int i = 0; i < RC_GK_NODES; ++i) {
    const node_data *x = &nd[i];
    double psd[RC_N_OUTPUTS];
    output_response(md, x->omega, x->delay_re, x->delay_im, x->coh, psd);
    const double d0 = x->disp_road, d2 = d0 * x->omega * x->omega, d4 = x->acc_road;
    for (int o = 0; o < RC_N_OUTPUTS; ++o) {
      const double v = (of->acc[o] * d4 + of->kk[o] * d0 + of->cc[o] * d2) * psd[of->src[o]];
      k15[o] += v, null[o] += x->null_w * v;
    }
    const double seat_w = d4 * psd[RC_OUT_SEAT] * x->w2;
    const double rail_w = d4 * psd[RC_OUT_RAIL] * x->w2;
    k15[RC_Q_SEAT_W] += seat_w, null[RC_Q_SEAT_W] += x->null_w * seat_w;
    k15[RC_Q_RAIL_W] += rail_w, null[RC_Q_RAIL_W] += x->null_w * rail_w;
  }
  for (int q = 0; q < RC_N_Q; ++q) {
    sum[q] = k15[q];
    err[q] = panel_error(k15[q], null[q]);
  }
}

/* Appends panel i, evaluated, to the list (which has room). */
static void leaf_push(leaf_list *l, const rc_modal *md, const output_factors *of,
                      const grid *g, int i)
{
  const size_t n = l->n++;
  l->panel[n] = i;
  eval_panel(md, of, &g->node[(size_t)i * RC_GK_NODES], &l->sum[n * RC_N_Q],
             &l->err[n * RC_N_Q]);
}

/* Appends the evaluated panel i, first bisected while it is too wide near a pole, to
 * the list in frequency order. -1 without memory. */
static int add_resolved(leaf_list *l, grid *g, int i, const pole_set *poles,
                        const rc_modal *md, const output_factors *of)
{
  if (g->panels[i].depth < RC_EVAL_MAX_DEPTH && l->n + 2 <= RC_EVAL_MAX_PANELS &&
      too_wide_near_pole(g, i, poles)) {
    const int a = grid_halves(g, i);
    if (a < 0 || add_resolved(l, g, a, poles, md, of))
      return -1;
    return add_resolved(l, g, a + 1, poles, md, of);
  }
  if (leaves_reserve(l, l->n + 1))
    return -1;
  leaf_push(l, md, of, g, i);
  return 0;
}

/* The totals of the list, in frequency order (so that they do not depend on the
 * history of the workspace), and the error estimate of each. */
static void leaves_total(const leaf_list *l, double *sum, double *err)
{
  for (int q = 0; q < RC_N_Q; ++q)
    sum[q] = err[q] = 0;
  for (size_t n = 0; n < l->n; ++n)
    for (int q = 0; q < RC_N_Q; ++q)
      sum[q] += l->sum[n * RC_N_Q + q], err[q] += l->err[n * RC_N_Q + q];
}

static rc_output_kind kind_of(int q)
{
  return q < RC_N_OUTPUTS ? rc_output_kinds[q] : RC_KIND_ACCELERATION;
}

/* The magnitude each integral's error is measured against: its own, or the floor of
 * its kind when it is near zero. The error it may have is 2 RC_EVAL_TOL times that
 * (d sqrt(S) / sqrt(S) = dS / 2S). */
static void magnitudes(const double *sum, double *scale)
{
  double largest[RC_N_Q] = {0};
  for (int q = 0; q < RC_N_Q; ++q)
    for (int p = 0; p < RC_N_Q; ++p)
      if (kind_of(p) == kind_of(q))
        largest[q] = fmax(largest[q], sum[p]);
  for (int q = 0; q < RC_N_Q; ++q)
    scale[q] = fmax(sum[q], RC_EVAL_FLOOR * largest[q]);
}

typedef struct ranked {
  double badness;   /* the largest share of a tolerance this panel's estimate takes */
  size_t leaf;
} ranked;

static int by_badness(const void *a, const void *b)
{
  const ranked *x = a, *y = b;
  if (x->badness != y->badness)
    return x->badness < y->badness ? 1 : -1;
  return (x->leaf > y->leaf) - (x->leaf < y->leaf);
}

/* Marks the fewest panels, worst first, whose bisection would leave the rest within
 * half of every tolerance (assuming halves far more accurate than the whole, as for
 * an analytic integrand). Returns how many, with split[leaf] set. */
static size_t choose_bisections(rc_eval *ev, const grid *g, const double *err, const double *tol)
{
  const leaf_list *l = &ev->leaves;
  ranked *rank = ev->rank;
  for (size_t n = 0; n < l->n; ++n) {
    double bad = 0;
    for (int q = 0; q < RC_N_Q; ++q)
      bad = fmax(bad, l->err[n * RC_N_Q + q] / tol[q]);
    rank[n] = (ranked){g->panels[l->panel[n]].depth < RC_EVAL_MAX_DEPTH ? bad : 0, n};
    ev->split[n] = 0;
  }
  qsort(rank, l->n, sizeof *rank, by_badness);
  double rest[RC_N_Q];
  memcpy(rest, err, sizeof rest);
  size_t chosen = 0;
  for (size_t k = 0; k < l->n && rank[k].badness > 0; ++k) {
    int within = 1;
    for (int q = 0; q < RC_N_Q; ++q)
      within &= rest[q] <= 0.5 * tol[q];
    if (within || l->n + chosen + 1 > RC_EVAL_MAX_PANELS)
      break;
    const size_t n = rank[k].leaf;
    for (int q = 0; q < RC_N_Q; ++q)
      rest[q] -= l->err[n * RC_N_Q + q];
    ev->split[n] = 1;
    ++chosen;
  }
  return chosen;
}

/* Replaces each marked panel of the list by its two halves, evaluated. */
static int bisect_marked(rc_eval *ev, grid *g, size_t chosen, const rc_modal *md,
                         const output_factors *of)
{
  leaf_list *l = &ev->leaves, *next = &ev->next;
  if (leaves_reserve(next, l->n + chosen))
    return -1;
  next->n = 0;
  for (size_t n = 0; n < l->n; ++n) {
    if (!ev->split[n]) {
      const size_t m = next->n++;
      next->panel[m] = l->panel[n];
      memcpy(&next->sum[m * RC_N_Q], &l->sum[n * RC_N_Q], RC_N_Q * sizeof(double));
      memcpy(&next->err[m * RC_N_Q], &l->err[n * RC_N_Q], RC_N_Q * sizeof(double));
      continue;
    }
    const int a = grid_halves(g, l->panel[n]);
    if (a < 0)
      return -1;
    leaf_push(next, md, of, g, a);
    leaf_push(next, md, of, g, a + 1);
  }
  const leaf_list t = *l;
  *l = *next, *next = t;
  return 0;
}

/* Room for the ranking of n panels. */
static int rank_reserve(rc_eval *ev, size_t n)
{
  if (n <= ev->rank_cap)
    return 0;
  ranked *r = realloc(ev->rank, n * sizeof *r);
  if (!r)
    return -1;
  ev->rank = r;
  unsigned char *s = realloc(ev->split, n);
  if (!s)
    return -1;
  ev->split = s;
  ev->rank_cap = n;
  return 0;
}

/* The nodes and weights of the panels in use, for rc_eval_grid. */
static int keep_grid(rc_eval *ev, const grid *g)
{
  const size_t n = ev->leaves.n * RC_GK_NODES;
  if (n > ev->out_cap) {
    double *f = realloc(ev->out_freq, n * sizeof *f);
    if (!f)
      return -1;
    ev->out_freq = f;
    double *w = realloc(ev->out_weight, n * sizeof *w);
    if (!w)
      return -1;
    ev->out_weight = w;
    ev->out_cap = n;
  }
  for (size_t k = 0; k < ev->leaves.n; ++k)
    for (size_t j = 0; j < RC_GK_NODES; ++j) {
      const node_data *d = &g->node[(size_t)ev->leaves.panel[k] * RC_GK_NODES + j];
      ev->out_freq[k * RC_GK_NODES + j] = d->freq;
      ev->out_weight[k * RC_GK_NODES + j] = d->weight;
    }
  ev->out_n = n;
  return 0;
}

/* The integrals to the goal: base panels resolved near the poles, then round by round
 * the panels that miss it bisected, until every estimate meets it or the effort is
 * spent. */
static rc_status integrate(rc_eval *ev, grid *g, const rc_modal *md, double *sum, double *err,
                           double *scale)
{
  pole_set poles;
  output_factors of;
  graded_poles(md, &poles);
  output_factors_of(md, &of);
  ev->leaves.n = 0;
  for (size_t i = 0; i < g->n_base; ++i)
    if (add_resolved(&ev->leaves, g, (int)i, &poles, md, &of))
      return RC_ERR_NOMEM;
  for (;;) {
    double tol[RC_N_Q];
    leaves_total(&ev->leaves, sum, err);
    magnitudes(sum, scale);
    int done = 1;
    for (int q = 0; q < RC_N_Q; ++q) {
      if (!isfinite(sum[q]) || !isfinite(err[q]))
        return RC_ERR_GRID;
      tol[q] = 2 * RC_EVAL_TOL * scale[q];
      done &= err[q] <= tol[q];
    }
    if (done)
      return RC_OK;
    if (rank_reserve(ev, ev->leaves.n))
      return RC_ERR_NOMEM;
    const size_t chosen = choose_bisections(ev, g, err, tol);
    if (chosen == 0)
      return RC_OK;   /* the effort is spent: the estimate says so */
    if (bisect_marked(ev, g, chosen, md, &of))
      return RC_ERR_NOMEM;
  }
}

rc_status rc_eval_modal(rc_eval *ev, const rc_modal *md, const rc_conditions *c, rc_result *r)
{
  rc_status s = rc_conditions_check(c);
  if (s != RC_OK)
    return s;
  grid *g = prepare(ev, c, md->params.l_1 + md->params.l_2, ev->refine);
  if (!g)
    return RC_ERR_NOMEM;
  double sum[RC_N_Q], err[RC_N_Q], scale[RC_N_Q];
  s = integrate(ev, g, md, sum, err, scale);
  if (s != RC_OK)
    return s;
  if (keep_grid(ev, g))
    return RC_ERR_NOMEM;
  rc_result out;
  for (int o = 0; o < RC_N_OUTPUTS; ++o)
    out.unweighted[o] = sqrt(c->gd0 * sum[o]);
  out.seat_rms = sqrt(c->gd0 * sum[RC_Q_SEAT_W]);
  out.rail_rms = sqrt(c->gd0 * sum[RC_Q_RAIL_W]);
  int finite = isfinite(out.seat_rms) && isfinite(out.rail_rms);
  for (int o = 0; o < RC_N_OUTPUTS; ++o)
    finite &= isfinite(out.unweighted[o]) != 0;
  if (!finite)
    return RC_ERR_GRID;
  *r = out;
  double worst = 0;
  for (int q = 0; q < RC_N_Q; ++q)
    if (scale[q] > 0)
      worst = fmax(worst, err[q] / scale[q]);
  r->error_estimate = worst / 2;   /* d sqrt(S) / sqrt(S) = dS / 2S */
  r->converged = r->error_estimate <= RC_EVAL_TOL;
  return RC_OK;
}

rc_status rc_eval_run(rc_eval *ev, rc_modal *modal, const rc_params *p, const rc_conditions *c,
                      rc_result *r)
{
  rc_status s = rc_modal_compute(p, modal);
  return s != RC_OK ? s : rc_eval_modal(ev, modal, c, r);
}

size_t rc_eval_grid(const rc_eval *ev, const double **freq_hz, const double **weight_hz)
{
  if (freq_hz)
    *freq_hz = ev->out_n ? ev->out_freq : NULL;
  if (weight_hz)
    *weight_hz = ev->out_n ? ev->out_weight : NULL;
  return ev->out_n;
}

double rc_eval_psd(const rc_modal *md, const rc_conditions *c, rc_output out, double f_hz)
{
  double complex h[RC_NIN];
  const rc_road road = {c->speed_kmh, c->gd0, c->waviness, md->params.l_1 + md->params.l_2,
                        c->coherence_model, c->coherence};
  const double w = 2 * RC_PI * f_hz;
  rc_modal_frf(md, out, f_hz, h);
  const double s = rc_road_response_psd(&road, h, f_hz);
  return rc_output_kinds[out] == RC_KIND_ACCELERATION ? w * w * w * w * s : s;
}
