#!/bin/sh
# ridecomfort report as a deliverable (issue 15): provenance checked against tools of
# its own (date, sha256sum, awk on `params --dump`), the levers against `eval` at
# hand-computed parameter values, the ride against `eval`, the parameter table against
# `params`, the paper comparison against `analyze` of Table 1, summary.md against
# report.html, and --force / missing parents of the output directory.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
table1="${RC_SRCDIR:-.}/share/paper-table1.csv"
cd "$tmp" || exit 1

command -v gnuplot >/dev/null 2>&1 || { echo "1..0 # SKIP gnuplot not installed (Debian: gnuplot-nox)"; exit 0; }

# json_num FILE KEY: a top-level number of eval's JSON
json_num() { sed -n "s/.*\"$2\": \([-0-9.e+]*\).*/\1/p" "$1"; }
# pct A B: 100 (A / B - 1) to one decimal, signed as the report prints it
pct() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%+.1f %%", 100 * (a / b - 1) }'; }
# canonical parameter hash, by tools outside the program
params_hash() { "$rc" params "$@" --dump | awk '!/^#/ && NF {print $1 "=" $3}' | sha256sum | cut -d' ' -f1; }

# ------------------------------------------------------ a report, missing parents
export SOURCE_DATE_EPOCH=1700000000
"$rc" report -o deep/er/rep --speed 30,60 --size 320x200 >out 2>err; status=$?
ok $status "report into missing parents runs"; [ $status -eq 0 ] || sed 's/^/# /' err
[ -d deep/er/rep ] && [ -s deep/er/rep/summary.md ] && [ -s deep/er/rep/report.html ]
ok $? "the missing parents are made, summary.md and report.html written"
[ -z "$(ls -A deep/er | grep -v '^rep$')" ]; ok $? "no temporary directory left beside it"
md=deep/er/rep/summary.md html=deep/er/rep/report.html

# --------------------------------------------------------------- provenance
want_date=$(date -u -d @1700000000 '+%Y-%m-%d %H:%M UTC' 2>/dev/null)
if [ -n "$want_date" ]; then
  grep -qxF -- "- Date: $want_date" $md; ok $? "provenance: the date of SOURCE_DATE_EPOCH ($want_date)"
else
  skip "provenance: the date of SOURCE_DATE_EPOCH" "date -d @N is not GNU date"
fi
version=$("$rc" --version | sed 's/^ridecomfort //')
grep -qxF -- "- Program: ridecomfort $version" $md; ok $? "provenance: the program's version"
grep -qxF -- '- Command: `ridecomfort report -o deep/er/rep --speed 30,60 --size 320x200`' $md
ok $? "provenance: the exact command line"
if command -v sha256sum >/dev/null 2>&1; then
  h=$(params_hash)
  grep -q "^- Parameter set: SHA-256 \`$h\`" $md; ok $? "provenance: SHA-256 of the parameter set is sha256sum's ($h)"
  head -3 $md | grep -q "params sha256 $(echo $h | cut -c1-16) | ridecomfort report" ; ok $? "provenance line at the top, hash cut to 16 digits"
else
  skip "provenance: SHA-256 of the parameter set" "sha256sum is not installed"
  skip "provenance line at the top" "sha256sum is not installed"
