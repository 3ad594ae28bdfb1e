#!/bin/sh
# The command line: outputs, formats, exit statuses and every bad-input path.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
cd "$tmp" || exit 1

check "--help exits 0" "$rc" --help
check "--version exits 0" "$rc" --version
"$rc" --version | grep -q '^ridecomfort [0-9]'; ok $? "--version prints the version"
"$rc" >/dev/null 2>&1 </dev/null; [ $? -eq 2 ]; ok $? "no command, not a terminal: usage, exit 2"
"$rc" -p /dev/null >out 2>err </dev/null; [ $? -eq 2 ] && [ ! -s out ] && grep -q 'workbench needs a terminal' err
ok $? "options without a command are the workbench's (here: not a terminal, exit 2)"
for cmd in eval psd modes params; do
  "$rc" $cmd --help | grep -q "Usage: ridecomfort $cmd"; ok $? "$cmd --help"
done

"$rc" eval >out; ok $? "eval runs on the default vehicle"
grep -q '60 km/h, road B' out; ok $? "eval says speed and road"
grep -Eq '^  seat  0\.[0-9]{4} m/s\^2 r\.m\.s\. \(Wb\)' out; ok $? "eval prints weighted seat"
grep -Eq '^  rail  0\.[0-9]{4} m/s\^2' out; ok $? "eval prints weighted rail"

"$rc" eval --format json >out.json; ok $? "eval --format json"
py_check "json has the documented keys" out.json <<'PY'
import json, sys
o = json.load(open(sys.argv[1]))
keys = ["speed_kmh", "road", "weighting", "band_hz", "seat_rms", "rail_rms", "comfort", "unweighted"]
assert all(k in o for k in keys), o.keys()
assert o["band_hz"] == [0.5, 80] and o["road"] == "B" and o["weighting"] == "wb"
assert set(o["comfort"]) == {"seat", "rail"}
assert list(o["unweighted"]) == ("seat rail z_b alpha_b theta_b z_e alpha_e theta_e mount_1 mount_2 mount_3 mount_4 "
    "tyre_load_1 tyre_load_2 tyre_load_3 tyre_load_4 tyre_load_ratio_1 tyre_load_ratio_2 tyre_load_ratio_3 "
    "tyre_load_ratio_4 travel_1 travel_2 travel_3 travel_4 cushion mount_defl_1 mount_defl_2 mount_defl_3").split()
st = o["static"]
assert abs(sum(st["wheel_load_n"]) / st["weight_n"] - 1) < 1e-12, st
assert o["coherence"] == "paper" and o["exceeded"] == [] and len(o["liftoff"]) == 4
assert abs(o["three_sigma"]["travel_m"][0] / o["unweighted"]["travel_1"] - 3) < 1e-12
PY
jq_check "json speed" out.json '.speed_kmh == 60'

"$rc" eval --weighting none --format json >none.json
jq_check "no comfort reaction for unweighted values (Annex C applies to weighted ones)" none.json \
  '.comfort == {"seat": [], "rail": []}'
"$rc" eval --format json | grep -q '"gd0_m3": 6.4e-05,'; ok $? "numbers print as the shortest text that reads back (6.4e-05)"
"$rc" eval --speed 30,60,90 --format csv >out.csv; ok $? "eval csv with a speed list"
[ "$(wc -l <out.csv)" -eq 4 ]; ok $? "csv: header + one row a speed"
head -1 out.csv | grep -q '^speed_kmh,road,gd0_m3,waviness,weighting,f1_hz,f2_hz,seat_rms,rail_rms'; ok $? "csv header"
"$rc" eval --speed 30,90 --format json >two.json
jq_check "json array for a speed list" two.json 'type == "array" and length == 2 and .[0].speed_kmh == 30 and .[1].speed_kmh == 90'

