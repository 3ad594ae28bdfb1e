#!/bin/sh
# Figures that survive print and reuse (issue 15): the rules are checked on the
# gnuplot script each figure keeps (--keep-script):
# - every pair of curves of a plot differs in dash, width or marker, not colour only;
# - legends sit outside the frame, comfort labels beside it;
# - titles name the vehicle, speed, road, weighting and band; a baseline says what
#   changed; no comfort bands on unweighted values; the rail's are guidance only;
# - Pareto's t-crit label gives alpha and the value, in a row of its own;
# - effects give physical levels and say when a table is not orthogonal;
# - PDF and SVG default to a report column; long titles wrap; a provenance footer.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
cd "$tmp" || exit 1
command -v gnuplot >/dev/null 2>&1 || { echo "1..0 # SKIP gnuplot not installed (Debian: gnuplot-nox)"; exit 0; }

# line_styles SCRIPT: "plot dash width point titled" for every line series of every
# plot command (one series a line, continued by ", \")
line_styles() {
  awk '
    /^plot / { p++; on = 1 }
    on {
      if ($0 ~ /with (lines|linespoints)/) {
        dt = "?"; lw = "?"; pt = "-"
        if (match($0, / dt [^ ]+/)) dt = substr($0, RSTART + 4, RLENGTH - 4)
        if (match($0, / lw [^ ]+/)) lw = substr($0, RSTART + 4, RLENGTH - 4)
        if (match($0, / pt [^ ]+/)) pt = substr($0, RSTART + 4, RLENGTH - 4)
        print p, dt, lw, pt, ($0 ~ / title /) ? "titled" : "untitled"
      }
      if ($0 !~ /, \\$/) on = 0
    }' "$1"
}
# same_style SCRIPT [all]: the pairs of titled (or all) line series of one plot that
# share dash, width and marker; empty when every pair differs
same_style() {
  line_styles "$1" | awk -v all="${2:-}" 'all != "" || $5 == "titled" { print $1, $2, $3, $4 }' |
    sort | uniq -d
}
# the title text of a script (set title, or a multiplot's), newlines as \012
titles() { grep -E "^set (title|multiplot .* title) " "$1"; }
# the footer of a script, its wrapped lines joined again by the space the wrap dropped
footer() { grep '^set label 1000 ' "$1" | sed "s/'\.\"\\\\012\"\.'/ /g"; }

"$rc" params --dump >my_van.params || exit 1
veh="-p my_van.params --road C --weighting wk"

# ---------------------------------------------------------------- curves and keys
for kind in psd transfer road speed weighting pareto effects; do
  "$rc" plot $kind -o $kind.png --keep-script $veh 2>err.$kind
  ok $? "plot $kind draws $(head -c 200 err.$kind)"
done
"$rc" plot psd -o psdb.png --keep-script $veh --baseline --set k_d=30000 &&
  "$rc" plot transfer -o transferb.png --keep-script $veh --baseline --set k_d=30000 &&
  "$rc" plot transfer --in-phase -o phaseb.png --keep-script $veh --baseline --set k_d=30000 &&
  "$rc" plot speed -o speedb.png --keep-script $veh --baseline --set k_d=30000 &&
  "$rc" plot psd -o psdn.png --keep-script $veh --weighting none
ok $? "the baseline and unweighted figures draw"

for f in psd psdb psdn transfer transferb phaseb road speed speedb weighting; do
  n=$(line_styles $f.gp | awk '$5 == "titled"' | wc -l)
  dup=$(same_style $f.gp)
  least=2; [ $f = road ] && least=1   # the road: one curve and its class's band
  [ "$n" -ge $least ] && [ -z "$dup" ]
  ok $? "$f: its $n named curves differ in dash, width or marker (alike: '$dup')"
done
for f in transferb phaseb; do
  dup=$(same_style $f.gp all)
  [ -z "$dup" ]; ok $? "$f: the unnamed baseline curves too differ from each other (alike: '$dup')"
done
grep -q "dt 1 lc rgb '#0072B2' title 'seat, W_k" psd.gp && grep -q "dt 2 lc rgb '#D55E00' title 'seat rail, W_k" psd.gp
ok $? "psd: seat solid, rail dashed"

