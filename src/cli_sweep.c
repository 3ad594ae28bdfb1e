/* ridecomfort sweep and sweep merge: every response over a 1-D or 2-D grid of
 * designs, as CSV; sharded like doe, then merged. parse -> run (sweep.c) -> emit. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "buf.h"
#include "cli.h"
#include "cli_vary.h"
#include "optimize.h"

typedef struct {
  rc_cli_vary st;
  const char *output;
  size_t shard, n_shards;
  int threads;
} sweep_opts;

static int sweep_option(void *ctx, int argc, char **argv, int *i)
{
  sweep_opts *o = ctx;
  int bad = 0;
  const char *v;
  const int r = rc_cli_vary_option(&o->st, argc, argv, i);
  if (r)
    return r;
  if ((v = rc_cli_output_file(argc, argv, i, &bad)))
    return o->output = v, 1;
  if (!bad && (v = rc_cli_value("--shard", argc, argv, i, &bad)))
    return rc_io_shard(v, &o->shard, &o->n_shards) ? -1 : 1;
  if (!bad && (v = rc_cli_value("--threads", argc, argv, i, &bad)))
    return rc_io_threads(v, &o->threads) ? -1 : 1;
  return bad ? -1 : 0;
}

static const char sweep_usage[] =
    "Usage: ridecomfort sweep [MODEL OPTION]... --vary NAME=[log:]LO:HI:N\n"
    "         [--vary NAME=[log:]LO:HI:N] [--at SPEED/ROAD]... [-o FILE]\n"
    "         [--shard K/N] [--threads N]\n"
    "       ridecomfort sweep merge [-o FILE] FILE...\n"
    "Every response over a grid of designs, as CSV: one or two variables (parameters\n"
    "or DOE factor groups), N points each from LO to HI, evenly spaced or (log:) in\n"
    "ratio; a row a point and condition. Columns: point (1-based; the first variable\n"
    "changes fastest), the variables, speed_kmh, gd0_m3, then the responses.\n"
    "--shard K/N computes only points K, K+N, ... and ends the slice with a settings\n"
    "line; 'sweep merge' joins the slices, in any order, into the whole table.\n\n"
    "Options:\n"
    "      --vary NAME=[log:]LO:HI:N  a parameter or DOE factor group (SI units)\n"
    "      --at SPEED/ROAD    a condition (km/h, class A..H or G_d(n0) in m^3);\n"
    "                         repeatable (default: --speed and --road)\n"
    "  -o, --output FILE      write the table to FILE (atomically), not stdout\n"
    "      --shard K/N        compute only the K-th of N slices\n"
    "      --threads N        OpenMP threads (default: all cores); results do not\n"
    "                         depend on it\n\n";

/* Responses, from the quantity table. */
static void response_help(void)
{
  fputs("Responses: ", stdout);
  for (size_t k = 0; k < RC_N_QUANTITIES; ++k)
    printf("%s%s", k ? " " : "", rc_quantity_name(k));
  fputs("\n  (seat and rail weighted as --weighting says; the others unweighted r.m.s.)\n\n",
        stdout);
}

/* FNV-1a of the vehicle, so merge refuses slices of different vehicles. */
static uint64_t params_hash(const rc_params *p)
{
  uint64_t h = 1469598103934665603ULL;
  char num[RC_NUM_SIZE];
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    for (const char *c = rc_num(num, rc_params_get(p, i)); *c; ++c)
      h = (h ^ (unsigned char)*c) * 1099511628211ULL;
  return h;
}

static void settings_line(rc_buf *b, const sweep_opts *o, const rc_opt_problem *pb,
                          size_t points)
{
  char n1[RC_NUM_SIZE], n2[RC_NUM_SIZE];
  rc_buf_puts(b, "# ridecomfort sweep:");
  for (size_t v = 0; v < pb->n_vars; ++v)
    rc_buf_printf(b, " vary=%s=%s%s:%s:%zu", rc_opt_var_name(&pb->vars[v]),
                  o->st.log_grid[v] ? "log:" : "", rc_num(n1, pb->vars[v].lo),
                  rc_num(n2, pb->vars[v].hi), o->st.points[v]);
  for (size_t k = 0; k < pb->n_conds; ++k)
    rc_buf_printf(b, " at=%s/%s", rc_num(n1, pb->conds[k].speed_kmh), rc_num(n2, pb->conds[k].gd0));
  rc_buf_printf(b, " waviness=%s weighting=%s band=%s:", rc_num(n1, pb->conds[0].waviness),
                rc_weighting_names[pb->conds[0].weighting], rc_num(n2, pb->conds[0].f1));
  rc_buf_printf(b, "%s params=%016llx points=%zu conditions=%zu",
                rc_num(n1, pb->conds[0].f2), (unsigned long long)params_hash(pb->base), points,
                pb->n_conds);
  if (o->n_shards > 1)
    rc_buf_printf(b, " shard=%zu/%zu", o->shard + 1, o->n_shards);
  rc_buf_puts(b, "\n");
}

