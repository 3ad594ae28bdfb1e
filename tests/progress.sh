#!/bin/sh
# Progress of optimize, optimize --front, doe and doe audit (issues 12, 9): on stderr, only when stderr is a
# terminal. The terminal is a pty from script(1).
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
cd "$tmp" || exit 1

opt="optimize --vary c_sf --vary c_sr --minimize seat --subject-to rail<=0.4"
opt_sh="optimize --vary c_sf --vary c_sr --minimize seat --subject-to 'rail<=0.4'"   # for sh -c
front="optimize --vary c_sf --vary k_sf --minimize seat --front tyre_load_ratio_1:4"

# not a terminal: nothing on stderr
"$rc" $opt >out 2>err; ok $? "optimize runs"
[ ! -s err ]; ok $? "optimize, stderr not a terminal: no progress"
"$rc" $front >fout 2>ferr; ok $? "optimize --front runs"
[ ! -s ferr ]; ok $? "optimize --front, stderr not a terminal: no progress"

# on a pty: stdout to a file, stderr to the terminal script records
if command -v script >/dev/null 2>&1 &&
   script -qec "echo pty-ok" /dev/null 2>/dev/null </dev/null | grep -q pty-ok; then
  script -qec "'$rc' $opt_sh >pout" /dev/null </dev/null | tr '\r' '\n' >tty.txt
  ok $? "optimize under a pty"
  grep -Eq '^optimize: run 1, [0-9]+ designs, best 0\.[0-9]+ m/s\^2 +$' tty.txt
  ok $? "pty: a line for the first COBYLA run with the best so far"
  grep -Eq '^optimize: restart [1-4]/4, [0-9]+ designs, best 0\.[0-9]+ m/s\^2 +$' tty.txt
  ok $? "pty: a line for a restart (k/4)"
  last=$(grep '^optimize: ' tty.txt | tail -1 | sed -n 's/.*, \([0-9]*\) designs, best \([0-9.]*\) .*/\1 \2/p')
  evals=$(sed -n 's/^status: optimum (converged), \([0-9]*\) evaluations.*/\1/p' pout)
  best=$(sed -n 's/^  seat: [0-9.e-]* -> \([0-9.e-]*\) m\/s^2.*/\1/p' pout)
  [ -n "$last" ] && [ "${last% *}" = "$evals" ] &&
    awk -v a="${last#* }" -v b="$best" 'BEGIN { exit !(a > 0 && (a - b) / b < 1e-3 && (b - a) / b < 1e-3) }'
  ok $? "pty: the last progress line has the evaluations ($evals) and the optimum ($best) stdout reports (got: $last)"
  sed 's/ in [0-9.]* s$//' out >a; sed 's/ in [0-9.]* s$//' pout >b
  cmp -s a b; ok $? "pty: stdout is the same as without a terminal (but for the time taken)"
  script -qec "'$rc' $front >/dev/null" /dev/null </dev/null | tr '\r' '\n' >ftty.txt
  grep -Eq '^optimize --front: front point 1/5, run 1, [0-9]+ designs, ' ftty.txt &&
    grep -Eq '^optimize --front: front point 5/5, (run 1|restart [1-4]/4), [0-9]+ designs, best 0\.[0-9]+ m/s\^2 +$' ftty.txt
  ok $? "pty: optimize --front shows the front point (1/5 .. 5/5: two ends and 3 epsilon runs)"
  script -qec "'$rc' optimize --vary k_d --target seat=0.22 >gout" /dev/null </dev/null |
    tr '\r' '\n' >gtty.txt
  grep -Eq '^optimize: goal seek, [0-9]+ designs, closest 0\.22 m/s\^2 \(target 0\.22\) +$' gtty.txt &&
    ! grep -q 'best' gtty.txt
  ok $? "pty: goal seek shows the value closest to the target, which ends at it (not a 'best')"
