/* The command line's shared layer: model options, file helpers, messages. */
#include <config.h>

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "drive.h"

#define VEHICLE_HELP \
    "  -p, --params FILE     apply a parameter file (repeatable, in order)\n" \
    "      --set NAME=VALUE  set one parameter, SI units (after the files)\n" \
    "      --level FACTOR=X  a DOE factor at coded level X in [-1, 1] (after --set)\n" \
    "      --range R         coded level 1 means +R (default 0.3, i.e. 30 %)\n"

const char rc_cli_vehicle_help[] = "Vehicle options:\n" VEHICLE_HELP;

const char rc_cli_model_help[] =
    "Model options:\n"
    VEHICLE_HELP
    "      --speed KMH       vehicle speed, 1-1000 km/h (default 60); eval, doe,\n"
    "                        sensitivity and report take a list such as 30,60,90\n"
    "      --road CLASS      ISO 8608 road class A..H (default B)\n"
    "      --gd0 M3          or the roughness G_d(n0) in m^3 per cycle/m (n0 = 0.1),\n"
    "                        1e-9 to 1 (class H's mean is 0.262)\n"
    "      --waviness W      road PSD exponent w, 0.5-5 (default 2)\n"
    "      --iri X           or the G_d(n0) whose IRI is X m/km (Golden Car, spectral)\n"
    "      --weighting NAME  wb (default), wk, wd or none\n"
    "      --band F1:F2      integration band in Hz (default 0.5:80)\n"
    "      --coherence C     left-right road coherence: paper (eq. 14, default) or a\n"
    "                        constant from 0 to 1 (1: identical tracks)\n";

const char *rc_cli_noun(size_t n, const char *one, const char *many)
{
  return n == 1 ? one : many;
}

const char *rc_cli_list(char *buf, size_t size, const char *const *names, size_t n,
                        const char *sep, const char *last)
{
  size_t len = 0;
  buf[0] = '\0';
  for (size_t k = 0; k < n && len < size; ++k)
    len += (size_t)snprintf(buf + len, size - len, "%s%s", k == 0 ? "" : k + 1 < n ? sep : last,
                            names[k]);
  return buf;
}

const char *rc_cli_wrap(char *buf, size_t size, const char *head, const char *const *words,
                        size_t n, size_t indent, size_t width)
{
  size_t len = (size_t)snprintf(buf, size, "%s", head), col = len;
  for (size_t k = 0; k < n && len < size; ++k) {
    const size_t w = strlen(words[k]);
    if (col + 1 + w > width) {
      len += (size_t)snprintf(buf + len, size - len, "\n%*s%s", (int)indent, "", words[k]);
      col = indent + w;
    } else {
      len += (size_t)snprintf(buf + len, size - len, " %s", words[k]);
      col += 1 + w;
    }
  }
  if (len < size)
    snprintf(buf + len, size - len, "\n");
  return buf;
}

const char *rc_cli_factor_list(void)
{
  static char list[RC_N_FACTORS * 8];
  const char *names[RC_N_FACTORS];
  for (size_t f = 0; f < RC_N_FACTORS; ++f)
    names[f] = rc_factor_table[f].name;
  return rc_cli_list(list, sizeof list, names, RC_N_FACTORS, " ", " ");
}

void rc_cli_model_init(rc_cli_model *m)
{
  memset(m, 0, sizeof *m);
  rc_params_default(&m->base);
  m->params = m->base;
  rc_conditions_default(&m->cond);
  m->speeds[0] = m->cond.speed_kmh;
  m->n_speeds = 1;
  m->max_speeds = 1;
  strcpy(m->road, "B");
  m->range = RC_DOE_RANGE;
  rc_limits_default(&m->limits);
}

const char *rc_cli_coherence_text(const rc_conditions *c, char *buf)
{
  if (c->coherence_model == RC_COHERENCE_CONSTANT)
    return rc_num(buf, c->coherence);
  return strcpy(buf, "paper");
}

