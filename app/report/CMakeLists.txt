# imucal_report: the PDF report (DESIGN.md section 10), drawn with the widgets' cube and
# plot rendering, for the workbench's export and `imucal report`.
add_library(imucal_report STATIC
  report_input.h
  discrete_input.h discrete_input.cpp
  report_text.h report_text.cpp
  report_verdict.h report_verdict.cpp
  report_canvas.h report_canvas.cpp
  report_sections.h
  plot_labels.h plot_labels.cpp
  title_page.cpp
  plan_pages.cpp
  result_pages.cpp
  comparison_page.cpp
  noise_page.cpp
  notes_pages.cpp
  report_writer.h report_writer.cpp
)
# Headers as "report/report_writer.h".
target_include_directories(imucal_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(imucal_report
  PUBLIC imucal::widgets Qt${QT_VERSION_MAJOR}::Gui
  PRIVATE imucal::common)
imucal_precompile_headers(imucal_report QTWIDGETS)
add_library(imucal::report ALIAS imucal_report)
