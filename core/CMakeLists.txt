# imucal_core: the numerical library, C++17 + Eigen only (DESIGN.md section 2).
add_library(imucal_core STATIC
  imucal/units.cpp
  imucal/earth.cpp
  imucal/attitude.cpp
  imucal/error_model.cpp
  imucal/sensor_spec.cpp
  imucal/rotation_sequence.cpp
  imucal/trajectory.cpp
  imucal/strapdown.cpp
  imucal/imu_simulator.cpp
  imucal/allan.cpp
  imucal/still_detector.cpp
  imucal/error_state_model.cpp
  imucal/turn_detector.cpp
  imucal/calibration_filter.cpp
  imucal/covariance_analysis.cpp
  imucal/path_planner.cpp
  imucal/comparison.cpp
  imucal/six_position.cpp
  imucal/six_position_segments.cpp
  imucal/least_squares.cpp
  imucal/held_poses.cpp
  imucal/accel_pose_fit.cpp
  imucal/gyro_rotation_fit.cpp
  imucal/multi_position.cpp
  imucal/unit_calibration.cpp
  imucal/coarse_coverage.cpp
  imucal/model_check.cpp
)
target_include_directories(imucal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)  # the planner weighs its candidates on all cores
target_link_libraries(imucal_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE imucal::common)
add_library(imucal::core ALIAS imucal_core)

# imucal_io: file formats (logs, specs, term files). QtCore only.
add_library(imucal_io STATIC
  imucal/io/input_error.cpp
  imucal/io/atomic_file.cpp
  imucal/io/json_source.cpp
  imucal/io/input_limits.cpp
  imucal/io/line_reader.cpp
  imucal/io/imu_log_csv.cpp
  imucal/io/spec_limits.cpp
  imucal/io/sensor_spec_json.cpp
  imucal/io/terms_json.cpp
  imucal/io/plan_json.cpp
  imucal/io/calibration_result_json.cpp
  imucal/io/compensation_json.cpp
  imucal/io/calibration_file.cpp
  imucal/io/section_list_json.cpp
  imucal/io/discrete_result_json.cpp
  imucal/io/multi_position_json.cpp
  imucal/io/calibration_result_reader.cpp
  imucal/io/plan_steps_reader.cpp
)
target_include_directories(imucal_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imucal_io PUBLIC imucal_core Qt${QT_VERSION_MAJOR}::Core PRIVATE imucal::common)
add_library(imucal::io ALIAS imucal_io)