const char *rc_cli_value(const char *name, int argc, char **argv, int *i, int *bad)
{
  const char *arg = argv[*i];
  const size_t n = strlen(name);
  if (strncmp(arg, name, n))
    return NULL;
  const int short_option = n == 2 && name[0] == '-' && name[1] != '-';
  if (arg[n] && short_option)
    return arg + n;   /* -pFILE, as getopt reads it */
  if (arg[n] == '=')
    return arg + n + 1;
  if (arg[n])
    return NULL;
  if (*i + 1 >= argc) {
    rc_error("%s needs a value; see 'ridecomfort %s --help'", name, argv[0]);
    *bad = 1;
    return NULL;
  }
  return argv[++*i];
}

const char *rc_cli_output_file(int argc, char **argv, int *i, int *bad)
{
  const char *v = rc_cli_value("-o", argc, argv, i, bad);
  return v || *bad ? v : rc_cli_value("--output", argc, argv, i, bad);
}

int rc_cli_speeds_option(rc_cli_model *m, int argc, char **argv, int *i, int *given)
{
  int bad = 0;
  const char *v = rc_cli_value("--speeds", argc, argv, i, &bad);
  if (bad)
    return -1;
  if (!v) {
    if (!strncmp(argv[*i], "--speed", 7))
      *given = 1;
    return 0;
  }
  char buf[1100];   /* parse_speeds copies the values out */
  snprintf(buf, sizeof buf, "--speed=%s", v);
  char *fake[1] = {buf};
  int j = 0;
  *given = 1;
  return rc_cli_model_option(m, 1, fake, &j);
}

int rc_cli_parse(int argc, char **argv, const char *const *help, rc_format *format,
                 rc_cli_take take, void *ctx)
{
  for (int i = 1; i < argc; ++i) {
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      for (; help && *help; ++help)
        fputs(*help, stdout);
      fputs("\n", stdout);
      if (format)
        fputs("      --format FORMAT   text (default), csv or json\n", stdout);
      fputs("  -h, --help            show this help and exit\n", stdout);
      return RC_EXIT_OK;
    }
    int bad = 0;
    const char *v = format ? rc_cli_value("--format", argc, argv, &i, &bad) : NULL;
    if (bad || (v && rc_cli_format(v, format)))
      return RC_EXIT_USAGE;
    if (v)
      continue;
    const int r = take ? take(ctx, argc, argv, &i) : 0;
    if (r < 0)
      return RC_EXIT_USAGE;
    if (r == 0) {
      rc_error("%s: unknown option '%s'; see 'ridecomfort %s --help'", argv[0], argv[i],
               argv[0]);
      return RC_EXIT_USAGE;
    }
  }
  return RC_CLI_CONTINUE;
}

typedef struct {
  rc_cli_model *m;
  rc_cli_take take;
  void *ctx;
} model_then_own;

static int take_model_then_own(void *ctx, int argc, char **argv, int *i)
{
  const model_then_own *a = ctx;
  const int r = rc_cli_model_option(a->m, argc, argv, i);
  return r != 0 || !a->take ? r : a->take(a->ctx, argc, argv, i);
}

int rc_cli_parse_model(int argc, char **argv, const char *const *help, rc_format *format,
                       rc_cli_model *m, rc_cli_take take, void *ctx)
{
  model_then_own a = {m, take, ctx};
  const int status = rc_cli_parse(argc, argv, help, format, take_model_then_own, &a);
  if (status != RC_CLI_CONTINUE)
    return status;
  return rc_cli_model_finish(m) == RC_EXIT_OK ? RC_CLI_CONTINUE : RC_EXIT_USAGE;
}

int rc_cli_number(const char *option, const char *text, double *value)
{
  rc_status s = rc_io_number(text, value);
  char *end;
  if (s != RC_OK && strpbrk(text, "xX") && (strtod(text, &end), *text && !*end)) {
    rc_error("%s: '%s' is hexadecimal; give a decimal number", option, text);
    return -1;
  }
  if (s != RC_OK) {
    rc_error("%s: '%s' is %s", option, text, rc_strerror(s));
    return -1;
  }
  return 0;
}

int rc_cli_number_in(const char *option, const char *text, double lo, double hi,
                     const char *unit, double *value)
{
  if (rc_cli_number(option, text, value))
    return -1;
  if (!(*value >= lo && *value <= hi)) {
    rc_error("%s: '%s' is outside %g-%g %s", option, text, lo, hi, unit);
    return -1;
  }
  return 0;
}

