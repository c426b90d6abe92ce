#!/bin/sh
# SPDX-License-Identifier: MIT
# A replay is what the box did: `bridgebox run` on file sources records its
# inputs (outputs.recording) and logs the pose of every frame it drew; a
# replay of that recording must log the same poses, bit for bit (%a), through
# the same input layer and Pipeline. With GL (WITH_OUT=1) `replay --out`
# (renderer, video) must too.
#   usage: run_replay_identity.sh "EMULATOR BRIDGEBOX" SOURCE_DIR WORKDIR WITH_OUT
set -u
bb=$1
src=$2
dir=$3
with_out=${4:-0}
rm -rf "$dir"
mkdir -p "$dir/rec"
cat > "$dir/bridgebox.yaml" <<YAML
version: 1
sensors:
  serial:
    - name: gnss
      device: $src/tests/data/nmea-gpsd/skytraq-PX1172RH_DS.log
      baud: 9600
      role: mixed
      max_sentence_length: 120
      latency_ms: 110
    - name: ais
      device: $src/tests/data/nmea-gpsd/ais-nmea.log
      baud: 38400
      role: ais
outputs:
  recording:
    enabled: true
    directory: $dir/rec
YAML
$bb run --config "$dir/bridgebox.yaml" --duration 6 --display none --pose-log "$dir/run.poses" \
	> "$dir/run.out" 2> "$dir/run.log" || { echo "FAIL: run"; cat "$dir/run.log"; exit 1; }
f=$(ls "$dir"/rec/bridgebox-*.mcap 2>/dev/null | head -1)
[ -n "$f" ] || { echo "FAIL: no recording"; cat "$dir/run.log"; exit 1; }
n=$(wc -l < "$dir/run.poses")
valid=$(grep -c '^[0-9]* 1 ' "$dir/run.poses")
[ "$n" -ge 50 ] || { echo "FAIL: run drew $n frames"; exit 1; }
[ "$valid" -ge 10 ] || { echo "FAIL: only $valid of $n frames had a pose"; head -3 "$dir/run.poses"; exit 1; }
$bb replay "$f" --pose-log "$dir/replay.poses" > "$dir/replay.out" 2>&1 || { echo "FAIL: replay"; cat "$dir/replay.out"; exit 1; }
cmp "$dir/run.poses" "$dir/replay.poses" || { echo "FAIL: replay's poses differ from run's"; diff "$dir/run.poses" "$dir/replay.poses" | head -5; exit 1; }
if [ "$with_out" = 1 ]; then
	$bb replay "$f" --out "$dir/out" --pose-log "$dir/out.poses" > "$dir/out.out" 2>&1 || { echo "FAIL: replay --out"; cat "$dir/out.out"; exit 1; }
	cmp "$dir/run.poses" "$dir/out.poses" || { echo "FAIL: replay --out's poses differ from run's"; exit 1; }
fi
echo "ok: $n frames ($valid with a pose) identical in run and replay"
