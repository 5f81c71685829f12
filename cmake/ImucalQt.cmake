# Chooses the Qt major version and finds Qt and Qwt (DESIGN.md section 2).
#
# Qt 6 is used where a Qwt built for Qt 6 (>= 6.2) is installed, Qt 5.15 + Qwt 6.1
# otherwise; IMUCAL_QT_MAJOR forces one. find_package(QT NAMES Qt6 Qt5) alone would pick
# Qt 6 on Debian 12, where only a Qt 5 Qwt exists, so Qwt decides.
#
# Sets IMUCAL_QT_MAJOR_EFFECTIVE and QT_VERSION_MAJOR; defines Qwt::Qwt. Without the
# GUI (IMUCAL_BUILD_GUI=OFF) only Qt Core and Test are needed, and no Qwt: Qt 6 (>= 6.2)
# is then used wherever it is installed.

set(_imucal_qt_components Core Test)
if(IMUCAL_BUILD_GUI)
  list(APPEND _imucal_qt_components Gui Widgets SerialPort LinguistTools)
endif()

# The probes below load Qt 6's CMake files only where Qt 6 is then chosen (or, without the
# GUI, where Qt 6 Core is there but not Test): loading them sets QT_DEFAULT_MAJOR_VERSION
# to 6 and points the versionless Qt:: targets at Qt 6. The project links the versioned
# Qt${QT_VERSION_MAJOR}:: targets only, and QT_DEFAULT_MAJOR_VERSION is set to the chosen
# major below, so that versionless commands (qt_add_resources, ...) use the chosen Qt.
if(IMUCAL_QT_MAJOR)
  set(IMUCAL_QT_MAJOR_EFFECTIVE ${IMUCAL_QT_MAJOR})
elseif(NOT IMUCAL_BUILD_GUI)
  find_package(Qt6 6.2 QUIET COMPONENTS Core Test)
  if(Qt6_FOUND)
    set(IMUCAL_QT_MAJOR_EFFECTIVE 6)
  else()
    set(IMUCAL_QT_MAJOR_EFFECTIVE 5)
  endif()
else()
  set(Qwt_QT_MAJOR 6)
  find_package(Qwt 6.2 QUIET)
  if(Qwt_FOUND)
    find_package(Qt6 6.2 QUIET COMPONENTS Core)
  endif()
  if(Qwt_FOUND AND Qt6_FOUND)
    set(IMUCAL_QT_MAJOR_EFFECTIVE 6)
  else()
    set(IMUCAL_QT_MAJOR_EFFECTIVE 5)
    unset(Qwt_FOUND)
    unset(Qwt_LIBRARY CACHE)
    unset(Qwt_INCLUDE_DIR CACHE)
  endif()
endif()

if(NOT IMUCAL_QT_MAJOR_EFFECTIVE MATCHES "^[56]$")
  message(FATAL_ERROR "IMUCAL_QT_MAJOR must be 5 or 6, not '${IMUCAL_QT_MAJOR_EFFECTIVE}'")
endif()

set(QT_VERSION_MAJOR ${IMUCAL_QT_MAJOR_EFFECTIVE})
set(QT_DEFAULT_MAJOR_VERSION ${IMUCAL_QT_MAJOR_EFFECTIVE})
if(QT_VERSION_MAJOR EQUAL 5)
  find_package(Qt5 5.15 REQUIRED COMPONENTS ${_imucal_qt_components})
  set(_imucal_qwt_minimum 6.1)
else()
  find_package(Qt6 6.2 REQUIRED COMPONENTS ${_imucal_qt_components})
  set(_imucal_qwt_minimum 6.2)
endif()
if(IMUCAL_BUILD_GUI)
  set(Qwt_QT_MAJOR ${QT_VERSION_MAJOR})
  find_package(Qwt ${_imucal_qwt_minimum} REQUIRED)
  message(STATUS "imucal: Qt ${QT_VERSION_MAJOR} (${Qt${QT_VERSION_MAJOR}Core_VERSION}), Qwt ${Qwt_VERSION}")
else()
  message(STATUS "imucal: Qt ${QT_VERSION_MAJOR} (${Qt${QT_VERSION_MAJOR}Core_VERSION}), no GUI")
endif()
unset(_imucal_qwt_minimum)
unset(_imucal_qt_components)