int rc_cli_format(const char *text, rc_format *format)
{
  static const char *const names[] = {"text", "csv", "json"};
  for (int f = 0; f < 3; ++f)
    if (!strcmp(text, names[f])) {
      *format = (rc_format)f;
      return 0;
    }
  rc_error("--format: '%s' is not text, csv or json", text);
  return -1;
}

static int parse_speeds(rc_cli_model *m, const char *text)
{
  m->n_speeds = 0;
  for (const char *p = text;; ++p) {
    const char *comma = strchr(p, ',');
    const size_t len = comma ? (size_t)(comma - p) : strlen(p);
    char tok[64];
    double v;
    if (len == 0 || len >= sizeof tok) {
      rc_error("--speed: '%s' is not a speed or a comma-separated list of speeds", text);
      return -1;
    }
    memcpy(tok, p, len);
    tok[len] = '\0';
    if (rc_cli_number("--speed", tok, &v))
      return -1;
    if (!(v >= 1 && v <= 1000)) {
      rc_error("--speed: %s km/h is outside 1-1000 km/h", tok);
      return -1;
    }
    if (m->n_speeds == m->max_speeds) {
      if (m->max_speeds == 1)
        rc_error("--speed: '%s': this command takes one speed", text);
      else
        rc_error("--speed: at most %zu speeds", m->max_speeds);
      return -1;
    }
    m->speeds[m->n_speeds++] = v;
    if (!comma)
      break;
    p = comma;
  }
  m->cond.speed_kmh = m->speeds[0];
  return 0;
}

static int parse_band(rc_cli_model *m, const char *text)
{
  const char *colon = strchr(text, ':');
  char lo[64];
  if (!colon || (size_t)(colon - text) >= sizeof lo) {
    rc_error("--band: '%s' is not F1:F2", text);
    return -1;
  }
  memcpy(lo, text, (size_t)(colon - text));
  lo[colon - text] = '\0';
  double f1, f2;
  if (rc_cli_number("--band", lo, &f1) || rc_cli_number("--band", colon + 1, &f2))
    return -1;
  rc_conditions c = m->cond;
  c.f1 = f1, c.f2 = f2;
  if (rc_conditions_check(&c) != RC_OK) {
    rc_error("--band: %s needs 0.01 <= F1 < F2 <= 1000 Hz", text);
    return -1;
  }
  m->cond = c;
  return 0;
}

static int parse_road(rc_cli_model *m, const char *text)
{
  if (strlen(text) != 1 || !(rc_road_class_gd0(text[0]) > 0)) {
    rc_error("--road: '%s' is not an ISO 8608 class A..H", text);
    return -1;
  }
  if (m->gd0_given) {
    rc_error("--road: give a road class or --gd0, not both");
    return -1;
  }
  m->cond.gd0 = rc_road_class_gd0(text[0]);
  snprintf(m->road, sizeof m->road, "%c", text[0] & ~0x20);
  m->road_given = 1;
  return 0;
}

static int parse_positive(const char *option, const char *text, double *out)
{
  double v;
  if (rc_cli_number(option, text, &v))
    return -1;
  if (!(v > 0)) {
    rc_error("%s: '%s' must be positive", option, text);
    return -1;
  }
  *out = v;
  return 0;
}

int rc_cli_push(const char **list, size_t *n, size_t max, const char *option, const char *v)
{
  if (*n == max) {
    rc_error("%s: given more than %zu times", option, max);
    return -1;
  }
  list[(*n)++] = v;
  return 0;
}

static int opt_file(rc_cli_model *m, const char *v)
{
  return rc_cli_push(m->files, &m->n_files, RC_MAX_FILES, "-p", v);
}

static int opt_set(rc_cli_model *m, const char *v)
{
  return rc_cli_push(m->sets, &m->n_sets, RC_MAX_SETS, "--set", v);
}

static int opt_level(rc_cli_model *m, const char *v)
{
  return rc_cli_push(m->levels, &m->n_levels, RC_MAX_SETS, "--level", v);
}

int rc_cli_gd0_refused(const char *option, const char *what, double gd0)
{
  if (gd0 >= RC_GD0_MIN && gd0 <= RC_GD0_MAX)
    return 0;
  rc_error("%s: %s is outside the roughness the model takes, %g to %g m^3 per cycle/m "
           "(ISO 8608 class A's mean is 1.6e-05, class H's 0.262)", option, what, RC_GD0_MIN,
           RC_GD0_MAX);
  return -1;
}

