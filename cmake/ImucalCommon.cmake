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

# -DIMUCAL_SANITIZE=address,undefined: every target compiled and linked with these
# sanitizers (GCC or clang); the first report ends the program, so a test fails on it.
set(IMUCAL_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
if(IMUCAL_SANITIZE)
  target_compile_options(imucal_common INTERFACE -fsanitize=${IMUCAL_SANITIZE} -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -g1)
  target_link_options(imucal_common INTERFACE -fsanitize=${IMUCAL_SANITIZE})
endif()

# -DIMUCAL_FUZZ=ON (clang only): the libraries carry libFuzzer's coverage
# instrumentation and tests/fuzz/ builds one fuzz target per file reader.
option(IMUCAL_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang and libFuzzer)" OFF)
if(IMUCAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "IMUCAL_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  target_compile_options(imucal_common INTERFACE -fsanitize=fuzzer-no-link)
endif()
