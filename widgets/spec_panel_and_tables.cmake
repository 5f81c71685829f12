# Sources of the spec panel, plan table and comparison table.
target_sources(imucal_widgets PRIVATE)
