#!/bin/sh
# ridecomfort doe audit: the paper's fraction against the full factorial on the
# vehicle, a resolution III fraction whose alias is known by hand, outputs and
# bad input.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
cd "$tmp" || exit 1

"$rc" doe audit --help | grep -q "Usage: ridecomfort doe audit"; ok $? "doe audit --help"
"$rc" doe --help | grep -q "ridecomfort doe audit"; ok $? "doe --help names doe audit"

"$rc" doe audit --speeds 60 --response seat >a.txt 2>err; ok $? "doe audit: the paper's fraction at 60 km/h"
[ ! -s err ]; ok $? "doe audit: nothing on stderr off a terminal"
grep -q "^Audit of a 32-run fraction of 13 factors against the full factorial (8192 runs)" a.txt
ok $? "32 runs against 8192"
[ "$(grep -c '^  [kcld]_[a-z]* ' a.txt)" -eq 13 ]; ok $? "one row a factor"
grep -q "Kendall tau" a.txt; ok $? "Kendall tau reported"
# resolution IV: every two-factor interaction's chain holds interactions only
[ "$(grep -c ': biases no main effect' a.txt)" -eq 5 ]; ok $? "five interactions, none biasing a main effect (resolution IV)"
grep -Eq "^  Verdict: the 32-run study is (not )?reliable for this car at 60 km/h \(seat\), because " a.txt
ok $? "the manager's line"
grep -q "^  Fold-over on k_t\|^  Fold-over on [a-z_]* (64 runs)" a.txt; ok $? "a single-factor fold-over of 64 runs (all words even)"

# c_sr = AB = k_t*k_sf: that interaction's chain holds c_sr, whose estimate it biases
"$rc" doe audit --factors k_t,k_sf,k_sr,c_sf,c_sr --generators c_sr=AB --speeds 60 --response seat --format json >r3.json
ok $? "doe audit of a 2^(5-1) resolution III, JSON"
if command -v python3 >/dev/null 2>&1; then
  python3 -c '
import json
d = json.load(open("r3.json"))
a = d["audits"][0]
assert d["fraction_runs"] == 16 and d["full_runs"] == 32
f = {x["factor"]: x for x in a["factors"]}
# the fraction estimate of c_sr = its effect + that of k_t*k_sf (same sign, generator +)
kk = [x for x in a["interactions"] if x["term"] == "k_t*k_sf"]
bias = f["c_sr"]["fraction"]["effect"] - f["c_sr"]["full"]["effect"]
assert f["c_sr"]["bias_aliases"][0]["term"] == "k_t*k_sf", f["c_sr"]["bias_aliases"]
assert abs(f["c_sr"]["bias_aliases"][0]["contribution"] - bias) < 1e-12 * abs(bias) + 1e-15
assert a["foldover"]["columns"] == "k_t*k_sf*k_sr*c_sf*c_sr" and a["foldover"]["runs"] == 32
# the full fold-over of a half fraction is the full factorial: its effects are exact
for x in a["factors"]:
    assert abs(x["foldover"]["effect"] - x["full"]["effect"]) < 1e-12
assert isinstance(a["reliable"], bool) and a["verdict"].startswith("the 16-run study is")
'; ok $? "resolution III: c_sr biased by exactly k_t*k_sf; the full fold-over recovers every effect"
else
  echo "ok $((tap_n += 1)) # SKIP python3 not installed"
fi

"$rc" doe audit --factors k_t,c_sr --format csv --speeds 30,60 >f.csv; ok $? "doe audit --format csv"
head -1 f.csv | grep -q '^response,speed_kmh,factor,full_effect,'; ok $? "csv header"
[ "$(wc -l <f.csv)" -eq $((1 + 2 * 2 * 2)) ]; ok $? "csv: 2 responses x 2 speeds x 2 factors"
# a full factorial audited against itself: no bias
awk -F, 'NR > 1 && $10 != 0 { bad = 1 } END { exit bad }' f.csv; ok $? "a full factorial against itself: bias 0"

expect_error "bad response" "--response: 'zz' is not a response" doe audit --response zz
expect_error "bad alpha" "--alpha: '2' must be between 0 and 1" doe audit --alpha 2
expect_error "unknown option, naming doe audit's help" \
  "^ridecomfort: doe audit: unknown option '--bogus'; see 'ridecomfort doe audit --help'$" doe audit --bogus
expect_error "--speeds without its value" "^ridecomfort: --speeds needs a value; see 'ridecomfort doe audit --help'$" \
  doe audit --speeds
expect_error "a saturated fraction with --method ls" "the analysis is not possible for this design" \
  doe audit --factors k_t,k_sf,c_sr --generators c_sr=AB --method ls

done_testing
