#!/bin/sh
# The workbench's second pass (issue 16, and the workbench items of issue 10), each
# finding driven in tmux at 80x24 as a user would meet it. Expected values are worked
# by hand from the shipped vehicle (k_d = 39500 N/m, k_t = 320000 N/m, m_b = 1700 kg).
. "${RC_SRCDIR:-.}/tests/tui-lib.sh"
# each finding from a clean slate: no recovery file of an earlier session offered

# ------------------- 1: a saved scenario reopens exactly (tui -p FILE)
fresh -- tui
wait_for 'design factor'
keys G k k k k '>' j + + j j +                 # 70 km/h, road D, (coherence), Wk
keys j Enter C-u 1:50 Enter                    # band 1-50 Hz
wait_for '70 km/h, road D, Wk'
keys b                                         # the baseline: these conditions
keys g j j j j j j j +                         # k_d +1 %: 39895 N/m
wait_for '^k_d .* 39895 N/m +\+1\.0%'
keys s C-u "$tmp/scen.params" Enter
wait_for 'saved .*scen.params'
keys q
wait_file status
fresh -- tui -p "$tmp/scen.params"
wait_for 'design factor'
wait_for '70 km/h, road D, Wk'; ok $? "1: -p FILE reopens at its conditions (70 km/h, road D, Wk)"
wait_for '1-50 Hz'; ok $? "1: and its band (1-50 Hz)"
wait_for '^k_d .* 39895 N/m +\+1\.0%'; ok $? "1: the baseline came back: k_d reads +1.0 %"
wait_for '^k_d: '; ok $? "1: the selected row is k_d again"
! on_screen '\[modified\]'; ok $? "1: and it is not [modified] (the title is drawn: it has the speed)"
keys q
fresh -- tui -p "$tmp/scen.params" --speed 90
wait_for 'design factor'
wait_for '90 km/h'; ok $? "1: a --speed on the command line wins over the file's"
keys q y

# ------------------------------- 2: a y/n question takes only its answers
fresh -- tui
wait_for 'design factor'
keys +
wait_for '^k_t .*\+1\.0%'
keys o
wait_for 'open another file over them'
keys p a r a m s                               # typed as if a file name were asked for
settle
wait_for 'ignored: answer y/n'; ok $? "2: a key that is not y/n is ignored with a hint"
wait_for 'open another file over them'; ok $? "2: the question stays open"
keys Escape
wait_for 'nothing opened'; ok $? "2: Esc answers no"
[ ! -e arams ] && wait_for '^k_t .*\+1\.0%' && wait_for 'Main effects' && wait_for 'design factor'
ok $? "2: nothing typed behind the question ran (no arams/, no view or mass change)"
keys q
wait_for 'quit without saving'
keys x
settle
[ ! -s status ] && wait_for 'ignored'; ok $? "2: q then x neither quits nor stays silently"
keys y
wait_file status; [ "$(cat status)" = 0 ]; ok $? "2: y quits"

# ------------- 3: the selected factor's own effect, whatever its rank
fresh -- tui
wait_for 'seat @ 60 km/h: significant'
keys G k k k k k                               # d_e, the last factor
wait_for '^d_e: seat [+-][0-9]\.[0-9]{4} t -?[0-9]+\.[0-9] (not )?significant, rail [+-][0-9]\.[0-9]{4} t -?[0-9]+\.[0-9] (not )?significant'
ok $? "3: on d_e the status line gives its seat and rail effect, t and significance"
keys g
wait_for '^k_t: seat \+0\.[0-9]{4} t [0-9]+\.[0-9] significant'
ok $? "3: k_t, the strongest on the seat: positive and significant"
keys q

# ---------------- 5: undo and redo say what they did, and go to the row
fresh -- tui
wait_for 'design factor'
keys j j j j j j j - - -                       # k_d 39500 - 3 x 395 = 38315
wait_for '^k_d .* 38315 N/m'
keys g u
wait_for 'undid k_d 38315 -> 39500 N/m'; ok $? "5: u says what it undid (k_d 38315 -> 39500 N/m)"
wait_for '^k_d .* 39500 N/m'; ok $? "5: three nudges of one row were one undo step"
keys j
wait_for '^c_d: '; ok $? "5: and the cursor went to k_d (j from there reaches c_d)"
keys C-r
wait_for 'redid k_d 39500 -> 38315 N/m'; ok $? "5: C-r says what it redid"
keys u u
wait_for 'nothing to undo'; ok $? "5: nothing more to undo"
keys q

