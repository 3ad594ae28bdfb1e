/* ridecomfort optimize: the design that minimises a response under limits, or the
 * value of one variable that brings a response to a target (goal seek).
 * parse -> run (optimize.c) -> emit; -o writes the optimum as a parameter file. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "buf.h"
#include "cli.h"
#include "cli_vary.h"
#include "optimize.h"

typedef struct {
  rc_cli_vary st;
  const char *minimize;
  const char *target;
  const char *output;
  const char *front;        /* --front RESPONSE[:N] */
  double max_evals;
} optimize_opts;

static int optimize_option(void *ctx, int argc, char **argv, int *i)
{
  optimize_opts *o = ctx;
  int bad = 0;
  const char *v;
  const int r = rc_cli_vary_option(&o->st, argc, argv, i);
  if (r)
    return r;
  if ((v = rc_cli_value("--minimize", argc, argv, i, &bad))) {
    o->minimize = v;
    return 1;
  }
  if (!bad && (v = rc_cli_value("--target", argc, argv, i, &bad))) {
    o->target = v;
    return 1;
  }
  if (!bad && (v = rc_cli_output_file(argc, argv, i, &bad)))
    return o->output = v, 1;
  if (!bad && (v = rc_cli_value("--front", argc, argv, i, &bad))) {
    o->front = v;
    return 1;
  }
  if (!bad && (v = rc_cli_value("--max-evals", argc, argv, i, &bad))) {
    if (rc_cli_number("--max-evals", v, &o->max_evals))
      return -1;
    if (!(o->max_evals >= 10 && o->max_evals <= 1e7 && o->max_evals == floor(o->max_evals))) {
      rc_error("--max-evals: '%s' must be a whole number from 10 to 10000000", v);
      return -1;
    }
    return 1;
  }
  return bad ? -1 : 0;
}

static const char optimize_usage[] =
    "Usage: ridecomfort optimize [MODEL OPTION]... --vary NAME[=LO:HI]...\n"
    "         --minimize RESPONSE [--subject-to 'RESPONSE<=LIMIT']...\n"
    "         [--at SPEED/ROAD[/WEIGHT]]... [-o BEST.params] [--format text|csv|json]\n"
    "       ridecomfort optimize [MODEL OPTION]... --vary NAME[=LO:HI]\n"
    "         --target RESPONSE=VALUE [--at SPEED/ROAD[/WEIGHT]]...\n"
    "       ridecomfort optimize [MODEL OPTION]... --vary NAME[=LO:HI]...\n"
    "         --minimize RESPONSE --front RESPONSE2[:N] [--subject-to ...]...\n"
    "Choose the design: minimise a response over parameters or DOE factor groups,\n"
    "keeping other responses within limits (NLopt's COBYLA), or find the value of one\n"
    "variable that brings a response to a target (a scan, then Brent's method).\n"
    "Several --at conditions: the worst of them counts, or their weighted mean when\n"
    "every one has a WEIGHT; each limit must hold at every condition. Exit status 1\n"
    "when the limits cannot all be met (the least-violating design is shown), the\n"
    "target is out of reach (the closest value is shown), or the evaluations run out.\n\n"
    "Options:\n"
    "      --vary NAME[=LO:HI]   a parameter or DOE factor group (k_t, c_sf, ...) over\n"
    "                            LO:HI in SI units (default: the DOE's +-range, 30 %)\n"
    "      --minimize RESPONSE   seat, rail (weighted), or any output's r.m.s.\n"
    "                            (names: 'ridecomfort sweep --help')\n"
    "      --subject-to R<=L     a limit (or R>=L) at every condition; repeatable\n"
    "      --target R=VALUE      goal seek, with exactly one --vary\n"
    "      --at SPEED/ROAD[/W]   a condition: km/h and ISO 8608 class (or G_d(n0) in\n"
    "                            m^3), optional weight; repeatable (default: --speed\n"
    "                            and --road)\n"
    "      --front R[:N]         the trade-off front of --minimize against response R,\n"
    "                            both low: N points (default 20, 2-200) by epsilon\n"
    "                            constraints on R (a row a point; plot it with 'plot\n"
    "                            front')\n"
    "      --max-evals N         designs to evaluate at most (default 3000; a front: per\n"
    "                            optimisation)\n"
    "  -o, --output FILE         write the best design as a parameter file (it opens\n"
    "                            in the workbench: ridecomfort -p FILE)\n\n";

