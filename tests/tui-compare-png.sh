#!/bin/sh
# The workbench's A/B comparison exported as a PNG (issue 16), driven for real at
# 80x24 (tmux): pin the shipped design, soften the seat, export. compare.png is a
# 900x620 PNG beside compare.csv, and its gnuplot script (compare.gp, kept to
# restyle) overlays the two weighted seat PSDs in different dashes and colours,
# each titled with the r.m.s. `ridecomfort eval` gives that design, under a title
# naming vehicle, speed, road and weighting, the legend outside the frame, the
# provenance footer at the foot.
. "${RC_SRCDIR:-.}/tests/tui-lib.sh"
command -v gnuplot >/dev/null 2>&1 || { echo "1..0 # SKIP gnuplot not installed (Debian: gnuplot-nox)"; exit 0; }

fresh -- tui
wait_for '^design factor '
keys P
wait_for '^pinned this design as A '; ok $? "P pins the shipped design as A"
keys j j j j j j j '<'                          # k_d 39500 -> 35550 N/m (-10 %)
wait_for '^k_d .* 35550 N/m +-10\.0%'
keys p C-u "$tmp/out" Enter
wait_for "^wrote $(literal "$tmp/out/psd.png"), "; ok $? "p exports, the comparison too"
[ -s out/compare.csv ] && [ -s out/compare.png ] && [ -s out/compare.gp ]
ok $? "compare.png and its script compare.gp beside compare.csv"
files=$(ls -A out | tr '\n' ' ')
[ "$files" = "compare.csv compare.gp compare.png effects-seat.png pareto-seat.png psd.png " ]
ok $? "and nothing else: no temporary left ($files)"

# the image: a PNG of the figure's size
if command -v file >/dev/null 2>&1; then
  file out/compare.png | grep -q 'PNG image data, 900 x 620'
  ok $? "compare.png is a 900 x 620 PNG ($(file -b out/compare.png))"
elif command -v python3 >/dev/null 2>&1; then
  python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24)
sys.exit(0 if d[:8]==b"\x89PNG\r\n\x1a\n" and struct.unpack(">II",d[16:24])==(900,620) else 1)' out/compare.png
  ok $? "compare.png is a 900 x 620 PNG"
else
  skip "compare.png is a 900 x 620 PNG" "neither file nor python3 is installed"
fi

# the script: one plot, two titled line series, each its own dash
gp=out/compare.gp
series=$(awk '/^plot / { on = 1 } on && / with lines / { print } on && !/, \\$/ { on = 0 }' $gp)
[ "$(echo "$series" | grep -c " title '")" -eq 2 ]; ok $? "two curves, both in the legend"
dashes=$(echo "$series" | sed -n 's/.* dt \([0-9]*\) .*/\1/p' | sort -u | wc -l)
colors=$(echo "$series" | sed -n "s/.* lc rgb '\([^']*\)'.*/\1/p" | sort -u | wc -l)
[ "$dashes" -eq 2 ] && [ "$colors" -eq 2 ]; ok $? "they differ in dash and in colour ($dashes dashes, $colors colours)"
now=$(seat_of_eval --set k_d=35550) pin=$(seat_of_eval)
echo "$series" | grep -q "title 'now: $now m/s² r.m.s.'" &&
  echo "$series" | grep -q "title 'pin A (k_{d} = 39500 instead of 35550): $pin m/s² r.m.s.'"
ok $? "the legend: now at eval's seat for k_d 35550 ($now), pin A at eval's for the shipped one ($pin) and what differs"
# the data blocks differ where the seat cushion acts (a softer seat: another curve)
[ "$(sed -n '/^\$p1s1 << EOD/,/^EOD/p' $gp | sed 1d)" != "$(sed -n '/^\$p1s2 << EOD/,/^EOD/p' $gp | sed 1d)" ]
ok $? "the two curves' data differ"
grep -q "^set multiplot .*title 'Seat acceleration PSD (weighted): now and the pinned designs'.*default vehicle · 60 km/h · class B road · W_b · 0.5–80 Hz" $gp
ok $? "the title names the vehicle, speed, road, weighting and band"
grep -q '^set key on outside ' $gp; ok $? "the legend sits outside the frame"
grep -Eq "^set label .*'ridecomfort [0-9.]+ \| .* \| params sha256 [0-9a-f]+ \| ridecomfort \(workbench\)'" $gp
ok $? "the provenance footer"
# a directory holding only a comparison is asked about too, and "n" keeps it
mkdir -p only && cp out/compare.png only/compare.png && cksum only/compare.png >only.sum
keys p C-u "$tmp/only" Enter
wait_for "^$(literal "$tmp/only")/ has plots: overwrite them\? y/n"
ok $? "export asks before overwriting a lone compare.png"
keys n
wait_for '^no plots exported'
cksum only/compare.png | cmp -s - only.sum && [ "$(ls -A only)" = "compare.png" ]
ok $? "n: nothing written, compare.png untouched"
keys q y
done_testing
