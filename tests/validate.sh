#!/bin/sh
# Issue 10: ridecomfort validate, the refused reproducers, no NaN, no LAPACK message.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
cd "$tmp" || exit 1

"$rc" validate >out 2>err; status=$?
[ $status -eq 0 ] && grep -q 'cases passed' out && ! grep -q FAIL out
ok $? "validate: every known-answer case passes, exit 0 (status $status)"
[ "$(grep -c 'source:' out)" -ge 12 ]; ok $? "validate: each case names its reference's source"
for a in k_d=1e20 k_d=1e300 c_d=1e300 k_t1=1e300 m_b=1e-300 l_e=1e200 l_e=1e308 a_1=1e300 \
         b_2=1e300 d_d=-1e308; do
  name=${a%%=*}
  expect_error "eval --set $a is refused, naming $name" "$name" eval --set "$a"
done
expect_error "modes --set l_e=1e200 is refused (was a segfault)" "l_e" modes --set l_e=1e200
expect_error "hex floats are not numbers (--set)" "is hexadecimal; give a decimal number" eval --set k_d=0x9A4C
printf 'k_d = 0x9A4C\n' >hex.params
expect_error "hex floats are not numbers (parameter file, file:line)" "hex.params:1: k_d" eval -p hex.params
"$rc" eval --set k_d=1e5 --set c_s1=100 >out 2>err; status=$?
[ $status -eq 0 ] && grep -q 'c_s1 = 100 .*typical' err && [ -s out ]
ok $? "a value outside the typical range warns on stderr and computes (status $status)"
for cmd in "eval" "eval --format csv" "eval --format json" "modes" "modes --format json"; do
  # shellcheck disable=SC2086
  "$rc" $cmd --set c_s1=1 --set c_s3=1 >out 2>err
  ! grep -qiwE 'nan|-nan|inf|-inf' out && ! grep -q 'On entry' out err
  ok $? "$cmd of a lightly damped design prints no nan/inf and no LAPACK message"
done
# Every command that takes a road refuses one past ISO 8608's roughest class at once:
# exit 2, one line naming the option and the range, no output, no file. A G_d(n0) of
# 1e307 m^3 (a legal finite number) would make every mean square overflow.
for cmd in "psd" "psd --output all" "sweep --vary c_sf=1000:3000:3" "optimize --vary c_sf --minimize seat" \
           "doe" "doe -o study" "drive --duration 2" "drive --duration 2 -o hist.csv" "eval --format json" \
           "sensitivity -N 8" "profile"; do
  rm -rf study hist.csv
  # shellcheck disable=SC2086
  "$rc" $cmd --gd0 1e307 >out 2>err; status=$?
  [ $status -eq 2 ] && [ ! -s out ] && [ "$(wc -l <err)" -eq 1 ] &&
    grep -q "^ridecomfort: --gd0: '1e307' is outside the roughness the model takes, 1e-09 to 1 m^3" err &&
    [ ! -e study ] && [ ! -e hist.csv ]
  ok $? "$cmd on a road past class H: refused with exit 2 and the range, nothing printed (status $status: $(head -c 160 err))"
done
# What a measured profile can still make overflow (heights of 1e200 m): refused with
# exit 1 and a reason, nothing printed, no file
awk 'BEGIN { for (i = 0; i <= 4000; i++) printf "%.2f,%g,%g\n", i * 0.05, (i % 7) * 1e200, (i % 5) * 1e200 }' >huge.csv
for cmd in "drive --duration 2" "drive --duration 2 -o hist.csv" "profile"; do
  rm -f hist.csv
  # shellcheck disable=SC2086
  "$rc" $cmd --profile huge.csv >out 2>err; status=$?
  [ $status -eq 1 ] && [ ! -s out ] && [ "$(wc -l <err)" -eq 1 ] && grep -qE 'not finite|overflow' err &&
    [ ! -e hist.csv ]
  ok $? "$cmd --profile of 1e200 m heights: refused with exit 1 and a reason, nothing printed (status $status: $(head -c 160 err))"
done
# A flat road: the doses are zero and their ratios undefined, shown as '-', not nan.
awk 'BEGIN { for (i = 0; i <= 4000; i++) printf "%.2f,0,0\n", i * 0.05 }' >flat.csv
"$rc" drive --profile flat.csv --duration 2 >out 2>err; status=$?
[ $status -eq 0 ] && ! grep -qiwE 'nan|-nan|inf|-inf' out && grep -qE '^MTVV/a_w +- +-$' out
ok $? "drive on a flat road: zero doses, undefined ratios '-', no nan (status $status)"
# Derived checks (issue 10): the default car warns of nothing; a soft front-left tyre
# (20 kN/m under 5.3 kN: 0.27 m by hand, minus what the other corners take) and
# nearly undamped engine mounts are named, with their values.
"$rc" eval >out 2>err; ok $? "the default car evaluates"
! grep -q 'unusual' err; ok $? "the default car warns of nothing unusual ($(head -c 200 err))"
"$rc" eval --set k_t1=2e4 --set c_e1=1 --set c_e2=1 --set c_e3=1 >out 2>err; status=$?
[ $status -eq 0 ] && [ -s out ] && grep -q 'static tyre compression front left is 0\.[12][0-9]* m, above 0.05 m' err
ok $? "a soft tyre's static compression is named (status $status)"
[ "$(grep -c 'damping ratio (nearly undamped)' err)" -ge 3 ]
ok $? "nearly undamped engine modes are named ($(grep -c 'nearly undamped' err))"
done_testing