/* "mount_1<=0.3": the quantity and value of --target. */
static int parse_target(const char *text, size_t *quantity, double *value)
{
  rc_opt_limit l;
  char buf[128];
  const char *eq = strchr(text, '=');
  if (!eq || strlen(text) >= sizeof buf - 1) {
    rc_error("--target: '%s' is not RESPONSE=VALUE", text);
    return -1;
  }
  /* RESPONSE=VALUE reads as the limit RESPONSE<=VALUE */
  snprintf(buf, sizeof buf, "%.*s<=%s", (int)(eq - text), text, eq + 1);
  if (rc_cli_vary_limit("--target", buf, &l))
    return -1;
  *quantity = l.quantity;
  *value = l.limit;
  return 0;
}

/* ------------------------------------------------------------------- emit */

static double percent(double now_v, double start)
{
  return start != 0 ? 100 * (now_v / start - 1) : NAN;
}

static void emit_text(const optimize_opts *o, const rc_opt_problem *pb, const rc_opt_result *r,
                      int goal, double target, double seconds)
{
  const char *oname = rc_quantity_name(pb->objective), *unit = rc_quantity_unit(pb->objective);
  char conds[512];
  rc_cli_vary_conditions_text(&o->st, pb, conds, sizeof conds);
  if (goal)
    printf("goal seek: %s = %g %s by %s, %s\n", oname, target, unit, rc_opt_var_name(&pb->vars[0]),
           conds);
  else
    printf("minimise %s, %s\n", oname, conds);
  const char *words[] = {"converged", "INFEASIBLE: no design meets every limit; the "
                         "least-violating one", "stopped at the evaluation limit, not converged",
                         "target reached", "target NOT reachable in the range; the closest value"};
  printf("status: %s (%s), %zu evaluations in %.3f s\n", rc_opt_outcome_names[r->outcome],
         words[r->outcome], r->evaluations, seconds);
  printf("  %-8s %14s %14s  %-7s %s\n", "variable", "start", "result", "unit", "range");
  for (size_t i = 0; i < pb->n_vars; ++i) {
    const rc_opt_var *v = &pb->vars[i];
    printf("  %-8s %14.6g %14.6g  %-7s %g:%g%s\n", rc_opt_var_name(v), r->x_start[i], r->x[i],
           rc_opt_var_unit(v), v->lo, v->hi,
           r->at_bound[i] < 0 ? "  at its lower end" : r->at_bound[i] > 0 ? "  at its upper end" : "");
  }
  printf("  %s: %.6g -> %.6g %s (%+.4g %s, %+.2f %%)\n", oname, r->objective_start,
         r->objective, unit, r->objective - r->objective_start, unit,
         percent(r->objective, r->objective_start));
  if (!isnan(r->other_root))
    printf("  another %s in range near %.4g %s\n", goal ? "solution" : "", r->other_root,
           rc_opt_var_unit(&pb->vars[0]));
  for (size_t j = 0; j < pb->n_limits; ++j) {
    const rc_opt_limit *l = &pb->limits[j];
    const double excess = l->upper ? r->limit_value[j] - l->limit : l->limit - r->limit_value[j];
    printf("  limit %s %s %g %s: %.6g (start %.6g)  %s\n", rc_quantity_name(l->quantity),
           l->upper ? "<=" : ">=", l->limit, rc_quantity_unit(l->quantity), r->limit_value[j],
           r->limit_start[j],
           r->active[j] ? "active" : excess > 0 ? "BROKEN" : "inactive");
  }
}

static void emit_csv(const rc_opt_problem *pb, const rc_opt_result *r, double seconds)
{
  char a[RC_NUM_SIZE], b[RC_NUM_SIZE], c[RC_NUM_SIZE], d[RC_NUM_SIZE], e[RC_NUM_SIZE];
  printf("item,name,start,result,unit,lower,upper,flag\n");
  printf("status,%s,,,,,,%zu evaluations %.3f s\n", rc_opt_outcome_names[r->outcome],
         r->evaluations, seconds);
  for (size_t i = 0; i < pb->n_vars; ++i)
    printf("variable,%s,%s,%s,%s,%s,%s,%s\n", rc_opt_var_name(&pb->vars[i]),
           rc_num(a, r->x_start[i]), rc_num(b, r->x[i]), rc_opt_var_unit(&pb->vars[i]),
           rc_num(c, pb->vars[i].lo), rc_num(d, pb->vars[i].hi),
           r->at_bound[i] < 0 ? "at-lower" : r->at_bound[i] > 0 ? "at-upper" : "");
  printf("objective,%s,%s,%s,%s,,,%s%%\n", rc_quantity_name(pb->objective),
         rc_num(a, r->objective_start), rc_num(b, r->objective), rc_quantity_unit(pb->objective),
         rc_num(e, percent(r->objective, r->objective_start)));
  for (size_t j = 0; j < pb->n_limits; ++j) {
    const rc_opt_limit *l = &pb->limits[j];
    printf("limit,%s,%s,%s,%s,%s,%s,%s\n", rc_quantity_name(l->quantity),
           rc_num(a, r->limit_start[j]), rc_num(b, r->limit_value[j]),
           rc_quantity_unit(l->quantity), l->upper ? "" : rc_num(c, l->limit),
           l->upper ? rc_num(d, l->limit) : "", r->active[j] ? "active" : "inactive");
  }
}

