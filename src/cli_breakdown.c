/* The breakdown (issue 15) as text and JSON, for eval --breakdown and plot. */
#include <config.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_breakdown.h"

const char *rc_cli_breakdown_what(const rc_breakdown *b, char *buf, size_t size)
{
  snprintf(buf, size, "%s (%s)", rc_output_names[b->output],
           b->weighting == RC_WEIGHT_NONE ? "unweighted" : rc_weighting_labels[b->weighting]);
  return buf;
}

static double share(const rc_breakdown *b, double ms)
{
  return b->total > 0 ? ms / b->total : 0;
}

/* A share in % for the text: no "-0.0". */
static double pct(const rc_breakdown *b, double ms)
{
  const double p = 100 * share(b, ms);
  return fabs(p) < 0.05 ? 0 : p;
}

/* Group indices by decreasing |share| (insertion sort: at most 15). */
static size_t sorted_groups(const rc_breakdown *b, int *order)
{
  size_t n = 0;
  for (size_t g = 0; g < RC_BD_N_GROUPS; ++g) {
    if (!(g < b->n_modes || b->group[g] != 0 || b->group_own[g] != 0))
      continue;
    size_t k = n++;
    for (; k > 0 && fabs(b->group[order[k - 1]]) < fabs(b->group[g]); --k)
      order[k] = order[k - 1];
    order[k] = (int)g;
  }
  return n;
}

void rc_cli_breakdown_text(FILE *out, const rc_breakdown *b)
{
  char what[64], name[64];
  const char *unit = rc_output_units[b->output];
  fprintf(out, "  where the mean square of %s comes from, %g-%g Hz: r.m.s. %.4g %s\n",
          rc_cli_breakdown_what(b, what, sizeof what), b->f_start, b->f_end, sqrt(b->total),
          unit);
  fprintf(out, "    %-26s %8s %12s\n", "band", "share", "band r.m.s.");
  for (size_t k = 0; k < b->bands.n_bands; ++k) {
    char band[32];
    snprintf(band, sizeof band, "%g-%g Hz", b->bands.edge[k], b->bands.edge[k + 1]);
    fprintf(out, "    %-26s %6.1f %% %12.4g\n", band, pct(b, b->band[k]),
            sqrt(b->band[k]));
  }
  fprintf(out, "    %-26s %8s %12s\n", "mode (as modes names it)", "share", "alone");
  int order[RC_BD_N_GROUPS];
  const size_t n = sorted_groups(b, order);
  double rest = 0;
  size_t n_rest = 0;
  for (size_t i = 0; i < n; ++i) {
    const int g = order[i];
    if (fabs(share(b, b->group[g])) < RC_CLI_BREAKDOWN_MIN_SHARE) {
      rest += b->group[g], ++n_rest;
      continue;
    }
    rc_breakdown_group_name(b, (size_t)g, name, sizeof name);
    fprintf(out, "    %-26s %6.1f %% %10.1f %%\n", name, pct(b, b->group[g]),
            pct(b, b->group_own[g]));
  }
  if (n_rest) {
    snprintf(name, sizeof name, "%zu other%s", n_rest, n_rest > 1 ? "s" : "");
    fprintf(out, "    %-26s %6.1f %%\n", name, pct(b, rest));
  }
  fprintf(out, "    (a mode's share holds half of each cross term with the others; \"alone\"\n"
               "    is the mode by itself, so shares may be negative: ridecomfort(7))\n");
  fprintf(out, "    modes by part (dominant DOF): body %.1f %%, wheels %.1f %%, engine %.1f %%, "
               "seat and occupant %.1f %%\n",
          pct(b, rc_breakdown_dof_modes(b, RC_DOFS_BODY)),
          pct(b, rc_breakdown_dof_modes(b, RC_DOFS_WHEELS)),
          pct(b, rc_breakdown_dof_modes(b, RC_DOFS_ENGINE)),
          pct(b, rc_breakdown_dof_modes(b, RC_DOFS_SEAT)));
  fprintf(out, "    inputs: front axle %.1f %%, rear axle %.1f %%; left track %.1f %%, "
               "right track %.1f %%\n",
          pct(b, rc_breakdown_front(b)), pct(b, rc_breakdown_rear(b)),
          pct(b, rc_breakdown_left(b)), pct(b, rc_breakdown_right(b)));
  fprintf(out, "    by wheel:");
  for (int w = 0; w < RC_NIN; ++w)
    fprintf(out, "%s %s %.1f %%", w ? "," : "", rc_wheel_names[w], pct(b, b->input[w]));
  fprintf(out, "\n    cumulative r.m.s. from %g Hz:", b->f_start);
  for (size_t k = 1; k <= b->bands.n_bands; ++k)
    fprintf(out, "%s %.4g at %g Hz", k > 1 ? "," : "",
            rc_breakdown_cumulative_rms(b, b->bands.edge[k]), b->bands.edge[k]);
  fprintf(out, "\n    half the mean square below %.3g Hz, 90 %% below %.3g Hz\n",
          rc_breakdown_frequency_at(b, 0.5), rc_breakdown_frequency_at(b, 0.9));
}

