/* The command line's I/O layer (cli_io.h): files in and out, directories, the
 * clock, exact numbers, JSON text and CSV tables, each written once. */
#include <config.h>

#include <errno.h>
#include <dirent.h>
#include <fcntl.h>
#include <ftw.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "cli_io.h"

/* -------------------------------------------------- messages and exit codes */

const char *const rc_program_name = "ridecomfort";

void rc_error(const char *fmt, ...)
{
  va_list ap;
  fprintf(stderr, "%s: ", rc_program_name);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
}

/* ------------------------------------------------------------- input files */

const char *rc_io_strerror(int e)
{
  if (e == RC_IO_ENOTREG)
    return "not a regular file";
  if (e == RC_IO_ETOOBIG)
    return "larger than " RC_IO_MAX_INPUT_TEXT ", the most an input file may hold";
  return strerror(e);
}

/* /dev/null, the empty file every shell knows ('-p /dev/null': the defaults). */
static int is_dev_null(const struct stat *st)
{
  struct stat null;
  return S_ISCHR(st->st_mode) && stat("/dev/null", &null) == 0 && S_ISCHR(null.st_mode) &&
         st->st_rdev == null.st_rdev;
}

/* The open file must be a regular file of at most RC_IO_MAX_INPUT bytes (or
 * /dev/null). */
static int check_input(int fd)
{
  struct stat st;
  if (fstat(fd, &st) != 0)
    return errno;
  if (S_ISDIR(st.st_mode))
    return EISDIR;
  if (!S_ISREG(st.st_mode) && !is_dev_null(&st))
    return RC_IO_ENOTREG;
  return st.st_size > RC_IO_MAX_INPUT ? RC_IO_ETOOBIG : 0;
}

char *rc_read_file(const char *path, size_t *length)
{
  /* O_NONBLOCK: a FIFO without a writer is refused, not waited on */
  const int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    return NULL;
  int e = check_input(fd);
  FILE *f = e ? NULL : fdopen(fd, "rb");
  if (!f) {
    e = e ? e : errno;
    close(fd);
    errno = e;
    return NULL;
  }
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  while (buf) {
    n += fread(buf + n, 1, cap - n - 1, f);
    if (ferror(f) || n > RC_IO_MAX_INPUT) {   /* it grew while read */
      e = ferror(f) ? (errno ? errno : EIO) : RC_IO_ETOOBIG;
      free(buf);
      fclose(f);
      errno = e;
      return NULL;
    }
    if (feof(f))
      break;
    char *grown = realloc(buf, cap *= 2);
    if (!grown)
      free(buf);
    buf = grown;
  }
  fclose(f);
  if (!buf) {
    errno = ENOMEM;
    return NULL;
  }
  buf[n] = '\0';
  *length = n;
  return buf;
}

int rc_io_check_text(const char *path, const char *text, size_t length)
{
  const size_t nul = strlen(text);
  if (nul == length)
    return 0;
  size_t line = 1;   /* a NUL would cut the text short without a word */
  for (size_t i = 0; i < nul; ++i)
    line += text[i] == '\n';
  rc_error("%s:%zu: a NUL byte: not a text file", path, line);
  return -1;
}

int rc_io_number(const char *text, double *value)
{
  /* decimal only: rc_parse_double refuses what strtod would read as hexadecimal */
  return rc_parse_double(text, value);
}

/* ------------------------------------------------------------------ writers */

/* A device or a FIFO (/dev/null, /dev/stdout, a pipe) cannot be replaced by a
 * rename: write it directly. */
static int write_in_place(const char *path, const char *text, size_t length)
{
  FILE *f = fopen(path, "wb");
  if (!f)
    return errno;
  int e = fwrite(text, 1, length, f) != length ? (errno ? errno : EIO) : 0;
  if (fclose(f) != 0 && !e)
    e = errno;
  return e;
}

