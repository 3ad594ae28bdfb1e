/* ridecomfort eval, psd, modes, params: the core's numbers on the command line. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_breakdown.h"


/* Model options first, then the command's own (`extra`). */
static int parse_args(int argc, char **argv, rc_cli_model *m, rc_format *fmt,
                      const char *usage, rc_cli_take extra, void *ctx)
{
  const char *const help[] = {usage, m->vehicle_only ? rc_cli_vehicle_help : rc_cli_model_help,
                              NULL};
  return rc_cli_parse_model(argc, argv, help, fmt, m, extra, ctx);
}

/* The modal form of the vehicle, or NULL after a message naming the command. */
static rc_modal *modal_of(const rc_params *p, const char *command)
{
  rc_modal *modal = rc_modal_alloc();
  const rc_status s = modal ? rc_modal_compute(p, modal) : RC_ERR_NOMEM;
  if (s == RC_OK)
    return modal;
  rc_modal_free(modal);
  rc_error("%s: %s", command, rc_strerror(s));
  return NULL;
}

/* "a little uncomfortable, fairly uncomfortable": the ISO 2631-1 Annex C reactions
 * apply to weighted values only, so none for --weighting none. */
static void comfort_text(double a, rc_weighting w, const char *sep, char *buf, size_t size)
{
  const unsigned bands = w == RC_WEIGHT_NONE ? 0 : rc_comfort_bands(a);
  size_t n = 0;
  buf[0] = '\0';
  for (int k = 0; k < RC_N_COMFORT; ++k)
    if (bands & (1u << k))
      n += (size_t)snprintf(buf + n, n < size ? size - n : 0, "%s%s", n ? sep : "",
                            rc_comfort_names[k]);
}

/* ISO 2631-1 8.2 and Annex C: the comfort reactions are for the overall vibration
 * total value (all axes at the seat surface, Wk for the vertical one); the program
 * has the vertical axis only, and the rail is not where the occupant sits. */
const char *rc_cli_comfort_weighting_note(rc_weighting w)
{
  switch (w) {
  case RC_WEIGHT_WB:
    return "Wb is BS 6841's; ISO 2631-1 weights this axis with Wk.";
  case RC_WEIGHT_WK:
    return "Wk is ISO 2631-1's weighting for this axis.";
  case RC_WEIGHT_WD:
    return "Wd is ISO 2631-1's horizontal weighting.";
  default:
    return "Without a weighting Annex C does not apply.";
  }
}

void rc_cli_comfort_basis(rc_weighting w, const char *indent, FILE *out)
{
  fprintf(out,
          "%scomfort reactions (ISO 2631-1 Annex C) are read on the %s-weighted vertical\n"
          "%sr.m.s. at the seat surface z_d. %s\n"
          "%sAnnex C gives them for the overall vibration total value of all axes, of which\n"
          "%sthis is the vertical part. The rail is the seat's mounting point, not where the\n"
          "%soccupant sits: its reaction is guidance only.\n",
          indent, rc_weighting_labels[w], indent, rc_cli_comfort_weighting_note(w), indent,
          indent, indent);
}

size_t rc_cli_triangle_warnings(const rc_triangle *t, const rc_limits *l, const char *sep,
                                char *buf, size_t size)
{
  size_t n = 0;
  buf[0] = '\0';
#define SAY(...)                                                                       \
  n += (size_t)snprintf(buf + n, n < size ? size - n : 0, "%s", n ? sep : ""),         \
  n += (size_t)snprintf(buf + n, n < size ? size - n : 0, __VA_ARGS__)
  for (int w = 0; w < RC_NIN; ++w)
    if (t->travel3[w] > t->travel_limit[w])
      SAY("%s suspension: 3-sigma travel %.1f mm exceeds the %.0f mm limit, bottoming likely",
          rc_wheel_names[w], 1e3 * t->travel3[w], 1e3 * t->travel_limit[w]);
  for (int w = 0; w < RC_NIN; ++w)
    if (t->tyre_ratio3[w] > l->limit_tyre_load_ratio)
      SAY("%s tyre: 3-sigma dynamic load %.2f x static exceeds the limit %.2f, "
          "wheel lift-off likely (P = %.2g)",
          rc_wheel_names[w], t->tyre_ratio3[w], l->limit_tyre_load_ratio, t->liftoff[w]);
  if (t->cushion3 > l->limit_cushion)
    SAY("seat cushion: 3-sigma travel %.1f mm exceeds the %.0f mm limit, bottoming likely",
        1e3 * t->cushion3, 1e3 * l->limit_cushion);
  if (t->seat_sag > l->limit_sag)
    SAY("seat: static sag %.1f mm exceeds the %.0f mm limit", 1e3 * t->seat_sag,
        1e3 * l->limit_sag);
#undef SAY
  return n;
}

