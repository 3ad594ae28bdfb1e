/* ridecomfort profile: a road profile's Welch PSD, its fitted ISO 8608 G_d(n0) and w,
 * its class, and its IRI (ASTM E1926) (issue 13). */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "buf.h"
#include "cli_io.h"
#include "cli_road.h"
#include "fourposter.h"
#include "provenance.h"

static const char profile_usage[] =
    "Usage: ridecomfort profile [OPTION]... [-o FILE.csv]\n"
    "Read a measured --profile, or synthesise an ISO 8608 road from the model options\n"
    "(--road, --gd0 or --iri, --waviness, --seed), events added; report each track's\n"
    "Welch PSD fitted by G_d(n) = G_d(n0) (n/n0)^-w (n0 = 0.1 cycle/m, G_d per cycle/m),\n"
    "its ISO 8608 class, and its International Roughness Index (ASTM E1926 Golden Car at\n"
    "80 km/h).\n\n"
    "  -o FILE              write the PSD as CSV: n (cycle/m), left, right (m^3)\n"
    "      --write-profile FILE\n"
    "                       write the profile itself (events added) as a profile CSV\n"
    "      --spacing M      synthesised sample spacing, m (default 0.05)\n"
    "      --segment M      Welch segment length, m, rounded to a power-of-two number of\n"
    "                       samples (default 4096 samples, at most an eighth of the\n"
    "                       profile); Hann window, 75 % overlap\n"
    "      --fit N1:N2      fit band, cycle/m (default 0.011:2.83, ISO 8608's, cut to\n"
    "                       the segment's resolution and half the Nyquist frequency)\n"
    "The default length of a synthesised road is 2000 m.\n\n";

typedef struct {
  rc_cli_road road;
  double spacing, segment, fit_lo, fit_hi;
  const char *out_path, *profile_out;
  int argc;
  char **argv;
} profile_options;

static int parse_fit(const char *v, double *lo, double *hi)
{
  const char *colon = strchr(v, ':');
  char a[64];
  if (!colon || (size_t)(colon - v) >= sizeof a) {
    rc_error("--fit: '%s' is not N1:N2 in cycle/m", v);
    return -1;
  }
  memcpy(a, v, (size_t)(colon - v));
  a[colon - v] = '\0';
  if (rc_cli_number("--fit", a, lo) || rc_cli_number("--fit", colon + 1, hi))
    return -1;
  if (!(*lo > 0 && *hi > *lo)) {
    rc_error("--fit: '%s' needs 0 < N1 < N2", v);
    return -1;
  }
  return 0;
}

static int profile_option(void *ctx, int argc, char **argv, int *i)
{
  profile_options *o = ctx;
  int bad = 0, r = rc_cli_road_option(&o->road, argc, argv, i);
  const char *v;
  if (r)
    return r;
  if ((v = rc_cli_value("-o", argc, argv, i, &bad)))
    return o->out_path = v, 1;
  if ((v = rc_cli_value("--write-profile", argc, argv, i, &bad)))
    return o->profile_out = v, 1;
  if ((v = rc_cli_value("--spacing", argc, argv, i, &bad)))
    return rc_cli_number_in("--spacing", v, 1e-3, 1, "m", &o->spacing) ? -1 : 1;
  if ((v = rc_cli_value("--segment", argc, argv, i, &bad))) {
    if (rc_cli_number("--segment", v, &o->segment))
      return -1;
    if (!(o->segment > 0)) {
      rc_error("--segment: '%s' must be > 0", v);
      return -1;
    }
    return 1;
  }
  if ((v = rc_cli_value("--fit", argc, argv, i, &bad)))
    return parse_fit(v, &o->fit_lo, &o->fit_hi) ? -1 : 1;
  return bad ? -1 : 0;
}

