/* Two-level designs: generation, run orders, balance/orthogonality, defining
 * relation and alias chains. Expected values are worked by hand in the comments
 * or follow from the generators of spec 7. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "doe.h"
#include "paper_table1.h"
#include "tap.h"

#define BIT(c) (UINT64_C(1) << (c))

static double at(const rc_design *d, size_t r, size_t c)
{
  return d->levels[r * d->n_cols + c];
}

/* Letters of the columns at +1 in row r, "(1)" when none: the textbook label of a
 * treatment combination. */
static const char *label(const rc_design *d, size_t r, char *buf)
{
  size_t n = 0;
  for (size_t c = 0; c < d->n_cols; ++c)
    if (at(d, r, c) > 0)
      buf[n++] = (char)('a' + c);
  if (!n)
    return strcpy(buf, "(1)");
  buf[n] = '\0';
  return buf;
}

static void test_full(void)
{
  const char *names[] = {"A", "B", "C"};
  rc_design *d;
  is_int(rc_design_full(names, 3, &d, NULL), RC_OK, "2^3 full factorial");
  is_int((long)d->n_runs, 8, "2^3: 8 runs");
  /* Yates order: (1) a b ab c ac bc abc */
  static const char *const yates[] = {"(1)", "a", "b", "ab", "c", "ac", "bc", "abc"};
  int all = 1;
  char buf[16];
  for (size_t r = 0; r < 8; ++r)
    all &= !strcmp(label(d, r, buf), yates[r]) && d->std[r] == r + 1 && d->run[r] == r + 1;
  ok(all, "2^3: standard (Yates) order, A fastest");
  rc_design_props p;
  is_int(rc_design_check(d, &p), RC_OK, "2^3: check");
  ok(p.balanced && p.orthogonal && p.distinct && p.regular, "2^3: balanced, orthogonal, regular");
  is_int((long)p.rank, 3, "2^3: rank 3");
  is_int((long)p.n_words, 0, "2^3: no defining words");
  is_int(p.resolution, 0, "2^3: no resolution (full factorial)");
  is_int((long)p.n_chains_2fi, 3, "2^3: each of the 3 interactions its own chain");
  is_int((long)p.n_2fi_aliased, 0, "2^3: no interaction aliased");
  rc_design_free(d);

  /* a subset of the model's factors: the others stay at nominal */
  const char *sub[] = {"c_sr", "k_t"};
  is_int(rc_design_full(sub, 2, &d, NULL), RC_OK, "full factorial over c_sr, k_t");
  ok(d->factor[0] == RC_FACTOR_C_SR && d->factor[1] == RC_FACTOR_K_T, "columns resolve to factors");
  double x[RC_N_FACTORS];
  rc_design_factor_levels(d, 1, x);   /* run "a": c_sr +, k_t - */
  ok(x[RC_FACTOR_C_SR] == 1 && x[RC_FACTOR_K_T] == -1 && x[RC_FACTOR_K_D] == 0 &&
         x[RC_FACTOR_D_E] == 0,
     "factor levels: c_sr +1, k_t -1, the rest 0");
  rc_design_free(d);

  const char *dup[] = {"A", "B", "A"};
  rc_design_error err;
  is_int(rc_design_full(dup, 3, &d, &err), RC_ERR_DUPLICATE, "full factorial: duplicate refused");
  ok(!strcmp(err.name, "A"), "duplicate names the column");
  ok(d == NULL, "a refused design leaves *out NULL (the constructors' style, doe.h)");
  rc_design sentinel;
  d = &sentinel;
  is_int(rc_design_fractional(dup, 3, "B=A", &d, &err), RC_ERR_DUPLICATE,
         "fractional: duplicate names refused");
  ok(d == NULL, "fractional: a refused design leaves *out NULL");
}

