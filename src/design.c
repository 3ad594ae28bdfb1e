/* Two-level designs (spec 7): full and regular fractional factorials, run orders,
 * and the properties of any two-level table: balance, orthogonality, the defining
 * relation and alias chains.
 *
 * Internally a column is a bit set over runs, bit r set when run r is at -1, so that
 * the product of columns is the XOR of their bit sets; a product is constant (a word
 * of the defining relation) when that XOR is all zeros or all ones. */
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "doe.h"

#define MAX_BASIC 20

/* Table 1's runs 1..32 mapped to the standard-order runs of the paper's generators
 * by their levels (all 13 agree except run 13's misprinted d_e, spec 7, where the
 * other 12 levels identify standard run 13). */
const size_t rc_design_paper_order[RC_DOE_PAPER_RUNS] = {
  3, 25, 1, 9, 8, 22, 24, 28, 12, 7, 17, 11, 13, 4, 20, 18,
  5, 21, 30, 15, 10, 19, 29, 2, 14, 6, 31, 26, 32, 23, 27, 16,
};

/* --------------------------------------------------------------- storage */

rc_design *rc_design_alloc(size_t n_runs, size_t n_cols)
{
  if (n_runs == 0 || n_cols == 0 || n_cols > RC_DOE_MAX_COLS || n_runs > SIZE_MAX / n_cols)
    return NULL;
  rc_design *d = calloc(1, sizeof *d);
  if (!d)
    return NULL;
  d->n_runs = n_runs;
  d->n_cols = n_cols;
  d->levels = malloc(n_runs * n_cols * sizeof *d->levels);
  d->run = malloc(n_runs * sizeof *d->run);
  d->std = calloc(n_runs, sizeof *d->std);
  d->name = calloc(n_cols, sizeof *d->name);
  d->factor = malloc(n_cols * sizeof *d->factor);
  if (!d->levels || !d->run || !d->std || !d->name || !d->factor) {
    rc_design_free(d);
    return NULL;
  }
  for (size_t i = 0; i < n_runs * n_cols; ++i)
    d->levels[i] = -1;
  for (size_t r = 0; r < n_runs; ++r)
    d->run[r] = r + 1;
  for (size_t c = 0; c < n_cols; ++c)
    d->factor[c] = RC_FACTOR_NONE;
  return d;
}

void rc_design_free(rc_design *d)
{
  if (!d)
    return;
  free(d->levels);
  free(d->run);
  free(d->std);
  free(d->name);
  free(d->factor);
  free(d);
}

rc_design *rc_design_copy(const rc_design *d)
{
  rc_design *c = rc_design_alloc(d->n_runs, d->n_cols);
  if (!c)
    return NULL;
  memcpy(c->levels, d->levels, d->n_runs * d->n_cols * sizeof *d->levels);
  memcpy(c->run, d->run, d->n_runs * sizeof *d->run);
  memcpy(c->std, d->std, d->n_runs * sizeof *d->std);
  memcpy(c->name, d->name, d->n_cols * sizeof *d->name);
  memcpy(c->factor, d->factor, d->n_cols * sizeof *d->factor);
  return c;
}

/* The factor names straight from the table, so that the design code does not
 * depend on factor.c's lookup. */
#define FACTOR_NAME(id, name, desc) name,
static const char *const factor_names[RC_N_FACTORS] = {RC_FACTOR_TABLE(FACTOR_NAME)};
#undef FACTOR_NAME

static rc_factor factor_of(const char *name)
{
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    if (!strcmp(name, factor_names[f]))
      return (rc_factor)f;
  return RC_FACTOR_NONE;
}

void rc_design_set_name(rc_design *d, size_t col, const char *name)
{
  snprintf(d->name[col], sizeof d->name[col], "%s", name);
  d->factor[col] = factor_of(d->name[col]);
}

int rc_design_column(const rc_design *d, const char *name)
{
  for (size_t c = 0; c < d->n_cols; ++c)
    if (!strcmp(d->name[c], name))
      return (int)c;
  return -1;
}

void rc_design_factor_levels(const rc_design *d, size_t r, double *levels13)
{
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    levels13[f] = 0;
  for (size_t c = 0; c < d->n_cols; ++c)
    if (d->factor[c] != RC_FACTOR_NONE)
      levels13[d->factor[c]] = d->levels[r * d->n_cols + c];
}

static void set_error(rc_design_error *err, rc_status status, const char *token, size_t len)
{
  if (!err)
    return;
  err->status = status;
  err->line = 0;
  if (len >= sizeof err->name)
    len = sizeof err->name - 1;
  memcpy(err->name, token, len);
  err->name[len] = '\0';
}

