/* The parameter table and parameter files (spec section 2). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "rc.h"

#define RC_PARAM_ROW(name, unit, bound, factor, nominal, desc) \
  {#name, unit, bound, factor, nominal, desc, offsetof(rc_params, name)},
const rc_param_info rc_param_table[RC_N_PARAMS] = {RC_PARAM_TABLE(RC_PARAM_ROW)};
#undef RC_PARAM_ROW

#define RC_RANGE_ROW(name, hard_min, hard_max, typical_min, typical_max) \
  {#name, hard_min, hard_max, typical_min, typical_max},
const rc_param_range rc_param_ranges[RC_N_PARAMS] = {RC_PARAM_RANGES(RC_RANGE_ROW)};
#undef RC_RANGE_ROW

void rc_params_default(rc_params *p)
{
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    *rc_params_at(p, i) = rc_param_table[i].nominal;
}

double *rc_params_at(rc_params *p, size_t index)
{
  return (double *)((char *)p + rc_param_table[index].offset);
}

double rc_params_get(const rc_params *p, size_t index)
{
  return *(const double *)((const char *)p + rc_param_table[index].offset);
}

int rc_params_lookup(const char *name)
{
  for (size_t i = 0; i < RC_N_PARAMS; ++i)
    if (!strcmp(name, rc_param_table[i].name))
      return (int)i;
  return -1;
}

rc_status rc_params_check_value(size_t index, double value)
{
  if (!isfinite(value))
    return RC_ERR_NONFINITE;
  const rc_param_range *r = &rc_param_ranges[index];
  const int sign_ok = rc_param_table[index].bound == RC_BOUND_POSITIVE ? value > 0
                      : rc_param_table[index].bound == RC_BOUND_NONNEG ? value >= 0
                                                                        : 1;
  if (!sign_ok || value < r->hard_min || value > r->hard_max)
    return RC_ERR_BOUND;
  return value < r->typical_min || value > r->typical_max ? RC_WARN_TYPICAL : RC_OK;
}

rc_status rc_params_validate(const rc_params *p, size_t *bad_index)
{
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    rc_status s = rc_params_check_value(i, rc_params_get(p, i));
    if (s != RC_OK && s != RC_WARN_TYPICAL) {
      if (bad_index)
        *bad_index = i;
      return s;
    }
  }
  return RC_OK;
}

rc_status rc_parse_double(const char *text, double *value)
{
  char *end;
  errno = 0;
  while (isspace((unsigned char)*text))
    ++text;
  if (!*text)
    return RC_ERR_NUMBER;
  /* decimal only: strtod also reads hex floats (0x9A4C, 0x1p3) */
  if (strpbrk(text, "xXpP"))
    return RC_ERR_NUMBER;
  double v = strtod(text, &end);
  while (isspace((unsigned char)*end))
    ++end;
  if (end == text || *end)
    return RC_ERR_NUMBER;
  if (!isfinite(v)) /* overflow gives HUGE_VAL */
    return RC_ERR_NONFINITE;
  *value = v;
  return RC_OK;
}

/* One line without its newline, comments stripped: "" or "name = value". */
typedef struct {
  const char *start;
  size_t length;
} span;

static span trim(const char *s, size_t n)
{
  while (n && isspace((unsigned char)*s))
    ++s, --n;
  while (n && isspace((unsigned char)s[n - 1]))
    --n;
  return (span){s, n};
}

static rc_status set_error(rc_parse_error *err, rc_status s, size_t line, span name)
{
  if (err) {
    err->status = s;
    err->line = line;
    size_t n = name.length < sizeof err->name - 1 ? name.length : sizeof err->name - 1;
    memcpy(err->name, name.start, n);
    err->name[n] = '\0';
  }
  return s;
}

/* A limit line (issue 11): into *limits when given, else checked and dropped. */
static rc_status parse_limit(int index, const char *number, rc_limits *limits, bool *seen)
{
  if (seen[RC_N_PARAMS + index])
    return RC_ERR_DUPLICATE;
  seen[RC_N_PARAMS + index] = true;
  double v;
  rc_status s = rc_parse_double(number, &v);
  if (s == RC_OK && !(v > 0))
    s = RC_ERR_BOUND;
  if (s == RC_OK && limits)
    *rc_limits_at(limits, (size_t)index) = v;
  return s;
}

