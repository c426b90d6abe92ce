# SPDX-License-Identifier: MIT
find_package(GTest REQUIRED)

# main() of every test executable: gtest_main's, but exit 77 when a test was
# skipped and none failed (GTEST_SKIP() exits 0 under gtest_main, and CTest
# counted the skip as a pass). An object library, so main() is always linked.
add_library(bb_gtest_main OBJECT unit/common/gtest_main_skip.cpp)
target_link_libraries(bb_gtest_main PUBLIC GTest::gtest PRIVATE bb_build_flags)

# bb_add_gtest(NAME SOURCES... LIBS... [LABELS...])
# One executable per test file; CTest runs it (under QEMU when cross-built,
# through CMAKE_CROSSCOMPILING_EMULATOR). Exit code 77 means skipped: at
# least one test called GTEST_SKIP() and none failed (bb_gtest_main).
function(bb_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest bb_gtest_main bb_build_flags)
  target_compile_definitions(${name} PRIVATE
    BB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    BB_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # Builds where code runs 10-50x slower (sanitizers, QEMU): long
  # statistical tests run a smaller sample there (the host build runs all).
  if(BB_SANITIZE OR CMAKE_CROSSCOMPILING)
    target_compile_definitions(${name} PRIVATE BB_TEST_SLOW_BUILD=1)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    LABELS "unit;${T_LABELS}")
  # Label "gl": renders with EGL/GLES. Mesa's llvmpipe JIT crashes under
  # qemu-aarch64-static (user-mode QEMU 7.2, LLVM 15), so the cross-built
  # suite does not run these; the box renders with its own GPU (V3D) and
  # the host suite runs them on llvmpipe.
  if("gl" IN_LIST T_LABELS AND CMAKE_CROSSCOMPILING)
    set_tests_properties(${name} PROPERTIES DISABLED TRUE)
  endif()
endfunction()

# Command for host-side scripts that must run a target binary: when
# cross-compiling the binary runs under the emulator.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  string(REPLACE ";" " " BB_EMULATOR_STR "${CMAKE_CROSSCOMPILING_EMULATOR}")
else()
  set(BB_EMULATOR_STR "")
endif()

# The Python venv of the independent peers (PyPI mcap), shared by every build
# tree of this checkout and by `make bench`.
set(BB_PYENV_DIR ${PROJECT_SOURCE_DIR}/build/pyenv CACHE PATH "Python venv for test peers")

add_subdirectory(unit)
add_subdirectory(replay)