# ----------------- 4: the baseline is visible, with every difference
fresh -- tui
wait_for 'design factor'
eventually title_has 'base: session start, 0 diff'; ok $? "4: the title says what the baseline is"
keys j j j j j j j +                           # k_d +1 %
keys a j j j j j j j j j j j j j +             # the all view: k_t1, not a design factor
wait_for '^k_t1 .*\+1\.0%'
eventually title_has 'base: session start, 2 diff'; ok $? "4: and how many parameters differ (2)"
keys d
wait_for 'Differs from the baseline'
wait_for '^k_d +39500 -> 39895 +N/m +\+1\.0%'; ok $? "4: d lists k_d 39500 -> 39895 N/m +1.0 %"
wait_for '^k_t1 +320000 -> 323200 +N/m +\+1\.0%'; ok $? "4: and k_t1, a parameter outside the 13 factors"
keys q a m
wait_for 'Modes: now and baseline'
wait_for '│ ?[0-9]+ +[0-9]+\.[0-9]{2} +[0-9]+\.[0-9]{2} +[0-9]\.[0-9]{3} [a-z]'
ok $? "4: the modes view has a baseline column"
keys b
wait_for 'base: set with b, 0 diff'; ok $? "4: after b the title says so"
keys q y

# ------------- 6: long messages are cut with an ellipsis, L shows them whole
longdir="$tmp/a-rather-long-directory-name-for-the-reports-of-this-project"
mkdir -p "$longdir"
fresh -- tui
wait_for 'design factor'
keys + s C-u "$longdir/design-with-a-long-name.params" Enter
# wait for the whole line, not its start: tmux may show a screen half drawn
wait_for '^saved .*…$'; ok $? "6: a message longer than the line ends in an ellipsis"
keys L
wait_for 'Messages of this session'
wait_for '--band 0.5:80'; ok $? "6: L shows the whole message"
keys q +
wait_for '\[modified\]'
eventually title_has '\[modified\]  60 km/h, road B, Wb'
ok $? "6: a long file name gives way in the title: [modified], speed and road stay"
keys q y
fresh LC_ALL=C -- tui
# each heading waited for whole, at the end of its line: a frame still being drawn
# (the sanitizer build is slow) can neither pass nor fail the check
wait_for 'vs base *$' && wait_for 'p<0.05 *$' && wait_for 'c:other *$'
ok $? "6: ASCII (LANG=C) headings fit whole at 80 columns"
keys q

# ------------------------------------------------ 8: finding things
fresh -- tui
wait_for 'design factor'
keys / cushion Enter                           # k_d's meaning: seat cushion stiffness
wait_for '^k_d: |/cushion: k_d'; ok $? "8: / finds a row by its meaning (cushion: k_d)"
keys / k_t3 Enter                              # not a design row: the all view has it
wait_for '^all, row 16 of 55'; ok $? "8: / finds a parameter by name in the all view, which says row 16 of 55"
keys j
wait_for '^all, row 17 of 55'; ok $? "8: the position follows the cursor"
keys a
wait_for 'design factor'
# a click on the c_e row (screen line 9, 1-based) selects it: X10 mouse report
T send-keys -t w -l "$(printf '\033[M !)')"   # press, button 1, column 1, line 9
T send-keys -t w -l "$(printf '\033[M#!)')"   # release
wait_for '^c_e: '; ok $? "8: a click selects the row under it"
T send-keys -t w -l "$(printf '\033[Ma!)')"   # wheel down
wait_for '^k_d: '; ok $? "8: the wheel moves the cursor"
T resize-window -t w -x 60 -y 20
wait_for 'terminal too small'
keys g j j                                      # typed while briefly too small
sleep 0.3
T resize-window -t w -x 80 -y 24
wait_for 'design factor'
wait_for '^k_sr: '; ok $? "8: keys typed while the window was too small are not lost"
keys q

