# Tests of the cube view and the convergence plots.
imucal_add_test(test_cube_view LIBS imucal::widgets)
imucal_add_test(test_convergence_plot LIBS imucal::widgets)