static void print_static(const rc_static *st, const rc_limits *l)
{
  printf("  static equilibrium under gravity (g = %g m/s^2), total weight %.1f N:\n", RC_GRAVITY,
         st->weight);
  printf("    %-12s %10s %12s %12s\n", "wheel", "load N", "tyre mm", "spring mm");
  for (int w = 0; w < RC_NIN; ++w)
    printf("    %-12s %10.1f %12.2f %12.2f\n", rc_wheel_names[w], st->wheel_load[w],
           1e3 * st->tyre_defl[w], 1e3 * st->susp_defl[w]);
  printf("    split: front %.2f %%, rear %.2f %%; left %.2f %%, right %.2f %%\n",
         100 * st->front_share, 100 * (1 - st->front_share), 100 * st->left_share,
         100 * (1 - st->left_share));
  printf("    seat sag %.2f mm (limit %.0f mm); engine mounts %.3f, %.3f, %.3f mm\n",
         1e3 * st->seat_sag, 1e3 * l->limit_sag, 1e3 * st->mount_defl[0],
         1e3 * st->mount_defl[1], 1e3 * st->mount_defl[2]);
  printf("    (compressions positive)\n");
}

static void print_triangle(const rc_result *r, const rc_triangle *t, const rc_static *st,
                           const rc_limits *l)
{
  printf("  road holding (weighting-free; lift-off = Gaussian P(dynamic load > static)):\n");
  printf("    %-12s %11s %9s %13s %12s\n", "wheel", "dyn. N rms", "ratio", "3-sigma ratio",
         "P(lift-off)");
  for (int w = 0; w < RC_NIN; ++w)
    printf("    %-12s %11.1f %9.4f %13.4f %12.3g\n", rc_wheel_names[w],
           r->unweighted[RC_OUT_TYRE_LOAD_1 + w], r->unweighted[RC_OUT_TYRE_LOAD_RATIO_1 + w],
           t->tyre_ratio3[w], t->liftoff[w]);
  printf("    (static loads %.0f, %.0f, %.0f, %.0f N; ratio limit %g at 3 sigma)\n",
         st->wheel_load[0], st->wheel_load[1], st->wheel_load[2], st->wheel_load[3],
         l->limit_tyre_load_ratio);
  printf("  working space (weighting-free):\n");
  printf("    %-22s %9s %12s %9s\n", "", "mm r.m.s.", "mm 3-sigma", "limit mm");
  for (int w = 0; w < RC_NIN; ++w) {
    char what[32];
    snprintf(what, sizeof what, "travel %s", rc_wheel_names[w]);
    printf("    %-22s %9.2f %12.2f %9.0f\n", what, 1e3 * r->unweighted[RC_OUT_TRAVEL_1 + w],
           1e3 * t->travel3[w], 1e3 * t->travel_limit[w]);
  }
  printf("    %-22s %9.2f %12.2f %9.0f\n", "seat cushion", 1e3 * r->unweighted[RC_OUT_CUSHION],
         1e3 * t->cushion3, 1e3 * l->limit_cushion);
  for (int k = 0; k < 3; ++k) {
    char what[32];
    snprintf(what, sizeof what, "engine mount %d", k + 1);
    printf("    %-22s %9.3f %12.3f\n", what, 1e3 * r->unweighted[RC_OUT_MOUNT_DEFL_1 + k],
           3e3 * r->unweighted[RC_OUT_MOUNT_DEFL_1 + k]);
  }
  char warn[2048];
  if (rc_cli_triangle_warnings(t, l, "\n    ", warn, sizeof warn))
    printf("  LIMIT EXCEEDED:\n    %s\n", warn);
  else
    printf("  every 3-sigma value within its limit\n");
}

static void print_text(const rc_cli_model *m, const rc_conditions *c, const rc_result *r,
                       const rc_static *st)
{
  char seat[160], rail[160];
  const rc_weighting w = c->weighting;
  comfort_text(r->seat_rms, w, ", ", seat, sizeof seat);
  comfort_text(r->rail_rms, w, ", ", rail, sizeof rail);
  char road[32], coh[RC_NUM_SIZE + 16];
  const char in_class = rc_road_class_range(c->gd0);
  if (!strcmp(m->road, "custom") && in_class)
    snprintf(road, sizeof road, "custom, in class %c", in_class);
  else
    snprintf(road, sizeof road, "%s", m->road);
  coh[0] = '\0';
  if (c->coherence_model == RC_COHERENCE_CONSTANT) {
    char num[RC_NUM_SIZE];
    snprintf(coh, sizeof coh, ", coherence %s", rc_num(num, c->coherence));
  }
  printf("%g km/h, road %s (G_d(n0) = %.3g m^3 per cycle/m, w = %g%s), %s, %g-%g Hz\n",
         c->speed_kmh, road, c->gd0, c->waviness, coh, rc_weighting_labels[w], c->f1, c->f2);
  const char *wl = rc_weighting_labels[w];
  if (w == RC_WEIGHT_NONE)
    strcpy(seat, "(no comfort reaction without a weighting)"), strcpy(rail, seat);
  printf("  seat  %.4f m/s^2 r.m.s. (%s)  %s\n", r->seat_rms, wl, seat);
  printf("  rail  %.4f m/s^2 r.m.s. (%s)  %s%s\n", r->rail_rms, wl, rail,
         w == RC_WEIGHT_NONE ? "" : " (guidance only)");
  if (w != RC_WEIGHT_NONE)
    rc_cli_comfort_basis(w, "  ", stdout);
  printf("  unweighted r.m.s.:\n");
  for (int o = 0; o < RC_N_ACC_OUTPUTS; ++o)
    printf("    %-8s %7.4f %s\n", rc_output_names[o], r->unweighted[o], rc_output_units[o]);
  rc_triangle t;
  rc_triangle_of(r, st, &m->limits, &t);
  print_triangle(r, &t, st, &m->limits);
}

