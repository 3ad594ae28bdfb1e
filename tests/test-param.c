/* Parameter table, parameter files and DOE factor groups (spec 2, 7). */
#include <stdlib.h>
#include <string.h>

#include "rc.h"
#include "tap.h"

static char *slurp(const char *path, size_t *n)
{
  FILE *f = fopen(path, "rb");
  if (!f)
    return NULL;
  char *buf = malloc(1 << 16);
  *n = fread(buf, 1, (1 << 16) - 1, f);
  buf[*n] = '\0';
  fclose(f);
  return buf;
}

static void test_table(void)
{
  is_int(RC_N_PARAMS, 55, "55 parameters (spec 2)");
  is_int(RC_N_FACTORS, 13, "13 DOE factors (spec 7)");
  int unique = 1;
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    unique &= rc_params_lookup(rc_param_table[i].name) == (int)i;
  ok(unique, "every name looks up to its own row");
  is_int(rc_params_lookup("k_x"), -1, "unknown name is -1");
  rc_params p;
  rc_params_default(&p);
  is_double_rel(p.k_d, 39500, 0, "struct field and table agree (k_d)");
  is_double_rel(rc_params_get(&p, RC_P_b_3), 0.30, 0, "index access agrees (b_3)");
  size_t bad = 99;
  is_int(rc_params_validate(&p, &bad), RC_OK, "default vehicle is valid");

  /* Spec 2 bounds: tyre and occupant damping may be 0; geometry offsets any value. */
  is_int(rc_params_check_value(RC_P_c_t1, 0), RC_OK, "c_t1 = 0 allowed");
  is_int(rc_params_check_value(RC_P_c_h2, 0), RC_OK, "c_h2 = 0 allowed");
  /* Issue 10: hard ranges refuse, typical ranges warn; the range table is in the
   * parameter table's order. */
  is_int(rc_params_check_value(RC_P_k_d, 1e20), RC_ERR_BOUND, "k_d = 1e20 refused (was 0.415, not the rigid 0.389)");
  is_int(rc_params_check_value(RC_P_l_e, 1e200), RC_ERR_BOUND, "l_e = 1e200 refused");
  is_int(rc_params_check_value(RC_P_m_b, 1e-300), RC_ERR_BOUND, "m_b = 1e-300 refused");
  is_int(rc_params_check_value(RC_P_d_d, -1e308), RC_ERR_BOUND, "d_d = -1e308 refused");
  is_int(rc_params_check_value(RC_P_k_t1, 5), RC_ERR_BOUND, "k_t1 = 5 N/m refused");
  is_int(rc_params_check_value(RC_P_c_s1, 1), RC_WARN_TYPICAL, "c_s1 = 1 N s/m computes with a warning");
  is_int(rc_params_check_value(RC_P_k_d, 39500), RC_OK, "k_d = 39500 typical");
  int same = 1, inside = 1;
  rc_params def;
  rc_params_default(&def);
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    same &= !strcmp(rc_param_ranges[i].name, rc_param_table[i].name);
    inside &= rc_params_check_value(i, rc_params_get(&def, i)) == RC_OK;
  }
  ok(same, "RC_PARAM_RANGES rows are in RC_PARAM_TABLE's order");
  ok(inside, "every default value is inside its typical range");
  double v;
  is_int(rc_parse_double("0x9A4C", &v), RC_ERR_NUMBER, "hex 0x9A4C is not a number");
  is_int(rc_parse_double("0x1p3", &v), RC_ERR_NUMBER, "hex float 0x1p3 is not a number");
  is_int(rc_params_check_value(RC_P_c_s1, 0), RC_ERR_BOUND, "c_s1 = 0 refused");
  is_int(rc_params_check_value(RC_P_m_b, -1), RC_ERR_BOUND, "negative mass refused");
  is_int(rc_params_check_value(RC_P_l_1, 0), RC_ERR_BOUND, "l_1 = 0 refused");
  is_int(rc_params_check_value(RC_P_l_e, -0.45), RC_OK, "negative l_e allowed");
  is_int(rc_params_check_value(RC_P_d_d, -0.31), RC_OK, "right-hand-drive d_d allowed");
  is_int(rc_params_check_value(RC_P_a_2, INFINITY), RC_ERR_NONFINITE, "inf refused");
}

