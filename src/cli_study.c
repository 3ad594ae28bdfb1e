/* The command line of the sensitivity study (cli_study.h): the design options and
 * what a design is, and the text, CSV and JSON of designs and analyses, for design,
 * doe, analyze and the DOE plots. */
#include <config.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_study.h"

/* ------------------------------------------------------- shared options */

int rc_cli_analysis_option(rc_cli_analysis_opts *o, int argc, char **argv, int *i)
{
  int bad = 0;
  const char *v;
  if (!strcmp(argv[*i], "--interactions")) {
    o->interactions = 1;
    return 1;
  }
  if ((v = rc_cli_value("--alpha", argc, argv, i, &bad))) {
    if (rc_cli_number("--alpha", v, &o->alpha))
      return -1;
    if (!(o->alpha > 0 && o->alpha < 1)) {
      rc_error("--alpha: '%s' must be between 0 and 1", v);
      return -1;
    }
    return 1;
  }
  if (!bad && (v = rc_cli_value("--method", argc, argv, i, &bad))) {
    if (!strcmp(v, "auto"))
      o->method = RC_DOE_AUTO;
    else if (!strcmp(v, "ls") || !strcmp(v, "least-squares"))
      o->method = RC_DOE_LEAST_SQUARES;
    else if (!strcmp(v, "lenth"))
      o->method = RC_DOE_LENTH;
    else {
      rc_error("--method: '%s' is not auto, ls or lenth", v);
      return -1;
    }
    return 1;
  }
  if (!bad && (v = rc_cli_value("--response", argc, argv, i, &bad))) {
    o->responses = v;
    return 1;
  }
  return bad ? -1 : 0;
}

int rc_cli_design_option(rc_cli_design_opts *o, int argc, char **argv, int *i)
{
  int bad = 0;
  const char *v;
  if ((v = rc_cli_value("--factors", argc, argv, i, &bad)))
    return o->factors = v, 1;
  if (!bad && (v = rc_cli_value("--design", argc, argv, i, &bad)))
    return o->kind = v, 1;
  if (!bad && (v = rc_cli_value("--generators", argc, argv, i, &bad)))
    return o->generators = v, 1;
  if (!bad && (v = rc_cli_value("--order", argc, argv, i, &bad))) {
    if (strcmp(v, "std") && strcmp(v, "paper") && strcmp(v, "random")) {
      rc_error("--order: '%s' is not std, paper or random", v);
      return -1;
    }
    return o->order = v, 1;
  }
  if (!bad && (v = rc_cli_value("--seed", argc, argv, i, &bad))) {
    char *end;
    errno = 0;
    unsigned long long s = strtoull(v, &end, 10);
    if (!*v || *end || errno || *v == '-' || s > 0xffffffffULL) {
      rc_error("--seed: '%s' is not a whole number from 0 to 4294967295", v);
      return -1;
    }
    o->seed = (unsigned long)s;
    return 1;
  }
  return bad ? -1 : 0;
}

static int parse_factor_list(const char *text, const char **names, size_t *n)
{
  char buf[1024];   /* names[] point into rc_factor_table, not here */
  snprintf(buf, sizeof buf, "%s", text);
  *n = 0;
  for (char *save, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    int f = rc_factor_lookup(tok);
    if (f < 0) {
      rc_error("--factors: '%s' is not a DOE factor (%s)", tok, rc_cli_factor_list());
      return -1;
    }
    for (size_t k = 0; k < *n; ++k)
      if (!strcmp(names[k], tok)) {
        rc_error("--factors: '%s' given twice", tok);
        return -1;
      }
    names[(*n)++] = rc_factor_table[f].name;
  }
  if (!*n) {
    rc_error("--factors: no factor given");
    return -1;
  }
  return 0;
}

static const char *resolution_roman(int r)
{
  static const char *const roman[] = {"", "I", "II", "III", "IV", "V", "VI", "VII", "VIII"};
  return r >= 0 && r <= 8 ? roman[r] : "IX+";
}

static int design_from_file(const char *path, rc_design_info *di)
{
  rc_dataset ds = {.path = path};
  if (rc_numtable_read(path, &ds.t) || rc_dataset_classify(&ds, 1) || rc_dataset_check_std(&ds)) {
    rc_numtable_free(&ds.t);
    return -1;
  }
  rc_dataset_note_ignored(&ds);
  di->has_std = ds.std_col >= 0;
  di->d = rc_dataset_design(&ds, NULL, ds.t.n_rows);
  di->row_line = malloc(ds.t.n_rows * sizeof *di->row_line);
  if (di->row_line)
    memcpy(di->row_line, ds.t.line, ds.t.n_rows * sizeof *di->row_line);
  rc_numtable_free(&ds.t);
  if (!di->d || !di->row_line) {
    rc_error("%s: out of memory", path);
    return -1;
  }
  /* runs are numbered in the file's order, as responses.csv and merge expect */
  for (size_t r = 0; r < di->d->n_runs; ++r)
    di->d->run[r] = r + 1;
  di->from_file = 1;
  return 0;
}

/* The paper's runs read from a file, in whatever order: give each its standard
 * number (paper order knows them) without moving it. */
