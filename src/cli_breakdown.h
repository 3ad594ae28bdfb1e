/* The breakdown (issue 15) as eval, plot and the report show it: text and JSON. */
#ifndef RC_CLI_BREAKDOWN_H
#define RC_CLI_BREAKDOWN_H

#include <stdio.h>

#include "breakdown.h"
#include "buf.h"

/* Modes holding less than this share of the mean square (in magnitude) are summed
 * into one line in the text. */
#define RC_CLI_BREAKDOWN_MIN_SHARE 0.005

/* The text block of one breakdown, indented by two spaces. */
void rc_cli_breakdown_text(FILE *out, const rc_breakdown *b);
/* One JSON object (no newline). */
void rc_cli_breakdown_json(rc_buf *b, const rc_breakdown *bd);
/* "seat (Wb)" or "z_b (unweighted)". */
const char *rc_cli_breakdown_what(const rc_breakdown *b, char *buf, size_t size);

#endif
