/* The prompt's single-line editor: bytes, with UTF-8 characters kept whole when
 * the cursor moves. No I/O, no curses. */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "tui.h"

/* ---------------------------------------------------------- line editor */

static bool continuation(char c)
{
  return ((unsigned char)c & 0xC0) == 0x80;
}

void rc_tui_line_set(rc_tui_line *l, const char *text)
{
  size_t n = strlen(text);
  if (n >= sizeof l->text)
    n = sizeof l->text - 1;
  while (n && continuation(text[n]))   /* never cut a character in two */
    --n;
  memcpy(l->text, text, n);
  l->text[n] = '\0';
  l->length = l->pos = n;
}

bool rc_tui_line_insert(rc_tui_line *l, char c)
{
  if (l->length + 1 >= sizeof l->text)
    return false;
  memmove(l->text + l->pos + 1, l->text + l->pos, l->length - l->pos + 1);
  l->text[l->pos++] = c;
  ++l->length;
  return true;
}

void rc_tui_line_left(rc_tui_line *l)
{
  while (l->pos > 0 && continuation(l->text[--l->pos]))
    ;
}

void rc_tui_line_right(rc_tui_line *l)
{
  if (l->pos < l->length)
    ++l->pos;
  while (l->pos < l->length && continuation(l->text[l->pos]))
    ++l->pos;
}

static void erase(rc_tui_line *l, size_t from, size_t to)
{
  memmove(l->text + from, l->text + to, l->length - to + 1);
  l->length -= to - from;
  l->pos = from;
}

void rc_tui_line_backspace(rc_tui_line *l)
{
  const size_t to = l->pos;
  rc_tui_line_left(l);
  erase(l, l->pos, to);
}

void rc_tui_line_delete(rc_tui_line *l)
{
  const size_t from = l->pos;
  rc_tui_line_right(l);
  erase(l, from, l->pos);
}

void rc_tui_line_home(rc_tui_line *l)
{
  l->pos = 0;
}

void rc_tui_line_end(rc_tui_line *l)
{
  l->pos = l->length;
}

void rc_tui_line_kill(rc_tui_line *l)
{
  l->text[0] = '\0';
  l->length = l->pos = 0;
}

void rc_tui_line_kill_word(rc_tui_line *l)
{
  size_t from = l->pos;
  while (from > 0 && l->text[from - 1] == ' ')
    --from;
  while (from > 0 && l->text[from - 1] != ' ')
    --from;
  erase(l, from, l->pos);
}

