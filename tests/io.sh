#!/bin/sh
# The command line's I/O layer (src/cli_io.c), as a hostile user meets it: input
# files that are not files or are too big or hold a NUL byte, hexadecimal values,
# writers and symbolic links, multi-file outputs (-o DIR) killed, replaced and
# written twice at once, doe merge against the design, and messages that name
# their true cause.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
cd "$tmp" || exit 1

# a read that blocks or never ends fails its check instead of hanging the suite
expect_timeout=20

# ----------------------------------------------------------- input files
expect_error "eval -p /dev/zero: a device is refused, not read forever" \
  "^ridecomfort: /dev/zero: not a regular file$" eval -p /dev/zero
mkfifo fifo
expect_error "a FIFO with no writer is refused, not waited on" \
  "^ridecomfort: fifo: not a regular file$" eval -p fifo
expect_error "a directory is refused" "^ridecomfort: \.: Is a directory$" eval -p .
"$rc" eval -p /dev/null >/dev/null; ok $? "-p /dev/null still reads as an empty file (the defaults)"
: >big.params
truncate -s 65M big.params 2>/dev/null || dd if=/dev/zero of=big.params bs=1 count=0 seek=65M 2>/dev/null
expect_error "an input file over 64 MB is refused" \
  "^ridecomfort: big.params: larger than 64 MB" eval -p big.params
printf 'run,k_t,seat\n1,1,2\n2,-1,3\n3,1,4\0\n4,-1,5\n5,1,6\n' >nul.csv
expect_error "a NUL byte in an analyze table: refused with file:line" \
  "^ridecomfort: nul.csv:4: a NUL byte: not a text file$" analyze nul.csv
printf 'k_d = 30000\n\0k_e = 2\n' >nul.params
expect_error "a NUL byte in a parameter file: refused with file:line" \
  "^ridecomfort: nul.params:2: a NUL byte" eval -p nul.params
printf 'time,input,mount_4\n0,0,0\n0.001,0\0,0\n' >nul-rig.csv
expect_error "a NUL byte in a rig record: refused with file:line" \
  "^ridecomfort: nul-rig.csv:3: a NUL byte" calibrate --measured nul-rig.csv

# ------------------------------------------------------ hexadecimal values
expect_error "--set k_d=0x9A4C is refused" "^ridecomfort: --set: '0x9A4C' is hexadecimal" \
  eval --set k_d=0x9A4C
expect_error "--speed 0x3C is refused" "^ridecomfort: --speed: '0x3C' is hexadecimal" eval --speed 0x3C
expect_error "--alpha 0x0.1p0 is refused" "^ridecomfort: --alpha: '0x0.1p0' is hexadecimal" \
  analyze nul.csv --alpha 0x0.1p0
printf 'run,k_t,seat\n1,1,2\n2,-1,0x3\n' >hex.csv
expect_error "a hexadecimal field in a table is not a number" \
  "^ridecomfort: hex.csv:3: seat: '0x3' is not a number$" analyze hex.csv

# ------------------------------------------------- writers and symbolic links
mkdir victim && ln -s victim link.csv
"$rc" design --format csv -o link.csv >out 2>err; status=$?
[ $status -eq 0 ] && [ -f link.csv ] && [ ! -L link.csv ] && [ -d victim ] && [ -z "$(ls victim)" ]
ok $? "a writer replaces a symbolic link to a directory (not 'Is a directory')"
echo keep >target.txt && ln -s target.txt link2.csv
"$rc" design --format csv -o link2.csv && [ ! -L link2.csv ] && [ "$(cat target.txt)" = keep ]
ok $? "a writer replaces a symbolic link to a file, and leaves the target alone"
mkfifo sink && ln -s sink link3.csv
timeout 20 "$rc" design --format csv -o link3.csv; status=$?
[ $status -eq 0 ] && [ -f link3.csv ] && [ ! -L link3.csv ] && [ -p sink ]
ok $? "a symbolic link to a FIFO is replaced, not followed (and not blocked on)"

# ------------------------------------------------------ multi-file outputs
"$rc" doe --speeds 60 -o a/b/study >/dev/null; status=$?
[ $status -eq 0 ] && [ "$(ls a/b/study | tr '\n' ' ')" = "design.csv effects.csv responses.csv settings.txt " ]
ok $? "doe -o DIR makes the missing parents"
[ -z "$(ls -A a/b | grep -v '^study$')" ]; ok $? "doe -o leaves no temporary directory beside DIR"
echo stale >a/b/study/old.txt
cp a/b/study/responses.csv before.csv
expect_error "doe -o onto a non-empty DIR is refused without --force" \
  "^ridecomfort: doe: 'a/b/study' is not empty; --force replaces it$" doe --speeds 60 --road C -o a/b/study
