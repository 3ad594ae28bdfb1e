/* The design's files across sessions: open and save, the recovery file a hang-up
 * leaves (offered at the next start), and a saved scenario reopened as saved. */
#include <config.h>

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli_io.h"
#include "tui_app.h"

/* A parameter file on top of the shipped vehicle, as `-p` reads it, with the
 * conditions the workbench wrote into it when there are any. */
static bool load_file(app *a, const char *path, rc_tui_point *out)
{
  size_t length;
  char *text = rc_read_file(path, &length);
  if (!text) {
    rc_tui_tell(a, true, "%s: %s", path, rc_io_strerror(errno));
    return false;
  }
  rc_tui_point p = {.cond = a->st.now.cond};
  rc_params_default(&p.params);
  rc_limits_default(&p.limits);   /* as -p reads it: what the file does not state is default */
  rc_parse_error err;
  const rc_status s = rc_params_parse_named(text, length, &p.params, &p.limits, p.name, &err);
  if (s != RC_OK) {
    rc_tui_tell(a, true, "%s:%zu: %s%s%s", path, err.line, err.name, err.name[0] ? ": " : "",
         rc_strerror(s));
    free(text);
    return false;
  }
  rc_tui_file_conditions(text, &p.cond);
  free(text);
  *out = p;
  return true;
}

static const char *state_dir(char *buf, size_t size)
{
  const char *xdg = getenv("XDG_STATE_HOME");
  const char *home = getenv("HOME");
  if (xdg && xdg[0] == '/')
    snprintf(buf, size, "%s/ridecomfort", xdg);
  else if (home && home[0])
    snprintf(buf, size, "%s/.local/state/ridecomfort", home);
  else
    return NULL;
  return buf;
}

/* One recovery file a session (its pid and start time in the name), so that two
 * sessions hung up together keep both. */
static const char *recovery_path(const app *a, char *buf, size_t size)
{
  char dir[1024];
  if (!state_dir(dir, sizeof dir))
    return NULL;
  snprintf(buf, size, "%s/recovery-%ld-%ld.params", dir, (long)a->started, (long)getpid());
  return buf;
}

/* Unsaved changes, kept when the session ends by a signal (SSH hang-up). */
bool rc_tui_write_recovery(app *a, char *path, size_t size)
{
  char dir[1024];
  if (!rc_tui_unsaved(&a->st) || !state_dir(dir, sizeof dir) || !recovery_path(a, path, size))
    return false;
  rc_io_mkdir_p(dir, 0700);   /* a failure shows as the write's */
  char origin[1100];
  snprintf(origin, sizeof origin, "%s (unsaved, recovered)", a->file[0] ? a->file : "the shipped SUV");
  char *text = rc_tui_scenario_text(&a->st, origin);
  const bool ok = text && rc_write_atomic(path, text, strlen(text)) == 0;
  free(text);
  return ok;
}

static int by_name(const void *x, const void *y)
{
  return strcmp(*(char *const *)x, *(char *const *)y);
}

/* Offer one recovery file: y restores it (u undoes), n discards it, Esc keeps it. */
static void offer_one(app *a, const char *path, size_t i, size_t n)
{
  struct stat sb;
  if (stat(path, &sb) != 0)
    return;
  char when[64], q[400], which[32] = "";
  strftime(when, sizeof when, "%Y-%m-%d %H:%M", localtime(&sb.st_mtime));
  if (n > 1)
    snprintf(which, sizeof which, " (%zu of %zu)", i + 1, n);
  snprintf(q, sizeof q, "Unsaved changes%s from a session ended %s: restore? y/n, Esc later ",
           which, when);
  /* only an answer answers: a stray key must not discard the work */
  const int k = rc_tui_ask(a, q, "yn");
  if (k == 'y') {
    rc_tui_point p;
    if (load_file(a, path, &p) && rc_tui_replace(&a->st, &p, a->message, sizeof a->message) == RC_OK) {
      unlink(path);
      rc_tui_tell(a, false, "restored the unsaved changes (u undoes); they are not saved yet");
    }
  } else if (k == 'n') {
    unlink(path);
    rc_tui_tell(a, false, "discarded the recovery file");
  } else {
    rc_tui_tell(a, false, "recovery file kept: %s", path);
  }
  rc_tui_log_message(a);
}

