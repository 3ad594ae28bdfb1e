/* ridecomfort plot: one figure of the model or of a DOE through gnuplot. The
 * figures themselves are in cli_figure.c and the files of each family
 * (cli_plot_freq.c, cli_plot_speed.c, cli_plot_doe.c, cli_plot_sens.c). */
#include <config.h>

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_figure_priv.h"
#include "gnuplot.h"

static const char plot_usage[] =
    "Usage: ridecomfort plot KIND -o FILE [MODEL OPTION]... [OPTION]...\n"
    "Draw a figure with gnuplot (Debian package " RC_GNUPLOT_PACKAGE "); the format comes\n"
    "from FILE's extension: .png, .svg or .pdf.\n\n";

/* The kinds, from the table. */
static void print_kinds(FILE *out)
{
  fputs("Kinds:\n", out);
  for (int k = 0; k < RC_FIG_N_KINDS; ++k)
    fprintf(out, strlen(rc_fig_kinds[k].name) > 10 ? "  %s\n             %s\n" : "  %-10s %s\n",
            rc_fig_kinds[k].name, rc_fig_kinds[k].summary);
  rc_plot_vary_kinds(out);   /* carpet and front, with options of their own */
  /* charts of the drive and profile commands' files (cli_plot_road.c) */
  fputs("  drive      a 'drive -o' time history: events, running r.m.s. (--table FILE)\n"
        "  profile    a 'profile -o' PSD against the ISO 8608 classes (--table FILE)\n", out);
  fputs("\n", out);
}

/* The kinds' names: "psd, transfer, ... and weighting" (last " and ", " or ", ", "),
 * those that draw a baseline only when baseline_only. */
static const char *kind_list(char *buf, size_t size, const char *last, int baseline_only)
{
  const char *names[RC_FIG_N_KINDS];
  size_t n = 0;
  for (int k = 0; k < RC_FIG_N_KINDS; ++k)
    if (!baseline_only || rc_fig_kinds[k].baseline)
      names[n++] = rc_fig_kinds[k].name;
  return rc_cli_list(buf, size, names, n, ", ", last);
}

/* --response's line: the responses from their table. */
static void print_response_help(FILE *out)
{
  char words[RC_N_RESPONSES + 4][40], text[1024];
  const char *w[RC_N_RESPONSES + 4];
  for (int j = 0; j < RC_N_RESPONSES; ++j) {
    snprintf(words[j], sizeof words[j], "%s%s%s", rc_response_names[j], j ? "" : " (default)",
             j + 1 < RC_N_RESPONSES ? "," : ";");
    w[j] = words[j];
  }
  static const char *const tail[] = {"with", "--table,", "a", "column"};
  for (size_t k = 0; k < 4; ++k)
    w[RC_N_RESPONSES + k] = tail[k];
  fputs(rc_cli_wrap(text, sizeof text, "      --response NAME    pareto, effects:", w,
                    RC_N_RESPONSES + 4, 25, 84), out);
}

/* After the kinds. */
static const char plot_options_help[] =
    "Options:\n"
    "  -o, --output FILE      the image to write (atomically)\n"
    "      --output NAME[,NAME...]\n"
    "                         psd: the PSD of any output 'psd --output' takes (a\n"
    "                         value not ending in .png, .svg or .pdf), up to\n"
    "                         4 of one unit, in its unit squared per Hz; only seat\n"
    "                         and rail are weighted, the others drawn unweighted\n"
    "      --size WxH         image size in pixels (PDF: 72 pixels an inch); default\n"
    "                         a size for each kind in PNG, and a report column,\n"
    "                         16 x 10 cm with 10 pt text, in PDF and SVG\n"
    "      --keep-script      also write FILE's name with .gp: the gnuplot script with\n"
    "                         its data, to restyle by hand\n"    "      --gnuplot-timeout S  stop gnuplot after S seconds (default 30;\n"
    "                         also RC_GNUPLOT_TIMEOUT)\n"
    "      --baseline         the vehicle options after it (-p, --set, --level) describe\n"
    "                         a second vehicle, drawn thin with open markers (psd,\n"
    "                         transfer, speed); its legend says what differs\n"
    "      --in-phase         transfer: drive all four wheels together\n"
    "      --long-names       pareto, effects, sensitivity, effects-map: each factor\n"
    "                         with its description (k_d seat stiffness)\n"
    "      --measure M        effects-map: effect (the 32-run main effect, default)\n"
    "                         or st (Sobol total-order index, N = 128 at each speed)\n"
    "      --breakdown        psd: shade the bands, mark the modes holding most of the\n"
    "                         seat's mean square, draw the cumulative r.m.s. of seat\n"
    "                         and rail on a right-hand axis\n"
    "      --bands F0:F1:...  psd (implies --breakdown), breakdown: band edges in Hz\n"
    "                         within --band (default 0.5:6:30, the last band running\n"
    "                         to the end of --band); breakdown takes --speed as a list\n"
    "                         (default 30,60,90)\n";