typedef struct {
  rc_profile prof;
  int have;
  size_t nseg, K, nb, used[RC_N_TRACKS];
  double *n_cpm, *psd[RC_N_TRACKS];
  double gd0[RC_N_TRACKS], w[RC_N_TRACKS], iri[RC_N_TRACKS];
  double fit_lo, fit_hi;
} profile_run;

static void run_free(profile_run *r)
{
  if (r->have)
    rc_profile_free(&r->prof);
  free(r->n_cpm);
  for (int t = 0; t < RC_N_TRACKS; ++t)
    free(r->psd[t]);
}

/* The profile on its grid, events added (elevation; slope and curvature too). */
static int build_profile(const profile_options *o, const rc_cli_model *m, profile_run *r)
{
  int st;
  rc_cli_road_kind kind = rc_cli_road_kind_of(&o->road, m);
  if (kind == RC_ROAD_MEASURED) {
    if (m->road_given || m->gd0_given) {
      rc_error("--profile: give a measured profile or a road class, not both");
      return RC_EXIT_USAGE;
    }
    if ((st = rc_cli_road_load(&o->road, &r->prof)))
      return st;
  } else {
    double length = o->road.length > 0 ? o->road.length : 2000;
    if (kind == RC_ROAD_FLAT) {
      if (rc_profile_alloc(&r->prof, (size_t)(length / o->spacing) + 1) != RC_OK) {
        rc_error("out of memory");
        return RC_EXIT_FAILURE;
      }
      r->prof.dx = o->spacing;
    } else if ((st = rc_cli_road_synthesise(&o->road, m, 0, length, o->spacing, 0.011, 2.83,
                                            &r->prof))) {
      return st;
    }
  }
  r->have = 1;
  for (size_t i = 0; i < r->prof.n; ++i)
    for (int t = 0; t < RC_N_TRACKS; ++t) {
      double s[3] = {r->prof.z[t][i], r->prof.zx[t][i], r->prof.zxx[t][i]};
      for (size_t e = 0; e < o->road.n_events; ++e)
        rc_event_add(&o->road.events[e], t, r->prof.x0 + (double)i * r->prof.dx, -1, s);
      r->prof.z[t][i] = s[0];
    }
  return 0;
}

static int analyse(const profile_options *o, profile_run *r)
{
  double dx = r->prof.dx, seg = o->segment > 0 ? o->segment : 4096 * dx;
  double e = round(log2(seg / dx));
  r->nseg = (size_t)1 << (size_t)fmin(fmax(e, 4), 24);
  while (o->segment == 0 && r->nseg > 16 && r->nseg * 8 > r->prof.n)
    r->nseg /= 2;   /* the default: at least eight segments' worth of profile */
  r->K = rc_welch_segments(r->nseg, r->prof.n);
  if (r->K == 0) {
    rc_error("--segment: %g m (%zu samples) is longer than the %g m profile",
             (double)r->nseg * dx, r->nseg, dx * (double)(r->prof.n - 1));
    return RC_EXIT_USAGE;
  }
  r->nb = r->nseg / 2 + 1;
  r->n_cpm = malloc(r->nb * sizeof *r->n_cpm);
  rc_welch *w = rc_welch_alloc(r->nseg);
  int status = w && r->n_cpm ? RC_EXIT_OK : RC_EXIT_FAILURE;
  for (size_t k = 0; status == RC_EXIT_OK && k < r->nb; ++k)
    r->n_cpm[k] = (double)k / ((double)r->nseg * dx);
  /* the fit: ISO 8608's band, from the fourth bin (the Hann window's leakage spreads
   * the first ones) to half the Nyquist frequency */
  r->fit_lo = o->fit_lo > 0 ? o->fit_lo : fmax(0.011, 4 / ((double)r->nseg * dx));
  r->fit_hi = o->fit_hi > 0 ? o->fit_hi : fmin(2.83, 0.25 / dx);
  for (int t = 0; status == RC_EXIT_OK && t < RC_N_TRACKS; ++t) {
    r->psd[t] = malloc(r->nb * sizeof *r->psd[t]);
    if (!r->psd[t] || rc_welch_psd(w, r->prof.z[t], r->prof.n, 1 / dx, r->psd[t]) != RC_OK) {
      status = RC_EXIT_FAILURE;
      break;
    }
    r->used[t] = rc_profile_fit(r->n_cpm, r->psd[t], r->nb, r->fit_lo, r->fit_hi, &r->gd0[t],
                                &r->w[t]);
    if (rc_iri_compute(r->prof.z[t], r->prof.n, dx, &r->iri[t]) != RC_OK)
      r->iri[t] = NAN;
  }
  rc_welch_free(w);
  if (status != RC_EXIT_OK)
    rc_error("out of memory");
  else if (!rc_io_all_finite(r->psd[0], r->nb) || !rc_io_all_finite(r->psd[1], r->nb)) {
    rc_error("profile: the profile's PSD is not finite (the road's heights overflow)");
    status = RC_EXIT_FAILURE;
  } else if (r->used[0] < 2 || r->used[1] < 2) {
    rc_error("--fit: %g-%g cycle/m holds fewer than 2 PSD bins of a non-zero profile",
             r->fit_lo, r->fit_hi);
    status = RC_EXIT_USAGE;
  }
  return status;
}