bad=""
for f in psd psdb transfer road speed weighting pareto; do
  grep '^set key on' $f.gp | grep -vq 'outside' && bad="$bad $f"
  grep -q '^set key on' $f.gp || bad="$bad $f(no key)"
done
[ -z "$bad" ]; ok $? "every legend is outside the frame (inside:$bad)"

# ---------------------------------------------------------------- titles
missing=""
for f in psd transfer road pareto effects; do
  t=$(titles $f.gp)
  for want in "my\\\\_van.params" "60 km/h" "class C road" "W_k" "0.5–80 Hz"; do
    printf '%s' "$t" | grep -q -- "$want" || missing="$missing $f:$want"
  done
done
t=$(titles speed.gp)
for want in "my\\\\_van.params" "10–150 km/h" "class C road" "W_k" "0.5–80 Hz"; do
  printf '%s' "$t" | grep -q -- "$want" || missing="$missing speed:$want"
done
[ -z "$missing" ]; ok $? "titles name vehicle, speed, road, weighting and band (missing:$missing)"
"$rc" plot psd -o def.png --keep-script 2>/dev/null
titles def.gp | grep -q "default vehicle · 60 km/h · class B road · W_b · 0.5–80 Hz"
ok $? "without -p: 'default vehicle' and the defaults"
"$rc" plot psd -o set.png --keep-script --set m_b=1700 2>/dev/null
titles set.gp | grep -q "default vehicle with m\\\\_b=1700 · "; ok $? "one --set is named in the title"

for f in psdb transferb phaseb speedb; do
  grep -q "title 'baseline (k_{d} = 30000 instead of 39500)" $f.gp
  ok $? "$f: the baseline's legend says what changed"
done

