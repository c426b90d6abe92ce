# SPDX-License-Identifier: MIT
# bb_gtest_main's exit codes, through gtest_main_probe:
#   -DPROBE=path -DEMULATOR="qemu... "|""
# all pass -> 0; a skip (a test's, or the global environment's) and no
# failure -> 77 with each skip and its reason on stderr; a failure -> 1
# whatever skipped.
separate_arguments(emu UNIX_COMMAND "${EMULATOR}")

function(run env filter want_rc)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env} ${emu} ${PROBE} --gtest_filter=${filter}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc STREQUAL want_rc)
    message(FATAL_ERROR "--gtest_filter=${filter}: exit ${rc}, expected ${want_rc}\n${out}\n${err}")
  endif()
  foreach(line IN LISTS ARGN)
    string(FIND "${err}" "${line}" at)
    if(at LESS 0)
      message(FATAL_ERROR "--gtest_filter=${filter}: stderr lacks \"${line}\":\n${err}")
    endif()
  endforeach()
  set(err "${err}" PARENT_SCOPE)
endfunction()

run("BB_PROBE=-" "Probe.Passes" 0)
string(FIND "${err}" "SKIPPED" at)
if(at GREATER_EQUAL 0)
  message(FATAL_ERROR "a run without skips listed skips:\n${err}")
endif()
run("BB_PROBE=-" "Probe.Passes:Probe.Skips" 77
  "1 of 2 tests skipped"
  "SKIPPED Probe.Skips: the probe's reason")
run("BB_PROBE_SKIP_ALL=1" "Probe.Passes:Probe.Skips" 77
  "all 2 tests skipped"
  "SKIPPED every test: the environment's reason")
run("BB_PROBE=-" "Probe.*" 1)