else
  for d in "pty: goal seek line" "optimize under a pty" "pty: first run line" "pty: restart line" \
           "pty: last line matches stdout" "pty: stdout unchanged" "pty: --front points"; do
    skip "$d" "script(1) cannot open a pty here"
  done
fi

# --- doe and doe audit: "WHAT: done/total UNIT, N s left" once a run passes 1 s;
# the full factorial of 13 factors is 8192 runs, over 1 s on one thread ---
if script -qec "echo pty-ok" /dev/null 2>/dev/null </dev/null | grep -q pty-ok; then
  script -qec "'$rc' doe --design full --speeds 60 --threads 1 --format csv >dpty.csv" /dev/null \
    </dev/null | tr '\r' '\n' >dtty.txt
  grep -Eq '^ridecomfort doe: [0-9]+/8192 runs, [0-9]+ s left +$' dtty.txt &&
    grep -Eq '^ridecomfort doe: 8192/8192 runs, 0 s left +$' dtty.txt
  ok $? "pty: doe of the full factorial counts its 8192 runs to the end"
  "$rc" doe --design full --speeds 60 --threads 1 --format csv >d.csv 2>derr
  cmp -s d.csv dpty.csv && [ ! -s derr ]
  ok $? "doe: the same stdout without a terminal, and nothing on stderr"
  script -qec "'$rc' doe audit --speeds 60 --threads 1 --response seat >/dev/null" /dev/null \
    </dev/null | tr '\r' '\n' >atty.txt
  grep -Eq '^ridecomfort doe audit: 8192/8192 full-factorial runs, 0 s left +$' atty.txt
  ok $? "pty: doe audit counts the full factorial's runs to the end"
else
  for d in "pty: doe progress" "doe: stdout without a terminal" "pty: doe audit progress"; do
    skip "$d" "script(1) cannot open a pty here"
  done
fi

# --- optimize --front: the two ends are the single-response optima ---
"$rc" optimize --vary c_sf --vary k_sf --minimize seat --front tyre_load_ratio_1:5 --format csv >f.csv
ok $? "optimize --front --format csv"
[ "$(wc -l <f.csv)" -eq 6 ] && head -1 f.csv | grep -qx 'point,seat,tyre_load_ratio_1,c_sf,k_sf,status'
ok $? "--front: a header and 5 points"
a_opt=$("$rc" optimize --vary c_sf --vary k_sf --minimize seat --format csv | awk -F, '$1 == "objective" { print $4 }')
b_opt=$("$rc" optimize --vary c_sf --vary k_sf --minimize tyre_load_ratio_1 --format csv | awk -F, '$1 == "objective" { print $4 }')
awk -F, -v a="$a_opt" -v b="$b_opt" 'NR == 2 { b1 = $3 } NR == 6 { a5 = $2 }
  NR > 2 && NR <= 6 { if ($3 < prev_b - 1e-12 || $2 > prev_a + 1e-12) bad = 1 }
  NR >= 2 { prev_a = $2; prev_b = $3 }
  END { exit !(!bad && (b1 - b) / b < 1e-6 && (b - b1) / b < 1e-6 && (a5 - a) / a < 1e-5 && (a - a5) / a < 1e-5) }' f.csv
ok $? "--front: point 1 is the tyre-load optimum ($b_opt), point 5 the seat optimum ($a_opt), monotone between"
"$rc" optimize --vary c_sf --minimize seat --front seat >/dev/null 2>err; [ $? -eq 2 ] &&
  grep -q "^ridecomfort: --front: seat is the response minimised; give another$" err
ok $? "--front against the objective itself: refused, exit 2"
"$rc" optimize --vary c_sf --minimize seat --front z_e:1 >/dev/null 2>err; [ $? -eq 2 ] &&
  grep -q "points must be a whole number from 2 to 200" err
ok $? "--front with 1 point: refused, exit 2"
"$rc" optimize --vary c_sf --target seat=0.22 --front z_e >/dev/null 2>err; [ $? -eq 2 ]
ok $? "--front with --target: refused, exit 2"

done_testing
