# Sources of the spec panel, plan table and comparison table.
target_sources(imucal_widgets PRIVATE
  imucal/widgets/display_text.h imucal/widgets/display_text.cpp
  imucal/widgets/presets.h imucal/widgets/presets.cpp
  imucal/widgets/spec_fields.h imucal/widgets/spec_fields.cpp
  imucal/widgets/spec_panel.h imucal/widgets/spec_panel.cpp
  imucal/widgets/plan_table_model.h imucal/widgets/plan_table_model.cpp
  imucal/widgets/comparison_table_model.h imucal/widgets/comparison_table_model.cpp
  imucal/widgets/table_view.h imucal/widgets/table_view.cpp
)
target_link_libraries(imucal_widgets PUBLIC imucal::resources)