/* Columns of a new design named `names`, refusing duplicates. */
static rc_status named_design(const char *const *names, size_t n, size_t n_runs,
                              rc_design **out, rc_design_error *err)
{
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < i; ++j)
      if (!strcmp(names[i], names[j])) {
        set_error(err, RC_ERR_DUPLICATE, names[i], strlen(names[i]));
        return RC_ERR_DUPLICATE;
      }
  rc_design *d = rc_design_alloc(n_runs, n);
  if (!d)
    return RC_ERR_NOMEM;
  for (size_t c = 0; c < n; ++c)
    rc_design_set_name(d, c, names[c]);
  *out = d;
  return RC_OK;
}

/* ------------------------------------------------------------ generation */

/* Standard order: in run r (0-based) basic factor b is at +1 when bit b of r is set,
 * so the first basic factor changes fastest (Yates). A generated column is the signed
 * product of the basic columns in its word. */
static void fill_regular(rc_design *d, const int *basic_of_col, const uint32_t *word,
                         const int *sign)
{
  for (size_t r = 0; r < d->n_runs; ++r) {
    for (size_t c = 0; c < d->n_cols; ++c) {
      uint32_t minus;   /* basic factors at -1 in this run among those that matter */
      if (basic_of_col[c] >= 0)
        minus = ~(uint32_t)r & (UINT32_C(1) << basic_of_col[c]);
      else
        minus = ~(uint32_t)r & word[c];
      int parity = __builtin_popcount(minus) & 1;
      double x = parity ? -1 : 1;
      d->levels[r * d->n_cols + c] = basic_of_col[c] >= 0 ? x : sign[c] * x;
    }
    d->std[r] = r + 1;
    d->run[r] = r + 1;
  }
}

rc_status rc_design_full(const char *const *names, size_t n, rc_design **out,
                         rc_design_error *err)
{
  *out = NULL;
  if (n == 0 || n > MAX_BASIC) {
    set_error(err, RC_ERR_RANGE, "", 0);
    return RC_ERR_RANGE;
  }
  rc_design *d;
  rc_status st = named_design(names, n, (size_t)1 << n, &d, err);
  if (st != RC_OK)
    return st;
  int basic_of_col[RC_DOE_MAX_COLS];
  uint32_t word[RC_DOE_MAX_COLS] = {0};
  int sign[RC_DOE_MAX_COLS];
  for (size_t c = 0; c < n; ++c) {
    basic_of_col[c] = (int)c;
    sign[c] = 1;
  }
  fill_regular(d, basic_of_col, word, sign);
  *out = d;
  return RC_OK;
}

/* Basic factor of a letter: A, B, ..., H, J, ... (no I, the identity). */
static int letter_basic(int ch)
{
  if (ch < 'A' || ch > 'Z' || ch == 'I')
    return -1;
  return ch < 'I' ? ch - 'A' : ch - 'A' - 1;
}

static int column_named(const char *const *names, size_t n, const char *s, size_t len)
{
  for (size_t c = 0; c < n; ++c)
    if (strlen(names[c]) == len && !strncmp(names[c], s, len))
      return (int)c;
  return -1;
}

/* The word on the right of one generator, as a mask over basic factors. */
static rc_status parse_word(const char *const *names, size_t n, const int *basic_of_col,
                            size_t n_basic, const char *s, size_t len, uint32_t *word,
                            rc_design_error *err)
{
  *word = 0;
  if (len == 0) {
    set_error(err, RC_ERR_SYNTAX, s, len);
    return RC_ERR_SYNTAX;
  }
  int by_name = memchr(s, '*', len) != NULL || column_named(names, n, s, len) >= 0;
  size_t i = 0;
  while (i < len) {
    size_t j = i;
    if (by_name)
      while (j < len && s[j] != '*')
        ++j;
    else
      j = i + 1;
    int b = -1;
    if (by_name) {
      int c = column_named(names, n, s + i, j - i);
      if (c < 0) {
        set_error(err, RC_ERR_UNKNOWN, s + i, j - i);
        return RC_ERR_UNKNOWN;
      }
      if (basic_of_col[c] < 0) {
        set_error(err, RC_ERR_RANGE, s + i, j - i);
        return RC_ERR_RANGE;
      }
      b = basic_of_col[c];
    } else {
      b = letter_basic((unsigned char)s[i]);
      if (b < 0 || (size_t)b >= n_basic) {
        set_error(err, RC_ERR_UNKNOWN, s + i, 1);
        return RC_ERR_UNKNOWN;
      }
    }
    *word ^= UINT32_C(1) << b;   /* A*A = I */
    i = by_name ? j + 1 : j;
  }
  if (*word == 0) {
    set_error(err, RC_ERR_RANGE, s, len);
    return RC_ERR_RANGE;
  }
  return RC_OK;
}