static void print_csv_header(void)
{
  printf("speed_kmh,road,gd0_m3,waviness,weighting,f1_hz,f2_hz,seat_rms,rail_rms,"
         "seat_comfort,rail_comfort_guidance");
  for (int o = 0; o < RC_N_OUTPUTS; ++o)
    printf(",%s_unweighted", rc_output_names[o]);
  printf(",coherence");
  for (int w = 1; w <= RC_NIN; ++w)
    printf(",static_load_%d", w);
  printf(",front_share,left_share,seat_sag_m");
  for (int w = 1; w <= RC_NIN; ++w)
    printf(",liftoff_%d", w);
  for (int w = 1; w <= RC_NIN; ++w)
    printf(",travel_3sigma_%d", w);
  printf(",cushion_3sigma,exceeded\n");
}

static void exceeded_names(unsigned bits, const char *sep, char *buf, size_t size)
{
  size_t n = 0;
  buf[0] = '\0';
  for (size_t k = 0; k < RC_N_LIMITS; ++k)
    if (bits & (1u << k))
      n += (size_t)snprintf(buf + n, n < size ? size - n : 0, "%s%s", n ? sep : "",
                            rc_limit_table[k].name);
}

static void print_csv(const rc_cli_model *m, const rc_conditions *c, const rc_result *r,
                      const rc_static *st)
{
  char seat[160], rail[160], n[9][RC_NUM_SIZE];
  comfort_text(r->seat_rms, c->weighting, ";", seat, sizeof seat);
  comfort_text(r->rail_rms, c->weighting, ";", rail, sizeof rail);
  printf("%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s", rc_num(n[0], c->speed_kmh), m->road,
         rc_num(n[1], c->gd0), rc_num(n[2], c->waviness), rc_weighting_names[c->weighting],
         rc_num(n[3], c->f1), rc_num(n[4], c->f2), rc_num(n[5], r->seat_rms),
         rc_num(n[6], r->rail_rms), seat, rail);
  for (int o = 0; o < RC_N_OUTPUTS; ++o)
    printf(",%s", rc_num(n[7], r->unweighted[o]));
  printf(",%s", rc_cli_coherence_text(c, n[8]));
  rc_triangle t;
  rc_triangle_of(r, st, &m->limits, &t);
  for (int w = 0; w < RC_NIN; ++w)
    printf(",%s", rc_num(n[7], st->wheel_load[w]));
  printf(",%s", rc_num(n[7], st->front_share));
  printf(",%s", rc_num(n[7], st->left_share));
  printf(",%s", rc_num(n[7], st->seat_sag));
  for (int w = 0; w < RC_NIN; ++w)
    printf(",%s", rc_num(n[7], t.liftoff[w]));
  for (int w = 0; w < RC_NIN; ++w)
    printf(",%s", rc_num(n[7], t.travel3[w]));
  char ex[256];
  exceeded_names(t.exceeded, ";", ex, sizeof ex);
  printf(",%s,%s\n", rc_num(n[7], t.cushion3), ex);
}

/* The comfort reactions of a weighted r.m.s., as JSON names (none unweighted). */
static void json_comfort(rc_buf *b, double a, rc_weighting w)
{
  rc_json_names(b, w == RC_WEIGHT_NONE ? 0 : rc_comfort_bands(a), rc_comfort_names,
                RC_N_COMFORT);
}

static void json_conditions(rc_buf *b, const rc_cli_model *m, const rc_conditions *c)
{
  rc_buf_puts(b, "{");
  rc_json_key(b, "speed_kmh");
  rc_json_num(b, c->speed_kmh);
  rc_buf_puts(b, ", ");
  rc_json_key(b, "road");
  rc_json_str(b, m->road);
  rc_json_member_num(b, "gd0_m3", c->gd0);
  rc_json_member_num(b, "waviness", c->waviness);
  rc_buf_puts(b, ", ");
  rc_json_key(b, "weighting");
  rc_json_str(b, rc_weighting_names[c->weighting]);
  rc_buf_puts(b, ", ");
  rc_json_key(b, "band_hz");
  rc_json_array(b, (const double[]){c->f1, c->f2}, 2);
}

/* Which weighting and point the comfort reactions are read on (ISO 2631-1 Annex C). */
static void json_comfort_basis(rc_buf *b, const rc_conditions *c, const rc_result *r)
{
  rc_json_member_num(b, "seat_rms", r->seat_rms);
  rc_json_member_num(b, "rail_rms", r->rail_rms);
  rc_buf_puts(b, ", \"comfort\": {\"seat\": ");
  json_comfort(b, r->seat_rms, c->weighting);
  rc_buf_puts(b, ", \"rail\": ");
  json_comfort(b, r->rail_rms, c->weighting);
  rc_buf_puts(b, "}, \"comfort_basis\": {\"standard\": \"ISO 2631-1 Annex C\", ");
  rc_json_key(b, "weighting");
  rc_json_str(b, rc_weighting_names[c->weighting]);
  rc_buf_puts(b, ", \"axis\": \"vertical only; Annex C is for the overall vibration total "
                 "value\", \"seat\": \"seat surface z_d\", \"rail\": \"guidance only\"}");
}

