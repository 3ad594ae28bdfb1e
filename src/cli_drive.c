/* ridecomfort drive: the model at constant speed along a road profile with events, its
 * time history, and the dose measures of ISO 2631-1 and Directive 2002/44/EC (issue 13). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "buf.h"
#include "cli_figure.h"
#include "cli_io.h"
#include "cli_road.h"
#include "provenance.h"

static const char drive_usage[] =
    "Usage: ridecomfort drive [OPTION]... [-o FILE.csv]\n"
    "Drive the model at constant speed along a road: a synthesised ISO 8608 road (the\n"
    "model options' class), a measured --profile, or a flat road with --event obstacles.\n"
    "The rear wheels follow the front ones L/v later; the car starts in static\n"
    "equilibrium. Prints, for seat and rail, the weighted a_w, MTVV (1 s running r.m.s.),\n"
    "MTVV/a_w, VDV, crest factor and peak (ISO 2631-1); with --exposure, A(8) and VDV\n"
    "against Directive 2002/44/EC and the ISO 2631-1 Annex B caution zone.\n\n"
    "  -o FILE              write the time history as CSV: time (s), each --output's\n"
    "                       acceleration, then seat_w, seat_rms, rail_w, rail_rms (weighted\n"
    "                       and 1 s running r.m.s.)\n"
    "      --output LIST    outputs for -o, comma-separated (default seat,rail; 'all')\n"
    "      --rate HZ        sample rate (default 1000)\n"
    "      --exposure H     daily exposure in hours, for A(8) and the daily VDV\n\n";

typedef struct {
  rc_cli_road road;
  double rate, exposure;
  rc_output outs[RC_N_OUTPUTS];
  size_t n_outs;
  const char *out_path;
  int argc;      /* the command line, for the file's provenance */
  char **argv;
} drive_options;

static int drive_option(void *ctx, int argc, char **argv, int *i)
{
  drive_options *o = ctx;
  int bad = 0, r = rc_cli_road_option(&o->road, argc, argv, i);
  const char *v;
  if (r)
    return r;
  if ((v = rc_cli_value("-o", argc, argv, i, &bad)))
    return o->out_path = v, 1;
  if ((v = rc_cli_value("--output", argc, argv, i, &bad)))
    return rc_io_outputs("--output", v, o->outs, &o->n_outs) ? -1 : 1;
  if ((v = rc_cli_value("--rate", argc, argv, i, &bad)))
    return rc_cli_number_in("--rate", v, 20, 100000, "Hz", &o->rate) ? -1 : 1;
  if ((v = rc_cli_value("--exposure", argc, argv, i, &bad))) {
    if (rc_cli_number("--exposure", v, &o->exposure))
      return -1;
    if (!(o->exposure > 0 && o->exposure <= 24)) {
      rc_error("--exposure: '%s' is not 0-24 hours", v);
      return -1;
    }
    return 1;
  }
  return bad ? -1 : 0;
}

/* ------------------------------------------------------------------ run */

typedef struct {
  double v, L, T, sub_h;
  size_t n, sub;
  rc_profile profile;
  int have_profile;
  rc_output outs[RC_N_OUTPUTS];   /* seat, rail, then the other --output ones */
  size_t n_outs;
  double *y, *w[2], *running[2];
  rc_dose dose[2];
} drive_run;

static void run_free(drive_run *r)
{
  if (r->have_profile)
    rc_profile_free(&r->profile);
  free(r->y);
  for (int k = 0; k < 2; ++k) {
    free(r->w[k]);
    free(r->running[k]);
  }
}

/* Duration: --duration, --length, the measured profile's length (front axle to its end),
 * the last event passed by the rear axle and 5 s more, or 60 s. */
static double pick_duration(const drive_options *o, const drive_run *r)
{
  if (o->road.duration > 0)
    return o->road.duration;
  if (o->road.length > 0)
    return o->road.length / r->v;
  if (r->have_profile)
    return (r->profile.dx * (double)(r->profile.n - 1) - r->L) / r->v;
  if (o->road.n_events > 0) {
    double end = 0;
    for (size_t e = 0; e < o->road.n_events; ++e)
      end = fmax(end, o->road.events[e].start + o->road.events[e].length);
    return (end + r->L) / r->v + 5;
  }
  return 60;
}