# ---------------------------------------------------------------- comfort bands
grep -q "^set label 'not uncomfortable" speed.gp &&
  [ -z "$(grep "^set label '[a-z ]*uncomfortable" speed.gp | grep -v 'at graph 1.02, first ')" ]
ok $? "speed: the comfort labels sit beside the frame (graph x 1.02), not over the curves"
grep -q "^set rmargin 20" speed.gp; ok $? "speed: a right margin holds them"
grep -q "ISO 2631-1 Annex C, for'.\"\\\\012\".'the seat''s a_w (W_k);'.\"\\\\012\".'rail: guidance only" speed.gp
ok $? "speed: the labels say they are read against the seat's W_k a_w, the rail's are guidance only"
grep -q "title 'seat rail (comfort bands: guidance only)'" speed.gp; ok $? "speed: the rail's legend says so too"
"$rc" plot speed -o speedn.png --keep-script --weighting none
! grep -qi "uncomfortable\|Annex C\|^set arrow" speedn.gp && ! grep -q '^set rmargin' speedn.gp
ok $? "speed --weighting none: no comfort band, label or margin"
titles speedn.gp | grep -q "Unweighted r.m.s. acceleration against speed"; ok $? "and its title says unweighted"
# a small figure on a rough road: the five boundaries crowd a frame of about 150 px
# (360 less title, key, tics and footer); a label is two lines of 8.6 pt text, about
# 26 px, so labels must stand at least 0.15 of the range apart
"$rc" plot speed -o speed-rough.png --keep-script --road D --size 480x360
awk -F'first ' '/^set label .*uncomfortable/ { split($2, a, " "); print a[1] }' speed-rough.gp >ys
top=$(grep '^set yrange' speed-rough.gp | sed 's/.*:\(.*\)\]/\1/')
sort -g ys | awk -v top="$top" 'NR > 1 && $1 - last < 0.15 * top { bad = 1 } { last = $1 } END { exit bad || NR < 2 }'
ok $? "speed on road D at 480x360: comfort labels do not overlap each other ($(tr '\n' ' ' <ys)of $top)"

# ---------------------------------------------------------------- pareto
label=$(grep "^set label 't_{crit} = 2.101 (α = 0.05)'" pareto.gp)
ok $? "pareto: the t-crit line is labelled with its value and alpha ($label)"
y=$(printf '%s' "$label" | sed 's/.*, first \([0-9.]*\) .*/\1/')
# 13 bars at 0..12, each 0.32 high either side; the bar labels at whole numbers
awk -v y="$y" 'BEGIN { exit !(y > 12.32 + 0.1) }'; ok $? "pareto: the t-crit label (y = $y) is above the top bar"
grep "^set label" pareto.gp | grep -v "t_{crit}" | grep -v "^set label 1000 " |
  sed 's/.*, first \([-0-9.e]*\) .*/\1/' | awk -v y="$y" '$1 > y - 0.6 { bad = 1 } END { exit bad }'
ok $? "pareto: no bar label in the t-crit label's row"
# the rail at 90 km/h has c_e at |t| = 1.70 just short of t_crit = 2.101: its label,
# about 0.3 wide here (5 characters of 7.7 px on a frame of 10.4 over 720 px), would
# cover the line
"$rc" plot pareto --response rail --speed 90 -o p90.png --keep-script
grep "^set label '[−+]*[0-9.]*' at first " p90.gp | sed 's/.* at first \([0-9.e-]*\),.*/\1/' |
  awk '$1 > 2.101 - 0.35 && $1 < 2.101 { bad = 1 } END { exit bad }'
ok $? "pareto: no bar label covers the t-crit line"
"$rc" plot pareto -o long.png --keep-script --long-names
grep -q "^set ytics scale 0 (.*'k_{d} seat stiffness' " long.gp && grep -q "'c_{sr} rear suspension damping'" long.gp
ok $? "pareto --long-names: the factors' descriptions from the parameter table"

# ---------------------------------------------------------------- effects
"$rc" plot effects -o eff.png --keep-script --set k_d=40000 --size 800x500
grep -q "^set xtics ('−1'.\"\\\\012\".'28' -1, '+1'.\"\\\\012\".'52' 1)" eff.gp
ok $? "effects: k_d = 40000 at ±30 %: 28 and 52 under its panel"
grep -q "^set title 'k_{d} (kN/m) \*'" eff.gp; ok $? "effects: the unit with the name, and the star of a significant factor"
grep -q "^set multiplot layout 2,7 " eff.gp && ! grep -q "^plot \[0:1\]\[0:1\] NaN" eff.gp
ok $? "effects at 800x500: the key is in the title, no cell of labels to overflow"
titles eff.gp | grep -q "blue, \*: significant at α = 0.05; dashed: the mean of all 32 runs"
ok $? "effects: the key's words"
! titles eff.gp | grep -q "not orthogonal"; ok $? "effects: the paper's design is orthogonal, no note"
printf 'run,A,B,y\n1,-1,-1,1\n2,1,-1,3\n3,-1,1,2\n4,1,1,5\n5,1,1,5.2\n6,1,-1,3.1\n' >skew.csv
"$rc" plot effects --table skew.csv -o skew.png --keep-script 2>err; ok $? "effects of a table that is not orthogonal $(cat err)"
titles skew.gp | grep -q "the table is not orthogonal"; ok $? "effects: says when the table is not orthogonal"

# ---------------------------------------------------------------- sizes and wrapping
"$rc" plot weighting -o col.pdf --keep-script && cp col.gp colpdf.gp &&
  "$rc" plot weighting -o col.svg --keep-script
grep -q "^set terminal pdfcairo size 6.305556in,3.930556in enhanced font 'Helvetica,10' " colpdf.gp &&
  grep -aq "/MediaBox \[ 0 0 454 283 \]" col.pdf
ok $? "PDF: 16 x 10 cm (454 x 283 pt) with 10 pt text by default"
grep -q 'viewBox="0 0 605 378"' col.svg && grep -q "font 'Helvetica,10' " col.gp
ok $? "SVG: 16 x 10 cm at 96 px an inch by default"
"$rc" plot weighting -o big.pdf --size 900x620 --keep-script
grep -q "^set terminal pdfcairo size 12.5in,8.611111in enhanced font 'Helvetica,12'" big.gp
ok $? "PDF --size still sets the size"
"$rc" plot psd -o narrow.png --size 400x300 --keep-script
"$rc" plot psd -o wide.png --size 1400x800 --keep-script
[ "$(titles narrow.gp | grep -o '\\012' | wc -l)" -ge 3 ] && [ "$(titles wide.gp | grep -o '\\012' | wc -l)" -eq 2 ]
ok $? "a long title wraps to a narrow figure (and not in a wide one)"
long=$(printf 'a_vehicle_file_with_a_name_much_longer_than_a_title_should_hold_%s' x)
cp my_van.params "$long.params"
"$rc" plot road -o longname.png -p "$long.params" --keep-script
titles longname.gp | grep -q "a\\\\_vehicle\\\\_file\\\\_with\\\\_a\\\\_name\\\\_much\\\\_longer\\\\_than\\\\_a\\\\_ti… · 60 km/h"
ok $? "a vehicle name is cut at 48 characters"
"$rc" plot --help | grep -q "cut to 48 characters"; ok $? "and plot --help says so"

# ---------------------------------------------------------------- plot psd --output (issue 11)
# The area under the plotted PSD (trapezoids over the script's own data block, 400
# log-spaced points) against eval's r.m.s. squared of that output, worked here by awk.
# Tolerance 1e-4 relative: the trapezoid rule's error on that grid (about 2.5e-5
# measured on these spectra); eval's own integral is good to 1e-6.
cond="--road C --speed 90 --weighting wk"
"$rc" eval --format csv $cond >ev.csv
for pair in "tyre_load_1 N²/Hz Force" "tyre_load_ratio_2 1/Hz ratio" "travel_3 m²/Hz Displacement" \
            "cushion m²/Hz Displacement" "mount_defl_1 m²/Hz Displacement"; do
  set -- $pair
  out=$1
  "$rc" plot psd --output $out -o out-$out.png --keep-script $cond 2>err
  ok $? "plot psd --output $out draws $(cat err)"
  area=$(sed -n '/^\$p1s1 << EOD/,/^EOD/p' out-$out.gp | sed '1d;$d' |
    awk 'NR > 1 { s += ($1 - f) * ($2 + y) / 2 } { f = $1; y = $2 } END { printf "%.10g", s }')
  rms=$(awk -F, -v c="${out}_unweighted" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i } NR == 2 { print $k }' ev.csv)
  awk -v a="$area" -v r="$rms" 'BEGIN { d = a / (r * r) - 1; exit !(r > 0 && d < 1e-4 && d > -1e-4) }'
  ok $? "$out: the plotted PSD's area $area = eval's r.m.s.² $rms² to 1e-4"
  grep "^set ylabel" out-$out.gp | grep -q "$3.*($2)"; ok $? "$out: the axis is in $2"
  ! grep -qi "uncomfortable\|Annex C\|^set object" out-$out.gp && titles out-$out.gp | grep -q " · unweighted · "
  ok $? "$out: no comfort band, no shading, and the subtitle says unweighted"
done
"$rc" plot psd --output travel_1,travel_2,travel_3,travel_4 -o travel.png --keep-script $cond
n=$(line_styles travel.gp | awk '$5 == "titled"' | wc -l); dup=$(same_style travel.gp)
[ "$n" -eq 4 ] && [ -z "$dup" ]; ok $? "four travels: $n curves that differ in dash, width or marker (alike: '$dup')"
"$rc" plot psd --output seat -o oseat.png --keep-script $cond
grep -q "title 'seat, W_k (0.\([0-9]*\) m/s² r.m.s.)'" oseat.gp && grep -q "title 'seat, unweighted'" oseat.gp
ok $? "--output seat: weighted (as eval weights it) and unweighted"
"$rc" plot psd --output out.png --keep-script && [ -s out.png ]; ok $? "--output FILE.png is still the image"
expect_error "--output: two units in one figure" "^ridecomfort: --output: seat (m/s^2) and travel_1 (m) differ in unit" \
  plot psd --output seat,travel_1 -o fail.png
expect_error "--output: not an output" "^ridecomfort: --output: 'nose' is not an output" plot psd --output nose -o fail.png
expect_error "--output NAME: psd only" "^ridecomfort: --output travel_1: only psd plots" plot transfer --output travel_1 -o fail.png
expect_error "--output with --breakdown" "^ridecomfort: --breakdown: of the seat and rail" plot psd --output cushion --breakdown -o fail.png
expect_error "--output: five curves" "^ridecomfort: --output: 5 outputs; a PSD figure draws at most 4" \
  plot psd --output travel_1,travel_2,travel_3,travel_4,cushion -o fail.png
[ ! -e fail.png ]; ok $? "no image from a refused --output"

# ---------------------------------------------------------------- psd --breakdown: mode labels
# A vehicle whose roll and pitch modes lie 2 % apart (1.57 and 1.60 Hz): their labels
# would run into each other on the frequency axis. A label starts 3 % above its mode
# and is its characters 0.6 of its 9.6 pt font wide; the frame is at least 900 less
# 32 characters of 7.2 pt wide (670 pt, over log10(80/0.5) decades). Labels in one
# row must stand a label's width and half a character apart; rows 0.055 apart.
printf 'I_bx = 1010\nd_d = 0.8\n' >close.params
"$rc" plot psd --breakdown -p close.params --speed 90 --coherence 0.2 -o close.png --keep-script
grep "^set label '[0-9.]* Hz .* %' at first " close.gp |
  sed "s/^set label '\(.*\)' at first \([0-9.e+-]*\), graph \([0-9.e+-]*\) .*/\2 \3 \1/" >marks
awk '{ t = $0; sub(/^[^ ]* [^ ]* /, "", t); gsub(/[_{}^]/, "", t)
       dec = log(80 / 0.5) / log(10) / (900 - 32 * 0.6 * 12)
       print log($1) / log(10), $2, length(t) * 0.6 * 9.6 * dec, 0.5 * 0.6 * 9.6 * dec }' marks | sort -g >spans
