#!/bin/sh
# The workbench driven for real: tmux runs it at 80x24, send-keys types, and
# capture-pane reads the screen. Expected ride values come from `ridecomfort eval`
# on the same design; expected values of edited parameters are worked by hand from
# the shipped vehicle (k_d = 39500 N/m, k_t = 320000 N/m).
. "${RC_SRCDIR:-.}/tests/tui-lib.sh"

# ------------------------------------------------ the command line, no screen
"$rc" tui --help | grep -q '^Usage: ridecomfort tui'; ok $? "tui --help"
"$rc" tui </dev/null >out 2>err; st=$?
[ $st -eq 2 ] && [ ! -s out ] && [ "$(wc -l <err)" -eq 1 ] && grep -q 'needs a terminal' err
ok $? "tui without a terminal: one line, exit 2"
"$rc" tui --bogus >out 2>err; [ $? -eq 2 ] && grep -q "unknown option '--bogus'" err
ok $? "tui --bogus: exit 2"
"$rc" tui --timing t.csv >out 2>err; [ $? -eq 2 ] && grep -q 'needs --replay' err
ok $? "--timing without --replay: exit 2"
echo "k_d = soft" >bad.params
"$rc" tui -p bad.params >out 2>err; [ $? -eq 2 ] && grep -q 'bad.params:1: k_d' err
ok $? "a bad parameter file: FILE:LINE, exit 2, before any screen"

# ---------------------------------------------------------------- start
start -- tui
wait_for 'design factor'; ok $? "starts: the design table is on the screen"
wait_for '^k_t  tyre stiffness'; ok $? "k_t is the first row"
wait_for 'Ride r.m.s.' && wait_for 'Main effects' && wait_for 'PSD seat'
ok $? "ride, main effects and PSD regions"
wait_for '^k_t: '; ok $? "the cursor starts on k_t (status line explains it)"
wait_for 'seat @ 60 km/h: significant'; ok $? "the DOE library's summary under the table"
want=$(seat_of_eval)
wait_for "seat +$want "; ok $? "seat on screen = eval's seat ($want)"
eventually braille_on_screen; ok $? "the PSD is drawn in braille in a UTF-8 locale"
screen >start.txt
cols() { LC_ALL=C sed "s/$(printf '[\200-\277]')//g" "$@"; }   # one byte a character
[ "$(cols start.txt | LC_ALL=C awk 'length > 80' | wc -l)" -eq 0 ]; ok $? "nothing wider than 80 columns"

# ------------------------------------------------------- move and nudge
keys j j j j j j j
wait_for '^k_d: '; ok $? "seven j's reach k_d"
keys +
wait_for '^k_d .* 39895 N/m +\+1\.0% +\+0\.03'; ok $? "+ nudges k_d 1 %: 39895 N/m, +1.0 %, level +0.03"
want=$(seat_of_eval --set k_d=39895)
wait_for "seat +$want "; ok $? "seat on screen = eval --set k_d=39895 ($want)"
wait_for '\[modified\]'; ok $? "the title says modified"

keys u
wait_for '^k_d .* 39500 N/m'; ok $? "u restores k_d to 39500"
wait_for "seat +$(seat_of_eval) "; ok $? "and the seat value to the baseline's"
keys C-r
wait_for '^k_d .* 39895 N/m'; ok $? "C-r redoes it"
keys u
wait_for '^k_d .* 39500 N/m'

# ----------------------------------------------------------- typed values
keys Enter
wait_for '^k_d \(N/m\) = 39500'; ok $? "Enter opens the editor with the value"
keys C-u garbage Enter
wait_for "'garbage' is not a value"; ok $? "garbage: an error on the status line"
row k_d | grep -q ' 39500 N/m'; ok $? "garbage: the value stays"
keys Enter -20% Enter
wait_for '^k_d .* 31600 N/m +-20\.0%'; ok $? "typing replaces the offered value: -20% gives 39500 x 0.8 = 31600"
keys Enter BSpace BSpace BSpace BSpace 2345 Enter
wait_for '^k_d .* 32345 N/m'; ok $? "an editing key keeps the offered value to edit: 31600 -> 32345"
keys Enter C-u +5% Enter
wait_for '^k_d .* 41475 N/m +\+5\.0%'; ok $? "+5%: 39500 x 1.05 = 41475"
want=$(seat_of_eval --set k_d=41475)
wait_for "seat +$want "; ok $? "seat = eval --set k_d=41475 ($want)"

# ----------------------------------------------------------------- resize
T resize-window -t w -x 60 -y 20
wait_for 'terminal too small'; ok $? "60x20: terminal too small"
T resize-window -t w -x 80 -y 24
wait_for 'design factor'; ok $? "back to 80x24: the workbench again"
row k_d | grep -q ' 41475 N/m'; ok $? "the edit survived the resize"
T resize-window -t w -x 120 -y 40
wait_for 'engine position, forward of body CoG'; ok $? "120x40: meanings in full"
T resize-window -t w -x 80 -y 24
wait_for 'design factor'