int rc_write_atomic(const char *path, const char *text, size_t length)
{
  struct stat st;
  /* lstat: a symbolic link is replaced by the file, never followed to its target */
  if (lstat(path, &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
    return S_ISDIR(st.st_mode) ? EISDIR : write_in_place(path, text, length);
  const size_t n = strlen(path);
  char *tmp = malloc(n + 16);
  if (!tmp)
    return ENOMEM;
  /* same directory, so rename() is atomic */
  snprintf(tmp, n + 16, "%s.tmpXXXXXX", path);
  const int fd = mkstemp(tmp);
  if (fd < 0) {
    const int e = errno;
    free(tmp);
    return e;
  }
  const mode_t mask = umask(0);   /* mkstemp makes 0600; give the file the usual mode */
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  FILE *f = fdopen(fd, "wb");
  int e = !f || fwrite(text, 1, length, f) != length ? (errno ? errno : EIO) : 0;
  if ((f ? fclose(f) : close(fd)) != 0 && !e)
    e = errno;
  if (!e && rename(tmp, path) != 0)
    e = errno;
  if (e)
    unlink(tmp);
  free(tmp);
  return e;
}

int rc_write_file_atomic(const char *path, const char *text, size_t length)
{
  if (!strcmp(path, "-"))
    return fwrite(text, 1, length, stdout) == length && fflush(stdout) == 0 ? 0 : -1;
  const int e = rc_write_atomic(path, text, length);
  if (e)
    rc_error("%s: %s", path, rc_io_strerror(e));
  return e ? -1 : 0;
}

int rc_io_emit(const rc_buf *b, const char *path)
{
  if (b->failed) {
    if (path && strcmp(path, "-"))
      rc_error("%s: out of memory", path);
    else
      rc_error("out of memory");
    return -1;
  }
  return rc_write_file_atomic(path ? path : "-", b->data ? b->data : "", b->length);
}

void rc_io_join(char *out, size_t size, const char *dir, const char *name)
{
  size_t n = strlen(dir);
  snprintf(out, size, "%s%s%s", dir, n && dir[n - 1] == '/' ? "" : "/", name);
}

int rc_io_emit_in(const char *dir, const char *file, const rc_buf *b)
{
  size_t n = strlen(dir) + strlen(file) + 2;
  char *path = malloc(n);
  if (!path) {
    rc_error("out of memory");
    return -1;
  }
  snprintf(path, n, "%s/%s", dir, file);
  int rc = rc_io_emit(b, path);
  free(path);
  return rc;
}

/* ---------------------------------------------------------- directories */

static int mkdir_one(const char *path, mode_t mode)
{
  struct stat st;
  if (mkdir(path, mode) == 0)
    return 0;
  if (errno == EEXIST)
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode) ? 0 : EEXIST;
  return errno;
}

int rc_io_mkdir_p(const char *dir, unsigned mode)
{
  char *path = strdup(dir);
  if (!path)
    return ENOMEM;
  int e = 0;
  for (char *p = path + 1; *p && !e; ++p)
    if (*p == '/' && p[-1] != '/') {
      *p = '\0';
      e = mkdir_one(path, 0777);
      *p = '/';
    }
  if (!e)
    e = mkdir_one(path, (mode_t)mode);
  free(path);
  return e;
}

/* rm -r of a directory this program made or was told to replace: no symbolic link
 * is followed. */
static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
  (void)st;
  (void)ftw;
  return flag == FTW_DP ? rmdir(path) : unlink(path);
}

static int remove_tree(const char *path)
{
  return nftw(path, remove_entry, 16, FTW_DEPTH | FTW_PHYS);
}

/* 1 when dir is a directory with no entries, 0 when it has some, -1 (errno) when it
 * cannot be read. */
static int dir_is_empty(const char *dir)
{
  DIR *d = opendir(dir);
  if (!d)
    return -1;
  int empty = 1;
  for (struct dirent *de; empty && (de = readdir(d));)
    empty = !strcmp(de->d_name, ".") || !strcmp(de->d_name, "..");
  closedir(d);
  return empty;
}

