# The workbench's tmux harness (sourced by tests/tui*.sh): tmux runs it at 80x24,
# send-keys types, and capture-pane reads the screen.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
if ! command -v tmux >/dev/null 2>&1; then
  echo "1..0 # SKIP tmux is not installed"
  exit 0
fi
n_sessions=0
sock="$tmp/tmux.0"
T() { tmux -S "$sock" -f /dev/null "$@"; }
trap 'T kill-server >/dev/null 2>&1; rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
export XDG_STATE_HOME="$tmp/state"   # the recovery file goes here, not in ~
unset NO_COLOR

# start [ENV=VALUE...] -- ARGS...: a fresh 80x24 session running ridecomfort ARGS;
# when it ends, its exit status and the terminal's modes are kept in files.
start() {
  T kill-server >/dev/null 2>&1
  n_sessions=$((n_sessions + 1))
  sock="$tmp/tmux.$n_sessions"   # a server of its own: no race with the last one's exit
  rm -f status stty.txt
  envs=""
  while [ "$1" != "--" ]; do envs="$envs $1"; shift; done
  shift
  T new-session -d -s w -x 80 -y 24 \
    "env LC_ALL=C.UTF-8 TERM=screen $envs '$rc' $*; echo \$? >'$tmp/status'; stty -a >'$tmp/stty.txt'; exec sleep 600"
}
# fresh: start without the recovery files of sessions killed before (no offer to
# answer): the last session is hung up first, and has written its file, before they go
fresh() { hangup; rm -rf "$tmp/state"; start "$@"; }
# hangup: end the tmux server, a hang-up for each workbench in it, and wait (up to
# wait_ticks) until each has exited: it writes its recovery file on the way out, and
# a file written after fresh() cleared the state would be offered to the next start
hangup() {
  h_kids=""
  for h_p in $(T list-panes -a -F '#{pane_pid}' 2>/dev/null); do
    h_kids="$h_kids $(pgrep -P "$h_p" 2>/dev/null)"
  done
  T kill-server >/dev/null 2>&1
  for h_k in $h_kids; do
    h_i=0
    while kill -0 "$h_k" 2>/dev/null && [ "$(ps -o stat= -p "$h_k" | cut -c1)" != Z ] &&
          [ $h_i -lt "$wait_ticks" ]; do
      sleep 0.1
      h_i=$((h_i + 1))
    done
  done
}
screen() { T capture-pane -p -t w 2>/dev/null; }
# How long a wait may last, in tenths of a second: 60 s by default, since a loaded CI
# machine (two sanitizer builds at once on two cores) has taken over 10 s for one
# keystroke's redraw. A wait ends as soon as its screen or file appears, so a long
# limit costs time only when a check fails.
wait_ticks=${RC_TUI_WAIT_TICKS:-600}
# wait_for PATTERN: up to wait_ticks for an extended regex on the screen
wait_for() {
  i=0
  while [ $i -lt "$wait_ticks" ]; do
    screen | grep -Eq -- "$1" && return 0
    sleep 0.1
    i=$((i + 1))
  done
  return 1
}
wait_file() {
  i=0
  while [ $i -lt "$wait_ticks" ]; do
    [ -s "$1" ] && return 0
    sleep 0.1
    i=$((i + 1))
  done
  return 1
}
keys() { T send-keys -t w "$@"; }
# eventually CMD...: CMD until it succeeds, up to wait_ticks. tmux may show a frame
# half drawn, so a check that reads the screen once can fail on a correct program;
# each positive check of the screen is made this way (or by wait_for), never once.
eventually() {
  e_i=0
  while [ $e_i -lt "$wait_ticks" ]; do
    "$@" && return 0
    sleep 0.1
    e_i=$((e_i + 1))
  done
  return 1
}
# on_screen ERE: the screen shows it now (for eventually; wait_for is the same, waited)
on_screen() { screen | grep -Eq -- "$1"; }
# gives WANT CMD...: CMD prints WANT now (for eventually: eventually gives 0.2 cell 60 1)
gives() { g_want=$1; shift; [ "$("$@")" = "$g_want" ]; }
# title_has ERE: the screen's first line shows it now (for eventually)
title_has() { screen | head -1 | grep -Eq -- "$1"; }
# braille_on_screen [MIN]: at least MIN (default 1) lines with braille dots
braille="$(printf '\342[\240-\243]')"   # UTF-8 of U+2800..U+28FF
braille_on_screen() { [ "$(screen | LC_ALL=C grep -c "$braille")" -ge "${1:-1}" ]; }

literal() { printf '%s' "$1" | sed 's/[][\\.*^$(){}?+|]/\\&/g'; }   # text as an ERE
# the weighted seat r.m.s. on the screen and from eval
seat_on_screen() { screen | grep -oE 'seat +[0-9]+\.[0-9]{4} ' | head -1 | awk '{print $2}'; }
seat_of_eval() { "$rc" eval "$@" | awk '$1 == "seat" {print $2; exit}'; }
row() { screen | grep -E "^$1 "; }   # the design table's row of a factor

# settle: give the workbench time to act on keys before a check that nothing happened
settle() { sleep 0.6; }
