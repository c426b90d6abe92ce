#!/bin/sh
# SPDX-License-Identifier: MIT
# bridgebox run and its signals: SIGHUP with a broken file keeps the old
# configuration (and says why), SIGHUP with a good one reloads it, SIGTERM
# stops cleanly with exit 0.
#   usage: run_signals.sh "EMULATOR BRIDGEBOX" WORKDIR
set -u
bb=$1
dir=$2
mkdir -p "$dir"
cfg="$dir/bridgebox.yaml"
log="$dir/run.log"
printf 'version: 1\n' > "$cfg"
$bb run --config "$cfg" --display none > "$dir/run.out" 2> "$log" &
pid=$!
sleep 3
printf 'version: 1\noverlays:\n  palette: purple\n' > "$cfg"
kill -HUP $pid
sleep 2
kill -0 $pid 2>/dev/null || { echo "FAIL: run died on a bad SIGHUP"; cat "$log"; exit 1; }
grep -q "overlays.palette" "$log" || { echo "FAIL: no check-config message for the bad file"; cat "$log"; exit 1; }
grep -q "the old one stays in force" "$log" || { echo "FAIL: bad file not rejected"; cat "$log"; exit 1; }
printf 'version: 1\noverlays:\n  palette: night\n' > "$cfg"
kill -HUP $pid
sleep 2
grep -q "configuration reloaded" "$log" || { echo "FAIL: good file not reloaded"; cat "$log"; exit 1; }
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: exit $rc after SIGTERM"; cat "$log"; exit 1; }
grep -q "^run: " "$dir/run.out" || { echo "FAIL: no final status"; exit 1; }
echo "ok"
