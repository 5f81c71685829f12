# Tests of the spec panel, plan table and comparison table.
imucal_add_test(test_spec_panel LIBS imucal::widgets)
imucal_add_test(test_plan_table_model LIBS imucal::widgets)
imucal_add_test(test_comparison_table_model LIBS imucal::widgets)

# Pictures of the three, in the build folder, for people to look at.
imucal_add_test(test_screenshots_tables LIBS imucal::widgets)
target_compile_definitions(test_screenshots_tables PRIVATE
  IMUCAL_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
