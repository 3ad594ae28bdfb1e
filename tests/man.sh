#!/bin/sh
# Man pages: lint-clean, and ridecomfort-params(5) current with the parameter table.
. "${RC_SRCDIR:-.}/tests/tap.sh"
for page in "$RC_SRCDIR"/man/*.[0-9]; do
  out=$(LC_ALL=C groff -man -ww -z "$page" 2>&1)
  [ -z "$out" ]; ok $? "groff -man -ww lint: $(basename "$page")${out:+: $out}"
done
"$RC_GEN_MAN" | cmp -s - "$RC_SRCDIR/man/ridecomfort-params.5"
ok $? "ridecomfort-params.5 is generated from the table (run 'make man')"
# the name lists of ridecomfort(1) (outputs, responses, comfort reactions) are the tables'
"$RC_GEN_LISTS" < "$RC_SRCDIR/man/ridecomfort.1" | cmp -s - "$RC_SRCDIR/man/ridecomfort.1"
ok $? "ridecomfort.1's generated lists are current (run 'make man')"
for block in outputs responses comfort; do
  grep -q "^\.\\\\\" {{{ generated: $block\$" "$RC_SRCDIR/man/ridecomfort.1"
  ok $? "ridecomfort.1 has the generated $block list"
done
missing="" n_params=0
for p in $("$RC_BIN" params | awk '{print $1}'); do
  n_params=$((n_params + 1))
  # the entry itself (".BR name \" (unit ..."), not a mention in the text
  grep -q "^\.BR $p \"" "$RC_SRCDIR/man/ridecomfort-params.5" || missing="$missing $p"
done
[ "$n_params" -gt 0 ] && [ -z "$missing" ]
ok $? "every parameter of 'ridecomfort params' ($n_params) is in ridecomfort-params(5)${missing:+ (missing:$missing)}"
# every subcommand listed in --help has a section in ridecomfort(1)
missing=""
for cmd in $("$RC_BIN" --help | awk '/^Commands:/ {on = 1; next} on && NF == 0 {on = 0} on {print $1}'); do
  grep -q "^\.B $cmd\$" "$RC_SRCDIR/man/ridecomfort.1" || missing="$missing $cmd"
done
[ -z "$missing" ]; ok $? "every command of --help is documented in ridecomfort(1)${missing:+ (missing:$missing)}"
done_testing
