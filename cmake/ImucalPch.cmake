# Precompiled headers (target_precompile_headers): the third-party headers that nearly
# every file includes (Eigen, Qt, QtTest, Qwt), parsed once instead of once per file.
# CPU time (user + system) of one file with and without here: test_calibration_filter
# 6.2 s against 9.9 s, test_step_list 2.4 against 3.9, greedy_search 1.8 against 3.1,
# spec_panel 5.1 against 6.6.
# Only headers from outside the project, so that a change in the project rebuilds no
# more than it did. Targets of one kind share one header (REUSE_FROM its first target):
# GCC takes a precompiled header only where the macros that its headers test are the
# same, so a kind is a set of Qt modules (QtTest's headers test QT_GUI_LIB and
# QT_WIDGETS_LIB), and the tests go without Qt 6's per-folder QT_TESTCASE_BUILDDIR and
# QT_TESTCASE_SOURCEDIR (QFINDTESTDATA's; no test uses it).
#
# -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON builds without them; a missing #include, which a
# precompiled header hides, then shows (the fuzz build in .ci/run does so).

set(IMUCAL_PCH_CORE
  <algorithm> <array> <cmath> <cstddef> <cstdint> <functional> <limits> <map> <memory>
  <optional> <string> <string_view> <utility> <vector>
  <Eigen/Dense>)
set(IMUCAL_PCH_QTCORE ${IMUCAL_PCH_CORE} <QtCore>)
set(IMUCAL_PCH_QTWIDGETS ${IMUCAL_PCH_QTCORE} <QtWidgets> <qwt_plot.h> <qwt_plot_curve.h> <qwt_text.h>)

# imucal_precompile_headers(TARGET KIND): TARGET's files get the precompiled header of
# KIND (CORE, QTCORE, QTWIDGETS; TEST_QTCORE, TEST_QTWIDGETS: the same with QtTest).
# A library makes its kind's header; the tests' headers are made by a target of their
# own (an empty file with the usage requirements of TARGET), so that no test waits for
# another to be linked.
function(imucal_precompile_headers target kind)
  get_property(donor GLOBAL PROPERTY IMUCAL_PCH_${kind})
  if(NOT donor)
    string(REGEX REPLACE "^TEST_" "" modules ${kind})
    set(headers ${IMUCAL_PCH_${modules}})
    set(donor ${target})
    if(kind MATCHES "^TEST_")
      list(APPEND headers <QtTest>)
      string(TOLOWER "imucal_pch_${kind}" donor)
      file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${donor}.cpp "// the precompiled header of the tests\n")
      add_library(${donor} OBJECT ${CMAKE_CURRENT_BINARY_DIR}/${donor}.cpp)
      target_link_libraries(${donor} PRIVATE $<TARGET_PROPERTY:${target},LINK_LIBRARIES>)
      set_target_properties(${donor} PROPERTIES QT_SKIP_DEFAULT_TESTCASE_DIRS ON)
    endif()
    target_precompile_headers(${donor} PRIVATE ${headers})
    set_property(GLOBAL PROPERTY IMUCAL_PCH_${kind} ${donor})
    if(donor STREQUAL target)
      return()
    endif()
  endif()
  target_precompile_headers(${target} REUSE_FROM ${donor})
endfunction()
