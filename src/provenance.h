/* Where a report or a figure came from (issue 15): the program version, the exact
 * command line, a hash of the parameter set and the date, in one line that any
 * output can carry. Command-line layer: it reads the clock and the environment. */
#ifndef RC_PROVENANCE_H
#define RC_PROVENANCE_H

#include <stddef.h>

#include "cli.h"

#define RC_PROVENANCE_COMMAND_MAX 4096

typedef struct {
  char version[32];                        /* PACKAGE_VERSION */
  char command[RC_PROVENANCE_COMMAND_MAX]; /* "ridecomfort report -o 'my dir'", shell-quoted */
  int command_truncated;                   /* the line did not fit: it ends in "..." */
  char params_sha256[65];                  /* hex SHA-256 of the canonical parameter text */
  char date[32];                           /* "2026-12-17 08:01 UTC" */
} rc_provenance;

/* Fill p for a command: argv is the command's own (argv[0] "report"), as main.c
 * hands it on; the line is "ridecomfort" and every argument, each quoted for a POSIX
 * shell when it needs it. The date is now, or SOURCE_DATE_EPOCH when that is set (a
 * reproducible report, https://reproducible-builds.org/specs/source-date-epoch/).
 * Returns 0, or -1 when SOURCE_DATE_EPOCH is not a number of seconds (the date then
 * says "unknown"). */
int rc_provenance_init(rc_provenance *p, int argc, char *const *argv, const rc_params *params);

/* The canonical text of a parameter set, "name=value\n" for every parameter in the
 * table's order, each value in the shortest text that reads back exactly (rc_num):
 * what params_sha256 hashes. The same text comes out of
 *   ridecomfort params --dump | awk '!/^#/ && NF && $1 != "name" {print $1 "=" $3}'
 * so `... | sha256sum` checks a report's hash. The vehicle's `name =` is left out: the
 * hash identifies the numbers, and renaming a vehicle changes none of them. */
void rc_provenance_params_text(rc_buf *b, const rc_params *params);
/* Hex SHA-256 (nettle) of rc_provenance_params_text; hex has 65 bytes. 0, or -1 out
 * of memory (hex is then ""). */
int rc_provenance_params_hash(const rc_params *params, char hex[65]);

/* One line for a figure's foot or a report's header:
 *   ridecomfort 0.1.0 | 2026-12-17 08:01 UTC | params sha256 3f2a9c0d1e4b5a67 | ridecomfort report -o r
 * (the hash cut to 16 hex digits; the full one is in p). Writes at most n bytes,
 * NUL-terminated, and returns the length it needed, as snprintf does. */
size_t rc_provenance_line(char *buf, size_t n, const rc_provenance *p);

/* The vehicle's name for titles: the files' `name =` entry when one gives it, else
 * the parameter files' base names without ".params" joined by " + ", "default
 * vehicle" without a file; " (modified)" when --set or --level changed it. Returns
 * buf. */
const char *rc_provenance_vehicle(char *buf, size_t n, const rc_cli_model *m);

/* The lines a data file carries for the figure a later `plot drive` or `plot profile`
 * draws from it (issue 15), each "# key: value" with control characters as '?':
 *   # vehicle: suv.params          (when vehicle is not NULL; then weighting, band too)
 *   # speed_kmh: 36
 *   # road: flat road
 *   # weighting: wb
 *   # band_hz: 0.5 80
 *   # params_sha256: 8fc4...       (rc_provenance_params_hash of m->params)
 *   # command: ridecomfort drive --speed 36 -o b.csv
 * No date: a file written twice by the same command is the same file. */
void rc_provenance_data_lines(rc_buf *b, int argc, char *const *argv, const rc_cli_model *m,
                              const char *vehicle, const char *road);
/* The value of `# key: value` in a data file's text (the first such line), into
 * buf; 0, or -1 when there is none (buf is then ""). */
int rc_provenance_data_value(const char *text, const char *key, char *buf, size_t size);

#endif
