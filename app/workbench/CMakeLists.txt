# imucal-workbench: the guided calibration session (DESIGN.md sections 1, 10, 11).
#
# imucal_workbench_lib holds everything testable: the session state machine and its
# guidance, the data sources, the filter worker thread, the session folder and the
# main window. The executable adds main() and the headless run.
add_library(imucal_workbench_lib STATIC
  # session logic, no widgets
  workbench_types.h workbench_types.cpp
  session.h session.cpp
  filter_worker.h filter_worker.cpp
  # data sources
  data_source.h data_source.cpp
  sample_pacer.h sample_pacer.cpp
  simulated_source.h simulated_source.cpp
  replay_source.h replay_source.cpp
  log_line_parser.h log_line_parser.cpp
  serial_source.h serial_source.cpp
  # session folder
  log_stream_writer.h log_stream_writer.cpp
  session_folder.h session_folder.cpp
  session_controller.h session_controller.cpp
  session_report.h session_report.cpp
  calibration_export_files.h calibration_export_files.cpp
  headless_run.h headless_run.cpp
  # window
  language.h language.cpp
  result_table_model.h result_table_model.cpp
  verdict_banner.h verdict_banner.cpp
  results_pane.h results_pane.cpp
  source_panel.h source_panel.cpp
  guidance_panel.h guidance_panel.cpp
  problem_bar.h problem_bar.cpp
  findings.h findings.cpp
  findings_panel.h findings_panel.cpp
  noise_panel.h noise_panel.cpp
  plan_panel.h plan_panel.cpp
  main_window.h main_window.cpp
)
set_target_properties(imucal_workbench_lib PROPERTIES AUTOMOC ON)
target_include_directories(imucal_workbench_lib PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(imucal_workbench_lib
  PUBLIC imucal::widgets imucal::report imucal::translations Qt${QT_VERSION_MAJOR}::SerialPort
  PRIVATE imucal::common)
imucal_precompile_headers(imucal_workbench_lib QTWIDGETS)
add_library(imucal::workbench ALIAS imucal_workbench_lib)

add_executable(imucal-workbench main.cpp)
target_link_libraries(imucal-workbench PRIVATE imucal::workbench imucal::common)