/* After the --response line. */
static const char plot_table_help[] =
    "      --table FILE.csv   pareto, effects: chart the analysis of a table that\n"
    "                         'ridecomfort analyze' reads, not a run of the model;\n"
    "                         --speed chooses the rows of a speed_kmh column\n"
    "                         (default 60 km/h, or the table's only speed)\n"
    "      --factors, --design, --generators, --order, --seed\n"
    "                         pareto, effects: the design, as for 'ridecomfort doe'\n"
    "                         (default: the paper's 2^(13-8))\n"
    "      --table FILE.csv   sensitivity: chart a 'ridecomfort sensitivity --format\n"
    "                         csv' file (Sobol) instead of computing; --response and\n"
    "                         --speed choose its rows\n"
    "      --speeds LO:HI     speed: the speed range in km/h (default 10:150)\n"
    "  -h, --help             show this help and exit\n\n"
    "Every figure names the vehicle (its parameter file's 'name =' entry, else the\n"
    "file's name, cut to %d characters with '...'), the speed, road, weighting and\n"
    "band, and carries a footer with the program version, the command line, a hash\n"
    "of the parameters and the date. Titles wrap to the figure's width; none is\n"
    "refused. plot drive and plot profile take them from the record their file holds.\n"
    "Curves differ in dash, width or marker as well as colour, so prints in grey\n"
    "keep them apart.\n\n"
    "Example: the paper's Figure 3a from its own Table 1:\n"
    "  ridecomfort plot pareto --table " RC_PKGDATADIR "/paper-table1.csv -o figure3a.png\n\n";

static int parse_speed_range(const char *v, double *lo, double *hi)
{
  const char *colon = strchr(v, ':');
  char a[64];
  if (!colon || (size_t)(colon - v) >= sizeof a) {
    rc_error("--speeds: '%s' is not LO:HI in km/h", v);
    return -1;
  }
  memcpy(a, v, (size_t)(colon - v));
  a[colon - v] = '\0';
  if (rc_cli_number("--speeds", a, lo) || rc_cli_number("--speeds", colon + 1, hi))
    return -1;
  if (!(*lo > 0 && *hi > *lo && *hi <= 1000)) {
    rc_error("--speeds: '%s' needs 0 < LO < HI <= 1000 km/h", v);
    return -1;
  }
  return 0;
}

/* argv[i] is `name`, alone or as "name=value". */
static int option_is(const char *arg, const char *name)
{
  size_t n = strlen(name);
  return !strncmp(arg, name, n) && (arg[n] == '\0' || arg[n] == '=');
}

/* What common_option consumed: note --speed and --range, and the first other model
 * option (a table's responses are computed already: they take none). */
static void note_common(rc_fig_opts *o, const char *arg)
{
  if (option_is(arg, "--speed"))
    o->speed_given = 1;
  else if (option_is(arg, "--range"))
    o->range_given = 1;
  else if (strncmp(arg, "-o", 2) && !option_is(arg, "--output") && !option_is(arg, "--size") &&
           strcmp(arg, "--keep-script") && !option_is(arg, "--gnuplot-timeout") && !o->model_arg)
    o->model_arg = arg;
}

/* plot psd --output NAME[,NAME...] (issue 11): 1 when argv[*i] is --output with a
 * value that is not an image's name (taken as outputs, *i advanced), 0 when it is one
 * (then --output is the image, as -o), -1 after a message (not an output). */
static int psd_output_option(rc_fig_opts *o, int argc, char **argv, int *i)
{
  int j = *i, bad = 0;
  if (!option_is(argv[j], "--output"))
    return 0;
  const char *v = rc_cli_value("--output", argc, argv, &j, &bad);
  if (!v)
    return 0;   /* no value: the common option says so */
  if (rc_plot_format_of(v) >= 0)
    return 0;   /* an image's name: .png, .svg, .pdf */
  *i = j;
  return rc_io_outputs("--output", v, o->outputs, &o->n_outputs) ? -1 : 1;
}

/* The outputs of plot psd --output: psd plots only, at most RC_FIG_PSD_OUTPUTS of one
 * unit, not with --breakdown (which is of seat and rail). An exit status. */
