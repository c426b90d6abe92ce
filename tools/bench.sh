#!/bin/sh
# SPDX-License-Identifier: MIT
# Run every benchmark beside its peer in the same run and print the ratios.
#   usage: bench.sh BUILD_DIR
set -eu
top=$(cd "$(dirname "$0")/.." && pwd)
build=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
py=$(sh "$top/tools/pyenv.sh" "$top/build/pyenv")

echo "machine: $(uname -m), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(date -u +%Y-%m-%d)"
echo
echo "MCAP, 400000 serial-sized messages (1-120 B) on 4 channels, zstd 1 MiB chunks"
"$build/bin/bench_mcap" "$out" > "$out/ours.txt"
"$py" "$top/bench/mcap_peer.py" "$out" > "$out/peer.txt"
printf '%-8s %16s %16s %8s\n' "" "bridgebox msg/s" "py mcap msg/s" "ratio"
for op in write read; do
	ours=$(awk -v op=$op '$1 == op { print $2 }' "$out/ours.txt")
	peer=$(awk -v op=$op '$1 == op { print $2 }' "$out/peer.txt")
	printf '%-8s %16s %16s %7.1fx\n' "$op" "$ours" "$peer" "$(echo "$ours $peer" | awk '{ print $1 / $2 }')"
done

