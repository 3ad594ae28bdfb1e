/* Writes ridecomfort-params(5) from the parameter table, so the page cannot drift
 * from the program ('make man'; tests/man.sh checks the committed page is current). */
#include <config.h>

#include <stdio.h>
#include <string.h>

#include "rc.h"

static const char *bound_text(int bound)
{
  switch (bound) {
  case RC_BOUND_POSITIVE: return "> 0";
  case RC_BOUND_NONNEG: return ">= 0";
  default: return "any finite value";
  }
}

/* roff-escape a table string: only backslashes and a leading dot can bite here. */
static void roff(const char *s)
{
  if (*s == '.' || *s == '\'')
    fputs("\\&", stdout);
  for (; *s; ++s)
    if (*s == '\\')
      fputs("\\e", stdout);
    else if (*s == '-')
      fputs("\\-", stdout);
    else
      putchar(*s);
}

/* NAME, DESCRIPTION, CONVENTIONS and the head of PARAMETERS. */
static void page_head(void)
{
  puts(".\\\" Generated from src/param_table.h by src/gen-params-man; do not edit.\n"
       ".TH RIDECOMFORT-PARAMS 5 2026-12-13 \"ridecomfort " PACKAGE_VERSION "\" \"File Formats\"\n"
       ".SH NAME\n"
       "ridecomfort-params \\- vehicle parameter files and rig data files for ridecomfort\n"
       ".SH DESCRIPTION\n"
       "A parameter file sets some or all of the 55 parameters of the 13-degree-of-freedom\n"
       "vehicle-seat-occupant model.\n"
       "Each non-blank line is\n"
       ".RS\n.B name = value\n.RE\n"
       "with the value in SI units written in the C locale (a point, never a comma, as the\n"
       "decimal separator).\n"
       "A\n.B #\nstarts a comment that runs to the end of the line.\n"
       "Files given with\n.B \\-p\nare applied in order on top of the built-in default\n"
       "vehicle, so a file may change a single value;\n"
       ".B \\-\\-set\nthen applies on top of the files.\n"
       ".PP\n"
       "An unknown name, a name given twice in one file, a line without\n.BR = ,\n"
       "a malformed or non-finite number, or a value outside its bound is an error:\n"
       "ridecomfort names the file, the line and the parameter, evaluates nothing and\n"
       "exits with status 2.\n"
       "A missing or unreadable file is an error too.\n"
       ".PP\n"
       ".B ridecomfort params \\-\\-dump\n"
       "writes a complete file that reads back to identical values.\n"
       ".SH CONVENTIONS\n"
       "x points forward, y to the left, z up.\n"
       "Wheels are numbered 1 front left, 2 rear left, 3 front right, 4 rear right.\n"
       "Distances\n.BR l_1 ,\n.BR l_e ,\n.B l_d\nare positive forward of the body centre of gravity,\n"
       ".B l_2\nis positive rearward,\n.BR d_1 ,\n.BR d_2 ,\n.BR d_e ,\n.B d_d\nare positive to the left.\n"
       "Engine mount 1 sits at\n.RB ( +a_1 ,\n.BR +b_1 ),\nmount 2 at\n.RB ( \\-a_2 ,\n.BR +b_2 ),\n"
       "mount 3 at\n.RB ( +a_3 ,\n.BR \\-b_3 )\nabout the engine centre of gravity.\n"
       "Stiffness and damping values are per corner, at the wheel.\n"
       ".SH PARAMETERS\n"
       "Each entry gives the name, the unit, the bound, the value of the built-in default\n"
       "vehicle (a mid-size SUV, also shipped as\n.IR vehicles/suv.params\n"
       "in the data directory), and the DOE factor group that scales it, if any.");
}

/* An entry a parameter, from the table: unit, bound, default, factor, ranges. */
static void page_params(void)
{
  for (size_t i = 0; i < RC_N_PARAMS; ++i) {
    const rc_param_info *p = &rc_param_table[i];
    printf(".TP\n.BR %s \" (", p->name);
    roff(p->unit);
    printf(", %s; default %g", bound_text(p->bound), p->nominal);
    if (p->factor != RC_FACTOR_NONE)
      printf("; factor %s", rc_factor_table[p->factor].name);
    puts(")\"");
    roff(p->description);
    const rc_param_range *r = &rc_param_ranges[i];
    printf(". Allowed %g to %g (refused outside); typical for road vehicles %g to %g\n"
           "(a warning outside).\n", r->hard_min, r->hard_max, r->typical_min, r->typical_max);
  }
}