static int check_psd_outputs(const rc_fig_opts *o)
{
  if (!o->n_outputs)
    return RC_EXIT_OK;
  const char *first = rc_output_names[o->outputs[0]];
  if (o->kind != RC_FIG_PSD) {
    rc_error("--output %s: only psd plots take an output; the image is -o FILE", first);
    return RC_EXIT_USAGE;
  }
  if (o->n_outputs > RC_FIG_PSD_OUTPUTS) {
    rc_error("--output: %zu outputs; a PSD figure draws at most %d", o->n_outputs,
             RC_FIG_PSD_OUTPUTS);
    return RC_EXIT_USAGE;
  }
  for (size_t k = 1; k < o->n_outputs; ++k)
    if (strcmp(rc_output_units[o->outputs[k]], rc_output_units[o->outputs[0]])) {
      rc_error("--output: %s (%s) and %s (%s) differ in unit; one figure, one unit", first,
               rc_output_units[o->outputs[0]], rc_output_names[o->outputs[k]],
               rc_output_units[o->outputs[k]]);
      return RC_EXIT_USAGE;
    }
  if (o->breakdown || o->bands_text) {
    rc_error("%s: of the seat and rail a_w, psd's default outputs; not with --output",
             o->breakdown ? "--breakdown" : "--bands");
    return RC_EXIT_USAGE;
  }
  return RC_EXIT_OK;
}

/* The checks of pareto and effects options once all are read. */
static int check_doe_args(rc_fig_opts *o)
{
  int doe_kind = o->kind == RC_FIG_PARETO || o->kind == RC_FIG_EFFECTS;
  int sens_kind = o->kind == RC_FIG_SENSITIVITY || o->kind == RC_FIG_EFFECTS_MAP;
  if (o->table && !doe_kind && o->kind != RC_FIG_SENSITIVITY) {
    rc_error("--table: only pareto, effects and sensitivity plots chart a table");
    return RC_EXIT_USAGE;
  }
  if (o->long_names && !doe_kind && !sens_kind) {
    rc_error("--long-names: only pareto, effects, sensitivity and effects-map plots name "
             "factors");
    return RC_EXIT_USAGE;
  }
  if (o->map_st && o->kind != RC_FIG_EFFECTS_MAP) {
    rc_error("--measure: only effects-map plots take it");
    return RC_EXIT_USAGE;
  }
  if (sens_kind)   /* these check --response themselves: any output, or a table's */
    return o->table && o->model_arg ? (rc_error("%s: not with --table, whose indices are "
                                                "computed already (it takes --speed)",
                                                o->model_arg),
                                       RC_EXIT_USAGE)
                                    : RC_EXIT_OK;
  if (o->design_arg && !doe_kind) {
    rc_error("%s: only pareto and effects plots run a design", o->design_arg);
    return RC_EXIT_USAGE;
  }
  if (o->table && o->design_arg) {
    rc_error("%s: not with --table, whose rows are the design", o->design_arg);
    return RC_EXIT_USAGE;
  }
  if (o->table && o->model_arg) {
    rc_error("%s: not with --table, whose responses are computed already (it takes "
             "--speed and --range)", o->model_arg);
    return RC_EXIT_USAGE;
  }
  if (o->response_name && !o->table) {
    int k = rc_fig_response_lookup(o->response_name);
    if (k < 0) {
      char list[256];
      rc_error("--response: '%s' is not %s", o->response_name,
               rc_cli_list(list, sizeof list, rc_response_names, RC_N_RESPONSES, ", ", " or "));
      return RC_EXIT_USAGE;
    }
    o->response = (size_t)k;
  }
  return RC_EXIT_OK;
}

/* --breakdown and --bands (issue 15): psd and breakdown only; the bands against
 * --band. An exit status. */
static int rc_fig_bands(rc_fig_opts *o)
{
  if ((o->breakdown && o->kind != RC_FIG_PSD) ||
      (o->bands_text && o->kind != RC_FIG_PSD && o->kind != RC_FIG_BREAKDOWN)) {
    rc_error("%s: only psd and breakdown plots", o->breakdown ? "--breakdown" : "--bands");
    return RC_EXIT_USAGE;
  }
  const rc_conditions *c = &o->m.cond;
  rc_bands_default(&o->bands, c->f1, c->f2);
  if (o->bands_text && rc_bands_parse(o->bands_text, c->f1, c->f2, &o->bands) != RC_OK) {
    rc_error("--bands: '%s' is not band edges in Hz separated by ':', increasing, within "
             "--band %g-%g Hz, at most %d bands", o->bands_text, c->f1, c->f2, RC_BANDS_MAX);
    return RC_EXIT_USAGE;
  }
  if (o->bands_text && o->kind == RC_FIG_PSD)
    o->breakdown = 1;
  return RC_EXIT_OK;
}