static int prepare_road(const drive_options *o, const rc_cli_model *m, drive_run *r)
{
  rc_cli_road_kind kind = rc_cli_road_kind_of(&o->road, m);
  if (kind == RC_ROAD_MEASURED) {
    if (m->road_given || m->gd0_given) {
      rc_error("--profile: give a measured profile or a road class, not both");
      return RC_EXIT_USAGE;
    }
    int st = rc_cli_road_load(&o->road, &r->profile);
    if (st)
      return st;
    r->have_profile = 1;
    /* the rear axle starts on the first point, the front axle L ahead: event distances
     * count from there */
    r->profile.x0 -= r->profile.x0 + r->L;
    if (!(r->profile.dx * (double)(r->profile.n - 1) > r->L)) {
      rc_error("%s: the profile (%g m) is shorter than the wheelbase %g m",
               o->road.profile_path, r->profile.dx * (double)(r->profile.n - 1), r->L);
      return RC_EXIT_USAGE;
    }
  }
  r->T = pick_duration(o, r);
  if (!(r->T * o->rate >= 2) || r->T * o->rate > 2e8) {
    rc_error("--duration: %g s at %g Hz is not 2 to 2e8 samples", r->T, o->rate);
    return RC_EXIT_USAGE;
  }
  r->n = (size_t)floor(r->T * o->rate * (1 + 1e-12)) + 1;
  double n_max = 0;
  if (kind == RC_ROAD_SYNTHESISED)
    n_max = m->cond.f2 / r->v;
  else if (kind == RC_ROAD_MEASURED)
    n_max = 0.5 / r->profile.dx;
  r->sub = rc_drive_substeps(m->cond.speed_kmh, n_max, o->rate, 1e-6);
  if (r->sub > 1000 || (double)r->sub * (double)r->n > 4e9) {
    rc_error("--rate: %g Hz would need %zu substeps a sample for a road to %g cycle/m at "
             "%g km/h; raise --rate", o->rate, r->sub, n_max, m->cond.speed_kmh);
    return RC_EXIT_USAGE;
  }
  if (kind == RC_ROAD_SYNTHESISED) {
    /* the band of eval (--band) at this speed, on the integrator's node grid */
    double dx = r->v / (o->rate * (double)r->sub);
    int st = rc_cli_road_synthesise(&o->road, m, -r->L - 1, r->v * r->T + r->L + 2, dx,
                                    m->cond.f1 / r->v, m->cond.f2 / r->v, &r->profile);
    if (st)
      return st;
    r->have_profile = 1;
  }
  return 0;
}

static int run_drive(const drive_options *o, const rc_cli_model *m, drive_run *r)
{
  r->v = m->cond.speed_kmh / 3.6;
  r->L = m->params.l_1 + m->params.l_2;
  int st = prepare_road(o, m, r);
  if (st)
    return st;
  r->outs[0] = RC_OUT_SEAT;
  r->outs[1] = RC_OUT_RAIL;
  r->n_outs = 2;
  for (size_t k = 0; k < o->n_outs; ++k)
    if (o->outs[k] != RC_OUT_SEAT && o->outs[k] != RC_OUT_RAIL)
      r->outs[r->n_outs++] = o->outs[k];
  r->y = malloc(r->n_outs * r->n * sizeof *r->y);
  int missing = !r->y;
  for (int k = 0; k < 2; ++k) {
    r->w[k] = malloc(r->n * sizeof *r->w[k]);
    r->running[k] = malloc(r->n * sizeof *r->running[k]);
    missing |= !r->w[k] || !r->running[k];
  }
  if (missing) {
    rc_error("out of memory for %zu samples", r->n);
    return RC_EXIT_FAILURE;
  }
  rc_drive_road road = {.speed_kmh = m->cond.speed_kmh,
                        .profile = r->have_profile ? &r->profile : NULL,
                        .events = o->road.events,
                        .n_events = o->road.n_events};
  const char *step = "the time-domain run";
  rc_status s = rc_drive_run(&m->params, &road, r->outs, r->n_outs, o->rate, r->n, r->sub,
                             NULL, r->y);
  if (s == RC_OK && !rc_io_all_finite(r->y, r->n_outs * r->n))
    s = RC_ERR_NONFINITE;
  for (int k = 0; s == RC_OK && k < 2; ++k) {
    step = "the weighting";
    s = rc_timeweight_apply(m->cond.weighting, r->y + (size_t)k * r->n, r->n, o->rate, r->w[k]);
    if (s == RC_OK)
      step = "the dose measures", s = rc_dose_compute(r->w[k], r->n, o->rate, 1, r->running[k],
                                                      &r->dose[k]);
  }
  if (s != RC_OK) {
    rc_error("drive: %s: %s", step,
             s == RC_ERR_NONFINITE ? "not finite (the response overflows)" : rc_strerror(s));
    return RC_EXIT_FAILURE;
  }
  return 0;
}

