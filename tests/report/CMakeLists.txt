# Tests of the PDF report. test_report_writer writes one from memory, as the workbench
# does; test_report_cli writes a report of a simulated session with
# `imucal report`, reads it back with poppler (pdftotext, pdfinfo, pdfimages) and
# renders its pages to report-pages/ in this build folder (pdftoppm), for people to
# look at.
imucal_add_test(test_report_cli LIBS imucal::io Qt${QT_VERSION_MAJOR}::Gui)
add_dependencies(test_report_cli imucal)
target_compile_definitions(test_report_cli PRIVATE IMUCAL_REPORT_PAGES_DIR="${CMAKE_CURRENT_BINARY_DIR}/report-pages")
set_tests_properties(test_report_cli PROPERTIES TIMEOUT 600)

imucal_add_test(test_report_writer LIBS imucal::report)

imucal_add_test(test_report_canvas LIBS imucal::report)