static int fill_paper_std(rc_design *d)
{
  rc_design *c = rc_design_copy(d);
  if (!c || rc_design_order(c, RC_ORDER_PAPER, 0) != RC_OK) {
    rc_design_free(c);
    return -1;
  }
  size_t nc = d->n_cols;
  for (size_t r = 0; r < d->n_runs; ++r)
    for (size_t k = 0; k < c->n_runs; ++k)
      if (!memcmp(d->levels + r * nc, c->levels + k * nc, nc * sizeof *d->levels))
        d->std[r] = c->std[k];
  rc_design_free(c);
  return 0;
}

/* Build the design the options describe, order it and check it. */
/* The design of --design KIND (paper, full, fractional or a file) over the n named
 * factors; -1 after a message. */
static int design_generate(const rc_cli_design_opts *o, const char *kind, const char *const *names,
                           size_t n, rc_design_info *di)
{
  rc_design_error err = {0};
  rc_status st = RC_OK;
  if (!strcmp(kind, "paper")) {
    if (n != RC_N_FACTORS || o->generators) {
      rc_error("--design paper: the paper's design has all 13 factors and its own generators");
      return -1;
    }
    st = rc_design_paper(&di->d);
    snprintf(di->spec, sizeof di->spec, "paper");
  } else if (!strcmp(kind, "full")) {
    if (o->generators) {
      rc_error("--design full: a full factorial takes no --generators");
      return -1;
    }
    st = rc_design_full(names, n, &di->d, &err);
    snprintf(di->kind, sizeof di->kind, "2^%zu full factorial", n);
  } else if (!strcmp(kind, "fractional")) {
    const char *gens = o->generators;
    if (!gens && n != RC_N_FACTORS) {
      rc_error("--design fractional: give --generators");
      return -1;
    }
    st = rc_design_fractional(names, n, gens ? gens : RC_DOE_PAPER_GENERATORS, &di->d, &err);
    if (st != RC_OK) {
      rc_error("--generators: '%s': %s", err.name, rc_strerror(st));
      return -1;
    }
  } else {
    if (o->generators || o->factors) {
      rc_error("--design %s: a design from a file takes no --factors or --generators", kind);
      return -1;
    }
    return design_from_file(kind, di);
  }
  if (st != RC_OK) {
    rc_error("--factors: %s%s%s", err.name, *err.name ? ": " : "", rc_strerror(st));
    return -1;
  }
  return 0;
}

/* The settings line's design: "full:k_t,c_sf" with ":GENERATORS", "paper" or "file". */
static void design_spec(const rc_cli_design_opts *o, const char *kind, const char *const *names,
                        size_t n, rc_design_info *di)
{
  if (di->from_file) {
    snprintf(di->spec, sizeof di->spec, "file");
    return;
  }
  if (di->spec[0])
    return;
  size_t len = (size_t)snprintf(di->spec, sizeof di->spec, "%s:", kind);
  for (size_t c = 0; c < n && len < sizeof di->spec; ++c)
    len += (size_t)snprintf(di->spec + len, sizeof di->spec - len, "%s%s", c ? "," : "", names[c]);
  if (o->generators && len < sizeof di->spec)
    snprintf(di->spec + len, sizeof di->spec - len, ":%s", o->generators);
}

/* --order paper|std|random|file, checked against what the design can do. */
static int design_order(const rc_cli_design_opts *o, const char *kind, int paper,
                        rc_design_info *di)
{
  const char *order = o->order ? o->order : di->from_file ? "file" : paper ? "paper" : "std";
  snprintf(di->order, sizeof di->order, "%s", order);
  di->seed = o->seed;
  if (!strcmp(order, "paper") && !paper) {
    rc_error("--order paper: only for the paper's design (Table 1's run order)");
    return -1;
  }
  if (!strcmp(order, "std") && di->from_file && !paper && !di->has_std) {
    rc_error("--order std: the design from %s has no standard order (no std column)", kind);
    return -1;
  }
  if (di->from_file && paper && !di->has_std && fill_paper_std(di->d))
    return -1;
  if (!strcmp(order, "file"))
    return 0;
  const rc_order ord = !strcmp(order, "paper") ? RC_ORDER_PAPER
                     : !strcmp(order, "random") ? RC_ORDER_RANDOM : RC_ORDER_STD;
  const rc_status st = rc_design_order(di->d, ord, o->seed);
  if (st != RC_OK && ord == RC_ORDER_STD && di->from_file) {
    rc_error("--order std: the std column of %s does not number the runs 1 to %zu once each",
             kind, di->d->n_runs);
    return -1;
  }
  if (st != RC_OK) {
    rc_error("--order %s: %s", order, rc_strerror(st));
    return -1;
  }
  return 0;
}

/* Its properties, and the words for its kind ("2^(13-8) fractional factorial, ..."). */
static int design_describe(const char *kind, int paper, rc_design_info *di)
{
  const rc_status st = rc_design_check(di->d, &di->props);
  if (st != RC_OK) {
    rc_error("design: %s", rc_strerror(st));
    return -1;
  }
  const rc_design_props *p = &di->props;
  const size_t k = di->d->n_cols, runs = di->d->n_runs;
  if (di->from_file)
    snprintf(di->kind, sizeof di->kind, "design from %s", kind);
  else if (p->regular && runs < ((size_t)1 << k))
    snprintf(di->kind, sizeof di->kind, "%s2^(%zu-%zu) fractional factorial, resolution %s",
             paper ? "the paper's " : "", k, k - p->rank, resolution_roman(p->resolution));
  return 0;
}

