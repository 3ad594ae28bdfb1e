/* Options of the design studies: optimize, sweep, plot carpet and plot front. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <unistd.h>

#include "cli_vary.h"

void rc_cli_vary_init(rc_cli_vary *s, rc_cli_model *m)
{
  memset(s, 0, sizeof *s);
  s->m = m;
}

int rc_cli_vary_option(rc_cli_vary *s, int argc, char **argv, int *i)
{
  int bad = 0;
  const char *v;
  if ((v = rc_cli_value("--vary", argc, argv, i, &bad)))
    return rc_cli_push(s->vary, &s->n_vary, s->grid ? 2 : RC_OPT_MAX_VARS, "--vary", v) ? -1 : 1;
  if (!bad && (v = rc_cli_value("--subject-to", argc, argv, i, &bad)))
    return rc_cli_push(s->limit_text, &s->n_limits, RC_OPT_MAX_LIMITS, "--subject-to", v) ? -1 : 1;
  if (!bad && (v = rc_cli_value("--at", argc, argv, i, &bad)))
    return rc_cli_push(s->at, &s->n_at, RC_OPT_MAX_CONDS, "--at", v) ? -1 : 1;
  return bad ? -1 : 0;
}

void rc_cli_vary_unknown(const char *option, const char *name)
{
  char list[1024];
  size_t n = 0;
  for (size_t k = 0; k < RC_N_QUANTITIES && n < sizeof list; ++k)
    n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", k ? " " : "", rc_quantity_name(k));
  rc_error("%s: '%s' is not a response (%s)", option, name, list);
}

int rc_cli_vary_limit(const char *option, const char *text, rc_opt_limit *l)
{
  const char *op = strstr(text, "<=");
  if (!op)
    op = strstr(text, ">=");
  char name[64];
  if (!op || op == text || (size_t)(op - text) >= sizeof name) {
    rc_error("%s: '%s' is not RESPONSE<=LIMIT or RESPONSE>=LIMIT", option, text);
    return -1;
  }
  memcpy(name, text, (size_t)(op - text));
  name[op - text] = '\0';
  const int q = rc_quantity_lookup(name);
  if (q < 0) {
    rc_cli_vary_unknown(option, name);
    return -1;
  }
  l->quantity = (size_t)q;
  l->upper = op[0] == '<';
  return rc_cli_number(option, op + 2, &l->limit);
}

/* "c_sf", "c_sf=1500:2500", and with a grid "c_sf=1500:2500:21" or "log:...". */
static int parse_vary(rc_cli_vary *s, size_t k, const char *text)
{
  char name[64], range[128];
  const char *eq = strchr(text, '=');
  const size_t n = eq ? (size_t)(eq - text) : strlen(text);
  if (n == 0 || n >= sizeof name || (eq && strlen(eq + 1) >= sizeof range)) {
    rc_error("--vary: '%s' is not NAME[=LO:HI]", text);
    return -1;
  }
  memcpy(name, text, n);
  name[n] = '\0';
  rc_opt_var *v = &s->vars[k];
  if (rc_opt_var_lookup(name, v) != RC_OK) {
    rc_error("--vary: '%s' is not a parameter or a DOE factor group; see 'ridecomfort "
             "params' and 'ridecomfort doe --help'", name);
    return -1;
  }
  const rc_params *base = &s->m->params;
  if (!eq) {
    if (s->grid) {
      rc_error("--vary: '%s': give NAME=LO:HI:N (or NAME=log:LO:HI:N)", text);
      return -1;
    }
    if (rc_opt_var_default_range(v, base, s->m->range) != RC_OK) {
      rc_error("--vary: %s is 0: give its range, %s=LO:HI", name, name);
      return -1;
    }
  } else {
    snprintf(range, sizeof range, "%s", eq + 1);
    char *p = range;
    if (s->grid && !strncmp(p, "log:", 4))
      s->log_grid[k] = 1, p += 4;
    char *parts[3];
    size_t np = 0;
    for (char *save, *tok = strtok_r(p, ":", &save); tok && np < 3; tok = strtok_r(NULL, ":", &save))
      parts[np++] = tok;
    const size_t want = s->grid ? 3 : 2;
    if (np != want || strchr(eq + 1, ':') == NULL) {
      rc_error("--vary: '%s' is not %s", text,
               s->grid ? "NAME=LO:HI:N or NAME=log:LO:HI:N" : "NAME=LO:HI");
      return -1;
    }
    if (rc_cli_number("--vary", parts[0], &v->lo) || rc_cli_number("--vary", parts[1], &v->hi))
      return -1;
    if (s->grid) {
      double pts;
      if (rc_cli_number("--vary", parts[2], &pts))
        return -1;
      if (!(pts >= 2 && pts <= 1e6 && pts == floor(pts))) {
        rc_error("--vary: %s: N = %s must be a whole number from 2 to 1000000", name, parts[2]);
        return -1;
      }
      s->points[k] = (size_t)pts;
      if (s->log_grid[k] && !(v->lo > 0)) {
        rc_error("--vary: %s: a log: grid needs 0 < LO", name);
        return -1;
      }
    }
  }
  const rc_status st = rc_opt_var_check(v, base);
  if (st != RC_OK) {
    rc_error("--vary: %s=%g:%g: %s", name, v->lo, v->hi,
             st == RC_ERR_BOUND ? "outside the parameter's bound" : "needs LO < HI");
    return -1;
  }
  for (size_t j = 0; j < k; ++j)
    if (!strcmp(rc_opt_var_name(&s->vars[j]), rc_opt_var_name(v))) {
      rc_error("--vary: %s given twice", name);
      return -1;
    }
  return 0;
}

