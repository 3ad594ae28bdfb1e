/* ridecomfort sensitivity merge: the outputs of the shards joined, each point once,
 * then analysed as one run. */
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
#include "cli_io.h"
#include "cli_sensitivity.h"

/* ---------------------------------------------------------------- merge */

static const char merge_usage[] =
    "Usage: ridecomfort sensitivity merge [--format text|csv|json] [-o FILE] FILE...\n"
    "Join the outputs of 'ridecomfort sensitivity --shard K/N' (one FILE a shard, in\n"
    "any order) and print the indices exactly as one run would, refusing shards of\n"
    "other settings, a shard given twice and missing points.\n\n"
    "  -o FILE    write the output to FILE instead of stdout\n";

/* The settings line of a shard's text (its last line starting "# ridecomfort
 * sensitivity"), NUL-terminated in place. */
static char *shard_settings(char *text)
{
  char *found = NULL;
  for (char *p = text; (p = strstr(p, "# ridecomfort sensitivity ")); ++p)
    if (p == text || p[-1] == '\n')
      found = p;
  if (found) {
    char *nl = strchr(found, '\n');
    if (nl)
      *nl = '\0';
  }
  return found;
}

/* The rows of one shard (rc_csv_read skips the settings line) into y, each point
 * once; points of other shards untouched. */
static int read_rows(const char *path, const sens_study *s, double *y, unsigned char *seen)
{
  rc_csv t;
  if (rc_csv_read(path, &t))
    return -1;
  size_t n_out = s->n_speeds * RC_N_OUTPUTS, np = s->n * group_size(s);
  int rc = 0;
  if (t.n_cols != n_out + 1) {
    rc_error("%s:%zu: %zu columns, not point and %zu outputs", path, t.header_line, t.n_cols,
             n_out);
    rc = -1;
  }
  for (size_t r = 0; r < t.n_rows && rc == 0; ++r) {
    const char **cell = t.cell + r * t.n_cols;
    char *end;
    unsigned long long q = cell[0] ? strtoull(cell[0], &end, 10) : 0;
    if (!cell[0] || end == cell[0] || *end || q >= np) {
      rc_error("%s:%zu: point: not a point of the study (0..%zu)", path, t.line[r], np - 1);
      rc = -1;
    } else if (t.n_fields[r] != t.n_cols) {
      rc_error("%s:%zu: %zu fields, the header has %zu", path, t.line[r], t.n_fields[r],
               t.n_cols);
      rc = -1;
    } else if (seen[q]++) {
      rc_error("%s:%zu: point %llu: given twice (a shard merged twice?)", path, t.line[r], q);
      rc = -1;
    }
    for (size_t o = 0; o < n_out && rc == 0; ++o)
      if (rc_parse_double(cell[1 + o], &y[q * n_out + o]) != RC_OK) {
        rc_error("%s:%zu: %s: not a finite number", path, t.line[r], t.name[1 + o]);
        rc = -1;
      }
  }
  rc_csv_free(&t);
  return rc;
}

static char *strip_shard(const char *settings, size_t *k, size_t *n)
{
  char *copy = strdup(settings);
  if (!copy)
    return NULL;
  char *sh = strstr(copy, " shard=");
  unsigned long kk = 1, nn = 1;
  if (sh) {
    sscanf(sh, " shard=%lu/%lu", &kk, &nn);
    *sh = '\0';
  }
  *k = kk;
  *n = nn;
  return copy;
}

/* The shards read so far: the first one's study and settings, the outputs of every
 * point, and which points and shards have been seen. */
typedef struct {
  sens_study s;
  char *first;           /* the settings line without its shard, from the first file */
  const char *first_path;
  size_t n_shards;
  double *y;
  unsigned char *seen, *shard_seen;
} merge_state;

static size_t merge_points(const merge_state *ms)
{
  return ms->s.n * group_size(&ms->s);
}

