#!/bin/sh
# The workbench's panels driven for real at 80x24 (tmux): the triangle (issue 11),
# the coherence row, and the panels of issues 12, 13 and 16. Expected numbers come
# from `ridecomfort eval` on the same design, worked out by hand where a parameter
# is edited (k_t = 320000 N/m shipped, so +10 % is 352000 N/m).
. "${RC_SRCDIR:-.}/tests/tui-lib.sh"

# eval's triangle for a design: the worst 3-sigma tyre ratio (%.3f) and the worst
# 3-sigma travel against its axle's limit (mm, %.1f), and the 3-sigma cushion travel
tri_of_eval() {
  "$rc" eval "$@" | awk '
    /^    (front|rear) (left|right) +[0-9.]+ +[0-9.]+ +[0-9.]+ / { if ($5 > t) t = $5 }
    /^    travel / { use = $5 / $6; if (use > u) { u = use; tr = $5 } }
    /^    seat cushion/ { c = $4 }
    END { printf "%.3f %.1f %.1f\n", t, tr, c }'
}
tri_on_screen() {
  screen | awk '
    /│tyre (FL|RL|FR|RR) / { split($0, a, "│"); split(a[2], f, " "); split(f[3], v, "/"); t = v[1] }
    /│travel (FL|RL|FR|RR) / { split($0, a, "│"); split(a[2], f, " "); split(f[3], v, "/"); tr = v[1] }
    /│cushion / { split($0, a, "│"); split(a[2], f, " "); split(f[2], v, "/"); c = v[1] }
    END { printf "%s %s %s\n", t, tr, c }'
}

# ------------------------------------------------------------- triangle
fresh -- tui
wait_for '^design factor '
keys t
wait_for '│Triangle 3σ now/limit  vs base$'; ok $? "t shows the triangle under the ride values"
wait_for '│within every limit *$'; ok $? "the shipped SUV is within every limit, in words"
tri0=$(tri_of_eval) seat0=$(seat_of_eval)
eventually gives "$tri0" tri_on_screen && wait_for "seat +$seat0 "
ok $? "tyre ratio, travel, cushion on screen = eval's ($tri0; screen $(tri_on_screen))"
keys '>'                                       # one keystroke: k_t +10 %
wait_for '^k_t .* 352000 N/m +\+10\.0%'
stiff="--set k_t1=352000 --set k_t2=352000 --set k_t3=352000 --set k_t4=352000"
# shellcheck disable=SC2086
tri1=$(tri_of_eval $stiff) seat1=$(seat_of_eval $stiff)
eventually gives "$tri1" tri_on_screen && wait_for "seat +$seat1 " && [ "$seat1" != "$seat0" ] &&
  [ "${tri1%% *}" != "${tri0%% *}" ] && [ "$(echo "$tri1" | cut -d' ' -f2)" != "$(echo "$tri0" | cut -d' ' -f2)" ]
ok $? "one keystroke moves all three corners: seat $seat0 -> $seat1, tyre and travel $tri0 -> $tri1 = eval's (screen $(tri_on_screen))"
# a stiffer tyre raises the dynamic tyre load (quarter-car formula, issue 11): worse, +
wait_for '│tyre [FR][LR] .* \+[0-9.]+%$'; ok $? "the tyre ratio's change is a rise (+%)"
keys u
wait_for '^k_t .* 320000 N/m'

# a limit from the file: 3-sigma front travel 13.5 mm against 12 mm
printf 'limit_travel_front = 0.012\n' >tight.params
fresh -- tui -p tight.params
wait_for '^design factor '
keys t
wait_for '│travel F[LR] +13\.5/12 mm ! '; ok $? "a travel over its limit is marked !"
wait_for '│bottoming likely \(travel F[LR]\) *$'; ok $? "and the panel says so in words"