static void json_unweighted(rc_buf *b, const rc_conditions *c, const rc_result *r)
{
  rc_buf_puts(b, ", \"unweighted\": {");
  for (int o = 0; o < RC_N_OUTPUTS; ++o) {
    rc_buf_puts(b, o ? ", " : "");
    rc_json_key(b, rc_output_names[o]);
    rc_json_num(b, r->unweighted[o]);
  }
  rc_buf_puts(b, "}, \"coherence\": ");
  if (c->coherence_model == RC_COHERENCE_CONSTANT)
    rc_json_num(b, c->coherence);
  else
    rc_json_str(b, "paper");
}

static void json_static(rc_buf *b, const rc_static *st)
{
  rc_buf_puts(b, ", \"static\": {");
  rc_json_key(b, "weight_n");
  rc_json_num(b, st->weight);
  const struct { const char *key; const double *v; size_t n; } arrays[] = {
      {"wheel_load_n", st->wheel_load, RC_NIN}, {"tyre_defl_m", st->tyre_defl, RC_NIN},
      {"susp_defl_m", st->susp_defl, RC_NIN},   {"mount_defl_m", st->mount_defl, 3}};
  for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; ++k) {
    rc_buf_puts(b, ", ");
    rc_json_key(b, arrays[k].key);
    rc_json_array(b, arrays[k].v, arrays[k].n);
  }
  rc_json_member_num(b, "seat_sag_m", st->seat_sag);
  rc_json_member_num(b, "front_share", st->front_share);
  rc_json_member_num(b, "left_share", st->left_share);
  rc_buf_puts(b, "}");
}

/* The 3-sigma values, lift-off probabilities and limits (issue: the triangle). */
static void json_triangle(rc_buf *b, const rc_cli_model *m, const rc_result *r,
                          const rc_static *st)
{
  rc_triangle t;
  rc_triangle_of(r, st, &m->limits, &t);
  rc_buf_puts(b, ", \"three_sigma\": {\"travel_m\": ");
  rc_json_array(b, t.travel3, RC_NIN);
  rc_buf_puts(b, ", \"tyre_load_ratio\": ");
  rc_json_array(b, t.tyre_ratio3, RC_NIN);
  rc_json_member_num(b, "cushion_m", t.cushion3);
  rc_buf_puts(b, "}, \"liftoff\": ");
  rc_json_array(b, t.liftoff, RC_NIN);
  rc_buf_puts(b, ", \"limits\": {");
  for (size_t k = 0; k < RC_N_LIMITS; ++k) {
    rc_buf_puts(b, k ? ", " : "");
    rc_json_key(b, rc_limit_table[k].name);
    rc_json_num(b, *rc_limits_at((rc_limits *)&m->limits, k));
  }
  rc_buf_puts(b, "}, \"exceeded\": [");
  const char *sep = "";
  for (size_t k = 0; k < RC_N_LIMITS; ++k)
    if (t.exceeded & (1u << k)) {
      rc_buf_puts(b, sep);
      rc_json_str(b, rc_limit_table[k].name);
      sep = ", ";
    }
  rc_buf_puts(b, "]");
}

/* One speed's object, left open: the caller may add the breakdown, then closes it. */
static void json_eval(rc_buf *b, const rc_cli_model *m, const rc_conditions *c,
                      const rc_result *r, const rc_static *st)
{
  json_conditions(b, m, c);
  json_comfort_basis(b, c, r);
  json_unweighted(b, c, r);
  json_static(b, st);
  json_triangle(b, m, r, st);
}

static const char eval_usage[] =
    "Usage: ridecomfort eval [MODEL OPTION]... [--format text|csv|json]\n"
    "Weighted seat and seat-rail acceleration r.m.s. (with their ISO 2631-1 Annex C\n"
    "comfort reactions, read on the seat surface's vertical axis; the rail's as guidance\n"
    "only), the unweighted r.m.s. of every output, and the other two corners of\n"
    "the triangle: road holding (dynamic tyre loads, load ratios, lift-off probability)\n"
    "and working space (suspension, cushion and engine-mount travel, 3-sigma against\n"
    "the limits of the parameter file), with the static loads. --speed may be a list.\n"
    "  --breakdown[=OUTPUTS]  also where each mean square comes from (text or json):\n"
    "                 its share in frequency bands, by mode and by wheel input, and the\n"
    "                 cumulative r.m.s.; OUTPUTS seat,rail by default (weighted; any\n"
    "                 other output unweighted)\n"
    "  --bands F0:F1:...  band edges in Hz (implies --breakdown), within --band; the\n"
    "                 last band runs to the end of --band. Default 0.5:6:30 (primary\n"
    "                 ride, secondary ride, above), clipped to --band; at most 8 bands\n\n";

/* The derived checks of the design (rc_health_check), one warning line each. */
static void warn_health(const rc_modal *modal, const rc_static *st)
{
  rc_mode modes[RC_NDOF];
  rc_modal_modes(modal, modes);
  rc_health h;
  rc_health_check(modes, st, &h);
  for (size_t i = 0; i < h.n; ++i) {
    const rc_health_finding *f = &h.findings[i];
    const char *sp = *f->unit ? " " : "";
    rc_error("eval: warning: %s is %.3g%s%s, %s %g%s%s: unusual for a road vehicle", f->quantity,
             f->value, sp, f->unit, f->above ? "above" : "below", f->limit, sp, f->unit);
  }
}