# ------------------------------------------------------------------- help
keys '?'
wait_for 'workbench: keys'; ok $? "? opens the help"
"$rc" tui --keys >keys.txt
# the first page is drawn whole once its first entry and its last line are there
wait_for "$(literal "$(head -1 keys.txt | cut -f2)")" && wait_for 'any other key returns *$'
screen >help1.txt
keys NPage                                    # a short screen scrolls the rest
wait_for "$(literal "$(tail -1 keys.txt | cut -f2)")"
help_lists_all() {  # page 1 and the screen now (page 2, read again until whole)
  { cat help1.txt; screen; } >help.txt
  missing=""
  while IFS="$(printf '\t')" read -r k what; do
    grep -qF -- "$k" help.txt && grep -qF -- "$what" help.txt || missing="$missing [$k]"
  done <keys.txt
  [ -z "$missing" ]
}
eventually help_lists_all
ok $? "help lists every entry of the key table ($(wc -l <keys.txt) entries)$missing"
# the keys the issue names, independently of the table
need="Up Down Left Right h j k l + - > < Enter u C-r r R b s o q ? F1"
absent=""
for k in $need; do
  cut -f1 keys.txt | tr ' ' '\n' | grep -qxF -- "$k" || absent="$absent $k"
done
[ -z "$absent" ]; ok $? "the key table has every key the workbench promises$absent"
keys x
wait_for 'design factor'; ok $? "any other key leaves the help"
# ridecomfort(1)'s WORKBENCH lists the same keys, each as a ".B KEYS" line
sed -n '/^\.SH WORKBENCH/,/^\.SH /p' "$RC_SRCDIR/man/ridecomfort.1" | sed 's/\\-/-/g' >man-keys.txt
missing=""
while IFS="$(printf '\t')" read -r k what; do
  grep -qxF ".B $k" man-keys.txt || missing="$missing [$k]"
done <keys.txt
[ -z "$missing" ]; ok $? "ridecomfort(1) WORKBENCH lists every key of the table$missing"

# -------------------------------------------------------------- modes view
keys m
wait_for 'Modes: now and baseline'; ok $? "m shows the modes"
thirteen_modes() {
  [ "$(screen | grep -cE '│ ?[0-9]+ +[0-9]+\.[0-9]{2} +[0-9]+\.[0-9]{2} +[0-9]+\.[0-9]{3} [a-z]')" -eq 13 ]
}
eventually thirteen_modes; ok $? "13 modes"
keys m
wait_for 'Main effects'

# ---------------------------------------------------- save reproduces numbers
keys G k k k k                                # band, weighting, coherence, road, speed
keys '>' j +                                  # 70 km/h, road C
wait_for '70 km/h, road C'; ok $? "speed and road changed from the table"
keys s
wait_for 'save parameters to: design.params'; ok $? "s asks for a name"
keys C-u "$tmp/saved.params" Enter
wait_for 'saved .*saved.params'; ok $? "saved"
[ "$(grep -v '^limit_' saved.params | grep -c '^[a-zA-Z_0-9]* *= ')" -eq 55 ]; ok $? "the file has all 55 parameters"
grep -q '^k_d  = 41475$' saved.params; ok $? "with k_d = 41475"
opts=$(sed -n 's/^#   ridecomfort eval -p FILE //p' saved.params)
want=$(seat_of_eval -p saved.params --speed 70 --road C)
wait_for "seat +$want "
ok $? "eval -p saved.params --speed 70 --road C gives the seat on screen ($want)"
# shellcheck disable=SC2086
[ "$want" = "$(seat_of_eval -p saved.params $opts)" ]; ok $? "so do the options the file names ($opts)"
echo "k_d = 1" >other.params
keys s C-u "$tmp/other.params" Enter
wait_for 'other.params exists: overwrite'; ok $? "saving over another file asks first"
keys n
wait_for 'not saved'; grep -q '^k_d = 1$' other.params; ok $? "n keeps the other file"

# ---------------------------------------------------- open a parameter file
printf 'k_d = 30000\n' >soft.params
keys o "$tmp/soft.params" Enter
wait_for '^k_d .* 30000 N/m'; ok $? "o opens a file: k_d = 30000"
printf 'k_d = oops\n' >bad.params
keys o "$tmp/bad.params" Enter
wait_for 'bad.params:1: k_d'; ok $? "a bad file: FILE:LINE on the status line"
row k_d | grep -q ' 30000 N/m'; ok $? "and the design stays"