int rc_design_info_build(const rc_cli_design_opts *o, rc_design_info *di)
{
  memset(di, 0, sizeof *di);
  const char *names[RC_N_FACTORS];
  size_t n = RC_N_FACTORS;
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    names[f] = rc_factor_table[f].name;
  if (o->factors && parse_factor_list(o->factors, names, &n))
    return -1;
  const char *kind = o->kind;
  if (!kind)
    kind = o->generators ? "fractional" : o->factors ? "full" : "paper";
  if (design_generate(o, kind, names, n, di))
    return -1;
  design_spec(o, kind, names, n, di);
  const int paper = rc_design_is_paper(di->d);
  if (design_order(o, kind, paper, di))
    return -1;
  return design_describe(kind, paper, di);
}

/* Balance and orthogonality warnings (least squares still analyses the table). */
void rc_cli_design_warn(const char *where, const rc_design *d, const rc_design_props *p,
                        const size_t *row_line)
{
  if (!p->balanced)
    rc_error("warning: %s: column %s is unbalanced (sum of levels %ld)%s", where,
             d->name[p->unbalanced_col], p->col_sum,
             p->orthogonal ? "" : " and the table is not orthogonal");
  if (!p->orthogonal) {
    size_t a = p->nonorth_a, b = p->nonorth_b;
    rc_error("warning: %s: columns %s and %s are not orthogonal (dot product %ld; %zu pair%s "
             "off); the effects are correlated and analysed by least squares", where,
             d->name[a], d->name[b], p->dot, p->n_nonorth, p->n_nonorth == 1 ? "" : "s");
  }
  if (p->suspect_row != SIZE_MAX) {
    size_t r = p->suspect_row, c = p->suspect_col;
    double x = d->levels[r * d->n_cols + c];
    char line[32] = "";
    if (row_line)
      snprintf(line, sizeof line, ":%zu", row_line[r]);
    rc_error("warning: %s%s: run %zu looks misprinted: %s = %+g there, %+g would make the "
             "table balanced and orthogonal", where, line, d->run[r], d->name[c], x, -x);
  }
  if (!p->distinct)
    rc_error("warning: %s: some runs are repeated", where);
}

/* ----------------------------------------------------------- design output */

void rc_design_info_text(rc_buf *b, const rc_design_info *di)
{
  const rc_design *d = di->d;
  const rc_design_props *p = &di->props;
  rc_buf_printf(b, "%s%s%zu %s, %zu %s", di->kind, di->kind[0] ? ": " : "", d->n_runs,
                rc_cli_noun(d->n_runs, "run", "runs"), d->n_cols, rc_cli_noun(d->n_cols, "factor", "factors"));
  if (!strcmp(di->order, "paper"))
    rc_buf_printf(b, ", in Table 1's run order");
  else if (!strcmp(di->order, "random"))
    rc_buf_printf(b, ", in random order (seed %lu)", di->seed);
  else if (!strcmp(di->order, "std"))
    rc_buf_printf(b, ", in standard order");
  rc_buf_printf(b, "\n%s, %s", p->balanced ? "balanced" : "UNBALANCED",
                p->orthogonal ? "orthogonal" : "NOT orthogonal");
  if (p->regular && p->n_words)
    rc_buf_printf(b, ", regular fraction of resolution %s", resolution_roman(p->resolution));
  else if (p->regular)
    rc_buf_printf(b, ", full factorial");
  else
    rc_buf_printf(b, ", not a regular fraction");
  rc_buf_printf(b, "\n");
}

/* What the resolution (the shortest word's length) leaves estimable. */
static const char *resolution_meaning(int r)
{
  switch (r) {
  case 1:
    return "a column is constant";
  case 2:
    return "main effects aliased with each other";
  case 3:
    return "main effects aliased with two-factor interactions";
  case 4:
    return "main effects clear of two-factor interactions, these aliased with each other";
  default:
    return "main effects and two-factor interactions clear of each other";
  }
}

#define TEXT_WORDS 64      /* words the text output lists */
#define JSON_WORDS 65536   /* words the json output lists */

static void sb_word(rc_buf *b, const rc_design *d, const rc_word *w, const char *prefix)
{
  char name[RC_DOE_MAX_COLS * RC_DOE_NAME_MAX];
  rc_design_term_name(d, w->cols, name, sizeof name);
  rc_buf_printf(b, "%s%s%s\n", prefix, w->sign < 0 ? "-" : "", name);
}

/* The whole defining relation: its word length pattern, the resolution and what it
 * means, then the words by length: every word of length 4 or less (those alias
 * main effects and two-factor interactions), longer ones while the list stays
 * within TEXT_WORDS, whole lengths at a time. */
