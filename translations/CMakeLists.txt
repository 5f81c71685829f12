# Translations (DESIGN.md section 10): English is the source language; each .ts file here
# is compiled to a .qm with the project and embedded as the resource
# :/translations/imucal_<locale>.qm (library imucal_translations).
# `cmake --build build --target update_translations` runs lupdate over the sources to
# bring the .ts files up to date; it is not part of the normal build.
set(_ts_files ${CMAKE_CURRENT_SOURCE_DIR}/imucal_zh_CN.ts)

set(_qrc_entries "")
set(_qm_files "")
foreach(_ts ${_ts_files})
  get_filename_component(_name ${_ts} NAME_WE)
  set(_qm ${CMAKE_CURRENT_BINARY_DIR}/${_name}.qm)
  add_custom_command(OUTPUT ${_qm}
    COMMAND Qt${QT_VERSION_MAJOR}::lrelease -silent ${_ts} -qm ${_qm}
    DEPENDS ${_ts}
    COMMENT "Compiling ${_name}.qm")
  list(APPEND _qm_files ${_qm})
  string(APPEND _qrc_entries "    <file>${_name}.qm</file>\n")
endforeach()

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/translations.qrc
  "<RCC>\n  <qresource prefix=\"/translations\">\n${_qrc_entries}  </qresource>\n</RCC>\n")
if(QT_VERSION_MAJOR EQUAL 5)
  qt5_add_resources(_qrc_sources ${CMAKE_CURRENT_BINARY_DIR}/translations.qrc)
else()
  qt6_add_resources(_qrc_sources ${CMAKE_CURRENT_BINARY_DIR}/translations.qrc)
endif()
add_library(imucal_translations STATIC ${_qrc_sources} ${_qm_files})
target_link_libraries(imucal_translations PUBLIC Qt${QT_VERSION_MAJOR}::Core)
add_library(imucal::translations ALIAS imucal_translations)

add_custom_target(update_translations
  COMMAND Qt${QT_VERSION_MAJOR}::lupdate -silent -no-obsolete -locations none
          ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/widgets -ts ${_ts_files}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Updating the .ts files from the sources"
  VERBATIM)