/* DIR as it stands: absent, or a directory empty or (under force) not. */
static int outdir_check(const char *who, const char *dir, int force)
{
  struct stat st;
  if (lstat(dir, &st) != 0) {
    if (errno == ENOENT)
      return RC_EXIT_OK;
    if (errno == ENOTDIR) {   /* bad input, not a failure of the machine */
      rc_error("%s: %s: a parent exists and is not a directory", who, dir);
      return RC_EXIT_USAGE;
    }
    rc_error("%s: %s: %s", who, dir, strerror(errno));
    return RC_EXIT_FAILURE;
  }
  if (!S_ISDIR(st.st_mode)) {
    rc_error("%s: %s: exists and is not a directory", who, dir);
    return RC_EXIT_USAGE;
  }
  const int empty = dir_is_empty(dir);
  if (empty < 0) {
    rc_error("%s: %s: %s", who, dir, strerror(errno));
    return RC_EXIT_FAILURE;
  }
  if (!empty && !force) {
    rc_error("%s: '%s' is not empty; --force replaces it", who, dir);
    return RC_EXIT_USAGE;
  }
  return RC_EXIT_OK;
}

/* The parent of dir and dir's last component, split at the last '/'. */
static void split_path(const char *dir, char *parent, size_t size, const char **base)
{
  const char *slash = strrchr(dir, '/');
  *base = slash ? slash + 1 : dir;
  if (!slash)
    snprintf(parent, size, ".");
  else if (slash == dir)
    snprintf(parent, size, "/");
  else
    snprintf(parent, size, "%.*s", (int)(slash - dir), dir);
}

int rc_io_outdir_open(rc_io_outdir *o, const char *who, const char *dir, int force)
{
  memset(o, 0, sizeof *o);
  o->force = force;
  o->dir = strdup(dir);
  size_t n = o->dir ? strlen(o->dir) : 0;
  while (n > 1 && o->dir[n - 1] == '/')
    o->dir[--n] = '\0';
  if (!o->dir || !n) {
    rc_error("%s: %s", who, o->dir ? "an empty directory name" : "out of memory");
    return o->dir ? RC_EXIT_USAGE : RC_EXIT_FAILURE;
  }
  int rc = outdir_check(who, o->dir, force);
  if (rc != RC_EXIT_OK)
    return rc;
  char parent[4096];
  const char *base;
  split_path(o->dir, parent, sizeof parent, &base);
  const int e = rc_io_mkdir_p(parent, 0777);
  if (e) {
    rc_error("%s: %s: %s", who, parent, e == EEXIST ? "exists and is not a directory" : strerror(e));
    return e == EEXIST ? RC_EXIT_USAGE : RC_EXIT_FAILURE;
  }
  size_t size = strlen(parent) + strlen(base) + 16;
  o->tmp = malloc(size);
  if (o->tmp)
    snprintf(o->tmp, size, "%s/.%s.tmpXXXXXX", parent, base);
  if (!o->tmp || !mkdtemp(o->tmp)) {
    rc_error("%s: %s: %s", who, parent, o->tmp ? strerror(errno) : "out of memory");
    free(o->tmp);
    o->tmp = NULL;
    return RC_EXIT_FAILURE;
  }
  const mode_t mask = umask(0);   /* mkdtemp makes 0700: give it mkdir's mode */
  umask(mask);
  chmod(o->tmp, 0777 & ~mask);
  return RC_EXIT_OK;
}

/* Move DIR aside (force) or out of the way (an empty directory) for the rename. */
static int outdir_clear(rc_io_outdir *o, const char *who, char *old, size_t size)
{
  old[0] = '\0';
  struct stat st;
  if (lstat(o->dir, &st) != 0)
    return errno == ENOENT ? 0 : -1;
  if (!S_ISDIR(st.st_mode) || (!o->force && dir_is_empty(o->dir) != 1)) {
    rc_error("%s: %s: written meanwhile by another run; not replaced", who, o->dir);
    errno = 0;
    return -1;
  }
  if (!o->force)
    return rmdir(o->dir);
  snprintf(old, size, "%s.old", o->tmp);
  return rename(o->dir, old);
}