fi
n=$(grep -c 'params sha256 ' $html); figs=$(grep -c '<figure id=' $html)
pngs=$(ls deep/er/rep/*.png | wc -l)
[ "$figs" -eq "$pngs" ] && [ "$figs" -ge $((5 * 2 + 3)) ] && [ "$n" -eq $((figs + 1)) ]
ok $? "report.html: every PNG a figure, each captioned with the provenance ($figs of $pngs, $n)"

# -------------------------------------------- the ride, against eval at each speed
bad=""
for v in 30 60; do
  "$rc" eval --speed $v --format json >e$v.json
  seat=$(json_num e$v.json seat_rms) rail=$(json_num e$v.json rail_rms)
  # eval's reactions, joined as the report joins overlapping bands
  words() { sed -n "s/.*\"$1\": \[\([^]]*\)\].*/\1/p" e$v.json | sed 's/"//g'; }
  row=$(printf '| %s | %.4f | %s | %.4f | %s (guidance only) |' $v "$seat" "$(words seat)" "$rail" "$(words rail)")
  grep -qxF "$row" $md || bad="$bad $v"
done
[ -z "$bad" ]; ok $? "the ride table is eval's seat and rail a_w and reactions, the rail's guidance only (bad:$bad)"
grep -q '| comfort reaction (seat surface z_d, Wb) | rail a_w (m/s^2) | rail reaction (Wb), guidance only |' $md
ok $? "the comfort reactions name weighting and point; the rail's is guidance only"
basis=$("$rc" eval --speed 60 | sed -n '/^  comfort reactions/,/guidance only\.$/p' | sed 's/^  //' | tr '\n' ' ' | sed 's/ $//; s/^c/C/')
grep -qF "$basis" $md
ok $? "summary.md states the basis of the reactions as eval does (rc_cli_comfort_basis)"
grep -q 'above "not uncomfortable" (0.[0-9]* m/s^2, Wb-weighted at the seat surface)\|"not uncomfortable" (Wb-weighted at the seat surface) at every speed' $md
ok $? "the recommendation's band names its weighting and point"

# -------------------- the levers: the model run at +-30 %, values computed here by hand
# c_sr scales c_s2 and c_s4 (3800 N s/m): +30 % is 4940, -30 % is 2660; k_t the four
# tyres (320000 N/m): +30 % is 416000.
"$rc" eval --speed 60 --set c_s2=4940 --set c_s4=4940 --format json >csr_up.json
"$rc" eval --speed 30 --set c_s2=4940 --set c_s4=4940 --format json >csr_up30.json
"$rc" eval --speed 60 --set c_s2=2660 --set c_s4=2660 --format json >csr_dn.json
up30=$(pct "$(json_num csr_up30.json seat_rms)" "$(json_num e30.json seat_rms)")
up60=$(pct "$(json_num csr_up.json seat_rms)" "$(json_num e60.json seat_rms)")
dn60=$(pct "$(json_num csr_dn.json seat_rms)" "$(json_num e60.json seat_rms)")
grep -qF "| c_sr: rear suspension damping | $up30 | $up60 | $dn60 |" $md
ok $? "lever c_sr: +30 % at 30 and 60 km/h, -30 % at 60 km/h, as eval gives them ($up30 $up60 $dn60)"
"$rc" eval --speed 60 --set k_t1=416000 --set k_t2=416000 --set k_t3=416000 --set k_t4=416000 \
  --format json >kt_up.json
kt=$(pct "$(json_num kt_up.json seat_rms)" "$(json_num e60.json seat_rms)")
awk -F' [|] ' '/^\| [0-9] \| k_t: /{print $4}' $md | grep -qxF "$kt"
ok $? "lever k_t: +30 % at 60 km/h as eval gives it ($kt)"
[ "$(grep -c '^| [123] | ' $md)" -ge 3 ] && grep -q '^- \*\*\(Lower\|Raise\) ' $md
ok $? "three levers ranked, each with a recommendation"
grep -q '^| this vehicle | ' $md && grep -q '^| c_sr -30 % | ' $md
ok $? "trade-offs: this vehicle and each lever moved the helpful way"

# ------------------------------------------- the parameter table, from param_table.h
np=$("$rc" params --dump | grep -c '^[a-zA-Z]')
rows=$(awk '/^\| name \| value \| unit /{t=1; next} t && /^\|---/{next} t && /^\| /{n++; next} t{exit} END{print n+0}' $md)
[ "$rows" -eq "$np" ]; ok $? "parameter table: one row a parameter ($rows of $np)"
bad=""
"$rc" params --dump | awk '/^[a-zA-Z]/{name=$1; v=$3; sub(/^[^#]*# /, ""); split($0, u, ","); print name, v, u[1]}' >plist
while read -r name v unit; do
  grep -qF "| $name | $v | $unit" $md || bad="$bad $name"
done <plist
[ -z "$bad" ]; ok $? "every parameter with its value and unit (bad:$bad)"

# ------------------------------------------------------- comparison with the paper
grep -q '^## Comparison with the paper' $md; ok $? "the comparison with the paper is there"
"$rc" analyze "$table1" --response rail --format csv >t1.csv 2>/dev/null
t_dd=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
  $c["factor"] == "d_d" { printf "%+.2f", $c["t"] }' t1.csv)
grep -q "^| d_d |  | $t_dd | " $md; ok $? "Table 1's rail t for d_d is analyze's ($t_dd)"
grep -q "In Table 1's rail column the seat position has t = $t_dd for d_d" $md
ok $? "the rail difference is explained with eq. (4)"
grep -q '^- Run by run at 60 km/h .* by [0-9.]* % r.m.s.' $md; ok $? "the paper's vehicle: run by run against Table 1"
"$rc" report --no-audit -o other --speed 60 --size 320x200 --set k_d=30000 >/dev/null 2>&1
grep -q '^- Run by run: Table 1 is the paper.s vehicle' other/summary.md
ok $? "another vehicle is not compared run by run"
grep -qF '| **k_d** | **30000** | N/m |' other/summary.md; ok $? "a changed parameter is bold in the table"
grep -q '^# Ride comfort report: default vehicle (modified)$' other/summary.md; ok $? "the title says the vehicle was modified"

# ----------------------------- can the 32-run study be trusted? (doe audit, separately)
"$rc" doe audit --speeds 30,60 >audit.txt 2>/dev/null; ok $? "doe audit at the report's speeds"
"$rc" doe audit --speeds 30,60 --format json >audit.json 2>/dev/null
grep -q '^## Can the 32-run study be trusted?$' $md; ok $? "the audit's section is there"
sed -n 's/^  Verdict: \(.*\)$/- Verdict: \1/p' audit.txt >want-verdicts
grep '^- Verdict: ' $md >got-verdicts
[ "$(wc -l <want-verdicts)" -eq 4 ] && cmp -s want-verdicts got-verdicts
ok $? "the four verdict lines (seat, rail at 30, 60 km/h) are doe audit's, word for word"
grep -q '^- Verdict: the 32-run study is \(not \)\{0,1\}reliable for this car at 60 km/h (seat), because ' $md
ok $? "a verdict reads as the manager's line"
py_check "the verdict table: reliable, Kendall tau and the disagreeing factors as doe audit's JSON gives them" audit.json $md <<'EOF'
import json, sys
audits = json.load(open(sys.argv[1]))["audits"]
sec = open(sys.argv[2]).read().split("## Can the 32-run study be trusted?", 1)[1].split("\n## ", 1)[0]
rows = [l for l in sec.splitlines() if l.startswith("| seat |") or l.startswith("| rail |")]
assert len(rows) == len(audits) == 4, "%d rows, %d audits" % (len(rows), len(audits))
def listed(a, which):
    top = max(abs(f["full"]["effect"]) for f in a["factors"])
    out = []
    for f in a["factors"]:
        fr, fu = f["fraction"]["significant"], f["full"]["significant"]
        if which == 0 and fr and not fu:
            out.append(f["factor"])
        if which == 1 and fu and not fr:
            out.append("%s %.0f %%" % (f["factor"], 100 * abs(f["full"]["effect"]) / top))
    return ", ".join(out) or "none"
for a in audits:
    want = [a["response"], "%g" % a["speed_kmh"], "reliable" if a["reliable"] else "**not reliable**",
            "%.2f" % a["kendall_tau"], listed(a, 0), listed(a, 1)]
    hit = [r for r in rows if [c.strip() for c in r.strip("|").split(" | ")][:2] == want[:2]]
    assert hit, "no row for %s at %s" % tuple(want[:2])
    got = [c.strip() for c in hit[0].strip().strip("|").split(" | ")]
    assert got == want, "row %s, want %s" % (got, want)
EOF
sed -n '/^## Can the 32-run study be trusted?/,/^## Where/p' $md | grep -q '^!\[effects-map-seat.png\](effects-map-seat.png)' &&
  grep -q '^\*Figure [0-9]*: Main effects of the paper.s 32 runs on the seat a_w against speed, 10-150 km/h' $md
ok $? "the effects map is in the section, captioned"
grep -q '^### The 32-run study' $md && grep -q 'reliable for seat and rail in [0-4] of 4 cases' $md
ok $? "the executive summary counts the reliable cases"
"$rc" report -o noaudit --speed 60 --size 320x200 --keep-script --no-audit >/dev/null 2>&1
grep -qF 'was left out (--no-audit): `report` without it adds it here, `ridecomfort doe audit --speeds 60` gives it alone' noaudit/summary.md &&
  ! grep -q '^- Verdict: ' noaudit/summary.md && ! grep -q '^### The 32-run study' noaudit/summary.md &&
  [ -s noaudit/effects-map-seat.png ]
ok $? "--no-audit: no verdict, the commands that give one, the effects map still drawn"
grep -q "title 'Main effects of the seat r.m.s." noaudit/effects-map-seat.gp &&
  grep -q 'with image' noaudit/effects-map-seat.gp
ok $? "effects-map-seat.png is plot effects-map's heat map of the seat"

# ------------------------------------------------ where a_w comes from (breakdown)
# the seat's band shares add up to 100 % at each speed, and the claim's verdict is
# what the 6-30 Hz column says: it holds when that share rises at every step
py_check "breakdown: band shares add up, the claim's verdict follows the 6-30 Hz column" $md <<'EOF'
import re, sys
md = open(sys.argv[1]).read()
sec = md.split("## Where a_w comes from", 1)[1].split("\n## ", 1)[0]
for part, name in (("### Seat\n", "seat"), ("### Seat rail\n", "seat rail")):
    table = sec.split(part, 1)[1].strip().split("\n\n", 1)[0].splitlines()
    head = [c.strip() for c in table[0].strip("|").split("|")]
    bands = [i for i, h in enumerate(head) if h.endswith(" Hz") and "-" in h]
    sec_col = head.index("6-30 Hz")
    shares = []
    for row in table[2:]:
        cells = [c.strip() for c in row.strip("|").split("|")]
        total = sum(float(cells[i].rstrip(" %")) for i in bands)
        assert abs(total - 100) <= 0.05 * len(bands), "%s: bands add up to %.2f %%" % (name, total)
        shares.append(float(cells[sec_col].rstrip(" %")))
    rises = all(b > a for a, b in zip(shares, shares[1:]))
    verdict = re.search(r"\*\*%s: the paper's claim (holds|does not hold)\.\*\*" % name, sec)
    assert verdict, name + ": no verdict"
    assert (verdict.group(1) == "holds") == rises, "%s: %s but shares %s" % (name, verdict.group(1), shares)
EOF
"$rc" eval --speed 60 --breakdown --format json >bd60.json 2>/dev/null
py_check "breakdown: the seat's 0.5-6 Hz share at 60 km/h is eval --breakdown's" bd60.json $md <<'EOF'
import json, sys
seat = [b for b in json.load(open(sys.argv[1]))["breakdown"] if b["output"] == "seat"][0]
share = seat["bands"][0]["share"]
sec = open(sys.argv[2]).read().split("## Where a_w comes from", 1)[1]
row = [l for l in sec.splitlines() if l.startswith("| 60 |")][0]
got = float(row.strip("|").split("|")[2].strip().rstrip(" %"))
assert abs(got - 100 * share) < 0.051, "report %.1f %%, eval %.3f %%" % (got, 100 * share)
EOF

# -------------------------------- unweighted: no comfort band (ISO 2631 is weighted)
"$rc" report --no-audit -o nw --speed 60 --size 320x200 --weighting none >/dev/null 2>&1
! grep -q 'uncomfortable' nw/summary.md && grep -q 'comfort reactions apply to weighted values only' nw/summary.md
ok $? "--weighting none: no comfort reaction anywhere"

# ---------------------------- summary.md and report.html say the same things
py_check "every heading, table row and list item of summary.md is in report.html" $md $html <<'EOF'
import html, re, sys
md = open(sys.argv[1], encoding="utf-8").read()
page = open(sys.argv[2], encoding="utf-8").read()
text = html.unescape(re.sub(r"<[^>]+>", "", page))
def plain(s):
    s = re.sub(r"!\[[^]]*\]\([^)]*\)", "", s)
    s = re.sub(r"\[([^]]*)\]\([^)]*\)", r"\1", s)
    s = s.replace("**", "").replace("`", "").replace("^2", "\u00b2").replace("^3", "\u00b3")
    return s.strip()
missing = []
for line in md.splitlines():
    if line.startswith("|---") or line.startswith("<!--") or not line.strip():
        continue
    if line.startswith("|"):
        pieces = [plain(c) for c in line.strip("|").split(" | ")]
    else:
        pieces = [plain(line.strip().lstrip("#- *").rstrip("*"))]
    for p in pieces:
        for word in p.split("  "):
            if word.strip() and word.strip() not in text:
                missing.append(word.strip())
if missing:
    print("missing from report.html:", missing[:5])
    sys.exit(1)
EOF

# ------------------------------------------------------------ --force, replacing
mkdir -p full/sub; echo stale >full/old.txt; echo stale >full/sub/deeper.txt
"$rc" report --no-audit -o full --speed 60 --size 320x200 >/dev/null 2>err; status=$?
[ $status -eq 2 ] && [ -f full/old.txt ] && [ ! -e full/summary.md ]
ok $? "a non-empty DIR without --force: exit 2, left as it was"
"$rc" report --no-audit -o full --force --speed 60 --size 320x200 >/dev/null 2>err; status=$?
[ $status -eq 0 ] && [ ! -e full/old.txt ] && [ ! -e full/sub ] && [ -s full/report.html ]
ok $? "--force replaces DIR whole: stale files and subdirectories gone (status $status)"
[ -z "$(ls -A . | grep '^\.full\.')" ]; ok $? "--force leaves no temporary or old directory beside it"
"$rc" report --no-audit -o full/ --force --speed 60 --size 320x200 >/dev/null 2>err; ok $? "--force with a trailing slash"
echo file >plain
"$rc" report --no-audit -o plain --force --speed 60 --size 320x200 >/dev/null 2>err; status=$?
[ $status -eq 2 ] && [ "$(cat plain)" = file ] && grep -q 'exists and is not a directory' err
ok $? "--force does not replace a file that is not a directory (status $status)"
"$rc" report --no-audit -o plain/sub --speed 60 --size 320x200 >/dev/null 2>err; status=$?
[ $status -eq 2 ] && [ "$(cat plain)" = file ] && grep -q 'plain/sub: a parent exists and is not a directory' err
ok $? "a parent that is a file: exit 2 with its name (status $status)"
ln -s full link
"$rc" report --no-audit -o link --force --speed 60 --size 320x200 >/dev/null 2>err; status=$?
[ $status -eq 2 ] && [ -L link ] && [ -s full/report.html ]
ok $? "--force does not follow or replace a symbolic link (status $status)"
"$rc" report --help | grep -q 'missing parent directories are made'; ok $? "--help promises the missing parents"

# ------------------------------------------------------------- bad input
SOURCE_DATE_EPOCH=soon "$rc" report --no-audit -o sde --speed 60 >out 2>err; status=$?
[ $status -eq 2 ] && [ ! -e sde ] && grep -q 'SOURCE_DATE_EPOCH' err
ok $? "a malformed SOURCE_DATE_EPOCH: exit 2, nothing written"
"$rc" report -o 'my dir' --speed 60 --size 320x200 --no-audit >/dev/null 2>&1
grep -qF -- "- Command: \`ridecomfort report -o 'my dir' --speed 60 --size 320x200 --no-audit\`" 'my dir/summary.md'
ok $? "the command line is quoted for the shell"

# an argument with a quote and a blank reads back through the shell as given
"$rc" report -o "it's here" --speed 60 --size 320x200 >/dev/null 2>&1
cmd=$(sed -n 's/^- Command: `\(.*\)`$/\1/p' "it's here/summary.md")
eval "set -- $cmd"
[ "$#" -eq 8 ] && [ "$1 $2 $3" = "ridecomfort report -o" ] && [ "$4" = "it's here" ] && [ "$8" = 320x200 ]
ok $? "a command line with a quote reads back through sh as its 8 words ($cmd)"

# a vehicle file named like markup is text in report.html, never markup
printf 'k_d = 38000\n' >'<i>car&co.params'
"$rc" report --no-audit -o markup --speed 60 --size 320x200 -p '<i>car&co.params' >/dev/null 2>&1
grep -qF '<h1>Ride comfort report: &lt;i&gt;car&amp;co</h1>' markup/report.html && ! grep -q '<i>car' markup/report.html
ok $? "a vehicle named '<i>car&co' is escaped in report.html"

# the same inputs and SOURCE_DATE_EPOCH give the same bytes
SOURCE_DATE_EPOCH=1700000000 "$rc" report --no-audit -o twice --speed 60 --size 320x200 >/dev/null 2>&1
mv twice first
SOURCE_DATE_EPOCH=1700000000 "$rc" report --no-audit -o twice --speed 60 --size 320x200 >/dev/null 2>&1
diff -r first twice >/dev/null; ok $? "a report is reproducible under SOURCE_DATE_EPOCH"

done_testing
