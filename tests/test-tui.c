/* The workbench without a terminal: rows, edits, typed values, undo/redo, the line
 * editor, number and row formatting, comfort text, layout, the PSD raster, the
 * parameter file it saves, and the main-effects study it shows. Expected values are
 * worked by hand from the shipped vehicle (share/vehicles/suv.params) and spec 7. */
#include <config.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "doe.h"
#include "tap.h"
#include "tui.h"

static rc_tui_state fresh(void)
{
  rc_params p;
  rc_conditions c;
  rc_params_default(&p);
  rc_conditions_default(&c);
  rc_tui_state s;
  rc_tui_state_init(&s, &p, &c, 0.3);
  return s;
}

static rc_tui_row factor_row(rc_factor f)
{
  return (rc_tui_row){RC_TUI_ROW_FACTOR, f};
}

static rc_tui_row param_row(const char *name)
{
  return (rc_tui_row){RC_TUI_ROW_PARAM, rc_params_lookup(name)};
}

static rc_tui_row kind_row(rc_tui_row_kind k)
{
  return (rc_tui_row){k, 0};
}

static double param(const rc_tui_state *s, const char *name)
{
  return rc_params_get(&s->now.params, (size_t)rc_params_lookup(name));
}

static void test_rows(void)
{
  is_int((long)rc_tui_view_rows(RC_TUI_VIEW_DESIGN), 18, "design view: 13 factors + 5 conditions");
  is_int((long)rc_tui_view_rows(RC_TUI_VIEW_ALL), 55, "all view: the 55 parameters of spec 2");
  rc_tui_row r = rc_tui_view_row(RC_TUI_VIEW_DESIGN, 0);
  ok(r.kind == RC_TUI_ROW_FACTOR && !strcmp(rc_tui_row_name(r), "k_t"),
     "first design row is k_t (Table 1's first column), where the cursor starts");
  ok(!strcmp(rc_tui_row_name(rc_tui_view_row(RC_TUI_VIEW_DESIGN, 12)), "d_e"),
     "13th design row is d_e (Table 1's last column)");
  static const rc_tui_row_kind tail[] = {RC_TUI_ROW_SPEED, RC_TUI_ROW_ROAD, RC_TUI_ROW_COHERENCE,
                                         RC_TUI_ROW_WEIGHTING, RC_TUI_ROW_BAND};
  int tail_ok = 1;
  for (int i = 0; i < 5; ++i)
    tail_ok &= rc_tui_view_row(RC_TUI_VIEW_DESIGN, 13 + (size_t)i).kind == tail[i];
  ok(tail_ok, "then speed, road, coherence, weighting, band");
  ok(!strcmp(rc_tui_row_unit(factor_row(RC_FACTOR_C_SR)), "N s/m"), "c_sr's unit is N s/m");
  ok(!strcmp(rc_tui_row_unit(factor_row(RC_FACTOR_L_D)), "m"), "l_d's unit is m");
  /* sections for h/l: 5 tyre/suspension, 2 engine, 2 seat, 4 positions, 4 conditions */
  int sizes[5] = {0};
  for (size_t i = 0; i < 17; ++i)
    ++sizes[rc_tui_view_section(RC_TUI_VIEW_DESIGN, i)];
  ok(sizes[0] == 5 && sizes[1] == 2 && sizes[2] == 2 && sizes[3] == 4 && sizes[4] == 4,
     "design sections 5, 2, 2, 4, 4 rows");
  int all[4] = {0};
  for (size_t i = 0; i < 55; ++i)
    ++all[rc_tui_view_section(RC_TUI_VIEW_ALL, i)];
  /* spec 2: 13 masses and inertias; 4 + 4 + 3 + 1 + 2 = 14 stiffnesses, as many
   * dampings; 4 + 2 + 2 + 3 + 3 = 14 geometry */
  ok(all[0] == 13 && all[1] == 14 && all[2] == 14 && all[3] == 14,
     "parameter sections 13, 14, 14, 14 (spec 2)");
}