# --set and a file agree; --level is nominal * (1 + 0.3 x)
printf 'k_d = 27650\n' >soft.params
"$rc" eval -p soft.params --format csv >a.csv
"$rc" eval --set k_d=27650 --format csv >b.csv
"$rc" eval --level k_d=-1 --format csv >c.csv
cmp -s a.csv b.csv; ok $? "-p file and --set give the same numbers"
"$rc" eval -psoft.params --format csv | cmp -s - a.csv; ok $? "-pFILE, attached as getopt reads it"
cmp -s a.csv c.csv; ok $? "--level k_d=-1 is k_d * 0.7"
"$rc" eval --format csv >d.csv
! cmp -s a.csv d.csv; ok $? "a softer seat changes the result"
"$rc" eval -p soft.params --set k_d=39500 --format csv >e.csv
cmp -s d.csv e.csv; ok $? "--set applies after the files"

# class up doubles the r.m.s. (G_d x 4): seat_rms column 8
s_b=$("$rc" eval --road B --format csv | tail -1 | cut -d, -f8)
s_c=$("$rc" eval --road C --format csv | tail -1 | cut -d, -f8)
awk -v b="$s_b" -v c="$s_c" 'BEGIN { r = c / b; exit !(r > 1.999999999 && r < 2.000000001) }'
ok $? "road C gives twice the seat r.m.s. of road B"
"$rc" eval --gd0 256e-6 --format csv | tail -1 | cut -d, -f2 | grep -qx C; ok $? "--gd0 of a class mean is named by its class"
"$rc" eval --gd0 1e-4 --format csv | tail -1 | cut -d, -f2 | grep -qx custom; ok $? "--gd0 elsewhere is custom"
# the model is linear in the road: G_d(n0) = 1 m^3, the roughest it takes, is
# 1 / 64e-6 = 15625 x road B's, so every r.m.s. is sqrt(15625) = 125 x B's (to the
# integrator's 1e-6)
b=$("$rc" eval --format csv | tail -1 | cut -d, -f8) g1=$("$rc" eval --gd0 1 --format csv | tail -1 | cut -d, -f8)
awk -v b="$b" -v g="$g1" 'BEGIN { r = g / (125 * b); exit !(r > 1 - 1e-6 && r < 1 + 1e-6) }'
ok $? "--gd0 1, the upper end, is accepted: seat 125 x road B's ($g1 / $b)"
"$rc" eval --gd0 1e-9 >/dev/null; ok $? "--gd0 1e-9, the lower end, is accepted"
expect_error "--gd0 past the upper end" \
  "^ridecomfort: --gd0: '1.000001' is outside the roughness the model takes, 1e-09 to 1 m^3 per cycle/m (ISO 8608 class A's mean is 1.6e-05, class H's 0.262)$" \
  eval --gd0 1.000001
expect_error "--gd0 under the lower end" "^ridecomfort: --gd0: '9.9e-10' is outside the roughness" eval --gd0 9.9e-10
expect_error "an --iri past class H" "^ridecomfort: --iri: an IRI of 1e+06 m/km, G_d(n0) = [0-9.e+]* m^3, is outside the roughness" eval --iri 1e6
expect_error "an optimize condition past class H" "^ridecomfort: --at: '60/2' is outside the roughness" \
  optimize --vary c_sf --minimize seat --at 60/2

# params --dump round-trips
"$rc" params --dump >dump.params; ok $? "params --dump"
"$rc" params -p dump.params --dump >dump2.params
cmp -s dump.params dump2.params; ok $? "--dump reads back identically"
"$rc" params --set k_d=31234.5678901234 --dump >odd.params
"$rc" params -p odd.params --dump | cmp -s - odd.params; ok $? "--dump round-trips an arbitrary value"
"$rc" eval -p dump.params --format csv | cmp -s - d.csv; ok $? "a dumped file evaluates like the default"
[ "$("$rc" params | wc -l)" -eq 55 ]; ok $? "params lists 55 parameters"

"$rc" psd --output seat,rail,z_e --points 50 >psd.csv; ok $? "psd"
[ "$(wc -l <psd.csv)" -eq 51 ]; ok $? "psd: header + 50 rows"
head -1 psd.csv | grep -qx 'f_hz,seat,seat_wb,rail,rail_wb,z_e,z_e_wb'; ok $? "psd header"
"$rc" modes --format csv >modes.csv; ok $? "modes"
[ "$(wc -l <modes.csv)" -eq 14 ]; ok $? "modes: 13 rows"