/* "90/B", "90/B/2", "60/2.5e-4". */
static int parse_at(rc_cli_vary *s, size_t k, const char *text)
{
  char buf[128];
  snprintf(buf, sizeof buf, "%s", text);
  char *parts[4];
  size_t np = 0;
  for (char *save, *tok = strtok_r(buf, "/", &save); tok && np < 4; tok = strtok_r(NULL, "/", &save))
    parts[np++] = tok;
  rc_conditions *c = &s->conds[k];
  *c = s->m->cond;
  if (np < 2 || np > 3) {
    rc_error("--at: '%s' is not SPEED/ROAD or SPEED/ROAD/WEIGHT", text);
    return -1;
  }
  if (rc_cli_number("--at", parts[0], &c->speed_kmh))
    return -1;
  if (!(c->speed_kmh >= 1 && c->speed_kmh <= 1000)) {
    rc_error("--at: '%s': the speed must be 1-1000 km/h", text);
    return -1;
  }
  if (strlen(parts[1]) == 1 && rc_road_class_gd0(parts[1][0]) > 0) {
    c->gd0 = rc_road_class_gd0(parts[1][0]);
    snprintf(s->road[k], sizeof s->road[k], "%c", parts[1][0] & ~0x20);
  } else {
    const int letter = strlen(parts[1]) == 1 && parts[1][0] > '9';
    if (letter || rc_parse_double(parts[1], &c->gd0) != RC_OK || !(c->gd0 > 0)) {
      rc_error("--at: '%s': the road is a class A..H or a positive G_d(n0) in m^3", text);
      return -1;
    }
    char what[80];
    snprintf(what, sizeof what, "'%.64s'", text);
    if (rc_cli_gd0_refused("--at", what, c->gd0))
      return -1;
    const char cls = rc_road_class_of(c->gd0);
    snprintf(s->road[k], sizeof s->road[k], cls ? "%c" : "custom", cls);
  }
  s->weights[k] = NAN;
  if (np == 3) {
    if (rc_cli_number("--at", parts[2], &s->weights[k]))
      return -1;
    if (!(s->weights[k] >= 0 && isfinite(s->weights[k]))) {
      rc_error("--at: '%s': the weight must be 0 or more", text);
      return -1;
    }
  }
  return 0;
}