/* A UTF-8 sequence's length at s (at most n bytes), 0 when it is not one: no
 * overlong forms, surrogates or code points above U+10FFFF (RFC 3629). */
static size_t utf8_length(const unsigned char *s, size_t n)
{
  if (s[0] < 0x80)
    return 1;
  size_t len = s[0] >= 0xf0 && s[0] <= 0xf4 ? 4 : s[0] >= 0xe0 ? 3 : s[0] >= 0xc2 ? 2 : 0;
  if (!len || len > n || (len == 3 && s[0] > 0xef))
    return 0;
  for (size_t k = 1; k < len; ++k)
    if ((s[k] & 0xc0) != 0x80)
      return 0;
  if ((s[0] == 0xe0 && s[1] < 0xa0) || (s[0] == 0xed && s[1] > 0x9f) ||
      (s[0] == 0xf0 && s[1] < 0x90) || (s[0] == 0xf4 && s[1] > 0x8f))
    return 0;
  return len;
}

/* The text of a name: printable UTF-8, no control character (C0, DEL), 1 to
 * RC_NAME_MAX bytes. */
static rc_status check_name_text(const char *s, size_t n)
{
  if (!n || n > RC_NAME_MAX)
    return RC_ERR_LENGTH;
  for (size_t i = 0; i < n;) {
    const unsigned char c = (unsigned char)s[i];
    if (c < 0x20 || c == 0x7f)
      return RC_ERR_TEXT;
    size_t len = utf8_length((const unsigned char *)s + i, n - i);
    if (!len)
      return RC_ERR_TEXT;
    i += len;
  }
  return RC_OK;
}

/* The value of a name line (comments already cut, trimmed) into out[RC_NAME_MAX + 1]:
 * bare text as it stands, or "..." with \" and \\ the only escapes. */
static rc_status parse_name(span value, char *out)
{
  char text[RC_NAME_MAX + 1];
  size_t n = 0;
  if (value.length && value.start[0] == '"') {
    size_t i = 1;
    for (; i < value.length && value.start[i] != '"'; ++i) {
      char c = value.start[i];
      if (c == '\\') {
        if (i + 1 >= value.length || (value.start[i + 1] != '"' && value.start[i + 1] != '\\'))
          return RC_ERR_QUOTE;
        c = value.start[++i];
      }
      if (n == RC_NAME_MAX)
        return RC_ERR_LENGTH;
      text[n++] = c;
    }
    if (i + 1 != value.length)   /* not closed, or text after the closing quote */
      return RC_ERR_QUOTE;
  } else {
    if (value.length > RC_NAME_MAX)
      return RC_ERR_LENGTH;
    if (memchr(value.start, '"', value.length))
      return RC_ERR_QUOTE;   /* a quote inside bare text: quote the whole name */
    memcpy(text, value.start, value.length);
    n = value.length;
  }
  rc_status s = check_name_text(text, n);
  if (s == RC_OK && out) {
    memcpy(out, text, n);
    out[n] = '\0';
  }
  return s;
}

void rc_params_name_value(const char *name, char *out)
{
  const size_t n = strlen(name);
  const int bare = n && !strpbrk(name, "\"#\\") && !isspace((unsigned char)name[0]) &&
                   !isspace((unsigned char)name[n - 1]);
  if (bare) {
    memcpy(out, name, n + 1);
    return;
  }
  *out++ = '"';
  for (const char *s = name; *s; ++s) {
    if (*s == '"' || *s == '\\')
      *out++ = '\\';
    *out++ = *s;
  }
  *out++ = '"';
  *out = '\0';
}

/* Where a line's comment starts: the first # outside a double-quoted name (where a
 * backslash escapes the next byte), or end. */
static const char *comment_start(const char *s, const char *end)
{
  int quoted = 0;
  for (; s < end; ++s) {
    if (quoted && *s == '\\' && s + 1 < end)
      ++s;
    else if (*s == '"')
      quoted = !quoted;
    else if (!quoted && *s == '#')
      return s;
  }
  return end;
}

#define NAME_SEEN (RC_N_PARAMS + RC_N_LIMITS)   /* seen[]'s slot of the name line */

