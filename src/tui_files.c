/* File names in the workbench's prompts: ~ expansion, Tab completion, and which
 * files are the shipped ones that a save must not offer to overwrite. Reads
 * directories, no curses. */
#include <config.h>

#include <dirent.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "tui.h"

void rc_tui_expand_tilde(char *path, size_t size)
{
  const char *home = getenv("HOME");
  if (path[0] != '~' || (path[1] && path[1] != '/') || !home || !home[0])
    return;
  char tmp[4096];
  snprintf(tmp, sizeof tmp, "%s%s", home, path + 1);
  snprintf(path, size, "%s", tmp);
}

static int by_name(const void *x, const void *y)
{
  return strcmp(*(char *const *)x, *(char *const *)y);
}

/* Names in dir that start with prefix, sorted; hidden ones only for a prefix that
 * starts with a dot. malloc'd array of malloc'd names, *n of them. */
static char **matching_names(const char *dir, const char *prefix, size_t *n)
{
  *n = 0;
  DIR *d = opendir(dir[0] ? dir : ".");
  if (!d)
    return NULL;
  size_t cap = 16;
  char **names = malloc(cap * sizeof *names);
  const size_t plen = strlen(prefix);
  for (struct dirent *e; names && (e = readdir(d));) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") ||
        (e->d_name[0] == '.' && prefix[0] != '.') || strncmp(e->d_name, prefix, plen))
      continue;
    if (*n == cap) {
      char **grown = realloc(names, (cap *= 2) * sizeof *grown);
      if (!grown)
        break;
      names = grown;
    }
    if ((names[*n] = strdup(e->d_name)))
      ++*n;
  }
  closedir(d);
  if (names)
    qsort(names, *n, sizeof *names, by_name);
  return names;
}

size_t rc_tui_complete_word(const char *const *names, size_t n, const char *prefix, char *common,
                            size_t common_size, char *matches, size_t matches_size)
{
  const size_t plen = strlen(prefix);
  const char *first = NULL;
  size_t n_match = 0, len = 0, used = 0;
  if (matches_size)
    matches[0] = '\0';
  for (size_t i = 0; i < n; ++i) {
    if (strncmp(names[i], prefix, plen))
      continue;
    if (!first) {
      first = names[i];
      len = strlen(first);
    }
    size_t k = 0;   /* the longest common start of the names so far */
    while (k < len && names[i][k] == first[k])
      ++k;
    len = k;
    if (used + 1 < matches_size)
      used += (size_t)snprintf(matches + used, matches_size - used, "%s%s", n_match ? "  " : "",
                               names[i]);
    ++n_match;
  }
  if (n_match == 1 && matches_size)
    matches[0] = '\0';
  if (first)
    snprintf(common, common_size, "%.*s", (int)len, first);
  return n_match;
}

size_t rc_tui_complete_path(char *path, size_t size, char *matches, size_t matches_size)
{
  if (matches_size)
    matches[0] = '\0';
  rc_tui_expand_tilde(path, size);
  const char *slash = strrchr(path, '/');
  char dir[1024], prefix[1024];
  const size_t dlen = slash ? (size_t)(slash - path) + 1 : 0;
  snprintf(dir, sizeof dir, "%.*s", (int)dlen, path);
  snprintf(prefix, sizeof prefix, "%s", path + dlen);
  size_t n;
  char **names = matching_names(dir, prefix, &n);
  if (!names)
    return 0;
  char common[1024];
  if (rc_tui_complete_word((const char *const *)names, n, prefix, common, sizeof common, matches,
                           matches_size)) {
    char full[4096];
    snprintf(full, sizeof full, "%s%s", dir, common);
    struct stat sb;   /* a / after a lone directory */
    if (n == 1 && stat(full, &sb) == 0 && S_ISDIR(sb.st_mode))
      strncat(full, "/", sizeof full - strlen(full) - 1);
    if (strlen(full) < size)
      memcpy(path, full, strlen(full) + 1);
  }
  for (size_t i = 0; i < n; ++i)
    free(names[i]);
  free(names);
  return n;
}

/* A file of the shipped vehicles (share/vehicles, installed or in the source tree):
 * a save never offers to overwrite one. */
bool rc_tui_shipped_file(const char *path)
{
  char real[PATH_MAX], shipped[PATH_MAX];
  if (!path[0])
    return true;   /* the built-in vehicle */
  if (strstr(path, "share/vehicles/"))
    return true;
  if (!realpath(path, real) || !realpath(RC_PKGDATADIR "/vehicles", shipped))
    return false;
  const size_t n = strlen(shipped);
  return !strncmp(real, shipped, n) && real[n] == '/';
}
