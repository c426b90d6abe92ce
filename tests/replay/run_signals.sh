#!/bin/sh
# SPDX-License-Identifier: MIT
# bridgebox run and its signals: SIGHUP with a broken file keeps the old
# configuration (and says why), SIGHUP with a good one reloads it, SIGTERM
# stops cleanly with exit 0. Every step waits for what run prints, not for a
# fixed time (up to 60 s each, for a loaded machine or QEMU).
#   usage: run_signals.sh "EMULATOR BRIDGEBOX" WORKDIR
set -u
bb=$1
dir=$2
mkdir -p "$dir"
cfg="$dir/bridgebox.yaml"
log="$dir/run.log"

# wait_for PATTERN COUNT: until the log has COUNT lines matching PATTERN
wait_for() {
	i=0
	# grep -c prints nothing when the log is not there yet: count that as 0
	# (an empty string made '[' fail, which ended the wait at once).
	while n=$(grep -c -- "$1" "$log" 2>/dev/null); [ "${n:-0}" -lt "$2" ]; do
		kill -0 $pid 2>/dev/null || { echo "FAIL: run exited while waiting for '$1'"; cat "$log"; exit 1; }
		i=$((i + 1))
		[ $i -le 600 ] || { echo "FAIL: no '$1' in the log after 60 s"; cat "$log"; exit 1; }
		sleep 0.1
	done
}

printf 'version: 1\n' > "$cfg"
: > "$log" # there before run opens it: the waits below read it at once
$bb run --config "$cfg" --display none > "$dir/run.out" 2> "$log" &
pid=$!
# A failed check must not leave run behind (it draws at the frame rate).
trap 'kill $pid 2>/dev/null' EXIT
wait_for "^run: running" 1
printf 'version: 1\noverlays:\n  palette: purple\n' > "$cfg"
kill -HUP $pid
wait_for "the old one stays in force" 1
grep -q "overlays.palette" "$log" || { echo "FAIL: no check-config message for the bad file"; cat "$log"; exit 1; }
printf 'version: 1\noverlays:\n  palette: night\n' > "$cfg"
kill -HUP $pid
wait_for "configuration reloaded" 1
wait_for "^run: running" 2
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: exit $rc after SIGTERM"; cat "$log"; exit 1; }
grep -q "^run: " "$dir/run.out" || { echo "FAIL: no final status"; exit 1; }
echo "ok"
