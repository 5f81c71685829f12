# Widget suites (offscreen), and the screenshot targets that write pictures of each
# widget with realistic data to screenshots/ in this build folder, for people to look at.
imucal_add_test(test_spec_panel LIBS imucal::widgets)
imucal_add_test(test_plan_table_model LIBS imucal::widgets)
imucal_add_test(test_comparison_table_model LIBS imucal::widgets)
imucal_add_test(test_cube_view LIBS imucal::widgets)
imucal_add_test(test_step_list LIBS imucal::widgets)
imucal_add_test(test_log_import LIBS imucal::widgets)
imucal_add_test(test_log_import_dialog LIBS imucal::widgets)
imucal_add_test(test_convergence_plot LIBS imucal::widgets)
imucal_add_test(test_allan_plot LIBS imucal::widgets)

foreach(shots test_screenshots_tables test_screenshots_plots)
  imucal_add_test(${shots} LIBS imucal::widgets)
  target_compile_definitions(${shots} PRIVATE IMUCAL_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
endforeach()
