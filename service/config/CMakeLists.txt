# SPDX-License-Identifier: MIT
# bb_config: YAML configuration -> checked, typed, const structs. yaml-cpp is
# private: it never appears in the public headers (include/bb/config).

# config/default.yaml is compiled in (defaultConfigYaml()); editing it
# re-runs CMake.
set(BB_DEFAULT_YAML_FILE ${PROJECT_SOURCE_DIR}/config/default.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BB_DEFAULT_YAML_FILE})
file(READ ${BB_DEFAULT_YAML_FILE} BB_DEFAULT_YAML)
configure_file(default_yaml.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_yaml.cpp @ONLY)

add_library(bb_config STATIC
  binder.cpp
  binder_read.cpp
  binder_doc.cpp
  binder_emit.cpp
  bind_config.cpp
  bind_sensors.cpp
  bind_installation.cpp
  bind_outputs.cpp
  bind_fusion.cpp
  cross_checks.cpp
  loader.cpp
  check_config.cpp
  scalar.cpp
  yaml_documents.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_yaml.cpp)
target_include_directories(bb_config PUBLIC include)
# bb_core for the light-character parser (charted_aids[].light).
target_link_libraries(bb_config PRIVATE yaml-cpp bb_core bb_build_flags)
set_target_properties(bb_config PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
