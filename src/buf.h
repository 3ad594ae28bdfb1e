/* A growing text buffer: what scripts, CSV tables and reports are built in before
 * they are written in one go (and atomically). Core library: no I/O. */
#ifndef RC_BUF_H
#define RC_BUF_H

#include <stddef.h>

typedef struct {
  char *data;        /* NUL-terminated; NULL until the first append */
  size_t length;
  size_t capacity;
  int failed;        /* an allocation failed: the text is incomplete */
} rc_buf;

void rc_buf_init(rc_buf *b);
void rc_buf_free(rc_buf *b);
void rc_buf_add(rc_buf *b, const char *s, size_t n);
void rc_buf_puts(rc_buf *b, const char *s);
/* printf into the buffer. For integers and plain text: doubles go through
 * rc_buf_number, which is locale-proof. */
void rc_buf_printf(rc_buf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* A double with 7 significant digits in the C locale ("1.5e-06"); NaN for a
 * non-finite value, which gnuplot treats as a missing point. */
void rc_buf_number(rc_buf *b, double x);

/* Text into a caller's fixed buffer, as snprintf fills it: what does not fit is cut
 * off but still counted, so that the caller learns the size it needs. The core's
 * summaries and verdicts are written through it. */
typedef struct {
  char *buf;     /* may be NULL with size 0: only count */
  size_t size;
  size_t len;    /* what the whole text needs, without the NUL */
} rc_sink;

/* An empty text in buf (when it has room). */
void rc_sink_init(rc_sink *s, char *buf, size_t size);
void rc_sink_printf(rc_sink *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#endif