static rc_status parse_line(span body, size_t line_no, rc_params *p, rc_limits *limits,
                            char *vehicle_name, bool *seen, rc_parse_error *err)
{
  const char *eq = memchr(body.start, '=', body.length);
  if (!eq)
    return set_error(err, RC_ERR_SYNTAX, line_no, (span){"", 0});
  span name = trim(body.start, (size_t)(eq - body.start));
  span value = trim(eq + 1, body.length - (size_t)(eq + 1 - body.start));
  if (!name.length)
    return set_error(err, RC_ERR_SYNTAX, line_no, name);
  char key[64], number[128];
  if (name.length >= sizeof key)
    return set_error(err, RC_ERR_UNKNOWN, line_no, name);
  memcpy(key, name.start, name.length);
  key[name.length] = '\0';
  if (!strcmp(key, "name")) {   /* text, not a number (issue 15) */
    if (seen[NAME_SEEN])
      return set_error(err, RC_ERR_DUPLICATE, line_no, name);
    seen[NAME_SEEN] = true;
    rc_status ns = parse_name(value, vehicle_name);
    return ns == RC_OK ? RC_OK : set_error(err, ns, line_no, name);
  }
  int index = rc_params_lookup(key);
  if (value.length >= sizeof number)
    return set_error(err, RC_ERR_NUMBER, line_no, name);
  memcpy(number, value.start, value.length);
  number[value.length] = '\0';
  if (index < 0 && rc_limits_lookup(key) >= 0) {
    rc_status ls = parse_limit(rc_limits_lookup(key), number, limits, seen);
    return ls == RC_OK ? RC_OK : set_error(err, ls, line_no, name);
  }
  if (index < 0)
    return set_error(err, RC_ERR_UNKNOWN, line_no, name);
  if (seen[index])
    return set_error(err, RC_ERR_DUPLICATE, line_no, name);
  seen[index] = true;
  double v;
  rc_status s = rc_parse_double(number, &v);
  if (s == RC_OK)
    s = rc_params_check_value((size_t)index, v);
  if (s != RC_OK && s != RC_WARN_TYPICAL)
    return set_error(err, s, line_no, name);
  *rc_params_at(p, (size_t)index) = v;
  return RC_OK;
}

rc_status rc_params_parse(const char *text, size_t length, rc_params *p, rc_parse_error *err)
{
  return rc_params_parse_limits(text, length, p, NULL, err);
}

rc_status rc_params_parse_limits(const char *text, size_t length, rc_params *p,
                                 rc_limits *limits, rc_parse_error *err)
{
  return rc_params_parse_named(text, length, p, limits, NULL, err);
}

rc_status rc_params_parse_named(const char *text, size_t length, rc_params *p,
                                rc_limits *limits, char *vehicle_name, rc_parse_error *err)
{
  rc_params work = *p;
  rc_limits work_limits;
  if (limits)
    work_limits = *limits;
  char work_name[RC_NAME_MAX + 1] = "";
  bool seen[RC_N_PARAMS + RC_N_LIMITS + 1] = {false};
  size_t line_no = 0;
  const char *end = text + length;
  if (length >= 3 && !memcmp(text, "\xEF\xBB\xBF", 3))   /* a UTF-8 byte order mark */
    text += 3;
  for (const char *line = text; line < end;) {
    const char *nl = memchr(line, '\n', (size_t)(end - line));
    const char *line_end = nl ? nl : end;
    ++line_no;
    span body = trim(line, (size_t)(comment_start(line, line_end) - line));
    if (memchr(line, '\0', (size_t)(line_end - line)))
      return set_error(err, RC_ERR_SYNTAX, line_no, (span){"", 0});
    if (body.length) {
      rc_status s = parse_line(body, line_no, &work, limits ? &work_limits : NULL,
                               work_name, seen, err);
      if (s != RC_OK)
        return s;
    }
    line = line_end + 1;
  }
  *p = work;
  if (limits)
    *limits = work_limits;
  if (vehicle_name && seen[NAME_SEEN])
    memcpy(vehicle_name, work_name, sizeof work_name);
  return set_error(err, RC_OK, 0, (span){"", 0});
}
