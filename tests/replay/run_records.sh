#!/bin/sh
# SPDX-License-Identifier: MIT
# bridgebox run with outputs.recording: the raw inputs go to an MCAP file
# that info and replay read back (the same file `record` writes).
#   usage: run_records.sh "EMULATOR BRIDGEBOX" SOURCE_DIR WORKDIR
set -u
bb=$1
src=$2
dir=$3
rm -rf "$dir"
mkdir -p "$dir/rec"
cat > "$dir/bridgebox.yaml" <<YAML
version: 1
sensors:
  serial:
    - name: gnss
      device: $src/tests/data/nmea-gpsd/skytraq-PX1172RH_DS.log
      baud: 38400
      role: mixed
      max_sentence_length: 120
outputs:
  recording:
    enabled: true
    directory: $dir/rec
YAML
$bb run --config "$dir/bridgebox.yaml" --duration 3 --display none > "$dir/run.out" 2> "$dir/run.log" || { echo "FAIL: run"; cat "$dir/run.log"; exit 1; }
f=$(ls "$dir"/rec/bridgebox-*.mcap 2>/dev/null | head -1)
[ -n "$f" ] || { echo "FAIL: no recording"; cat "$dir/run.log"; exit 1; }
$bb info "$f" > "$dir/info.txt" 2>&1 || { echo "FAIL: info"; exit 1; }
grep -q "/serial/gnss" "$dir/info.txt" || { echo "FAIL: no /serial/gnss channel"; cat "$dir/info.txt"; exit 1; }
$bb replay "$f" > "$dir/replay.txt" 2>&1 || { echo "FAIL: replay"; exit 1; }
grep -q "complete" "$dir/replay.txt" || { echo "FAIL: recording not closed cleanly"; cat "$dir/replay.txt"; exit 1; }
grep -Eq "[1-9][0-9]* sentences framed" "$dir/replay.txt" || { echo "FAIL: no sentences"; cat "$dir/replay.txt"; exit 1; }
echo "ok"