typedef struct {
  const char *lhs, *rhs;
  size_t lhs_len, rhs_len;
  int sign;
} generator;

/* Split "a=ACE, b=-BCE ..." into generators. */
static rc_status split_generators(const char *text, generator *g, size_t max, size_t *count,
                                  rc_design_error *err)
{
  size_t k = 0;
  const char *p = text;
  for (;;) {
    while (*p == ',' || *p == ' ' || *p == '\t' || *p == '\n')
      ++p;
    if (!*p)
      break;
    const char *start = p;
    while (*p && *p != ',' && *p != ' ' && *p != '\t' && *p != '\n')
      ++p;
    const char *eq = memchr(start, '=', (size_t)(p - start));
    if (!eq || eq == start || k == max) {
      set_error(err, RC_ERR_SYNTAX, start, (size_t)(p - start));
      return RC_ERR_SYNTAX;
    }
    g[k].lhs = start;
    g[k].lhs_len = (size_t)(eq - start);
    g[k].rhs = eq + 1;
    g[k].sign = 1;
    if (*g[k].rhs == '-' || *g[k].rhs == '+') {
      g[k].sign = *g[k].rhs == '-' ? -1 : 1;
      ++g[k].rhs;
    }
    g[k].rhs_len = (size_t)(p - g[k].rhs);
    ++k;
  }
  *count = k;
  return RC_OK;
}

rc_status rc_design_fractional(const char *const *names, size_t n, const char *generators,
                               rc_design **out, rc_design_error *err)
{
  *out = NULL;
  if (n == 0 || n > RC_DOE_MAX_COLS) {
    set_error(err, RC_ERR_RANGE, "", 0);
    return RC_ERR_RANGE;
  }
  generator g[RC_DOE_MAX_COLS];
  size_t n_gen;
  rc_status st = split_generators(generators, g, RC_DOE_MAX_COLS, &n_gen, err);
  if (st != RC_OK)
    return st;
  int gen_of_col[RC_DOE_MAX_COLS];
  for (size_t c = 0; c < n; ++c)
    gen_of_col[c] = -1;
  for (size_t k = 0; k < n_gen; ++k) {
    int c = column_named(names, n, g[k].lhs, g[k].lhs_len);
    if (c < 0) {
      set_error(err, RC_ERR_UNKNOWN, g[k].lhs, g[k].lhs_len);
      return RC_ERR_UNKNOWN;
    }
    if (gen_of_col[c] >= 0) {
      set_error(err, RC_ERR_DUPLICATE, g[k].lhs, g[k].lhs_len);
      return RC_ERR_DUPLICATE;
    }
    gen_of_col[c] = (int)k;
  }
  int basic_of_col[RC_DOE_MAX_COLS];
  size_t n_basic = 0;
  for (size_t c = 0; c < n; ++c)
    basic_of_col[c] = gen_of_col[c] < 0 ? (int)n_basic++ : -1;
  if (n_basic == 0 || n_basic > MAX_BASIC) {
    set_error(err, RC_ERR_RANGE, generators, strlen(generators));
    return RC_ERR_RANGE;
  }
  uint32_t word[RC_DOE_MAX_COLS] = {0};
  int sign[RC_DOE_MAX_COLS];
  for (size_t c = 0; c < n; ++c) {
    sign[c] = 1;
    if (gen_of_col[c] < 0)
      continue;
    const generator *gk = &g[gen_of_col[c]];
    st = parse_word(names, n, basic_of_col, n_basic, gk->rhs, gk->rhs_len, &word[c], err);
    if (st != RC_OK)
      return st;
    sign[c] = gk->sign;
  }
  rc_design *d;
  st = named_design(names, n, (size_t)1 << n_basic, &d, err);
  if (st != RC_OK)
    return st;
  fill_regular(d, basic_of_col, word, sign);
  *out = d;
  return RC_OK;
}

rc_status rc_design_paper(rc_design **out)
{
  return rc_design_fractional(factor_names, RC_N_FACTORS, RC_DOE_PAPER_GENERATORS, out, NULL);
}

/* Row r of d as the paper design's column order; 0 when a column is missing. */
static int row_in_factor_order(const rc_design *d, size_t r, double *x)
{
  rc_design_factor_levels(d, r, x);
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    if (x[f] != -1 && x[f] != 1)
      return 0;
  return 1;
}

/* Standard-order index (0-based) of a paper-design run from its basic factors
 * A..E = the first five factors; -1 unless all 13 levels agree with the generators. */