static void test_half_fraction(void)
{
  /* 2^(4-1), D = ABC: Montgomery's design, runs (1) ad bd ab cd ac bc abcd */
  const char *names[] = {"A", "B", "C", "D"};
  rc_design *d;
  is_int(rc_design_fractional(names, 4, "D=ABC", &d, NULL), RC_OK, "2^(4-1) D=ABC");
  static const char *const runs[] = {"(1)", "ad", "bd", "ab", "cd", "ac", "bc", "abcd"};
  int all = (int)d->n_runs == 8;
  char buf[16];
  for (size_t r = 0; r < 8 && all; ++r)
    all &= !strcmp(label(d, r, buf), runs[r]);
  ok(all, "2^(4-1): runs (1) ad bd ab cd ac bc abcd");
  rc_design_props p;
  rc_design_check(d, &p);
  ok(p.balanced && p.orthogonal && p.regular, "2^(4-1): balanced, orthogonal, regular");
  is_int((long)p.n_words, 1, "2^(4-1): one word, I = ABCD");
  is_int(p.resolution, 4, "2^(4-1): resolution IV");
  rc_word w[4];
  is_int((long)rc_design_words(d, 4, w, 4), 1, "one word of length 4");
  ok(w[0].cols == (BIT(0) | BIT(1) | BIT(2) | BIT(3)) && w[0].sign == 1, "the word is +ABCD");
  is_int((long)rc_design_words(d, 3, w, 4), 0, "no word of length 3");
  /* AB = CD, AC = BD, AD = BC */
  is_int((long)p.n_chains_2fi, 3, "2^(4-1): 3 chains of interactions");
  is_int((long)p.n_2fi_aliased, 6, "2^(4-1): all 6 interactions aliased in pairs");
  is_int((long)p.n_2fi_with_main, 0, "2^(4-1): no interaction aliased with a main effect");
  rc_alias al[10];
  size_t n_chains;
  is_int(rc_design_aliases(d, al, &n_chains), RC_OK, "aliases");
  is_int((long)n_chains, 7, "4 main-effect chains + 3 interaction chains");
  /* term order: A B C D, then AB AC AD BC BD CD; chains by first term */
  ok(al[4].term == (BIT(0) | BIT(1)) && al[5].term == (BIT(2) | BIT(3)) &&
         al[4].chain == al[5].chain && al[5].sign == 1,
     "AB = +CD");
  ok(al[8].term == (BIT(0) | BIT(3)) && al[9].term == (BIT(1) | BIT(2)) && al[8].chain == 6,
     "AD = BC, the last chain");
  char name[64];
  rc_design_term_name(d, al[5].term, name, sizeof name);
  ok(!strcmp(name, "C*D"), "term name C*D");
  rc_design_free(d);

  /* D = -ABC flips the sign of the word and of the chains */
  is_int(rc_design_fractional(names, 4, "D=-ABC", &d, NULL), RC_OK, "2^(4-1) D=-ABC");
  rc_design_words(d, 4, w, 4);
  ok(w[0].sign == -1, "the word is -ABCD");
  rc_design_aliases(d, al, &n_chains);
  ok(al[4].chain == al[5].chain && al[5].sign == -1, "AB = -CD");
  ok(at(d, 0, 3) == 1, "D = -ABC is + in run (1)");
  rc_design_free(d);
}

static void test_resolution3(void)
{
  /* 2^(7-4) saturated: D=AB E=AC F=BC G=ABC; every interaction is aliased with a
   * main effect (the 7 columns of an 8-run design are all main effects). */
  const char *names[] = {"A", "B", "C", "D", "E", "F", "G"};
  rc_design *d;
  is_int(rc_design_fractional(names, 7, "D=AB E=AC F=BC G=ABC", &d, NULL), RC_OK, "2^(7-4)");
  rc_design_props p;
  rc_design_check(d, &p);
  is_int(p.resolution, 3, "2^(7-4): resolution III");
  is_int((long)p.n_words, 15, "2^(7-4): 2^4 - 1 words");
  is_int((long)p.n_2fi_with_main, 21, "2^(7-4): all 21 interactions aliased with main effects");
  is_int((long)rc_design_words(d, 3, NULL, 0), 7,
         "7 words of length 3 (the lines of the Fano plane)");
  rc_design_free(d);
}