# -------------------------------------------------------------- PNG export
if command -v gnuplot >/dev/null; then
  mkdir pngs
  keys p C-u "$tmp/pngs" Enter
  wait_for 'wrote .*pngs/psd.png, pareto-seat.png, effects-seat.png'; ok $? "p exports PNG plots and says where"
  bad=""
  for f in psd pareto-seat effects-seat; do
    head -c 8 "pngs/$f.png" 2>/dev/null | od -An -tx1 | tr -d ' \n' | grep -qx 89504e470d0a1a0a || bad="$bad $f.png"
  done
  [ -z "$bad" ]; ok $? "the three files are PNG images${bad:+ (not:$bad)}"
fi

# ------------------------------------------------------- quit asks if unsaved
keys +                                        # the opened file is saved; change it
wait_for '\[modified\]'
keys o
wait_for 'Unsaved changes: open another file over them'; ok $? "o with unsaved changes asks first"
keys n
wait_for 'nothing opened'; ok $? "n keeps the changes"
keys q
wait_for 'Unsaved changes: quit without saving'; ok $? "q with unsaved changes asks"
keys n
wait_for 'design factor'; [ ! -s status ]; ok $? "n stays"
keys q y
wait_file status; [ "$(cat status)" = 0 ]; ok $? "q y quits with status 0"
wait_file stty.txt; grep -q ' icanon' stty.txt && grep -q ' echo' stty.txt; ok $? "the terminal is restored (icanon, echo)"

# --------------------------------------------------- plain `ridecomfort`
start --
wait_for 'design factor'; ok $? "plain ridecomfort on a terminal opens the workbench"
keys q
wait_file status; [ "$(cat status)" = 0 ]; ok $? "q without changes quits at once"

# --------------------------------------------------- monochrome, ASCII
start -- tui
wait_for 'design factor'
colours_on_screen() {
  T capture-pane -e -p -t w | grep -q "$(printf '\033')\[3[1-7]m\|$(printf '\033')\[[0-9;]*;3[1-7]m"
}
eventually colours_on_screen; ok $? "colours where the terminal has them"
keys q
start NO_COLOR=1 -- tui
wait_for 'design factor' && wait_for 'seat @ 60 km/h: significant'   # drawn whole: no colour
! T capture-pane -e -p -t w | grep -q "$(printf '\033')\[\([0-9;]*;\)\?3[1-7]m"
ok $? "NO_COLOR: attributes only"
keys q
start LC_ALL=C -- tui --no-color
wait_for 'design factor' && wait_for 'seat @ 60 km/h: significant'
wait_for 'm/s\^2' && ! braille_on_screen; ok $? "C locale: ASCII units and plot"
keys q

# ------------------------------------------------- replay (the benchmark)
printf '# a comment\nj + Enter C-u 40000 Enter u\n' >script.keys
start -- tui --replay "$tmp/script.keys" --timing "$tmp/times.csv"
wait_file status; [ "$(cat status)" = 0 ]; ok $? "--replay plays a key script and quits at its end"
# j + Enter C-u 4 0 0 0 0 Enter u: 11 keys, a header
[ "$(wc -l <times.csv)" -eq 12 ]; ok $? "--timing: a CSV row a key"
wait_for 'keys 11: key-to-redraw median'; ok $? "and a summary after the screen is down"

# ------------------------------------------- signals restore the terminal
start -- tui
wait_for 'design factor'
keys + 
wait_for '^k_t .*\+1\.0%'
shpid=$(T list-panes -t w -F '#{pane_pid}')
pid=$(ps -o pid= --ppid "$shpid" | tr -d ' ' | head -1)
kill -TERM "$pid"
wait_file status; [ "$(cat status)" = 143 ]; ok $? "SIGTERM: dies of the signal (status 143)"
wait_file stty.txt; grep -q ' icanon' stty.txt && grep -q ' echo' stty.txt; ok $? "SIGTERM: the terminal is restored"
rm -f state/ridecomfort/recovery*.params
# the session's recovery file (one a session: recovery-START-PID.params)
recovery() { ls state/ridecomfort/recovery-*.params 2>/dev/null | head -1; }
wait_recovery() {
  i=0
  while [ $i -lt "$wait_ticks" ]; do
    [ -n "$(recovery)" ] && [ -s "$(recovery)" ] && return 0
    sleep 0.1
    i=$((i + 1))
  done
  return 1
}

# ------------------------------------------------ SIGHUP keeps unsaved work
start -- tui
wait_for 'design factor'
keys + 
wait_for '^k_t .*\+1\.0%'
T kill-server                                 # the SSH connection drops
wait_recovery; ok $? "SIGHUP with unsaved changes writes a recovery file"
grep -q '^k_t1 = 323200$' "$(recovery)"; ok $? "holding k_t1 = 323200"
start -- tui
wait_for 'restore\? y/n'; ok $? "the next start offers it"
keys y
wait_for '^k_t .* 323200 N/m'; ok $? "y restores it"
[ -z "$(recovery)" ]; ok $? "and removes the file"
keys q y

done_testing