static void test_nudges(void)
{
  rc_tui_state s = fresh();
  char msg[256] = "";
  ok(!rc_tui_unsaved(&s), "a fresh state has nothing unsaved");
  is_int(rc_tui_nudge(&s, factor_row(RC_FACTOR_K_D), 1, 1, msg, sizeof msg), RC_OK, "+ on k_d");
  is_double_rel(param(&s, "k_d"), 39895, 1e-15, "k_d 39500 + 1 %% = 39895 N/m");
  is_double_rel(rc_tui_row_change(&s, factor_row(RC_FACTOR_K_D)), 0.01, 1e-12, "change +1 %%");
  is_double_rel(rc_tui_row_level(&s, factor_row(RC_FACTOR_K_D)), 0.01 / 0.3, 1e-12,
                "coded level 0.01 / 0.3");
  ok(rc_tui_unsaved(&s), "a nudge is an unsaved change");
  rc_tui_state u = fresh();
  rc_tui_set_text(&u, kind_row(RC_TUI_ROW_SPEED), "90", msg, sizeof msg);
  ok(rc_tui_unsaved(&u), "the conditions count: a saved file records them");
  rc_tui_state_free(&u);
  rc_tui_nudge(&s, factor_row(RC_FACTOR_K_D), 1, 1, msg, sizeof msg);
  is_double_rel(param(&s, "k_d"), 40290, 1e-15, "steps are 1 %% of the baseline: 39500 + 2 x 395");
  rc_tui_nudge(&s, factor_row(RC_FACTOR_K_T), 1, 10, msg, sizeof msg);
  ok(param(&s, "k_t1") == 352000 && param(&s, "k_t2") == 352000 && param(&s, "k_t3") == 352000 &&
         param(&s, "k_t4") == 352000,
     "> on k_t raises all four tyres 10 %% to 352000 N/m (spec 7 group)");
  rc_tui_nudge(&s, factor_row(RC_FACTOR_K_SF), -1, 10, msg, sizeof msg);
  ok(param(&s, "k_s1") == 48600 && param(&s, "k_s3") == 48600 && param(&s, "k_s2") == 42000,
     "< on k_sf lowers the front springs only: 54000 - 5400");
  ok(rc_tui_row_changed(&s, factor_row(RC_FACTOR_K_SF)) &&
         !rc_tui_row_changed(&s, factor_row(RC_FACTOR_K_SR)),
     "changed flags: k_sf yes, k_sr no");
  rc_tui_nudge(&s, param_row("c_s4"), 1, 1, msg, sizeof msg);
  is_double_rel(param(&s, "c_s4"), 3838, 1e-15, "one parameter in the all view: c_s4 + 38");
  is_double_rel(rc_tui_row_change(&s, factor_row(RC_FACTOR_C_SR)), 0.005, 1e-12,
                "its factor c_sr reads the group mean change, +0.5 %%");
  /* speed steps whole km/h */
  rc_tui_nudge(&s, kind_row(RC_TUI_ROW_SPEED), 1, 1, msg, sizeof msg);
  rc_tui_nudge(&s, kind_row(RC_TUI_ROW_SPEED), 1, 10, msg, sizeof msg);
  is_double_rel(s.now.cond.speed_kmh, 71, 1e-15, "speed + then >: 60 + 1 + 10 km/h");
  /* roads: class means 16e-6 * 4^k (spec 5) */
  rc_tui_nudge(&s, kind_row(RC_TUI_ROW_ROAD), 1, 1, msg, sizeof msg);
  is_double_rel(s.now.cond.gd0, 256e-6, 1e-12, "road + from B is C, 256e-6 m^3");
  s.now.cond.gd0 = 1e-4;   /* between B and C */
  rc_tui_nudge(&s, kind_row(RC_TUI_ROW_ROAD), -1, 1, msg, sizeof msg);
  is_double_rel(s.now.cond.gd0, 64e-6, 1e-12, "road - from a custom 1e-4 goes to B below it");
  s.now.cond.gd0 = 1e-4;
  rc_tui_nudge(&s, kind_row(RC_TUI_ROW_ROAD), 1, 1, msg, sizeof msg);
  is_double_rel(s.now.cond.gd0, 256e-6, 1e-12, "road + from a custom 1e-4 goes to C above it");
  s.now.cond.gd0 = 16e-6 * pow(4, 7);
  ok(rc_tui_nudge(&s, kind_row(RC_TUI_ROW_ROAD), 1, 1, msg, sizeof msg) != RC_OK &&
         strstr(msg, "H") && s.now.cond.gd0 == 16e-6 * pow(4, 7),
     "road + from H is refused with a message: %s", msg);
  s.now.cond.weighting = RC_WEIGHT_WB;
  int cycle_ok = 1;
  static const rc_weighting order[] = {RC_WEIGHT_WK, RC_WEIGHT_WD, RC_WEIGHT_NONE, RC_WEIGHT_WB};
  for (int i = 0; i < 4; ++i) {
    rc_tui_nudge(&s, kind_row(RC_TUI_ROW_WEIGHTING), 1, 1, msg, sizeof msg);
    cycle_ok &= s.now.cond.weighting == order[i];
  }
  ok(cycle_ok, "weighting + cycles wb wk wd none wb");
  rc_tui_nudge(&s, kind_row(RC_TUI_ROW_WEIGHTING), -1, 1, msg, sizeof msg);
  ok(s.now.cond.weighting == RC_WEIGHT_NONE, "weighting - wraps from wb to none");
  ok(rc_tui_nudge(&s, kind_row(RC_TUI_ROW_BAND), 1, 1, msg, sizeof msg) != RC_OK && msg[0],
     "band has no nudge, says so: %s", msg);
  /* a nudge through the bound is refused and leaves the value */
  rc_tui_state t = fresh();
  for (int i = 0; i < 9; ++i)
    rc_tui_nudge(&t, factor_row(RC_FACTOR_C_D), -1, 10, msg, sizeof msg);
  const double c_d = param(&t, "c_d");
  msg[0] = '\0';
  ok(rc_tui_nudge(&t, factor_row(RC_FACTOR_C_D), -1, 10, msg, sizeof msg) == RC_ERR_BOUND &&
         param(&t, "c_d") == c_d && strstr(msg, "c_d must be > 0"),
     "c_d at 10 %% cannot go to 0: refused, value kept (%s)", msg);
  is_double_rel(c_d, 119, 1e-12, "nine 10 %% steps down from 1190 leave 119");
  rc_tui_state_free(&s);
  rc_tui_state_free(&t);
}