static void test_generator_syntax(void)
{
  const char *names[] = {"A", "B", "C", "D", "E"};
  rc_design *d = NULL;
  rc_design_error err;
  is_int(rc_design_fractional(names, 5, "D", &d, &err), RC_ERR_SYNTAX, "generator without '='");
  is_int(rc_design_fractional(names, 5, "D=AZ", &d, &err), RC_ERR_UNKNOWN,
         "letter beyond the basic factors");
  ok(!strcmp(err.name, "Z"), "the error names Z");
  is_int(rc_design_fractional(names, 5, "Q=AB", &d, &err), RC_ERR_UNKNOWN, "unknown column");
  is_int(rc_design_fractional(names, 5, "D=AB,D=BC", &d, &err), RC_ERR_DUPLICATE,
         "column generated twice");
  is_int(rc_design_fractional(names, 5, "D=AB,E=A*D", &d, &err), RC_ERR_RANGE,
         "word with a generated column");
  is_int(rc_design_fractional(names, 5, "D=AA", &d, &err), RC_ERR_RANGE,
         "word that is the identity");
  is_int(rc_design_fractional(names, 5, "D=", &d, &err), RC_ERR_SYNTAX, "empty word");
  ok(d == NULL, "no design on error");

  /* by names or letters, the same column */
  const char *f[] = {"k_t", "k_sf", "k_sr", "c_sf", "c_sr", "k_e"};
  rc_design *a, *b;
  rc_design_fractional(f, 6, "k_e=ACE", &a, NULL);
  rc_design_fractional(f, 6, "k_e=k_t*k_sr*c_sr", &b, NULL);
  ok(a && b && !memcmp(a->levels, b->levels, 32 * 6 * sizeof(double)),
     "k_e=ACE equals k_e=k_t*k_sr*c_sr");
  rc_design_free(a);
  rc_design_free(b);

  /* letters skip I: with nine basic factors the ninth is J */
  const char *x[] = {"x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8", "x9", "x10"};
  is_int(rc_design_fractional(x, 10, "x10=I", &d, &err), RC_ERR_UNKNOWN,
         "letter I is not a factor");
  is_int(rc_design_fractional(x, 10, "x10=HJ", &d, &err), RC_OK, "x10=HJ over nine basic factors");
  int all = d->n_runs == 512;
  for (size_t r = 0; r < d->n_runs && all; ++r)
    all &= at(d, r, 9) == at(d, r, 7) * at(d, r, 8);
  ok(all, "x10 = x8 * x9");
  rc_design_free(d);
}

/* The word of a generator "col=letters" over the paper's basic factors A..E =
 * columns 0..4, as a column mask. */
static uint64_t paper_word(size_t col, const char *letters)
{
  uint64_t m = BIT(col);
  for (const char *p = letters; *p; ++p)
    m |= BIT(*p - 'A');
  return m;
}