static void print_report(const profile_options *o, const rc_cli_model *m, const profile_run *r)
{
  char road[256], g[RC_NUM_SIZE];
  rc_cli_road_describe(&o->road, m, road, sizeof road);
  double dx = r->prof.dx;
  printf("profile: %s\n", road);
  for (size_t e = 0; e < o->road.n_events; ++e)
    printf("event: %s\n", o->road.event_text[e]);
  printf("%zu samples at %s m over %g m\n", r->prof.n, rc_num(g, dx), dx * (double)(r->prof.n - 1));
  printf("Welch PSD: Hann window, %zu-sample segments (%g m), 75 %% overlap, %zu segments\n",
         r->nseg, (double)r->nseg * dx, r->K);
  printf("fit of G_d(n0) (n/n0)^-w over %g-%g cycle/m (%zu bins; G_d per cycle/m, n0 = 0.1)\n\n",
         r->fit_lo, r->fit_hi, r->used[0]);
  printf("%-22s %12s %12s\n", "", "left", "right");
  printf("%-22s %12.4g %12.4g\n", "G_d(n0) (m^3)", r->gd0[0], r->gd0[1]);
  printf("%-22s %12.4g %12.4g\n", "w", r->w[0], r->w[1]);
  char c0 = rc_road_class_range(r->gd0[0]), c1 = rc_road_class_range(r->gd0[1]);
  printf("%-22s %12c %12c\n", "ISO 8608 class", c0 ? c0 : '?', c1 ? c1 : '?');
  char i0[32], i1[32];   /* no IRI of a profile too short for the Golden Car: "-" */
  snprintf(i0, sizeof i0, isfinite(r->iri[0]) ? "%.4g" : "-", r->iri[0]);
  snprintf(i1, sizeof i1, isfinite(r->iri[1]) ? "%.4g" : "-", r->iri[1]);
  printf("%-22s %12s %12s\n", "IRI (m/km)", i0, i1);
  if (rc_cli_road_kind_of(&o->road, m) == RC_ROAD_SYNTHESISED)
    printf("\nsynthesised from G_d(n0) %s m^3, w %g: spectral IRI %.4g m/km\n",
           rc_num(g, m->cond.gd0), m->cond.waviness,
           rc_iri_spectral(m->cond.gd0, m->cond.waviness, 0.011, 2.83));
}