static void text_relation(rc_buf *b, const rc_design *d, const rc_design_props *p)
{
  if (!p->n_words)
    return;
  size_t pattern[RC_DOE_MAX_COLS + 1], n = 0;
  rc_status st = rc_design_relation(d, pattern, NULL, 0, &n);
  size_t limit = 0;
  for (size_t len = 1; st == RC_OK && len <= 4 && len <= d->n_cols; ++len)
    limit += pattern[len];
  if (limit < TEXT_WORDS)
    limit = TEXT_WORDS;
  rc_word *w = NULL;
  if (st == RC_OK) {
    w = malloc(limit * sizeof *w);
    st = w ? rc_design_relation(d, pattern, w, limit, &n) : RC_ERR_NOMEM;
  }
  if (st == RC_ERR_NOMEM) {
    free(w);
    b->failed = 1;
    return;
  }
  rc_buf_printf(b, "\nDefining relation: %zu %s", p->n_words, rc_cli_noun(p->n_words, "word", "words"));
  for (size_t len = 1, first = 1; st == RC_OK && len <= d->n_cols; ++len)
    if (pattern[len]) {
      rc_buf_printf(b, "%s%zu of length %zu", first ? " (" : ", ", pattern[len], len);
      first = 0;
    }
  rc_buf_printf(b, "%s\nResolution %s (its shortest word): %s%s\n", st == RC_OK ? ")" : "",
                resolution_roman(p->resolution), resolution_meaning(p->resolution),
                p->regular ? "" : "; not a regular fraction: other effects are partly correlated");
  if (st != RC_OK) {
    rc_buf_printf(b, "  (too many words to list; %zu of length 4)\n", p->n_words4);
    free(w);
    return;
  }
  size_t i = 0, len = 1;   /* words listed; the next length */
  for (; len <= d->n_cols; ++len) {
    if (!pattern[len])
      continue;
    if (len > 4 && i + pattern[len] > TEXT_WORDS)
      break;
    rc_buf_printf(b, "  length %zu (%zu %s):\n", len, pattern[len],
                  rc_cli_noun(pattern[len], "word", "words"));
    for (size_t k = 0; k < pattern[len]; ++k)
      sb_word(b, d, &w[i++], "    I = ");
  }
  if (i < n) {
    size_t hi = d->n_cols, more = n - i;
    while (!pattern[len])
      ++len;
    while (!pattern[hi])
      --hi;
    if (len == hi)
      rc_buf_printf(b, "  %zu more %s of length %zu", more, rc_cli_noun(more, "word", "words"), len);
    else
      rc_buf_printf(b, "  %zu more words of lengths %zu to %zu", more, len, hi);
    rc_buf_printf(b, " not listed%s\n", n <= JSON_WORDS ? " (--format json lists every word)" : "");
  }
  free(w);
}

void rc_cli_design_text_aliases(rc_buf *b, const rc_design *d, const rc_design_props *p)
{
  size_t nt = rc_design_n_terms2(d->n_cols);
  rc_alias *al = malloc(nt * sizeof *al);
  size_t n_chains;
  if (!al || rc_design_aliases(d, al, &n_chains) != RC_OK) {
    free(al);
    b->failed = 1;
    return;
  }
  char name[RC_DOE_MAX_COLS * RC_DOE_NAME_MAX];
  text_relation(b, d, p);
  rc_buf_printf(b, "\nAlias chains of two-factor interactions (up to two-factor terms):\n");
  size_t shown = 0;
  for (size_t i = 0; i < nt;) {
    size_t j = i;
    int has_2fi = 0;
    while (j < nt && al[j].chain == al[i].chain)
      has_2fi |= __builtin_popcountll(al[j++].term) == 2;
    if (j - i > 1 && has_2fi) {
      rc_buf_printf(b, "  ");
      for (size_t k = i; k < j; ++k) {
        rc_design_term_name(d, al[k].term, name, sizeof name);
        rc_buf_printf(b, "%s%s", k == i ? "" : al[k].sign < 0 ? " = -" : " = ", name);
      }
      rc_buf_printf(b, "\n");
      ++shown;
    }
    i = j;
  }
  if (!shown)
    rc_buf_printf(b,
                  "  none: every two-factor interaction is clear of main effects and of the others\n");
  else
    rc_buf_printf(b, "  (%zu %s; %zu %s aliased, %zu of them with a main effect)\n", shown,
                  rc_cli_noun(shown, "chain", "chains"), p->n_2fi_aliased,
                  rc_cli_noun(p->n_2fi_aliased, "interaction", "interactions"), p->n_2fi_with_main);
  free(al);
}

void rc_cli_level_text(rc_buf *b, double x)
{
  rc_buf_printf(b, "%s", x > 0 ? "1" : x < 0 ? "-1" : "0");
}

/* design.csv: run, its standard-order number (empty when unknown, as for a design
 * from a file without one) and the levels. */
void rc_cli_design_csv(rc_buf *b, const rc_design *d)
{
  rc_buf_printf(b, "run,std");
  for (size_t c = 0; c < d->n_cols; ++c)
    rc_buf_printf(b, ",%s", d->name[c]);
  rc_buf_printf(b, "\n");
  for (size_t r = 0; r < d->n_runs; ++r) {
    rc_buf_printf(b, "%zu,", d->run[r]);
    if (d->std[r])
      rc_buf_printf(b, "%zu", d->std[r]);
    for (size_t c = 0; c < d->n_cols; ++c) {
      rc_buf_printf(b, ",");
      rc_cli_level_text(b, d->levels[r * d->n_cols + c]);
    }
    rc_buf_printf(b, "\n");
  }
}