static void emit_table(rc_buf *b, const rc_sweep *sw, const double *out)
{
  char num[RC_NUM_SIZE];
  rc_buf_puts(b, "point");
  for (size_t v = 0; v < sw->n_vars; ++v)
    rc_buf_printf(b, ",%s", rc_opt_var_name(&sw->vars[v]));
  rc_buf_puts(b, ",speed_kmh,gd0_m3");
  for (size_t q = 0; q < RC_N_QUANTITIES; ++q)
    rc_buf_printf(b, ",%s", rc_quantity_name(q));
  rc_buf_puts(b, "\n");
  const size_t n_mine = rc_sweep_shard_points(sw);
  for (size_t i = 0; i < n_mine && !b->failed; ++i) {
    const size_t p = sw->shard + i * sw->n_shards;
    for (size_t k = 0; k < sw->n_conds; ++k) {
      rc_buf_printf(b, "%zu,%s", p + 1, rc_num(num, sw->values[0][p % sw->n[0]]));
      if (sw->n_vars > 1)
        rc_buf_printf(b, ",%s", rc_num(num, sw->values[1][p / sw->n[0]]));
      rc_buf_printf(b, ",%s", rc_num(num, sw->conds[k].speed_kmh));
      rc_buf_printf(b, ",%s", rc_num(num, sw->conds[k].gd0));
      const double *row = out + (i * sw->n_conds + k) * RC_N_QUANTITIES;
      for (size_t q = 0; q < RC_N_QUANTITIES; ++q)
        rc_buf_printf(b, ",%s", rc_num(num, row[q]));
      rc_buf_puts(b, "\n");
    }
  }
}

static int write_out(const char *path, const rc_buf *b)
{
  return rc_io_emit(b, path) ? RC_EXIT_FAILURE : RC_EXIT_OK;
}

static int cmd_merge(int argc, char **argv);

/* The options into *o and the grid's problem into *pb, its point count in *total:
 * RC_CLI_CONTINUE, or the exit status (help, or a refusal after its message). */
static int sweep_parse(int argc, char **argv, rc_cli_model *m, sweep_opts *o, rc_opt_problem *pb,
                       size_t *total)
{
  memset(o, 0, sizeof *o);
  o->n_shards = 1;
  rc_cli_model_init(m);
  rc_cli_vary_init(&o->st, m);
  o->st.grid = 1;
  for (int i = 1; i < argc; ++i)
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      fputs(sweep_usage, stdout);
      response_help();
      fputs(rc_cli_model_help, stdout);
      return RC_EXIT_OK;
    }
  int status = rc_cli_parse_model(argc, argv, NULL, NULL, m, sweep_option, o);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (rc_cli_vary_finish(&o->st, pb))
    return RC_EXIT_USAGE;
  if (pb->n_limits) {
    rc_error("sweep: --subject-to is for optimize and plot carpet; sweep writes every response");
    return RC_EXIT_USAGE;
  }
  *total = o->st.points[0] * (pb->n_vars > 1 ? o->st.points[1] : 1);
  if (*total > 100000000) {
    rc_error("sweep: %zu points: at most 10^8 a run (use --shard)", *total);
    return RC_EXIT_USAGE;
  }
  return RC_CLI_CONTINUE;
}

/* This shard's points at every condition into *out, the grid values into grid[]
 * (both malloc'd, freed by the caller), with progress on a terminal. */
