# SPDX-License-Identifier: MIT
# Replay tests: the bridgebox CLI on committed recordings, stdout compared
# with committed goldens. When cross-compiled these run the aarch64 binary
# under QEMU: the "aarch64 replay tests" of `make test`.
set(BB_GOLDEN_DIR ${PROJECT_SOURCE_DIR}/tests/replay/golden)
set(BB_REC_DIR ${PROJECT_SOURCE_DIR}/tests/data/recordings)

# bb_add_golden(NAME ARGS "a|b|{INPUT}" INPUT file [TRUNCATE n] [EXPECT_RC rc])
function(bb_add_golden name)
  cmake_parse_arguments(G "" "ARGS;INPUT;TRUNCATE;EXPECT_RC;STDERR_MATCH" "" ${ARGN})
  if(NOT G_EXPECT_RC)
    set(G_EXPECT_RC 0)
  endif()
  set(tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/${name})
  file(MAKE_DIRECTORY ${tmp})
  set(defs -DPROGRAM=$<TARGET_FILE:bridgebox> "-DEMULATOR=${BB_EMULATOR_STR}"
    "-DARGS=${G_ARGS}" -DINPUT=${G_INPUT} "-DTRUNCATE=${G_TRUNCATE}"
    -DGOLDEN=${BB_GOLDEN_DIR}/${name}.txt -DWORKDIR=${PROJECT_SOURCE_DIR}
    -DTMPDIR=${tmp} -DEXPECT_RC=${G_EXPECT_RC} "-DSTDERR_MATCH=${G_STDERR_MATCH}")
  add_test(NAME replay_${name}
    COMMAND ${CMAKE_COMMAND} ${defs} -DUPDATE=OFF -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake)
  set_tests_properties(replay_${name} PROPERTIES LABELS "replay" TIMEOUT 300)
  add_custom_command(TARGET update-golden POST_BUILD
    COMMAND ${CMAKE_COMMAND} ${defs} -DUPDATE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/run_golden.cmake
    VERBATIM)
endfunction()

add_custom_target(update-golden DEPENDS bridgebox
  COMMENT "Rewriting golden files: review `git diff tests/replay/golden` before committing")
if(TARGET update-golden-nmea)
  add_dependencies(update-golden update-golden-nmea)
endif()
if(TARGET update-golden-trace)
  add_dependencies(update-golden update-golden-trace)
endif()

set(demo ${BB_REC_DIR}/demo-file-sources.mcap)
bb_add_golden(info_demo ARGS "info|{INPUT}" INPUT ${demo})
bb_add_golden(replay_demo ARGS "replay|{INPUT}" INPUT ${demo})
# A power cut: the same recording cut in the middle of its data section;
# read up to the cut, the loss said, exit 1 (a damaged file).
bb_add_golden(info_demo_cut ARGS "info|{INPUT}" INPUT ${demo} TRUNCATE 9000 EXPECT_RC 1)
bb_add_golden(replay_demo_cut ARGS "replay|{INPUT}" INPUT ${demo} TRUNCATE 9000 EXPECT_RC 1)
# A planned route changes nothing of the summary (it is drawn, not
# counted); a bad --route file is an error, exit 2.
bb_add_golden(replay_demo_route ARGS "replay|--route|config/routes/sample-voyage.rtz|{INPUT}" INPUT ${demo})
bb_add_golden(replay_bad_route ARGS "replay|--route|tests/data/routes/bad-errors.rtz|{INPUT}" INPUT ${demo} EXPECT_RC 2
  STDERR_MATCH "bridgebox replay: tests/data/routes/bad-errors.rtz:10: waypoint.id=2..position.lat: 97.5 is out of range")
# Not a recording at all: a clear error and exit 2.
bb_add_golden(replay_not_mcap ARGS "replay|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/nmea-gpsd/COPYING EXPECT_RC 2
  STDERR_MATCH "tests/data/nmea-gpsd/COPYING: not an MCAP file")
