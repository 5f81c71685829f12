# Tests of the cube view and the convergence plots.