static void test_typed(void)
{
  rc_tui_state s = fresh();
  char msg[256];
  is_int(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_SF), "+5%", msg, sizeof msg), RC_OK, "+5%% typed");
  ok(param(&s, "k_s1") == 56700 && param(&s, "k_s3") == 56700, "k_sf +5%% of 54000 = 56700");
  rc_tui_set_text(&s, factor_row(RC_FACTOR_K_SF), "-12%", msg, sizeof msg);
  is_double_rel(param(&s, "k_s1"), 47520, 1e-15, "-12%% from the baseline (not from now): 47520");
  rc_tui_set_text(&s, factor_row(RC_FACTOR_C_SR), "L0.5", msg, sizeof msg);
  is_double_rel(param(&s, "c_s2"), 4370, 1e-15, "L0.5 on c_sr: 3800 (1 + 0.3 x 0.5) = 4370");
  rc_tui_set_text(&s, factor_row(RC_FACTOR_C_SR), "l-1", msg, sizeof msg);
  is_double_rel(param(&s, "c_s4"), 2660, 1e-15, "l-1: 3800 x 0.7 = 2660");
  rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), " 40000 ", msg, sizeof msg);
  is_double_rel(param(&s, "k_d"), 40000, 0, "a physical value, blanks around it");
  rc_tui_set_text(&s, factor_row(RC_FACTOR_K_E), "1.5e5", msg, sizeof msg);
  ok(param(&s, "k_e1") == 150000 && param(&s, "k_e2") == 150000 && param(&s, "k_e3") == 150000,
     "a physical value for a group sets each equal member to it");

  const double before = param(&s, "k_d");
  const size_t undo_depth = s.history.n_undo;
  msg[0] = '\0';
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "garbage", msg, sizeof msg) == RC_ERR_NUMBER,
     "garbage is refused");
  ok(param(&s, "k_d") == before && s.history.n_undo == undo_depth,
     "garbage leaves the value and the undo stack");
  ok(strstr(msg, "garbage") != NULL, "the message names what was typed: %s", msg);
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "=-1", msg, sizeof msg) == RC_ERR_BOUND &&
         param(&s, "k_d") == before && strstr(msg, "k_d must be > 0"),
     "a value out of bounds is refused: %s", msg);
  /* issue 10: 1e308 on l_e is refused with its allowed range, and =3 is exactly 3 */
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_L_E), "=1e308", msg, sizeof msg) == RC_ERR_BOUND &&
         param(&s, "l_e") == 0.7 && strstr(msg, "l_e = 1e+308 is outside its allowed range -10..10 m"),
     "l_e = 1e308 is refused, naming the allowed range: %s", msg);
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_L_E), "=3", msg, sizeof msg) == RC_OK &&
         param(&s, "l_e") == 3, "=3 on a one-parameter row is exactly 3, not 2.9999999999999996");
  rc_tui_set_text(&s, factor_row(RC_FACTOR_L_E), "=0.7", msg, sizeof msg);
  /* issue 10: +5 on a 320000 N/m row is not 5 N/m */
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_T), "+5", msg, sizeof msg) == RC_ERR_NUMBER &&
         param(&s, "k_t1") == 320000 && strstr(msg, "ambiguous") && strstr(msg, "+5%"),
     "+5 without %% is refused as ambiguous: %s", msg);
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "-1", msg, sizeof msg) == RC_ERR_NUMBER &&
         param(&s, "k_d") == before, "-1 on a positive row is ambiguous too: %s", msg);
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "=41000", msg, sizeof msg) == RC_OK &&
         param(&s, "k_d") == 41000, "=41000 is the value");
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_D_E), "-0.02", msg, sizeof msg) == RC_OK &&
         param(&s, "d_e") == -0.02, "a minus on an offset row is its (negative) value");
  rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "=40000", msg, sizeof msg);
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "5%", msg, sizeof msg) != RC_OK &&
         param(&s, "k_d") == before,
     "a change without its sign is refused: %s", msg);
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "12abc", msg, sizeof msg) != RC_OK,
     "trailing junk is refused");
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "inf", msg, sizeof msg) != RC_OK,
     "inf is refused");
  ok(rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "", msg, sizeof msg) != RC_OK,
     "nothing typed is refused");
  rc_tui_set_text(&s, factor_row(RC_FACTOR_L_D), "-0.2", msg, sizeof msg);
  is_double_rel(param(&s, "l_d"), -0.2, 0, "an offset may be negative (spec 2)");

  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_SPEED), "+50%", msg, sizeof msg);
  is_double_rel(s.now.cond.speed_kmh, 90, 1e-15, "speed +50%% of 60 = 90 km/h");
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_SPEED), "30", msg, sizeof msg);
  is_double_rel(s.now.cond.speed_kmh, 30, 0, "speed typed in km/h");
  ok(rc_tui_set_text(&s, kind_row(RC_TUI_ROW_SPEED), "L1", msg, sizeof msg) != RC_OK &&
         s.now.cond.speed_kmh == 30,
     "speed has no coded level");
  ok(rc_tui_set_text(&s, kind_row(RC_TUI_ROW_SPEED), "0", msg, sizeof msg) != RC_OK,
     "speed 0 is refused");
  const double speed_before = s.now.cond.speed_kmh;
  ok(rc_tui_set_text(&s, kind_row(RC_TUI_ROW_SPEED), "2000", msg, sizeof msg) != RC_OK &&
         s.now.cond.speed_kmh == speed_before &&
         !strcmp(msg, "the speed must be 1 to 1000 km/h; value kept"),
     "speed 2000 km/h is refused for the speed, the speed kept: %s", msg);
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_ROAD), "e", msg, sizeof msg);
  is_double_rel(s.now.cond.gd0, 4096e-6, 1e-12, "road E: 16e-6 x 4^4 = 4096e-6 m^3");
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_ROAD), "2e-5", msg, sizeof msg);
  is_double_rel(s.now.cond.gd0, 2e-5, 0, "road as G_d(n0) in m^3");
  ok(rc_tui_set_text(&s, kind_row(RC_TUI_ROW_ROAD), "J", msg, sizeof msg) != RC_OK,
     "road J is refused");
  ok(rc_tui_set_text(&s, kind_row(RC_TUI_ROW_ROAD), "2", msg, sizeof msg) != RC_OK &&
         s.now.cond.gd0 == 2e-5 && strstr(msg, "G_d(n0) must be 1e-09 to 1 m^3") &&
         strstr(msg, "value kept"),
     "road 2 m^3 (past class H) is refused, the road kept: %s", msg);
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_WEIGHTING), "WK", msg, sizeof msg);
  ok(s.now.cond.weighting == RC_WEIGHT_WK, "weighting typed in any case");
  ok(rc_tui_set_text(&s, kind_row(RC_TUI_ROW_WEIGHTING), "wx", msg, sizeof msg) != RC_OK,
     "unknown weighting refused");
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_BAND), "1:50", msg, sizeof msg);
  ok(s.now.cond.f1 == 1 && s.now.cond.f2 == 50, "band F1:F2 as the command line writes it");
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_BAND), "0.5-80", msg, sizeof msg);
  ok(s.now.cond.f1 == 0.5 && s.now.cond.f2 == 80, "band F1-F2");
  ok(rc_tui_set_text(&s, kind_row(RC_TUI_ROW_BAND), "80:1", msg, sizeof msg) != RC_OK &&
         s.now.cond.f1 == 0.5,
     "band the wrong way round refused");
  ok(rc_tui_set_text(&s, kind_row(RC_TUI_ROW_BAND), "1e-1:2e1", msg, sizeof msg) == RC_OK &&
         s.now.cond.f1 == 0.1 && s.now.cond.f2 == 20,
     "band with exponents");
  char text[64];
  rc_tui_row_edit_text(&s, kind_row(RC_TUI_ROW_BAND), text, sizeof text);
  ok(!strcmp(text, "0.1:20"), "the band edits as F1:F2: %s", text);
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_ROAD), "C", msg, sizeof msg);
  rc_tui_row_edit_text(&s, kind_row(RC_TUI_ROW_ROAD), text, sizeof text);
  ok(!strcmp(text, "C"), "a class road edits as its letter");
  rc_tui_row_edit_text(&s, factor_row(RC_FACTOR_K_D), text, sizeof text);
  ok(!strcmp(text, "40000"), "k_d edits as 40000");
  rc_tui_state_free(&s);
}