void rc_cli_design_text_table(rc_buf *b, const rc_design *d, const double *resp,
                              const double *speeds, size_t n_speeds)
{
  rc_buf_printf(b, "\n run  std");
  for (size_t c = 0; c < d->n_cols; ++c)
    rc_buf_printf(b, " %5s", d->name[c]);
  for (size_t k = 0; resp && k < n_speeds; ++k) {
    char seat[32], rail[32];
    snprintf(seat, sizeof seat, "seat@%g", speeds[k]);
    snprintf(rail, sizeof rail, "rail@%g", speeds[k]);
    rc_buf_printf(b, "  %8s %8s", seat, rail);
  }
  rc_buf_printf(b, "\n");
  if (resp && n_speeds) {   /* the units, under the responses */
    rc_buf_printf(b, "%*s", (int)(9 + 6 * d->n_cols), "");
    for (size_t k = 0; k < n_speeds; ++k)
      rc_buf_printf(b, "  %8s %8s", rc_response_units[RC_RESP_SEAT], rc_response_units[RC_RESP_RAIL]);
    rc_buf_printf(b, "\n");
  }
  for (size_t r = 0; r < d->n_runs; ++r) {
    rc_buf_printf(b, "%4zu ", d->run[r]);
    if (d->std[r])
      rc_buf_printf(b, "%4zu", d->std[r]);
    else
      rc_buf_printf(b, "   -");
    for (size_t c = 0; c < d->n_cols; ++c)
      rc_buf_printf(b, " %5s", d->levels[r * d->n_cols + c] > 0 ? "+1" : "-1");
    for (size_t k = 0; resp && k < n_speeds; ++k) {
      const double *x = resp + (r * n_speeds + k) * RC_N_RESPONSES;
      rc_buf_printf(b, "  %8.4f %8.4f", x[RC_RESP_SEAT], x[RC_RESP_RAIL]);
    }
    rc_buf_printf(b, "\n");
  }
}

/* sep, then the term's name as a JSON string, "-k_t*c_sr" when sign < 0. */
static void json_signed_term(rc_buf *b, const rc_design *d, uint64_t term, int sign,
                             const char *sep)
{
  char name[RC_DOE_MAX_COLS * RC_DOE_NAME_MAX], signed_name[sizeof name + 1];
  rc_design_term_name(d, term, name, sizeof name);
  snprintf(signed_name, sizeof signed_name, "%s%s", sign < 0 ? "-" : "", name);
  rc_buf_printf(b, "%s", sep);
  rc_json_str(b, signed_name);
}

void rc_design_info_json(rc_buf *b, const rc_design_info *di)
{
  const rc_design *d = di->d;
  const rc_design_props *p = &di->props;
  rc_buf_printf(b, "{\"kind\": ");
  rc_json_str(b, di->kind);
  rc_buf_printf(b, ", \"order\": ");
  rc_json_str(b, di->order);
  rc_buf_printf(b, ", \"runs\": %zu, \"factors\": [", d->n_runs);
  for (size_t c = 0; c < d->n_cols; ++c) {
    rc_buf_printf(b, "%s", c ? ", " : "");
    rc_json_str(b, d->name[c]);
  }
  rc_buf_printf(b, "], \"balanced\": %s, \"orthogonal\": %s, \"regular\": %s, \"resolution\": %d, "
                "\"words\": %zu",
                p->balanced ? "true" : "false", p->orthogonal ? "true" : "false",
                p->regular ? "true" : "false", p->resolution, p->n_words);
  if (p->suspect_row != SIZE_MAX) {
    rc_buf_printf(b, ", \"suspect\": {\"run\": %zu, \"factor\": ", d->run[p->suspect_row]);
    rc_json_str(b, d->name[p->suspect_col]);
    rc_buf_printf(b, "}");
  }
  rc_word *w = malloc((p->n_words4 ? p->n_words4 : 1) * sizeof *w);
  size_t n4 = w ? rc_design_words(d, 4, w, p->n_words4) : 0;
  rc_buf_printf(b, ", \"words4\": [");
  for (size_t k = 0; k < n4; ++k)
    json_signed_term(b, d, w[k].cols, w[k].sign, k ? ", " : "");
  free(w);
  /* the whole relation: word length pattern A_1..A_n and the words by length */
  rc_buf_printf(b, "], \"word_length_pattern\": ");
  size_t pattern[RC_DOE_MAX_COLS + 1], n_all = 0;
  size_t cap = p->n_words < JSON_WORDS ? p->n_words : JSON_WORDS;
  w = malloc((cap ? cap : 1) * sizeof *w);
  rc_status st = w ? rc_design_relation(d, pattern, w, cap, &n_all) : RC_ERR_NOMEM;
  if (st == RC_ERR_NOMEM)
    b->failed = 1;
  if (st != RC_OK) {
    rc_buf_printf(b, "null, \"words\": null");
  } else {
    for (size_t len = 1; len <= d->n_cols; ++len)
      rc_buf_printf(b, "%s%zu", len == 1 ? "[" : ", ", pattern[len]);
    rc_buf_printf(b, "], \"words\": ");
    if (n_all > cap) {
      rc_buf_printf(b, "null");
    } else {
      rc_buf_printf(b, "[");
      for (size_t k = 0; k < n_all; ++k)
        json_signed_term(b, d, w[k].cols, w[k].sign, k ? ", " : "");
      rc_buf_printf(b, "]");
    }
  }
  free(w);
  rc_buf_printf(b, ", \"alias_chains\": [");
  size_t nt = rc_design_n_terms2(d->n_cols), n_chains, shown = 0;
  rc_alias *al = malloc(nt * sizeof *al);
  if (al && rc_design_aliases(d, al, &n_chains) == RC_OK) {
    for (size_t i = 0; i < nt;) {
      size_t j = i;
      int has_2fi = 0;
      while (j < nt && al[j].chain == al[i].chain)
        has_2fi |= __builtin_popcountll(al[j++].term) == 2;
      if (j - i > 1 && has_2fi) {
        rc_buf_printf(b, "%s[", shown++ ? ", " : "");
        for (size_t k = i; k < j; ++k)
          json_signed_term(b, d, al[k].term, al[k].sign, k > i ? ", " : "");
        rc_buf_printf(b, "]");
      }
      i = j;
    }
  }
  free(al);
  rc_buf_printf(b, "]}");
}