static int sweep_run(const sweep_opts *o, const rc_opt_problem *pb, rc_sweep *sw,
                     double *grid[2], double **out)
{
  *sw = (rc_sweep){.base = pb->base, .vars = pb->vars, .n_vars = pb->n_vars, .conds = pb->conds,
                   .n_conds = pb->n_conds, .shard = o->shard, .n_shards = o->n_shards,
                   .threads = o->threads};
  for (size_t v = 0; v < pb->n_vars; ++v) {
    sw->n[v] = o->st.points[v];
    grid[v] = malloc(sw->n[v] * sizeof(double));
    if (grid[v])
      rc_sweep_grid(pb->vars[v].lo, pb->vars[v].hi, sw->n[v], o->st.log_grid[v], grid[v]);
    sw->values[v] = grid[v];
  }
  const size_t n_mine = rc_sweep_shard_points(sw);
  *out = malloc((n_mine ? n_mine : 1) * pb->n_conds * RC_N_QUANTITIES * sizeof(double));
  if (!*out || !grid[0] || (pb->n_vars > 1 && !grid[1])) {
    rc_error("sweep: out of memory");
    return RC_EXIT_FAILURE;
  }
  rc_io_progress ps;
  rc_io_progress_begin(&ps, "ridecomfort sweep", "points");
  sw->progress = rc_io_progress_fn;
  sw->progress_ctx = &ps;
  size_t failed = 0;
  const rc_status st = rc_sweep_run(sw, *out, &failed);
  rc_io_progress_end(&ps);
  sw->progress = NULL, sw->progress_ctx = NULL;   /* ps ends here */
  if (st != RC_OK) {
    rc_error("sweep: point %zu: %s", failed + 1, rc_strerror(st));
    return RC_EXIT_FAILURE;
  }
  return RC_EXIT_OK;
}

/* The table, and a shard's settings line, to stdout or the --output file. */
static int sweep_emit(const sweep_opts *o, const rc_opt_problem *pb, const rc_sweep *sw,
                      const double *out, size_t total)
{
  rc_buf b;
  rc_buf_init(&b);
  emit_table(&b, sw, out);
  if (o->n_shards > 1)
    settings_line(&b, o, pb, total);
  const int rc = write_out(o->output, &b);
  rc_buf_free(&b);
  return rc;
}

int rc_cmd_sweep(int argc, char **argv)
{
  if (argc > 1 && !strcmp(argv[1], "merge"))
    return cmd_merge(argc - 1, argv + 1);
  rc_cli_model m;
  sweep_opts o;
  rc_opt_problem pb;
  size_t total = 0;
  int rc = sweep_parse(argc, argv, &m, &o, &pb, &total);
  if (rc != RC_CLI_CONTINUE)
    return rc;
  double *grid[2] = {NULL, NULL}, *out = NULL;
  rc_sweep sw;
  rc = sweep_run(&o, &pb, &sw, grid, &out);
  if (rc == RC_EXIT_OK)
    rc = sweep_emit(&o, &pb, &sw, out, total);
  free(out);
  free(grid[0]);
  free(grid[1]);
  return rc;
}

/* ---------------------------------------------------------------- merge */

static const char merge_usage[] =
    "Usage: ridecomfort sweep merge [-o FILE] FILE...\n"
    "Join the slices of 'ridecomfort sweep --shard K/N' (any order) into the whole\n"
    "table, in point order; every slice must come from the same sweep, each once.\n\n"
    "  -o FILE    write the table to FILE (atomically), not stdout\n"
    "  -h, --help show this help and exit\n";

typedef struct {
  const char *line;   /* a data row, in its file's buffer */
  size_t len;
  size_t point;
  size_t order;       /* its place in the file: rows of a point keep their order */
} merge_row;

static int row_cmp(const void *a, const void *b)
{
  const merge_row *x = a, *y = b;
  if (x->point != y->point)
    return x->point < y->point ? -1 : 1;
  return x->order < y->order ? -1 : x->order > y->order;
}

typedef struct {
  char *text;
  char settings[1024];   /* without shard= */
  size_t k, n;
  const char *header;
  size_t header_len;
} merge_file;

/* Read one slice: header, rows into *rows, settings line last. */
static int read_slice(const char *path, merge_file *f, merge_row **rows, size_t *n_rows,
                      size_t *cap)
{
  size_t length;
  f->text = rc_read_file(path, &length);
  if (!f->text) {
    rc_error("%s: %s", path, strerror(errno));
    return -1;
  }
  size_t line_no = 0;
  int have_settings = 0;
  for (char *p = f->text; *p;) {
    char *end = strchr(p, '\n');
    const size_t len = end ? (size_t)(end - p) : strlen(p);
    ++line_no;
    if (have_settings) {
      rc_error("%s:%zu: text after the settings line", path, line_no);
      return -1;
    }
    if (line_no == 1) {
      if (strncmp(p, "point,", 6)) {
        rc_error("%s:1: not a sweep table (no 'point,...' header)", path);
        return -1;
      }
      f->header = p, f->header_len = len;
    } else if (*p == '#') {
      char *sh = strstr(p, " shard=");
      unsigned long k, n;
      if (!sh || sh > p + len || sscanf(sh, " shard=%lu/%lu", &k, &n) != 2 || k < 1 || k > n) {
        rc_error("%s:%zu: not the settings line of a sweep --shard slice", path, line_no);
        return -1;
      }
      snprintf(f->settings, sizeof f->settings, "%.*s", (int)(sh - p), p);
      f->k = k, f->n = n;
      have_settings = 1;
    } else {
      char *stop;
      errno = 0;
      const unsigned long point = strtoul(p, &stop, 10);
      if (errno || stop == p || *stop != ',' || point < 1) {
        rc_error("%s:%zu: point: not a point number", path, line_no);
        return -1;
      }
      if (*n_rows == *cap) {
        *cap = *cap ? 2 * *cap : 4096;
        merge_row *grown = realloc(*rows, *cap * sizeof **rows);
        if (!grown) {
          rc_error("sweep merge: out of memory");
          return -1;
        }
        *rows = grown;
      }
      (*rows)[(*n_rows)++] = (merge_row){p, len, point, *n_rows};
    }
    p = end ? end + 1 : p + len;
  }
  if (!have_settings) {
    rc_error("%s: no settings line: not a sweep --shard slice", path);
    return -1;
  }
  return 0;
}

