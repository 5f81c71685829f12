# One QtTest executable per file, linked against the real libraries.
set(IMUCAL_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(IMUCAL_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data")

# LABELS json: the test feeds malformed JSON to Qt's parser, whose leaks only whole
# stacks can name (tests/lsan.supp; .ci/run runs these with the slow unwinder).
function(imucal_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt${QT_VERSION_MAJOR}::Test imucal::common)
  target_compile_definitions(${name} PRIVATE
    IMUCAL_TEST_DATA_DIR="${IMUCAL_TEST_DATA_DIR}"
    IMUCAL_SHARED_DATA_DIR="${IMUCAL_SHARED_DATA_DIR}"
    IMUCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    IMUCAL_CLI_PATH="$<TARGET_FILE:imucal>")
  # The precompiled header of the Qt modules it uses (cmake/ImucalPch.cmake); the one
  # test of QtCore and QtGui alone and the one of QtTest alone go without. A test
  # includes its own .moc, so that moc's file of the target is empty.
  set_target_properties(${name} PROPERTIES QT_SKIP_DEFAULT_TESTCASE_DIRS ON)
  if(ARG_LIBS MATCHES "imucal::(widgets|report|workbench)")
    imucal_precompile_headers(${name} TEST_QTWIDGETS)
  elseif(ARG_LIBS AND NOT ARG_LIBS MATCHES "::Gui")
    imucal_precompile_headers(${name} TEST_QTCORE)
  endif()
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp
                              PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  add_test(NAME ${name} COMMAND ${name})
  # QtTest's 5-minute limit per test function is a hang guard only; a Monte Carlo row
  # takes a minute here, five on a busy machine and up to 20 times as long sanitized.
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QTEST_FUNCTION_TIMEOUT=1800000"
                                          LABELS "${ARG_LABELS}")
endfunction()

# core maths
imucal_add_test(test_units LIBS imucal::core)
imucal_add_test(test_earth LIBS imucal::core)
imucal_add_test(test_attitude LIBS imucal::core)
imucal_add_test(test_error_model LIBS imucal::core)
imucal_add_test(test_rotation_sequence LIBS imucal::core)
imucal_add_test(test_strapdown LIBS imucal::core)
imucal_add_test(test_attitude_tracker LIBS imucal::core)
imucal_add_test(test_imu_simulator LIBS imucal::core)
imucal_add_test(test_noise_figures LIBS imucal::core)
imucal_add_test(test_still_detector LIBS imucal::io)
imucal_add_test(test_error_state_model LIBS imucal::core)
imucal_add_test(test_calibration_filter LIBS imucal::core)
imucal_add_test(test_turn_detector LIBS imucal::core)
imucal_add_test(test_log_path LIBS imucal::io)
imucal_add_test(test_path_planner LIBS imucal::io)
imucal_add_test(test_plan_search LIBS imucal::io)
imucal_add_test(test_plan_limits LIBS imucal::io)
imucal_add_test(test_parallel_for LIBS imucal::core)
imucal_add_test(test_six_position LIBS imucal::io)
imucal_add_test(test_multi_position LIBS imucal::io)
imucal_add_test(test_unit_calibration LIBS imucal::io)
imucal_add_test(test_carried_g_sensitive_unit LIBS imucal::io)
imucal_add_test(test_model_options LIBS imucal::io)
imucal_add_test(test_hand_held_unit LIBS imucal::io)
imucal_add_test(test_comparison LIBS imucal::core)

# files
imucal_add_test(test_atomic_file LIBS imucal::io)
imucal_add_test(test_imu_log_csv LIBS imucal::io)
imucal_add_test(test_ros2_bag LIBS imucal::io SQLite::SQLite3)  # writes its own bags
imucal_add_test(test_ros1_imu_message LIBS imucal::io)
if(RosbagStorage_FOUND)  # ROS 1 bags read (top-level CMakeLists.txt)
  imucal_add_test(test_ros1_bag LIBS imucal::io RosbagStorage::RosbagStorage)  # writes its own bags
  add_dependencies(test_ros1_bag imucal)
else()
  imucal_add_test(test_ros1_bag_absent LIBS imucal::io)
endif()
imucal_add_test(test_sensor_spec_json LIBS imucal::io LABELS json)
imucal_add_test(test_terms_json LIBS imucal::io LABELS json)
imucal_add_test(test_plan_json LIBS imucal::io LABELS json)
imucal_add_test(test_section_list_json LIBS imucal::io LABELS json)
imucal_add_test(test_ferraris_log LIBS imucal::io)
imucal_add_test(test_mpu6050_log LIBS imucal::io)
imucal_add_test(test_calibration_result_reader LIBS imucal::io LABELS json)
imucal_add_test(test_plan_steps_reader LIBS imucal::io LABELS json)
imucal_add_test(test_calibration_export LIBS imucal::io)
imucal_add_test(test_noise_json LIBS imucal::io LABELS json)

# command line
imucal_add_test(test_cli LIBS imucal::io LABELS json)
add_dependencies(test_cli imucal)
imucal_add_test(test_cli_faults LIBS imucal::io LABELS json)  # the command reads JSON through Qt
add_dependencies(test_cli_faults imucal)

# widgets (offscreen)
if(IMUCAL_BUILD_GUI)
  # translations (lupdate comes with the GUI build's Qt LinguistTools)
  imucal_add_test(test_translations)
  target_compile_definitions(test_translations PRIVATE
    IMUCAL_LUPDATE_PATH="$<TARGET_FILE:Qt${QT_VERSION_MAJOR}::lupdate>")
  add_subdirectory(widgets)
  add_subdirectory(report)
  add_subdirectory(workbench)
  # QApplication on the offscreen platform: .ci/run runs these without leak checking.
  foreach(dir widgets report workbench)
    set_property(DIRECTORY ${dir} PROPERTY LABELS gui)
  endforeach()
endif()

add_subdirectory(bench)
if(IMUCAL_FUZZ)
  add_subdirectory(fuzz)
endif()