/* The first file sets the study and allocates the tables. */
static int merge_start(merge_state *ms, const char *path, char *base, size_t n)
{
  if (rc_sens_cli_from_settings(base, &ms->s) || n < 1) {
    rc_error("%s: the settings line is malformed", path);
    return RC_EXIT_USAGE;
  }
  ms->first = base;
  ms->first_path = path;
  ms->n_shards = n;
  const size_t np = merge_points(ms);
  ms->y = malloc(np * ms->s.n_speeds * RC_N_OUTPUTS * sizeof *ms->y);
  ms->seen = calloc(np, 1);
  ms->shard_seen = calloc(n, 1);
  if (!ms->y || !ms->seen || !ms->shard_seen) {
    rc_error("sensitivity merge: out of memory");
    return RC_EXIT_FAILURE;
  }
  return RC_EXIT_OK;
}

/* One shard's output: its settings must be the first file's, its shard new. */
static int merge_file(merge_state *ms, const char *path, int first)
{
  size_t length;
  char *text = rc_read_file(path, &length);
  if (!text) {
    rc_error("%s: %s", path, strerror(errno));
    return RC_EXIT_USAGE;
  }
  char *settings = shard_settings(text);
  size_t k = 0, n = 0;
  char *base = settings ? strip_shard(settings, &k, &n) : NULL;
  int rc = base ? RC_EXIT_OK : RC_EXIT_USAGE;
  if (!settings)
    rc_error("%s: no '# ridecomfort sensitivity' settings line (not a shard's output)", path);
  else if (first && base) {
    rc = merge_start(ms, path, base, n);
    if (ms->first == base)
      base = NULL;   /* kept */
  } else if (base && (strcmp(base, ms->first) || n != ms->n_shards)) {
    rc_error("%s: run with other settings than %s (mixed settings)", path, ms->first_path);
    rc = RC_EXIT_USAGE;
  }
  if (rc == RC_EXIT_OK && (k < 1 || k > ms->n_shards || ms->shard_seen[k - 1]++)) {
    rc_error("%s: shard %zu/%zu given twice", path, k, ms->n_shards);
    rc = RC_EXIT_USAGE;
  }
  if (rc == RC_EXIT_OK && read_rows(path, &ms->s, ms->y, ms->seen))
    rc = RC_EXIT_USAGE;
  free(base);
  free(text);
  return rc;
}

/* Every point of the study, from some shard. */
static int merge_complete(const merge_state *ms)
{
  const size_t np = merge_points(ms);
  for (size_t q = 0; q < np; ++q)
    if (!ms->seen[q]) {
      size_t given = 0;
      for (size_t k = 0; k < ms->n_shards; ++k)
        given += ms->shard_seen[k];
      rc_error("sensitivity merge: point %zu is missing (%zu of %zu shards given)", q, given,
               ms->n_shards);
      return 0;
    }
  return 1;
}

int rc_cmd_sensitivity_merge(int argc, char **argv)
{
  rc_merge_args args;
  const int st = rc_cli_merge_args(argc, argv, "sensitivity merge", merge_usage, 1, &args);
  if (st != RC_CLI_CONTINUE)
    return st;
  merge_state ms = {.first = NULL};
  int rc = RC_EXIT_OK;
  for (size_t f = 0; rc == RC_EXIT_OK && f < args.n_files; ++f)
    rc = merge_file(&ms, args.files[f], f == 0);
  if (rc == RC_EXIT_OK && !merge_complete(&ms))
    rc = RC_EXIT_USAGE;
  double *u = NULL;
  if (rc == RC_EXIT_OK && rc_sens_cli_points(&ms.s, &u) != RC_OK) {
    rc_error("sensitivity merge: out of memory");
    rc = RC_EXIT_FAILURE;
  }
  if (rc == RC_EXIT_OK)
    rc = rc_sens_cli_emit(&ms.s, u, ms.y, args.fmt, args.out);
  free(ms.first);
  free(ms.y);
  free(u);
  free(ms.seen);
  free(ms.shard_seen);
  return rc;
}