/* Returns -2 after --help, else an exit status. */
/* The checks once every argument is read, then the models: an exit status. */
static int plot_finish_args(rc_fig_opts *o)
{
  if (o->kind < 0) {
    char list[256];
    rc_error("plot: which plot? %s; see 'ridecomfort plot --help'",
             kind_list(list, sizeof list, " or ", 0));
    return RC_EXIT_USAGE;
  }
  if (!o->output) {
    rc_error("plot: -o FILE is required (.png, .svg or .pdf)");
    return RC_EXIT_USAGE;
  }
  if (rc_plot_format_of(o->output) < 0) {
    rc_error("-o: '%s': the format comes from the extension: .png, .svg or .pdf", o->output);
    return RC_EXIT_USAGE;
  }
  if (o->has_baseline && !rc_fig_kinds[o->kind].baseline) {
    char list[256];
    rc_error("--baseline: only %s plots draw a baseline", kind_list(list, sizeof list, " and ", 1));
    return RC_EXIT_USAGE;
  }
  if (check_doe_args(o) || check_psd_outputs(o))
    return RC_EXIT_USAGE;
  int st = rc_cli_model_finish(&o->m);
  if (st == RC_EXIT_OK)
    st = rc_fig_bands(o);
  if (st == RC_EXIT_OK && o->has_baseline)
    st = rc_cli_model_finish(&o->b);
  if (st == RC_EXIT_OK && rc_conditions_check(&o->m.cond) != RC_OK) {
    rc_error("plot: %s", rc_conditions_problem(&o->m.cond));
    st = RC_EXIT_USAGE;
  }
  return st;
}

static void plot_help(void)
{
  fputs(plot_usage, stdout);
  print_kinds(stdout);
  fputs(plot_options_help, stdout);
  print_response_help(stdout);
  printf(plot_table_help, RC_FIG_VEHICLE_CHARS);
  fputs(rc_cli_model_help, stdout);
}

/* The first word that is not an option: the plot kind, from rc_fig_kinds. */
static int plot_kind_arg(rc_fig_opts *o, const char *word)
{
  for (int k = 0; k < RC_FIG_N_KINDS; ++k)
    if (!strcmp(word, rc_fig_kinds[k].name))
      o->kind = k;
  if (o->kind == RC_FIG_BREAKDOWN)
    o->m.max_speeds = RC_MAX_SPEEDS;   /* a bar a speed */
  if (o->kind < 0) {
    char list[256];
    rc_error("plot: '%s' is not a plot kind (%s)", word, kind_list(list, sizeof list, ", ", 0));
    return -1;
  }
  return 0;
}

/* The options of plot's own kinds at argv[*i]: 1 taken, 0 not one of them, -1 bad
 * (after a message). */
static int plot_kind_option(rc_fig_opts *o, int argc, char **argv, int *i)
{
  int bad = 0;
  const char *v;
  const struct {
    const char *name;
    int *flag;
  } flags[] = {{"--baseline", &o->has_baseline},
               {"--in-phase", &o->in_phase},
               {"--long-names", &o->long_names},
               {"--breakdown", &o->breakdown}};
  for (size_t k = 0; k < sizeof flags / sizeof flags[0]; ++k)
    if (!strcmp(argv[*i], flags[k].name)) {
      *flags[k].flag = 1;
      return 1;
    }
  if ((v = rc_cli_value("--measure", argc, argv, i, &bad))) {
    if (strcmp(v, "effect") && strcmp(v, "st")) {
      rc_error("--measure: '%s' is not effect or st", v);
      return -1;
    }
    o->map_st = !strcmp(v, "st");
    return 1;
  }
  if (!bad && (v = rc_cli_value("--bands", argc, argv, i, &bad)))
    return o->bands_text = v, 1;
  if (!bad && (v = rc_cli_value("--response", argc, argv, i, &bad)))
    return o->response_name = v, 1;   /* checked once --table is known */
  if (!bad && (v = rc_cli_value("--table", argc, argv, i, &bad)))
    return o->table = v, 1;
  if (!bad && (v = rc_cli_value("--speeds", argc, argv, i, &bad)))
    return parse_speed_range(v, &o->v_lo, &o->v_hi) ? -1 : 1;
  return bad ? -1 : 0;
}