static long paper_std_index(const rc_design *paper, const double *x)
{
  size_t r = 0;
  for (size_t b = 0; b < 5; ++b)
    if (x[b] > 0)
      r |= (size_t)1 << b;
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    if (paper->levels[r * RC_N_FACTORS + f] != x[f])
      return -1;
  return (long)r;
}

/* For each row of d its 0-based paper standard-order index, or 0 when d is not the
 * paper's design. */
static int paper_rows(const rc_design *d, size_t *index)
{
  if (d->n_runs != RC_DOE_PAPER_RUNS || d->n_cols != RC_N_FACTORS)
    return 0;
  rc_design *paper;
  if (rc_design_paper(&paper) != RC_OK)
    return 0;
  int seen[RC_DOE_PAPER_RUNS] = {0};
  int ok = 1;
  for (size_t r = 0; r < d->n_runs && ok; ++r) {
    double x[RC_N_FACTORS];
    long s = row_in_factor_order(d, r, x) ? paper_std_index(paper, x) : -1;
    if (s < 0 || seen[s]++)
      ok = 0;
    else if (index)
      index[r] = (size_t)s;
  }
  rc_design_free(paper);
  return ok;
}

int rc_design_is_paper(const rc_design *d)
{
  return paper_rows(d, NULL);
}

/* Put row perm[i] of the old order at row i. */
static rc_status permute_rows(rc_design *d, const size_t *perm)
{
  rc_design *old = rc_design_copy(d);
  if (!old)
    return RC_ERR_NOMEM;
  size_t nc = d->n_cols;
  for (size_t i = 0; i < d->n_runs; ++i) {
    memcpy(d->levels + i * nc, old->levels + perm[i] * nc, nc * sizeof *d->levels);
    d->std[i] = old->std[perm[i]];
    d->run[i] = i + 1;
  }
  rc_design_free(old);
  return RC_OK;
}

rc_status rc_design_order(rc_design *d, rc_order order, unsigned long seed)
{
  size_t n = d->n_runs;
  size_t *perm = malloc(n * sizeof *perm);
  if (!perm)
    return RC_ERR_NOMEM;
  rc_status st = RC_OK;
  if (order == RC_ORDER_STD) {
    for (size_t i = 0; i < n; ++i)
      perm[i] = SIZE_MAX;
    for (size_t r = 0; r < n && st == RC_OK; ++r) {
      size_t s = d->std[r];
      if (s == 0 || s > n || perm[s - 1] != SIZE_MAX)
        st = RC_ERR_RANGE;
      else
        perm[s - 1] = r;
    }
  } else if (order == RC_ORDER_PAPER) {
    size_t index[RC_DOE_PAPER_RUNS], row_of_std[RC_DOE_PAPER_RUNS];
    if (!paper_rows(d, index)) {
      st = RC_ERR_RANGE;
    } else {
      for (size_t r = 0; r < n; ++r) {
        row_of_std[index[r]] = r;
        d->std[r] = index[r] + 1;
      }
      for (size_t i = 0; i < n; ++i)
        perm[i] = row_of_std[rc_design_paper_order[i] - 1];
    }
  } else if (order == RC_ORDER_RANDOM) {
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (!rng) {
      st = RC_ERR_NOMEM;
    } else {
      gsl_rng_set(rng, seed);
      for (size_t i = 0; i < n; ++i)
        perm[i] = i;
      gsl_ran_shuffle(rng, perm, n, sizeof *perm);
      gsl_rng_free(rng);
    }
  } else {
    st = RC_ERR_RANGE;
  }
  if (st == RC_OK)
    st = permute_rows(d, perm);
  free(perm);
  return st;
}

/* ------------------------------------------------------------ properties */

/* Bit sets over runs: column c occupies words [c * nw, (c + 1) * nw). */
typedef struct {
  size_t nw;         /* 64-bit words per column */
  uint64_t last;     /* mask of the valid bits in the last word */
  uint64_t *bits;
} bitcols;

static rc_status bitcols_make(const rc_design *d, bitcols *b)
{
  b->nw = (d->n_runs + 63) / 64;
  b->last = d->n_runs % 64 ? (UINT64_C(1) << (d->n_runs % 64)) - 1 : ~UINT64_C(0);
  b->bits = calloc(d->n_cols * b->nw, sizeof *b->bits);
  if (!b->bits)
    return RC_ERR_NOMEM;
  for (size_t c = 0; c < d->n_cols; ++c)
    for (size_t r = 0; r < d->n_runs; ++r)
      if (d->levels[r * d->n_cols + c] < 0)
        b->bits[c * b->nw + r / 64] |= UINT64_C(1) << (r % 64);
  return RC_OK;
}