/* VEHICLE NAME: the `name =` line. */
static void page_name(void)
{
  printf(".SH VEHICLE NAME\n"
       "A file may name its vehicle, for figure titles and the report:\n"
       ".RS\n.B name = Compact hatchback, soft seat\n.RE\n"
       "The name is text, not a number: it changes no parameter and is not part of the\n"
       "parameter hash of a report or a figure footer (which identifies the numbers).\n"
       "Written bare, it runs from the first to the last non-blank character before a\n"
       ".BR # ,\n"
       "and may not hold a double quote.\n"
       "In double quotes it may hold\n.B #\n(as text) and keep leading or trailing blanks;\n"
       "inside the quotes\n.B \\e\"\nstands for a quote and\n.B \\e\\e\nfor a backslash, and no other\n"
       "escape is allowed:\n"
       ".PP\n.EX\nname = \"Rally #2 \\e\"works\\e\"\"   # the name: Rally #2 \"works\"\n.EE\n.PP\n"
       "A name is 1 to %d bytes of UTF\\-8 without control characters (a tab included).\n"
       "A control character, invalid UTF\\-8, an empty or longer name, an unclosed quote,\n"
       "text after the closing quote, another escape or a second\n.B name\nline is an error\n"
       "(file, line and field named, exit status 2).\n"
       "When several files are given the last name wins; figures cut a name to 48\n"
       "characters. Without a name, figures name the vehicle by its file's base name.\n"
       ".B ridecomfort params \\-\\-dump\nand\n.B optimize \\-o\nwrite the name back, quoted\n"
       "when it needs quotes.\n", RC_NAME_MAX);
}

/* LIMITS: the working-space and road-holding limits, from their table. */
static void page_limits(void)
{
  puts(".SH LIMITS\n"
       "A parameter file may also state the working-space and road-holding limits the\n"
       "program checks its 3-sigma values against (issue 11);\n.B \\-\\-set\ntakes them too.\n"
       "Each must be > 0. When a 3-sigma value (3 times the weighting-free r.m.s.) or the\n"
       "static sag exceeds its limit,\n.B ridecomfort eval\nsays so in words.\n"
       "The defaults are typical values, not the paper's (it gives none): about 80 mm of\n"
       "bump travel at the front and 90 mm at the rear of a mid-size SUV and 40 mm of\n"
       "dynamic cushion travel (Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992,\n"
       "ch. 5\\(en6, orders of magnitude), 50 mm static sag of an automotive seat cushion\n"
       "under its occupant, and a 3-sigma dynamic tyre load equal to the static load, the\n"
       "usual road-holding criterion: beyond it the wheel leaves the road more than\n"
       "0.13 % of the time (Gaussian lift-off probability Q(1/ratio r.m.s.)). State your\n"
       "vehicle's own values.");
  for (size_t i = 0; i < RC_N_LIMITS; ++i) {
    const rc_limit_info *l = &rc_limit_table[i];
    printf(".TP\n.BR %s \" (", l->name);
    roff(l->unit);
    printf(", > 0; default %g)\"\n", l->default_value);
    roff(l->description);
    puts(".");
  }
}

/* MEASURED DATA FILES: the rig data of calibrate and fourposter. */
static void page_data_files(void)
{
  puts(".SH MEASURED DATA FILES\n"
       "The rig data that\n.B ridecomfort calibrate\nreads, and that\n"
       ".B ridecomfort fourposter\nwrites, are CSV in the C locale (1.5e\\-3, never 1,5).\n"
       "Lines starting with\n.B #\nand blank lines are ignored; the first other line names\n"
       "the columns, separated by commas, and every later line holds as many fields.\n"
       ".TP\n.B time series\n(calibrate\n.BR \\-\\-measured ;\n.BR \"fourposter \\-o\" )\n"
       "Column\n.B time\nin s, then one column a measured output named as\n.B ridecomfort eval\n"
       "names it\n.RB ( mount_4 ,\n.BR seat ,\n\\&...) in m/s\\(ha2 or rad/s\\(ha2.\n"
       "The time increases on a uniform grid (each within 1\\~% of a step of\n"
       "t\\d0\\u + i\\~dt); the sweep starts at the first row and the record lasts at least\n"
       "the sweep. Other columns are not read (fourposter also writes\n.BR input ,\nthe wheel displacement in m).\n"
       ".TP\n.B PSD\n(calibrate\n.BR \\-\\-measured\\-psd ;\n.BR \"fourposter \\-\\-psd\" )\n"
       "Column\n.B freq\nin Hz, increasing, then one column an output, its one-sided PSD in\n"
       "(m/s\\(ha2)\\(ha2/Hz, not negative.\n"
       ".PP\n"
       ".B \\-\\-columns\n.IB a , b\nchooses other column names.\n"
       "A ragged or decreasing time column, a missing column, a row with the wrong number of\n"
       "fields, a field that is not a number, or too short a record is reported as\n"
       ".B ridecomfort: FILE:LINE: message\nwith exit status 2.\n"
       ".PP\n.EX\ntime,input,mount_4\n0,0,0\n0.01,3.20624368e\\-05,7.72051955e\\-03\n\\&...\n.EE");
}

/* EXAMPLE and SEE ALSO. */
static void page_example(void)
{
  puts(".SH EXAMPLE\n"
       "A softer seat and a stiffer rear suspension:\n"
       ".PP\n.EX\n# soft-seat.params\nk_d  = 30000   # N/m\nk_s2 = 46000\nk_s4 = 46000\n.EE\n"
       ".PP\n.EX\nridecomfort eval \\-p soft\\-seat.params \\-\\-speed 90\n.EE\n"
       ".SH SEE ALSO\n.BR ridecomfort (1)");
}

int main(void)
{
  page_head();
  page_params();
  page_name();
  page_limits();
  page_data_files();
  page_example();
  return 0;
}