static void test_history(void)
{
  rc_tui_state s = fresh();
  const rc_tui_point start = s.now;
  char msg[256];
  ok(!rc_tui_undo(&s), "nothing to undo at the start");
  rc_tui_nudge(&s, factor_row(RC_FACTOR_K_D), 1, 1, msg, sizeof msg);
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_SPEED), "90", msg, sizeof msg);
  rc_tui_set_text(&s, factor_row(RC_FACTOR_C_SR), "+20%", msg, sizeof msg);
  const rc_tui_point third = s.now;
  ok(rc_tui_undo(&s) && s.now.cond.speed_kmh == 90 && param(&s, "c_s2") == 3800,
     "undo takes back the last edit");
  ok(rc_tui_undo(&s) && rc_tui_undo(&s) && !memcmp(&s.now, &start, sizeof start),
     "three undos restore the start exactly");
  ok(!rc_tui_unsaved(&s), "back at the start: nothing unsaved");
  ok(rc_tui_redo(&s) && rc_tui_redo(&s) && rc_tui_redo(&s) && !memcmp(&s.now, &third, sizeof third),
     "three redos reapply all");
  ok(!rc_tui_redo(&s), "nothing more to redo");
  rc_tui_undo(&s);
  rc_tui_nudge(&s, factor_row(RC_FACTOR_K_T), 1, 1, msg, sizeof msg);
  ok(!rc_tui_redo(&s), "a new edit after undo drops the redo stack");
  /* an edit that changes nothing is not an undo step */
  const size_t depth = s.history.n_undo;
  rc_tui_reset_row(&s, factor_row(RC_FACTOR_K_SR), msg, sizeof msg);
  is_int((long)s.history.n_undo, (long)depth, "resetting an unchanged row adds no undo step");
  /* unlimited: a long session */
  for (int i = 0; i < 5000; ++i)   /* two rows in turn: no two nudges merge */
    rc_tui_nudge(&s, factor_row(i % 2 ? RC_FACTOR_C_D : RC_FACTOR_K_D), 1, 1, msg, sizeof msg);
  int undone = 0;
  while (rc_tui_undo(&s))
    ++undone;
  is_int(undone, (long)depth + 5000, "5000 more edits all undo");
  ok(!memcmp(&s.now, &start, sizeof start), "and the start comes back");
  rc_tui_state_free(&s);

  /* consecutive nudges of one row are one step; undo says which row */
  s = fresh();
  for (int i = 0; i < 5; ++i)
    rc_tui_nudge(&s, factor_row(RC_FACTOR_K_D), -1, 1, msg, sizeof msg);
  is_int((long)s.history.n_undo, 1, "five nudges of k_d: one undo step");
  ok(param(&s, "k_d") == 39500 - 5 * 395, "k_d 39500 - 5 x 395");
  rc_tui_nudge(&s, factor_row(RC_FACTOR_C_D), 1, 1, msg, sizeof msg);
  rc_tui_nudge(&s, factor_row(RC_FACTOR_K_D), 1, 1, msg, sizeof msg);
  is_int((long)s.history.n_undo, 3, "another row between: separate steps");
  rc_tui_undo(&s);
  rc_tui_undo(&s);
  ok(s.last.has_row && s.last.row.kind == RC_TUI_ROW_FACTOR && s.last.row.index == RC_FACTOR_C_D,
     "undo records the row it took back (c_d)");
  rc_tui_undo(&s);
  ok(param(&s, "k_d") == 39500, "and one more undo takes all five nudges back");
  rc_tui_state_free(&s);

  s = fresh();
  rc_tui_nudge(&s, factor_row(RC_FACTOR_K_D), 1, 10, msg, sizeof msg);
  rc_tui_nudge(&s, factor_row(RC_FACTOR_C_D), 1, 10, msg, sizeof msg);
  rc_tui_reset_row(&s, factor_row(RC_FACTOR_K_D), msg, sizeof msg);
  ok(param(&s, "k_d") == 39500 && param(&s, "c_d") == 1309, "r resets only the row");
  rc_tui_make_baseline(&s);
  ok(rc_tui_row_change(&s, factor_row(RC_FACTOR_C_D)) == 0 &&
         s.base.params.c_d == 1309,
     "b: the current state is the baseline, changes read 0");
  rc_tui_nudge(&s, factor_row(RC_FACTOR_C_D), 1, 1, msg, sizeof msg);
  is_double_rel(param(&s, "c_d"), 1309 + 13.09, 1e-14, "steps now count from the new baseline");
  rc_tui_reset_all(&s);
  ok(param(&s, "c_d") == 1309, "R returns to the (new) baseline");
  rc_tui_undo(&s);
  rc_tui_undo(&s);
  rc_tui_undo(&s);
  ok(s.base.params.c_d == 1190, "undo takes back b too");
  rc_tui_state_free(&s);
}

static void test_line(void)
{
  rc_tui_line l;
  rc_tui_line_set(&l, "395");
  rc_tui_line_insert(&l, '0');
  rc_tui_line_insert(&l, '0');
  ok(!strcmp(l.text, "39500") && l.pos == 5, "typing appends at the cursor");
  rc_tui_line_home(&l);
  rc_tui_line_insert(&l, '+');
  ok(!strcmp(l.text, "+39500") && l.pos == 1, "Home then a key inserts at the start");
  rc_tui_line_end(&l);
  rc_tui_line_backspace(&l);
  ok(!strcmp(l.text, "+3950"), "backspace at the end");
  rc_tui_line_home(&l);
  rc_tui_line_delete(&l);
  ok(!strcmp(l.text, "3950") && l.pos == 0, "delete under the cursor");
  rc_tui_line_set(&l, "a\xc2\xb5");   /* a, micro sign (2 bytes) */
  rc_tui_line_left(&l);
  is_int((long)l.pos, 1, "left steps over a whole UTF-8 character");
  rc_tui_line_right(&l);
  rc_tui_line_backspace(&l);
  ok(!strcmp(l.text, "a"), "backspace removes the whole character");
  rc_tui_line_set(&l, "my design.params");
  rc_tui_line_kill_word(&l);
  ok(!strcmp(l.text, "my "), "C-w removes the word before the cursor");
  rc_tui_line_kill(&l);
  ok(l.length == 0 && l.text[0] == '\0', "C-u clears");
  rc_tui_line_set(&l, "");
  int n = 0;
  while (rc_tui_line_insert(&l, 'x'))
    ++n;
  is_int(n, RC_TUI_LINE_MAX - 1, "the line holds RC_TUI_LINE_MAX - 1 bytes, then refuses");
}