# Writing to a FIFO (or a device such as /dev/null) writes through it; a rename
# would replace it with a regular file.
mkfifo fifo && { timeout 20 cat fifo >fifo.out & }
"$rc" fourposter --duration 2 --rate 100 -o fifo; status=$?
wait
[ $status -eq 0 ] && [ -p fifo ] && [ -s fifo.out ]; ok $? "an output path that is a FIFO is written through, not replaced"
mkfifo plot.png
"$rc" plot psd -o plot.png >/dev/null 2>err; status=$?
[ $status -ne 0 ] && [ -p plot.png ] && grep -q 'plot.png: not a regular file' err; ok $? "plot refuses a target that is not a regular file and leaves it"

# a full disk is a runtime failure, for every command that prints
if [ -w /dev/full ]; then
  for args in "eval" "eval --format json" "modes" "params --dump" "--help" "--version"; do
    # shellcheck disable=SC2086
    "$rc" $args >/dev/full 2>err; status=$?
    [ $status -eq 1 ] && grep -q 'write error' err; ok $? "'$args' onto a full disk: exit 1 and a message"
  done
fi

# bad input: exit 2, file:line: name: message, no output
printf 'k_d = 20000\nk_x = 2\n' >unknown.params
expect_error "unknown parameter names file and line" 'unknown.params:2: k_x: unknown name' eval -p unknown.params
printf 'k_d = 20000\nk_d = 30000\n' >dup.params
expect_error "duplicate parameter" 'dup.params:2: k_d: given twice' eval -p dup.params
printf '# c\nk_d 1\n' >syntax.params
expect_error "malformed line" "syntax.params:2: expected 'name = value'" eval -p syntax.params
printf 'k_d = 1,5\n' >comma.params
expect_error "malformed number" 'comma.params:1: k_d: not a number' eval -p comma.params
printf 'k_d = nan\n' >nan.params
expect_error "non-finite number" 'nan.params:1: k_d: not a finite number' eval -p nan.params
printf 'm_b = 0\n' >bound.params
expect_error "value outside its bound" 'bound.params:1: m_b: outside its bound (allowed 1 to' eval -p bound.params
expect_error "missing file" 'missing.params: No such file or directory' eval -p missing.params
expect_error "bad file refuses psd too" 'unknown.params:2' psd -p unknown.params
expect_error "bad file refuses modes too" 'unknown.params:2' modes -p unknown.params
expect_error "--set unknown" "--set: 'k_q' is not a parameter" eval --set k_q=1
expect_error "--set out of bound" '--set: k_d: outside its bound' eval --set k_d=-3
expect_error "--set not a number" "--set: 'abc' is not a number" eval --set k_d=abc
expect_error "--level unknown factor" "--level: 'k_s1' is not a DOE factor" eval --level k_s1=1
expect_error "--level outside [-1, 1]" '--level: k_d: level 1.5 is outside' eval --level k_d=1.5
expect_error "--speed not positive" '--speed: 0 km/h is outside 1-1000 km/h' eval --speed 0
expect_error "--speed below 1 km/h" '--speed: 0.5 km/h is outside' eval --speed 60,0.5
expect_error "--speed list with an empty entry" "--speed: '30,,60' is not a speed" eval --speed 30,,60
expect_error "a speed list where one speed is taken" "--speed: '30,60': this command takes one speed" psd --speed 30,60
expect_error "a road option where there is no road" "--road: 'ridecomfort modes' has no road or speed to set" modes --road H
expect_error "a speed where there is no ride" "--speed: 'ridecomfort params' has no road or speed to set" params --speed 90
expect_error "--road and --gd0 together" '--gd0: give a road class or --gd0, not both' eval --road B --gd0 1e-4
expect_error "--waviness outside 0.5-5" '--waviness: 50 is outside 0.5-5' eval --waviness 50
expect_error "--speed list with garbage" "--speed: 'x' is not a number" eval --speed 30,x
expect_error "--road outside A..H" "--road: 'I' is not an ISO 8608 class" eval --road I
expect_error "--band reversed" '--band: 80:0.5 needs' eval --band 80:0.5
expect_error "--weighting unknown" "--weighting: 'wz'" eval --weighting wz
expect_error "--format unknown" "--format: 'xml'" eval --format xml
expect_error "unknown option" "unknown option '--frobnicate'" eval --frobnicate
expect_error "option without value" '--speed needs a value' eval --speed
expect_error "unknown command" "'evaluate' is not a command" evaluate
# issue 11: the triangle, limits, coherence
"$rc" eval >out
grep -q '^  road holding' out && grep -q '^    travel front left ' out && grep -q '^  every 3-sigma value within its limit' out
ok $? "eval text: road holding, working space, verdict"
grep -Eq '^    split: front [0-9.]+ %, rear [0-9.]+ %; left [0-9.]+ %' out; ok $? "eval text: static load split"
printf 'limit_travel_front = 0.01\nlimit_sag = 0.005 # m\n' >tight.params
"$rc" eval -p tight.params >out; ok $? "eval with limits in the parameter file"
grep -q 'front left suspension: 3-sigma travel 13.5 mm exceeds the 10 mm limit, bottoming likely' out
ok $? "eval says in words that the front travel limit is exceeded"
grep -q 'seat: static sag 13.6 mm exceeds the 5 mm limit' out; ok $? "eval says the sag limit is exceeded"
"$rc" eval --set limit_cushion=0.001 --format csv | tail -1 | grep -q ',limit_cushion$'
ok $? "--set a limit; csv names the exceeded limit"
"$rc" eval --coherence 1 --format json | python3 -c 'import json,sys; assert json.load(sys.stdin)["coherence"] == 1'
ok $? "--coherence 1 in the json"
a=$("$rc" eval --coherence 1 --format csv | tail -1 | cut -d, -f8)
b=$("$rc" eval --format csv | tail -1 | cut -d, -f8)
[ "$a" != "$b" ]; ok $? "--coherence changes the seat r.m.s. ($a vs $b)"
"$rc" psd --output tyre_load_1,travel_2,seat --points 5 >psd.csv; ok $? "psd takes the new outputs"
head -1 psd.csv | grep -qx 'f_hz,tyre_load_1,travel_2,seat,seat_wb'; ok $? "psd: weighted column for accelerations only"
printf 'limit_cushion = 0\n' >bad.params
expect_error "a limit <= 0 in a file" "bad.params:1: limit_cushion:" eval -p bad.params
expect_error "--coherence out of range" "--coherence: '1.5' is not 'paper' or a number from 0 to 1" eval --coherence 1.5
expect_error "psd unknown output" "--output: 'seat_x' is not an output" psd --output seat_x
# one --output parser (rc_io_outputs): psd takes 'all' and refuses a name twice, as
# fourposter does; 'all' gives two columns an output listed in psd --help
n_out=$("$rc" psd --help | sed -n '/^Outputs:/,/ or all$/p' | sed 's/^Outputs://; s/ or all$//' | wc -w)
"$rc" psd --output all --points 2 >psdall.csv
n_wb=$(head -1 psdall.csv | tr ',' '\n' | grep -c '_wb$')
n_we=$(head -1 psdall.csv | tr ',' '\n' | grep -c '_we$')
[ $? -eq 0 ] && [ "$n_out" -ge 28 ] && [ "$n_wb" -eq 8 ] && [ "$n_we" -eq 4 ] && [ "$(head -1 psdall.csv | tr ',' '\n' | wc -l)" -eq $((1 + n_out + n_wb + n_we)) ]
ok $? "psd --output all: each of the $n_out outputs, Wb for the 8 translational accelerations, We for the 4 rotations"
expect_error "psd --output twice" "^ridecomfort: --output: 'seat' given twice$" psd --output seat,rail,seat
expect_error "fourposter --output twice" "^ridecomfort: --output: 'seat' given twice$" fourposter --output seat,seat

done_testing
