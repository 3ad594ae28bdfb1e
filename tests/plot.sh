#!/bin/sh
# ridecomfort plot: every kind writes a real image of the requested size; gnuplot
# missing, lacking its terminal or failing leaves no file; awkward file names work.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
table1="${RC_SRCDIR:-.}/share/paper-table1.csv"
cd "$tmp" || exit 1

gnuplot=$(command -v gnuplot) || { echo "1..0 # SKIP gnuplot not installed (Debian: gnuplot-nox)"; exit 0; }

# png_size FILE: "W H" from the IHDR chunk, or "bad" when FILE is not a PNG
# (signature 89 50 4e 47 0d 0a 1a 0a, then chunk length 13 and "IHDR").
png_size() {
  set -- $(od -An -v -tu1 -N24 "$1" 2>/dev/null)
  if [ $# -eq 24 ] && [ "$1 $2 $3 $4 $5 $6 $7 $8" = "137 80 78 71 13 10 26 10" ] &&
     [ "${13} ${14} ${15} ${16}" = "73 72 68 82" ]; then
    echo "$(( (${17} << 24) | (${18} << 16) | (${19} << 8) | ${20} ))" \
         "$(( (${21} << 24) | (${22} << 16) | (${23} << 8) | ${24} ))"
  else
    echo bad
  fi
}

# is_png DESC FILE W H
is_png() {
  got=$(png_size "$2")
  [ "$got" = "$3 $4" ]; ok $? "$1 (PNG $3x$4; got: $got)"
}

# no_leftovers DESC DIR: DIR holds nothing but what the test put there itself
only_files() {
  desc=$1 dir=$2; shift 2
  got=$(cd "$dir" && ls -A | sort | tr '\n' ' ')
  want=$(printf '%s\n' "$@" | sed '/^$/d' | sort | tr '\n' ' ')
  [ "$got" = "$want" ]; ok $? "$desc (left: '$got')"
}

# ---------------------------------------------------------------- every kind
for kind in psd transfer road speed pareto effects weighting; do
  "$rc" plot $kind -o $kind.png --size 640x480 2>err.$kind
  ok $? "plot $kind exits 0 $(head -c 300 err.$kind)"
  is_png "plot $kind writes a PNG of the requested size" $kind.png 640 480
  [ ! -s err.$kind ]; ok $? "plot $kind is quiet on stderr"
done
only_files "no temporary files left beside the images" . \
  psd.png transfer.png road.png speed.png pareto.png effects.png weighting.png \
  err.psd err.transfer err.road err.speed err.pareto err.effects err.weighting
rm -f ./*.png err.*

"$rc" plot psd -o default.png; ok $? "plot psd at the default size"
is_png "the default psd size is 900x620" default.png 900 620
"$rc" plot effects -o e.png; is_png "the default effects size is 1500x700" e.png 1500 700
"$rc" plot transfer --in-phase -o t.png --size 700x500; is_png "transfer --in-phase" t.png 700 500
"$rc" plot pareto --response rail --speed 90 -o p.png; is_png "pareto of the rail at 90 km/h" p.png 900 620
"$rc" plot effects --response theta_e --size 1200x600 -o e2.png
is_png "effects of an unweighted response" e2.png 1200 600
"$rc" plot speed --speeds 20:100 --road C -o s.png; is_png "speed over a range, road C" s.png 900 620
"$rc" plot road --gd0 1e-4 --waviness 2.5 -o r.png; is_png "road with a custom G_d(n0) and w" r.png 900 620
"$rc" plot psd --weighting none -o n.png; is_png "psd unweighted only" n.png 900 620

"$rc" plot psd -o b.png --keep-script --baseline --set k_d=30000 2>err
ok $? "psd --baseline --set: a second vehicle"
is_png "baseline psd" b.png 900 620
grep -qF "title 'baseline (k_{d} = 30000 instead of 39500): seat, W_b" b.gp; ok $? "the baseline curves are in the script, saying what changed"
"$rc" plot speed -o bs.png --baseline --level c_sr=1 --size 500x400; is_png "speed with a baseline" bs.png 500 400
"$rc" plot transfer -o bt.png -p /dev/null --baseline; is_png "transfer against the default vehicle" bt.png 1300 560

# ---------------------------------------------------------------- formats
"$rc" plot weighting -o w.svg --size 640x480; ok $? "svg"
head -c 5 w.svg | grep -q '^<?xml' && grep -q 'viewBox="0 0 640 480"' w.svg
ok $? "svg of the requested size"
"$rc" plot pareto -o w.pdf; ok $? "pdf"
[ "$(head -c 5 w.pdf)" = "%PDF-" ]; ok $? "pdf starts with %PDF-"
"$rc" plot psd -o UPPER.PNG; is_png "the extension in capitals" UPPER.PNG 900 620

# a decimal-comma locale changes nothing in the script (built here: the machine may
# have none installed)
if mkdir loc && localedef -i de_DE -f UTF-8 loc/de_DE.UTF-8 >/dev/null 2>&1 &&
   LOCPATH=$tmp/loc LC_ALL=de_DE.UTF-8 locale -k decimal_point 2>/dev/null | grep -q 'decimal_point=","'; then
  LOCPATH=$tmp/loc LC_ALL=de_DE.UTF-8 "$rc" plot psd -o de.png --keep-script 2>err
  ok $? "plot under LC_ALL=de_DE.UTF-8 $(cat err)"
  grep -q '^0.5 ' de.gp && ! grep -Eq '^[0-9]+,[0-9]' de.gp
  ok $? "the script's numbers keep the decimal point"
else
  ok 0 "plot under a decimal-comma locale # SKIP cannot build de_DE.UTF-8"
  ok 0 "the script's numbers keep the decimal point # SKIP"
fi

# ---------------------------------------------------------------- names
mkdir "it's a dir"
name="it's a dir/fig \"q\" \\ é \`touch pwned\`.png"
"$rc" plot psd -o "$name" --size 400x300 --keep-script 2>err; ok $? "output path with quotes, spaces, a backslash, UTF-8 and backquotes $(cat err)"
is_png "that path holds the PNG" "$name" 400 300
script="it's a dir/fig \"q\" \\ é \`touch pwned\`.gp"
[ -s "$script" ]; ok $? "--keep-script writes the .gp beside it"
[ ! -e pwned ] && [ ! -e "it's a dir/pwned" ]; ok $? "nothing in the name reached a shell"
only_files "nothing else in that directory" "it's a dir" "fig \"q\" \\ é \`touch pwned\`.png" \
  "fig \"q\" \\ é \`touch pwned\`.gp"
mv "$name" first.png
(cd "it's a dir" && "$gnuplot" "fig \"q\" \\ é \`touch pwned\`.gp" 2>../err); ok $? "the kept script runs by hand $(cat err)"
is_png "and redraws the same image" "$name" 400 300
cmp -s first.png "$name"; ok $? "byte for byte"

# the golden script of tests/test-plot.c renders too
mkdir golden "golden/out dir"
cp "$RC_SRCDIR/tests/golden/figure.gp" golden/
(cd golden && "$gnuplot" figure.gp 2>../err); ok $? "the golden script runs in gnuplot $(cat err)"
is_png "and draws 640x400" "golden/out dir/it's a \"plot\" \\ é.png" 640 400

# ---------------------------------------------------------------- tables
# tics_of SCRIPT SERIES: the tic labels of the bars in data block SERIES, sorted
# (the rows' second column is the bar's height; the ytics map heights to names)
tics_of() {
  sed -n "/^\\\$$2 << EOD/,/^EOD/p" "$1" | sed '1d;$d' | awk '{ print $2 }' >heights
  grep '^set ytics scale 0 (' "$1" | grep -o "'[^']*' [0-9-]*" | tr -d "'" >tics
  awk 'NR == FNR { h[$1] = 1; next } ($2 in h) { print $1 }' heights tics | sort | tr '\n' ' '
}
# blocks SCRIPT: the inline data and the bars' names: what a chart shows, no titles
blocks() {
  sed -n '/<< EOD/,/^EOD/p' "$1"; grep '^set ytics scale 0 (' "$1"
}

"$rc" plot pareto --table "$table1" -o t1.png --keep-script 2>err
ok $? "plot pareto --table paper-table1.csv"
is_png "the paper's Table 1 charted at the default size" t1.png 900 620
# the paper's text (Figure 3a): c_sr, k_t, k_sr, k_d, d_d and l_e affect the seat
[ "$(tics_of t1.gp p1s1)" = "c_{sr} d_{d} k_{d} k_{sr} k_{t} l_{e} " ]
ok $? "Figure 3a from Table 1: the significant bars are the paper's six (got: $(tics_of t1.gp p1s1))"
[ "$(tics_of t1.gp p1s2 | wc -w)" -eq 7 ]; ok $? "and the other seven are not"
grep -q "^set multiplot layout 1,1 rowsfirst title 'Pareto chart of the standardized effects: seat, from paper-table1.csv'\." t1.gp
ok $? "the title names the file, not a speed and road"
grep -q "'32 runs; " t1.gp && ! grep -q "levels ±" t1.gp; ok $? "no level range claimed for a table without settings"
grep -q "paper-table1.csv:14: run 13 looks misprinted" err; ok $? "the table's warnings, as analyze gives them"
"$rc" plot effects --table "$table1" --response rail -o t1e.png --keep-script 2>/dev/null
is_png "plot effects --table --response rail" t1e.png 1500 700
grep -q "^set multiplot .* title 'Main effects plot: seat rail, from paper-table1.csv'\." t1e.gp; ok $? "effects title names the file"
grep -q "^set ylabel 'Mean of seat rail (m/s²)'" t1e.gp; ok $? "effects: a known response keeps its unit"

# a responses.csv of doe: the rows at a speed give the chart the model run gives
"$rc" doe -o study --speed 30,60 >/dev/null
"$rc" plot pareto --table study/responses.csv -o ts.png --keep-script 2>err; ok $? "plot pareto --table responses.csv $(cat err)"
"$rc" plot pareto -o direct.png --keep-script
blocks ts.gp >ts.b; blocks direct.gp >direct.b
[ -s ts.b ] && cmp -s ts.b direct.b; ok $? "its rows at 60 km/h (the default) chart what plot pareto at 60 km/h does"
grep -q "^set multiplot layout 1,1 rowsfirst title 'Pareto chart of the standardized effects: seat, 60 km/h, from responses.csv'\." ts.gp
ok $? "title: the rows' speed and the file"
grep -q "levels ±30 %" ts.gp; ok $? "the level range from settings.txt beside the table"
"$rc" plot effects --table study/responses.csv --speed 30 --response theta_b -o ts30.png --keep-script
"$rc" plot effects --speed 30 --response theta_b -o direct30.png --keep-script
blocks ts30.gp >ts30.b; blocks direct30.gp >direct30.b
cmp -s ts30.b direct30.b; ok $? "--speed 30 --response theta_b: the rows at 30 km/h, effects as the model run's"
grep -q "'Mean of body pitch (rad/s²)'" ts30.gp; ok $? "theta_b in rad/s²"
# file and column names print as typed: no markup
printf 'run,A,B,y^2\n1,-1,-1,1\n2,1,-1,3\n3,-1,1,2\n4,1,1,5\n5,-1,-1,1.2\n6,1,-1,3.1\n7,-1,1,2.2\n8,1,1,4.9\n' >"my_t{1}.csv"
"$rc" plot effects --table "my_t{1}.csv" -o odd.png --keep-script 2>err; ok $? "a table with markup characters in its names $(cat err)"
is_png "and its effects plot" odd.png 1500 700
grep -qF "'Main effects plot: y\^2, from my\_t\{1\}.csv'" odd.gp; ok $? "names escaped in the title"

# other designs around the vehicle
"$rc" plot pareto --design full --factors k_t,c_sr,k_d -o f.png --keep-script 2>err; ok $? "plot pareto --design full --factors $(cat err)"
is_png "a 2^3 full factorial charted" f.png 900 620
# 8 runs, 3 main effects and the mean: 8 - 1 - 3 = 4 error df
grep -q "'8 runs, levels ±30 %; least squares, 4 error df" f.gp; ok $? "2^3: 8 runs, 4 error df"
[ "$(tics_of f.gp p1s1) $(tics_of f.gp p1s2)" != " " ] && [ "$( (tics_of f.gp p1s1; tics_of f.gp p1s2) | wc -w)" -eq 3 ]
ok $? "2^3: three bars"
"$rc" plot effects --factors k_t,k_sf,k_sr,c_sf,c_sr,k_e --generators k_e=ABCDE -o g.png 2>err
is_png "plot effects of a 2^(6-1) from --generators" g.png 1500 700

# ---------------------------------------------------------------- failures
mkdir fail
echo old >fail/keep.png

# expect_failure DESC STATUS PATTERN ARGS...: exit STATUS, one line... (or gnuplot's
# lines after ours), a message matching PATTERN, nothing new in fail/
expect_failure() {
  desc=$1 want=$2 pattern=$3; shift 3
  "$@" >out 2>err
  status=$?
  if [ $status -eq "$want" ] && [ ! -s out ] && grep -q -- "$pattern" err; then
    ok 0 "$desc"
  else
    ok 1 "$desc (status $status, stderr: $(cat err))"
  fi
  only_files "$desc: no file left" fail keep.png
}

expect_failure "gnuplot missing from PATH: exit 1" 1 \
  "gnuplot is not installed.*install the Debian package gnuplot-nox" \
  env PATH=/nonexistent "$rc" plot psd -o fail/a.png
[ "$(wc -l <err)" -eq 1 ]; ok $? "gnuplot missing: one line"
expect_failure "gnuplot missing: an existing image is not touched" 1 "gnuplot-nox" \
  env PATH=/nonexistent "$rc" plot psd -o fail/keep.png
[ "$(cat fail/keep.png)" = old ]; ok $? "the old image is intact"

# a gnuplot without the cairo terminals: the real one, asked for a terminal it lacks
mkdir fake-noterm fake-fail fake-empty
cat >fake-noterm/gnuplot <<EOF
#!/bin/sh
sed 's/pngcairo/pngcairo-not-built/g' | exec "$gnuplot"
EOF
cat >fake-fail/gnuplot <<'EOF'
#!/bin/sh
cat >/dev/null
echo 'line 12: all points y value undefined!' >&2
exit 1
EOF
cat >fake-empty/gnuplot <<'EOF'
#!/bin/sh
cat >/dev/null
EOF
chmod +x fake-*/gnuplot
expect_failure "gnuplot without pngcairo: exit 1, names the package" 1 \
  "gnuplot has no pngcairo terminal; install the Debian package gnuplot-nox" \
  env PATH="$tmp/fake-noterm:$PATH" "$rc" plot weighting -o fail/a.png
expect_failure "gnuplot failing: its error is shown" 1 \
  "all points y value undefined" \
  env PATH="$tmp/fake-fail:$PATH" "$rc" plot weighting -o fail/a.png
grep -q "gnuplot failed (exit status 1)" err; ok $? "with gnuplot's exit status"
expect_failure "gnuplot writing nothing" 1 "wrote no image" \
  env PATH="$tmp/fake-empty:$PATH" "$rc" plot weighting -o fail/a.png --keep-script
expect_failure "a directory that does not exist" 1 "fail/no/a.png" \
  "$rc" plot weighting -o fail/no/a.png

expect_failure "unknown kind: exit 2" 2 "'histogram' is not a plot kind" "$rc" plot histogram -o fail/a.png
expect_failure "no kind" 2 "which plot" "$rc" plot -o fail/a.png
expect_failure "no -o" 2 "-o FILE is required" "$rc" plot psd
expect_failure "an unknown extension" 2 "'fail/a.jpg': the format comes from the extension" \
  "$rc" plot psd -o fail/a.jpg
expect_failure "a bad --size" 2 "--size: '10x10' is not WIDTHxHEIGHT" "$rc" plot psd -o fail/a.png --size 10x10
expect_failure "--size without a number" 2 "--size: 'axb'" "$rc" plot psd -o fail/a.png --size axb
expect_failure "--baseline where it is not drawn" 2 "--baseline: only psd, transfer and speed" \
  "$rc" plot road -o fail/a.png --baseline
expect_failure "a bad response" 2 "--response: 'comfort' is not seat" \
  "$rc" plot pareto -o fail/a.png --response comfort
expect_failure "a bad speed range" 2 "--speeds: '90:30'" "$rc" plot speed -o fail/a.png --speeds 90:30
expect_failure "an unknown option" 2 "unknown option '--colour'" "$rc" plot psd -o fail/a.png --colour
expect_failure "a bad model option" 2 "--speed" "$rc" plot psd -o fail/a.png --speed -5
expect_failure "a bad baseline file" 2 "fail/none.params" \
  "$rc" plot psd -o fail/a.png --baseline -p fail/none.params
expect_failure "--table: a response the table lacks, at its header line" 2 \
  "paper-table1.csv:1: --response: 'comfort' is not a response column (seat, rail)" \
  "$rc" plot pareto --table "$table1" --response comfort -o fail/a.png
[ "$(wc -l <err)" -eq 1 ]; ok $? "--table: one line"
printf 'run,k_t,k_sr,seat\n1,-1,-1,0.2\n2,1,-1\n' >ragged.csv
expect_failure "--table: a ragged row" 2 "ragged.csv:3: 3 fields, the header has 4" \
  "$rc" plot pareto --table ragged.csv -o fail/a.png
printf 'run,k_t,k_sr,seat\n1,-1,x,0.2\n' >nonnum.csv
expect_failure "--table: not a number" 2 "nonnum.csv:2: k_sr: 'x' is not a number" \
  "$rc" plot effects --table nonnum.csv -o fail/a.png
printf 'run,k_t,k_sr,seat\n1,-1,-1,0.2\n2,1,0.5,0.3\n' >level.csv
expect_failure "--table: a level not -1 or +1" 2 "level.csv:3: k_sr: level 0.5 is not -1 or +1" \
  "$rc" plot pareto --table level.csv -o fail/a.png
expect_failure "--table: no such file" 2 "fail/none.csv: No such file" \
  "$rc" plot pareto --table fail/none.csv -o fail/a.png
expect_failure "--table: --speed for a table without speeds" 2 \
  "paper-table1.csv:1: --speed: the table has no speed_kmh column" \
  "$rc" plot pareto --table "$table1" --speed 60 -o fail/a.png
expect_failure "--table: a speed the table lacks" 2 \
  "responses.csv:1: --speed: no rows at 90 km/h (the table has 30, 60 km/h)" \
  "$rc" plot pareto --table study/responses.csv --speed 90 -o fail/a.png
grep -v ',60,' study/responses.csv | sed 's/^\([0-9]*\),30,/\1,45,/' >twospeeds.csv
"$rc" doe --speed 90 -o s90 >/dev/null; sed '1d' s90/responses.csv >>twospeeds.csv
expect_failure "--table: several speeds, none the default" 2 "rows at 45, 90 km/h; choose them with --speed" \
  "$rc" plot pareto --table twospeeds.csv -o fail/a.png
expect_failure "--table: only pareto, effects and sensitivity" 2 "--table: only pareto, effects and sensitivity" \
  "$rc" plot psd --table "$table1" -o fail/a.png
expect_failure "--table takes no road" 2 "--road: not with --table" \
  "$rc" plot pareto --table "$table1" --road C -o fail/a.png
expect_failure "--table takes no design" 2 "--factors: not with --table" \
  "$rc" plot pareto --factors k_t --table "$table1" -o fail/a.png
expect_failure "design options: only pareto and effects" 2 "--generators: only pareto and effects plots run a design" \
  "$rc" plot speed --generators=k_e=ABCDE -o fail/a.png
expect_failure "design options: a bad factor" 2 "--factors: 'k_q' is not a DOE factor" \
  "$rc" plot pareto --factors k_t,k_q -o fail/a.png
"$rc" plot --help | grep -q "Usage: ridecomfort plot KIND"; ok $? "plot --help"

# ------------------------------------------------- a gnuplot that hangs
# The fake reads its script, leaves a background child, then hangs; both pids are
# kept to see that the time limit or a signal stops the whole process group.
mkdir fake-hang fake-bg hang
cat >fake-hang/gnuplot <<EOF
#!/bin/sh
echo \$\$ >"$tmp/hang.pid"
sleep 300 &
echo \$! >"$tmp/hang-child.pid"
cat >/dev/null
exec sleep 300
EOF
# the real gnuplot draws; a background child it leaves keeps stdout and stderr open
cat >fake-bg/gnuplot <<EOF
#!/bin/sh
sleep 300 &
echo \$! >"$tmp/bg-child.pid"
exec "$gnuplot"
EOF
chmod +x fake-hang/gnuplot fake-bg/gnuplot
gone() {  # gone PIDFILE: that process no longer runs (a zombie counts as gone),
  # within 20 s: a killed process on a loaded machine takes a moment to exit
  p=$(cat "$1" 2>/dev/null) && [ -n "$p" ] || return 1
  i=0
  while kill -0 "$p" 2>/dev/null && [ "$(ps -o stat= -p "$p" | cut -c1)" != Z ]; do
    [ $i -lt 200 ] || { ps -o pid,ppid,pgid,stat,cmd -p "$p" | sed 's/^/# still running: /'; return 1; }
    sleep 0.1
    i=$((i + 1))
  done
}
wait_pidfile() {  # up to 30 s for the fake to start
  i=0
  while [ ! -s "$1" ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
}
started=$(date +%s)
RC_GNUPLOT_TIMEOUT=1 PATH="$tmp/fake-hang:$PATH" "$rc" plot psd -o hang/a.png >out 2>err; status=$?
took=$(( $(date +%s) - started ))
[ $status -eq 1 ] && [ "$(wc -l <err)" -eq 1 ] && grep -q "gnuplot did not finish within 1 s and was stopped" err
ok $? "RC_GNUPLOT_TIMEOUT=1: a hanging gnuplot is stopped, exit 1, one line (status $status: $(cat err))"
[ "$took" -le 10 ]; ok $? "within the limit, not forever (${took} s)"
only_files "the time limit leaves no temporary file" hang
gone hang.pid && gone hang-child.pid; ok $? "gnuplot and the child it left are killed (its process group)"
rm -f hang.pid hang-child.pid
PATH="$tmp/fake-hang:$PATH" "$rc" plot weighting -o hang/a.png --gnuplot-timeout 0.5 >out 2>err
[ $? -eq 1 ] && grep -q "within 0.5 s" err; ok $? "--gnuplot-timeout 0.5: the option sets the limit"
RC_GNUPLOT_TIMEOUT=1000 PATH="$tmp/fake-hang:$PATH" "$rc" plot weighting -o hang/a.png --gnuplot-timeout 0.5 >out 2>err
[ $? -eq 1 ] && grep -q "within 0.5 s" err; ok $? "the option wins over RC_GNUPLOT_TIMEOUT"
rm -f hang.pid hang-child.pid
expect_error "--gnuplot-timeout: not a number" "--gnuplot-timeout: 'soon' is not a time limit in seconds" \
  plot psd -o hang/a.png --gnuplot-timeout soon
expect_error "--gnuplot-timeout: 0 is no limit" "--gnuplot-timeout: '0' is not a time limit" \
  report -o hang/r --gnuplot-timeout 0
RC_GNUPLOT_TIMEOUT=-3 "$rc" plot psd -o hang/a.png >out 2>err
[ $? -eq 1 ] && grep -q "RC_GNUPLOT_TIMEOUT: '-3' is not a time limit" err; ok $? "a bad RC_GNUPLOT_TIMEOUT is named"
only_files "and nothing written" hang

RC_GNUPLOT_TIMEOUT=1 PATH="$tmp/fake-hang:$PATH" "$rc" report --no-audit -o hang/rep >out 2>err; status=$?
[ $status -eq 1 ] && [ ! -e hang/rep ] && grep -q "did not finish within 1 s" err
ok $? "report with a hanging gnuplot: exit 1, no directory (status $status)"
rm -f hang.pid hang-child.pid

# signals while gnuplot hangs: its group is killed, our temporary removed, and the
# program dies of the signal after one line
for sig in TERM:15 INT:2; do
  num=${sig#*:} sig=${sig%:*}
  rm -f hang.pid hang-child.pid
  # a background job of sh ignores SIGINT: give the command the default back
  env --default-signal=INT PATH="$tmp/fake-hang:$PATH" "$rc" plot psd -o hang/s.png >out 2>err &
  pid=$!
  wait_pidfile hang-child.pid
  ls -A hang | grep -q '^\.rc-plot-.*\.tmp$'; ok $? "SIG$sig: a temporary exists while gnuplot runs"
  kill -$sig $pid
  wait $pid; status=$?
  want=$((128 + num))
  [ $status -eq $want ] && grep -q "interrupted by signal .*(SIG$sig): gnuplot stopped, its temporary files removed" err
  ok $? "SIG$sig during gnuplot: dies of it (status $status, want $want) after one line: $(cat err)"
  only_files "SIG$sig: no .rc-plot-*.tmp left" hang
  gone hang.pid && gone hang-child.pid; ok $? "SIG$sig: gnuplot's process group is killed"
done

# a background child holding gnuplot's output is not waited for
started=$(date +%s)
PATH="$tmp/fake-bg:$PATH" "$rc" plot psd -o bg.png --size 400x300 2>err; status=$?
took=$(( $(date +%s) - started ))
[ $status -eq 0 ] && [ "$took" -le 20 ]; ok $? "a gnuplot that leaves a background child: done in ${took} s, exit $status $(cat err)"
is_png "and the image is drawn" bg.png 400 300
gone bg-child.pid; ok $? "the background child is killed with the group"

# ---------------------------------------------------------------- report
"$rc" report --no-audit -o rep --size 480x360 >out 2>err; status=$?
ok $status "report runs"; [ $status -eq 0 ] || sed "s/^/# /" err
[ "$(cat out)" = "rep/summary.md" ]; ok $? "report prints where the summary is"
figures=""
for v in 30 60 90; do
  figures="$figures psd-${v}kmh.png pareto-seat-${v}kmh.png pareto-rail-${v}kmh.png"
  figures="$figures effects-seat-${v}kmh.png effects-rail-${v}kmh.png"
done
figures="$figures speed.png transfer.png weighting.png breakdown.png effects-map-seat.png"
only_files "report writes exactly the listed files" rep design.csv responses.csv effects.csv \
  modes.csv summary.md report.html $figures
bad=""
for f in $figures; do [ "$(png_size rep/$f)" = "480 360" ] || bad="$bad $f"; done
[ -z "$bad" ]; ok $? "every report figure is a 480x360 PNG (bad:$bad)"
[ "$(grep -c '^report: ' err)" -eq 26 ]; ok $? "progress on stderr, a line a file"
[ "$(wc -l <rep/responses.csv)" -eq $((32 * 3 + 1)) ]; ok $? "responses.csv: 32 runs x 3 speeds"
head -1 rep/responses.csv | grep -q '^run,speed_kmh,k_t,k_sf,k_sr,c_sf,c_sr,k_e,c_e,k_d,c_d,l_d,d_d,l_e,d_e,seat,rail,z_b,alpha_b,theta_b,z_e,alpha_e,theta_e,tyre_load_1,tyre_load_2,tyre_load_3,tyre_load_4,tyre_load_ratio_1,tyre_load_ratio_2,tyre_load_ratio_3,tyre_load_ratio_4,travel_1,travel_2,travel_3,travel_4,cushion,mount_defl_1,mount_defl_2,mount_defl_3$'
ok $? "responses.csv has the DOE columns"
[ "$(wc -l <rep/effects.csv)" -eq $((24 * 3 * 13 + 1)) ]; ok $? "effects.csv: 24 responses x 3 speeds x 13 factors"
[ "$(wc -l <rep/modes.csv)" -eq 14 ]; ok $? "modes.csv: 13 modes"
[ "$(head -1 rep/modes.csv)" = "$("$rc" modes --format csv | head -1)" ]; ok $? "modes.csv has the columns of 'modes --format csv'"
missing=""
for f in $figures design.csv responses.csv effects.csv modes.csv; do
  grep -q "($f)" rep/summary.md || missing="$missing $f"
done
[ -z "$missing" ]; ok $? "summary.md links every file (missing:$missing)"
grep -q '^## seat (weighted r.m.s.)' rep/summary.md && grep -q 'Significant at every speed: c_sr' rep/summary.md
ok $? "summary.md ranks the seat's factors in words"
"$rc" doe -o doe --speed 30,60,90 >/dev/null 2>err; ok $? "doe -o for the comparison $(cat err)"
cmp -s doe/responses.csv rep/responses.csv; ok $? "report's responses.csv equals doe -o's"
cmp -s doe/design.csv rep/design.csv; ok $? "report's design.csv equals doe -o's"

mkdir full; echo x >full/old
expect_report_refusal() {
  "$rc" report --no-audit -o full >out 2>err; status=$?
  [ $status -eq 2 ] && grep -q "'full' is not empty; --force" err && [ "$(ls full)" = old ]
}
expect_report_refusal; ok $? "report refuses a non-empty DIR (exit 2, nothing written)"
"$rc" report --no-audit -o full --force --speed 45 --size 300x200 >/dev/null 2>&1; ok $? "report --force replaces it"
[ "$(png_size full/pareto-seat-45kmh.png)" = "300 200" ] && [ ! -e full/old ] && [ -s full/summary.md ]
ok $? "report --force --speed 45: figures at that speed, no stale file left"
env PATH=/nonexistent "$rc" report --no-audit -o rep-nognuplot >/dev/null 2>err; status=$?
[ $status -eq 1 ] && [ ! -e rep-nognuplot ] && grep -q gnuplot-nox err
ok $? "report without gnuplot: exit 1, no directory made"
"$rc" report >/dev/null 2>err; [ $? -eq 2 ]; ok $? "report without -o: exit 2"
"$rc" report --help | grep -q "Usage: ridecomfort report -o DIR"; ok $? "report --help"

done_testing
