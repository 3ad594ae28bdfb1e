#!/bin/sh
# drive and profile on the command line: reports, the CSV layouts, the sample profile,
# and every bad-input path (one line naming file, line and field; exit 2; no output).
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
sample="$RC_SRCDIR/share/profiles/sample-class-c-hump.csv"
cd "$tmp" || exit 1

"$rc" drive --help | grep -q 'Usage: ridecomfort drive'; ok $? "drive --help"
"$rc" profile --help | grep -q 'Usage: ridecomfort profile'; ok $? "profile --help"
"$rc" --help | grep -q '^  drive'; ok $? "drive is listed in ridecomfort --help"
"$rc" --help | grep -q '^  profile'; ok $? "profile is listed in ridecomfort --help"
! { "$rc" drive --help; "$rc" profile --help; } | grep -qF '%%'; ok $? "no doubled percent sign in the help"

# A 50 mm bump at 36 km/h on a flat road: 10 m/s, the rear axle 2.8 m behind.
"$rc" drive --speed 36 --event bump:0.05:0.5@5 --output seat,mount_4 -o b.csv >rep
ok $? "drive over a bump"
grep -q 'front axle at 0.500 s, rear at 0.780 s' rep; ok $? "report: the rear meets it L/v later"
for w in 'a_w (m/s^2)' 'MTVV (m/s^2)' 'MTVV/a_w' 'VDV (m/s^1.75)' 'crest factor' 'peak (m/s^2)'; do
  grep -qF "$w" rep; ok $? "report: $w"
done
grep -q '^seat a_w: .*(ISO 2631-1 Annex C)' rep; ok $? "report: the comfort reaction beside a_w"
grep -v '^#' b.csv | head -1 | grep -qx 'time,seat,mount_4,seat_w,seat_rms,rail_w,rail_rms'
ok $? "CSV: time, the --output list, then weighted and running r.m.s."
grep -q '^# event bump:0.05:0.5@5 front 0.5 s rear 0.78 s' b.csv; ok $? "CSV marks the event"
# the duration: rear axle past the bump's end (5.5 + 2.8 m at 10 m/s) and 5 s more
tail -1 b.csv | grep -q '^5.83,'; ok $? "default duration: the rear axle clears the bump, 5 s more"
awk -F, '!/^#/ && NR > 5 && $1 < 0.5 && ($2 > 1e-9 || $2 < -1e-9) { bad = 1 } END { exit bad }' b.csv
ok $? "nothing moves before the front wheels reach the bump"

"$rc" drive --speed 30 --profile "$sample" --exposure 8 >h.txt; ok $? "drive the sample profile"
grep -q 'A(8)' h.txt && grep -q 'caution zone' h.txt; ok $? "--exposure: A(8) and the caution zone"
"$rc" profile --profile "$sample" >p.txt; ok $? "profile reads the sample"
grep -Eq '^ISO 8608 class +C +C' p.txt; ok $? "the sample classifies as class C"
head -1 "$sample" | grep -q 'synthesised road, not a measurement'; ok $? "the sample says what it is"

"$rc" profile --road D --seed 3 -o psd.csv --write-profile d.csv >d.txt; ok $? "profile synthesises class D"
grep -Eq '^ISO 8608 class +D +D' d.txt; ok $? "a synthesised class D classifies as D"
grep -v '^#' psd.csv | head -1 | grep -qx 'n,left,right'; ok $? "PSD CSV: n,left,right"
"$rc" profile --profile d.csv >d2.txt; ok $? "the written profile reads back"
[ "$(grep '^IRI' d.txt)" = "$(grep '^IRI' d2.txt)" ]; ok $? "and gives the same IRI"

# The same seed gives the same road; another seed another.
"$rc" drive --duration 5 --seed 7 -o s7.csv >/dev/null && "$rc" drive --duration 5 --seed 7 -o s7b.csv >/dev/null
grep -v "^# command: " s7.csv >s7.data; grep -v "^# command: " s7b.csv | cmp -s - s7.data; ok $? "--seed: reproducible (all but the command line, whose -o differs)"
"$rc" drive --duration 5 --seed 8 -o s8.csv >/dev/null; ! cmp -s s7.csv s8.csv; ok $? "another seed, another road"

# Bad input
printf '0,0\n0.1,0\n0.2,0\n0.35,0\n0.4,0\n' >gap.csv
expect_error "non-uniform spacing: file, line, field" 'gap.csv:4: spacing' drive --profile gap.csv
printf '# x\n0,0\n0.1,zero\n' >num.csv
expect_error "bad elevation: file, line, field" 'num.csv:3: left' drive --profile num.csv
expect_error "missing profile file" 'nofile.csv' drive --profile nofile.csv
expect_error "profile and road class together" 'not both' drive --profile "$sample" --road B
expect_error "bad event kind" '--event' drive --event bumpy:0.05:0.5@5
expect_error "a rate under 20 Hz" "^ridecomfort: --rate: '19.5' is outside 20-100000 Hz$" drive --rate 19.5
expect_error "a rate over 100 kHz" "^ridecomfort: --rate: '1e6' is outside 20-100000 Hz$" drive --rate 1e6
expect_error "a profile spacing over 1 m" "^ridecomfort: --spacing: '1.5' is outside 0.001-1 m$" profile --spacing 1.5
expect_error "a profile spacing under 1 mm" "^ridecomfort: --spacing: '0.0009' is outside 0.001-1 m$" profile --spacing 0.0009
expect_error "event without distance" '--event' drive --event bump:0.05:0.5
expect_error "negative height" '--event' drive --event bump:-1:0.5@5
expect_error "--length and --duration" 'not both' drive --length 10 --duration 10
expect_error "bad --output" '--output' drive --output seat,nose
expect_error "bad --exposure" '--exposure' drive --exposure 30
expect_error "a rate that cannot sample the band" 'does not sample' drive --rate 100
expect_error "bad --coherence" '--coherence' drive --coherence 2
expect_error "--iri with --road" '--iri' profile --road B --iri 3
"$rc" drive --event bump:0.05:0.5@5 -o /nonexistent/dir/x.csv >out 2>err; st=$?
[ $st -ne 0 ] && [ ! -s out ]; ok $? "an unwritable -o fails without a report"
# Plots of the two files (gnuplot at run time)
if command -v gnuplot >/dev/null 2>&1; then
  "$rc" plot drive --table b.csv -o drive.png --keep-script; ok $? "plot drive draws a PNG"
  [ -s drive.png ] && head -c 4 drive.png | grep -q PNG; ok $? "plot drive: a PNG file"
  grep -q "bump:0.05:0.5.@5" drive.gp; ok $? "plot drive marks the event"
  grep -q "MTVV seat" drive.gp; ok $? "plot drive marks the MTVV"
  "$rc" plot profile --table psd.csv -o psd.svg; ok $? "plot profile draws an SVG"
  grep -q 'ISO 8608 class bounds' psd.svg; ok $? "plot profile: the class bounds"
else
  for k in 1 2 3 4 5 6; do ok 0 "plot drive/profile # SKIP gnuplot not installed"; done
fi
expect_error "plot drive: a file without the columns" "no column 'time'" plot drive --table psd.csv -o x.png
expect_error "plot profile: needs --table" 'needs --table' plot profile -o x.png
done_testing
