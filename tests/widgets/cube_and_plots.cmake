# Tests of the cube view and the convergence plots.
imucal_add_test(test_cube_view LIBS imucal::widgets)
imucal_add_test(test_convergence_plot LIBS imucal::widgets)
# Pictures of the cube and of the plots of a simulated calibration, to look at.
imucal_add_test(test_screenshots_plots LIBS imucal::widgets)
target_compile_definitions(test_screenshots_plots PRIVATE
  IMUCAL_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