static void test_numbers(void)
{
  static const struct {
    double v;
    const char *want;
  } cases[] = {
      {320000, "320000"}, {2070.5, "2070.5"},   {0.0505, "0.0505"}, {39895, "39895"},
      {1.23456789, "1.2346"}, {0, "0"},         {-0.5, "-0.5"},     {6.4e-5, "6.4e-5"},
      {12345678, "1.2346e7"}, {0.31, "0.31"},   {99999.7, "100000"}, {NAN, "-"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    char buf[32];
    rc_tui_fmt_value(cases[i].v, buf, sizeof buf);
    ok(!strcmp(buf, cases[i].want), "value %.10g shows as %s (got %s)", cases[i].v, cases[i].want,
       buf);
  }
  static const double exact[] = {0.1, 320000, 1.0 / 3, 1e-300, 39500 * 1.01, 6.4e-5, -2.385, 1e20};
  static const char *const want_exact[] = {"0.1", "320000", NULL, NULL, NULL, "0.000064", "-2.385", NULL};
  for (size_t i = 0; i < sizeof exact / sizeof exact[0]; ++i) {
    char buf[40];
    rc_tui_fmt_exact(exact[i], buf, sizeof buf);
    ok(strtod(buf, NULL) == exact[i] && (!want_exact[i] || !strcmp(buf, want_exact[i])),
       "exact text of %.17g reads back (%s)", exact[i], buf);
  }
  rc_tui_style utf8 = {true, false}, ascii = {false, false};
  ok(!strcmp(rc_tui_fmt_unit(&utf8, "m/s^2"), "m/s\u00b2") &&
         !strcmp(rc_tui_fmt_unit(&ascii, "m/s^2"), "m/s^2"),
     "m/s^2 is m/s² only where the locale can show it");
}

static void test_comfort(void)
{
  char buf[128];
  /* ISO 2631-1 Annex C bands, spec 6 */
  rc_tui_fmt_comfort(0.2, 60, buf, sizeof buf);
  ok(!strcmp(buf, "not uncomfortable"), "0.2 m/s^2: %s", buf);
  rc_tui_fmt_comfort(0.55, 60, buf, sizeof buf);
  ok(!strcmp(buf, "a little uncomfortable / fairly uncomfortable"), "0.55: both bands (%s)", buf);
  rc_tui_fmt_comfort(0.55, 29, buf, sizeof buf);
  ok(!strcmp(buf, "a little/fairly uncomfortable"), "0.55 in 29 columns: %s", buf);
  rc_tui_fmt_comfort(3.0, 28, buf, sizeof buf);
  ok(!strcmp(buf, "extremely uncomfortable"), "3.0: %s", buf);
  rc_tui_fmt_comfort(2.2, 10, buf, sizeof buf);
  is_int((long)rc_tui_text_width(buf), 10, "cut to the width when nothing shorter fits");
}

static void test_row_text(void)
{
  rc_tui_state s = fresh();
  rc_tui_style utf8 = {true, false}, ascii = {false, false};
  char msg[256], buf[512];
  rc_tui_nudge(&s, factor_row(RC_FACTOR_K_D), 1, 1, msg, sizeof msg);
  rc_tui_fmt_row(&s, &ascii, factor_row(RC_FACTOR_K_D), 49, buf, sizeof buf);
  is_int((long)rc_tui_text_width(buf), 49, "a row is exactly the table's width");
  ok(!strncmp(buf, "k_d ", 4) && strstr(buf, " 39895 N/m ") && strstr(buf, "+1.0%") &&
         strstr(buf, "+0.03"),
     "k_d row: name, 39895 N/m, +1.0%%, level +0.03 (%s)", buf);
  rc_tui_fmt_row(&s, &ascii, factor_row(RC_FACTOR_K_T), 90, buf, sizeof buf);
  ok(strstr(buf, "tyre stiffness (all four)") != NULL, "wide: the whole meaning (%s)", buf);
  rc_tui_fmt_row(&s, &ascii, factor_row(RC_FACTOR_K_T), 49, buf, sizeof buf);
  ok(strstr(buf, "tyre stiffness ") && !strstr(buf, "(all"),
     "narrow: the parenthesis goes first (%s)", buf);
  rc_tui_fmt_row(&s, &ascii, param_row("m_b"), 49, buf, sizeof buf);
  ok(strstr(buf, "body mass ") != NULL, "a parenthesis inside goes too: body mass (%s)", buf);
  rc_tui_fmt_row(&s, &ascii, factor_row(RC_FACTOR_K_SR), 49, buf, sizeof buf);
  ok(strstr(buf, "rear suspension~ ") != NULL, "no blank before the cut mark (%s)", buf);
  rc_tui_fmt_row(&s, &utf8, factor_row(RC_FACTOR_L_D), 49, buf, sizeof buf);
  is_int((long)rc_tui_text_width(buf), 49, "a cut meaning keeps the width (utf8)");
  ok(strstr(buf, "\u2026") != NULL, "and shows the cut with an ellipsis");
  rc_tui_fmt_row(&s, &ascii, kind_row(RC_TUI_ROW_ROAD), 49, buf, sizeof buf);
  ok(strstr(buf, "B  64e-6 m^3") && strstr(buf, "per cycle/m"),
     "road row: class, G_d(n0) and the unit it is per (%s)", buf);
  rc_tui_fmt_row(&s, &utf8, kind_row(RC_TUI_ROW_WEIGHTING), 49, buf, sizeof buf);
  ok(strstr(buf, "Wb") != NULL, "weighting row names Wb");
  rc_tui_fmt_row(&s, &utf8, kind_row(RC_TUI_ROW_BAND), 49, buf, sizeof buf);
  ok(strstr(buf, "0.5-80 Hz") != NULL, "band row: 0.5-80 Hz");
  rc_tui_fmt_row(&s, &utf8, param_row("I_bx"), 49, buf, sizeof buf);
  ok(strstr(buf, "kg m\u00b2") != NULL && rc_tui_text_width(buf) == 49, "I_bx in kg m²");
  rc_tui_fmt_row_header("design factor", 49, buf, sizeof buf);
  is_int((long)rc_tui_text_width(buf), 49, "the header has the rows' width");
  ok(strstr(buf, "value") && strstr(buf, "change") && strstr(buf, "level"), "header: %s", buf);
  rc_tui_state_free(&s);
}

static void test_wrap(void)
{
  char lines[4][64];
  size_t n = rc_tui_wrap("aaa bbb ccc", 7, 4, &lines[0][0], sizeof lines[0]);
  ok(n == 2 && !strcmp(lines[0], "aaa bbb") && !strcmp(lines[1], "ccc"), "wrap at blanks");
  n = rc_tui_wrap("aaa bbb ccc", 7, 1, &lines[0][0], sizeof lines[0]);
  ok(n == 1 && !strcmp(lines[0], "aaa..."), "out of lines: ends with ... (%s)", lines[0]);
  n = rc_tui_wrap("abcdefghij", 4, 4, &lines[0][0], sizeof lines[0]);
  ok(n == 3 && !strcmp(lines[0], "abcd") && !strcmp(lines[2], "ij"), "a long word is cut");
}

static void test_layout(void)
{
  rc_tui_layout l;
  rc_tui_layout_compute(24, 80, false, &l);
  ok(!l.too_small, "80x24 is enough");
  const rc_tui_rect *r[] = {&l.title, &l.table, &l.summary, &l.ride, &l.effects, &l.psd, &l.status, &l.keys};
  int inside = 1, apart = 1;
  for (size_t i = 0; i < 8; ++i) {
    inside &= rc_tui_rect_inside(r[i], 24, 80) && r[i]->h > 0 && r[i]->w > 0;
    for (size_t j = 0; j < i; ++j)
      apart &= !rc_tui_rect_overlap(r[i], r[j]);
  }
  ok(inside, "80x24: every region on the screen");
  ok(apart, "80x24: no two regions overlap");
  ok(l.table.h >= 19, "the design table shows its 18 rows and a header (%d)", l.table.h);
  ok(l.table.w >= 49 && l.ride.w >= 30, "table 49 columns, results 30 (%d, %d)", l.table.w, l.ride.w);
  ok(l.effects_rows >= 4 && l.psd.h >= 6 && l.summary.h >= 2,
     "room for 4 ranked factors, a 6-row PSD, a 2-line summary");
  ok(l.status.y == 22 && l.keys.y == 23, "status and key lines at the bottom");
  rc_tui_layout_compute(24, 80, true, &l);
  ok(l.modes.h >= 2 + 13 && l.effects.h == 0 && rc_tui_rect_inside(&l.modes, 24, 80) &&
         !rc_tui_rect_overlap(&l.modes, &l.ride),
     "modes: 13 modes, a title and a header in place of effects and PSD");
  rc_tui_layout_compute(20, 60, false, &l);
  ok(l.too_small, "60x20 is too small");
  rc_tui_layout_compute(24, 79, false, &l);
  ok(l.too_small, "79x24 is too small");
  rc_tui_layout_compute(23, 80, false, &l);
  ok(l.too_small, "80x23 is too small");
  rc_tui_layout_compute(60, 200, false, &l);
  const rc_tui_rect *big[] = {&l.title, &l.table, &l.summary, &l.ride, &l.effects, &l.psd, &l.status, &l.keys};
  inside = 1, apart = 1;
  for (size_t i = 0; i < 8; ++i) {
    inside &= rc_tui_rect_inside(big[i], 60, 200);
    for (size_t j = 0; j < i; ++j)
      apart &= !rc_tui_rect_overlap(big[i], big[j]);
  }
  ok(inside && apart, "200x60: inside and apart");
  ok(l.table.w == 32 + 36 && l.both_psd && l.effects_rows == 13,
     "200x60: whole meanings, both PSDs, all 13 factors ranked");
}

static void test_plot(void)
{
  rc_tui_plot pl;
  double f[64], flat[64], slope[64];
  for (int i = 0; i < 64; ++i) {
    f[i] = 0.5 * pow(160, i / 63.0);
    flat[i] = 1e-2;
    slope[i] = 1e-1 * pow(f[i] / 0.5, -1);   /* a decade down per decade of f */
  }
  rc_tui_plot_render(&pl, 20, 4, f, flat, NULL, 64);
  is_double_abs(pl.top, -2, 0, "top is the decade at or above the peak, 1e-2");
  int top_row = 1, empty_below = 1;
  for (int c = 0; c < 20; ++c) {
    top_row &= pl.now[c] != 0;
    for (int r = 1; r < 4; ++r)
      empty_below &= pl.now[r * 20 + c] == 0;
  }
  ok(top_row && empty_below, "a flat PSD at the top decade is one line of dots in the top row");
  rc_tui_plot_render(&pl, 20, 4, f, slope, flat, 64);
  is_double_abs(pl.top, -1, 0, "the larger curve sets the top, 1e-1");
  /* log10(160) = 2.204 decades of 4 over 16 dot rows: the last dot in row 8.8,
   * cell row 2 */
  ok(pl.now[0] != 0 && pl.now[2 * 20 + 19] != 0 && pl.now[3 * 20 + 19] == 0,
     "1/f from 1e-1 falls 2.2 of 4 decades: top-left cell to row 2 at the right");
  /* f^-1 over 160:1 spans 2.2 decades = 0.55 of 16 dot rows: continuous */
  int gaps = 0;
  for (int c = 0; c < 20; ++c) {
    int any = 0;
    for (int r = 0; r < 4; ++r)
      any |= pl.now[r * 20 + c];
    gaps += !any;
  }
  is_int(gaps, 0, "the curve has a dot in every column");
  rc_tui_style utf8 = {true, false}, ascii = {false, false};
  char cell[8];
  memset(pl.now, 0, sizeof pl.now);
  memset(pl.base, 0, sizeof pl.base);
  pl.now[0] = 0x01 | 0x08;
  rc_tui_plot_cell(&pl, &utf8, 0, 0, cell, sizeof cell);
  ok(!strcmp(cell, "\xe2\xa0\x89"), "top dots of both columns: U+2809");
  rc_tui_plot_cell(&pl, &ascii, 0, 0, cell, sizeof cell);
  ok(!strcmp(cell, "'"), "ASCII: top of the cell is '");
  pl.now[0] = 0x40 | 0x80;
  rc_tui_plot_cell(&pl, &ascii, 0, 0, cell, sizeof cell);
  ok(!strcmp(cell, "."), "ASCII: bottom of the cell is .");
  pl.now[0] = 0;
  rc_tui_plot_cell(&pl, &utf8, 0, 0, cell, sizeof cell);
  ok(!strcmp(cell, " "), "an empty cell is a blank");
}

static void test_file(void)
{
  rc_tui_state s = fresh();
  char msg[256];
  rc_tui_set_text(&s, factor_row(RC_FACTOR_K_D), "39895.123456789", msg, sizeof msg);
  rc_tui_set_text(&s, factor_row(RC_FACTOR_L_E), "0.333333333333333", msg, sizeof msg);
  rc_tui_nudge(&s, factor_row(RC_FACTOR_D_E), 1, 1, msg, sizeof msg);
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_SPEED), "72", msg, sizeof msg);
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_ROAD), "C", msg, sizeof msg);
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_WEIGHTING), "wk", msg, sizeof msg);
  rc_tui_set_text(&s, kind_row(RC_TUI_ROW_BAND), "1:50", msg, sizeof msg);
  char *text = rc_tui_file_text(&s.now, "test");
  ok(text != NULL, "file text made");
  rc_params back;
  rc_params_default(&back);
  back.k_d = back.l_e = back.d_e = -1;   /* must be overwritten */
  rc_parse_error err;
  is_int(rc_params_parse(text, strlen(text), &back, &err), RC_OK, "the library reads it back");
  ok(!memcmp(&back, &s.now.params, sizeof back), "every parameter comes back bit for bit");
  int lines = 0;
  for (const char *p = text; (p = strstr(p, " = ")); ++p)
    ++lines;
  is_int(lines, 55 + RC_N_LIMITS, "55 parameter lines and the 5 limits");
  rc_conditions c;
  rc_conditions_default(&c);
  /* field by field: memcmp would compare the padding after `weighting` too, which
   * a struct assignment need not copy (clang does not) */
  const rc_conditions *w = &s.now.cond;
  ok(rc_tui_file_conditions(text, &c) && c.speed_kmh == w->speed_kmh && c.gd0 == w->gd0 &&
         c.waviness == w->waviness && c.weighting == w->weighting && c.f1 == w->f1 &&
         c.f2 == w->f2,
     "the workbench reads its conditions back exactly");
  ok(strstr(text, "--speed 72 --road C --weighting wk --band 1:50") != NULL,
     "the comment gives the eval options for the same numbers");
  rc_conditions d;
  rc_conditions_default(&d);
  ok(!rc_tui_file_conditions("k_d = 1\n", &d), "a plain parameter file has no conditions");
  ok(!rc_tui_file_conditions("# ridecomfort-workbench: speed_kmh=x gd0=1\n", &d),
     "a broken conditions line is ignored");
  free(text);
  /* the vehicle's name survives a save: quoted where a bare name would not read back */
  snprintf(s.now.name, sizeof s.now.name, "%s", "Van \"7\" # long wheelbase");
  text = rc_tui_file_text(&s.now, "test");
  char name[RC_NAME_MAX + 1] = "";
  rc_limits lim;
  rc_limits_default(&lim);
  ok(text && rc_params_parse_named(text, strlen(text), &back, &lim, name, &err) == RC_OK &&
         !strcmp(name, s.now.name),
     "the name entry reads back as written (%s)", name);
  free(text);
  s.now.name[0] = '\0';
  text = rc_tui_file_text(&s.now, "test");
  ok(text && !strstr(text, "\nname ="), "no name, no name line");
  free(text);
  s.now.cond.gd0 = 5e-5;
  s.now.cond.waviness = 2.5;
  char opts[256];
  rc_tui_fmt_options(&s.now.cond, opts, sizeof opts);
  ok(strstr(opts, "--gd0 0.00005 --waviness 2.5") != NULL, "custom road options: %s", opts);
  rc_tui_state_free(&s);
}

