# Benchmarks: built with the project, run by hand (machines are shared and noisy, so
# each compares two things in one run and prints the ratio; see README).
add_executable(bench_simulate bench_simulate.cpp)
target_link_libraries(bench_simulate PRIVATE imucal::io imucal::common)

add_executable(bench_filter bench_filter.cpp)
target_link_libraries(bench_filter PRIVATE imucal::io imucal::common)
target_compile_definitions(bench_filter PRIVATE IMUCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 IMUCAL_CLI="$<TARGET_FILE:imucal>")
add_dependencies(bench_filter imucal)  # it times the command line too

add_executable(bench_planner bench_planner.cpp)
target_link_libraries(bench_planner PRIVATE imucal::core imucal::common)

if(IMUCAL_BUILD_GUI)
  # 21 live curves at 400 Hz with 10 Hz replots, and the cube's paint time (offscreen).
  add_executable(bench_widgets bench_widgets.cpp)
  target_link_libraries(bench_widgets PRIVATE imucal::widgets imucal::common)

  # The default session's PDF report: size and write time beside a filter pass.
  add_executable(bench_report bench_report.cpp)
  target_link_libraries(bench_report PRIVATE imucal::report imucal::common)
endif()

# The Allan deviation of an hour at 400 Hz beside reading its log.
add_executable(bench_noise bench_noise.cpp)
target_link_libraries(bench_noise PRIVATE imucal::io imucal::common)