static int opt_gd0(rc_cli_model *m, const char *v)
{
  if (m->road_given) {
    rc_error("--gd0: give a road class or --gd0, not both");
    return -1;
  }
  m->gd0_given = 1;
  if (parse_positive("--gd0", v, &m->cond.gd0))
    return -1;
  char what[80];
  snprintf(what, sizeof what, "'%.64s'", v);
  if (rc_cli_gd0_refused("--gd0", what, m->cond.gd0))
    return -1;
  const char c = rc_road_class_of(m->cond.gd0);
  snprintf(m->road, sizeof m->road, c ? "%c" : "custom", c);
  return 0;
}

/* --iri: resolved in rc_cli_model_finish, once the waviness is known. */
static int opt_iri(rc_cli_model *m, const char *v)
{
  if (m->road_given || m->gd0_given) {
    rc_error("--iri: give a road class, --gd0 or --iri, not two");
    return -1;
  }
  if (parse_positive("--iri", v, &m->iri))
    return -1;
  m->gd0_given = 1;
  snprintf(m->road, sizeof m->road, "custom");
  return 0;
}

/* ISO 8608 fits w = 2; measured roads lie around 1.5-3.5. Far outside, the PSD stops
 * describing a road (w = 50 gives 1e10 m/s^2), so the option keeps to 0.5-5. */
static int opt_waviness(rc_cli_model *m, const char *v)
{
  double w;
  if (rc_cli_number("--waviness", v, &w))
    return -1;
  if (!(w >= 0.5 && w <= 5)) {
    rc_error("--waviness: %s is outside 0.5-5", v);
    return -1;
  }
  m->cond.waviness = w;
  return 0;
}

static int opt_weighting(rc_cli_model *m, const char *v)
{
  const int w = rc_weighting_lookup(v);
  if (w < 0) {
    char list[64];
    rc_error("--weighting: '%s' is not %s", v,
             rc_cli_list(list, sizeof list, rc_weighting_names, RC_N_WEIGHTINGS, ", ", " or "));
    return -1;
  }
  m->cond.weighting = (rc_weighting)w;
  return 0;
}

/* --coherence paper|VALUE (issue 11). */
static int opt_coherence(rc_cli_model *m, const char *v)
{
  if (!strcmp(v, "paper")) {
    m->cond.coherence_model = RC_COHERENCE_PAPER;
    m->cond.coherence = 0;
    return 0;
  }
  double x;
  if (rc_parse_double(v, &x) != RC_OK || !(x >= 0 && x <= 1)) {
    rc_error("--coherence: '%s' is not 'paper' or a number from 0 to 1", v);
    return -1;
  }
  m->cond.coherence_model = RC_COHERENCE_CONSTANT;
  m->cond.coherence = x;
  return 0;
}

static int opt_range(rc_cli_model *m, const char *v)
{
  double r;
  if (rc_cli_number("--range", v, &r))
    return -1;
  if (!(r > 0 && r < 1)) {
    rc_error("--range: '%s' must be between 0 and 1", v);
    return -1;
  }
  m->range = r;
  return 0;
}

/* The model options: each takes a value and returns 0, or -1 after a message. */
static const struct {
  const char *name;
  int (*apply)(rc_cli_model *m, const char *value);
  int condition;   /* about the road and the ride, not the vehicle */
} model_options[] = {
  {"-p", opt_file, 0},          {"--params", opt_file, 0},    {"--set", opt_set, 0},
  {"--level", opt_level, 0},    {"--range", opt_range, 0},    {"--speed", parse_speeds, 1},
  {"--road", parse_road, 1},    {"--gd0", opt_gd0, 1},        {"--waviness", opt_waviness, 1},
  {"--weighting", opt_weighting, 1}, {"--band", parse_band, 1},
  {"--coherence", opt_coherence, 1},
  {"--iri", opt_iri, 1},
};