/* ----------------------------------------------------------------- emit */

static const char *level_name(int level)
{
  return level == 2 ? "limit value reached" : level == 1 ? "action value reached"
                                                         : "below the action value";
}

static const char *zone_name(int zone)
{
  return zone == 2 ? "above the caution zone" : zone == 1 ? "in the caution zone"
                                                          : "below the caution zone";
}

static void print_report(const drive_options *o, const rc_cli_model *m, const drive_run *r)
{
  char road[256];
  rc_cli_road_describe(&o->road, m, road, sizeof road);
  const char *wname = rc_weighting_names[m->cond.weighting];
  printf("drive: %g km/h for %g s (%g m), %g Hz, %zu substep%s\n", m->cond.speed_kmh,
         (double)(r->n - 1) / o->rate, r->v * (double)(r->n - 1) / o->rate, o->rate, r->sub,
         r->sub == 1 ? "" : "s");
  printf("road: %s\n", road);
  for (size_t e = 0; e < o->road.n_events; ++e)
    printf("event: %s (front axle at %.3f s, rear at %.3f s)\n", o->road.event_text[e],
           o->road.events[e].start / r->v, (o->road.events[e].start + r->L) / r->v);
  printf("weighting %s, time domain (applied by FFT)\n\n", wname);
  printf("%-24s %12s %12s\n", "", "seat", "rail");
  const struct {
    const char *name;
    size_t offset;
  } rows[] = {
    {"a_w (m/s^2)", offsetof(rc_dose, a_w)},     {"MTVV (m/s^2)", offsetof(rc_dose, mtvv)},
    {"MTVV/a_w", offsetof(rc_dose, mtvv_ratio)}, {"VDV (m/s^1.75)", offsetof(rc_dose, vdv)},
    {"crest factor", offsetof(rc_dose, crest)},  {"peak (m/s^2)", offsetof(rc_dose, peak)},
  };
  for (size_t k = 0; k < sizeof rows / sizeof rows[0]; ++k) {
    double a = *(const double *)((const char *)&r->dose[0] + rows[k].offset);
    double b = *(const double *)((const char *)&r->dose[1] + rows[k].offset);
    char ta[32], tb[32];   /* a ratio of a zero signal (a flat road) is undefined: "-" */
    snprintf(ta, sizeof ta, isfinite(a) ? "%.4g" : "-", a);
    snprintf(tb, sizeof tb, isfinite(b) ? "%.4g" : "-", b);
    printf("%-24s %12s %12s\n", rows[k].name, ta, tb);
  }
  if (m->cond.weighting != RC_WEIGHT_NONE)
    for (int k = 0; k < 2; ++k) {
      unsigned bands = rc_comfort_bands(r->dose[k].a_w);
      printf("%s a_w: ", k ? "rail" : "seat");
      for (int c = 0, first = 1; c < RC_N_COMFORT; ++c)
        if (bands & (1u << c))
          printf("%s%s", first ? "" : ", ", rc_comfort_names[c]), first = 0;
      printf(k ? " (guidance only)\n" : " (ISO 2631-1 Annex C)\n");
    }
  if (m->cond.weighting != RC_WEIGHT_NONE)
    rc_cli_comfort_basis(m->cond.weighting, "", stdout);
  if (r->dose[0].crest > 9 || r->dose[0].mtvv_ratio > 1.5)
    printf("\nseat: crest factor above 9 or MTVV/a_w above 1.5: ISO 2631-1 6.3 asks for MTVV "
           "or VDV, not a_w alone\n");
  if (o->exposure > 0) {
    printf("\ndaily exposure %g h (Directive 2002/44/EC; ISO 2631-1 Annex B, Figure B.1):\n",
           o->exposure);
    for (int k = 0; k < 2; ++k) {
      rc_exposure e;
      rc_exposure_compute(&r->dose[k], o->exposure, &e);
      printf("  %s: A(8) %.3g m/s^2, %s (%g / %g), %s (%g-%g at 8 h)\n", k ? "rail" : "seat",
             e.a8, level_name(e.a8_level), RC_DIRECTIVE_A8_ACTION, RC_DIRECTIVE_A8_LIMIT,
             zone_name(e.zone_a8), RC_HGCZ_A8_LOWER, RC_HGCZ_A8_UPPER);
      printf("  %s: VDV %.3g m/s^1.75, %s (%g / %g), %s (%g-%g)\n", k ? "rail" : "seat",
             e.vdv_day, level_name(e.vdv_level), RC_DIRECTIVE_VDV_ACTION, RC_DIRECTIVE_VDV_LIMIT,
             zone_name(e.zone_vdv), RC_HGCZ_VDV_LOWER, RC_HGCZ_VDV_UPPER);
    }
    printf("  (the rail's values are guidance only: the occupant sits on the seat)\n");
    if (m->cond.weighting != RC_WEIGHT_WK)
      printf("  both assume ISO 2631-1's Wk on the vertical axis; these are %s-weighted "
             "(--weighting wk for the standard's)\n", rc_weighting_labels[m->cond.weighting]);
  }
}