if [ -x "$build/bin/bench_nmea" ]; then
	# A mixed log: every real receiver capture of tests/data (comments
	# dropped), repeated to about 20 MB; the AIS feed likewise.
	for f in "$top"/tests/data/nmea-gpsd/*.log; do grep -v '^#' "$f"; done > "$out/one.nmea"
	grep -h "^!AIVD" "$top"/tests/data/ais/*.txt "$top"/tests/data/nmea-gpsd/ais-nmea.log 2>/dev/null > "$out/one.ais" || true
	[ -s "$out/one.nmea" ] && [ -s "$out/one.ais" ] || { echo "bench: no NMEA/AIS test logs" >&2; exit 1; }
	: > "$out/mixed.nmea"; : > "$out/mixed.ais"
	while [ "$(stat -c %s "$out/mixed.nmea")" -lt 20000000 ]; do cat "$out/one.nmea" >> "$out/mixed.nmea"; done
	while [ "$(stat -c %s "$out/mixed.ais")" -lt 20000000 ]; do cat "$out/one.ais" >> "$out/mixed.ais"; done
	"$build/bin/bench_nmea" "$out/mixed.nmea" "$out/mixed.ais" > "$out/nmea.txt"
	peer() { # sentences/s of gpsdecode on a file with N sentences
		t0=$(date +%s%N); gpsdecode $1 < "$2" > /dev/null 2>&1; t1=$(date +%s%N)
		echo "$3 $t0 $t1" | awk '{ printf "%.0f", $1 / (($3 - $2) / 1e9) }'
	}
	n_nmea=$(awk '$1 == "nmea" { print $3 }' "$out/nmea.txt")
	n_ais=$(awk '$1 == "ais" { print $3 }' "$out/nmea.txt")
	echo
	echo "NMEA/AIS decoding, $(stat -c %s "$out/mixed.nmea") bytes of real receiver logs and $(stat -c %s "$out/mixed.ais") bytes of AIS"
	printf '%-12s %16s %16s %8s %22s\n' "" "bridgebox /s" "gpsdecode /s" "ratio" "heap allocations"
	ours=$(awk '$1 == "nmea" { print $2 }' "$out/nmea.txt"); theirs=$(peer -j "$out/mixed.nmea" "$n_nmea")
	printf '%-12s %16s %16s %7.1fx %22s\n' "sentences" "$ours" "$theirs" "$(echo "$ours $theirs" | awk '{ print $1 / $2 }')" "$(awk '$1 == "nmea" { print $5 }' "$out/nmea.txt") in $n_nmea"
	ours=$(awk '$1 == "ais" { print $2 }' "$out/nmea.txt"); theirs=$(peer "-u -j" "$out/mixed.ais" "$n_ais")
	printf '%-12s %16s %16s %7.1fx %22s\n' "AIS msgs" "$ours" "$theirs" "$(echo "$ours $theirs" | awk '{ print $1 / $2 }')" "$(awk '$1 == "ais" { print $4 }' "$out/nmea.txt") in $n_ais"
	# The whole programs, as a user runs them on a log: start-up, reading,
	# framing, decoding, JSON formatting and writing (to /dev/null). Ours
	# and the peer run in pairs, one right after the other, 5 pairs: this
	# VM's speed drifts by up to 2x over minutes (gpsdecode on the same
	# file: 1.3 s, then 2.1 s), so a ratio is only fair between runs made
	# seconds apart. Printed: the best time of each and the median of the
	# 5 pair ratios (the figure to quote), with the lowest pair ratio.
	secs() { # wall-clock seconds of one run of "$@" (stdin from $IN)
		t0=$(date +%s%N); "$@" < "$IN" > /dev/null 2>&1; t1=$(date +%s%N)
		echo "$t0 $t1" | awk '{ print ($2 - $1) / 1e9 }'
	}
	pairs() { # LABEL, then "ours command" and "peer command" as two strings
		label=$1; rows=""
		for _ in 1 2 3 4 5; do
			a=$(secs $2); b=$(secs $3)
			rows="$rows$a $b
"
		done
		printf '%s' "$rows" | awk -v label="$label" '
			{ o[NR] = $1; p[NR] = $2; r[NR] = $2 / $1
			  if (NR == 1 || $1 < bo) bo = $1; if (NR == 1 || $2 < bp) bp = $2 }
			END { n = NR; for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (r[j] < r[i]) { t = r[i]; r[i] = r[j]; r[j] = t }
			      printf "%-34s %12.3f %12.3f %7.1fx %7.1fx\n", label, bo, bp, r[int((n + 1) / 2)], r[1] }'
	}
	echo
	echo "Whole programs on the same files, 5 pairs of wall-clock runs (JSON to /dev/null)"
	printf '%-34s %12s %12s %8s %8s\n' "" "bridgebox s" "gpsdecode s" "median" "lowest"
	IN="$out/mixed.nmea"; pairs "nmea-decode, mixed real logs" "$build/bin/bridgebox nmea-decode -" "gpsdecode -j"
	python3 "$top/tools/make_gga_rmc.py" 200000 > "$out/gga_rmc.nmea"
	IN="$out/gga_rmc.nmea"; pairs "nmea-decode, 400000 GGA+RMC" "$build/bin/bridgebox nmea-decode -" "gpsdecode -j"
	IN="$out/mixed.ais"; pairs "ais-decode, $n_ais AIS messages" "$build/bin/bridgebox ais-decode -" "gpsdecode -u -j"
fi

if [ -x "$build/bin/bench_fusion" ]; then
	"$build/bin/bench_fusion" > "$out/fusion.txt"
	v() { awk -v k="$1" '$1 == k { print $2 }' "$out/fusion.txt"; }
	echo
	echo "Fusion filter (service/fusion), 18 error states, median of 31 x 5000-20000 calls"
	printf '%-34s %10s\n' "" "us"
	for k in predict mechanize update_gnss_position update_gnss_velocity update_heading pose_at_400ms_ahead; do
		printf '%-34s %10s\n' "$k" "$(v $k)"
	done
	printf '%-34s %10s %7.1fx\n' "peer: dense Phi P Phi^T + Q" "$(v predict_dense)" "$(echo "$(v predict_dense) $(v predict)" | awk '{ print $1 / $2 }')"
	printf '%-34s %10s\n' "replay, IMU samples/s" "$(v replay_imu_samples_per_s)"
	echo "1000 Hz IMU: $(echo "$(v predict) $(v mechanize)" | awk '{ printf "%.2f", ($1 + $2) * 1000 / 1e4 }') % of one core for predict + mechanize"
fi

if [ -x "$build/tests/camera_encode_cost" ]; then
	echo
	"$build/tests/camera_encode_cost"
fi

if [ -x "$build/bin/bench_overlay" ]; then
	"$build/bin/bench_overlay" > "$out/overlay.txt"
	v() { awk -v k="$1" '$1 == k { print $2 }' "$out/overlay.txt"; }
	echo
	echo "AR overlay per frame, offscreen on $(awk '$1 == "renderer" { $1 = ""; print }' "$out/overlay.txt"), 12 targets, grid, rings, track, tape, panel"
	printf '%-12s %6s %9s %10s %9s %10s %9s %7s %14s %7s\n' "" "MSAA" "compose" "upload" "render" "readback" "total" "fps" "peer OpenCV" "ratio"
	for h in 720 1080; do
		for m in 4 0; do
			s="${h}_msaa$m"
			printf '%-12s %6s %7sms %8sms %7sms %8sms %7sms %7s %12sms %6.1fx\n' "${h}p" "$m" "$(v compose_ms_$s)" "$(v upload_yuyv_ms_$s)" \
				"$(v render_ms_$s)" "$(v readback_ms_$s)" "$(v total_ms_$s)" "$(v fps_$s)" "$(v peer_opencv_ms_$s)" \
				"$(echo "$(v total_ms_$s) $(v peer_opencv_ms_$s)" | awk '{ print $1 / $2 }')"
		done
	done
	echo "(ratio: ours / OpenCV's; the peer has no MSAA, no proper alpha over lines and a stroke font)"
	for h in 720 1080; do
		echo "compose with a planned route (2 legs, XTD limits, 2 waypoints, WOP) ${h}p: $(v compose_route_ms_${h}_msaa4) ms" \
			"against $(v compose_ms_${h}_msaa4) ms without, $(v route_lines_${h}_msaa4) more lines"
	done
fi

if [ -x "$build/bin/bench_marks" ]; then
	taskset -c 0 "$build/bin/bench_marks" > "$out/marks.txt" 2>/dev/null || "$build/bin/bench_marks" > "$out/marks.txt"
	v() { awk -v k="$1" '$1 == k { print $2 }' "$out/marks.txt"; }
	echo
	echo "Mark detection (service/vision/marks), 1280x720 rendered frames, one core; peer: full-frame HSV + inRange + findContours"
	printf '%-44s %8s\n' "detectMarks, whole frame, ms" "$(v detect_ms)"
	printf '%-44s %8s\n' "detectMarks, sea band, ms" "$(v detect_band_ms)"
	printf '%-44s %8s\n' "10 trackers (GrabCut every 5th frame), ms" "$(v track10_ms)"
	printf '%-44s %8s\n' "10 trackers, GrabCut every frame, ms" "$(v track10_grabcut_every_frame_ms)"
	printf '%-44s %8s %7.1fx\n' "detection + 10 trackers, ms (ours/peer)" "$(v total_ms)" "$(echo "$(v total_ms) $(v peer_hsv_ms)" | awk '{ print $1 / $2 }')"
	printf '%-44s %8s\n' "peer, ms" "$(v peer_hsv_ms)"
fi

if [ -x "$build/bin/bench_route" ]; then
	"$build/bin/bench_route" "$top/tests/data/routes/commencement-bay-inbound.rtz" > "$out/route.txt"
	v() { awk -v k="$1" '$1 == k { print $2 }' "$out/route.txt"; }
	echo
	echo "Routes: parse the Commencement Bay RTZ (6 waypoints), RouteTracker::update (active leg, ellipsoidal XTE, bearing and distance)"
	printf '%-44s %10s\n' "parse RTZ, us" "$(v parse_us)"
	printf '%-44s %10s\n' "tracker update, us" "$(v update_us)"
	printf '%-44s %10s %7.0fx\n' "peer: flat-earth XTE, us (ratio ours/peer)" "$(v peer_flat_us)" "$(echo "$(v update_us) $(v peer_flat_us)" | awk '{ print $1 / $2 }')"
	printf '%-44s %10s\n' "peer's XTE error in the bay, m" "$(v peer_flat_error_bay_m)"
	printf '%-44s %10s\n' "peer's XTE error mid-Atlantic great circle, m" "$(v peer_flat_error_ocean_m)"
fi

if [ -x "$build/bin/bench_chart" ]; then
	cell="$top/tests/data/enc/US5WA22M/US5WA22M.000"
	"$build/bin/bench_chart" "$cell" > "$out/chart.txt"
	v() { awk -v k="$1" '$1 == k { print $2 }' "$out/chart.txt"; }
	echo
	echo "Chart index (service/chart), $(v features) synthetic features ($(v items) points and segments) on 1 x 1 deg,"
	echo "10 km range, 60 deg sector, $(v hits_per_query) hits per query; peer: the brute-force scan of every item"
	printf '%-34s %10s\n' "" "us"
	printf '%-34s %10s\n' "query (grid, $(v grid_cells) cells)" "$(v query_us)"
	printf '%-34s %10s %7.1fx\n' "peer: scan of every item" "$(v scan_us)" "$(echo "$(v scan_us) $(v query_us)" | awk '{ print $1 / $2 }')"
	printf '%-34s %10s\n' "index build, ms" "$(v build_ms)"
	echo "load of US5WA22M (base + 4 updates, $(v cell_bytes) bytes, $(v cell_features) features): $(v load_ms) ms (median of 5)"
	echo "per frame (3 km, the camera's sector; $(v frame_dangers) dangers, $(v frame_lines) lines of $(v frame_line_points) points):"
	printf '%-34s %10s\n' "query + overlay input, us" "$(v frame_view_us)"
	printf '%-34s %10s\n' "compose of it, us" "$(v frame_compose_us)"
	printf '%-34s %10s\n' "frame, us" "$(v frame_us)"
	printf '%-34s %10s %7.1fx\n' "peer: frame with the scan, us" "$(v frame_scan_us)" "$(v frame_ratio)"
	echo "per frame on US5WA22M at its aids ($(v cell_frame_dangers) dangers, $(v cell_frame_line_points) line points):"
	printf '%-34s %10s\n' "frame, us" "$(v cell_frame_us)"
	printf '%-34s %10s\n' "peer: frame with the scan, us" "$(v cell_frame_scan_us)"
fi

if [ -x "$build/bin/bench_horizon" ]; then
	"$build/bin/bench_horizon" > "$out/horizon.txt"
	v() { awk -v k="$1" '$1 == k { print $2 }' "$out/horizon.txt"; }
	echo
	echo "Horizon (service/vision/horizon), one 1280x720 frame of the simulator (coast, ships, buoys), one core, median of 31"
	printf '%-44s %10s %8s\n' "" "ms" "found"
	printf '%-44s %10s %8s\n' "detectHorizon, whole frame" "$(v horizon_ms)" "$(v horizon_found)"
	printf '%-44s %10s %8s\n' "detectHorizon, prior band (0.5 deg sigma)" "$(v horizon_prior_ms)" "$(v horizon_prior_found)"
	printf '%-44s %10s %8s %7.1fx\n' "peer: grey + Canny + HoughLinesP, full frame" "$(v peer_canny_hough_ms)" "$(v peer_lines) lines" \
		"$(echo "$(v peer_canny_hough_ms) $(v horizon_ms)" | awk '{ print $1 / $2 }')"
	echo "(ratio: the peer's time / ours over the whole frame; the peer finds line segments, not yet a horizon)"
fi