int rc_cli_model_option(rc_cli_model *m, int argc, char **argv, int *i)
{
  for (size_t k = 0; k < sizeof model_options / sizeof model_options[0]; ++k) {
    int bad = 0;
    const char *v = rc_cli_value(model_options[k].name, argc, argv, i, &bad);
    if (bad)
      return -1;
    if (v && model_options[k].condition && m->vehicle_only) {
      rc_error("%s: 'ridecomfort %s' has no road or speed to set", model_options[k].name,
               argv[0]);
      return -1;
    }
    if (v)
      return model_options[k].apply(m, v) ? -1 : 1;
  }
  return 0;
}

static const char *bound_text(size_t index)
{
  static char text[96];
  const rc_param_range *r = &rc_param_ranges[index];
  const char *sign = rc_param_table[index].bound == RC_BOUND_POSITIVE ? ", > 0" : "";
  snprintf(text, sizeof text, " (allowed %g to %g %s%s)", r->hard_min, r->hard_max,
           rc_param_table[index].unit, sign);
  return text;
}

/* One warning line for each parameter outside its typical range (issue 10). */
static void warn_typical(const rc_params *p)
{
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    const double v = rc_params_get(p, i);
    if (rc_params_check_value(i, v) == RC_WARN_TYPICAL)
      rc_error("warning: %s = %g %s is outside the typical range for road vehicles "
               "(%g to %g); computing anyway", rc_param_table[i].name, v,
               rc_param_table[i].unit, rc_param_ranges[i].typical_min,
               rc_param_ranges[i].typical_max);
  }
}

static int load_file(rc_cli_model *m, const char *path)
{
  size_t length;
  char *text = rc_read_file(path, &length);
  if (!text) {
    rc_error("%s: %s", path, rc_io_strerror(errno));
    return -1;
  }
  if (rc_io_check_text(path, text, length)) {
    free(text);
    return -1;
  }
  rc_parse_error err;
  rc_status s = rc_params_parse_named(text, length, &m->base, &m->limits, m->name, &err);
  free(text);
  if (s == RC_OK)
    return 0;
  int index = rc_params_lookup(err.name);
  if (err.name[0])
    rc_error("%s:%zu: %s: %s%s", path, err.line, err.name, rc_strerror(s),
             s == RC_ERR_BOUND && index >= 0 ? bound_text((size_t)index)
             : s == RC_ERR_BOUND && rc_limits_lookup(err.name) >= 0 ? " (must be > 0)"
                                                                      : "");
  else
    rc_error("%s:%zu: %s", path, err.line, rc_strerror(s));
  return -1;
}

/* NAME=VALUE of --set and --level. */
static int split_assignment(const char *option, const char *text, char *name, size_t size,
                            double *value)
{
  const char *eq = strchr(text, '=');
  if (!eq || eq == text || (size_t)(eq - text) >= size) {
    rc_error("%s: '%s' is not NAME=VALUE", option, text);
    return -1;
  }
  memcpy(name, text, (size_t)(eq - text));
  name[eq - text] = '\0';
  return rc_cli_number(option, eq + 1, value);
}

static int apply_set(rc_cli_model *m, const char *text)
{
  char name[64];
  double value;
  if (split_assignment("--set", text, name, sizeof name, &value))
    return -1;
  int index = rc_params_lookup(name);
  const int limit = rc_limits_lookup(name);
  if (index < 0 && limit >= 0) {
    if (!(value > 0)) {
      rc_error("--set: %s: %s (must be > 0)", name, rc_strerror(RC_ERR_BOUND));
      return -1;
    }
    *rc_limits_at(&m->limits, (size_t)limit) = value;
    return 0;
  }
  if (index < 0) {
    rc_error("--set: '%s' is not a parameter; see 'ridecomfort params'", name);
    return -1;
  }
  rc_status s = rc_params_check_value((size_t)index, value);
  if (s != RC_OK && s != RC_WARN_TYPICAL) {
    rc_error("--set: %s: %s%s", name, rc_strerror(s), bound_text((size_t)index));
    return -1;
  }
  *rc_params_at(&m->base, (size_t)index) = value;
  return 0;
}