int rc_io_outdir_commit(rc_io_outdir *o, const char *who)
{
  char parent[4096], old[4200];
  const char *base;
  split_path(o->dir, parent, sizeof parent, &base);
  /* one commit at a time in the parent: two runs replacing DIR together cannot
   * interleave their renames */
  const int lock = open(parent, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock >= 0)
    flock(lock, LOCK_EX);
  int failed = outdir_clear(o, who, old, sizeof old);
  if (failed && errno)
    rc_error("%s: %s: %s", who, o->dir, strerror(errno));
  if (!failed && rename(o->tmp, o->dir) != 0) {
    rc_error("%s: %s: %s", who, o->dir, strerror(errno));
    failed = 1;
    if (old[0])
      rename(old, o->dir);   /* put the old one back */
  }
  if (lock >= 0)
    close(lock);
  if (!failed && old[0])
    remove_tree(old);
  if (!failed) {
    free(o->tmp);
    o->tmp = NULL;
  }
  return failed ? RC_EXIT_FAILURE : RC_EXIT_OK;
}

void rc_io_outdir_close(rc_io_outdir *o)
{
  if (o->tmp)
    remove_tree(o->tmp);
  free(o->tmp);
  free(o->dir);
  memset(o, 0, sizeof *o);
}

/* --------------------------------------------------------------- the clock */

double rc_io_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

void rc_io_progress_begin(rc_io_progress *p, const char *what, const char *unit)
{
  *p = (rc_io_progress){.what = what, .unit = unit, .start = rc_io_now(),
                        .tty = isatty(STDERR_FILENO)};
}

void rc_io_progress_fn(void *ctx, size_t done, size_t total)
{
  rc_io_progress *p = ctx;
  const double t = rc_io_now(), elapsed = t - p->start;
  if (!p->tty || elapsed < 1 || (t - p->last < 0.2 && done < total))
    return;
  p->last = t;
  const double rate = done / elapsed;
  fprintf(stderr, "\r%s: %zu/%zu %s, %.0f s left   ", p->what, done, total, p->unit,
          rate > 0 ? (total - done) / rate : 0);
  p->shown = 1;
}

void rc_io_progress_end(rc_io_progress *p)
{
  if (p->shown)
    fputc('\n', stderr);
  p->shown = 0;
}

int rc_io_threads(const char *text, int *threads)
{
  char *end;
  errno = 0;
  const long n = strtol(text, &end, 10);
  if (!(*text >= '0' && *text <= '9') || *end || errno || n < 1 || n > 1024) {
    rc_error("--threads: '%s' must be a whole number from 1 to 1024", text);
    return -1;
  }
  *threads = (int)n;
  return 0;
}

/* ------------------------------------------------------------ exact numbers */

const char *rc_num(char *buf, double v)
{
  for (int digits = 15; digits <= 17; ++digits) {
    snprintf(buf, RC_NUM_SIZE, "%.*g", digits, v);
    if (strtod(buf, NULL) == v)
      break;
  }
  return buf;
}

void rc_buf_num(rc_buf *b, double v)
{
  char num[RC_NUM_SIZE];
  rc_buf_printf(b, "%s", rc_num(num, v));
}

int rc_io_all_finite(const double *x, size_t n)
{
  for (size_t i = 0; i < n; ++i)
    if (!isfinite(x[i]))
      return 0;
  return 1;
}

/* ---------------------------------------------------------------- JSON text */

void rc_json_str(rc_buf *b, const char *s)
{
  rc_buf_printf(b, "\"");
  for (; *s; ++s) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      rc_buf_printf(b, "\\%c", c);
    else if (c < 0x20)
      rc_buf_printf(b, "\\u%04x", c);
    else
      rc_buf_printf(b, "%c", c);
  }
  rc_buf_printf(b, "\"");
}

void rc_json_num(rc_buf *b, double x)
{
  if (isfinite(x))
    rc_buf_num(b, x);
  else
    rc_buf_printf(b, "null");
}

void rc_json_member_num(rc_buf *b, const char *key, double x)
{
  rc_buf_printf(b, ", \"%s\": ", key);
  rc_json_num(b, x);
}

void rc_json_key(rc_buf *b, const char *key)
{
  rc_json_str(b, key);
  rc_buf_puts(b, ": ");
}