awk '{ x[NR] = $1; y[NR] = $2; w[NR] = $3; g = $4 }
     END { close_pair = 0
           for (i = 1; i <= NR; i++) for (j = i + 1; j <= NR; j++) {
             same = y[i] - y[j] < 1e-9 && y[j] - y[i] < 1e-9
             if (same && x[j] - x[i] < w[i] + g) bad = 1
             if (!same && y[i] - y[j] < 0.055 - 1e-9 && y[j] - y[i] < 0.055 - 1e-9) bad = 1
             if (x[j] - x[i] < log(1.05) / log(10) && !same) close_pair = 1
           }
           exit bad || !close_pair || NR != 3 }' spans
ok $? "psd --breakdown: mode labels 2 % apart are stacked, the others a label's width apart ($(tr '\n' ';' <marks))"

# ---------------------------------------------------------------- the vehicle's name
{ printf 'name = "Van #2 \\"long\\" wheelbase"   # the name\n'; cat my_van.params; } >named.params
"$rc" plot psd -o named.png --keep-script -p named.params 2>err; ok $? "a named vehicle draws $(cat err)"
titles named.gp | grep -qF "Van #2 \"long\" wheelbase · 60 km/h · class B road"
ok $? "its title gives the file's name = entry, not the file's name"
[ "$(grep -o 'sha256 [0-9a-f]*' named.gp)" = "$(grep -o 'sha256 [0-9a-f]*' def.gp)" ]
ok $? "the name is not hashed: the same numbers, the same parameter hash"
"$rc" params -p named.params --dump >named2.params && "$rc" params -p named2.params --dump | cmp -s - named2.params &&
  grep -qxF 'name  = "Van #2 \"long\" wheelbase"' named2.params
