ACLOCAL_AMFLAGS = -I m4
AM_CFLAGS = -std=c11 -Wall -Wextra -Wshadow $(SANITIZER_FLAGS)
AM_LDFLAGS = $(SANITIZER_FLAGS)
AM_CPPFLAGS = -I$(top_srcdir)/src -DRC_PKGDATADIR='"$(pkgdatadir)"'

# ------------------------------------------------------------- core library
# No I/O, no UI, no globals: everything links this.
noinst_LIBRARIES = src/librc.a
src_librc_a_CFLAGS = $(AM_CFLAGS) $(GSL_CFLAGS) $(NLOPT_CFLAGS) $(OPENMP_CFLAGS)
src_librc_a_SOURCES = \
	src/rc.h src/param_table.h src/weighting_table.h src/lapack.h src/modal_priv.h \
	src/status.c \
	src/param.c \
	src/factor.c \
	src/model.c \
	src/modal.c \
	src/static.c \
	src/road.c \
	src/weight.c \
	src/eval.c \
	src/health.c
# issue 15: where a_w comes from (band, mode and input splits)
src_librc_a_SOURCES += src/breakdown.h src/breakdown.c
# issue 10: known answers (ridecomfort validate) and the brute-force reference
src_librc_a_SOURCES += src/validate.c src/xerbla.c
# issue 9: the one sharded parallel loop of the studies (DOE, sweep, sensitivity)
src_librc_a_SOURCES += src/shard.h src/shard.c

# The library's study runner uses OpenMP, so everything linking it needs the flag.
RC_LIBS = src/librc.a $(NLOPT_LIBS) $(GSL_LIBS) $(LAPACK_LIBS) -lm $(OPENMP_CFLAGS)

# ------------------------------------------------------------------ program
bin_PROGRAMS = src/ridecomfort
src_ridecomfort_SOURCES = \
	src/main.c \
	src/cli.h src/cli.c \
	src/cli_io.h src/cli_io.c \
	src/cli_eval.c
src_ridecomfort_SOURCES += src/cli_validate.c
src_ridecomfort_CFLAGS = $(AM_CFLAGS) $(NCURSESW_CFLAGS) $(OPENMP_CFLAGS)
src_ridecomfort_LDADD = $(RC_LIBS) $(NCURSESW_LIBS)

vehiclesdir = $(pkgdatadir)/vehicles
dist_vehicles_DATA = share/vehicles/suv.params

# -------------------------------------------------------------------- man
dist_man_MANS = man/ridecomfort.1 man/ridecomfort-params.5

# Regenerate the parameter man page from the table (a test checks it is current).
# The name lists of ridecomfort(1) are filled from the tables the same way.
noinst_PROGRAMS = src/gen-params-man src/gen-man-lists
src_gen_params_man_SOURCES = src/gen_params_man.c
src_gen_params_man_LDADD = $(RC_LIBS)
src_gen_man_lists_SOURCES = src/gen_man_lists.c
src_gen_man_lists_LDADD = $(RC_LIBS)
man: src/gen-params-man$(EXEEXT) src/gen-man-lists$(EXEEXT)
	src/gen-params-man$(EXEEXT) > $(srcdir)/man/ridecomfort-params.5
	src/gen-man-lists$(EXEEXT) < $(srcdir)/man/ridecomfort.1 > $(srcdir)/man/ridecomfort.1.tmp && \
	  mv $(srcdir)/man/ridecomfort.1.tmp $(srcdir)/man/ridecomfort.1
.PHONY: man

# ------------------------------------------------------------------ tests
TEST_EXTENSIONS = .sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
SH_LOG_DRIVER = $(LOG_DRIVER)
AM_TESTS_ENVIRONMENT = \
	RC_BIN='$(abs_top_builddir)/src/ridecomfort$(EXEEXT)'; \
	RC_GEN_MAN='$(abs_top_builddir)/src/gen-params-man$(EXEEXT)'; \
	RC_GEN_LISTS='$(abs_top_builddir)/src/gen-man-lists$(EXEEXT)'; \
	RC_SRCDIR='$(abs_top_srcdir)'; \
	export RC_BIN RC_GEN_MAN RC_GEN_LISTS RC_SRCDIR;

TAP_C_TESTS = \
	tests/test-param \
	tests/test-model \
	tests/test-modal \
	tests/test-road \
	tests/test-weight \
	tests/test-eval