/* Complement column c where run 0 is at -1, so that a product of normalised
 * columns is constant exactly when it is zero. */
static void bitcols_normalise(bitcols *b, size_t n_cols)
{
  for (size_t c = 0; c < n_cols; ++c) {
    uint64_t *v = b->bits + c * b->nw;
    if (v[0] & 1) {
      for (size_t w = 0; w < b->nw; ++w)
        v[w] = ~v[w];
      v[b->nw - 1] &= b->last;
    }
  }
}

static int is_zero(const uint64_t *v, size_t nw)
{
  for (size_t w = 0; w < nw; ++w)
    if (v[w])
      return 0;
  return 1;
}

/* Product of the levels of the term's columns in run 0 (the sign of a word). */
static int sign_at_run0(const rc_design *d, uint64_t cols)
{
  int s = 1;
  for (size_t c = 0; c < d->n_cols; ++c)
    if (cols >> c & 1 && d->levels[c] < 0)
      s = -s;
  return s;
}

/* Rank over GF(2) of the normalised columns (Gaussian elimination on copies). */
static size_t gf2_rank(const bitcols *b, size_t n_cols)
{
  size_t nw = b->nw;
  uint64_t *m = malloc(n_cols * nw * sizeof *m);
  if (!m)
    return 0;
  memcpy(m, b->bits, n_cols * nw * sizeof *m);
  size_t rank = 0;
  for (size_t bit = 0; bit < nw * 64 && rank < n_cols; ++bit) {
    size_t w = bit / 64;
    uint64_t mask = UINT64_C(1) << (bit % 64);
    size_t piv = rank;
    while (piv < n_cols && !(m[piv * nw + w] & mask))
      ++piv;
    if (piv == n_cols)
      continue;
    for (size_t k = 0; k < nw; ++k) {
      uint64_t t = m[piv * nw + k];
      m[piv * nw + k] = m[rank * nw + k];
      m[rank * nw + k] = t;
    }
    for (size_t c = 0; c < n_cols; ++c)
      if (c != rank && m[c * nw + w] & mask)
        for (size_t k = 0; k < nw; ++k)
          m[c * nw + k] ^= m[rank * nw + k];
    ++rank;
  }
  free(m);
  return rank;
}

/* Visit every subset of `length` columns in lexicographic order: acc holds the XOR
 * of the normalised columns of the current subset at each depth. */
typedef struct {
  const rc_design *d;
  const bitcols *b;
  size_t length;
  uint64_t *acc;     /* (length + 1) * nw */
  rc_word *out;
  size_t max, count;
} word_search;

static void search_words(word_search *s, size_t depth, size_t from, uint64_t cols)
{
  size_t nw = s->b->nw;
  if (depth == s->length) {
    if (is_zero(s->acc + depth * nw, nw)) {
      if (s->count < s->max) {
        s->out[s->count].cols = cols;
        s->out[s->count].sign = sign_at_run0(s->d, cols);
      }
      ++s->count;
    }
    return;
  }
  for (size_t c = from; c + (s->length - depth) <= s->d->n_cols; ++c) {
    const uint64_t *prev = s->acc + depth * nw, *col = s->b->bits + c * nw;
    uint64_t *next = s->acc + (depth + 1) * nw;
    for (size_t w = 0; w < nw; ++w)
      next[w] = prev[w] ^ col[w];
    search_words(s, depth + 1, c + 1, cols | UINT64_C(1) << c);
  }
}

static size_t count_words(const rc_design *d, const bitcols *b, size_t length, rc_word *out,
                          size_t max)
{
  if (length == 0 || length > d->n_cols)
    return 0;
  word_search s = {d, b, length, calloc((length + 1) * b->nw, sizeof(uint64_t)), out, max, 0};
  if (!s.acc)
    return 0;
  search_words(&s, 0, 0, 0);
  free(s.acc);
  return s.count;
}

size_t rc_design_words(const rc_design *d, size_t length, rc_word *words, size_t max)
{
  bitcols b;
  if (bitcols_make(d, &b) != RC_OK)
    return 0;
  bitcols_normalise(&b, d->n_cols);
  size_t n = count_words(d, &b, length, words, max);
  free(b.bits);
  return n;
}

/* Basis of the words: Gaussian elimination over GF(2) on the normalised columns,
 * each carrying the mask of the original columns it combines. A column that
 * reduces to zero gives a word (its mask); the others become pivots. Pivots are
 * reduced in the order they were added, and a later pivot never holds an earlier
 * pivot's bit, so one pass clears them all. Returns the number of basis words,
 * or SIZE_MAX when out of memory. */
