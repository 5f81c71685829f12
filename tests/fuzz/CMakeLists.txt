# libFuzzer targets, one per file reader (IMUCAL_FUZZ=ON, clang). Each starts from its
# seeds in tests/data/fuzz/<target>/ and the words in <target>.dict here.
#   cmake --build B --target imucal_fuzzers   builds them
#   cmake --build B --target fuzz             runs each for IMUCAL_FUZZ_SECONDS, one after
#                                             the other, growing B/tests/fuzz/corpus/<target>/;
#                                             a crash stops it, the input is left in
#                                             B/tests/fuzz/crashes/
set(IMUCAL_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz target runs each fuzz target (s)")

# Scratch files (each target writes its input to a file for the reader, and writes back
# what it accepted) go to memory where the system has it.
set(fuzz_scratch /tmp)
if(EXISTS /dev/shm)
  set(fuzz_scratch /dev/shm)
endif()

set(fuzz_targets fuzz_log_csv fuzz_spec_json fuzz_terms_json fuzz_plan_json fuzz_section_list fuzz_ros2_bag
                 fuzz_ros1_imu_message)
add_custom_target(imucal_fuzzers)
add_custom_target(fuzz)
foreach(name IN LISTS fuzz_targets)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE imucal::io imucal::common)
  if(name STREQUAL "fuzz_ros2_bag")
    target_link_libraries(${name} PRIVATE SQLite::SQLite3)  # it writes each input as a bag
  endif()
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(imucal_fuzzers ${name})

  add_custom_target(run_${name}
    COMMAND ${CMAKE_COMMAND} -E make_directory corpus/${name} crashes
    COMMAND ${CMAKE_COMMAND} -E env TMPDIR=${fuzz_scratch}
            LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0
            $<TARGET_FILE:${name}> -max_total_time=${IMUCAL_FUZZ_SECONDS} -print_final_stats=1
            -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict -artifact_prefix=crashes/${name}-
            corpus/${name} ${IMUCAL_TEST_DATA_DIR}/fuzz/${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    DEPENDS ${name}
    USES_TERMINAL
    COMMENT "Fuzzing ${name} for ${IMUCAL_FUZZ_SECONDS} s")
  add_dependencies(fuzz run_${name})
endforeach()