TAP_SHELL_TESTS = tests/validate.sh \
	tests/cli.sh \
	tests/io.sh \
	tests/man.sh

check_PROGRAMS = $(TAP_C_TESTS)
TESTS = $(TAP_C_TESTS) $(TAP_SHELL_TESTS)
TEST_LDADD = $(RC_LIBS)
tests_test_param_LDADD = $(TEST_LDADD)
tests_test_model_LDADD = $(TEST_LDADD)
tests_test_modal_LDADD = $(TEST_LDADD)
tests_test_road_LDADD = $(TEST_LDADD)
tests_test_weight_LDADD = $(TEST_LDADD)
tests_test_eval_LDADD = $(TEST_LDADD)
EXTRA_DIST = bootstrap build-aux/packages.sh tests/tap.h tests/fixtures.h tests/tap.sh $(TAP_SHELL_TESTS) \
	README.md BENCHMARKS.md

# Each feature adds to the lists above from its own section below, with +=:
#   src_librc_a_SOURCES += ...   (core library: no I/O, no curses)
#   src_ridecomfort_SOURCES += ...
#   TAP_C_TESTS += ... / TAP_SHELL_TESTS += ...   and tests_<name>_LDADD = $(TEST_LDADD)
#   dist_man_MANS += ... / EXTRA_DIST += ...

# ---------------------------------------------------------- weighting (W)

# ---------------------------------------------------------------- DOE (D)
src_librc_a_SOURCES += src/doe.h src/response_table.h src/design.c src/analysis.c src/study.c
src_ridecomfort_SOURCES += src/cli_study.h src/cli_study.c src/cli_table.c \
	src/cli_design.c src/cli_doe.c src/cli_analyze.c
TAP_C_TESTS += tests/test-design tests/test-analysis tests/test-study
TAP_SHELL_TESTS += tests/doe.sh
tests_test_design_LDADD = $(TEST_LDADD)
tests_test_analysis_LDADD = $(TEST_LDADD)
tests_test_study_LDADD = $(TEST_LDADD)
EXTRA_DIST += tests/paper_table1.h
# The paper's Table 1 as printed, for analyze (the man page's example) and the tests.
dist_pkgdata_DATA = share/paper-table1.csv
dist_man_MANS += man/ridecomfort.7

# ------------------------------------------------------------- plots (P)
# buf.c and plot.c build text (pure, in the library); gnuplot.c is the only file
# that spawns.
src_librc_a_SOURCES += src/buf.h src/buf.c src/plot.h src/plot.c
src_ridecomfort_SOURCES += src/gnuplot.h src/gnuplot.c src/cli_figure.h src/cli_figure.c \
	src/cli_figure_priv.h src/cli_plot_freq.c src/cli_plot_speed.c src/cli_plot_doe.c \
	src/cli_plot.c src/cli_report.c
# the report as a deliverable (issue 15): one document, summary.md and report.html;
# provenance.c gives every output its version, command line, parameter hash and date
src_ridecomfort_SOURCES += src/provenance.h src/provenance.c src/report.h src/report_doc.h \
	src/report_doc.c src/report_levers.c src/report_paper.c src/report_breakdown.c \
	src/report_audit.c
src_ridecomfort_LDADD += $(NETTLE_LIBS)
src_ridecomfort_CFLAGS += $(NETTLE_CFLAGS)
TAP_SHELL_TESTS += tests/report.sh tests/report-html.sh
TAP_C_TESTS += tests/test-report-doc
tests_test_report_doc_SOURCES = tests/test-report-doc.c src/report_doc.c src/cli_io.c
tests_test_report_doc_CFLAGS = $(AM_CFLAGS) $(NETTLE_CFLAGS)
tests_test_report_doc_LDADD = $(TEST_LDADD) $(NETTLE_LIBS)
TAP_C_TESTS += tests/test-plot
tests_test_plot_LDADD = $(TEST_LDADD)
TAP_SHELL_TESTS += tests/plot.sh tests/plot-style.sh
EXTRA_DIST += tests/golden/figure.gp