static void test_paper(void)
{
  rc_design *d;
  is_int(rc_design_paper(&d), RC_OK, "paper design");
  is_int((long)d->n_runs, 32, "paper: 32 runs");
  is_int((long)d->n_cols, 13, "paper: 13 factors");
  ok(rc_design_is_paper(d), "recognised as the paper's design");
  rc_design_props p;
  is_int(rc_design_check(d, &p), RC_OK, "paper: check");
  ok(p.balanced && p.orthogonal, "paper: balanced and orthogonal columns");
  double mean_de = 0, dot_kt_de = 0;
  for (size_t r = 0; r < 32; ++r) {
    mean_de += at(d, r, RC_FACTOR_D_E) / 32;
    dot_kt_de += at(d, r, RC_FACTOR_K_T) * at(d, r, RC_FACTOR_D_E) / 32;
  }
  is_double_abs(mean_de, 0, 0, "paper: d_e column mean exactly 0");
  is_double_rel(dot_kt_de, 0, 0, "paper: k_t . d_e exactly 0");
  ok(p.regular && p.rank == 5, "paper: regular, 5 basic factors");
  is_int((long)p.n_words, 255, "paper: 2^8 - 1 words");
  is_int(p.resolution, 4, "paper: resolution IV");
  is_int((long)p.n_2fi_with_main, 0, "paper: no interaction aliased with a main effect");
  is_int((long)p.n_chains_2fi, 15, "paper: 15 alias chains of interactions");
  is_int((long)p.n_2fi_aliased, 78, "paper: the chains cover all 78 pairs");

  /* The generators themselves are words (spec 7, all +): seven of length 4 and
   * l_d = ABCDE of length 6. */
  static const struct { size_t col; const char *w; } gen[] = {
    {5, "ACE"}, {6, "BCE"}, {7, "ABC"}, {8, "CDE"}, {10, "ABE"}, {11, "ACD"}, {12, "ADE"},
  };
  rc_word w4[128];
  size_t n4 = rc_design_words(d, 4, w4, 128);
  int found = 0;
  for (size_t g = 0; g < sizeof gen / sizeof gen[0]; ++g)
    for (size_t k = 0; k < n4 && k < 128; ++k)
      found += w4[k].cols == paper_word(gen[g].col, gen[g].w) && w4[k].sign == 1;
  is_int(found, 7, "the seven length-4 generators are words, sign +");
  rc_word w6[256];
  size_t n6 = rc_design_words(d, 6, w6, 256);
  found = 0;
  for (size_t k = 0; k < n6 && k < 256; ++k)
    found += w6[k].cols == paper_word(9, "ABCDE") && w6[k].sign == 1;
  is_int(found, 1, "l_d*ABCDE is a word of length 6");

  /* Each length-4 word abcd aliases exactly three disjoint pairs of interactions
   * (ab=cd, ac=bd, ad=bc), and in resolution IV every aliased pair of
   * interactions comes from one such word: words4 = sum over chains C(s, 2) / 3. */
  rc_alias al[91];
  size_t n_chains;
  rc_design_aliases(d, al, &n_chains);
  size_t size[91] = {0};
  for (size_t t = 0; t < 91; ++t)
    ++size[al[t].chain];
  size_t pairs = 0;
  for (size_t k = 0; k < n_chains; ++k)
    pairs += size[k] * (size[k] - 1) / 2;
  is_int((long)n4, (long)(pairs / 3), "words of length 4 = aliased interaction pairs / 3");
  is_int((long)p.n_words4, (long)n4, "props count the same length-4 words");
  is_int((long)n4, 55, "55 words of length 4");
  /* the first 2FI chain holds k_t*k_sf: with ABCD = k_t k_sf k_sr k_d (k_d = ABC),
   * k_t*k_sf = k_sr*k_d */
  size_t chain = SIZE_MAX;
  int has = 0;
  for (size_t t = 0; t < 91; ++t)
    if (al[t].term == (BIT(0) | BIT(1)))
      chain = al[t].chain;
  for (size_t t = 0; t < 91; ++t)
    has |= al[t].chain == chain && al[t].term == (BIT(2) | BIT(7)) && al[t].sign == 1;
  ok(has, "k_t*k_sf = +k_sr*k_d");

  /* standard order: run 1 has every basic factor at -1, so every odd-length
   * generator gives -1 too (all seven of length 3 and ABCDE): all 13 at -1. */
  int all = 1;
  for (size_t c = 0; c < 13; ++c)
    all &= at(d, 0, c) == -1 && at(d, 31, c) == 1;
  ok(all, "standard run 1 all -1, run 32 all +1");
  rc_design_free(d);
}

/* Word length pattern by brute force, independent of the library's GF(2) basis:
 * every subset of the columns whose product of levels is the same in all runs.
 * n_cols <= 16. */
static size_t brute_pattern(const rc_design *d, size_t *pattern)
{
  size_t total = 0;
  for (size_t k = 0; k <= d->n_cols; ++k)
    pattern[k] = 0;
  for (uint64_t s = 1; s < BIT(d->n_cols); ++s) {
    double first = 0;
    int constant = 1;
    for (size_t r = 0; r < d->n_runs && constant; ++r) {
      double x = 1;
      for (size_t c = 0; c < d->n_cols; ++c)
        if (s & BIT(c))
          x *= at(d, r, c);
      if (r == 0)
        first = x;
      constant = x == first;
    }
    if (constant) {
      ++pattern[__builtin_popcountll(s)];
      ++total;
    }
  }
  return total;
}