# ------------------------------------------------------------ coherence
fresh -- tui
wait_for '^design factor '
keys G k k
wait_for '^coherence: Enter types paper'; ok $? "the coherence row, under the road"
wait_for '^left-right coherence   paper \(eq\. 14\)'; ok $? "it starts at the paper's eq. (14)"
keys Enter C-u 1 Enter
wait_for '^left-right coherence   1 \(constant\)'; ok $? "Enter 1: identical tracks"
want=$(seat_of_eval --coherence 1)
wait_for "seat +$want "; ok $? "seat on screen = eval --coherence 1 ($want)"
keys Enter C-u 2 Enter
wait_for "'2' is not a coherence"; ok $? "coherence 2 is refused with a reason"
keys '<'
wait_for '^left-right coherence   0\.9 \(constant\)'; ok $? "< steps the constant by 0.1"
keys s C-u coh.params Enter
wait_file coh.params
grep -q 'coherence=0.9' coh.params && grep -q -- '--coherence 0.9' coh.params
ok $? "the scenario file keeps the coherence, and eval's options say it"
grep -q '^limit_cushion = 0.04$' coh.params; ok $? "and the limits"
fresh -- tui -p coh.params
wait_for '^left-right coherence   0\.9 \(constant\)'; ok $? "tui -p reopens it with the coherence"
want=$(seat_of_eval -p coh.params --coherence 0.9)
wait_for "seat +$want "; ok $? "seat = eval -p coh.params --coherence 0.9 ($want)"

# -------------------------------------------------------- seat readouts
fresh -- tui
wait_for '^design factor '
sag=$("$rc" eval | awk '/seat sag/ { print $3; exit }')            # mm
cush=$("$rc" eval | awk '/seat cushion/ { printf "%.1f", $4; exit }')   # 3-sigma mm
wait_for "│ sag $(printf '%.1f' "$sag"), cushion $cush mm *\$"
ok $? "under the seat value: static sag and 3-sigma cushion travel, as eval gives them ($sag, $cush mm)"
mode=$("$rc" modes | awk '$5 ~ /^z_(d|h1|h2)$/ { printf "%.2f Hz, ζ %.2f %s", $3, $4, $5; exit }')
wait_for "│ mode $mode *\$"; ok $? "and the seat-occupant mode, as modes gives it ($mode)"
keys j j j j j j j Enter C-u 4000 Enter       # a seat 10 x softer: sags 10 x as far
wait_for '^k_d .* 4000 N/m'
wait_for '│ sag [0-9.]+, cushion [0-9.]+ mm ! *$'; ok $? "a 4000 N/m seat sags past its limit: marked !"
sag=$("$rc" eval --set k_d=4000 2>/dev/null | awk '/seat sag/ { printf "%.1f", $3; exit }')
wait_for "│ sag $sag,"; ok $? "the sag is eval's for k_d = 4000 ($sag mm)"

# ---------------------------------------------------- conditions matrix
# cell SPEED COLUMN: the matrix's value at that speed, road column 1-3 (B, C, D)
cell() { screen | awk -v s="$1" -v c="$2" '{ split($0, a, "│"); split(a[2], f, " ") }
  f[1] == s && f[2] ~ /^[0-9]+\.[0-9]+$/ { print f[1 + c]; exit }'; }
fresh -- tui
wait_for '^design factor '
keys x
wait_for '│  90 +[0-9]\.[0-9]{4} +[0-9]\.[0-9]{4} +[0-9]\.[0-9]{4} *$'; ok $? "x shows the conditions matrix, 30/60/90 x B/C/D"
wait_for '│Conditions: seat Wb m/s² *$'; ok $? "of the seat, weighted"
want=$(seat_of_eval)
eventually gives "$want" cell 60 1 && wait_for "seat +$want "; ok $? "60 km/h on road B is the ride value ($want)"
# the model is linear: road C has 4x road B's G_d(n0), so 2x its r.m.s., D 4x
road_scaling() {
  set -- "$(cell 30 1)" "$(cell 30 2)" "$(cell 30 3)"
  awk -v b="$1" -v c="$2" -v d="$3" 'BEGIN { exit !(b > 0 &&
    c - 2 * b < 2e-4 && 2 * b - c < 2e-4 && d - 4 * b < 4e-4 && 4 * b - d < 4e-4) }'
}
eventually road_scaling; ok $? "road C is 2x road B and D 4x, at 30 km/h ($(cell 30 1) $(cell 30 2) $(cell 30 3))"
want=$(seat_of_eval --speed 90 --road C)
eventually gives "$want" cell 90 2; ok $? "90 km/h on road C = eval --speed 90 --road C ($want)"
keys j j j j j j j '>'                         # k_d +10 %: 43450 N/m
wait_for '^k_d .* 43450 N/m'
want=$(seat_of_eval --set k_d=43450 --speed 30 --road D)
wait_for "│  30 +[0-9.]+ +[0-9.]+ +$want *\$"; ok $? "an edit recomputes it: 30 km/h, road D = eval --set k_d=43450 ($want)"
wait_for '│ +\+[0-9.]+% +\+[0-9.]+% +\+[0-9.]+% *$'; ok $? "each cell shows its change from the baseline"
keys c
wait_for '│Conditions: rail Wb m/s² *$'; ok $? "c: the rail's matrix"
want=$(rail_of_eval() { "$rc" eval "$@" | awk '$1 == "rail" {print $2; exit}'; }; rail_of_eval --set k_d=43450)
wait_for "│  60 +$want "; ok $? "60 km/h on road B is the rail value ($want)"
keys x
wait_for '│Main effects'; ok $? "x again: the main effects"

