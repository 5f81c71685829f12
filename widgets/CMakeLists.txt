# imucal_widgets: reusable Qt widgets over imucal_core (DESIGN.md section 10): the spec
# panel, cube view, Qwt convergence plots and the plan and comparison tables. Each takes
# data in and emits what the user asked for; none knows the app.
add_library(imucal_widgets STATIC)
include(spec_panel_and_tables.cmake)
include(cube_and_plots.cmake)
set_target_properties(imucal_widgets PROPERTIES AUTOMOC ON)
target_include_directories(imucal_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imucal_widgets
  PUBLIC imucal::io Qt${QT_VERSION_MAJOR}::Widgets Qwt::Qwt
  PRIVATE imucal::common)
add_library(imucal::widgets ALIAS imucal_widgets)
