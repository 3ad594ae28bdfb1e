/* ridecomfort tui: the workbench's command line; plain `ridecomfort` on a terminal
 * comes here too. */
#include <config.h>

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "tui.h"

static const char usage_head[] =
    "Usage: ridecomfort tui [MODEL OPTION]... [--no-color]\n"
    "   or: ridecomfort        (on a terminal: the workbench on the shipped vehicle)\n"
    "Full-screen workbench: change the design and see, on every keystroke, the\n"
    "weighted seat and rail r.m.s., the PSDs and which of the 13 factors matter.\n"
    "The files and --set give the baseline; --level moves the starting design from it.\n\n";

static const char usage_tail[] =
    "\nWorkbench options:\n"
    "      --no-color         attributes only, no colour (so does NO_COLOR=1)\n"
    "      --keys             list the keys and what they do, and exit\n"
    "      --replay FILE      take the keys from a script instead of the keyboard\n"
    "                         (the key-to-redraw benchmark), then quit\n"
    "      --timing FILE      with --replay: each key's key-to-redraw time as CSV\n"
    "  -h, --help             show this help and exit\n\n"
    "Keys: press ? in the workbench. See WORKBENCH in ridecomfort(1).\n";

static int workbench_option(rc_tui_options *opt, bool *keys, int argc, char **argv, int *i)
{
  int bad = 0;
  const char *v;
  if (!strcmp(argv[*i], "--no-color")) {
    opt->no_color = true;
    return 1;
  }
  if (!strcmp(argv[*i], "--keys")) {
    *keys = true;
    return 1;
  }
  if ((v = rc_cli_value("--replay", argc, argv, i, &bad))) {
    opt->replay = v;
    return 1;
  }
  if (!bad && (v = rc_cli_value("--timing", argc, argv, i, &bad))) {
    opt->timing = v;
    return 1;
  }
  return bad ? -1 : 0;
}

typedef struct {
  rc_tui_options *opt;
  bool *keys;
} tui_args;

static int take_tui_option(void *ctx, int argc, char **argv, int *i)
{
  tui_args *a = ctx;
  return workbench_option(a->opt, a->keys, argc, argv, i);
}

int rc_cmd_tui(int argc, char **argv)
{
  rc_cli_model m;
  rc_tui_options opt = {0};
  bool keys = false;
  rc_cli_model_init(&m);
  tui_args a = {&opt, &keys};
  const char *const help[] = {usage_head, rc_cli_model_help, usage_tail, NULL};
  const int status = rc_cli_parse_model(argc, argv, help, NULL, &m, take_tui_option, &a);
  if (status != RC_CLI_CONTINUE)
    return status;
  if (keys) {
    rc_tui_print_keys(stdout);
    return RC_EXIT_OK;
  }
  if (opt.timing && !opt.replay) {
    rc_error("tui: --timing needs --replay");
    return RC_EXIT_USAGE;
  }
  if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO)) {
    rc_error("tui: the workbench needs a terminal on stdin and stdout; "
             "'ridecomfort eval' computes without one");
    return RC_EXIT_USAGE;
  }
  rc_conditions plain;
  rc_conditions_default(&plain);
  opt.cond_given = plain.speed_kmh != m.cond.speed_kmh || plain.gd0 != m.cond.gd0 ||
                   plain.waviness != m.cond.waviness || plain.weighting != m.cond.weighting ||
                   plain.f1 != m.cond.f1 || plain.f2 != m.cond.f2 ||
                   plain.coherence_model != m.cond.coherence_model ||
                   plain.coherence != m.cond.coherence;
  opt.limits = m.limits;
  opt.name = m.name;
  for (size_t i = 0; i < m.n_files && i < sizeof opt.files / sizeof opt.files[0]; ++i)
    opt.files[opt.n_files++] = m.files[i];
  return rc_tui_run(&m.base, &m.params, &m.cond, m.range, &opt);
}
