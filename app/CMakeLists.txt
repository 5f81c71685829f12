# The imucal command line (DESIGN.md section 9).
add_executable(imucal
  cli/main.cpp
  cli/cli_support.cpp
  cli/simulate_command.cpp
  cli/inspect_command.cpp
  cli/calibrate_command.cpp
  cli/plan_command.cpp
  cli/analyze_command.cpp
  cli/term_table.cpp
  cli/sixpos_command.cpp
  cli/multipos_command.cpp
  cli/compare_command.cpp
  cli/apply_command.cpp
  cli/export_command.cpp
  cli/noise_command.cpp
)
target_include_directories(imucal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(imucal PRIVATE IMUCAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(imucal PRIVATE imucal::io Qt${QT_VERSION_MAJOR}::Core imucal::common)
imucal_precompile_headers(imucal QTCORE)

if(IMUCAL_BUILD_GUI)
  add_subdirectory(report)
  # `imucal report` paints with the report library.
  target_sources(imucal PRIVATE cli/report_command.cpp)
  target_compile_definitions(imucal PRIVATE IMUCAL_WITH_REPORT)
  target_link_libraries(imucal PRIVATE imucal::report)
  add_subdirectory(workbench)
endif()
