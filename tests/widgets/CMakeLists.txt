# Widget suites (offscreen) and the screenshot targets.
include(spec_panel_and_tables.cmake)
include(cube_and_plots.cmake)