# ------------------------- 9: one style of units; braille only where the font has it
fresh -- tui
wait_for 'seat @ 60 km/h: significant'
! screen | grep -q 'm/s^2'; ok $? "9: UTF-8: every unit m/s², the study's summary too"
keys q
fresh TERM=linux -- tui
wait_for 'design factor' && wait_for 'seat @ 60 km/h: significant'   # drawn whole
! braille_on_screen && wait_for "m/s²"
ok $? "9: TERM=linux: the PSD in ASCII (no braille in the console font), units still m/s²"
keys q

# ------------- issue 10: two sessions hung up together keep both recovery files
fresh -- tui
wait_for 'design factor'
T new-session -d -s w2 -x 80 -y 24 "env LC_ALL=C.UTF-8 TERM=screen '$rc' tui; exec sleep 600"
keys +
T send-keys -t w2 j +
wait_for '^k_t .*\+1\.0%'
i=0; while [ $i -lt "$wait_ticks" ] && ! T capture-pane -p -t w2 | grep -q '^k_sf .*+1\.0%'; do sleep 0.1; i=$((i + 1)); done
T kill-server                                  # one SSH connection carried both
i=0; while [ $i -lt "$wait_ticks" ] && [ "$(ls state/ridecomfort/recovery*.params 2>/dev/null | wc -l)" -lt 2 ]; do sleep 0.1; i=$((i + 1)); done
[ "$(ls state/ridecomfort/recovery*.params 2>/dev/null | wc -l)" -eq 2 ]; ok $? "10: two sessions hung up together leave two recovery files"
start -- tui
wait_for 'restore\? y/n'
wait_for '\(1 of 2\)'; ok $? "10: the next start offers each of them (1 of 2)"
keys n
wait_for '\(2 of 2\)'; ok $? "10: and then the second"
keys y
wait_for 'restored the unsaved changes'
keys q y

# ----------------- issue 10: --timing replaces a symlink, never its target
echo "keep me" >target.txt
ln -s target.txt link.csv
printf 'j +\n' >two.keys
start -- tui --replay "$tmp/two.keys" --timing "$tmp/link.csv"
wait_file status
[ "$(cat target.txt)" = "keep me" ] && [ ! -L link.csv ] && grep -q '^key,step' link.csv
ok $? "10: --timing replaced the symlink with its CSV; the target is untouched"

# ---------- issue 10: Enter +5 Enter on k_t is not 5 N/m; a typed value says what it did
fresh -- tui
wait_for 'design factor'
keys Enter C-u +5 Enter
wait_for "'\+5' is ambiguous: type \+5% for a change"; ok $? "10: +5 on k_t is refused as ambiguous"
wait_for '^k_t .* 320000 N/m'; ok $? "10: and k_t stays 320000 N/m"
keys Enter C-u +5% Enter
wait_for 'k_t 320000 -> 336000 N/m \(\+5%: a change from the baseline\)'
ok $? "10: +5% says what it did: 320000 -> 336000 N/m, a change from the baseline"
keys Enter C-u =330000 Enter
wait_for 'k_t 336000 -> 330000 N/m \(=330000: the value\)'; ok $? "10: =330000 is the value, and says so"
keys q y

# ---------------- 7: file prompts: ~ is home, export asks and says where, absolutely
mkdir -p home
fresh HOME="$tmp/home" -- tui
wait_for 'design factor'
keys s C-u '~/mine.params' Enter
wait_for 'saved '; [ -s home/mine.params ]; ok $? "7: ~/mine.params saves into the home directory"
if command -v gnuplot >/dev/null; then
  keys p C-u '~/plots' Enter
  wait_for "wrote $tmp/home/plots/psd.png"; ok $? "7: export prints the absolute path"
  keys p C-u '~/plots' Enter
  wait_for 'has plots: overwrite them'; ok $? "7: export asks before overwriting"
  keys n
  wait_for 'no plots exported'
else
  ok 0 "# SKIP gnuplot is not installed"
  ok 0 "# SKIP gnuplot is not installed"
fi
keys q

done_testing
