# Sources of the cube view and the convergence plots.
target_sources(imucal_widgets PRIVATE
  imucal/widgets/cube_projection.h imucal/widgets/cube_projection.cpp
  imucal/widgets/cube_painter.h imucal/widgets/cube_painter.cpp
  imucal/widgets/turn_animation.h imucal/widgets/turn_animation.cpp
  imucal/widgets/cube_view.h imucal/widgets/cube_view.cpp
  imucal/widgets/snapshot_buffer.h imucal/widgets/snapshot_buffer.cpp
  imucal/widgets/snapshot_series.h imucal/widgets/snapshot_series.cpp
  imucal/widgets/term_groups.h imucal/widgets/term_groups.cpp
  imucal/widgets/plot_style.h imucal/widgets/plot_style.cpp
  imucal/widgets/convergence_plot.h imucal/widgets/convergence_plot.cpp
  imucal/widgets/observability_plot.h imucal/widgets/observability_plot.cpp
  imucal/widgets/estimate_plot.h imucal/widgets/estimate_plot.cpp)