# Bad scenarios: every error with file, line, column and key; exit 2.
bb_add_golden(check_scenario_bad_keys ARGS "check-scenario|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/scenarios/bad-keys.yaml EXPECT_RC 2
  STDERR_MATCH "bad-keys.yaml:10:41: own_ship.route.0..speed_kn: -4 is out of range 0 .. 40 kn.*bad-keys.yaml:13:21: cameras.0..image_size_px.0.: 0 is out of range")
bb_add_golden(check_scenario_far_buoy ARGS "check-scenario|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/scenarios/bad-buoy-far.yaml EXPECT_RC 2
  STDERR_MATCH "bad-buoy-far.yaml:11:5: aids.0.: is [0-9]+ km from the world origin")
bb_add_golden(check_scenario_sample ARGS "check-scenario|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/config/scenarios/sample-voyage.yaml)
# A scenario built from a real ENC cell and an RTZ route (docs/SIMULATOR.md).
bb_add_golden(check_scenario_commencement ARGS "check-scenario|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/config/scenarios/commencement-bay.yaml)
bb_add_golden(check_scenario_bad_chart ARGS "check-scenario|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/scenarios/bad-chart.yaml EXPECT_RC 2
  STDERR_MATCH "bad-chart.yaml:10:18: own_ship.route_from_id: .*commencement-bay-inbound.rtz has no waypoint 9 with a leg after it.*bad-chart.yaml:12:9: chart.path: .*US5XX00M.000")
# The decoders on real receiver logs, as JSON Lines (docs/NMEA.md, docs/AIS.md).
bb_add_golden(nmea_decode_skytraq ARGS "nmea-decode|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/nmea-gpsd/skytraq-PX1172RH_DS.log
  STDERR_MATCH "195 sentences accepted, 141 decoded")
bb_add_golden(ais_decode_feed ARGS "ais-decode|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/nmea-gpsd/ais-nmea.log)
# Every message type, receiver metadata after "*hh" (stripped and counted),
# the IMO 289 / inland applications, and the line reader's rejections by
# reason (tag blocks, long lines, CR LF, checksums, orphans, lengths).
bb_add_golden(ais_decode_typeexamples ARGS "ais-decode|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/ais/typeexamples.nmea
  STDERR_MATCH "26 decoded .*26 receiver metadata suffixes removed")
bb_add_golden(ais_decode_handmade ARGS "ais-decode|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/ais/handmade-apps.nmea
  STDERR_MATCH "13 messages, 13 decoded")
bb_add_golden(ais_decode_gpsd_sample ARGS "ais-decode|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/ais/gpsd-sample.aivdm
  STDERR_MATCH "105 messages, 104 decoded")
bb_add_golden(ais_decode_reader_cases ARGS "ais-decode|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/ais/reader-cases.nmea
  STDERR_MATCH "line 2: bad tag block.*line 3: line too long.*line 6: bad checksum.*line 9: bad payload character.*line 10: orphan fragment.*line 11: bad field.*line 12: message type not defined.*line 13: too short for its type.*14 lines, 8 AIS sentences, 7 messages, 4 decoded \\(type 1: 4\\).*1 tag blocks, 1 receiver metadata suffixes removed, 1 not AIS, 1 empty.*1 bad sentence \\(1 bad checksum\\), 1 bad payload character, 0 bad fill bits, 1 bad tag block, 1 line too long.*1 orphan fragments; not decoded: 1 undefined type, 1 too short, 1 bad field")
# `bridgebox probe` on a machine without sensors (CI, this one) lists what
# it looked for and exits 0; its output depends on the machine, so it is
# checked for its sections, not against a golden. A broken config is exit 2.
add_test(NAME probe_without_hardware
  COMMAND sh -c "${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox> probe > probe.out && grep -q '^IMU (I2C)' probe.out && grep -q '^GPIO' probe.out && grep -q '^Cameras (V4L2)' probe.out && grep -q '^Cameras (libcamera)' probe.out"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(probe_without_hardware PROPERTIES LABELS "replay" TIMEOUT 120)
bb_add_golden(probe_bad_config ARGS "probe|--config|{INPUT}"
  INPUT ${PROJECT_SOURCE_DIR}/tests/data/config/bad-unknown-key.yaml EXPECT_RC 2
  STDERR_MATCH "bad-unknown-key.yaml:11:1: frobnicate: unknown key")
# bridgebox run: SIGHUP with a bad and a good file, SIGTERM (no GL: display none).
add_test(NAME run_signals
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_signals.sh "${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox>"
    ${CMAKE_CURRENT_BINARY_DIR}/tmp/run_signals)
set_tests_properties(run_signals PROPERTIES LABELS "replay" TIMEOUT 120 PASS_REGULAR_EXPRESSION "^ok")
# bridgebox run on file sources with the overlay offscreen and a video out.
add_test(NAME run_file_sources
  COMMAND sh -c "$<TARGET_FILE:bridgebox> run --config ${PROJECT_SOURCE_DIR}/config/examples/demo-file-sources.yaml --duration 3 --display offscreen --out run_out > run.out && grep -q 'pictures' run.out && test -s run_out/run.mp4 && test -s run_out/run-000s.png"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
set_tests_properties(run_file_sources PROPERTIES LABELS "replay;gl" TIMEOUT 120)
if(CMAKE_CROSSCOMPILING)
  set_tests_properties(run_file_sources PROPERTIES DISABLED TRUE)
endif()
add_test(NAME run_records
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_records.sh "${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox>"
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/run_records)
set_tests_properties(run_records PROPERTIES LABELS "replay" TIMEOUT 120 PASS_REGULAR_EXPRESSION "^ok")
# Damaged recordings (docs/RECORDING.md, "Damage"): cuts at 20 points, flipped
# bytes, corrupt chunk lengths with and without the summary, a corrupt
# footer, and the file a kill -9 of `run` leaves, through info, replay and
# replay --report: what is readable is read, the loss is said, exit 1.
# Under QEMU every command is about 20x slower: 6 cuts instead of 20 there;
# under ASan about 4x: 10 (every kind of damage still in each build).
if(CMAKE_CROSSCOMPILING)
  set(BB_DAMAGE_CUTS 6)
elseif(BB_SANITIZE)
  set(BB_DAMAGE_CUTS 10)
else()
  set(BB_DAMAGE_CUTS 20)
endif()
add_test(NAME replay_damaged_recordings
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/damage_check.py "${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox>"
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/damage ${BB_DAMAGE_CUTS})
# COST: the longest tests start first, so that the other core is not idle
# at the end of a ctest -j run (a fresh tree has no CTestCostData yet).
set_tests_properties(replay_damaged_recordings PROPERTIES LABELS "replay" TIMEOUT 900 PASS_REGULAR_EXPRESSION "^ok"
  COST 1000)
# A replay is by construction what the box did: run's poses = replay's poses, bit for bit.
add_test(NAME run_replay_identity
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_replay_identity.sh "${BB_EMULATOR_STR} $<TARGET_FILE:bridgebox>"
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/identity 0)
set_tests_properties(run_replay_identity PROPERTIES LABELS "replay" TIMEOUT 600 PASS_REGULAR_EXPRESSION "^ok")
add_test(NAME run_replay_out_identity
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_replay_identity.sh "$<TARGET_FILE:bridgebox>"
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/identity-out 1)
set_tests_properties(run_replay_out_identity PROPERTIES LABELS "replay;gl" TIMEOUT 180 PASS_REGULAR_EXPRESSION "^ok")
if(CMAKE_CROSSCOMPILING)
  set_tests_properties(run_replay_out_identity PROPERTIES DISABLED TRUE)
endif()
# Under the sanitizers: GCC 12's LeakSanitizer reads the main thread's
# dynamic TLS (Mesa, FFmpeg and their dlopen'ed modules: 40 blocks) and on
# some builds of this tree meets a slot whose range is garbage
# ("DTLS 40 at 0x3223-0x1800004325"): its tracer crashes with SIGSEGV at
# exit after the test has passed (LSAN_OPTIONS=verbosity=1 shows it;
# use_tls=0 instead reports 13 "leaks" inside glibc's dl-open, GDAL, glib
# and libsrt). Address and undefined-behaviour checks stay on; the leak
# check of the GL path is off for this one test.
if(BB_SANITIZE)
  set_tests_properties(run_replay_out_identity PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
# Routes (docs/ROUTE.md): our Commencement Bay route as RTZ and as GPX, the
# public RTZ sample with its Atlantic great circle; a bad file is every
# fault with file, line and element, exit 2.
set(BB_ROUTE_DIR ${PROJECT_SOURCE_DIR}/tests/data/routes)
bb_add_golden(route_info_commencement_rtz ARGS "route-info|{INPUT}" INPUT ${BB_ROUTE_DIR}/commencement-bay-inbound.rtz)
bb_add_golden(route_info_commencement_gpx ARGS "route-info|{INPUT}" INPUT ${BB_ROUTE_DIR}/commencement-bay-inbound.gpx)
bb_add_golden(route_info_defaultwaypoint ARGS "route-info|{INPUT}" INPUT ${BB_ROUTE_DIR}/andynibbs-rtz-defaultwaypoint.rtz)
bb_add_golden(route_info_bad ARGS "route-info|{INPUT}" INPUT ${BB_ROUTE_DIR}/bad-errors.rtz EXPECT_RC 2
  STDERR_MATCH "bad-errors.rtz:10: waypoint.id=2..position.lat: 97.5 is out of range -90 .. 90 deg.*bad-errors.rtz:12: waypoint.id=2..id: duplicate id")
bb_add_golden(route_info_billion_laughs ARGS "route-info|{INPUT}" INPUT ${BB_ROUTE_DIR}/billion-laughs.rtz EXPECT_RC 2
  STDERR_MATCH "billion-laughs.rtz:4: a document type declaration")
# The route a configuration names is checked with it, relative to its directory.
bb_add_golden(check_config_route_good ARGS "check-config|{INPUT}" INPUT ${BB_ROUTE_DIR}/config-route-good.yaml)
bb_add_golden(check_config_route_bad ARGS "check-config|{INPUT}" INPUT ${BB_ROUTE_DIR}/config-route-bad.yaml EXPECT_RC 2
  STDERR_MATCH "tests/data/routes/bad-errors.rtz:7: waypoint.id=1..position.lat: missing")
# A bad route stops a command that loads the configuration, as a bad key does.
bb_add_golden(probe_bad_route ARGS "probe|--config|{INPUT}" INPUT ${BB_ROUTE_DIR}/config-route-bad.yaml EXPECT_RC 2
  STDERR_MATCH "tests/data/routes/bad-errors.rtz:19: waypoint.id=5..radius: .1e999. is out of range 0 .. 5 NM")
# The charts a configuration names are loaded with it (issue 13): their aids
# join the configured ones, which win by name or position; a missing cell
# stops the check (and a start) naming the file.
bb_add_golden(check_config_charts_good ARGS "check-config|{INPUT}" INPUT ${PROJECT_SOURCE_DIR}/tests/data/enc/config-charts-good.yaml)
bb_add_golden(check_config_charts_bad ARGS "check-config|{INPUT}" INPUT ${PROJECT_SOURCE_DIR}/tests/data/enc/config-charts-bad.yaml EXPECT_RC 2
  STDERR_MATCH "tests/data/enc/US5WA22M/US5WA99X.000: cannot read: No such file or directory")
