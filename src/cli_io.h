/* The command line's I/O layer: every file the program reads or writes goes through
 * here (input files, CSV tables, atomic writers, directories), and so do the clock,
 * exact numbers and JSON text. The core library does no I/O; the commands (cli_*.c)
 * and the workbench (tui.c) do theirs with these. */
#ifndef RC_CLI_IO_H
#define RC_CLI_IO_H

#include <stddef.h>

#include "buf.h"
#include "rc.h"

/* -------------------------------------------------- messages and exit codes */

/* Exit statuses (GNU): 0 success, 1 runtime failure, 2 usage or bad input. */
enum { RC_EXIT_OK = 0, RC_EXIT_FAILURE = 1, RC_EXIT_USAGE = 2 };

/* `ridecomfort: message` on stderr. */
void rc_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
extern const char *const rc_program_name;

/* Signals, for the workbench (main.c owns them): SIGINT, SIGTERM and SIGHUP only set
 * a flag, so its loop can restore the terminal and keep unsaved changes; then it
 * dies of the signal as the shell expects. */
void rc_signals_catch(void);
int rc_signal_caught(void);   /* the signal caught, or 0 */
void rc_signal_die(int sig);

/* ------------------------------------------------------------- input files */

/* Input files are regular files of at most 64 MB: a FIFO, a device (but /dev/null,
 * which reads empty) or a directory is refused (a FIFO without a writer is not
 * waited on), and so is a bigger file. */
#define RC_IO_MAX_INPUT (64L << 20)
#define RC_IO_MAX_INPUT_TEXT "64 MB"
enum { RC_IO_ENOTREG = 100001, RC_IO_ETOOBIG = 100002 };   /* errno values of our own */
/* strerror, and the text of RC_IO_ENOTREG and RC_IO_ETOOBIG. */
const char *rc_io_strerror(int e);

/* Read a whole input file into a malloc'd, NUL-terminated buffer; NULL with errno
 * (RC_IO_ENOTREG, RC_IO_ETOOBIG or the system's). */
char *rc_read_file(const char *path, size_t *length);

/* Text read by rc_read_file holds no NUL byte: else `FILE:LINE: a NUL byte` and -1. */
int rc_io_check_text(const char *path, const char *text, size_t length);

/* A decimal number in the C locale, the whole text (rc_parse_double, but never
 * hexadecimal): RC_OK, RC_ERR_NUMBER or RC_ERR_NONFINITE. */
int rc_io_number(const char *text, double *value);

/* ------------------------------------------------------------------ writers */

/* Write `text` to path atomically (a temporary in the same directory, then rename;
 * a device or FIFO is written through, a symbolic link is replaced, not followed).
 * Returns 0 or an errno; prints nothing. */
int rc_write_atomic(const char *path, const char *text, size_t length);
/* Write `text` to path atomically (temporary name in the same directory, then
 * rename). Returns 0, or -1 with a message printed. "-" writes stdout. */
int rc_write_file_atomic(const char *path, const char *text, size_t length);
/* A buffer to path (NULL or "-": stdout) with rc_write_file_atomic; -1 with a
 * message when the buffer is incomplete (out of memory) or the write fails. */
int rc_io_emit(const rc_buf *b, const char *path);
/* The buffer to DIR/FILE, as rc_io_emit. */
int rc_io_emit_in(const char *dir, const char *file, const rc_buf *b);
/* DIR/NAME into out (one '/' between them). */
void rc_io_join(char *out, size_t size, const char *dir, const char *name);

/* ---------------------------------------------------------- directories */

/* A multi-file output (doe -o DIR, report -o DIR): built in a temporary sibling
 * directory (.DIR.tmpXXXXXX) and renamed into place at the end, so that DIR is
 * either absent or complete, even after kill -9, and two writers cannot mix.
 * An existing DIR must be an empty directory, unless `force`: then it is replaced
 * whole (no stale files). Missing parents are made. */
typedef struct {
  char *dir;          /* the final path, without trailing slashes */
  char *tmp;          /* where the files go until rc_io_outdir_commit */
  int force;
} rc_io_outdir;

/* Check DIR and make the temporary directory. `who` prefixes the messages
 * ("report"). RC_EXIT_OK, or RC_EXIT_USAGE / RC_EXIT_FAILURE after a message. */
int rc_io_outdir_open(rc_io_outdir *o, const char *who, const char *dir, int force);
/* Move the finished directory into place (replacing DIR under force). RC_EXIT_OK,
 * or RC_EXIT_FAILURE after a message (the temporary directory is then removed). */
int rc_io_outdir_commit(rc_io_outdir *o, const char *who);
/* Remove the temporary directory and free; after commit, only free. */
void rc_io_outdir_close(rc_io_outdir *o);

/* A file of a multi-file output: its name in the directory and its text. */
typedef struct {
  const char *name;
  const rc_buf *text;
} rc_io_file;

/* mkdir -p: dir (with `mode`) and its missing parents (0777). 0, or an errno
 * (EEXIST: a part of the path exists and is not a directory); prints nothing. */