/* A design option: taken, and the first one's name kept for the messages. */
static int plot_design_option(rc_fig_opts *o, int argc, char **argv, int *i)
{
  const char *arg = argv[*i];
  const int r = rc_cli_design_option(&o->design, argc, argv, i);
  if (r > 0 && !o->design_arg) {
    snprintf(o->design_word, sizeof o->design_word, "%.*s", (int)strcspn(arg, "="), arg);
    o->design_arg = o->design_word;
  }
  return r;
}

static int parse_plot_args(rc_fig_opts *o, int argc, char **argv)
{
  o->kind = -1;
  for (int i = 1; i < argc; ++i) {
    const char *arg = argv[i];
    if (!strcmp(arg, "-h") || !strcmp(arg, "--help")) {
      plot_help();
      return -2;
    }
    if (arg[0] != '-' && o->kind < 0) {
      if (plot_kind_arg(o, arg))
        return RC_EXIT_USAGE;
      continue;
    }
    int r = psd_output_option(o, argc, argv, &i);
    if (r == 0) {
      r = rc_fig_common_option(o, argc, argv, &i);
      if (r > 0)
        note_common(o, arg);
    }
    if (r == 0)
      r = plot_design_option(o, argc, argv, &i);
    if (r == 0)
      r = plot_kind_option(o, argc, argv, &i);
    if (r < 0)
      return RC_EXIT_USAGE;
    if (r == 0) {
      rc_error("plot: unknown option '%s'; see 'ridecomfort plot --help'", arg);
      return RC_EXIT_USAGE;
    }
  }
  return plot_finish_args(o);
}

int rc_cmd_plot(int argc, char **argv)
{
  if (argc > 1 && rc_plot_vary_kind(argv[1]))
    return rc_cmd_plot_vary(argc, argv);
  /* drive and profile chart a CSV of their commands (cli_plot_road.c) */
  if (argc > 1 && (!strcmp(argv[1], "drive") || !strcmp(argv[1], "profile")))
    return rc_plot_road(argc, argv);
  rc_fig_opts *o = malloc(sizeof *o);
  if (!o)
    return rc_error("out of memory"), RC_EXIT_FAILURE;
  rc_fig_opts_init(o);
  int rc = parse_plot_args(o, argc, argv);
  if (rc == -2 || rc != RC_EXIT_OK) {
    free(o);
    return rc == -2 ? RC_EXIT_OK : rc;
  }
  /* what pareto and effects chart, read or built before anything is drawn (these
   * print their own errors) */
  rc_cli_table table = {0};
  rc_csv sens = {0};
  rc_design *design = NULL;
  if (o->table && o->kind == RC_FIG_SENSITIVITY)
    rc = rc_csv_read(o->table, &sens) ? RC_EXIT_USAGE : RC_EXIT_OK;
  else if (o->table)
    rc = rc_cli_table_fit(o->table, o->response_name, o->m.cond.speed_kmh, o->speed_given,
                          &table);
  if (rc == RC_EXIT_OK && table.d && table.d->n_cols > RC_N_FACTORS) {
    rc_error("%s:%zu: %zu factor columns; pareto and effects plots chart at most %d",
             o->table, table.header_line, table.d->n_cols, RC_N_FACTORS);
    rc = RC_EXIT_USAGE;
  }
  if (rc == RC_EXIT_OK && o->design_arg && !(design = rc_cli_design_build(&o->design)))
    rc = RC_EXIT_USAGE;
  rc_fig_engine *e = rc == RC_EXIT_OK ? malloc(sizeof *e) : NULL;
  if (rc == RC_EXIT_OK && !e) {
    rc_error("out of memory");
    rc = RC_EXIT_FAILURE;
  }
  if (e) {
    rc = rc_fig_engine_open(e, o, &o->m.params, o->has_baseline ? &o->b.params : NULL);
    e->table = o->table && o->kind != RC_FIG_SENSITIVITY ? &table : NULL;
    e->sens_table = o->kind == RC_FIG_SENSITIVITY ? o->table : NULL;
    e->sens_csv = &sens;
    e->design = design;
    if (rc == RC_EXIT_OK)
      rc = rc_fig_draw(e, o->kind, o->output, o->width, o->height, o->keep_script);
    if (rc != RC_EXIT_OK)
      rc_error("%s", e->msg);
    rc_fig_engine_close(e);
    free(e);
  }
  rc_cli_table_free(&table);
  rc_csv_free(&sens);
  rc_design_free(design);
  free(o);
  return rc;
}