# ---------------------------------------------------------- workbench (T)
# tui.c and its panels (tui_app.h) are the only files with curses; state, compute and format link without it.
TUI_PURE = src/tui.h src/tui_state.c src/tui_rows.c src/tui_line.c src/tui_compute.c src/tui_format.c src/tui_scenario.c src/tui_raster.c src/tui_files.c
src_ridecomfort_SOURCES += $(TUI_PURE) src/tui_app.h src/tui.c src/tui_draw.c src/tui_effects.c src/tui_psd.c src/tui_prompt.c src/tui_session.c src/tui_edit.c src/tui_replay.c src/tui_ride.c src/tui_triangle.c src/tui_matrix.c src/tui_compare.c src/tui_optimize.c src/tui_event.c src/tui_audit.c src/tui_breakdown.c src/tui_sobol.c src/cli_tui.c
TAP_C_TESTS += tests/test-tui
tests_test_tui_SOURCES = tests/test-tui.c $(TUI_PURE)
tests_test_tui_LDADD = $(TEST_LDADD)
TAP_SHELL_TESTS += tests/tui.sh tests/tui-findings.sh tests/tui-panels.sh tests/tui-effects.sh
TAP_SHELL_TESTS += tests/tui-sobol.sh tests/tui-compare-png.sh
EXTRA_DIST += tests/tui-lib.sh
# Key-to-redraw benchmark (BENCHMARKS.md): replays a key script in tmux at 80x24.
bench-tui: src/ridecomfort$(EXEEXT)
	RC_BIN=src/ridecomfort$(EXEEXT) $(SHELL) $(srcdir)/tests/tui-bench.sh
.PHONY: bench-tui
EXTRA_DIST += tests/tui-bench.sh tests/tui-bench.keys tests/tui-bench-panels.keys tests/tui-bench-sobol.keys tests/tui-bench-effects.keys

# ----------------------------------------- state space, 4-poster (S)
src_librc_a_SOURCES += src/fourposter.h src/fourposter.c src/calibrate.h src/calibrate.c
src_ridecomfort_SOURCES += src/cli_rig.h src/cli_rig.c src/cli_fourposter.c src/cli_calibrate.c
TAP_C_TESTS += tests/test-statespace tests/test-fourposter tests/test-calibrate
tests_test_statespace_LDADD = $(TEST_LDADD)
tests_test_fourposter_LDADD = $(TEST_LDADD)
tests_test_calibrate_LDADD = $(TEST_LDADD)
TAP_C_TESTS += tests/test-unloaded
tests_test_unloaded_LDADD = $(TEST_LDADD)
TAP_C_TESTS += tests/test-rail
tests_test_rail_LDADD = $(TEST_LDADD)
TAP_SHELL_TESTS += tests/fourposter.sh

# ------------------------------------------ optimise, goal seek, sweep (O)
src_librc_a_SOURCES += src/optimize.h src/optimize.c src/sweep.c
TAP_C_TESTS += tests/test-optimize
TAP_SHELL_TESTS += tests/optimize.sh tests/sweep.sh tests/plot-vary.sh
TAP_SHELL_TESTS += tests/progress.sh
tests_test_optimize_LDADD = $(TEST_LDADD)
src_ridecomfort_SOURCES += src/cli_vary.h src/cli_vary.c src/cli_optimize.c src/cli_sweep.c \
	src/cli_plot_vary.c

# ------------------------------------------- driving a road (issue 13)
src_librc_a_SOURCES += src/drive.h src/profile.c src/drive.c src/timeweight.c src/dose.c \
	src/iri.c
src_ridecomfort_SOURCES += src/cli_road.h src/cli_road.c src/cli_drive.c \
	src/cli_profile.c src/cli_plot_road.c
TAP_C_TESTS += tests/test-drive
TAP_SHELL_TESTS += tests/drive.sh
TAP_SHELL_TESTS += tests/corrections.sh
profilesdir = $(pkgdatadir)/profiles
dist_profiles_DATA = share/profiles/sample-class-c-hump.csv
tests_test_drive_LDADD = $(TEST_LDADD)

# ------------------------------------------------------------------ bench
EXTRA_PROGRAMS = src/rc-bench
src_rc_bench_SOURCES = src/bench.c
src_rc_bench_LDADD = $(RC_LIBS)
bench: src/rc-bench$(EXEEXT)
	src/rc-bench$(EXEEXT)
.PHONY: bench
CLEANFILES = $(EXTRA_PROGRAMS)

