# FindQwt
# -------
# Finds Qwt built for one Qt major version and defines the imported target Qwt::Qwt.
#
# Input:  Qwt_QT_MAJOR   5 or 6 (default 5): the Qt major the Qwt library must be built for.
# Output: Qwt_FOUND, Qwt_VERSION, Qwt_INCLUDE_DIR, Qwt_LIBRARY, target Qwt::Qwt.
#
# Debian 12: headers /usr/include/qwt, /usr/lib/libqwt-qt5.so, pkg-config Qt5Qwt6.
# Fedora / Homebrew / vcpkg with Qt 6: qwt-qt6, or plain qwt (Qwt >= 6.2).

if(NOT Qwt_QT_MAJOR)
  set(Qwt_QT_MAJOR 5)
endif()

find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(PC_Qwt QUIET Qt${Qwt_QT_MAJOR}Qwt6)
endif()

set(_qwt_names qwt-qt${Qwt_QT_MAJOR} qwt${Qwt_QT_MAJOR}-qt${Qwt_QT_MAJOR})
if(Qwt_QT_MAJOR EQUAL 6)
  # A plain "qwt" is the Qt 6 build where the distribution ships only one (Qwt >= 6.2).
  list(APPEND _qwt_names qwt)
endif()

find_path(Qwt_INCLUDE_DIR NAMES qwt_global.h
  HINTS ${PC_Qwt_INCLUDE_DIRS}
  PATH_SUFFIXES qwt qwt-qt${Qwt_QT_MAJOR} qwt6-qt${Qwt_QT_MAJOR} qwt6 include/qwt)
find_library(Qwt_LIBRARY NAMES ${_qwt_names} HINTS ${PC_Qwt_LIBRARY_DIRS})

if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_version_line
       REGEX "^#define[ \t]+QWT_VERSION_STR[ \t]+\"[0-9.]+\"")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Qwt_VERSION "${_qwt_version_line}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt
  REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR
  VERSION_VAR Qwt_VERSION)

if(Qwt_FOUND)
  # Set the properties even when the target exists: a probe for the Qt 6 Qwt that was
  # then turned down (no Qt 6) may have made it, pointing at the other library.
  if(NOT TARGET Qwt::Qwt)
    add_library(Qwt::Qwt UNKNOWN IMPORTED)
  endif()
  set_target_properties(Qwt::Qwt PROPERTIES
    IMPORTED_LOCATION "${Qwt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "QWT_DLL")
endif()
mark_as_advanced(Qwt_INCLUDE_DIR Qwt_LIBRARY)
unset(_qwt_names)