ok $? "params --dump writes the name back, quoted, and it reads back the same"
"$rc" optimize -p named.params --vary k_d --minimize seat -o best.params >/dev/null &&
  grep -qxF 'name  = "Van #2 \"long\" wheelbase"' best.params
ok $? "optimize -o writes the name into the best design's file"
printf 'k_d = 30000\nname = tab\there\n' >tab.params
expect_error "a control character in a name: file, line, field" "^ridecomfort: tab.params:2: name: a control character" \
  plot psd -p tab.params -o fail.png
printf 'name = %s\n' "$(printf '%065d' 0)" >long.params
expect_error "a name over 64 bytes" "^ridecomfort: long.params:1: name: empty, or longer than the 64 bytes" \
  plot psd -p long.params -o fail.png
[ ! -e fail.png ]; ok $? "no image from a refused name"

# ---------------------------------------------------------------- drive and profile figures
# They chart a CSV: drive -o and profile -o record the vehicle, speed, road,
# weighting, band, parameter hash and command for the figure's title and footer.
dsha=$("$rc" params -p named.params --dump | awk '!/^#/ && NF && $1 != "name" {print $1 "=" $3}' | sha256sum | cut -c1-16)
"$rc" drive -p named.params --speed 36 --event bump:0.05:0.5@5 --weighting wk -o drv.csv >/dev/null &&
  "$rc" plot drive --table drv.csv -o drv.png --keep-script 2>err
