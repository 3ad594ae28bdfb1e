#!/bin/sh
# The workbench's main-effects panel on any response (issue 11, item 5): key E, Tab
# completion over the response table, the heading, the numbers and the scenario.
# The reference is `ridecomfort doe --response R`, a separate path: the command's
# own study and fit, printed by cli_doe.c (the workbench runs its study around the
# current design in tui_compute.c and formats it in tui_effects.c). Both print
# effects to five significant digits, so the texts must be equal.
. "${RC_SRCDIR:-.}/tests/tui-lib.sh"

# doe's three largest effects on response R ("k_t +0.051459" a line), at 60 km/h on
# the workbench's conditions (the defaults) and the model options given
doe_top3() {
  r=$1; shift
  "$rc" doe --response "$r" --speeds 60 "$@" | awk -v R="$r" '
    $1 == R && $2 == "@" { on = 1; next }
    on && $1 ~ /^[a-z]+_[a-z0-9]+$/ && NF >= 8 { print $1, $2; if (++n == 3) exit }'
}
# the panel's first three rows: "│*k_t  +0.051459   t +28.3" -> "k_t +0.051459"
panel_top3() {
  screen | awk -F'│' 'found && n < 3 { sub(/^[ *]/, "", $2); split($2, f, " ");
                                        print f[1], f[2]; n++ }
                      $2 ~ "^ " R " \\(" { found = 1 }' R="$1"
}
# E, then the name typed over the offered one, then Enter
choose() { keys E; wait_for '^main effects on \(Tab completes\): '; keys "$1" Enter; }

fresh -- tui
wait_for '^design factor '
wait_for '│Main effects ±30%  \*: p<0\.05 *$'
keys E
wait_for '^main effects on \(Tab completes\): seat *$'; ok $? "E asks for the response, offering the current one"
keys tyre_load_r Tab
wait_for '^main effects on \(Tab completes\): tyre_load_ratio_ *$'
ok $? "Tab completes the common start of the names"
wait_for '^tyre_load_ratio_1  tyre_load_ratio_2  tyre_load_ratio_3  tyre_load_ratio_4 *$'
ok $? "and lists the four it could be on the key line"
keys 1 Enter
wait_for '│ tyre_load_ratio_1 \(1\) *$'; ok $? "the panel's heading names the response and its unit"
want=$(doe_top3 tyre_load_ratio_1)
wait_for "│\*$(echo "$want" | head -1 | sed 's/ /  */; s/+/\\+/')"
[ -n "$want" ] && eventually gives "$want" panel_top3 tyre_load_ratio_1
ok $? "its three largest effects = doe --response tyre_load_ratio_1's ($(echo $want))"
keys k                                         # a key clears E's message: the row's help
wait_for '^k_t: tyre_load_ratio_1 \+0\.051459 t 28\.[0-9] significant, seat '
ok $? "the status line gives the selected factor's effect on it first"

# an edit: the study is redone around the new design for the same response
keys '>'                                       # k_t +10 %: 352000 N/m
wait_for '^k_t .* 352000 N/m +\+10\.0%'
stiff="--set k_t1=352000 --set k_t2=352000 --set k_t3=352000 --set k_t4=352000"
# shellcheck disable=SC2086
want=$(doe_top3 tyre_load_ratio_1 $stiff)
wait_for "│\*$(echo "$want" | head -1 | sed 's/ /  */; s/+/\\+/')"
[ -n "$want" ] && eventually gives "$want" panel_top3 tyre_load_ratio_1
ok $? "after k_t +10 %: = doe --response tyre_load_ratio_1 $stiff ($(echo $want))"
keys u
wait_for '^k_t .* 320000 N/m'

# two more responses: a length in m, and another sign pattern
for r in travel_1 cushion; do
  choose "$r"
  wait_for "│ $r \\(m\\) *\$"
  want=$(doe_top3 "$r")
  wait_for "│[* ]$(echo "$want" | head -1 | cut -d' ' -f1)"
  [ -n "$want" ] && eventually gives "$want" panel_top3 "$r"
  ok $? "$r: heading in m, top three effects = doe --response $r's ($(echo $want))"
done

# a name not in the table is refused with the list the table gives
choose tyre
wait_for '^tyre: no such response; one of seat, rail, z_b'; ok $? "an unknown response is refused, naming the table's"
wait_for '│ cushion \(m\) *$'; ok $? "and the panel keeps the last one"

# the scenario keeps the choice; reopening shows it
choose tyre_load_ratio_2
wait_for '│ tyre_load_ratio_2 \(1\) *$'
keys s C-u eff.params Enter
wait_for '^saved eff\.params'
grep -q '^# ridecomfort-workbench-view: view=design row=0 effects=tyre_load_ratio_2$' eff.params
ok $? "the saved scenario records the effects' response"
keys q
fresh -- tui -p eff.params
wait_for '^design factor '
wait_for '│ tyre_load_ratio_2 \(1\) *$'; ok $? "tui -p reopens it on the same response"
want=$(doe_top3 tyre_load_ratio_2 -p eff.params)
wait_for "│\*$(echo "$want" | head -1 | sed 's/ /  */; s/+/\\+/')"
[ -n "$want" ] && [ "$(panel_top3 tyre_load_ratio_2)" = "$want" ]
ok $? "with doe's effects ($(echo $want))"

# seat goes back to the two columns of every other test
choose seat
wait_for '│ seat m/s² +rail m/s² *$'; ok $? "E seat: seat and rail side by side again"
wait_for '^main effects on seat and rail'
keys q

done_testing
