/* Provenance of an output (provenance.h): version, command line, parameter hash, date. */
#include <config.h>

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <nettle/sha2.h>

#include "provenance.h"

/* An argument as a POSIX shell reads it back: bare when it holds only characters no
 * shell treats specially, else in single quotes, a quote inside as '"'"' (no backslash: gnuplot's scanner skips the byte after one, so a figure's footer could not carry it). */
static void shell_word(rc_buf *b, const char *arg)
{
  static const char safe[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                             "0123456789_@%+=:,./-";
  if (*arg && strspn(arg, safe) == strlen(arg)) {
    rc_buf_puts(b, arg);
    return;
  }
  rc_buf_puts(b, "'");
  for (const char *s = arg; *s; ++s)
    if (*s == '\'')
      rc_buf_puts(b, "'\"'\"'");
    else
      rc_buf_add(b, s, 1);
  rc_buf_puts(b, "'");
}

static void command_line(rc_provenance *p, int argc, char *const *argv)
{
  rc_buf b;
  rc_buf_init(&b);
  rc_buf_puts(&b, "ridecomfort");
  for (int i = 0; i < argc; ++i) {
    rc_buf_puts(&b, " ");
    shell_word(&b, argv[i]);
  }
  const size_t max = sizeof p->command;
  p->command_truncated = b.failed || b.length >= max;
  if (p->command_truncated)
    snprintf(p->command, max, "%.*s...", (int)(max - 4), b.data ? b.data : "ridecomfort");
  else
    snprintf(p->command, max, "%s", b.data);
  rc_buf_free(&b);
}

/* SOURCE_DATE_EPOCH (decimal seconds) or now; -1 when the variable is malformed. */
static int date_of(char *buf, size_t n)
{
  time_t t = time(NULL);
  int rc = 0;
  const char *epoch = getenv("SOURCE_DATE_EPOCH");
  if (epoch && *epoch) {
    char *end;
    errno = 0;
    long long v = strtoll(epoch, &end, 10);
    if (errno || *end || v < 0)
      rc = -1;
    else
      t = (time_t)v;
  }
  struct tm tm;
  if (rc || !gmtime_r(&t, &tm) || !strftime(buf, n, "%Y-%m-%d %H:%M UTC", &tm)) {
    snprintf(buf, n, "unknown");
    return -1;
  }
  return 0;
}

void rc_provenance_params_text(rc_buf *b, const rc_params *params)
{
  char num[RC_NUM_SIZE];
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    rc_buf_printf(b, "%s=%s\n", rc_param_table[i].name, rc_num(num, rc_params_get(params, i)));
}

int rc_provenance_params_hash(const rc_params *params, char hex[65])
{
  rc_buf b;
  rc_buf_init(&b);
  rc_provenance_params_text(&b, params);
  hex[0] = '\0';
  if (b.failed || !b.data) {
    rc_buf_free(&b);
    return -1;
  }
  struct sha256_ctx ctx;
  uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_init(&ctx);
  sha256_update(&ctx, b.length, (const uint8_t *)b.data);
  sha256_digest(&ctx, sizeof digest, digest);
  rc_buf_free(&b);
  for (size_t i = 0; i < sizeof digest; ++i)
    snprintf(hex + 2 * i, 3, "%02x", digest[i]);
  return 0;
}

int rc_provenance_init(rc_provenance *p, int argc, char *const *argv, const rc_params *params)
{
  memset(p, 0, sizeof *p);
  snprintf(p->version, sizeof p->version, "%s", PACKAGE_VERSION);
  command_line(p, argc, argv);
  rc_provenance_params_hash(params, p->params_sha256);
  return date_of(p->date, sizeof p->date);
}

size_t rc_provenance_line(char *buf, size_t n, const rc_provenance *p)
{
  int len = snprintf(buf, n, "ridecomfort %s | %s | params sha256 %.16s | %s", p->version,
                     p->date, p->params_sha256, p->command);
  return len < 0 ? 0 : (size_t)len;
}

const char *rc_provenance_vehicle(char *buf, size_t n, const rc_cli_model *m)
{
  size_t used = 0;
  buf[0] = '\0';
  if (m->name[0])   /* the files' `name =` (issue 15) */
    used = (size_t)snprintf(buf, n, "%s", m->name);
  for (size_t i = 0; !m->name[0] && i < m->n_files && used < n; ++i) {
    const char *base = strrchr(m->files[i], '/');
    base = base ? base + 1 : m->files[i];
    size_t len = strlen(base);
    if (len > 7 && !strcmp(base + len - 7, ".params"))
      len -= 7;
    used += (size_t)snprintf(buf + used, n - used, "%s%.*s", i ? " + " : "", (int)len, base);
  }
  if (!m->n_files)
    used += (size_t)snprintf(buf, n, "default vehicle");
  if ((m->n_sets || m->n_levels) && used < n)
    snprintf(buf + used, n - used, " (modified)");
  return buf;
}

/* "# key: value\n", control characters (a newline in a file name) as '?'. */
static void data_line(rc_buf *b, const char *key, const char *value)
{
  rc_buf_printf(b, "# %s: ", key);
  for (const char *s = value; *s; ++s)
    rc_buf_add(b, (unsigned char)*s < 0x20 || *s == 0x7f ? "?" : s, 1);
  rc_buf_puts(b, "\n");
}

void rc_provenance_data_lines(rc_buf *b, int argc, char *const *argv, const rc_cli_model *m,
                              const char *vehicle, const char *road)
{
  char num[2 * RC_NUM_SIZE + 2], hash[65];
  if (vehicle)
    data_line(b, "vehicle", vehicle);
  data_line(b, "speed_kmh", rc_num(num, m->cond.speed_kmh));
  data_line(b, "road", road);
  if (vehicle) {
    data_line(b, "weighting", rc_weighting_names[m->cond.weighting]);
    char f2[RC_NUM_SIZE];
    rc_num(num, m->cond.f1);
    snprintf(num + strlen(num), sizeof num - strlen(num), " %s", rc_num(f2, m->cond.f2));
    data_line(b, "band_hz", num);
  }
  if (rc_provenance_params_hash(&m->params, hash) == 0)
    data_line(b, "params_sha256", hash);
  rc_provenance *pv = malloc(sizeof *pv);
  if (pv) {
    command_line(pv, argc, argv);
    data_line(b, "command", pv->command);
    free(pv);
  }
}

int rc_provenance_data_value(const char *text, const char *key, char *buf, size_t size)
{
  const size_t n = strlen(key);
  buf[0] = '\0';
  for (const char *line = text; line && *line; line = strchr(line, '\n'), line = line ? line + 1 : NULL) {
    if (line[0] != '#' || line[1] != ' ' || strncmp(line + 2, key, n) || line[2 + n] != ':' ||
        line[3 + n] != ' ')
      continue;
    const char *v = line + 4 + n;
    size_t len = strcspn(v, "\r\n");
    snprintf(buf, size, "%.*s", (int)len, v);
    return 0;
  }
  return -1;
}
