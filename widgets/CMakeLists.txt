# imucal_widgets: reusable Qt widgets over imucal_core (DESIGN.md section 10): the spec
# panel, cube view, Qwt convergence plots and the plan and comparison tables. Each takes
# data in and emits what the user asked for; none knows the app.
add_library(imucal_widgets STATIC
  # spec panel and tables
  imucal/widgets/display_text.h imucal/widgets/display_text.cpp
  imucal/widgets/presets.h imucal/widgets/presets.cpp
  imucal/widgets/spec_fields.h imucal/widgets/spec_fields.cpp
  imucal/widgets/spec_panel.h imucal/widgets/spec_panel.cpp
  imucal/widgets/spec_problem_texts.h imucal/widgets/spec_problem_texts.cpp
  imucal/widgets/plan_table_model.h imucal/widgets/plan_table_model.cpp
  imucal/widgets/comparison_table_model.h imucal/widgets/comparison_table_model.cpp
  imucal/widgets/table_view.h imucal/widgets/table_view.cpp
  # importing a log of other software
  imucal/widgets/log_import.h imucal/widgets/log_import.cpp
  imucal/widgets/log_import_dialog.h imucal/widgets/log_import_dialog.cpp
  # cube view and the step list beside it
  imucal/widgets/cube_projection.h imucal/widgets/cube_projection.cpp
  imucal/widgets/cube_painter.h imucal/widgets/cube_painter.cpp
  imucal/widgets/turn_animation.h imucal/widgets/turn_animation.cpp
  imucal/widgets/cube_view.h imucal/widgets/cube_view.cpp
  imucal/widgets/step_list.h imucal/widgets/step_list.cpp
  # convergence plots
  imucal/widgets/snapshot_buffer.h imucal/widgets/snapshot_buffer.cpp
  imucal/widgets/snapshot_series.h imucal/widgets/snapshot_series.cpp
  imucal/widgets/term_groups.h imucal/widgets/term_groups.cpp
  imucal/widgets/plot_style.h imucal/widgets/plot_style.cpp
  imucal/widgets/plot_interaction.h imucal/widgets/plot_interaction.cpp
  imucal/widgets/end_labels.h imucal/widgets/end_labels.cpp
  imucal/widgets/convergence_plot.h imucal/widgets/convergence_plot.cpp
  imucal/widgets/observability_plot.h imucal/widgets/observability_plot.cpp
  imucal/widgets/estimate_plot.h imucal/widgets/estimate_plot.cpp
  imucal/widgets/allan_plot.h imucal/widgets/allan_plot.cpp
  imucal/widgets/plot_render.h imucal/widgets/plot_render.cpp
)
set_target_properties(imucal_widgets PROPERTIES AUTOMOC ON)
target_include_directories(imucal_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imucal_widgets
  PUBLIC imucal::io imucal::resources Qt${QT_VERSION_MAJOR}::Widgets Qwt::Qwt
  PRIVATE imucal::common)
imucal_precompile_headers(imucal_widgets QTWIDGETS)
add_library(imucal::widgets ALIAS imucal_widgets)
