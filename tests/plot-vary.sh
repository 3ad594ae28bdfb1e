#!/bin/sh
# ridecomfort plot carpet and plot front: real images of the requested size, the
# hatched cells are those where the limit is broken, the marks where they belong.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
cd "$tmp" || exit 1
command -v gnuplot >/dev/null || { echo "1..0 # SKIP gnuplot not installed (Debian: gnuplot-nox)"; exit 0; }

# "W H" of a PNG's IHDR chunk, or "bad"
png_size() {
  set -- $(od -An -v -tu1 -N24 "$1" 2>/dev/null)
  if [ $# -eq 24 ] && [ "$1 $2 $3 $4 $5 $6 $7 $8" = "137 80 78 71 13 10 26 10" ]; then
    echo "$(( (${17} << 24) | (${18} << 16) | (${19} << 8) | ${20} ))" \
         "$(( (${21} << 24) | (${22} << 16) | (${23} << 8) | ${24} ))"
  else
    echo bad
  fi
}

"$rc" plot carpet --help | grep -q "Usage: ridecomfort plot carpet"; ok $? "plot carpet --help"
"$rc" plot front --help | grep -q "Usage: ridecomfort plot front"; ok $? "plot front --help"
"$rc" plot --help | grep -q "^  carpet "; ok $? "plot --help lists carpet"

grid="--vary c_sf=1000:3000:12 --vary k_d=log:20000:80000:9"
"$rc" optimize --vary c_sf=1000:3000 --vary k_d=20000:80000 --minimize seat --subject-to 'rail<=0.4' -o best.params >/dev/null
# shellcheck disable=SC2086
"$rc" plot carpet $grid --response seat --subject-to 'rail<=0.4' --optimum best.params \
  --size 700x500 --keep-script -o carpet.png; ok $? "plot carpet"
[ "$(png_size carpet.png)" = "700 500" ]; ok $? "carpet: a 700x500 PNG ($(png_size carpet.png))"
# shellcheck disable=SC2086
"$rc" sweep $grid >s.csv
want=$(awk -F, 'NR > 1 && $7 > 0.4 { n++ } END { print n + 0 }' s.csv)
got=$(awk '/^\$p1broken << EOD/ { on = 1; next } /^EOD/ { on = 0 } on { n++ } END { print n + 0 }' carpet.gp)
[ "$want" -gt 0 ] && [ "$got" = "$want" ]; ok $? "carpet: the hatched cells are the sweep's points with rail > 0.4 ($got of 108)"
cells=$(awk '/^\$p1map << EOD/ { on = 1; next } /^EOD/ { on = 0 } on { n++ } END { print n + 0 }' carpet.gp)
[ "$cells" -eq 108 ]; ok $? "carpet: 12 x 9 cells ($cells)"
c=$(awk -F"= *" '$1 ~ /^c_s1 / { split($2, a, " "); printf "%.7g", a[1] }' best.params)
grep -q "^$c 20000$" carpet.gp; ok $? "carpet: the optimum marked at the file's c_sf ($c) and k_d"
"$rc" plot carpet $grid --response seat -o nolimit.png; ok $? "carpet without limits"

"$rc" plot front --vary c_sf --vary c_sr --vary c_d --minimize seat --against z_e --points 6 \
  --level c_sr=-0.5 --keep-script -o front.png; ok $? "plot front"
[ "$(png_size front.png)" = "900 700" ]; ok $? "front: a 900x700 PNG"
# the six points fall in seat as they rise in z_e, and the front's seat end is the seat optimum
awk '/^\$p1s1 << EOD/ { on = 1; next } /^EOD/ { on = 0 } on { n++; if (n > 1 && !($1 > x && $2 < y)) bad = 1; x = $1; y = $2 }
     END { exit !(n == 6 && !bad) }' front.gp
ok $? "front: six points, z_e rising as seat falls"
best=$("$rc" optimize --vary c_sf --vary c_sr --vary c_d --minimize seat --level c_sr=-0.5 --format csv | awk -F, '$1 == "objective" { print $4 }')
awk -v b="$best" '/^\$p1s1 << EOD/ { on = 1; next } /^EOD/ { on = 0 } on { y = $2 }
     END { d = y / b - 1; if (d < 0) d = -d; exit !(d < 1e-5) }' front.gp
ok $? "front: its last point is the seat optimum ($best)"
grep -q "'current design'" front.gp && grep -q "'baseline'" front.gp; ok $? "front: current design and baseline marked"

expect_error "carpet needs two variables" "give two --vary" plot carpet --vary k_d=1e4:2e4:3 --response seat -o x.png
expect_error "carpet needs a response" "--response RESPONSE is required" plot carpet $grid -o x.png
expect_error "front needs --against" "--against RESPONSE is required" plot front --vary c_sf --minimize seat -o x.png
expect_error "front: two different responses" "is the response minimised" plot front --vary c_sf --minimize seat --against seat -o x.png
expect_error "carpet: a bad --optimum file" "nosuch.params" plot carpet $grid --response seat --optimum nosuch.params -o x.png
expect_error "plot needs -o" "-o FILE is required" plot front --vary c_sf --minimize seat --against z_e
expect_error "carpet: an unknown option names carpet's help" \
  "^ridecomfort: plot carpet: unknown option '--bogus'; see 'ridecomfort plot carpet --help'$" plot carpet --bogus
expect_error "front: a value missing names front's help" \
  "^ridecomfort: --size needs a value; see 'ridecomfort plot front --help'$" plot front --size
done_testing
