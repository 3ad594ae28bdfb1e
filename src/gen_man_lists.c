/* Fills the generated lists of a man page from the tables, so that the pages cannot
 * drift from the program (issue 9: "man-page lists draw their names from the tables").
 * Reads a page on stdin and writes it to stdout with every block
 *
 *   .\" {{{ generated: NAME
 *   ...
 *   .\" }}} generated
 *
 * refilled from table NAME: outputs (RC_OUTPUT_TABLE, marking the rows of
 * RC_RESPONSE_TABLE), responses or comfort
 * (RC_COMFORT_TABLE). 'make man' rewrites man/ridecomfort.1 with it; tests/man.sh checks
 * the committed page is current. Exit 2 on an unknown or unclosed block. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "rc.h"
#include "response_table.h"
#include "weighting_table.h"   /* RC_COMFORT_TABLE */

#define BEGIN_MARK ".\\\" {{{ generated: "
#define END_MARK ".\\\" }}} generated"

/* A table string in roff: backslashes and hyphens escaped, "^2" as a superscript. */
static void roff(const char *s)
{
  for (; *s; ++s)
    if (*s == '\\')
      fputs("\\e", stdout);
    else if (*s == '-')
      fputs("\\-", stdout);
    else if (*s == '^')
      fputs("\\(ha", stdout);
    else
      putchar(*s);
}

static int is_response(const char *name)
{
#define RC_NAME_IS(id, rname, unit, words, output) !strcmp(name, rname) ||
  return RC_RESPONSE_TABLE(RC_NAME_IS) 0;
#undef RC_NAME_IS
}

/* One tagged paragraph per output: its name, unit and what it is. */
static void put_output(const char *name, const char *unit, rc_output_kind kind,
                       const char *desc)
{
  printf(".TP\n.B ");
  roff(name);
  printf("\n");
  roff(desc);
  printf(": %s", rc_output_kind_names[kind]);
  if (!strcmp(unit, "1"))
    printf(" (dimensionless)");
  else {
    printf(", ");
    roff(unit);
  }
  printf(is_response(name) ? "; a DOE response.\n" : ".\n");
}

static void list_outputs(void)
{
#define RC_PUT_OUTPUT(id, name, unit, kind, desc) put_output(name, unit, kind, desc);
  RC_OUTPUT_TABLE(RC_PUT_OUTPUT)
#undef RC_PUT_OUTPUT
}

/* `.BR a ,` lines, the last ending in a full stop: a sentence's list of names. */
static void put_names(const char *const *names, size_t n)
{
  for (size_t k = 0; k < n; ++k) {
    printf(".BR ");
    roff(names[k]);
    printf(k + 1 < n ? " ,\n" : " .\n");
  }
}

static void list_responses(void)
{
#define RC_RESPONSE_NAME(id, name, unit, words, output) name,
  static const char *const names[] = {RC_RESPONSE_TABLE(RC_RESPONSE_NAME)};
#undef RC_RESPONSE_NAME
  put_names(names, sizeof names / sizeof names[0]);
}

/* ISO 2631-1 Annex C: a reaction to a weighted r.m.s. in [lower, upper) m/s^2. */
static void put_comfort(const char *words, double lower, double upper)
{
  printf(".TP\n");
  if (lower <= 0)
    printf("below %g m/s\\(ha2\n", upper);
  else if (isinf(upper))
    printf("above %g m/s\\(ha2\n", lower);
  else
    printf("%g to %g m/s\\(ha2\n", lower, upper);
  roff(words);
  printf("\n");
}

static void list_comfort(void)
{
#define RC_PUT_COMFORT(words, lower, upper) put_comfort(words, lower, upper);
  RC_COMFORT_TABLE(RC_PUT_COMFORT)
#undef RC_PUT_COMFORT
}

static const struct {
  const char *name;
  void (*list)(void);
} blocks[] = {
    {"outputs", list_outputs},
    {"responses", list_responses},
    {"comfort", list_comfort},
};

static int fill_block(const char *name, int line_no)
{
  for (size_t k = 0; k < sizeof blocks / sizeof blocks[0]; ++k)
    if (!strcmp(name, blocks[k].name)) {
      blocks[k].list();
      return 0;
    }
  fprintf(stderr, "gen-man-lists: <stdin>:%d: unknown generated block '%s'\n", line_no, name);
  return -1;
}

int main(void)
{
  char line[4096];
  int line_no = 0, in_block = 0, begin_line = 0;
  while (fgets(line, sizeof line, stdin)) {
    ++line_no;
    if (in_block && strncmp(line, END_MARK, strlen(END_MARK)))
      continue;   /* the old list: replaced */
    fputs(line, stdout);
    if (in_block) {
      in_block = 0;
      continue;
    }
    if (strncmp(line, BEGIN_MARK, strlen(BEGIN_MARK)))
      continue;
    char name[64];
    if (sscanf(line + strlen(BEGIN_MARK), "%63s", name) != 1 || fill_block(name, line_no))
      return 2;
    in_block = 1, begin_line = line_no;
  }
  if (in_block) {
    fprintf(stderr, "gen-man-lists: <stdin>:%d: generated block not closed\n", begin_line);
    return 2;
  }
  return ferror(stdout) ? 1 : 0;
}