/* Every session's recovery file, oldest name first (the old single file too). */
void rc_tui_offer_recovery(app *a)
{
  char dir[1024];
  if (!state_dir(dir, sizeof dir))
    return;
  DIR *d = opendir(dir);
  if (!d)
    return;
  char *paths[64];
  size_t n = 0;
  for (struct dirent *e; n < 64 && (e = readdir(d));) {
    const size_t len = strlen(e->d_name);
    if (strncmp(e->d_name, "recovery", 8) || len < 15 || strcmp(e->d_name + len - 7, ".params"))
      continue;
    char path[1400];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if ((paths[n] = strdup(path)))
      ++n;
  }
  closedir(d);
  qsort(paths, n, sizeof paths[0], by_name);
  for (size_t i = 0; i < n; ++i) {
    if (!a->quit_signal)
      offer_one(a, paths[i], i, n);
    free(paths[i]);
  }
}

/* `tui -p FILE` on a file the workbench saved: its conditions (unless the command
 * line gave some), its baseline, view and selected row, as they were. */
void rc_tui_reopen_scenario(app *a)
{
  size_t length;
  char *text = rc_read_file(a->file, &length);
  if (!text)
    return;   /* the command line read it already; nothing more to take */
  rc_conditions c = a->st.now.cond;
  if (!a->opt->cond_given && rc_tui_file_conditions(text, &c))
    a->st.now.cond = a->st.base.cond = c;
  if (rc_tui_file_scenario(text, &a->st) && !rc_tui_point_same(&a->st.base, &a->st.now))
    snprintf(a->base_label, sizeof a->base_label, "as saved in %s", rc_tui_base_name(a->file));
  free(text);
}

static bool save_to(app *a, const char *path)
{
  char *text = rc_tui_scenario_text(&a->st, a->file[0] ? a->file : "the shipped SUV");
  if (!text) {
    rc_tui_tell(a, true, "%s: out of memory; not saved", path);
    return false;
  }
  const int e = rc_write_atomic(path, text, strlen(text));
  free(text);
  if (e) {
    rc_tui_tell(a, true, "%s: %s; not saved", path, strerror(e));
    return false;
  }
  a->st.saved = a->st.now;
  snprintf(a->file, sizeof a->file, "%s", path);
  snprintf(a->written, sizeof a->written, "%s", path);
  char opts[256];
  rc_tui_fmt_options(&a->st.now.cond, opts, sizeof opts);
  rc_tui_tell(a, false, "saved %s: ridecomfort eval -p %s %s", path, path, opts);
  return true;
}

bool rc_tui_save(app *a)
{
  char path[1024];
  /* never offer to overwrite a shipped vehicle: a new file in the current directory */
  const char *initial = rc_tui_shipped_file(a->file) ? "design.params" : a->file;
  if (!rc_tui_prompt_file(a, "save parameters to: ", initial, path, sizeof path) || !path[0]) {
    rc_tui_tell(a, false, "not saved");
    return false;
  }
  rc_tui_expand_tilde(path, sizeof path);
  struct stat sb;
  if (strcmp(path, a->written) && stat(path, &sb) == 0) {
    char q[1200];
    snprintf(q, sizeof q, "%s exists: overwrite? (y/n) ", path);
    const int k = rc_tui_ask(a, q, "yn");
    if (k != 'y') {
      rc_tui_tell(a, false, "not saved");
      return false;
    }
  }
  return save_to(a, path);
}

next_step rc_tui_act_save(app *a)
{
  rc_tui_save(a);
  return NEXT_REDRAW;
}

next_step rc_tui_act_open(app *a)
{
  char path[1024];
  if (rc_tui_unsaved(&a->st)) {
    const int k = rc_tui_ask(a, "Unsaved changes: open another file over them? (u undoes it) y/n ", "yn");
    if (k != 'y') {
      rc_tui_tell(a, false, "nothing opened");
      return NEXT_REDRAW;
    }
  }
  if (!rc_tui_prompt_file(a, "open parameter file: ", "", path, sizeof path) || !path[0])
    return NEXT_REDRAW;
  rc_tui_expand_tilde(path, sizeof path);
  rc_tui_point p;
  if (!load_file(a, path, &p))
    return NEXT_REDRAW;
  if (rc_tui_replace(&a->st, &p, a->message, sizeof a->message) != RC_OK) {
    a->message_error = true;
    return NEXT_REDRAW;
  }
  a->st.saved = p;
  snprintf(a->file, sizeof a->file, "%s", path);
  rc_tui_tell(a, false, "opened %s against the same baseline (b makes it the baseline, u undoes)", path);
  return NEXT_RECOMPUTE;
}