/* `{"run": 3, "std": 1, "levels": {"k_t": -1, ...}` of run r, left open. */
void rc_cli_design_json_run_levels(rc_buf *b, const rc_design *d, size_t r)
{
  rc_buf_printf(b, "%s{\"run\": %zu, \"std\": %zu, \"levels\": {", r ? ", " : "", d->run[r],
                d->std[r]);
  for (size_t c = 0; c < d->n_cols; ++c) {
    rc_buf_printf(b, "%s", c ? ", " : "");
    rc_json_str(b, d->name[c]);
    rc_buf_printf(b, ": %d", d->levels[r * d->n_cols + c] > 0 ? 1 : -1);
  }
  rc_buf_printf(b, "}");
}

void rc_cli_design_json_runs(rc_buf *b, const rc_design *d)
{
  rc_buf_printf(b, "[");
  for (size_t r = 0; r < d->n_runs; ++r) {
    rc_cli_design_json_run_levels(b, d, r);
    rc_buf_printf(b, "}");
  }
  rc_buf_printf(b, "]");
}

const char rc_cli_design_help[] =
    "Design options:\n"
    "      --factors LIST     factors of the study (default all 13; alone: a full factorial)\n"
    "      --design KIND      paper (the default: the paper's 2^(13-8)), full, fractional,\n"
    "                         or a CSV file of runs (columns named after factors; run\n"
    "                         and std are kept, other columns ignored)\n"
    "      --generators GENS  a regular fraction, e.g. \"k_e=ACE,c_e=BCE\": letters A, B, ...\n"
    "                         (no I) are the factors not generated, in --factors order\n"
    "      --order ORDER      std (Yates), paper (Table 1's order, the default for the\n"
    "                         paper's design) or random\n"
    "      --seed N           seed of the random order (default 0)\n";


/* --------------------------------------------------------------- analysis */

/* Number with 5 significant digits and a sign, for tables. */
static void sb_num(rc_buf *b, const char *fmt, double x)
{
  if (isfinite(x))
    rc_buf_printf(b, fmt, x);
  else
    rc_buf_printf(b, "%s", "-");
}

/* The other members of the term's alias chain, " (= a*b = -c*d)", or nothing. */
static void sb_alias_note(rc_buf *b, const rc_design *d, const rc_alias *al, size_t nt,
                          uint64_t term)
{
  size_t chain = SIZE_MAX;
  int sign = 1;
  for (size_t i = 0; i < nt; ++i)
    if (al[i].term == term) {
      chain = al[i].chain;
      sign = al[i].sign;
    }
  int first = 1;
  char name[RC_DOE_MAX_COLS * RC_DOE_NAME_MAX];
  for (size_t i = 0; i < nt; ++i) {
    if (al[i].chain != chain || al[i].term == term)
      continue;
    rc_design_term_name(d, al[i].term, name, sizeof name);
    rc_buf_printf(b, "%s%s%s", first ? "  (= " : " = ", al[i].sign * sign < 0 ? "-" : "", name);
    first = 0;
  }
  if (!first)
    rc_buf_printf(b, ")");
}