static void test_relation(void)
{
  const char *names[] = {"A", "B", "C", "D", "E", "F"};
  size_t pat[RC_DOE_MAX_COLS + 1], n;
  rc_word w[8];
  rc_design *d;

  /* the audit's case: 2^(5-1) with E = AB has the single word I = ABE */
  rc_design_fractional(names, 5, "E=AB", &d, NULL);
  is_int(rc_design_relation(d, pat, w, 8, &n), RC_OK, "2^(5-1) E=AB: relation");
  is_int((long)n, 1, "E=AB: one word");
  ok(pat[3] == 1 && pat[4] == 0 && pat[5] == 0, "E=AB: it has length 3");
  ok(w[0].cols == (BIT(0) | BIT(1) | BIT(4)) && w[0].sign == 1, "E=AB: I = +ABE");
  rc_design_free(d);

  /* Montgomery's 2^(5-2)_III, D = AB, E = AC: I = ABD = ACE = BCDE */
  rc_design_fractional(names, 5, "D=AB,E=-AC", &d, NULL);
  is_int(rc_design_relation(d, pat, w, 8, &n), RC_OK, "2^(5-2) D=AB, E=-AC: relation");
  is_int((long)n, 3, "2^(5-2): 2^2 - 1 words");
  ok(pat[3] == 2 && pat[4] == 1, "2^(5-2): two of length 3, one of length 4");
  ok(w[0].cols == (BIT(0) | BIT(1) | BIT(3)) && w[0].sign == 1, "first word +ABD");
  ok(w[1].cols == (BIT(0) | BIT(2) | BIT(4)) && w[1].sign == -1, "then -ACE (E = -AC)");
  ok(w[2].cols == (BIT(1) | BIT(2) | BIT(3) | BIT(4)) && w[2].sign == -1,
     "then BCDE = ABD * ACE, sign (+1)(-1) = -1");
  rc_design_free(d);

  /* 2^(6-2)_IV, E = ABC, F = BCD: I = ABCE = BCDF = ADEF, all of length 4 */
  rc_design_fractional(names, 6, "E=ABC,F=BCD", &d, NULL);
  rc_design_relation(d, pat, NULL, 0, &n);
  ok(n == 3 && pat[4] == 3, "2^(6-2) E=ABC, F=BCD: three words of length 4");
  rc_design_free(d);

  /* a full factorial has none */
  rc_design_full(names, 4, &d, NULL);
  rc_design_relation(d, pat, w, 8, &n);
  ok(n == 0 && pat[1] + pat[2] + pat[3] + pat[4] == 0, "2^4 full factorial: no words");
  rc_design_free(d);

  /* the paper's design: the pattern by brute force over all 8191 subsets */
  rc_design_paper(&d);
  size_t want[RC_N_FACTORS + 1];
  size_t total = brute_pattern(d, want);
  rc_word *all = malloc(255 * sizeof *all);
  is_int(rc_design_relation(d, pat, all, 255, &n), RC_OK, "paper: relation");
  is_int((long)n, (long)total, "paper: as many words as brute force finds");
  is_int((long)n, 255, "paper: 2^8 - 1 words");
  int same = 1, odd = 0;
  for (size_t k = 0; k <= RC_N_FACTORS; ++k) {
    same &= pat[k] == want[k];
    if (k % 2)
      odd += (int)pat[k];
  }
  ok(same, "paper: word length pattern = brute force");
  /* every generator word has even length (3 or 5 letters + the generated
   * column), and products of even words are even */
  is_int(odd, 0, "paper: no word of odd length");
  rc_word w4[55];
  size_t n4 = rc_design_words(d, 4, w4, 55);
  int order = n4 == 55 && pat[4] == 55;
  for (size_t k = 0; k < 55 && order; ++k)
    order = all[k].cols == w4[k].cols && all[k].sign == w4[k].sign;
  ok(order, "paper: the 55 shortest words, in rc_design_words' order");
  int sorted = 1;
  for (size_t k = 1; k < 255; ++k)
    sorted &= __builtin_popcountll(all[k - 1].cols) <= __builtin_popcountll(all[k].cols);
  ok(sorted, "paper: words by increasing length");
  free(all);
  rc_design_free(d);

  /* Table 1 as printed: not regular, yet its constant products still form a group */
  rc_design *t = rc_design_alloc(32, 13);
  for (size_t r = 0; r < 32; ++r)
    for (size_t c = 0; c < 13; ++c)
      t->levels[r * 13 + c] = paper_table1[r][c];
  total = brute_pattern(t, want);
  rc_design_relation(t, pat, NULL, 0, &n);
  same = n == total;
  for (size_t k = 0; k <= RC_N_FACTORS; ++k)
    same &= pat[k] == want[k];
  ok(same, "Table 1 as printed: pattern = brute force");
  rc_design_props p;
  rc_design_check(t, &p);
  is_int((long)n, (long)p.n_words, "Table 1 as printed: the props' word count");
  rc_design_free(t);

  /* 21 equal columns in 2 runs: the words are the even subsets, sum_k C(21, 2k)
   * = 2^20 - 1, C(21, 2) = 210 of length 2; 22 columns are too many to list */
  for (size_t cols = 21; cols <= 22; ++cols) {
    d = rc_design_alloc(2, cols);   /* run 1 all -1, run 2 all +1 */
    for (size_t c = 0; c < cols; ++c)
      d->levels[cols + c] = 1;
    if (cols == 22)
      break;
    is_int(rc_design_relation(d, pat, NULL, 0, &n), RC_OK, "21 equal columns: enumerable");
    ok(n == ((size_t)1 << 20) - 1 && pat[2] == 210 && pat[3] == 0 && pat[20] == 21,
       "21 equal columns: 2^20 - 1 words, 210 of length 2, C(21, 20) = 21 of length 20");
    rc_design_free(d);
  }
  is_int(rc_design_relation(d, pat, NULL, 0, &n), RC_ERR_RANGE, "22 equal columns: 2^21 - 1 refused");
  rc_design_free(d);
}