typedef struct {
  int on;
  rc_output outputs[RC_N_OUTPUTS];
  size_t n_outputs;
  const char *bands;   /* --bands text, parsed once --band is known */
} breakdown_options;

static int eval_option(void *ctx, int argc, char **argv, int *i)
{
  breakdown_options *o = ctx;
  int bad = 0;
  const char *v;
  if (!strcmp(argv[*i], "--breakdown"))
    return o->on = 1;
  if (!strncmp(argv[*i], "--breakdown=", 12)) {
    o->on = 1;
    return rc_io_outputs("--breakdown", argv[*i] + 12, o->outputs, &o->n_outputs) ? -1 : 1;
  }
  if ((v = rc_cli_value("--bands", argc, argv, i, &bad)))
    return o->on = 1, o->bands = v, 1;
  return bad ? -1 : 0;
}

/* The breakdowns of every speed and output, bd[speed * n_outputs + output]; NULL
 * after a message. */
static rc_breakdown *eval_breakdowns(const rc_cli_model *m, const breakdown_options *o,
                                     const rc_bands *bands, const rc_modal *modal)
{
  rc_breakdown *bd = calloc(m->n_speeds * o->n_outputs, sizeof *bd);
  rc_eval *ev = rc_eval_alloc();
  rc_status s = bd && ev ? RC_OK : RC_ERR_NOMEM;
  for (size_t k = 0; s == RC_OK && k < m->n_speeds; ++k) {
    rc_conditions c = m->cond;
    c.speed_kmh = m->speeds[k];
    for (size_t j = 0; s == RC_OK && j < o->n_outputs; ++j)
      s = rc_breakdown_compute(ev, modal, &c, bands, o->outputs[j], &bd[k * o->n_outputs + j]);
  }
  rc_eval_free(ev);
  if (s != RC_OK) {
    rc_error("eval: breakdown: %s", rc_strerror(s));
    free(bd);
    return NULL;
  }
  return bd;
}

/* The paper's claim for each weighted output of the breakdown, when the speeds rise:
 * one sentence each (rc_breakdown_verdict). */
static void print_claims(const rc_cli_model *m, const breakdown_options *o, const rc_breakdown *bd)
{
  const int band = rc_breakdown_secondary_band(&bd[0].bands);
  if (m->n_speeds < 2 || m->n_speeds > RC_BANDS_CLAIM_MAX || band < 0)
    return;
  for (size_t j = 0; j < o->n_outputs; ++j) {
    if (o->outputs[j] != RC_OUT_SEAT && o->outputs[j] != RC_OUT_RAIL)
      continue;
    double share[RC_BANDS_CLAIM_MAX];
    for (size_t k = 0; k < m->n_speeds; ++k) {
      const rc_breakdown *b = &bd[k * o->n_outputs + j];
      share[k] = b->total > 0 ? b->band[band] / b->total : 0;
    }
    char what[96], verdict[1024];
    snprintf(what, sizeof what, "the %s's %s mean square", rc_output_descriptions[o->outputs[j]],
             rc_weighting_labels[bd[j].weighting]);
    if (rc_breakdown_verdict(what, m->speeds, share, m->n_speeds, bd[0].bands.edge[band],
                             bd[0].bands.edge[band + 1], verdict, sizeof verdict) >= 0)
      printf("secondary ride, %s: %s\n", rc_output_names[o->outputs[j]], verdict);
  }
}

/* --bands against the evaluation band; RC_EXIT_OK or RC_EXIT_USAGE after a message. */
static int eval_bands(const rc_cli_model *m, const breakdown_options *o, rc_bands *bands)
{
  rc_bands_default(bands, m->cond.f1, m->cond.f2);
  if (o->on && m->n_speeds && o->bands) {
    const rc_status s = rc_bands_parse(o->bands, m->cond.f1, m->cond.f2, bands);
    if (s != RC_OK) {
      rc_error("--bands: '%s' %s: edges in Hz separated by ':', increasing, within "
               "--band %g-%g Hz, at most %d bands", o->bands,
               s == RC_ERR_NUMBER ? "is not a list of numbers" : "is out of range",
               m->cond.f1, m->cond.f2, RC_BANDS_MAX);
      return RC_EXIT_USAGE;
    }
  }
  return RC_EXIT_OK;
}

/* What eval computed: the results at each speed, the static equilibrium and, with
 * --breakdown, n_outputs breakdowns a speed. */
typedef struct {
  rc_result results[RC_MAX_SPEEDS];
  rc_static st;
  rc_breakdown *bd;
} eval_run;

static int eval_parse(int argc, char **argv, rc_cli_model *m, rc_format *fmt,
                      breakdown_options *bo, rc_bands *bands)
{
  rc_cli_model_init(m);
  m->max_speeds = RC_MAX_SPEEDS;
  *bo = (breakdown_options){0, {RC_OUT_SEAT, RC_OUT_RAIL}, 2, NULL};
  const int status = parse_args(argc, argv, m, fmt, eval_usage, eval_option, bo);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (eval_bands(m, bo, bands) != RC_EXIT_OK)
    return RC_EXIT_USAGE;
  if (bo->on && *fmt == RC_FMT_CSV) {
    rc_error("eval: --breakdown has no csv form: use --format text or json");
    return RC_EXIT_USAGE;
  }
  return RC_CLI_CONTINUE;
}