static void test_compute(void)
{
  rc_tui_state s = fresh();
  rc_tui_model *m = rc_tui_model_alloc();
  ok(m != NULL, "model workspaces");
  if (!m)
    return;
  char msg[256];
  is_int(rc_tui_compute_ride(m, &s), RC_OK, "ride at the start");
  ok(m->now.seat_rms == m->base.seat_rms && m->now.rail_rms == m->base.rail_rms,
     "at the start the design is its baseline");
  rc_tui_nudge(&s, factor_row(RC_FACTOR_C_SR), 1, 10, msg, sizeof msg);
  rc_tui_compute_ride(m, &s);
  /* independent: the same point evaluated from scratch */
  rc_eval *ev = rc_eval_alloc();
  rc_modal *md = rc_modal_alloc();
  rc_result direct, base;
  rc_eval_run(ev, md, &s.now.params, &s.now.cond, &direct);
  rc_eval_run(ev, md, &s.base.params, &s.base.cond, &base);
  is_double_rel(m->now.seat_rms, direct.seat_rms, 1e-12, "seat after +10 %% c_sr, as eval computes");
  is_double_rel(m->base.seat_rms, base.seat_rms, 1e-12, "baseline kept at the old design");
  ok(m->now.seat_rms != m->base.seat_rms, "the change shows against the baseline");
  rc_tui_compute_psd(m, &s, 100);
  is_double_rel(m->psd_f[0], 0.5, 1e-12, "PSD samples start at f1");
  is_double_rel(m->psd_f[99], 80, 1e-12, "and end at f2");
  is_double_rel(m->psd_f[50] / m->psd_f[49], pow(160, 1 / 99.0), 1e-12, "log-spaced");

  is_int(rc_tui_compute_effects(m, &s), RC_OK, "the 32-run study");
  ok(m->effects.valid && m->effects.n_runs == 32, "valid, 32 runs");
  /* independent of the fit: effect = mean at +1 - mean at -1 (orthogonal design) */
  rc_design *d;
  rc_design_paper(&d);
  double sum_hi[RC_N_FACTORS] = {0}, sum_lo[RC_N_FACTORS] = {0};
  double tyre_hi[RC_N_FACTORS] = {0}, tyre_lo[RC_N_FACTORS] = {0};   /* tyre_load_ratio_1 */
  for (size_t run = 0; run < d->n_runs; ++run) {
    double lv[RC_N_FACTORS];
    rc_params p;
    rc_result r;
    rc_design_factor_levels(d, run, lv);
    rc_factor_apply_all(&s.now.params, lv, 0.3, &p);
    rc_eval_run(ev, md, &p, &s.now.cond, &r);
    for (int f = 0; f < RC_N_FACTORS; ++f) {
      (lv[f] > 0 ? sum_hi : sum_lo)[f] += r.seat_rms;
      (lv[f] > 0 ? tyre_hi : tyre_lo)[f] += r.unweighted[RC_OUT_TYRE_LOAD_RATIO_1];
    }
  }
  is_double_rel(m->effects.effect[RC_TUI_SEAT][RC_FACTOR_C_SR], (sum_hi[RC_FACTOR_C_SR] - sum_lo[RC_FACTOR_C_SR]) / 16,
                1e-9, "seat effect of c_sr = difference of level means");
  is_double_rel(m->effects.effect[RC_TUI_SEAT][RC_FACTOR_K_D], (sum_hi[RC_FACTOR_K_D] - sum_lo[RC_FACTOR_K_D]) / 16,
                1e-9, "seat effect of k_d = difference of level means");
  int perm = 1, seen[RC_N_FACTORS] = {0};
  for (int i = 0; i < RC_N_FACTORS; ++i)
    seen[m->effects.rank[RC_TUI_SEAT][i]]++;
  for (int i = 0; i < RC_N_FACTORS; ++i)
    perm &= seen[i] == 1;
  for (int i = 1; i < RC_N_FACTORS; ++i)
    perm &= fabs(m->effects.effect[0][m->effects.rank[0][i - 1]]) >=
            fabs(m->effects.effect[0][m->effects.rank[0][i]]);
  ok(perm, "seat ranking: every factor once, by decreasing |effect|");
  ok(!strncmp(m->effects.summary[RC_TUI_SEAT], "seat @ 60 km/h", 14) &&
         !strncmp(m->effects.summary[RC_TUI_RAIL], "rail @ 60 km/h", 14),
     "the DOE library's one-line summaries, seat and rail");
  /* key E: another response, fitted from the same runs */
  ok(m->effects.chosen == -1, "seat shown: no third fit");
  s.effects_response = RC_RESP_TYRE_LOAD_RATIO_1;
  is_int(rc_tui_fit_chosen(m, &s), RC_OK, "fit tyre_load_ratio_1 from the study's runs");
  ok(m->effects.chosen == RC_RESP_TYRE_LOAD_RATIO_1, "it is the chosen fit");
  is_double_rel(m->effects.effect[RC_TUI_CHOSEN][RC_FACTOR_K_T],
                (tyre_hi[RC_FACTOR_K_T] - tyre_lo[RC_FACTOR_K_T]) / 16, 1e-9,
                "tyre_load_ratio_1 effect of k_t = difference of level means");
  is_double_rel(m->effects.effect[RC_TUI_CHOSEN][RC_FACTOR_C_SF],
                (tyre_hi[RC_FACTOR_C_SF] - tyre_lo[RC_FACTOR_C_SF]) / 16, 1e-9,
                "tyre_load_ratio_1 effect of c_sf = difference of level means");
  is_double_rel(m->effects.effect[RC_TUI_SEAT][RC_FACTOR_K_D],
                (sum_hi[RC_FACTOR_K_D] - sum_lo[RC_FACTOR_K_D]) / 16, 1e-9, "seat's fit kept");
  s.effects_response = RC_RESP_RAIL;
  rc_tui_fit_chosen(m, &s);
  ok(m->effects.chosen == -1, "rail: seat and rail again, no third fit");
  rc_design_free(d);
  rc_eval_free(ev);
  rc_modal_free(md);
  rc_tui_model_free(m);
  rc_tui_state_free(&s);
}