void rc_cli_analysis_text(rc_buf *b, const rc_cli_analysis *a, const rc_design *d, const rc_alias *al,
                          double range)
{
  const rc_doe_fit *f = a->fit;
  size_t nt = rc_design_n_terms2(d->n_cols);
  rc_buf_printf(b, "\n%s", a->response);
  if (isfinite(a->speed))
    rc_buf_printf(b, " @ %g km/h", a->speed);
  if (f->method == RC_DOE_LEAST_SQUARES)
    rc_buf_printf(b, ": least squares, %zu %s, %zu %s, df %g, s %.4g, t crit %.3f (alpha %g)\n",
                  f->n_runs, rc_cli_noun(f->n_runs, "run", "runs"), f->n_model,
                  rc_cli_noun(f->n_model, "term", "terms"), f->df, f->s, f->t_crit, f->alpha);
  else
    rc_buf_printf(b, ": Lenth, %zu %s, %zu %s, PSE %.4g, ME %.4g, SME %.4g (df %.3g, alpha %g)\n",
                  f->n_runs, rc_cli_noun(f->n_runs, "run", "runs"), f->n_model,
                  rc_cli_noun(f->n_model, "term", "terms"), f->pse, f->me, f->sme, f->df, f->alpha);
  rc_buf_printf(b, "  %-12s %11s %11s %10s %7s %8s %9s %9s\n", "term", "effect", "coef", "SE", "t",
                "p", "mean -1", "mean +1");
  if (a->unit)   /* t and p have none; effects, SE and means are in the response's */
    rc_buf_printf(b, "  %-12s %11s %11s %10s %7s %8s %9s %9s\n", "", a->unit, a->unit, a->unit, "",
                  "", a->unit, a->unit);
  /* by decreasing |t| */
  size_t n = f->n_terms;
  size_t *order = malloc(n * sizeof *order);
  if (!order) {
    b->failed = 1;
    return;
  }
  size_t m = 0;
  for (size_t t = 0; t < n; ++t)
    if (f->terms[t].estimable)
      order[m++] = t;
  for (size_t i = 1; i < m; ++i) {
    size_t k = order[i], j = i;
    while (j > 0 && fabs(f->terms[order[j - 1]].t) < fabs(f->terms[k].t)) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = k;
  }
  char name[RC_DOE_MAX_COLS * RC_DOE_NAME_MAX];
  for (size_t i = 0; i < m; ++i) {
    const rc_doe_term *t = &f->terms[order[i]];
    rc_design_term_name(d, t->term, name, sizeof name);
    rc_buf_printf(b, "  %-12s ", name);
    sb_num(b, "%+11.5g", t->effect);
    sb_num(b, " %+11.5g", t->coef);
    sb_num(b, " %10.4g", t->se);
    sb_num(b, " %+7.2f", t->t);
    if (t->p < 1e-4)
      rc_buf_printf(b, " %8s", "<0.0001");
    else
      sb_num(b, " %8.4f", t->p);
    if (__builtin_popcountll(t->term) == 1) {
      size_t c = (size_t)__builtin_ctzll(t->term);
      sb_num(b, " %9.5g", f->level_mean[2 * c]);
      sb_num(b, " %9.5g", f->level_mean[2 * c + 1]);
    } else {
      rc_buf_printf(b, " %9s %9s", "", "");
    }
    rc_buf_printf(b, "%s", t->significant ? "  *" : "");
    if (al)
      sb_alias_note(b, d, al, nt, t->term);
    rc_buf_printf(b, "\n");
  }
  free(order);
  size_t need = rc_doe_summary(f, d, a->response, a->speed, range, a->unit, NULL, 0);
  char *s = malloc(need + 1);
  if (!s) {
    b->failed = 1;
    return;
  }
  rc_doe_summary(f, d, a->response, a->speed, range, a->unit, s, need + 1);
  rc_buf_printf(b, "  %s\n", s);
  free(s);
}

void rc_cli_effects_csv_header(rc_buf *b)
{
  rc_buf_printf(b, "response,speed_kmh,factor,effect,coefficient,se,t,p,significant\n");
}

void rc_cli_analysis_csv(rc_buf *b, const rc_cli_analysis *a, const rc_design *d)
{
  const rc_doe_fit *f = a->fit;
  char name[RC_DOE_MAX_COLS * RC_DOE_NAME_MAX];
  for (size_t t = 0; t < f->n_terms; ++t) {
    const rc_doe_term *x = &f->terms[t];
    if (!x->estimable)
      continue;
    rc_design_term_name(d, x->term, name, sizeof name);
    rc_buf_printf(b, "%s,", a->response);
    if (isfinite(a->speed))
      rc_buf_printf(b, "%g", a->speed);
    rc_buf_printf(b, ",%s,%.10g,%.10g,%.10g,%.10g,%.10g,%d\n", name, x->effect, x->coef, x->se, x->t,
                  x->p, x->significant);
  }
}

void rc_cli_analysis_json(rc_buf *b, const rc_cli_analysis *a, const rc_design *d, double range)
{
  const rc_doe_fit *f = a->fit;
  rc_buf_printf(b, "{\"response\": ");
  rc_json_str(b, a->response);
  rc_json_member_num(b, "speed_kmh", a->speed);
  rc_buf_printf(b, ", \"method\": \"%s\", \"runs\": %zu, \"df\": ",
                f->method == RC_DOE_LENTH ? "lenth" : "least squares", f->n_runs);
  rc_json_num(b, f->df);
  rc_buf_printf(b, ", \"alpha\": %g, \"t_crit\": ", f->alpha);
  rc_json_num(b, f->t_crit);
  rc_json_member_num(b, "intercept", f->intercept);
  rc_json_member_num(b, "s", f->s);
  rc_json_member_num(b, "pse", f->pse);
  rc_json_member_num(b, "me", f->me);
  rc_json_member_num(b, "sme", f->sme);
  rc_buf_printf(b, ", \"terms\": [");
  char name[RC_DOE_MAX_COLS * RC_DOE_NAME_MAX];
  int first = 1;
  for (size_t t = 0; t < f->n_terms; ++t) {
    const rc_doe_term *x = &f->terms[t];
    if (!x->estimable)
      continue;
    rc_design_term_name(d, x->term, name, sizeof name);
    rc_buf_printf(b, "%s{\"term\": ", first ? "" : ", ");
    first = 0;
    rc_json_str(b, name);
    rc_json_member_num(b, "effect", x->effect);
    rc_json_member_num(b, "coefficient", x->coef);
    rc_json_member_num(b, "se", x->se);
    rc_json_member_num(b, "t", x->t);
    rc_json_member_num(b, "p", x->p);
    rc_buf_printf(b, ", \"significant\": %s", x->significant ? "true" : "false");
    if (__builtin_popcountll(x->term) == 1) {
      size_t c = (size_t)__builtin_ctzll(x->term);
      rc_buf_printf(b, ", \"level_means\": [");
      rc_json_num(b, f->level_mean[2 * c]);
      rc_buf_printf(b, ", ");
      rc_json_num(b, f->level_mean[2 * c + 1]);
      rc_buf_printf(b, "]");
    }
    rc_buf_printf(b, "}");
  }
  size_t need = rc_doe_summary(f, d, a->response, a->speed, range, a->unit, NULL, 0);
  char *s = malloc(need + 1);
  if (s)
    rc_doe_summary(f, d, a->response, a->speed, range, a->unit, s, need + 1);
  rc_buf_printf(b, "], \"summary\": ");
  rc_json_str(b, s ? s : "");
  rc_buf_printf(b, "}");
  free(s);
}

