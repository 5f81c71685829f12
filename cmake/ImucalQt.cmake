# Chooses the Qt major version and finds Qt and Qwt (DESIGN.md section 2).
#
# Qt 6 is used where a Qwt built for Qt 6 (>= 6.2) is installed, Qt 5.15 + Qwt 6.1
# otherwise; IMUCAL_QT_MAJOR forces one. find_package(QT NAMES Qt6 Qt5) alone would pick
# Qt 6 on Debian 12, where only a Qt 5 Qwt exists, so Qwt decides.
#
# Sets IMUCAL_QT_MAJOR_EFFECTIVE and QT_VERSION_MAJOR; defines Qwt::Qwt.

set(_imucal_qt_components Core Gui Widgets Test)

if(IMUCAL_QT_MAJOR)
  set(IMUCAL_QT_MAJOR_EFFECTIVE ${IMUCAL_QT_MAJOR})
else()
  set(Qwt_QT_MAJOR 6)
  find_package(Qwt 6.2 QUIET)
  find_package(Qt6 QUIET COMPONENTS Core)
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
if(QT_VERSION_MAJOR EQUAL 5)
  find_package(Qt5 5.15 REQUIRED COMPONENTS ${_imucal_qt_components})
  set(Qwt_QT_MAJOR 5)
  find_package(Qwt 6.1 REQUIRED)
else()
  find_package(Qt6 6.2 REQUIRED COMPONENTS ${_imucal_qt_components})
  set(Qwt_QT_MAJOR 6)
  find_package(Qwt 6.2 REQUIRED)
endif()
message(STATUS "imucal: Qt ${QT_VERSION_MAJOR} (${Qt${QT_VERSION_MAJOR}Core_VERSION}), Qwt ${Qwt_VERSION}")
unset(_imucal_qt_components)