static size_t word_basis(const bitcols *b, size_t n_cols, uint64_t *basis)
{
  size_t nw = b->nw, n_piv = 0, n_basis = 0;
  uint64_t *piv = malloc((n_cols + 1) * nw * sizeof *piv);   /* + 1: the scratch vector */
  uint64_t piv_mask[RC_DOE_MAX_COLS];
  size_t piv_bit[RC_DOE_MAX_COLS];
  if (!piv)
    return SIZE_MAX;
  uint64_t *v = piv + n_cols * nw;
  for (size_t c = 0; c < n_cols; ++c) {
    memcpy(v, b->bits + c * nw, nw * sizeof *v);
    uint64_t mask = UINT64_C(1) << c;
    for (size_t p = 0; p < n_piv; ++p)
      if (v[piv_bit[p] / 64] >> (piv_bit[p] % 64) & 1) {
        for (size_t w = 0; w < nw; ++w)
          v[w] ^= piv[p * nw + w];
        mask ^= piv_mask[p];
      }
    size_t w = 0;
    while (w < nw && !v[w])
      ++w;
    if (w == nw) {
      basis[n_basis++] = mask;
      continue;
    }
    piv_bit[n_piv] = w * 64 + (size_t)__builtin_ctzll(v[w]);
    piv_mask[n_piv] = mask;
    memcpy(piv + n_piv * nw, v, nw * sizeof *v);
    ++n_piv;
  }
  free(piv);
  return n_basis;
}

/* Shorter words first; among words of one length the one holding the lowest
 * column where they differ comes first, which is rc_design_words' order. */
static int cmp_word(const void *pa, const void *pb)
{
  uint64_t a = *(const uint64_t *)pa, b = *(const uint64_t *)pb;
  int la = __builtin_popcountll(a), lb = __builtin_popcountll(b);
  if (la != lb)
    return la < lb ? -1 : 1;
  if (a == b)
    return 0;
  uint64_t x = a ^ b;
  return a & x & -x ? -1 : 1;
}

rc_status rc_design_relation(const rc_design *d, size_t *pattern, rc_word *words, size_t max,
                             size_t *n_words)
{
  bitcols b;
  rc_status st = bitcols_make(d, &b);
  if (st != RC_OK)
    return st;
  bitcols_normalise(&b, d->n_cols);
  uint64_t basis[RC_DOE_MAX_COLS];
  size_t k = word_basis(&b, d->n_cols, basis);
  free(b.bits);
  if (k == SIZE_MAX)
    return RC_ERR_NOMEM;
  if (k > RC_DOE_RELATION_BITS)
    return RC_ERR_RANGE;
  size_t n = ((size_t)1 << k) - 1;
  uint64_t *all = malloc((n ? n : 1) * sizeof *all);
  if (!all)
    return RC_ERR_NOMEM;
  /* Gray code: each word differs from the last by one basis word */
  uint64_t w = 0;
  for (size_t i = 1; i <= n; ++i) {
    w ^= basis[__builtin_ctzll(i)];
    all[i - 1] = w;
  }
  for (size_t len = 0; len <= d->n_cols; ++len)
    pattern[len] = 0;
  for (size_t i = 0; i < n; ++i)
    ++pattern[__builtin_popcountll(all[i])];
  if (words && max) {
    qsort(all, n, sizeof *all, cmp_word);
    for (size_t i = 0; i < n && i < max; ++i) {
      words[i].cols = all[i];
      words[i].sign = sign_at_run0(d, all[i]);
    }
  }
  free(all);
  *n_words = n;
  return RC_OK;
}

/* A row as a 64-bit key (bit c set when column c is at -1): n_cols <= 64. */
static uint64_t row_key(const rc_design *d, size_t r)
{
  uint64_t k = 0;
  for (size_t c = 0; c < d->n_cols; ++c)
    if (d->levels[r * d->n_cols + c] < 0)
      k |= UINT64_C(1) << c;
  return k;
}

static int cmp_u64(const void *a, const void *b)
{
  uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
  return x < y ? -1 : x > y;
}

static int rows_distinct(const rc_design *d)
{
  uint64_t *key = malloc(d->n_runs * sizeof *key);
  if (!key)
    return 0;
  for (size_t r = 0; r < d->n_runs; ++r)
    key[r] = row_key(d, r);
  qsort(key, d->n_runs, sizeof *key, cmp_u64);
  int distinct = 1;
  for (size_t r = 1; r < d->n_runs && distinct; ++r)
    if (key[r - 1] == key[r])
      distinct = 0;
  free(key);
  return distinct;
}

