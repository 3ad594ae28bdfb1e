/* The replay behind `make bench-tui`: a key script read from a file, and the
 * key-to-redraw times it measured (a CSV and a summary on stdout). */
#include <config.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_io.h"
#include "tui_app.h"

/* Whitespace-separated tokens: a key name of the key table (Up, Enter, C-r, ...)
 * or characters typed one by one; '#' starts a comment. */
bool rc_tui_load_script(app *a, const char *path, char *err, size_t size)
{
  size_t length;
  char *text = rc_read_file(path, &length);
  if (!text) {
    snprintf(err, size, "%s: %s", path, rc_io_strerror(errno));
    return false;
  }
  size_t cap = 256;
  a->script = malloc(cap * sizeof *a->script);
  for (char *line = strtok(text, "\n"); line && a->script; line = strtok(NULL, "\n")) {
    char *hash = strchr(line, '#');
    if (hash)
      *hash = '\0';
    for (char *p = line; *p;) {
      while (*p == ' ' || *p == '\t')
        ++p;
      if (!*p)
        break;
      char tok[128];
      size_t n = 0;
      while (p[n] && p[n] != ' ' && p[n] != '\t' && n + 1 < sizeof tok)
        tok[n] = p[n], ++n;
      tok[n] = '\0';
      p += n;
      const int named = n > 1 ? rc_tui_key_named(tok) : 0;
      for (size_t i = 0; i < (named ? 1 : n); ++i) {
        if (a->n_script == cap) {
          int *grown = realloc(a->script, (cap *= 2) * sizeof *grown);
          if (!grown)
            break;
          a->script = grown;
        }
        a->script[a->n_script++] = named ? named : (unsigned char)tok[i];
      }
    }
  }
  free(text);
  if (!a->script) {
    snprintf(err, size, "%s: out of memory", path);
    return false;
  }
  a->times = calloc(a->n_script + 1, sizeof *a->times);
  return a->times != NULL;
}

static int compare_double(const void *x, const void *y)
{
  const double a = *(const double *)x, b = *(const double *)y;
  return (a > b) - (a < b);
}

/* After the screen is down: per-key times to a file, a summary on stdout. */
static void print_stats(const char *what, double *ms, size_t n)
{
  if (!n)
    return;
  qsort(ms, n, sizeof *ms, compare_double);
  printf("%s median %.2f ms, p95 %.2f ms, max %.2f ms\n", what, ms[n / 2],
         ms[(size_t)(0.95 * (double)(n - 1))], ms[n - 1]);
}

/* The per-key CSV, written whole under a temporary name and renamed: a symlink at
 * the path is replaced, its target never written. */
static void write_timing(const app *a)
{
  const size_t cap = 64 + 48 * a->n_times;
  char *csv = malloc(cap);
  if (!csv)
    return;
  size_t n = (size_t)snprintf(csv, cap, "key,step,ride_ms,ms\n");
  for (size_t i = 0; i < a->n_times && n < cap; ++i) {
    const timing *t = &a->times[i];
    char tmp[8];
    n += (size_t)snprintf(csv + n, cap - n, "%s,%s,%.3f,%.3f\n", rc_tui_key_label(t->key, tmp, sizeof tmp),
                          t->recomputed ? "recompute" : "redraw", t->ms_ride, t->ms);
  }
  const int e = n < cap ? rc_write_atomic(a->opt->timing, csv, n) : ENOMEM;
  if (e)
    rc_error("%s: %s", a->opt->timing, strerror(e));
  free(csv);
}

void rc_tui_report_times(const app *a)
{
  const size_t n = a->n_times;
  if (!a->times || !n)
    return;
  if (a->opt->timing)
    write_timing(a);
  double *all = malloc(n * sizeof *all), *ride = malloc(n * sizeof *ride),
         *full = malloc(n * sizeof *full);
  size_t n_edits = 0;
  for (size_t i = 0; all && ride && full && i < n; ++i) {
    const timing *t = &a->times[i];
    all[i] = t->ms_ride;
    if (t->recomputed)
      ride[n_edits] = t->ms_ride, full[n_edits++] = t->ms;
  }
  if (all && ride && full) {
    char what[64];
    snprintf(what, sizeof what, "keys %zu: key-to-redraw", n);
    print_stats(what, all, n);
    snprintf(what, sizeof what, "edits %zu: ride values on screen", n_edits);
    print_stats(what, ride, n_edits);
    snprintf(what, sizeof what, "edits %zu: with the 32-run study too", n_edits);
    print_stats(what, full, n_edits);
  }
  free(all);
  free(ride);
  free(full);
}
