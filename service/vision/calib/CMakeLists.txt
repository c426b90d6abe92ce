# SPDX-License-Identifier: MIT
# bb_vision_calib: camera calibration (docs/VISION.md "Calibration"):
# chessboard detection and cv::calibrateCamera with coverage rules, the
# mounting from ship points by solvePnP and a rotation mean, and the
# text-level edit of the installation YAML. Pure: the app reads the images,
# points and YAML files and writes the YAML.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
add_library(bb_vision_calib STATIC board_detect.cpp intrinsics.cpp extrinsics.cpp points_csv.cpp yaml_patch.cpp)
target_include_directories(bb_vision_calib PUBLIC include)
target_include_directories(bb_vision_calib SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bb_vision_calib PUBLIC Eigen3::Eigen ${OpenCV_LIBS} PRIVATE bb_build_flags)
set_target_properties(bb_vision_calib PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