static int apply_level(rc_cli_model *m, const char *text)
{
  char name[64];
  double x;
  if (split_assignment("--level", text, name, sizeof name, &x))
    return -1;
  int f = rc_factor_lookup(name);
  if (f < 0) {
    rc_error("--level: '%s' is not a DOE factor (k_t k_sf k_sr c_sf c_sr k_e c_e k_d c_d "
             "l_d d_d l_e d_e)", name);
    return -1;
  }
  if (!(x >= -1 && x <= 1)) {
    rc_error("--level: %s: level %g is outside [-1, 1]", name, x);
    return -1;
  }
  /* levels are relative to the baseline, not cumulative */
  return rc_factor_apply(&m->base, (rc_factor)f, x, m->range, &m->params) == RC_OK ? 0 : -1;
}

int rc_cli_model_finish(rc_cli_model *m)
{
  for (size_t i = 0; i < m->n_files; ++i)
    if (load_file(m, m->files[i]))
      return RC_EXIT_USAGE;
  for (size_t i = 0; i < m->n_sets; ++i)
    if (apply_set(m, m->sets[i]))
      return RC_EXIT_USAGE;
  m->params = m->base;
  if (m->iri > 0) {
    m->cond.gd0 = rc_iri_to_gd0(m->iri, m->cond.waviness);
    char text[64];
    snprintf(text, sizeof text, "an IRI of %g m/km, G_d(n0) = %.3g m^3,", m->iri, m->cond.gd0);
    if (rc_cli_gd0_refused("--iri", text, m->cond.gd0))
      return RC_EXIT_USAGE;
  }
  for (size_t i = 0; i < m->n_levels; ++i)
    if (apply_level(m, m->levels[i]))
      return RC_EXIT_USAGE;
  size_t bad;
  if (rc_params_validate(&m->params, &bad) != RC_OK) {
    rc_error("%s: %s after --level%s", rc_param_table[bad].name, "outside its bound",
             bound_text(bad));
    return RC_EXIT_USAGE;
  }
  warn_typical(&m->params);
  return RC_EXIT_OK;
}

void rc_cli_params_text(rc_buf *b, const rc_params *p)
{
  rc_cli_params_text_named(b, p, NULL);
}

void rc_cli_params_text_named(rc_buf *b, const rc_params *p, const char *name)
{
  char num[RC_NUM_SIZE];
  rc_buf_printf(b, "# ridecomfort %s parameter file (ridecomfort-params(5)); SI units\n",
                PACKAGE_VERSION);
  if (name && *name) {
    char value[2 * RC_NAME_MAX + 3];
    rc_params_name_value(name, value);
    rc_buf_printf(b, "name  = %s\n", value);
  }
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    const rc_param_info *pi = &rc_param_table[i];
    rc_buf_printf(b, "%-5s = %-22s # %s, %s\n", pi->name, rc_num(num, rc_params_get(p, i)),
                  pi->unit, pi->description);
  }
}

int rc_cli_merge_args(int argc, char **argv, const char *command, const char *usage,
                      int with_format, rc_merge_args *a)
{
  a->out = NULL;
  a->fmt = RC_FMT_TEXT;
  a->n_files = 0;
  for (int i = 1; i < argc; ++i) {
    int bad = 0;
    const char *v;
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      fputs(usage, stdout);
      return RC_EXIT_OK;
    }
    if (!strcmp(argv[i], "-o") && i + 1 >= argc) {
      rc_error("-o needs a value; see 'ridecomfort %s --help'", command);
      return RC_EXIT_USAGE;
    }
    if ((v = rc_cli_value("-o", argc, argv, &i, &bad))) {
      a->out = v;
      continue;
    }
    if (with_format && !bad && (v = rc_cli_value("--format", argc, argv, &i, &bad))) {
      if (rc_cli_format(v, &a->fmt))
        return RC_EXIT_USAGE;
      continue;
    }
    if (bad)
      return RC_EXIT_USAGE;
    if (argv[i][0] == '-' && argv[i][1]) {
      rc_error("%s: unknown option '%s'; see 'ridecomfort %s --help'", command, argv[i], command);
      return RC_EXIT_USAGE;
    }
    if (a->n_files == RC_MERGE_MAX_FILES) {
      rc_error("%s: too many files", command);
      return RC_EXIT_USAGE;
    }
    a->files[a->n_files++] = argv[i];
  }
  if (!a->n_files) {
    rc_error("%s: no files; see 'ridecomfort %s --help'", command, command);
    return RC_EXIT_USAGE;
  }
  return RC_CLI_CONTINUE;
}