static void emit_json(const rc_opt_problem *pb, const rc_opt_result *r, double seconds)
{
  char a[RC_NUM_SIZE], b[RC_NUM_SIZE], c[RC_NUM_SIZE], d[RC_NUM_SIZE];
  printf("{\"status\": \"%s\", \"evaluations\": %zu, \"seconds\": %.6f, \"variables\": [",
         rc_opt_outcome_names[r->outcome], r->evaluations, seconds);
  for (size_t i = 0; i < pb->n_vars; ++i)
    printf("%s{\"name\": \"%s\", \"start\": %s, \"result\": %s, \"unit\": \"%s\", "
           "\"range\": [%s, %s], \"at_bound\": %d}",
           i ? ", " : "", rc_opt_var_name(&pb->vars[i]), rc_num(a, r->x_start[i]),
           rc_num(b, r->x[i]), rc_opt_var_unit(&pb->vars[i]), rc_num(c, pb->vars[i].lo),
           rc_num(d, pb->vars[i].hi), r->at_bound[i]);
  printf("], \"objective\": {\"name\": \"%s\", \"start\": %s, \"result\": %s, \"unit\": \"%s\"}",
         rc_quantity_name(pb->objective), rc_num(a, r->objective_start), rc_num(b, r->objective),
         rc_quantity_unit(pb->objective));
  printf(", \"limits\": [");
  for (size_t j = 0; j < pb->n_limits; ++j) {
    const rc_opt_limit *l = &pb->limits[j];
    printf("%s{\"name\": \"%s\", \"op\": \"%s\", \"limit\": %s, \"start\": %s, \"result\": %s, "
           "\"active\": %s}",
           j ? ", " : "", rc_quantity_name(l->quantity), l->upper ? "<=" : ">=",
           rc_num(a, l->limit), rc_num(b, r->limit_start[j]), rc_num(c, r->limit_value[j]),
           r->active[j] ? "true" : "false");
  }
  printf("]}\n");
}

/* The best design as a parameter file that reads back to it exactly. */
static int write_params(const char *path, const rc_opt_problem *pb, const rc_opt_result *r,
                        const char *name)
{
  rc_buf b;
  rc_buf_init(&b);
  rc_buf_printf(&b, "# ridecomfort %s optimize: %s, %s of", PACKAGE_VERSION,
                rc_opt_outcome_names[r->outcome], rc_quantity_name(pb->objective));
  for (size_t i = 0; i < pb->n_vars; ++i)
    rc_buf_printf(&b, " %s", rc_opt_var_name(&pb->vars[i]));
  rc_buf_puts(&b, "\n");
  rc_cli_params_text_named(&b, &r->params, name);
  const int rc = rc_io_emit(&b, path);
  rc_buf_free(&b);
  return rc;
}

/* ---------------------------------------------------------------- front */

/* "z_e" or "z_e:30" of --front: the quantity and the number of points. */
static int parse_front(const char *text, size_t objective, size_t *quantity, size_t *n)
{
  char name[64];
  const char *colon = strchr(text, ':');
  const size_t len = colon ? (size_t)(colon - text) : strlen(text);
  if (len == 0 || len >= sizeof name) {
    rc_error("--front: '%s' is not RESPONSE[:N]", text);
    return -1;
  }
  memcpy(name, text, len);
  name[len] = '\0';
  const int q = rc_quantity_lookup(name);
  if (q < 0) {
    rc_cli_vary_unknown("--front", name);
    return -1;
  }
  if ((size_t)q == objective) {
    rc_error("--front: %s is the response minimised; give another", name);
    return -1;
  }
  *quantity = (size_t)q;
  *n = 20;
  if (colon) {
    double v;
    if (rc_cli_number("--front", colon + 1, &v))
      return -1;
    if (!(v >= 2 && v <= 200 && v == floor(v))) {
      rc_error("--front: '%s' points must be a whole number from 2 to 200", colon + 1);
      return -1;
    }
    *n = (size_t)v;
  }
  return 0;
}