/* Balance and orthogonality from column sums and dot products, and the single
 * entry whose sign change would repair both. Flipping x[r][j] changes sum_j by
 * -2 x[r][j] and dot(j, k) by -2 x[r][j] x[r][k]; it can only help when every
 * fault involves column j. */
static rc_status check_balance(const rc_design *d, rc_design_props *p)
{
  size_t n = d->n_runs, nc = d->n_cols;
  const double *x = d->levels;
  long sum[RC_DOE_MAX_COLS];
  size_t faults_with[RC_DOE_MAX_COLS] = {0};   /* unbalanced + non-orthogonal pairs */
  size_t n_faults = 0;
  long *dot = calloc(nc * nc, sizeof *dot);
  if (!dot)
    return RC_ERR_NOMEM;
  p->balanced = p->orthogonal = 1;
  p->unbalanced_col = p->nonorth_a = p->nonorth_b = SIZE_MAX;
  p->suspect_row = p->suspect_col = SIZE_MAX;
  for (size_t c = 0; c < nc; ++c) {
    sum[c] = 0;
    for (size_t r = 0; r < n; ++r)
      sum[c] += x[r * nc + c] > 0 ? 1 : -1;
    if (sum[c]) {
      if (p->balanced) {
        p->unbalanced_col = c;
        p->col_sum = sum[c];
      }
      p->balanced = 0;
      ++faults_with[c];
      ++n_faults;
    }
  }
  for (size_t a = 0; a < nc; ++a)
    for (size_t b = a + 1; b < nc; ++b) {
      long s = 0;
      for (size_t r = 0; r < n; ++r)
        s += (x[r * nc + a] > 0) == (x[r * nc + b] > 0) ? 1 : -1;
      dot[a * nc + b] = dot[b * nc + a] = s;
      if (s) {
        if (p->orthogonal) {
          p->nonorth_a = a;
          p->nonorth_b = b;
          p->dot = s;
        }
        p->orthogonal = 0;
        ++p->n_nonorth;
        ++faults_with[a];
        ++faults_with[b];
        ++n_faults;
      }
    }
  size_t found = 0;
  for (size_t j = 0; j < nc && n_faults; ++j) {
    if (faults_with[j] != n_faults)
      continue;
    for (size_t r = 0; r < n; ++r) {
      long xj = x[r * nc + j] > 0 ? 1 : -1;
      int repairs = sum[j] - 2 * xj == 0;
      for (size_t k = 0; k < nc && repairs; ++k) {
        long xk = x[r * nc + k] > 0 ? 1 : -1;
        if (k != j && dot[j * nc + k] - 2 * xj * xk != 0)
          repairs = 0;
      }
      if (repairs && found++ == 0) {
        p->suspect_row = r;
        p->suspect_col = j;
      }
    }
  }
  if (found != 1)
    p->suspect_row = p->suspect_col = SIZE_MAX;
  free(dot);
  return RC_OK;
}

rc_status rc_design_check(const rc_design *d, rc_design_props *p)
{
  memset(p, 0, sizeof *p);
  rc_status st = check_balance(d, p);
  if (st != RC_OK)
    return st;
  p->distinct = rows_distinct(d);
  bitcols b;
  st = bitcols_make(d, &b);
  if (st != RC_OK)
    return st;
  bitcols_normalise(&b, d->n_cols);
  p->rank = gf2_rank(&b, d->n_cols);
  size_t codim = d->n_cols - p->rank;
  p->n_words = codim < 63 ? ((size_t)1 << codim) - 1 : SIZE_MAX;
  p->regular = p->distinct && p->rank < 63 && d->n_runs == (size_t)1 << p->rank;
  /* Any rank + 1 columns are dependent, so the shortest word is no longer. */
  p->resolution = 0;
  for (size_t len = 1; p->n_words && len <= p->rank + 1 && len <= d->n_cols; ++len)
    if (count_words(d, &b, len, NULL, 0)) {
      p->resolution = (int)len;
      break;
    }
  p->n_words4 = count_words(d, &b, 4, NULL, 0);
  free(b.bits);

  size_t nt = rc_design_n_terms2(d->n_cols);
  rc_alias *al = malloc(nt * sizeof *al);
  if (!al)
    return RC_ERR_NOMEM;
  size_t n_chains;
  st = rc_design_aliases(d, al, &n_chains);
  if (st == RC_OK) {
    size_t *size = calloc(n_chains, sizeof *size);
    int *has_main = calloc(n_chains, sizeof *has_main);
    int *has_2fi = calloc(n_chains, sizeof *has_2fi);
    if (!size || !has_main || !has_2fi) {
      st = RC_ERR_NOMEM;
    } else {
      for (size_t t = 0; t < nt; ++t) {
        ++size[al[t].chain];
        if (__builtin_popcountll(al[t].term) == 1)
          has_main[al[t].chain] = 1;
        else
          has_2fi[al[t].chain] = 1;
      }
      for (size_t k = 0; k < n_chains; ++k)
        p->n_chains_2fi += has_2fi[k] != 0;
      for (size_t t = 0; t < nt; ++t)
        if (__builtin_popcountll(al[t].term) == 2) {
          p->n_2fi_aliased += size[al[t].chain] > 1;
          p->n_2fi_with_main += has_main[al[t].chain] != 0;
        }
    }
    free(size);
    free(has_main);
    free(has_2fi);
  }
  free(al);
  return st;
}

