# Sources of the cube view and the convergence plots.
target_sources(imucal_widgets PRIVATE)