/* The r.m.s. at every speed (one modal form), the health warnings and breakdowns. */
static int eval_compute(const rc_cli_model *m, const breakdown_options *bo, const rc_bands *bands,
                        eval_run *run)
{
  rc_modal *modal = modal_of(&m->params, "eval");
  if (!modal)
    return RC_EXIT_FAILURE;
  rc_eval *ev = rc_eval_alloc();
  rc_status s = ev ? RC_OK : RC_ERR_NOMEM;
  for (size_t k = 0; s == RC_OK && k < m->n_speeds; ++k) {
    rc_conditions c = m->cond;
    c.speed_kmh = m->speeds[k];
    s = rc_eval_modal(ev, modal, &c, &run->results[k]);
  }
  rc_eval_free(ev);
  run->st = *rc_modal_static(modal);
  warn_health(modal, &run->st);
  run->bd = s == RC_OK && bo->on ? eval_breakdowns(m, bo, bands, modal) : NULL;
  rc_modal_free(modal);
  if (s != RC_OK) {
    rc_error("eval: %s", rc_strerror(s));
    return RC_EXIT_FAILURE;
  }
  if (bo->on && !run->bd)
    return RC_EXIT_FAILURE;
  for (size_t k = 0; k < m->n_speeds; ++k)
    if (!run->results[k].converged)
      rc_error("eval: warning: at %g km/h the frequency integral did not converge to 1e-6; "
               "estimated relative error %.2g", m->speeds[k], run->results[k].error_estimate);
  return RC_EXIT_OK;
}

static void eval_emit_text(const rc_cli_model *m, const breakdown_options *bo, const eval_run *run)
{
  for (size_t k = 0; k < m->n_speeds; ++k) {
    rc_conditions c = m->cond;
    c.speed_kmh = m->speeds[k];
    print_text(m, &c, &run->results[k], &run->st);
    for (size_t j = 0; run->bd && j < bo->n_outputs; ++j)
      rc_cli_breakdown_text(stdout, &run->bd[k * bo->n_outputs + j]);
  }
  print_static(&run->st, &m->limits);
  if (run->bd)
    print_claims(m, bo, run->bd);
}

static void eval_emit_csv(const rc_cli_model *m, const eval_run *run)
{
  print_csv_header();
  for (size_t k = 0; k < m->n_speeds; ++k) {
    rc_conditions c = m->cond;
    c.speed_kmh = m->speeds[k];
    print_csv(m, &c, &run->results[k], &run->st);
  }
}

/* One object, or an array of one a speed; written whole, or not at all. */
static int eval_emit_json(const rc_cli_model *m, const breakdown_options *bo, const eval_run *run)
{
  rc_buf json;
  rc_buf_init(&json);
  rc_buf_puts(&json, m->n_speeds > 1 ? "[" : "");
  for (size_t k = 0; k < m->n_speeds; ++k) {
    rc_conditions c = m->cond;
    c.speed_kmh = m->speeds[k];
    rc_buf_puts(&json, k ? ", " : "");
    json_eval(&json, m, &c, &run->results[k], &run->st);
    if (run->bd) {
      rc_buf_puts(&json, ", \"breakdown\": [");
      for (size_t j = 0; j < bo->n_outputs; ++j) {
        rc_buf_puts(&json, j ? ", " : "");
        rc_cli_breakdown_json(&json, &run->bd[k * bo->n_outputs + j]);
      }
      rc_buf_puts(&json, "]");
    }
    rc_buf_puts(&json, "}");
  }
  rc_buf_puts(&json, m->n_speeds > 1 ? "]\n" : "\n");
  const int ok = !json.failed;
  if (ok)
    fputs(json.data, stdout);
  else
    rc_error("eval: %s", rc_strerror(RC_ERR_NOMEM));
  rc_buf_free(&json);
  return ok ? RC_EXIT_OK : RC_EXIT_FAILURE;
}

int rc_cmd_eval(int argc, char **argv)
{
  rc_cli_model m;
  rc_format fmt = RC_FMT_TEXT;
  breakdown_options bo;
  rc_bands bands;
  int status = eval_parse(argc, argv, &m, &fmt, &bo, &bands);
  if (status != RC_CLI_CONTINUE)
    return status;
  eval_run run = {.bd = NULL};
  status = eval_compute(&m, &bo, &bands, &run);
  if (status == RC_EXIT_OK && fmt == RC_FMT_TEXT)
    eval_emit_text(&m, &bo, &run);
  else if (status == RC_EXIT_OK && fmt == RC_FMT_CSV)
    eval_emit_csv(&m, &run);
  else if (status == RC_EXIT_OK)
    status = eval_emit_json(&m, &bo, &run);
  free(run.bd);
  if (status == RC_EXIT_OK && ferror(stdout))
    status = RC_EXIT_FAILURE;
  return status;
}

/* ------------------------------------------------------------------ psd */

typedef struct {
  rc_output outputs[RC_N_OUTPUTS];
  size_t n_outputs;
  double points;
} psd_options;