static int cmd_merge(int argc, char **argv)
{
  rc_merge_args args;
  const int st = rc_cli_merge_args(argc, argv, "sweep merge", merge_usage, 0, &args);
  if (st != RC_CLI_CONTINUE)
    return st;
  const char *out = args.out, *const *paths = args.files;
  const size_t n_paths = args.n_files;
  merge_file *files = calloc(n_paths, sizeof *files);
  merge_row *rows = NULL;
  size_t n_rows = 0, cap = 0;
  unsigned char *seen = NULL;
  int rc = files ? RC_EXIT_OK : RC_EXIT_FAILURE;
  for (size_t f = 0; f < n_paths && rc == RC_EXIT_OK; ++f) {
    if (read_slice(paths[f], &files[f], &rows, &n_rows, &cap))
      rc = RC_EXIT_USAGE;
    else if (f && (strcmp(files[f].settings, files[0].settings) || files[f].n != files[0].n ||
                   files[f].header_len != files[0].header_len ||
                   memcmp(files[f].header, files[0].header, files[0].header_len))) {
      rc_error("%s: a slice of another sweep than %s", paths[f], paths[0]);
      rc = RC_EXIT_USAGE;
    }
  }
  if (rc == RC_EXIT_OK && !(seen = calloc(files[0].n + 1, 1)))
    rc = RC_EXIT_FAILURE;
  for (size_t f = 0; f < n_paths && rc == RC_EXIT_OK; ++f) {
    if (seen[files[f].k]++) {
      rc_error("%s: slice %zu/%zu given twice", paths[f], files[f].k, files[f].n);
      rc = RC_EXIT_USAGE;
    }
  }
  for (size_t k = 1; rc == RC_EXIT_OK && k <= files[0].n; ++k)
    if (!seen[k]) {
      rc_error("sweep merge: slice %zu/%zu is missing", k, files[0].n);
      rc = RC_EXIT_USAGE;
    }
  size_t points = 0, conds = 0;
  if (rc == RC_EXIT_OK) {
    const char *pp = strstr(files[0].settings, " points="), *cc = strstr(files[0].settings, " conditions=");
    if (!pp || !cc || sscanf(pp, " points=%zu", &points) != 1 || sscanf(cc, " conditions=%zu", &conds) != 1 ||
        n_rows != points * conds) {
      rc_error("%s: the slices hold %zu rows, not the sweep's points x conditions", paths[0], n_rows);
      rc = RC_EXIT_USAGE;
    }
  }
  if (rc == RC_EXIT_OK) {
    qsort(rows, n_rows, sizeof *rows, row_cmp);
    for (size_t i = 0; i < n_rows && rc == RC_EXIT_OK; ++i)
      if (rows[i].point != i / conds + 1) {
        rc_error("sweep merge: point %zu appears out of place", rows[i].point);
        rc = RC_EXIT_USAGE;
      }
  }
  if (rc == RC_EXIT_OK) {
    rc_buf b;
    rc_buf_init(&b);
    rc_buf_add(&b, files[0].header, files[0].header_len);
    rc_buf_puts(&b, "\n");
    for (size_t i = 0; i < n_rows; ++i) {
      rc_buf_add(&b, rows[i].line, rows[i].len);
      rc_buf_puts(&b, "\n");
    }
    rc = write_out(out, &b);
    rc_buf_free(&b);
  }
  for (size_t f = 0; files && f < n_paths; ++f)
    free(files[f].text);
  free(files);
  free(rows);
  free(seen);
  return rc;
}