int rc_cli_vary_finish(rc_cli_vary *s, rc_opt_problem *pb)
{
  memset(pb, 0, sizeof *pb);
  if (!s->n_vary) {
    rc_error("%s: give at least one --vary NAME", s->grid ? "sweep" : "optimize");
    return -1;
  }
  for (size_t k = 0; k < s->n_vary; ++k)
    if (parse_vary(s, k, s->vary[k]))
      return -1;
  for (size_t j = 0; j < s->n_limits; ++j)
    if (rc_cli_vary_limit("--subject-to", s->limit_text[j], &s->limits[j]))
      return -1;
  size_t n_weights = 0;
  for (size_t k = 0; k < s->n_at; ++k) {
    if (parse_at(s, k, s->at[k]))
      return -1;
    n_weights += !isnan(s->weights[k]);
  }
  if (n_weights && n_weights != s->n_at) {
    rc_error("--at: give a weight to every condition or to none");
    return -1;
  }
  s->weighted = n_weights > 0;
  double wsum = 0;
  for (size_t k = 0; k < s->n_at; ++k)
    wsum += s->weighted ? s->weights[k] : 1;
  if (s->weighted && !(wsum > 0)) {
    rc_error("--at: the weights add up to 0");
    return -1;
  }
  if (!s->n_at) {   /* the model options' one condition */
    s->conds[0] = s->m->cond;
    snprintf(s->road[0], sizeof s->road[0], "%s", s->m->road);
    s->n_at = 1;
  }
  pb->base = &s->m->params;
  pb->vars = s->vars;
  pb->n_vars = s->n_vary;
  pb->limits = s->limits;
  pb->n_limits = s->n_limits;
  pb->conds = s->conds;
  pb->n_conds = s->n_at;
  pb->weights = s->weighted ? s->weights : NULL;
  return 0;
}

void rc_cli_vary_conditions_text(const rc_cli_vary *s, const rc_opt_problem *pb, char *buf,
                                  size_t size)
{
  size_t n = 0;
  if (pb->n_conds > 1)
    n += (size_t)snprintf(buf, size, "%s of %zu conditions: ",
                          pb->weights ? "weighted mean" : "worst", pb->n_conds);
  else
    n += (size_t)snprintf(buf, size, "at ");
  for (size_t k = 0; k < pb->n_conds && n < size; ++k) {
    n += (size_t)snprintf(buf + n, size - n, "%s%g km/h road %s", k ? ", " : "",
                          pb->conds[k].speed_kmh, s->road[k]);
    if (pb->weights && n < size)
      n += (size_t)snprintf(buf + n, size - n, " (weight %g)", pb->weights[k]);
  }
  if (n < size)
    snprintf(buf + n, size - n, ", %s, %g-%g Hz", rc_weighting_names[pb->conds[0].weighting],
             pb->conds[0].f1, pb->conds[0].f2);
}

/* ------------------------------------------------------------- progress */

void rc_cli_opt_progress_init(rc_cli_opt_progress *p, const char *command, rc_opt_problem *pb)
{
  memset(p, 0, sizeof *p);
  p->command = command;
  p->unit = rc_quantity_unit(pb->objective);
  p->tty = isatty(STDERR_FILENO);
  if (p->tty) {
    pb->progress = rc_cli_opt_progress_fn;
    pb->progress_ctx = p;
  }
}

static void show_progress_line(const rc_cli_opt_progress *st, const rc_opt_progress *p)
{
  char point[48] = "", run[48], best[64];
  if (p->goal) {
    fprintf(stderr, "\r%s: goal seek, %zu designs, closest %.6g %s (target %g)   ",
            st->command, p->evaluations, p->best, st->unit, p->target);
    return;
  }
  if (p->points)
    snprintf(point, sizeof point, "front point %zu/%zu, ", p->point, p->points);
  if (p->least_violation)
    snprintf(run, sizeof run, "least-violation search");
  else if (p->run > 1)
    snprintf(run, sizeof run, "restart %zu/%zu", p->run - 1, p->runs - 1);
  else
    snprintf(run, sizeof run, "run 1");
  if (isnan(p->best))
    snprintf(best, sizeof best, "no design within the limits yet");
  else
    snprintf(best, sizeof best, "best %.4g %s", p->best, st->unit);
  fprintf(stderr, "\r%s: %s%s, %zu designs, %s   ", st->command, point, run, p->evaluations,
          best);
}

/* Each new run, restart or front point at once, else at most five times a second. */
void rc_cli_opt_progress_fn(void *ctx, const rc_opt_progress *p)
{
  rc_cli_opt_progress *st = ctx;
  if (!st->tty)
    return;
  st->latest = *p;
  const double t = rc_io_now();
  const int changed = !st->shown || p->run != st->run || p->point != st->point ||
                      p->least_violation != st->least_violation;
  if (!changed && t - st->last < 0.2)
    return;
  st->last = t;
  st->run = p->run, st->point = p->point, st->least_violation = p->least_violation;
  show_progress_line(st, p);
  st->shown = 1;
}

void rc_cli_opt_progress_end(rc_cli_opt_progress *p)
{
  if (p->shown) {
    show_progress_line(p, &p->latest);
    fputc('\n', stderr);
  }
  p->shown = 0;
}