static void test_paper_order(void)
{
  rc_design *d;
  rc_design_paper(&d);
  is_int(rc_design_order(d, RC_ORDER_PAPER, 0), RC_OK, "paper run order");
  /* Row i must be Table 1's run i + 1, level by level, except run 13's d_e,
   * printed -1 where the generators (d_e = ADE) give +1. */
  size_t mismatches = 0, bad_run = 0, bad_col = 0;
  for (size_t r = 0; r < 32; ++r)
    for (size_t c = 0; c < 13; ++c)
      if (at(d, r, c) != paper_table1[r][c]) {
        ++mismatches;
        bad_run = r + 1;
        bad_col = c;
      }
  is_int((long)mismatches, 1, "paper order reproduces Table 1 but for one level");
  ok(bad_run == 13 && bad_col == RC_FACTOR_D_E, "the one is run 13's d_e");
  ok(at(d, 12, RC_FACTOR_D_E) == 1, "run 13: d_e = +1 from the generators");
  /* run 13: A=k_t -, D=c_sf +, E=c_sr -, so ADE = (-)(+)(-) = + */
  ok(at(d, 12, 0) == -1 && at(d, 12, 3) == 1 && at(d, 12, 4) == -1,
     "run 13: k_t -, c_sf +, c_sr -");
  int runs_ok = 1;
  for (size_t r = 0; r < 32; ++r)
    runs_ok &= d->run[r] == r + 1 && d->std[r] == rc_design_paper_order[r];
  ok(runs_ok, "runs renumbered 1..32, std numbers kept");
  /* standard run of Table 1's run 3 (all -1) is 1; run 29 (all +1) is 32 */
  ok(rc_design_paper_order[2] == 1 && rc_design_paper_order[28] == 32,
     "runs 3 and 29 are standard 1 and 32");
  is_int(rc_design_order(d, RC_ORDER_STD, 0), RC_OK, "back to standard order");
  rc_design *s;
  rc_design_paper(&s);
  ok(!memcmp(d->levels, s->levels, 32 * 13 * sizeof(double)), "standard order restored");
  rc_design_free(s);
  rc_design_free(d);

  /* Table 1 as printed is not the paper's design (run 13), so paper order is refused */
  rc_design *t = rc_design_alloc(32, 13);
  for (size_t c = 0; c < 13; ++c)
    rc_design_set_name(t, c, rc_factor_table[c].name);
  for (size_t r = 0; r < 32; ++r)
    for (size_t c = 0; c < 13; ++c)
      t->levels[r * 13 + c] = paper_table1[r][c];
  ok(!rc_design_is_paper(t), "Table 1 as printed is not the generated design");
  is_int(rc_design_order(t, RC_ORDER_PAPER, 0), RC_ERR_RANGE, "paper order refused for it");
  is_int(rc_design_order(t, RC_ORDER_STD, 0), RC_ERR_RANGE, "standard order refused: std unknown");
  rc_design_free(t);
}