# ------------------------------------------------------ A/B comparison
# compare_row LABEL: the compare panel's row (now, A, B, ...): the last row so named
# (the ride values above have a seat row and a sag line too)
compare_row() { screen | awk -v l="$1" '{ split($0, a, "│"); n = split(a[2], f, " ") }
  f[1] == l { s = f[2]; for (i = 3; i <= n; ++i) s = s " " f[i] } END { print s }'; }
fresh -- tui
wait_for '^design factor '
keys P                                         # A: the shipped SUV
wait_for '^pinned this design as A'; ok $? "P pins the design as A"
keys j j j j j j j '>' P v                     # B: k_d +10 %, 43450 N/m
wait_for '│ +now +A +B *$'; ok $? "v shows now, A and B side by side"
s0=$(seat_of_eval) s1=$(seat_of_eval --set k_d=43450)
eventually gives "$s1 $s0 $s1" compare_row seat; ok $? "seat now, A, B = eval's ($s1 $s0 $s1)"
sag0=$("$rc" eval | awk '/seat sag/ { printf "%.1f", $3; exit }')
sag1=$("$rc" eval --set k_d=43450 | awk '/seat sag/ { printf "%.1f", $3; exit }')
eventually gives "$sag1 $sag0 $sag1" compare_row sag; ok $? "and the static sag ($sag1 $sag0 $sag1 mm)"
wait_for '│differ: A 1 B 0  \(D lists\) *$'; ok $? "it counts what differs from each"
keys D
wait_for '^k_d +39500 -> 43450 +N/m'; ok $? "D lists every parameter that differs (k_d 39500 -> 43450)"
keys q
keys G k k k k '>' '>' '>'                      # 90 km/h: the pins follow the conditions
wait_for '90 km/h, road B'
want=$(seat_of_eval --speed 90)
wait_for "│seat +[0-9.]+ +$want "; ok $? "the pins are compared at the current conditions: A at 90 km/h = eval's ($want)"
if command -v gnuplot >/dev/null 2>&1; then
  keys p C-u "$tmp/ab" Enter
  wait_for 'compare.csv'
  wait_file ab/compare.csv
  awk -F, -v a="$want" '$1 == "seat_rms" { exit !(sprintf("%.4f", $4) == a) }' ab/compare.csv
  ok $? "p exports the comparison as CSV too (compare.csv, A's seat $want)"
else
  skip "p exports the comparison as CSV too" "gnuplot is not installed"
fi

# ------------------------------------------------------------ optimize
fresh -- tui
wait_for '^design factor '
keys j j j j j j j O                           # k_d over 39500 -+ 30 %: 27650..51350 N/m
# a softer seat isolates better and the shipped car keeps every limit down to the
# range's end: the optimum is its lower end, 39500 x 0.7 = 27650 N/m
wait_for '^Apply\? Enter/y Esc/n: seat 0\.2255->0\.[0-9]{4} \(-[0-9.]+%\) at k_d 27650 N/m; limits hold *$'
ok $? "O optimizes the selected factor and offers the optimum (k_d 39500 -> 27650 N/m)"
keys Escape
wait_for '^optimum dropped; nothing changed' && wait_for '^k_d .* 39500 N/m'
ok $? "Esc drops it: k_d stays 39500"
keys O
wait_for '^Apply\?'
keys Enter
wait_for '^k_d .* 27650 N/m'; ok $? "Enter applies it"
want=$(seat_of_eval --set k_d=27650)
wait_for "seat +$want "; ok $? "the seat is eval's for k_d = 27650 ($want)"
keys u
wait_for '^undid optimize k_d' && wait_for '^k_d .* 39500 N/m'; ok $? "one undo takes it back"
# keys typed while it runs are not lost: they wait for the question's answer, then run
keys O k k
wait_for '^Apply\?'
keys n
wait_for '^k_e: '; ok $? "k k typed during the run move the cursor after the answer (k_d -> k_e)"
wait_for '^k_d .* 39500 N/m'; ok $? "and were not taken as answers: k_d stays 39500"
# a cushion limit of 1.8 mm (3-sigma) binds: softening stops where the cushion reaches it
printf 'limit_cushion = 0.0018\n' >cushion.params
fresh -- tui -p cushion.params
wait_for '^design factor '
keys t j j j j j j j O
wait_for '^Apply\?'
keys Enter
wait_for '^applied the optimum'
wait_for '│cushion +1\.8/1\.8 mm '; ok $? "under a 1.8 mm cushion limit the optimum puts the cushion on it (active)"
k_inside() {
  k=$(row k_d | grep -oE ' [0-9]+ N/m' | head -1 | awk '{print $1}')
  awk -v k="$k" 'BEGIN { exit !(k > 27650 && k < 39500) }'
}
eventually k_inside; ok $? "with k_d inside the range ($k N/m)"
keys Space j Space O                          # k_d and c_d marked
wait_for '^Apply\? .* at k_d [0-9]+ N/m, c_d [0-9]+ N'; ok $? "Space marks factors: O optimizes them together"
keys n k Space j Space G O                     # both unmarked, then a condition row
wait_for '^O optimizes a factor or parameter'; ok $? "O on a condition row says what it takes"

# --------------------------------------------------------------- event
# drive_of WHAT ARGS...: drive's seat VDV, MTVV, peak and rail VDV over the same
# event, 5 m ahead, for 4 s (the panel's duration at 60 km/h: shown on its axis)
drive_of() { "$rc" drive --speed 60 --event bump:0.05:0.5@5 --duration 4 "$@" 2>/dev/null | awk '
  /^VDV/ { v = $3; r = $4 } /^MTVV \(/ { m = $3 } /^peak/ { p = $3 }
  END { printf "%.4g %.4g %.4g %.4g\n", v, m, p, r }'; }
event_col() { screen | awk -v c="$1" '{ split($0, a, "│"); n = split(a[2], f, " ") }
  f[1] == "VDV" { v = f[1 + c] } f[1] == "MTVV" { m = f[1 + c] } f[1] == "peak" { p = f[1 + c] }
  f[1] == "rail" && f[2] == "VDV" { r = f[2 + c] } END { print v, m, p, r }'; }
fresh -- tui
wait_for '^design factor '
keys e
wait_for '^event KIND:HEIGHT:LENGTH \(bump, pothole, hump; m\): bump:0\.05:0\.5'; ok $? "e asks for the event, a 50 mm bump offered"
keys Enter
wait_for '│0 +4 s  ±[0-9.]+ *$'; ok $? "it drives it for 4 s and draws the seat's trace"
event_cols() { echo "$(event_col 1)|$(event_col 2)"; }   # now|base
want=$(drive_of)
eventually gives "$want|$want" event_cols
ok $? "VDV, MTVV, peak, rail VDV now and base = drive's ($want; screen $(event_col 1))"
trace_rows() { [ "$(screen | LC_ALL=C grep -c "│ *$braille")" -ge 3 ]; }
eventually trace_rows; ok $? "the trace is braille dots, rows of them"
keys j j j j j j j '>'                         # k_d +10 %: the drive again
wait_for '^k_d .* 43450 N/m'
want=$(drive_of --set k_d=43450) base=$(drive_of)
eventually gives "$want|$base" event_cols
ok $? "an edit drives it again: now = drive --set k_d=43450 ($want), base unchanged"
keys e C-u bump:x Enter
wait_for "^'bump:x' is not an event"; ok $? "a bad event is refused with a reason"
keys e Escape
wait_for '│Main effects'; ok $? "e Esc: back to the main effects"

# ------------------------------------------------------------- audit
fresh -- tui
wait_for '^design factor '
keys j A
wait_for '^audit: full factorial [0-9]+/8192 runs; A drops it *$'; ok $? "A runs the audit in the background, with progress"
keys +                                         # keys go on meanwhile: k_sf +1 %
wait_for '^k_sf .* 54540 N/m'; ok $? "keys act while it runs (k_sf 54000 -> 54540)"
want=$("$rc" doe audit --speed 60 2>/dev/null | sed -n 's/^  Verdict: \(.*(seat), because [^,]*\).*/\1/p')
wait_for "^$(literal "$(printf '%.75s' "$want")")"   # the status line cuts it at 80 columns
ok $? "its verdict for the seat is doe audit's ($want)"
keys L
wait_for "$(literal "$(echo "$want" | sed 's/.* //')")"; ok $? "L shows it whole"
wait_for '\(rail\), because'; ok $? "and the rail's"
keys q

# ----------------------------------------------------------- breakdown
fresh -- tui
wait_for '^design factor '
keys w
wait_for '│Where seat Wb comes from *$'; ok $? "w shows where the seat's a_w comes from"
bd_of() { "$rc" eval --breakdown "$@" | awk -v o="$1" '
  /where the mean square of seat/ { s = 1 } /where the mean square of rail/ { s = 2 }
  s == 1 && /^    [0-9.]+-[0-9.]+ Hz +[0-9.]+ %/ { b = b " " $1 ":" $3 }
  s == 1 && !m && /^    [0-9.]+ Hz [a-z_0-9]+ +-?[0-9.]+ %/ { m = $1 " Hz " $3 " " $4 }
  END { print b "|" m }'; }
bd_on_screen() { screen | awk '{ split($0, a, "│"); n = split(a[2], f, " ") }
  f[1] ~ /^[0-9.]+-[0-9.]+$/ && f[2] ~ /%$/ { sub(/%/, "", f[2]); b = b " " f[1] ":" f[2] }
  !m && f[2] == "Hz" && f[4] ~ /%$/ { sub(/%/, "", f[4]); m = f[1] " Hz " f[3] " " f[4] }
  END { print b "|" m }'; }
want=$(bd_of)
eventually gives "$want" bd_on_screen
ok $? "band shares and the largest mode = eval --breakdown's ($want; screen $(bd_on_screen))"
keys j j j j j j j '>'
wait_for '^k_d .* 43450 N/m'
want=$(bd_of --set k_d=43450)
wait_for "│$(echo "$want" | sed 's/.*|//; s/ Hz / Hz +/; s/ \([0-9.]*\)$/ +\1%/')"
ok $? "an edit recomputes it: the largest mode = eval --set k_d=43450's"

# ---------------------------------------------------------- file prompts
mkdir -p pick/sub && : >pick/alpha.params && : >pick/alps.params
fresh -- tui -p "$RC_SRCDIR/share/vehicles/suv.params"
wait_for '^design factor '
keys s
wait_for '^save parameters to: design\.params *$'
ok $? "the save prompt offers a new file, never the shipped share/vehicles/suv.params"
keys C-u pick/al Tab
wait_for '^save parameters to: pick/alp *$'; ok $? "Tab completes the names' common start"
wait_for '^alpha\.params  alps\.params *$'; ok $? "and lists the candidates on the key line"
keys h Tab
wait_for '^save parameters to: pick/alpha\.params *$'; ok $? "Tab completes a single match"
keys C-u pick/s Tab
wait_for '^save parameters to: pick/sub/ *$'; ok $? "a lone directory gets its /"
keys C-u pick/zz Tab
wait_for "^Tab: no file name starts with 'pick/zz' *$"; ok $? "no match says so"
keys Escape
wait_for 'not saved'

echo "1..$tap_n"
exit $tap_failed