[ -f a/b/study/old.txt ] && cmp -s before.csv a/b/study/responses.csv; ok $? "the refused DIR is untouched"
"$rc" doe --speeds 60 --road C -o a/b/study --force >/dev/null; status=$?
[ $status -eq 0 ] && [ ! -e a/b/study/old.txt ] && grep -q 'road=C' a/b/study/settings.txt
ok $? "doe -o DIR --force replaces it whole: no stale file"
mkdir empty
"$rc" doe --speeds 60 --shard 1/2 -o empty >/dev/null && [ -s empty/responses.csv ]
ok $? "doe -o into an empty directory"

# kill -9 at any moment: DIR is absent or complete (all four files, or for the
# report its summary.md, written last)
bad=0
for delay in 0.05 0.1 0.2 0.3 0.5; do
  rm -rf k
  "$rc" doe --design full --factors k_t,k_sf,k_sr,c_sf,c_sr,k_e,c_e,k_d,c_d,l_d \
    --speeds 30,60,90,120 -o k >/dev/null 2>&1 &
  pid=$!
  sleep $delay
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  if [ -e k ] && [ "$(ls k | wc -l)" -ne 4 ]; then bad=1; fi
done
ok $bad "kill -9 during doe -o DIR: DIR absent or complete"
if command -v gnuplot >/dev/null 2>&1; then
  bad=0
  for delay in 0.5 1 2; do
    rm -rf r
    "$rc" report --no-audit -o r --speed 60 --size 300x200 >/dev/null 2>&1 &
    pid=$!
    sleep $delay
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
    if [ -e r ] && [ ! -s r/summary.md ]; then bad=1; fi
  done
  ok $bad "kill -9 during report -o DIR: DIR absent or complete"
else
  ok 0 "kill -9 during report -o DIR # SKIP gnuplot not installed"
fi

# two writers to one DIR at once cannot mix: the DIR that stands is one study whole
"$rc" doe --speeds 60 --road B -o refB >/dev/null && "$rc" doe --speeds 60 --road C -o refC >/dev/null
bad=0
for i in $(seq 8); do
  rm -rf both
  "$rc" doe --speeds 60 --road B -o both >/dev/null 2>&1 &
  p1=$!
  "$rc" doe --speeds 60 --road C -o both >/dev/null 2>&1 &
  p2=$!
  wait $p1; s1=$?
  wait $p2; s2=$?
  road=$(sed -n 's/.* road=\([A-H]\) .*/\1/p' both/settings.txt)
  { [ "$road" = B ] || [ "$road" = C ]; } || bad=1
  for f in design.csv responses.csv effects.csv settings.txt; do
    cmp -s "both/$f" "ref$road/$f" || bad=1
  done
  [ $s1 -eq 0 ] || [ $s2 -eq 0 ] || bad=1
done
ok $bad "two doe -o DIR at once: DIR holds one study whole, the other run refused"

# ---------------------------------------------------------------- doe merge
"$rc" doe --shard 1/2 -o s1 >/dev/null && "$rc" doe --shard 2/2 -o s2 >/dev/null
"$rc" doe merge s1/responses.csv s2/responses.csv >merged.csv; ok $? "doe merge of two shards"
awk -F, 'BEGIN { OFS = "," } NR == 3 { $3 = -$3 } { print }' s2/responses.csv >s2/flip.csv
mv s2/flip.csv s2/responses.csv
expect_error "doe merge: a row whose coded levels disagree with the design" \
  "^ridecomfort: s2/responses.csv:3: run 2: k_t is 1, the design has -1$" \
  doe merge s1/responses.csv s2/responses.csv
"$rc" doe --shard 1/2 --design full --factors k_t,c_sr,k_e --order random --seed 7 -o f1 >/dev/null
"$rc" doe --shard 2/2 --design full --factors k_t,c_sr,k_e --order random --seed 7 -o f2 >/dev/null
"$rc" doe merge f1/responses.csv f2/responses.csv >/dev/null; ok $? "doe merge of a random-order full factorial"
sed 's/^\(2,[^,]*\),-1,/\1,1,/; s/^\(2,[^,]*\),1,/\1,-1,/' f2/responses.csv >f2/x.csv && mv f2/x.csv f2/responses.csv
expect_error "doe merge: a flipped level in a random-order design is caught" "run 2: k_t is" \
  doe merge f1/responses.csv f2/responses.csv

# ------------------------------------------------- messages name their cause
expect_error "--shard 1/0 names N, not 'given twice'" "^ridecomfort: --shard: '1/0': N must be from 1 to" \
  doe --shard 1/0
expect_error "--shard 3/2 names K" "^ridecomfort: --shard: '3/2': K must be from 1 to N (2)$" doe --shard 3/2
expect_error "--shard ' 1/2' is not K/N" "^ridecomfort: --shard: ' 1/2' is not K/N" doe --shard ' 1/2'
sed -i 's/shard=1\/2/shard=1\/0/' s1/settings.txt
expect_error "merge: a slice's shard=1/0 is named as such, not 'given twice'" \
  "^ridecomfort: s1/responses.csv: shard=1/0 in the settings line is not K/N" \
  doe merge s1/responses.csv s2/responses.csv

done_testing