/* Tab completion in a directory made here, and which files count as shipped. */
static void test_files(void)
{
  char dir[] = "/tmp/rc-tui-files-XXXXXX";
  if (!mkdtemp(dir)) {
    for (int i = 0; i < 4; ++i)
      printf("ok %d - file names # SKIP no temporary directory\n", ++tap_count);
    return;
  }
  char path[512], matches[256];
  static const char *const names[] = {"alpha.params", "alps.params", "beta.params"};
  for (size_t i = 0; i < 3; ++i) {
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    FILE *f = fopen(path, "w");
    if (f)
      fclose(f);
  }
  snprintf(path, sizeof path, "%s/al", dir);
  size_t n = rc_tui_complete_path(path, sizeof path, matches, sizeof matches);
  char want[512];
  snprintf(want, sizeof want, "%s/alp", dir);
  ok(n == 2 && !strcmp(path, want) && !strcmp(matches, "alpha.params  alps.params"),
     "two matches: their common start 'alp', both listed (%s)", matches);
  snprintf(path, sizeof path, "%s/b", dir);
  n = rc_tui_complete_path(path, sizeof path, matches, sizeof matches);
  snprintf(want, sizeof want, "%s/beta.params", dir);
  ok(n == 1 && !strcmp(path, want), "one match: the whole name");
  for (size_t i = 0; i < 3; ++i) {
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    remove(path);
  }
  remove(dir);
  ok(rc_tui_shipped_file("share/vehicles/suv.params") && rc_tui_shipped_file("") &&
         !rc_tui_shipped_file("design.params"),
     "share/vehicles/ and the built-in vehicle are shipped, design.params is not");
  setenv("HOME", "/home/x", 1);
  snprintf(path, sizeof path, "~/a.params");
  rc_tui_expand_tilde(path, sizeof path);
  ok(!strcmp(path, "/home/x/a.params"), "~/a.params is under HOME");
}