void rc_json_array(rc_buf *b, const double *v, size_t n)
{
  rc_buf_puts(b, "[");
  for (size_t k = 0; k < n; ++k) {
    rc_buf_puts(b, k ? ", " : "");
    rc_json_num(b, v[k]);
  }
  rc_buf_puts(b, "]");
}

void rc_json_names(rc_buf *b, unsigned bits, const char *const *names, size_t n)
{
  const char *sep = "";
  rc_buf_puts(b, "[");
  for (size_t k = 0; k < n; ++k)
    if (bits & (1u << k)) {
      rc_buf_puts(b, sep);
      rc_json_str(b, names[k]);
      sep = ", ";
    }
  rc_buf_puts(b, "]");
}

/* -------------------------------------------------------------- --shard K/N */

/* A whole number of at most 9 digits in [p, end), nothing else. */
static int parse_count(const char *p, const char *end, unsigned long *x)
{
  if (p == end || end - p > 9)
    return -1;
  *x = 0;
  for (; p < end; ++p) {
    if (*p < '0' || *p > '9')
      return -1;
    *x = 10 * *x + (unsigned long)(*p - '0');
  }
  return 0;
}

int rc_io_shard(const char *text, size_t *shard, size_t *n_shards)
{
  const char *slash = strchr(text, '/');
  unsigned long k, n;
  if (!slash || parse_count(text, slash, &k) ||
      parse_count(slash + 1, slash + strlen(slash), &n)) {
    rc_error("--shard: '%s' is not K/N, two whole numbers", text);
    return -1;
  }
  if (n < 1 || n > 1000000) {
    rc_error("--shard: '%s': N must be from 1 to 1000000", text);
    return -1;
  }
  if (k < 1 || k > n) {
    rc_error("--shard: '%s': K must be from 1 to N (%lu)", text, n);
    return -1;
  }
  *shard = k - 1;
  *n_shards = n;
  return 0;
}

/* ------------------------------------------------------------ --output lists */

/* "seat rail ... mount_4", from the output table. */
static const char *output_list(void)
{
  static char list[RC_N_OUTPUTS * 16];
  size_t len = 0;
  for (int o = 0; o < RC_N_OUTPUTS && len < sizeof list; ++o)
    len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", o ? " " : "",
                            rc_output_names[o]);
  return list;
}

int rc_io_outputs(const char *option, const char *text, rc_output *outs, size_t *n)
{
  *n = 0;
  if (!strcmp(text, "all")) {
    for (int o = 0; o < RC_N_OUTPUTS; ++o)
      outs[(*n)++] = (rc_output)o;
    return 0;
  }
  for (const char *p = text; *p;) {
    size_t len = strcspn(p, ",");
    char name[32];
    int o = -1;
    if (len < sizeof name) {
      memcpy(name, p, len);
      name[len] = '\0';
      o = rc_output_lookup(name);
    }
    if (o < 0) {
      rc_error("%s: '%.*s' is not an output (%s)", option, (int)len, p, output_list());
      return -1;
    }
    for (size_t k = 0; k < *n; ++k)
      if (outs[k] == (rc_output)o) {
        rc_error("%s: '%s' given twice", option, name);
        return -1;
      }
    outs[(*n)++] = (rc_output)o;
    p += len;
    if (*p == ',')
      ++p;
  }
  if (*n == 0) {
    rc_error("%s: no output given", option);
    return -1;
  }
  return 0;
}

/* ---------------------------------------------------------------- CSV tables */

void rc_csv_free(rc_csv *t)
{
  free(t->text);
  free(t->copy);
  free(t->name);
  free(t->line);
  free(t->raw);
  free(t->n_fields);
  free(t->cell);
  memset(t, 0, sizeof *t);
}

