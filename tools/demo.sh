#!/bin/sh
# SPDX-License-Identifier: MIT
# The main job on bundled data, no hardware: simulate the bundled sample
# voyage into a recording (exactly as the drivers would record it, plus
# ground truth), then run that recording through the whole pipeline (input
# decoding, fusion, targets, overlay, render) and write what the monitor
# would have shown: a video, stills and a summary; and the filter's errors
# against the truth.
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
bb="$top/build/bin/bridgebox"
out="$top/out/demo"
scenario="$top/config/scenarios/sample-voyage.yaml"
# The voyage's planned route (its own_ship.route as RTZ): drawn on the sea
# and followed in the panel. The simulator's recorded configuration names no
# route file, so replay is given it.
route="$top/config/routes/sample-voyage.rtz"
mkdir -p "$out"

"$bb" version
"$bb" check-scenario "$scenario"
echo
echo "== simulating the sample voyage into $out/sample-voyage.mcap"
"$bb" sim "$scenario" --out "$out/sample-voyage.mcap"
echo
echo "== bridgebox info"
"$bb" info "$out/sample-voyage.mcap" | grep -v '^      '
echo
echo "== the AR overlay of the voyage, with vision (bridgebox replay --out --vision)"
# --vision: the horizon and the buoys found in each frame snap the symbols
# and aid the filter (docs/VISION.md); the recording was made without it.
rm -f "$out"/still-*.png "$out"/overlay-*.png
"$bb" replay "$out/sample-voyage.mcap" --out "$out" --still-every 20 --route "$route" --vision
cat "$out/summary.txt"
echo
echo "== the filter against the simulator's truth (bridgebox replay --report)"
"$bb" replay "$out/sample-voyage.mcap" --report "$out/fusion" > /dev/null
sed -n '/^| quantity/,/^$/p' "$out/fusion/summary.md"
echo
echo "== the simulated camera under each condition"
"$bb" contact-sheet "$scenario" --out "$out/contact-sheet.png" --times 5,60,110
echo
# The second voyage is placed in a real chart: the simulator builds its
# buoys, beacons, lights and shores from the NOAA cell in tests/data/enc and
# sails the RTZ route there; its simulated ECDIS sends that route (WPL, RTE)
# and the box, given no route file, follows the route the ECDIS sends.
cb="$top/config/scenarios/commencement-bay.yaml"
cb_out="$out/commencement-bay"
mkdir -p "$cb_out"
rm -f "$cb_out"/overlay-*.png
echo "== a voyage in a real chart: $cb"
"$bb" check-scenario "$cb"
"$bb" sim "$cb" --out "$cb_out/commencement-bay.mcap"
"$bb" replay "$cb_out/commencement-bay.mcap" --out "$cb_out" --still-every 20
cat "$cb_out/summary.txt"
echo
echo "demo output in $out: overlay.mp4, overlay-*.png, summary.txt, fusion/ (plots, summary.md),"
echo "contact-sheet.png, sample-voyage.mcap; commencement-bay/ (the voyage in the NOAA chart)"