static int psd_option(void *ctx, int argc, char **argv, int *i)
{
  psd_options *o = ctx;
  int bad = 0;
  const char *v;
  if ((v = rc_cli_value("--output", argc, argv, i, &bad)))
    return rc_io_outputs("--output", v, o->outputs, &o->n_outputs) ? -1 : 1;
  if (!bad && (v = rc_cli_value("--points", argc, argv, i, &bad))) {
    if (rc_cli_number("--points", v, &o->points))
      return -1;
    if (!(o->points >= 2 && o->points <= 100000 && o->points == floor(o->points))) {
      rc_error("--points: '%s' must be a whole number from 2 to 100000", v);
      return -1;
    }
    return 1;
  }
  return bad ? -1 : 0;
}

static const char psd_usage[] =
    "Usage: ridecomfort psd [MODEL OPTION]... [--output seat,rail,...] [--points N]\n"
    "CSV of the PSD of each output at N (default 400) log-spaced frequencies over the\n"
    "band; accelerations also weighted, in a column NAME_WEIGHTING: translations (m/s^2)\n"
    "with the chosen weighting, roll and pitch (rad/s^2) with ISO 2631-1's rotational\n"
    "We (NAME_we), Wb, Wk and Wd being weightings for translation.\n"
    "PSDs are one-sided, in the output's unit squared per Hz: (m/s^2)^2/Hz,\n"
    "(rad/s^2)^2/Hz for rotations, m^2/Hz for travel, cushion and mount deflections,\n"
    "N^2/Hz for tyre loads, 1/Hz for load ratios.\n";

/* Wb, Wk and Wd (ISO 2631 / BS 6841) are for translational acceleration (m/s^2); roll
 * and pitch (rad/s^2) take ISO 2631-1's rotational weighting We instead, unless the
 * weighting is none. */
typedef enum { COLUMN_NONE, COLUMN_CHOSEN, COLUMN_ROTATIONAL } weighted_column_kind;

static weighted_column_kind weighted_column(rc_output o, rc_weighting w)
{
  if (rc_output_kinds[o] != RC_KIND_ACCELERATION)
    return COLUMN_NONE;
  if (!strcmp(rc_output_units[o], "m/s^2"))
    return COLUMN_CHOSEN;
  return w == RC_WEIGHT_NONE ? COLUMN_CHOSEN : COLUMN_ROTATIONAL;
}

/* psd's help: the usage, then the outputs from their table. */
static const char *psd_help(void)
{
  static char text[sizeof psd_usage + 512];
  const char *words[RC_N_OUTPUTS + 2];
  for (int k = 0; k < RC_N_OUTPUTS; ++k)
    words[k] = rc_output_names[k];
  words[RC_N_OUTPUTS] = "or";
  words[RC_N_OUTPUTS + 1] = "all";
  size_t len = (size_t)snprintf(text, sizeof text, "%s", psd_usage);
  rc_cli_wrap(text + len, sizeof text - len, "Outputs:", words, RC_N_OUTPUTS + 2, 9, 80);
  if (strlen(text) + 1 < sizeof text)
    strcat(text, "\n");
  return text;
}

/* psd's frequency of sample i. */
static double psd_freq(const rc_conditions *c, size_t i, size_t n)
{
  return c->f1 * pow(c->f2 / c->f1, (double)i / (double)(n - 1));
}

/* Every value psd would print is finite; else says which is not (before any output). */
static int psd_check_finite(const rc_modal *modal, const rc_conditions *c, const psd_options *o)
{
  for (size_t i = 0; i < (size_t)o->points; ++i)
    for (size_t k = 0; k < o->n_outputs; ++k) {
      const double f = psd_freq(c, i, (size_t)o->points);
      const double w = rc_weighting_magnitude(c->weighting, f);
      const double v = rc_eval_psd(modal, c, o->outputs[k], f);
      if (!isfinite(v) || !isfinite(v * w * w)) {
        rc_error("psd: the PSD of %s at %.6g Hz is not finite", rc_output_names[o->outputs[k]],
                 f);
        return -1;
      }
    }
  return 0;
}

int rc_cmd_psd(int argc, char **argv)
{
  rc_cli_model m;
  psd_options o = {{RC_OUT_SEAT, RC_OUT_RAIL}, 2, 400};
  rc_cli_model_init(&m);
  int status = parse_args(argc, argv, &m, NULL, psd_help(), psd_option, &o);
  if (status != RC_CLI_CONTINUE)
    return status;
  rc_modal *modal = modal_of(&m.params, "psd");
  if (!modal)
    return RC_EXIT_FAILURE;
  if (psd_check_finite(modal, &m.cond, &o)) {
    rc_modal_free(modal);
    return RC_EXIT_FAILURE;
  }
  const char *wname = rc_weighting_names[m.cond.weighting];
  printf("f_hz");
  for (size_t k = 0; k < o.n_outputs; ++k) {
    printf(",%s", rc_output_names[o.outputs[k]]);
    const weighted_column_kind col = weighted_column(o.outputs[k], m.cond.weighting);
    if (col != COLUMN_NONE)
      printf(",%s_%s", rc_output_names[o.outputs[k]], col == COLUMN_ROTATIONAL ? "we" : wname);
  }
  putchar('\n');
  const size_t n = (size_t)o.points;
  for (size_t i = 0; i < n; ++i) {
    const double f = psd_freq(&m.cond, i, n);
    const double w = rc_weighting_magnitude(m.cond.weighting, f);
    const double we = rc_weighting_rotational_magnitude(f);
    printf("%.10g", f);
    for (size_t k = 0; k < o.n_outputs; ++k) {
      const double psd = rc_eval_psd(modal, &m.cond, o.outputs[k], f);
      printf(",%.10g", psd);
      const weighted_column_kind col = weighted_column(o.outputs[k], m.cond.weighting);
      if (col != COLUMN_NONE)
        printf(",%.10g", psd * (col == COLUMN_ROTATIONAL ? we * we : w * w));
    }
    putchar('\n');
  }
  rc_modal_free(modal);
  return ferror(stdout) ? RC_EXIT_FAILURE : RC_EXIT_OK;
}