static char *trim(char *s)
{
  while (*s == ' ' || *s == '\t')
    ++s;
  size_t n = strlen(s);
  while (n && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
    s[--n] = '\0';
  if (n >= 2 && s[0] == '"' && s[n - 1] == '"') {
    s[n - 1] = '\0';
    ++s;
  }
  return s;
}

/* Split a line at commas in place; returns the field count (up to max stored). */
static size_t split_fields(char *line, const char **field, size_t max)
{
  size_t n = 0;
  for (char *p = line;;) {
    char *comma = strchr(p, ',');
    if (comma)
      *comma = '\0';
    if (n < max)
      field[n] = trim(p);
    ++n;
    if (!comma)
      break;
    p = comma + 1;
  }
  return n;
}

/* The header line: its fields become the column names. */
static int csv_header(const char *path, rc_csv *t, size_t lineno, const char *line,
                      const char **field, size_t nf)
{
  if (nf > RC_CSV_MAX_COLS) {
    rc_error("%s:%zu: more than %d columns", path, lineno, RC_CSV_MAX_COLS);
    return -1;
  }
  t->header_line = lineno;
  t->header_text = line;
  t->n_cols = nf;
  t->name = malloc(nf * sizeof *t->name);
  if (!t->name) {
    rc_error("%s: out of memory", path);
    return -1;
  }
  memcpy(t->name, field, nf * sizeof *field);
  return 0;
}

/* Room for one more row; the arrays grow by doubling. */
static int csv_grow(rc_csv *t, size_t *cap)
{
  if (t->n_rows < *cap)
    return 0;
  size_t n = *cap ? 2 * *cap : 1024;
  size_t *line = realloc(t->line, n * sizeof *line);
  if (line)
    t->line = line;
  const char **raw = realloc(t->raw, n * sizeof *raw);
  if (raw)
    t->raw = raw;
  size_t *nf = realloc(t->n_fields, n * sizeof *nf);
  if (nf)
    t->n_fields = nf;
  const char **cell = realloc(t->cell, n * t->n_cols * sizeof *cell);
  if (cell)
    t->cell = cell;
  if (!line || !raw || !nf || !cell)
    return -1;
  *cap = n;
  return 0;
}

/* Cut the text into lines and rows; `copy` holds the fields. */
static int csv_rows(const char *path, rc_csv *t)
{
  size_t cap = 0;
  const char *field[RC_CSV_MAX_COLS];
  size_t lineno = 0;
  char *c = t->copy;
  for (char *p = t->text; p && *p;) {
    char *nl = strchr(p, '\n');
    if (nl)
      *nl = '\0';
    ++lineno;
    char *line = p;
    p = nl ? nl + 1 : NULL;
    size_t n = strlen(line);
    if (n && line[n - 1] == '\r')
      line[--n] = '\0';
    char *s = line;
    while (*s == ' ' || *s == '\t')
      ++s;
    if (!*s)
      continue;
    if (*s == '#') {
      if (!t->settings && !strncmp(s, "# ridecomfort doe ", 18))
        t->settings = s + 2;
      continue;
    }
    memcpy(c, line, n + 1);
    size_t nf = split_fields(c, field, RC_CSV_MAX_COLS);
    c += n + 1;
    if (!t->n_cols) {
      if (csv_header(path, t, lineno, line, field, nf))
        return -1;
      continue;
    }
    if (csv_grow(t, &cap)) {
      rc_error("%s: out of memory", path);
      return -1;
    }
    size_t r = t->n_rows++;
    t->line[r] = lineno;
    t->raw[r] = line;
    t->n_fields[r] = nf;
    for (size_t k = 0; k < t->n_cols; ++k)
      t->cell[r * t->n_cols + k] = k < nf ? field[k] : NULL;
  }
  t->last_line = lineno;
  return 0;
}

int rc_csv_read(const char *path, rc_csv *t)
{
  memset(t, 0, sizeof *t);
  size_t length;
  t->text = rc_read_file(path, &length);
  if (!t->text) {
    rc_error("%s: %s", path, rc_io_strerror(errno));
    return -1;
  }
  if (rc_io_check_text(path, t->text, length))
    return -1;
  t->copy = malloc(length + 1);
  if (!t->copy) {
    rc_error("%s: out of memory", path);
    return -1;
  }
  return csv_rows(path, t);
}

int rc_csv_column(const rc_csv *t, const char *name)
{
  for (size_t c = 0; c < t->n_cols; ++c)
    if (!strcmp(t->name[c], name))
      return (int)c;
  return -1;
}