static void test_shipped_file(void)
{
  const char *dir = getenv("RC_SRCDIR");
  char path[4096];
  snprintf(path, sizeof path, "%s/share/vehicles/suv.params", dir ? dir : ".");
  size_t n;
  char *text = slurp(path, &n);
  if (!ok(text != NULL, "shipped vehicle file readable (%s)", path))
    return;
  rc_params from_file, defaults;
  rc_params_default(&defaults);
  memset(&from_file, 0, sizeof from_file);
  /* Parse on top of zeros: the file must set all 55 to the compiled-in values. */
  rc_parse_error err;
  rc_status s = rc_params_parse(text, n, &from_file, &err);
  is_int(s, RC_OK, "shipped file parses");
  is_int(memcmp(&from_file, &defaults, sizeof defaults), 0,
         "shipped file = compiled-in default, all 55 values");
  free(text);
}

static rc_status parse(const char *text, rc_params *p, rc_parse_error *err)
{
  return rc_params_parse(text, strlen(text), p, err);
}

static void test_parse(void)
{
  rc_params p, before;
  rc_parse_error err;
  rc_params_default(&p);
  is_int(parse("# soft seat\n\nk_d = 27650   # N/m\n  c_d=  1000.5\n", &p, &err), RC_OK,
         "comments, blank lines, spacing");
  is_double_rel(p.k_d, 27650, 0, "k_d applied");
  is_double_rel(p.c_d, 1000.5, 0, "c_d applied");
  is_double_rel(p.m_b, 1590, 0, "others untouched");
  is_int(parse("l_e = -2.385e-1\n", &p, &err), RC_OK, "exponent and sign");
  is_double_rel(p.l_e, -0.2385, 0, "l_e = -0.2385");
  is_int(parse("m_b = 1500", &p, &err), RC_OK, "last line without newline");
  is_int(parse("\xEF\xBB\xBFk_d = 31000\r\n", &p, &err), RC_OK, "a UTF-8 byte order mark and CRLF");
  is_double_rel(p.k_d, 31000, 0, "k_d read after the byte order mark");

  struct {
    const char *text;
    rc_status status;
    size_t line;
    const char *name;
  } bad[] = {
    {"k_d = 20000\nk_x = 2\n", RC_ERR_UNKNOWN, 2, "k_x"},
    {"k_d = 20000\n# c\nk_d = 30000\n", RC_ERR_DUPLICATE, 3, "k_d"},
    {"k_d 1\n", RC_ERR_SYNTAX, 1, ""},
    {"= 1\n", RC_ERR_SYNTAX, 1, ""},
    {"k_d = 1,5\n", RC_ERR_NUMBER, 1, "k_d"},
    {"k_d =\n", RC_ERR_NUMBER, 1, "k_d"},
    {"k_d = 1 2\n", RC_ERR_NUMBER, 1, "k_d"},
    {"\n\nk_d = nan\n", RC_ERR_NONFINITE, 3, "k_d"},
    {"k_d = inf\n", RC_ERR_NONFINITE, 1, "k_d"},
    {"k_d = 1e999\n", RC_ERR_NONFINITE, 1, "k_d"},
    {"m_u3 = 0\n", RC_ERR_BOUND, 1, "m_u3"},
    {"c_t2 = -1\n", RC_ERR_BOUND, 1, "c_t2"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    rc_params_default(&p);
    before = p;
    rc_status s = parse(bad[i].text, &p, &err);
    ok(s == bad[i].status && err.line == bad[i].line && !strcmp(err.name, bad[i].name),
       "bad file %zu: %s at line %zu, name '%s'", i + 1, rc_strerror(bad[i].status),
       bad[i].line, bad[i].name);
    ok(!memcmp(&p, &before, sizeof p), "bad file %zu leaves the parameters untouched", i + 1);
  }
  /* One good line before the bad one must not leak through either. */
  rc_params_default(&p);
  before = p;
  parse("k_d = 1234\nm_b = -5\n", &p, &err);
  ok(!memcmp(&p, &before, sizeof p), "nothing applied when a later line is bad");
}

/* The vehicle's `name =` (issue 15): text, kept apart from the numbers; the expected
 * names are the lines' text as written, read by eye. */
static int is_string(const char *got, const char *want, const char *what)
{
  return ok(!strcmp(got, want), "%s ('%s')", what, got);
}

static rc_status parse_named(const char *text, rc_params *p, char *name, rc_parse_error *err)
{
  return rc_params_parse_named(text, strlen(text), p, NULL, name, err);
}

static void test_name(void)
{
  rc_params p, def;
  rc_params_default(&def);
  rc_parse_error err;
  char name[RC_NAME_MAX + 1] = "";
  p = def;
  is_int(parse_named("name = My Van 2  # a comment\nk_d = 30000\n", &p, name, &err), RC_OK,
         "a bare name with a comment");
  is_string(name, "My Van 2", "bare: trimmed, the comment cut");
  is_double_rel(p.k_d, 30000, 0, "the numbers beside it still read");
  p = def;
  is_int(parse_named("name = \"Rally #1 \\\"fast\\\" C:\\\\x\"   # note\n", &p, name, &err), RC_OK,
         "a quoted name with # and escapes");
  is_string(name, "Rally #1 \"fast\" C:\\x", "quoted: # is text, \\\" and \\\\ unescaped");
  ok(!memcmp(&p, &def, sizeof p), "a name changes no parameter");
  is_int(parse_named("name = \xC5\xA0koda \xE2\x80\x93 test\n", &p, name, &err), RC_OK, "UTF-8 in a name");
  is_string(name, "\xC5\xA0koda \xE2\x80\x93 test", "UTF-8 kept as written");
  strcpy(name, "untouched");
  is_int(parse_named("k_d = 30000\n", &p, name, &err), RC_OK, "a file without a name");
  is_string(name, "untouched", "leaves the name as it was");
  is_int(rc_params_parse(("name = x\n"), 9, &p, &err), RC_OK, "rc_params_parse accepts and drops a name");
  /* 64 bytes pass, 65 do not; 32 two-byte characters are 64 bytes */
  char text[256];
  snprintf(text, sizeof text, "name = %s\n", "0123456789012345678901234567890123456789012345678901234567890123");
  is_int(parse_named(text, &p, name, &err), RC_OK, "64 bytes: allowed");
  snprintf(text, sizeof text, "name = \"%s\"\n", "01234567890123456789012345678901234567890123456789012345678901234");
  is_int(parse_named(text, &p, name, &err), RC_ERR_LENGTH, "65 bytes quoted: refused");

  struct {
    const char *text;
    rc_status status;
    size_t line;
  } bad[] = {
    {"k_d = 30000\nname = a\tb\n", RC_ERR_TEXT, 2},           /* a tab */
    {"name = \"a\x7f b\"\n", RC_ERR_TEXT, 1},              /* DEL */
    {"name = \"a\\\"\n", RC_ERR_QUOTE, 1},                /* the closing quote escaped */
    {"name = \"a\" b\n", RC_ERR_QUOTE, 1},                /* text after the quote */
    {"name = \"a\\n\"\n", RC_ERR_QUOTE, 1},               /* \n is not an escape here */
    {"name = a \"b\"\n", RC_ERR_QUOTE, 1},                /* a quote in bare text */
    {"name =\n", RC_ERR_LENGTH, 1},                       /* empty */
    {"name = \"\"\n", RC_ERR_LENGTH, 1},
    {"name = \xC3\x28\n", RC_ERR_TEXT, 1},                /* invalid UTF-8 */
    {"name = \xED\xA0\x80\n", RC_ERR_TEXT, 1},            /* a UTF-16 surrogate */
    {"name = a\n\nname = b\n", RC_ERR_DUPLICATE, 3},
    {"name = 01234567890123456789012345678901234567890123456789012345678901234\n", RC_ERR_LENGTH, 1},
  };
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    strcpy(name, "before");
    p = def;
    rc_status s = parse_named(bad[i].text, &p, name, &err);
    ok(s == bad[i].status && err.line == bad[i].line && !strcmp(err.name, "name") &&
       !strcmp(name, "before"), "bad name %zu: %s at line %zu (got %s at %zu), nothing kept",
       i + 1, rc_strerror(bad[i].status), bad[i].line, rc_strerror(s), err.line);
  }
  /* the writer's value reads back to the same name */
  static const char *const names[] = {"Van", "  lead", "a # b", "q\"uote\\d", "Škoda"};
  int back = 1;
  for (size_t i = 0; i < sizeof names / sizeof names[0]; ++i) {
    char value[2 * RC_NAME_MAX + 3], line[3 * RC_NAME_MAX];
    rc_params_name_value(names[i], value);
    snprintf(line, sizeof line, "name = %s # c\n", value);
    back &= parse_named(line, &p, name, &err) == RC_OK && !strcmp(name, names[i]);
  }
  ok(back, "rc_params_name_value reads back: bare, spaces kept, #, quote and backslash");
  char v[2 * RC_NAME_MAX + 3];
  rc_params_name_value("a # b", v);
  is_string(v, "\"a # b\"", "a # is quoted");
}