/* ---------------------------------------------------------------- modes */

static const char modes_usage[] =
    "Usage: ridecomfort modes [VEHICLE OPTION]... [--format text|csv|json]\n"
    "The 13 modes from the eigenproblem of the state-space form: damped natural\n"
    "frequency, undamped natural frequency, damping ratio, and the DOF holding the\n"
    "largest share of the mode's kinetic energy.\n\n";

int rc_cmd_modes(int argc, char **argv)
{
  rc_cli_model m;
  rc_format fmt = RC_FMT_TEXT;
  rc_cli_model_init(&m);
  m.vehicle_only = 1;
  int status = parse_args(argc, argv, &m, &fmt, modes_usage, NULL, NULL);
  if (status != RC_CLI_CONTINUE)
    return status;
  rc_modal *modal = modal_of(&m.params, "modes");
  if (!modal)
    return RC_EXIT_FAILURE;
  rc_mode modes[RC_NDOF];
  rc_modal_modes(modal, modes);
  rc_modal_free(modal);
  if (fmt == RC_FMT_TEXT)
    printf("mode   damped Hz  natural Hz  damping  dominant DOF (energy share)\n");
  else if (fmt == RC_FMT_CSV)
    printf("mode,damped_hz,natural_hz,damping_ratio,dominant_dof,energy_share\n");
  else
    putchar('[');
  for (int k = 0; k < RC_NDOF; ++k) {
    const rc_mode *md = &modes[k];
    const char *dof = rc_dof_names[md->dominant_dof];
    if (fmt == RC_FMT_TEXT)
    {
      char damped[16];
      snprintf(damped, sizeof damped, md->freq_hz > 0 ? "%9.3f" : "overdamped", md->freq_hz);
      printf("%4d  %10s  %10.3f  %7.3f  %-8s (%.0f %%)\n", k + 1, damped, md->natural_hz,
             md->damping_ratio, dof, 100 * md->energy_share);
    }
    else if (fmt == RC_FMT_CSV)
      printf("%d,%.10g,%.10g,%.10g,%s,%.6g\n", k + 1, md->freq_hz, md->natural_hz,
             md->damping_ratio, dof, md->energy_share);
    else
      printf("%s{\"mode\": %d, \"damped_hz\": %.10g, \"natural_hz\": %.10g, "
             "\"damping_ratio\": %.10g, \"dominant_dof\": \"%s\", \"energy_share\": %.6g}",
             k ? ", " : "", k + 1, md->freq_hz, md->natural_hz, md->damping_ratio, dof,
             md->energy_share);
  }
  if (fmt == RC_FMT_JSON)
    printf("]\n");
  return ferror(stdout) ? RC_EXIT_FAILURE : RC_EXIT_OK;
}

/* --------------------------------------------------------------- params */

typedef struct {
  int dump;
} params_options;

static int params_option(void *ctx, int argc, char **argv, int *i)
{
  (void)argc;
  if (!strcmp(argv[*i], "--dump")) {
    ((params_options *)ctx)->dump = 1;
    return 1;
  }
  return 0;
}

static const char params_usage[] =
    "Usage: ridecomfort params [VEHICLE OPTION]... [--dump]\n"
    "List every parameter with its value, unit and meaning; --dump writes instead a\n"
    "complete parameter file (ridecomfort-params(5)) that reads back identically.\n\n";

int rc_cmd_params(int argc, char **argv)
{
  rc_cli_model m;
  params_options o = {0};
  rc_cli_model_init(&m);
  m.vehicle_only = 1;
  int status = parse_args(argc, argv, &m, NULL, params_usage, params_option, &o);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (o.dump) {
    rc_buf b;
    rc_buf_init(&b);
    rc_cli_params_text_named(&b, &m.params, m.name);
    if (b.data)
      fputs(b.data, stdout);
    const int failed = b.failed;
    rc_buf_free(&b);
    return failed ? (rc_error("out of memory"), RC_EXIT_FAILURE) : RC_EXIT_OK;
  }
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    const rc_param_info *pi = &rc_param_table[i];
    const double v = rc_params_get(&m.params, i);
    printf("%-5s %12.6g %-7s %s; allowed %g..%g, typical %g..%g\n", pi->name, v, pi->unit,
           pi->description, rc_param_ranges[i].hard_min, rc_param_ranges[i].hard_max,
           rc_param_ranges[i].typical_min, rc_param_ranges[i].typical_max);
  }
  return ferror(stdout) ? RC_EXIT_FAILURE : RC_EXIT_OK;
}