int rc_cli_fit_error(const char *what, rc_status st, const rc_doe_options *o)
{
  if (st == RC_ERR_RANGE && o->method == RC_DOE_LEAST_SQUARES)
    rc_error("%s: the model leaves no error degrees of freedom; use --method lenth", what);
  else if (st == RC_ERR_RANGE && o->method == RC_DOE_LENTH)
    rc_error("%s: Lenth's method needs at least two non-zero effects", what);
  else if (st == RC_ERR_RANGE)   /* auto: levels, sizes and alpha are checked before */
    rc_error("%s: too few runs: the model leaves no error degrees of freedom and Lenth's "
             "method needs at least two non-zero effects", what);
  else
    rc_error("%s: %s", what, rc_strerror(st));
  return -1;
}

/* Parse --response against the available names; all when NULL. A name not there:
 * "AT--response: 'x' is not a response WHERE". */
int rc_cli_responses_select(const char *list, const char *const *names, size_t n, int *sel,
                            size_t *n_sel, const char *at, const char *where)
{
  *n_sel = 0;
  if (!list) {
    for (size_t k = 0; k < n; ++k)
      sel[(*n_sel)++] = (int)k;
    return 0;
  }
  char buf[1024];
  snprintf(buf, sizeof buf, "%s", list);
  for (char *save, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
    size_t k = 0;
    while (k < n && strcmp(names[k], tok))
      ++k;
    if (k == n) {
      rc_error("%s--response: '%s' is not a response %s", at, tok, where);
      return -1;
    }
    sel[(*n_sel)++] = (int)k;
  }
  if (!*n_sel) {
    rc_error("--response: no response given");
    return -1;
  }
  return 0;
}

void rc_cli_analysis_fit_options(const rc_cli_analysis_opts *ao, rc_doe_options *opt)
{
  rc_doe_options_default(opt);
  opt->alpha = ao->alpha;
  opt->method = ao->method;
  opt->interactions = ao->interactions;
}

void rc_design_info_warn(const rc_design_info *di, const rc_cli_design_opts *o)
{
  rc_cli_design_warn(di->from_file ? o->kind : "design", di->d, &di->props,
                     strcmp(di->order, "file") ? NULL : di->row_line);
}

const char *rc_response_list(void)
{
  static char list[RC_N_RESPONSES * 16 + 2];
  char names[RC_N_RESPONSES * 16];
  rc_cli_list(names, sizeof names, rc_response_names, RC_N_RESPONSES, " ", " ");
  snprintf(list, sizeof list, "(%s)", names);
  return list;
}

void rc_design_info_free(rc_design_info *di)
{
  free(di->row_line);
  rc_design_free(di->d);
  di->row_line = NULL;
  di->d = NULL;
}

/* ------------------------------------------------------ for the plots */

rc_design *rc_cli_design_build(const rc_cli_design_opts *o)
{
  rc_design_info di;
  rc_design *d = NULL;
  if (rc_design_info_build(o, &di) == 0) {
    rc_cli_design_warn(di.from_file ? o->kind : "design", di.d, &di.props,
                strcmp(di.order, "file") ? NULL : di.row_line);
    d = di.d;
    di.d = NULL;
  }
  free(di.row_line);
  rc_design_free(di.d);
  return d;
}

void rc_cli_study_begin(rc_study *s, rc_io_progress *ps, const rc_cli_model *m, int threads,
                        const char *title, const char *unit)
{
  rc_study_init(s, &m->base, m->speeds, m->n_speeds);
  s->range = m->range;
  s->cond = m->cond;
  s->threads = threads;
  rc_io_progress_begin(ps, title, unit);
  s->progress = rc_io_progress_fn;
  s->progress_ctx = ps;
}

int rc_cli_study_option(rc_cli_model *m, rc_cli_design_opts *design, rc_cli_analysis_opts *an,
                        int *speeds_given, int argc, char **argv, int *i)
{
  int r = rc_cli_speeds_option(m, argc, argv, i, speeds_given);
  if (!r)
    r = rc_cli_model_option(m, argc, argv, i);
  if (!r)
    r = rc_cli_design_option(design, argc, argv, i);
  if (!r)
    r = rc_cli_analysis_option(an, argc, argv, i);
  return r;
}