static int write_history(const drive_options *o, const rc_cli_model *m, const drive_run *r)
{
  const rc_output *outs = o->outs;
  rc_buf b = {0};
  char road[256];
  rc_cli_road_describe(&o->road, m, road, sizeof road);
  rc_buf_printf(&b, "# ridecomfort %s drive: %g km/h, %g Hz; road: %s\n", PACKAGE_VERSION,
                m->cond.speed_kmh, o->rate, road);
  for (size_t e = 0; e < o->road.n_events; ++e)
    rc_buf_printf(&b, "# event %s front %.6g s rear %.6g s\n", o->road.event_text[e],
                  o->road.events[e].start / r->v, (o->road.events[e].start + r->L) / r->v);
  /* what plot drive titles the figure with, and its footer's provenance (issue 15) */
  char vehicle[RC_FIG_PROVENANCE_SIZE];
  rc_fig_vehicle_name(vehicle, sizeof vehicle, m);
  rc_provenance_data_lines(&b, o->argc, o->argv, m, vehicle, road);
  rc_buf_printf(&b, "# time in s; accelerations in m/s^2 or rad/s^2; *_w weighted %s, "
                "*_rms its 1 s running r.m.s.\n", rc_weighting_names[m->cond.weighting]);
  rc_buf_puts(&b, "time");
  for (size_t k = 0; k < o->n_outs; ++k)
    rc_buf_printf(&b, ",%s", rc_output_names[outs[k]]);
  rc_buf_puts(&b, ",seat_w,seat_rms,rail_w,rail_rms\n");
  size_t col[RC_N_OUTPUTS];
  for (size_t k = 0; k < o->n_outs; ++k)
    for (size_t j = 0; j < r->n_outs; ++j)
      if (r->outs[j] == outs[k])
        col[k] = j;
  for (size_t i = 0; i < r->n && !b.failed; ++i) {
    rc_buf_printf(&b, "%.10g", (double)i / o->rate);
    for (size_t k = 0; k < o->n_outs; ++k)
      rc_buf_printf(&b, ",%.9g", r->y[col[k] * r->n + i]);
    rc_buf_printf(&b, ",%.9g,%.9g,%.9g,%.9g\n", r->w[0][i], r->running[0][i], r->w[1][i],
                  r->running[1][i]);
  }
  int status = rc_io_emit(&b, o->out_path) ? RC_EXIT_FAILURE : RC_EXIT_OK;
  rc_buf_free(&b);
  return status;
}

int rc_cmd_drive(int argc, char **argv)
{
  rc_cli_model m;
  drive_options o = {.rate = 1000, .outs = {RC_OUT_SEAT, RC_OUT_RAIL}, .n_outs = 2,
                     .argc = argc, .argv = argv};
  rc_cli_model_init(&m);
  rc_cli_road_init(&o.road);
  const char *const help[] = {drive_usage, rc_cli_road_help, rc_cli_model_help, NULL};
  int status = rc_cli_parse_model(argc, argv, help, NULL, &m, drive_option, &o);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (o.road.length > 0 && o.road.duration > 0) {
    rc_error("--length: give --length or --duration, not both");
    return RC_EXIT_USAGE;
  }
  if (!(o.rate > 2 * m.cond.f2)) {
    rc_error("--rate: %g Hz does not sample the band to %g Hz (needs more than %g)", o.rate,
             m.cond.f2, 2 * m.cond.f2);
    return RC_EXIT_USAGE;
  }
  drive_run r;
  memset(&r, 0, sizeof r);
  status = run_drive(&o, &m, &r);
  if (status == RC_EXIT_OK && o.out_path)
    status = write_history(&o, &m, &r);
  if (status == RC_EXIT_OK)
    print_report(&o, &m, &r);
  run_free(&r);
  return status;
}