int rc_io_mkdir_p(const char *dir, unsigned mode);

/* --------------------------------------------------------------- the clock */

/* Monotonic seconds, for timings and progress. */
double rc_io_now(void);

/* ---------------------------------------------------------------- progress */

/* The progress line of a long study on stderr: only on a terminal, once the work
 * has taken a second, at most five times a second, and always at the end
 * ("ridecomfort doe: 1200/8192 runs, 3 s left"). The one progress line of doe, doe
 * audit, sensitivity and sweep: pass rc_io_progress_fn and the state as the core's
 * progress callback and context. */
typedef struct {
  const char *what;   /* "ridecomfort doe" */
  const char *unit;   /* "runs" */
  double start, last;
  int shown, tty;
} rc_io_progress;
void rc_io_progress_begin(rc_io_progress *p, const char *what, const char *unit);
void rc_io_progress_fn(void *ctx, size_t done, size_t total);
/* Ends the line, if one was shown. */
void rc_io_progress_end(rc_io_progress *p);

/* --threads N: a whole number from 1 to 1024; -1 with one line on stderr. */
int rc_io_threads(const char *text, int *threads);

/* ------------------------------------------------------------ exact numbers */

/* The shortest %g text that reads back to exactly v (at most 17 digits): 64e-06, not
 * 6.3999999999999997e-05. Returns buf, which holds RC_NUM_SIZE bytes. The one
 * formatter of numbers that must read back exactly: parameter files, the CSV tables
 * of doe and sensitivity shards, JSON. */
#define RC_NUM_SIZE 32
const char *rc_num(char *buf, double v);
/* rc_num(v) appended to b. */
void rc_buf_num(rc_buf *b, double v);
/* Whether all n values are finite: a command checks its numbers before it prints
 * any, and refuses (exit 1) rather than print inf or nan. */
int rc_io_all_finite(const double *x, size_t n);

/* ---------------------------------------------------------------- JSON text */

/* A JSON string literal. */
void rc_json_str(rc_buf *b, const char *s);
/* A JSON number (rc_num: reads back exactly); null when not finite. */
void rc_json_num(rc_buf *b, double x);
/* `, "key": number` (rc_json_num), the next member of an object. */
void rc_json_member_num(rc_buf *b, const char *key, double x);
/* `"key": `, a member's name: the caller writes the separator before it. */
void rc_json_key(rc_buf *b, const char *key);
/* `[x, y, ...]` of n numbers (rc_json_num). */
void rc_json_array(rc_buf *b, const double *v, size_t n);
/* `["a", "b"]`: the names whose bit is set in bits (bit k: names[k]). */
void rc_json_names(rc_buf *b, unsigned bits, const char *const *names, size_t n);

/* ------------------------------------------------------------ --output lists */

/* An --output list of the model's outputs (rc_output_names): "all", or names
 * separated by commas. A name given twice is refused. Prints `OPTION: ...` and
 * returns -1 when it is bad. */
int rc_io_outputs(const char *option, const char *text, rc_output *outs, size_t *n);
/* --shard K/N (1 <= K <= N <= 10^6): *shard = K - 1, *n_shards = N; -1 with one line
 * on stderr naming what is wrong (doe, sweep, sensitivity and their audits). */
int rc_io_shard(const char *text, size_t *shard, size_t *n_shards);

/* ---------------------------------------------------------------- CSV tables */

#define RC_CSV_MAX_COLS 256

/* A CSV file with a header line, read whole and cut in place: blank lines and
 * lines starting with '#' are skipped; the first such line that reads
 * "# ridecomfort doe ..." is kept as `settings`. Fields are split at commas,
 * trimmed of blanks and of one pair of double quotes. The field count of each row
 * is kept so that its reader can name a ragged row. */
typedef struct {
  char *text;                 /* the file, lines cut in place */
  char *copy;                 /* the fields, cut in place */
  const char *settings;       /* "ridecomfort doe ..." of the settings line, or NULL */
  size_t header_line;         /* 0 when the file has no header */
  const char *header_text;    /* the header line as read */
  size_t n_cols;              /* the header's fields */
  const char **name;          /* n_cols header fields */
  size_t n_rows;
  size_t *line;               /* file line of each row */
  const char **raw;           /* each row's text */
  size_t *n_fields;           /* each row's field count (may differ from n_cols) */
  const char **cell;          /* n_rows x n_cols, row-major; NULL past a short row */
  size_t last_line;           /* the file's last line */
} rc_csv;

/* Read path into t. Prints `FILE[:LINE]: message` and returns -1 (the file cannot be
 * read, more than RC_CSV_MAX_COLS columns, out of memory); 0 done, a file without
 * a header included (header_line 0). */
int rc_csv_read(const char *path, rc_csv *t);
void rc_csv_free(rc_csv *t);
/* The header column named `name`, or -1. */
int rc_csv_column(const rc_csv *t, const char *name);

#endif
