# SPDX-License-Identifier: MIT
# The bridgebox service, C++17. One library per module; only app/ may open
# files and devices, read clocks, start threads or read configuration files
# (and live/, the live sources that app's run and record share; chart/
# opens the S-57 cells app names, through GDAL, and nothing else).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(chart)
add_subdirectory(log)
add_subdirectory(render)
add_subdirectory(capture)
add_subdirectory(pose)
add_subdirectory(fusion)
add_subdirectory(vision/marks)
add_subdirectory(ingest)
add_subdirectory(live)
add_subdirectory(overlay)
add_subdirectory(route)
add_subdirectory(nav)
add_subdirectory(output)
add_subdirectory(pipeline)
add_subdirectory(sim)
add_subdirectory(vision/horizon)
add_subdirectory(vision/track)
add_subdirectory(eval)
add_subdirectory(vision/calib)
add_subdirectory(vision/stage)
add_subdirectory(app)
