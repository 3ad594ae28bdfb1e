#!/bin/sh
# The workbench's Sobol key (issue 14) driven for real at 80x24 (tmux): S runs the
# core's Sobol study in the background, keys act meanwhile, Esc cancels, and the
# panel's ranking equals `ridecomfort sensitivity --method sobol` (a separate path:
# the command line's parsing, study and emitter) at the same N, seed, speed, road
# and range, to the 4 decimals both print.
. "${RC_SRCDIR:-.}/tests/tui-lib.sh"

# the panel's rows: "name S1 ST +-ST" (the right-hand side of the rule), in order
panel_rows() {
  screen | awk '{ n = split($0, a, "│"); if (n < 2) next; split(a[2], f, " ") }
    f[1] ~ /^[a-z]_[a-z]+$/ && f[2] ~ /^-?[0-9]\.[0-9][0-9][0-9][0-9]$/ && f[4] ~ /^±/ {
      sub(/^±/, "", f[4]); print f[1], f[2], f[3], f[4] }'
}
# the CLI's rows for one response: "name S1 ST +-ST", by ST as it prints them
cli_rows() {
  "$rc" sensitivity --method sobol -N 512 --seed 1 --range 0.2 --speed 70 --road C \
    --response "$1" 2>/dev/null | awk '$1 ~ /^[a-z]_[a-z]+$/ && NF == 5 { print $1, $2, $4, $5 }'
}

fresh -- tui --range 0.2
wait_for '^design factor '
keys G k k k k '>' j +                        # speed 70 km/h, road C
wait_for '70 km/h, road C'; ok $? "the study's conditions set: 70 km/h, road C"
keys S
wait_for '^Sobol [0-9]+/7680 runs; Esc cancels *$'; ok $? "S runs the Sobol study in the background, runs counted"
wait_for '│Sobol N=512 ±20% seat *$'; ok $? "the panel's heading names N, the range and the response"
keys g '>'                                   # keys go on: k_t +10 %
wait_for '^k_t .* 352000 N/m +\+10\.0%'
wait_for '│running: [0-9]+/7680 runs; Esc *$'
ok $? "keys act while it runs (k_t 320000 -> 352000 with the study still running)"
keys u                                       # back to the design the study is for
wait_for '^k_t .* 320000 N/m +0\.0%'
wait_for '^Sobol N = 512 done in [0-9.]+ s: seat led by '; ok $? "it says when it is done"
wait_for '│input +S1 +ST +±ST *$'
! screen | grep -q 'earlier design'; ok $? "the result is for the design now (not marked earlier)"
want=$(cli_rows seat)
first_row() { panel_rows | head -1; }
[ -n "$want" ] && eventually gives "$(echo "$want" | head -1)" first_row
ok $? "seat: the top factor, S1, ST and its interval = sensitivity's ($(echo "$want" | head -1); panel $(first_row))"
rows_are_clis() { got=$(panel_rows); n=$(echo "$got" | wc -l); [ "$n" -ge 5 ] && [ "$got" = "$(echo "$want" | head -"$n")" ]; }
eventually rows_are_clis
ok $? "seat: the $n rows shown are sensitivity's first $n, in its order"
keys c                                       # the rail's
wait_for '│Sobol N=512 ±20% rail *$'
want=$(cli_rows rail)
[ -n "$want" ] && eventually gives "$(echo "$want" | head -1)" first_row
ok $? "rail: the top factor = sensitivity's ($(echo "$want" | head -1); panel $(panel_rows | head -1))"
keys c
# an edit makes the result an earlier design's; S runs a new study, Esc cancels it
keys '>'
wait_for '│earlier design: S reruns *$'; ok $? "after an edit the panel says its result is an earlier design's"
keys S
wait_for '│running: [0-9]+/7680 runs; Esc *$'
keys Escape
wait_for '^Sobol study cancelled; the panel keeps the last one *$'; ok $? "Esc says it cancelled the study"
settle   # the cancel is drawn (it waited for that, not for a time): no progress comes back
! screen | grep -Eq 'Sobol [0-9]+/7680|running:'; ok $? "Esc: nothing of the study runs on"
keys S
wait_for '│running: '
keys S
wait_for '^Sobol panel hidden \(the study goes on\); S shows it *$'; ok $? "S hides the panel, the study going on"
wait_for '│Main effects'; ok $? "the main effects are back in its place"
keys Escape q y

# the audit and the study at once: each one's end is said, and kept in the log
fresh -- tui
wait_for '^design factor '
keys A
wait_for '^audit: full factorial [0-9]+/8192 runs'
keys S
wait_for '│running: [0-9]+/7680 runs; Esc *$'; ok $? "S runs beside the audit (A)"
# both ended: neither one's progress on the screen for a second (the one still
# running shows its progress again within a quarter second of the other's end)
i=0 quiet=0
while [ $i -lt $((2 * wait_ticks)) ] && [ $quiet -lt 10 ]; do
  if screen | grep -Eq '^audit: full factorial|^Sobol [0-9]+/|│running: '; then quiet=0
  else quiet=$((quiet + 1)); fi
  sleep 0.1; i=$((i + 1))
done
[ $quiet -ge 10 ]; ok $? "both end"
settle
keys L
wait_for 'at 60 km/h \(seat\),'; ok $? "the audit's verdict is in the log, not overwritten by the study's progress"
wait_for 'Sobol N = 512 done in '; ok $? "and so is the study's end"
keys q q
done_testing