ok $? "plot drive of a named vehicle $(cat err)"
titles drv.gp | grep -qF "Van #2 \"long\" wheelbase · 36 km/h · flat road · W_k · 0.5–80 Hz"
ok $? "plot drive: the title names vehicle, speed, road, weighting and band"
footer drv.gp | grep -q "^set label 1000 'ridecomfort [0-9.]* | [-0-9: ]* UTC | params sha256 $dsha | ridecomfort plot drive --table drv.csv -o drv.png --keep-script | data: ridecomfort drive -p named.params --speed 36 "
ok $? "plot drive: the footer, with the drive's parameter hash ($dsha) and its command"
"$rc" profile --road D --seed 3 -o prf.csv >/dev/null && "$rc" plot profile --table prf.csv -o prf.png --keep-script 2>err
ok $? "plot profile $(cat err)"
titles prf.gp | sed "s/'\.\"\\\\012\"\.'/ /g" | grep -q "class D), w 2, .*seed 3 · the road alone: no vehicle, unweighted · fit 0.0195–2.83 cycle/m"
ok $? "plot profile: the title names the road, says no vehicle and no weighting, and the fit band"
footer prf.gp | grep -q "^set label 1000 'ridecomfort [0-9.]* | .* | params sha256 $dsha | ridecomfort plot profile --table prf.csv .* | data: ridecomfort profile --road D --seed 3 -o prf.csv'"
ok $? "plot profile: the footer, with the profile command"
grep -v '^#' drv.csv >old.csv
"$rc" plot drive --table old.csv -o old.png --keep-script && titles old.gp | grep -q "from old.csv (its run''s vehicle and road not recorded)" &&
  grep -q "params sha256 not reco" old.gp
ok $? "plot drive of a file without the record says so"

# ---------------------------------------------------------------- provenance
SOURCE_DATE_EPOCH=86400 "$rc" plot psd -o prov.png --keep-script --speed 70
# the report's provenance line (rc_provenance_line); the hash is SHA-256 of the
# parameters as name=value lines, worked here by sha256sum from params --dump
sha=$("$rc" params --dump | awk '!/^#/ && NF {print $1 "=" $3}' | sha256sum | cut -c1-16)
grep -q "^set label 1000 'ridecomfort [0-9.]* | 1970-01-02 00:00 UTC | params sha256 $sha | ridecomfort plot psd -o prov.png --keep-script --speed 70' at screen" prov.gp
ok $? "the footer: version, date, parameter hash ($sha by sha256sum), command line"
h1=$(grep -o 'sha256 [0-9a-f]*' prov.gp) h2=$(grep -o 'sha256 [0-9a-f]*' def.gp)
h3=$(grep -o 'sha256 [0-9a-f]*' set.gp)
"$rc" plot psd -o "it's.png" --keep-script 2>err &&
  grep '^set label 1000 ' "it's.gp" | grep -qF -- "-o ''it''\"''\"''s.png''"
ok $? "a quote in the command line reaches the footer, no backslash for gnuplot's scanner $(cat err)"
[ "$h1" = "$h2" ] && [ "$h1" != "$h3" ]; ok $? "the hash follows the parameters, not the conditions ($h1, $h2, $h3)"
bad=""
for f in psd transfer road speed weighting pareto effects col; do
  grep -q "^set label 1000 'ridecomfort " $f.gp || bad="$bad $f"
