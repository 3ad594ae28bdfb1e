/* The growing text buffer (buf.h). */
#include <config.h>

#include "buf.h"

#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void rc_buf_init(rc_buf *b)
{
  b->data = NULL;
  b->length = 0;
  b->capacity = 0;
  b->failed = 0;
}

void rc_buf_free(rc_buf *b)
{
  free(b->data);
  rc_buf_init(b);
}

static int buf_reserve(rc_buf *b, size_t extra)
{
  if (b->failed)
    return -1;
  if (b->length + extra + 1 <= b->capacity)
    return 0;
  size_t cap = b->capacity ? b->capacity : 4096;
  while (cap < b->length + extra + 1)
    cap *= 2;
  char *p = realloc(b->data, cap);
  if (!p) {
    b->failed = 1;
    return -1;
  }
  b->data = p;
  b->capacity = cap;
  return 0;
}

void rc_buf_add(rc_buf *b, const char *s, size_t n)
{
  if (buf_reserve(b, n))
    return;
  memcpy(b->data + b->length, s, n);
  b->length += n;
  b->data[b->length] = '\0';
}

void rc_buf_puts(rc_buf *b, const char *s)
{
  rc_buf_add(b, s, strlen(s));
}

void rc_buf_printf(rc_buf *b, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  int n = vsnprintf(NULL, 0, fmt, ap);
  va_end(ap);
  if (n < 0 || buf_reserve(b, (size_t)n))
    return;
  va_start(ap, fmt);
  vsnprintf(b->data + b->length, (size_t)n + 1, fmt, ap);
  va_end(ap);
  b->length += (size_t)n;
}

void rc_buf_number(rc_buf *b, double x)
{
  if (!isfinite(x)) {
    rc_buf_puts(b, "NaN");
    return;
  }
  char text[64];
  snprintf(text, sizeof text, "%.7g", x);
  /* printf follows LC_NUMERIC; a script must read 1.5 in any locale. %g never
   * groups thousands, so the decimal point is the only thing to undo. */
  const char *point = localeconv()->decimal_point;
  char *at = strcmp(point, ".") ? strstr(text, point) : NULL;
  if (at) {
    size_t n = strlen(point);
    *at = '.';
    memmove(at + 1, at + n, strlen(at + n) + 1);
  }
  rc_buf_puts(b, text);
}


void rc_sink_init(rc_sink *s, char *buf, size_t size)
{
  *s = (rc_sink){buf, size, 0};
  if (buf && size)
    buf[0] = '\0';
}

void rc_sink_printf(rc_sink *s, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  const size_t off = s->len < s->size ? s->len : s->size;
  const int n = vsnprintf(s->buf ? s->buf + off : NULL, s->buf ? s->size - off : 0, fmt, ap);
  va_end(ap);
  if (n > 0)
    s->len += (size_t)n;
}
