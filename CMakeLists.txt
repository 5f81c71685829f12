cmake_minimum_required(VERSION 3.16)
project(imucal VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "IMU calibration workbench: observability-planned hand calibration")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(IMUCAL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(IMUCAL_BUILD_TESTS "Build the QtTest suites and benchmarks" ON)
option(IMUCAL_BUILD_GUI "Build the widgets and the workbench (needs Qt Widgets and Qwt); OFF: core, files and command line only" ON)
set(IMUCAL_QT_MAJOR "" CACHE STRING
    "Force the Qt major version (5 or 6); empty: the major for which a Qwt is installed (without the GUI: Qt 6 if installed)")

include(ImucalQt)       # chooses the Qt major by where Qwt is, finds Qt and Qwt
include(ImucalCommon)   # imucal::common INTERFACE target with the shared flags
include(ImucalPch)      # precompiled headers of the third-party headers

# No version in find_package: Eigen 5's version file accepts only Eigen 5, and a range
# (3.3...<6) needs CMake 3.19.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(SQLite3 REQUIRED)  # ROS 2 bags (.db3, core/imucal/io/ros2_bag.h); Debian: libsqlite3-dev
# ROS 1 bags (.bag, core/imucal/io/ros1_bag.h), where rosbag_storage is installed (Debian:
# librosbag-dev); without it such a bag is refused. -DCMAKE_DISABLE_FIND_PACKAGE_RosbagStorage=ON
# builds without it where it is installed.
find_package(RosbagStorage)
if(RosbagStorage_FOUND)
  message(STATUS "imucal: ROS 1 bags read (rosbag_storage ${RosbagStorage_VERSION})")
else()
  message(STATUS "imucal: ROS 1 bags not read: rosbag_storage not found (Debian: install librosbag-dev)")
endif()
if(Eigen3_VERSION VERSION_LESS 3.3)
  message(FATAL_ERROR "imucal needs Eigen 3.3 or later, found ${Eigen3_VERSION} in ${Eigen3_DIR}")
endif()

add_subdirectory(core)
if(IMUCAL_BUILD_GUI)
  add_subdirectory(resources)
  add_subdirectory(translations)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(IMUCAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