# ------------------------------------------------------ CI, test quality (C)
# The loop checks of man.sh and tui.sh, run against broken copies, must fail.
TAP_SHELL_TESTS += tests/broken.sh
EXTRA_DIST += build-aux/fresh-debian.sh .ci/run
# A decimal-comma locale for the tests, built with localedef when the machine has
# none (a minimal Debian has only C and C.UTF-8); test-plot finds it via LOCPATH.
check_DATA = tests/locale.stamp
tests/locale.stamp:
	$(AM_V_GEN)rm -rf tests/locale && $(MKDIR_P) tests/locale && \
	{ localedef -i de_DE -f UTF-8 tests/locale/de_DE.UTF-8 >/dev/null 2>&1 || \
	  echo "note: localedef could not build de_DE.UTF-8; the decimal-comma tests skip"; } && \
	touch $@
AM_TESTS_ENVIRONMENT += RC_TEST_LOCPATH='$(abs_top_builddir)/tests/locale'; export RC_TEST_LOCPATH;
clean-ci:
	rm -rf tests/locale tests/locale.stamp
.PHONY: clean-ci

# ---------------------------------------------------------- fuzzing (C)
# `make fuzz` builds libFuzzer targets with clang, ASan and UBSan, one a reader:
# tests/fuzz/fuzz-<target>; `make fuzz-run FUZZ_SECONDS=N` runs each for N seconds
# from its corpus (new inputs under tests/fuzz/work/, crashes under
# tests/fuzz/found/). `make check` replays every corpus with the normal compiler.
FUZZ_TARGETS = params csv design table merge rig
FUZZ_CC = clang
FUZZ_CFLAGS = -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined \
	-fno-sanitize-recover=undefined
