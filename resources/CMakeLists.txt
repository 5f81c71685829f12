# imucal_resources: the sensor spec presets embedded as Qt resources under :/presets
# (DESIGN.md section 2). The resource is initialised by name ("presets") from the code
# that reads it, so the linker keeps it in static builds.
add_library(imucal_resources STATIC presets.qrc)
set_target_properties(imucal_resources PROPERTIES AUTORCC ON)
target_link_libraries(imucal_resources PUBLIC Qt${QT_VERSION_MAJOR}::Core)
add_library(imucal::resources ALIAS imucal_resources)
