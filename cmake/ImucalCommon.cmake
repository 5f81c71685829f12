# Flags every target of the project shares, on one INTERFACE target
# (no global flags or include directories).
add_library(imucal_common INTERFACE)
add_library(imucal::common ALIAS imucal_common)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(imucal_common INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                         -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused
                         -Woverloaded-virtual -Wconversion -Wno-sign-conversion)
  if(IMUCAL_WARNINGS_AS_ERRORS)
    target_compile_options(imucal_common INTERFACE -Werror)
  endif()
elseif(MSVC)
  target_compile_options(imucal_common INTERFACE /W4 /permissive-)
  if(IMUCAL_WARNINGS_AS_ERRORS)
    target_compile_options(imucal_common INTERFACE /WX)
  endif()
endif()

# Visible strings must go through tr(); only API that Qt 6 also has.
target_compile_definitions(imucal_common INTERFACE
  QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING
  QT_NO_CAST_FROM_BYTEARRAY QT_USE_QSTRINGBUILDER
  $<$<STREQUAL:${IMUCAL_QT_MAJOR_EFFECTIVE},5>:QT_DISABLE_DEPRECATED_BEFORE=0x050F00>
  $<$<STREQUAL:${IMUCAL_QT_MAJOR_EFFECTIVE},6>:QT_DISABLE_DEPRECATED_BEFORE=0x060000>)