FUZZ_SECONDS = 60
FUZZ_CPPFLAGS = $(DEFS) $(DEFAULT_INCLUDES) $(AM_CPPFLAGS) $(GSL_CFLAGS) $(NLOPT_CFLAGS) $(NCURSESW_CFLAGS) $(NETTLE_CFLAGS)
FUZZ_LIBS = $(NLOPT_LIBS) $(GSL_LIBS) $(LAPACK_LIBS) $(NCURSESW_LIBS) $(NETTLE_LIBS) -lm
fuzz:
	@$(MKDIR_P) tests/fuzz/obj
	@set -e; objs=""; \
	for f in $(src_librc_a_SOURCES) $(src_ridecomfort_SOURCES) tests/fuzz/fuzz_io.c; do \
	  case $$f in *.c) ;; *) continue ;; esac; \
	  o=tests/fuzz/obj/`echo $$f | tr / _`.o; \
	  if test ! -f $$o || test $(srcdir)/$$f -nt $$o; then \
	    echo "  FUZZCC   $$f"; \
	    $(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link $(FUZZ_CPPFLAGS) \
	      -Dmain=rc_main_unused -c -o $$o $(srcdir)/$$f; \
	  fi; \
	  objs="$$objs $$o"; \
	done; \
	for t in $(FUZZ_TARGETS); do \
	  echo "  FUZZLD   tests/fuzz/fuzz-$$t"; \
	  $(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer $(FUZZ_CPPFLAGS) -o tests/fuzz/fuzz-$$t \
	    $(srcdir)/tests/fuzz/fuzz_$$t.c $$objs $(FUZZ_LIBS); \
	done
fuzz-run: fuzz
	@found=""; for t in $(FUZZ_TARGETS); do \
	  $(MKDIR_P) tests/fuzz/work/$$t tests/fuzz/found/$$t; \
	  echo "fuzz-$$t: $(FUZZ_SECONDS) s"; \
	  tests/fuzz/fuzz-$$t -max_total_time=$(FUZZ_SECONDS) -close_fd_mask=2 -print_final_stats=1 \
	    -artifact_prefix=tests/fuzz/found/$$t/ tests/fuzz/work/$$t $(srcdir)/tests/fuzz/$$t || \
	    found="$$found $$t"; \
	done; \
	test -z "$$found" || { echo "fuzz-run: findings under tests/fuzz/found/ for:$$found"; exit 1; }
clean-fuzz:
	rm -rf tests/fuzz/obj tests/fuzz/work tests/fuzz/found
	for t in $(FUZZ_TARGETS); do rm -f tests/fuzz/fuzz-$$t; done
clean-local: clean-ci clean-fuzz
.PHONY: fuzz fuzz-run clean-fuzz

# The replay drivers: the same targets, a main that feeds them the corpus files.
# The command-level targets link the program's commands (its main renamed away).
check_LIBRARIES = tests/fuzz/libcli.a
tests_fuzz_libcli_a_SOURCES = $(src_ridecomfort_SOURCES)
tests_fuzz_libcli_a_CPPFLAGS = $(AM_CPPFLAGS) -Dmain=rc_main_unused
tests_fuzz_libcli_a_CFLAGS = $(src_ridecomfort_CFLAGS)
FUZZ_REPLAY = tests/fuzz/replay.c tests/fuzz/fuzz.h
FUZZ_CLI_LDADD = tests/fuzz/libcli.a $(RC_LIBS) $(NCURSESW_LIBS) $(NETTLE_LIBS)
check_PROGRAMS += tests/fuzz/replay-params tests/fuzz/replay-csv tests/fuzz/replay-design tests/fuzz/replay-table \
	tests/fuzz/replay-merge tests/fuzz/replay-rig
tests_fuzz_replay_params_SOURCES = $(FUZZ_REPLAY) tests/fuzz/fuzz_params.c
tests_fuzz_replay_params_LDADD = $(TEST_LDADD)
tests_fuzz_replay_csv_SOURCES = $(FUZZ_REPLAY) tests/fuzz/fuzz_csv.c tests/fuzz/fuzz_io.c
tests_fuzz_replay_csv_LDADD = $(FUZZ_CLI_LDADD)
tests_fuzz_replay_design_SOURCES = $(FUZZ_REPLAY) tests/fuzz/fuzz_design.c tests/fuzz/fuzz_io.c
tests_fuzz_replay_design_LDADD = $(FUZZ_CLI_LDADD)
tests_fuzz_replay_table_SOURCES = $(FUZZ_REPLAY) tests/fuzz/fuzz_table.c tests/fuzz/fuzz_io.c
tests_fuzz_replay_table_LDADD = $(FUZZ_CLI_LDADD)
tests_fuzz_replay_merge_SOURCES = $(FUZZ_REPLAY) tests/fuzz/fuzz_merge.c tests/fuzz/fuzz_io.c
tests_fuzz_replay_merge_LDADD = $(FUZZ_CLI_LDADD)
tests_fuzz_replay_rig_SOURCES = $(FUZZ_REPLAY) tests/fuzz/fuzz_rig.c tests/fuzz/fuzz_io.c
tests_fuzz_replay_rig_LDADD = $(FUZZ_CLI_LDADD)
TAP_SHELL_TESTS += tests/fuzz.sh
AM_TESTS_ENVIRONMENT += RC_FUZZ_TARGETS='$(FUZZ_TARGETS)'; RC_BUILDDIR='$(abs_top_builddir)'; \
	export RC_FUZZ_TARGETS RC_BUILDDIR;
EXTRA_DIST += tests/fuzz/params tests/fuzz/csv tests/fuzz/design tests/fuzz/table tests/fuzz/merge tests/fuzz/rig

# ------------------------------------------ global sensitivity (issue 14)
src_librc_a_SOURCES += src/sensitivity.h src/sensitivity.c
TAP_C_TESTS += tests/test-sensitivity
tests_test_sensitivity_LDADD = $(TEST_LDADD)
src_ridecomfort_SOURCES += src/cli_sensitivity.h src/cli_sensitivity.c src/cli_sensitivity_study.c \
	src/cli_sensitivity_emit.c src/cli_sensitivity_merge.c
TAP_SHELL_TESTS += tests/sensitivity.sh
src_librc_a_SOURCES += src/audit.h src/audit.c
TAP_C_TESTS += tests/test-audit
tests_test_audit_LDADD = $(TEST_LDADD)
src_ridecomfort_SOURCES += src/cli_audit.c
TAP_SHELL_TESTS += tests/audit.sh
src_ridecomfort_SOURCES += src/cli_plot_sens.c
# ------------------------------------- comfort, road holding, working space (issue 11)
TAP_C_TESTS += tests/test-triangle
tests_test_triangle_LDADD = $(TEST_LDADD)
# ------------------------------------------ where a_w comes from (issue 15)
TAP_C_TESTS += tests/test-breakdown
src_ridecomfort_SOURCES += src/cli_breakdown.h src/cli_breakdown.c
src_ridecomfort_SOURCES += src/cli_plot_breakdown.h src/cli_plot_breakdown.c
TAP_SHELL_TESTS += tests/breakdown.sh
tests_test_breakdown_LDADD = $(TEST_LDADD)