done
[ -z "$bad" ]; ok $? "every figure carries it (missing:$bad)"

# ---------------------------------------------------------------- sensitivity figures
"$rc" sensitivity -N 64 --bootstrap 50 --format csv --speeds 60,90 -o sens.csv 2>err
ok $? "a Sobol table to chart $(cat err)"
"$rc" plot sensitivity --table sens.csv --speed 90 --response rail -o sens.png --keep-script 2>err
ok $? "plot sensitivity --table: from the file, not recomputed $(cat err)"
# the ST bars (the first data block) hold the file's ST of rail at 90 km/h
want=$(awk -F, '$1 == "rail" && $2 == 90 { printf "%.6g\n", $6 }' sens.csv | sort -g | tr '\n' ' ')
got=$(sed -n '/^\$p1s1 << EOD/,/^EOD/p' sens.gp | sed '1d;$d' | awk '{ printf "%.6g\n", $1 }' | sort -g | tr '\n' ' ')
[ -n "$want" ] && [ "$want" = "$got" ]; ok $? "its S_T bars are the file's (want: $want; got: $got)"
titles sens.gp | grep -q "Sobol indices of the rail r.m.s. at 90 km/h, from sens.csv"; ok $? "the title names the file"
expect_error "--table with two speeds and no --speed" "sens.csv:1: rows at 60, 90 km/h; choose them with --speed" \
  plot sensitivity --table sens.csv -o fail.png
expect_error "--table: a speed it lacks" "sens.csv:1: --speed: no rows at 70 km/h (the table has 60, 90 km/h)" \
  plot sensitivity --table sens.csv --speed 70 -o fail.png
"$rc" sensitivity --method morris -N 8 --format csv -o morris.csv 2>/dev/null
expect_error "--table: a Morris table" "morris.csv:1: no column 's1': .*(a Morris table has no S1 or ST)" \
  plot sensitivity --table morris.csv -o fail.png
sed '3s/,0\.[0-9]*,/,x,/' sens.csv >bad.csv
expect_error "--table: not a number, at its line and field" "bad.csv:3: s1: 'x' is not a finite number" \
  plot sensitivity --table bad.csv --speed 60 -o fail.png
expect_error "--table takes no vehicle" "-p: not with --table" \
  plot sensitivity --table sens.csv -p my_van.params -o fail.png
[ ! -e fail.png ]; ok $? "no image from a refused table"

"$rc" plot effects-map --measure st -o st.png --keep-script 2>err; ok $? "plot effects-map --measure st $(cat err)"
titles st.gp | grep -q "^set multiplot .*Total-order Sobol indices S_T of the seat r.m.s. against speed (N = 128, ±30 %)"
ok $? "the ST map says what it shows"
cells=$(sed -n '/^\$p1s1 << EOD/,/^EOD/p' st.gp | sed '1d;$d')
[ "$(printf '%s\n' "$cells" | wc -l)" -eq $((8 * 13)) ] &&
  printf '%s\n' "$cells" | awk '$3 < 0 || $3 > 1 { bad = 1 } $3 == 1 { ones++ } END { exit bad || ones != 8 }'
ok $? "8 speeds x 13 factors, each speed's S_T scaled to its largest (0..1, one 1 a speed)"
expect_error "--measure on another kind" "--measure: only effects-map" plot psd --measure st -o fail.png
expect_error "--measure: a bad value" "--measure: 'sobol' is not effect or st" plot effects-map --measure sobol -o fail.png

# ---------------------------------------------------------------- carpet and front
"$rc" plot carpet --vary c_sf=1000:3000:6 --vary k_d=log:20000:80000:6 --response seat \
  -p my_van.params -o carpet.png --keep-script 2>err; ok $? "plot carpet $(cat err)"
grep '^set key on' carpet.gp | grep -q outside && titles carpet.gp | grep -q "my\\\\_van.params, at 60 km/h" &&
  grep -q "^set label 1000 'ridecomfort .* | ridecomfort plot carpet --vary c_sf=1000:3000:6 " carpet.gp
ok $? "carpet: key above the frame, the vehicle in the title, the footer with the command"

done_testing
