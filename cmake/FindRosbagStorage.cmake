# FindRosbagStorage
# -----------------
# Finds ROS 1's rosbag_storage (the .bag container: rosbag::Bag, rosbag::View) and
# defines the imported target RosbagStorage::RosbagStorage.
#
# Output: RosbagStorage_FOUND, RosbagStorage_VERSION, target RosbagStorage::RosbagStorage.
#
# Debian 12: librosbag-dev (1.15.15). Its catkin config (cmake/rosbag_storage/) finds
# pluginlib through ament, which needs ROS 2's Python packages, and its pkg-config file
# requires a pluginlib.pc that does not exist; so this module finds the files itself.
# bag.h includes pluginlib/class_loader.hpp, which Debian ships from ROS 2 with its
# headers in include/<package>/<package>/: those of class_loader, rcpputils, rcutils
# and ament_index_cpp come with it.

find_path(RosbagStorage_INCLUDE_DIR NAMES rosbag/bag.h)
find_library(RosbagStorage_LIBRARY NAMES rosbag_storage)

set(_rosbag_header_dirs)
set(_rosbag_required)
foreach(header pluginlib/class_loader.hpp class_loader/class_loader.hpp rcpputils/shared_library.hpp
               rcutils/logging_macros.h ament_index_cpp/get_package_prefix.hpp ros/time.h)
  string(REGEX REPLACE "/.*" "" package "${header}")
  find_path(RosbagStorage_${package}_INCLUDE_DIR NAMES ${header} PATH_SUFFIXES ${package})
  list(APPEND _rosbag_header_dirs ${RosbagStorage_${package}_INCLUDE_DIR})
  list(APPEND _rosbag_required RosbagStorage_${package}_INCLUDE_DIR)
  mark_as_advanced(RosbagStorage_${package}_INCLUDE_DIR)
endforeach()
# What rosbag::Bag's templates (reading and writing messages) call.
set(_rosbag_libraries)
foreach(library roscpp_serialization rostime cpp_common console_bridge)
  find_library(RosbagStorage_${library}_LIBRARY NAMES ${library})
  list(APPEND _rosbag_libraries ${RosbagStorage_${library}_LIBRARY})
  list(APPEND _rosbag_required RosbagStorage_${library}_LIBRARY)
  mark_as_advanced(RosbagStorage_${library}_LIBRARY)
endforeach()

if(RosbagStorage_LIBRARY)
  get_filename_component(_rosbag_lib_dir "${RosbagStorage_LIBRARY}" DIRECTORY)
  set(_rosbag_version_file "${_rosbag_lib_dir}/cmake/rosbag_storage/rosbag_storageConfig-version.cmake")
  if(EXISTS "${_rosbag_version_file}")
    file(STRINGS "${_rosbag_version_file}" _rosbag_version_line REGEX "set\\(PACKAGE_VERSION \"")
    string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" RosbagStorage_VERSION "${_rosbag_version_line}")
  endif()
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(RosbagStorage
  REQUIRED_VARS RosbagStorage_LIBRARY RosbagStorage_INCLUDE_DIR ${_rosbag_required}
  VERSION_VAR RosbagStorage_VERSION)

if(RosbagStorage_FOUND AND NOT TARGET RosbagStorage::RosbagStorage)
  add_library(RosbagStorage::RosbagStorage UNKNOWN IMPORTED)
  list(REMOVE_DUPLICATES _rosbag_header_dirs)
  set_target_properties(RosbagStorage::RosbagStorage PROPERTIES
    IMPORTED_LOCATION "${RosbagStorage_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${RosbagStorage_INCLUDE_DIR};${_rosbag_header_dirs}"
    INTERFACE_LINK_LIBRARIES "${_rosbag_libraries}")
endif()
mark_as_advanced(RosbagStorage_INCLUDE_DIR RosbagStorage_LIBRARY)
unset(_rosbag_header_dirs)
unset(_rosbag_required)
unset(_rosbag_libraries)