static void test_factors(void)
{
  rc_params base, p;
  rc_params_default(&base);
  is_int(rc_factor_lookup("c_sr"), RC_FACTOR_C_SR, "factor lookup c_sr");
  is_int(rc_factor_lookup("k_s2"), -1, "a parameter is not a factor");
  p = base;
  is_int(rc_factor_apply(&base, RC_FACTOR_K_T, 1, 0.3, &p), RC_OK, "apply k_t +1");
  ok(p.k_t1 == 320000 * 1.3 && p.k_t2 == 320000 * 1.3 && p.k_t3 == 320000 * 1.3 &&
         p.k_t4 == 320000 * 1.3,
     "k_t +1 scales all four tyres by 1.3");
  ok(p.c_t1 == base.c_t1 && p.k_s1 == base.k_s1, "k_t leaves tyre damping and springs");
  p = base;
  rc_factor_apply(&base, RC_FACTOR_C_SR, -1, 0.3, &p);
  ok(p.c_s2 == 3800 * 0.7 && p.c_s4 == 3800 * 0.7 && p.c_s1 == 2050 && p.c_s3 == 2050,
     "c_sr -1 scales rear dampers only (c_s2, c_s4) by 0.7");
  p = base;
  rc_factor_apply(&base, RC_FACTOR_K_SF, 0.5, 0.2, &p);
  is_double_rel(p.k_s3, 54000 * 1.1, 1e-15, "k_sf +0.5 at range 0.2 scales k_s3 by 1.1");
  is_double_rel(rc_factor_level(&base, &p, RC_FACTOR_K_SF, 0.2), 0.5, 1e-12,
                "rc_factor_level inverts the coding");
  is_int(rc_factor_apply(&base, RC_FACTOR_K_D, 1.01, 0.3, &p), RC_ERR_RANGE,
         "level outside [-1, 1] refused");
  double levels[RC_N_FACTORS];
  for (int f = 0; f < RC_N_FACTORS; ++f)
    levels[f] = f % 2 ? 1 : -1;
  is_int(rc_factor_apply_all(&base, levels, 0.3, &p), RC_OK, "apply all 13");
  int count = 0;
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    count += rc_params_get(&p, i) != rc_params_get(&base, i);
  /* k_t 4 + k_sf 2 + k_sr 2 + c_sf 2 + c_sr 2 + k_e 3 + c_e 3 + six single = 24 */
  is_int(count, 24, "the 13 groups cover 24 parameters");
  is_double_rel(p.l_e, 0.70 * 1.3, 1e-15, "l_e (factor 11, level +1) scaled by 1.3");
  is_double_rel(p.d_d, 0.31 * 0.7, 1e-15, "d_d (factor 10, level -1) scaled by 0.7");
}

int main(void)
{
  test_table();
  test_shipped_file();
  test_parse();
  test_name();
  test_factors();
  return done_testing();
}
