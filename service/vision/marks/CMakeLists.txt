# SPDX-License-Identifier: MIT
# bb_vision_marks: buoys and beacons in the camera image (docs/VISION.md,
# "Marks"): detection, association to charted marks, the template tracker.
# Pure: images in, detections and tracks out; no I/O, no clock.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(bb_vision_marks STATIC detect_marks.cpp associate.cpp template_tracker.cpp)
target_include_directories(bb_vision_marks PUBLIC include)
target_include_directories(bb_vision_marks SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bb_vision_marks PUBLIC ${OpenCV_LIBS} PRIVATE bb_build_flags)
set_target_properties(bb_vision_marks PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