static int write_psd(const profile_options *o, const rc_cli_model *m, const profile_run *r)
{
  rc_buf b = {0};
  char road[256];
  rc_cli_road_describe(&o->road, m, road, sizeof road);
  rc_buf_printf(&b, "# ridecomfort %s profile: Welch PSD, Hann, %zu-sample segments (%g m), "
                "75 %% overlap, %zu segments\n", PACKAGE_VERSION, r->nseg,
                (double)r->nseg * r->prof.dx, r->K);
  rc_buf_printf(&b, "# fit over %.6g-%.6g cycle/m: left G_d(n0) %.6g m^3 w %.6g; right G_d(n0) "
                "%.6g m^3 w %.6g\n", r->fit_lo, r->fit_hi, r->gd0[0], r->w[0], r->gd0[1], r->w[1]);
  /* plot profile's title and footer (issue 15): a road, no vehicle or weighting */
  rc_provenance_data_lines(&b, o->argc, o->argv, m, NULL, road);
  rc_buf_puts(&b, "# n in cycle/m; PSD in m^3 (m^2 per cycle/m)\nn,left,right\n");
  for (size_t k = 1; k < r->nb; ++k)
    rc_buf_printf(&b, "%.9g,%.9g,%.9g\n", r->n_cpm[k], r->psd[0][k], r->psd[1][k]);
  int status = rc_io_emit(&b, o->out_path) ? RC_EXIT_FAILURE : RC_EXIT_OK;
  rc_buf_free(&b);
  return status;
}

/* The profile as a file `ridecomfort drive --profile` reads, saying what it is. */
static int write_profile(const profile_options *o, const rc_cli_model *m, const profile_run *r)
{
  rc_buf b = {0};
  char road[256];
  rc_cli_road_describe(&o->road, m, road, sizeof road);
  if (rc_cli_road_kind_of(&o->road, m) == RC_ROAD_SYNTHESISED)
    rc_buf_printf(&b, "# A synthesised road, not a measurement: %s\n", road);
  else
    rc_buf_printf(&b, "# %s\n", road);
  for (size_t e = 0; e < o->road.n_events; ++e)
    rc_buf_printf(&b, "# with event %s (KIND:HEIGHT:LENGTH[:RAMP]@DISTANCE, m)\n",
                  o->road.event_text[e]);
  rc_buf_printf(&b, "# written by ridecomfort %s:", PACKAGE_VERSION);
  for (int i = 0; i < o->argc; ++i)
    rc_buf_printf(&b, " %s", o->argv[i]);
  rc_buf_puts(&b, "\n# distance in m, left and right elevation in m\ndistance,left,right\n");
  for (size_t i = 0; i < r->prof.n; ++i)
    rc_buf_printf(&b, "%.6f,%.9g,%.9g\n", r->prof.x0 + (double)i * r->prof.dx,
                  r->prof.z[0][i], r->prof.z[1][i]);
  int status = rc_io_emit(&b, o->profile_out) ? RC_EXIT_FAILURE : RC_EXIT_OK;
  rc_buf_free(&b);
  return status;
}

int rc_cmd_profile(int argc, char **argv)
{
  rc_cli_model m;
  profile_options o = {.spacing = 0.05, .argc = argc, .argv = argv};
  rc_cli_model_init(&m);
  rc_cli_road_init(&o.road);
  const char *const help[] = {profile_usage, rc_cli_road_help, rc_cli_model_help, NULL};
  int status = rc_cli_parse_model(argc, argv, help, NULL, &m, profile_option, &o);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (o.road.duration > 0) {
    rc_error("--duration: a profile has a --length, not a duration");
    return RC_EXIT_USAGE;
  }
  profile_run r;
  memset(&r, 0, sizeof r);
  status = build_profile(&o, &m, &r);
  if (status == RC_EXIT_OK)
    status = analyse(&o, &r);
  if (status == RC_EXIT_OK && o.out_path)
    status = write_psd(&o, &m, &r);
  if (status == RC_EXIT_OK && o.profile_out)
    status = write_profile(&o, &m, &r);
  if (status == RC_EXIT_OK)
    print_report(&o, &m, &r);
  run_free(&r);
  return status;
}