static void emit_front(const optimize_opts *o, const rc_opt_problem *pb, size_t second,
                       const rc_front_point *pts, size_t n, size_t evals, double seconds,
                       rc_format fmt)
{
  const char *an = rc_quantity_name(pb->objective), *bn = rc_quantity_name(second);
  char x[RC_NUM_SIZE], y[RC_NUM_SIZE];
  if (fmt == RC_FMT_TEXT) {
    char conds[512];
    rc_cli_vary_conditions_text(&o->st, pb, conds, sizeof conds);
    printf("trade-off front: minimise %s subject to %s <= epsilon, %zu points, %s\n", an, bn, n,
           conds);
    printf("%zu optimisations, %zu evaluations in %.3f s\n", n + 1, evals, seconds);
    printf("  %5s %12s %12s", "point", an, bn);
    for (size_t i = 0; i < pb->n_vars; ++i)
      printf(" %12s", rc_opt_var_name(&pb->vars[i]));
    printf("  status\n");
    printf("  %5s %12s %12s", "", rc_quantity_unit(pb->objective), rc_quantity_unit(second));
    for (size_t i = 0; i < pb->n_vars; ++i)
      printf(" %12s", rc_opt_var_unit(&pb->vars[i]));
    printf("\n");
  } else if (fmt == RC_FMT_CSV) {
    printf("point,%s,%s", an, bn);
    for (size_t i = 0; i < pb->n_vars; ++i)
      printf(",%s", rc_opt_var_name(&pb->vars[i]));
    printf(",status\n");
  } else {
    printf("{\"minimize\": \"%s\", \"against\": \"%s\", \"evaluations\": %zu, "
           "\"seconds\": %.6f, \"points\": [", an, bn, evals, seconds);
  }
  for (size_t k = 0; k < n; ++k) {
    const rc_front_point *p = &pts[k];
    const char *st = rc_opt_outcome_names[p->outcome];
    if (fmt == RC_FMT_TEXT) {
      printf("  %5zu %12.6g %12.6g", k + 1, p->a, p->b);
      for (size_t i = 0; i < pb->n_vars; ++i)
        printf(" %12.6g", p->x[i]);
      printf("  %s\n", st);
    } else if (fmt == RC_FMT_CSV) {
      printf("%zu,%s,%s", k + 1, rc_num(x, p->a), rc_num(y, p->b));
      for (size_t i = 0; i < pb->n_vars; ++i)
        printf(",%s", rc_num(x, p->x[i]));
      printf(",%s\n", st);
    } else {
      printf("%s{\"%s\": %s, \"%s\": %s, \"variables\": {", k ? ", " : "", an,
             rc_num(x, p->a), bn, rc_num(y, p->b));
      for (size_t i = 0; i < pb->n_vars; ++i)
        printf("%s\"%s\": %s", i ? ", " : "", rc_opt_var_name(&pb->vars[i]),
               rc_num(x, p->x[i]));
      printf("}, \"status\": \"%s\"}", st);
    }
  }
  if (fmt == RC_FMT_JSON)
    printf("]}\n");
}

static int run_front(const optimize_opts *o, rc_opt_problem *pb, rc_format fmt)
{
  size_t second, n;
  if (parse_front(o->front, pb->objective, &second, &n))
    return RC_EXIT_USAGE;
  rc_front_point *pts = calloc(n, sizeof *pts);
  if (!pts) {
    rc_error("optimize: out of memory");
    return RC_EXIT_FAILURE;
  }
  rc_cli_opt_progress prog;
  rc_cli_opt_progress_init(&prog, "optimize --front", pb);
  size_t evals = 0;
  const double t0 = rc_io_now();
  const rc_status s = rc_front(pb, second, n, pts, &evals);
  const double seconds = rc_io_now() - t0;
  rc_cli_opt_progress_end(&prog);
  int status = RC_EXIT_OK;
  if (s != RC_OK) {
    rc_error("optimize: %s", rc_strerror(s));
    status = RC_EXIT_FAILURE;
  } else {
    emit_front(o, pb, second, pts, n, evals, seconds, fmt);
    size_t infeasible = 0;
    for (size_t k = 0; k < n; ++k)
      infeasible += pts[k].outcome == RC_OPT_INFEASIBLE;
    if (infeasible)
      rc_error("optimize: %zu of %zu front points meet no design within the limits", infeasible,
               n);
  }
  free(pts);
  return status;
}

/* The objective of the problem: --target's response and value (goal seek, *goal set),
 * or --minimize's response. 0, or -1 after a message. */