/* `"key": ` after the separator sep. */
static void key(rc_buf *b, const char *sep, const char *name)
{
  rc_buf_puts(b, sep);
  rc_json_key(b, name);
}

static void json_shares(rc_buf *b, const rc_breakdown *bd, const char *const *names,
                        const double *ms, size_t n)
{
  for (size_t k = 0; k < n; ++k) {
    key(b, k ? ", " : "", names[k]);
    rc_json_num(b, share(bd, ms[k]));
  }
}

static void json_bands(rc_buf *b, const rc_breakdown *bd)
{
  rc_buf_puts(b, ", \"bands\": [");
  for (size_t k = 0; k < bd->bands.n_bands; ++k) {
    rc_buf_puts(b, k ? ", {" : "{");
    key(b, "", "hz");
    rc_json_array(b, &bd->bands.edge[k], 2);
    rc_json_member_num(b, "mean_square", bd->band[k]);
    rc_json_member_num(b, "share", share(bd, bd->band[k]));
    rc_buf_puts(b, "}");
  }
  rc_buf_puts(b, "]");
}

static void json_modes(rc_buf *b, const rc_breakdown *bd)
{
  char name[64];
  rc_buf_puts(b, ", \"modes\": [");
  for (size_t g = 0; g < bd->n_modes; ++g) {
    const rc_mode *m = &bd->mode[g];
    rc_breakdown_group_name(bd, g, name, sizeof name);
    rc_buf_printf(b, "%s{\"mode\": %zu, ", g ? ", " : "", g + 1);
    key(b, "", "name");
    rc_json_str(b, name);
    rc_json_member_num(b, "damped_hz", m->freq_hz);
    rc_json_member_num(b, "natural_hz", m->natural_hz);
    key(b, ", ", "dominant_dof");
    rc_json_str(b, rc_dof_names[m->dominant_dof]);
    rc_json_member_num(b, "share", share(bd, bd->group[g]));
    rc_json_member_num(b, "alone", share(bd, bd->group_own[g]));
    rc_buf_puts(b, "}");
  }
  rc_buf_puts(b, "]");
  rc_json_member_num(b, "direct_share", share(bd, bd->group[RC_BD_DIRECT]));
  rc_json_member_num(b, "unpaired_share", share(bd, bd->group[RC_BD_UNPAIRED]));
}

static void json_parts_inputs(rc_buf *b, const rc_breakdown *bd)
{
  static const char *const parts[] = {"body", "wheels", "engine", "seat"};
  const double part_ms[] = {rc_breakdown_dof_modes(bd, RC_DOFS_BODY),
                            rc_breakdown_dof_modes(bd, RC_DOFS_WHEELS),
                            rc_breakdown_dof_modes(bd, RC_DOFS_ENGINE),
                            rc_breakdown_dof_modes(bd, RC_DOFS_SEAT)};
  rc_buf_puts(b, ", \"parts\": {");
  json_shares(b, bd, parts, part_ms, 4);
  rc_buf_puts(b, "}, \"inputs\": {");
  for (int w = 0; w < RC_NIN; ++w) {
    char wheel[32];   /* "front left" -> "front_left" */
    snprintf(wheel, sizeof wheel, "%s", rc_wheel_names[w]);
    for (char *c = wheel; *c; ++c)
      if (*c == ' ')
        *c = '_';
    key(b, "", wheel);
    rc_json_num(b, share(bd, bd->input[w]));
    rc_buf_puts(b, ", ");
  }
  static const char *const sides[] = {"front", "rear", "left", "right"};
  const double side_ms[] = {rc_breakdown_front(bd), rc_breakdown_rear(bd),
                            rc_breakdown_left(bd), rc_breakdown_right(bd)};
  json_shares(b, bd, sides, side_ms, 4);
  rc_buf_puts(b, "}");
}

static void json_cumulative(rc_buf *b, const rc_breakdown *bd)
{
  rc_buf_puts(b, ", \"cumulative\": {\"f_hz\": ");
  rc_json_array(b, bd->cum_f, bd->n_cum);
  rc_buf_puts(b, ", \"rms\": [");
  for (size_t k = 0; k < bd->n_cum; ++k) {
    rc_buf_puts(b, k ? ", " : "");
    rc_json_num(b, sqrt(bd->cum_ms[k]));
  }
  rc_buf_puts(b, "]}");
}

void rc_cli_breakdown_json(rc_buf *b, const rc_breakdown *bd)
{
  rc_buf_puts(b, "{");
  key(b, "", "output");
  rc_json_str(b, rc_output_names[bd->output]);
  key(b, ", ", "weighting");
  rc_json_str(b, rc_weighting_names[bd->weighting]);
  key(b, ", ", "band_hz");
  rc_json_array(b, (const double[]){bd->f_start, bd->f_end}, 2);
  rc_json_member_num(b, "mean_square", bd->total);
  rc_json_member_num(b, "rms", sqrt(bd->total));
  rc_buf_printf(b, ", \"converged\": %s", bd->converged ? "true" : "false");
  json_bands(b, bd);
  json_modes(b, bd);
  json_parts_inputs(b, bd);
  json_cumulative(b, bd);
  rc_buf_puts(b, "}");
}