/* ---------------------------------------------------------------- aliases */

size_t rc_design_n_terms2(size_t n_cols)
{
  return n_cols + n_cols * (n_cols - 1) / 2;
}

/* Term t in the order main effects, then pairs (0,1), (0,2), ..., (1,2), ... */
static uint64_t term_at(size_t n_cols, size_t t)
{
  if (t < n_cols)
    return UINT64_C(1) << t;
  t -= n_cols;
  for (size_t a = 0; a < n_cols; ++a) {
    size_t row = n_cols - 1 - a;
    if (t < row)
      return UINT64_C(1) << a | UINT64_C(1) << (a + 1 + t);
    t -= row;
  }
  return 0;
}

/* The normalised column of a term: the XOR of its columns' bit sets. */
static void term_vector(const bitcols *b, size_t n_cols, uint64_t term, uint64_t *v)
{
  memset(v, 0, b->nw * sizeof *v);
  for (size_t c = 0; c < n_cols; ++c)
    if (term >> c & 1)
      for (size_t w = 0; w < b->nw; ++w)
        v[w] ^= b->bits[c * b->nw + w];
}

rc_status rc_design_aliases(const rc_design *d, rc_alias *out, size_t *n_chains)
{
  size_t nc = d->n_cols, nt = rc_design_n_terms2(nc);
  bitcols b;
  rc_status st = bitcols_make(d, &b);
  if (st != RC_OK)
    return st;
  bitcols_normalise(&b, nc);
  size_t nw = b.nw;
  uint64_t *vecs = malloc(nt * nw * sizeof *vecs);
  size_t *head = malloc(nt * sizeof *head);       /* first term of chain k */
  size_t *chain_of = malloc(nt * sizeof *chain_of);
  size_t *start = calloc(nt + 1, sizeof *start);
  if (!vecs || !head || !chain_of || !start) {
    st = RC_ERR_NOMEM;
    goto done;
  }
  /* Terms in term order join the first chain whose head has the same column, so
   * chains are numbered by their first term. Cost: terms x chains x words. */
  size_t chains = 0;
  for (size_t t = 0; t < nt; ++t) {
    uint64_t *v = vecs + t * nw;
    term_vector(&b, nc, term_at(nc, t), v);
    size_t k = 0;
    while (k < chains && memcmp(vecs + head[k] * nw, v, nw * sizeof *v))
      ++k;
    if (k == chains)
      head[chains++] = t;
    chain_of[t] = k;
  }
  /* counting sort by chain, term order kept within a chain */
  for (size_t t = 0; t < nt; ++t)
    ++start[chain_of[t] + 1];
  for (size_t k = 0; k < chains; ++k)
    start[k + 1] += start[k];
  for (size_t t = 0; t < nt; ++t) {
    size_t k = chain_of[t];
    rc_alias *a = &out[start[k]++];
    a->term = term_at(nc, t);
    a->chain = k;
    a->sign = sign_at_run0(d, a->term) * sign_at_run0(d, term_at(nc, head[k]));
  }
  *n_chains = chains;
done:
  free(vecs);
  free(head);
  free(chain_of);
  free(start);
  free(b.bits);
  return st;
}

int rc_design_term_name(const rc_design *d, uint64_t term, char *buf, size_t size)
{
  int n = 0;
  if (size)
    buf[0] = '\0';
  for (size_t c = 0; c < d->n_cols; ++c) {
    if (!(term >> c & 1))
      continue;
    size_t off = (size_t)n < size ? (size_t)n : size;
    n += snprintf(buf + off, size - off, "%s%s", n ? "*" : "", d->name[c]);
  }
  return n;
}

void rc_design_term_put(rc_sink *s, const rc_design *d, uint64_t term)
{
  for (size_t c = 0, n = 0; c < d->n_cols; ++c)
    if (term >> c & 1)
      rc_sink_printf(s, "%s%s", n++ ? "*" : "", d->name[c]);
}