static int optimize_objective(const optimize_opts *o, rc_opt_problem *pb, int *goal,
                              double *target)
{
  *goal = o->target != NULL;
  if (*goal) {
    if (pb->n_vars != 1 || pb->n_limits) {
      rc_error("--target: goal seek takes exactly one --vary and no --subject-to");
      return -1;
    }
    return parse_target(o->target, &pb->objective, target);
  }
  const int q = rc_quantity_lookup(o->minimize);
  if (q < 0) {
    rc_cli_vary_unknown("--minimize", o->minimize);
    return -1;
  }
  pb->objective = (size_t)q;
  return 0;
}

/* The options into *o and the problem into *pb: RC_CLI_CONTINUE, or the exit status
 * (help, or a refusal after its message). */
static int optimize_parse(int argc, char **argv, rc_cli_model *m, optimize_opts *o,
                          rc_format *fmt, rc_opt_problem *pb, int *goal, double *target)
{
  memset(o, 0, sizeof *o);
  rc_cli_model_init(m);
  rc_cli_vary_init(&o->st, m);
  const char *const help[] = {optimize_usage, rc_cli_model_help, NULL};
  int status = rc_cli_parse_model(argc, argv, help, fmt, m, optimize_option, o);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (!!o->minimize == (o->target != NULL)) {
    rc_error("optimize: give --minimize RESPONSE or --target RESPONSE=VALUE; see "
             "'ridecomfort optimize --help'");
    return RC_EXIT_USAGE;
  }
  if (rc_cli_vary_finish(&o->st, pb) || optimize_objective(o, pb, goal, target))
    return RC_EXIT_USAGE;
  pb->max_evals = (size_t)o->max_evals;
  if (o->front && *goal) {
    rc_error("--front: a front needs --minimize, not --target");
    return RC_EXIT_USAGE;
  }
  if (o->front && o->output) {
    rc_error("--front: a front is many designs; -o writes one (drop -o, or run without "
             "--front)");
    return RC_EXIT_USAGE;
  }
  return RC_CLI_CONTINUE;
}

/* The result in the format asked for, -o's parameter file, and a line on stderr
 * when it is not an optimum reached: the exit status. */
static int optimize_emit(const optimize_opts *o, const rc_cli_model *m, const rc_opt_problem *pb,
                         const rc_opt_result *r, rc_format fmt, int goal, double target,
                         double seconds)
{
  if (fmt == RC_FMT_TEXT)
    emit_text(o, pb, r, goal, target, seconds);
  else if (fmt == RC_FMT_CSV)
    emit_csv(pb, r, seconds);
  else
    emit_json(pb, r, seconds);
  if (o->output && write_params(o->output, pb, r, m->name))
    return RC_EXIT_FAILURE;
  if (r->outcome == RC_OPT_INFEASIBLE)
    rc_error("optimize: no design in the ranges meets every limit");
  else if (r->outcome == RC_GOAL_UNREACHABLE)
    rc_error("optimize: %s = %g is not reached in the range; closest %.6g at %s = %.6g",
             rc_quantity_name(pb->objective), target, r->objective, rc_opt_var_name(&pb->vars[0]),
             r->x[0]);
  else if (r->outcome == RC_OPT_MAXEVAL)
    rc_error("optimize: not converged in %zu evaluations (--max-evals)", r->evaluations);
  const int done = r->outcome == RC_OPT_OPTIMUM || r->outcome == RC_GOAL_REACHED;
  return done ? RC_EXIT_OK : RC_EXIT_FAILURE;
}

int rc_cmd_optimize(int argc, char **argv)
{
  rc_cli_model m;
  optimize_opts o;
  rc_format fmt = RC_FMT_TEXT;
  rc_opt_problem pb;
  int goal = 0;
  double target = 0;
  int status = optimize_parse(argc, argv, &m, &o, &fmt, &pb, &goal, &target);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (o.front)
    return run_front(&o, &pb, fmt);
  rc_opt_result r;
  rc_cli_opt_progress prog;
  rc_cli_opt_progress_init(&prog, "optimize", &pb);
  const double t0 = rc_io_now();
  const rc_status st = goal ? rc_goal_seek(&pb, target, &r) : rc_optimize(&pb, &r);
  const double seconds = rc_io_now() - t0;
  rc_cli_opt_progress_end(&prog);
  if (st != RC_OK) {
    rc_error("optimize: %s", rc_strerror(st));
    return RC_EXIT_FAILURE;
  }
  return optimize_emit(&o, &m, &pb, &r, fmt, goal, target, seconds);
}