static void test_misprint(void)
{
  rc_design *t = rc_design_alloc(32, 13);
  for (size_t c = 0; c < 13; ++c)
    rc_design_set_name(t, c, rc_factor_table[c].name);
  for (size_t r = 0; r < 32; ++r)
    for (size_t c = 0; c < 13; ++c)
      t->levels[r * 13 + c] = paper_table1[r][c];
  rc_design_props p;
  is_int(rc_design_check(t, &p), RC_OK, "Table 1 as printed: check");
  /* d_e as printed: 15 runs at +1 (4 5 8 11 12 14 18 19 20 22 24 26 28 29 30), 17 at -1 */
  ok(!p.balanced && p.unbalanced_col == RC_FACTOR_D_E, "unbalanced column: d_e");
  is_int(p.col_sum, -2, "its sum is -2");
  /* one wrong entry moves d_e's dot product with each of the other 12 columns by 2 */
  ok(!p.orthogonal, "not orthogonal");
  is_int((long)p.n_nonorth, 12, "d_e against each of the other 12 columns");
  ok(p.nonorth_b == RC_FACTOR_D_E, "every off pair involves d_e");
  is_int((long)p.suspect_row, 12, "suspect entry in row 13 (run 13)");
  is_int((long)p.suspect_col, RC_FACTOR_D_E, "suspect entry in column d_e");
  ok(!p.regular, "not a regular fraction as printed");
  t->levels[12 * 13 + RC_FACTOR_D_E] = 1;
  rc_design_check(t, &p);
  ok(p.balanced && p.orthogonal && p.regular && p.resolution == 4,
     "corrected: balanced, orthogonal, resolution IV");
  ok(rc_design_is_paper(t), "corrected: the paper's design");
  is_int(rc_design_order(t, RC_ORDER_PAPER, 0), RC_OK, "corrected: paper order accepted");
  rc_design_free(t);

  /* two wrong entries: no single repair */
  const char *names[] = {"A", "B", "C"};
  rc_design *d;
  rc_design_full(names, 3, &d, NULL);
  d->levels[0] = 1;
  d->levels[3 * 3 + 1] = -1;
  rc_design_check(d, &p);
  ok(!p.balanced && p.suspect_row == SIZE_MAX, "two faults: no single suspect");
  rc_design_free(d);
}

static void test_random(void)
{
  rc_design *a, *b, *c;
  rc_design_paper(&a);
  rc_design_paper(&b);
  rc_design_paper(&c);
  is_int(rc_design_order(a, RC_ORDER_RANDOM, 2385), RC_OK, "random order, seed 2385");
  rc_design_order(b, RC_ORDER_RANDOM, 2385);
  rc_design_order(c, RC_ORDER_RANDOM, 7);
  ok(!memcmp(a->levels, b->levels, 32 * 13 * sizeof(double)), "same seed, same order");
  ok(memcmp(a->levels, c->levels, 32 * 13 * sizeof(double)), "another seed, another order");
  int seen[33] = {0}, perm = 1, moved = 0;
  for (size_t r = 0; r < 32; ++r) {
    perm &= a->std[r] >= 1 && a->std[r] <= 32 && !seen[a->std[r]]++;
    moved += a->std[r] != r + 1;
  }
  ok(perm, "a permutation of the standard runs");
  ok(moved > 0, "the order changed");
  ok(rc_design_is_paper(a), "still the paper's runs");
  rc_design_order(a, RC_ORDER_STD, 0);
  rc_design *s;
  rc_design_paper(&s);
  ok(!memcmp(a->levels, s->levels, 32 * 13 * sizeof(double)), "standard order restores it");
  rc_design_free(a);
  rc_design_free(b);
  rc_design_free(c);
  rc_design_free(s);
}

static void test_full13(void)
{
  const char *names[RC_N_FACTORS];
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    names[f] = rc_factor_table[f].name;
  rc_design *d;
  is_int(rc_design_full(names, 13, &d, NULL), RC_OK, "2^13 full factorial");
  is_int((long)d->n_runs, 8192, "8192 runs");
  rc_design_props p;
  rc_design_check(d, &p);
  ok(p.balanced && p.orthogonal && p.regular && p.n_words == 0,
     "2^13: balanced, orthogonal, no words");
  is_int((long)p.n_chains_2fi, 78, "2^13: 78 interactions, each its own chain");
  rc_design_free(d);
}

int main(void)
{
  test_full();
  test_half_fraction();
  test_resolution3();
  test_generator_syntax();
  test_paper();
  test_relation();
  test_paper_order();
  test_misprint();
  test_random();
  test_full13();
  return done_testing();
}