/* Tab over a list of names (the response prompt), and the scenario keeping the
 * main effects' response. */
static void test_complete_word(void)
{
  static const char *const names[] = {"seat", "tyre_load_1", "tyre_load_ratio_1",
                                      "tyre_load_ratio_2", "travel_1"};
  char common[64] = "", matches[128];
  size_t n = rc_tui_complete_word(names, 5, "tyre_load_r", common, sizeof common, matches,
                                  sizeof matches);
  ok(n == 2 && !strcmp(common, "tyre_load_ratio_") &&
         !strcmp(matches, "tyre_load_ratio_1  tyre_load_ratio_2"),
     "two names: their common start, both listed (%s)", matches);
  n = rc_tui_complete_word(names, 5, "tr", common, sizeof common, matches, sizeof matches);
  ok(n == 1 && !strcmp(common, "travel_1") && !matches[0], "one name: whole, no list");
  n = rc_tui_complete_word(names, 5, "tyre_load_", common, sizeof common, matches, sizeof matches);
  ok(n == 3 && !strcmp(common, "tyre_load_"), "a prefix that is already common stays (%zu)", n);
  strcpy(common, "kept");
  n = rc_tui_complete_word(names, 5, "x", common, sizeof common, matches, sizeof matches);
  ok(n == 0 && !strcmp(common, "kept") && !matches[0], "no name: nothing changed");

  rc_tui_state s = fresh(), back = fresh();
  s.effects_response = RC_RESP_TRAVEL_1;
  char *text = rc_tui_scenario_text(&s, "test");
  ok(text && strstr(text, " effects=travel_1\n") && rc_tui_file_scenario(text, &back) &&
         back.effects_response == RC_RESP_TRAVEL_1,
     "a scenario keeps the effects' response (travel_1)");
  free(text);
  s.effects_response = RC_RESP_SEAT;
  text = rc_tui_scenario_text(&s, "test");
  ok(text && !strstr(text, "effects="), "seat, the default, is not written");
  free(text);
  rc_tui_state_free(&s);
  rc_tui_state_free(&back);
}

int main(void)
{
  gsl_set_error_handler_off();
  test_rows();
  test_nudges();
  test_typed();
  test_history();
  test_line();
  test_numbers();
  test_comfort();
  test_row_text();
  test_wrap();
  test_layout();
  test_plot();
  test_file();
  test_compute();
  test_files();
  test_complete_word();
  return done_testing();
}
