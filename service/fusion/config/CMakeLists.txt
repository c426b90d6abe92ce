# SPDX-License-Identifier: MIT
# bb_fusion_config: fusionParamsFromConfig(), the one place where the filter
# meets the YAML configuration, so that bb_fusion itself does not link
# bb_config. Link this where a Fusion is built from a Config.
add_library(bb_fusion_config STATIC fusion_params.cpp)
target_include_directories(bb_fusion_config PUBLIC include)
target_link_libraries(bb_fusion_config PUBLIC bb_fusion bb_config PRIVATE bb_build_flags)
set_target_properties(bb_fusion_config PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
