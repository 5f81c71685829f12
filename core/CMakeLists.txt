# imucal_core: the numerical library, C++17 + Eigen only (DESIGN.md section 2).
add_library(imucal_core STATIC
  # model: units, Earth, attitude, the error model and the spec
  imucal/model/units.cpp
  imucal/model/earth.cpp
  imucal/model/attitude.cpp
  imucal/model/error_model.cpp
  imucal/model/sensor_spec.cpp
  # sim: paths, trajectories and the simulated IMU
  imucal/sim/rotation_sequence.cpp
  imucal/sim/trajectory.cpp
  imucal/sim/imu_simulator.cpp
  # signal: strapdown, live attitude, still, turn and pose detection, Allan deviation
  imucal/signal/strapdown.cpp
  imucal/signal/attitude_tracker.cpp
  imucal/signal/allan.cpp
  imucal/signal/allan_curve.cpp
  imucal/signal/noise_figures.cpp
  imucal/signal/still_noise.cpp
  imucal/signal/still_detector.cpp
  imucal/signal/turn_detector.cpp
  imucal/signal/held_poses.cpp
  imucal/signal/log_checks.cpp
  # filter: the 30-state model, the calibration filter, the covariance analysis
  imucal/filter/error_state_model.cpp
  imucal/filter/calibration_filter.cpp
  imucal/filter/still_rate_window.cpp
  imucal/filter/covariance_analysis.cpp
  # plan: the path planner and what the coarse stage needs of a path
  imucal/plan/path_planner.cpp
  imucal/plan/plan_target.cpp
  imucal/plan/plan_tree.cpp
  imucal/plan/greedy_search.cpp
  imucal/plan/beam_search.cpp
  imucal/plan/shortest_search.cpp
  imucal/plan/gain_bound.cpp
  imucal/plan/coarse_coverage.cpp
  imucal/plan/turns_made.cpp
  imucal/plan/log_path.cpp
  # coarse: the multi-position stage
  imucal/coarse/least_squares.cpp
  imucal/coarse/accel_pose_fit.cpp
  imucal/coarse/gyro_rotation_fit.cpp
  imucal/coarse/multi_position.cpp
  # discrete: six-position calibration and the comparison
  imucal/discrete/six_position.cpp
  imucal/discrete/six_position_segments.cpp
  imucal/discrete/comparison.cpp
  # calibration: a unit's calibration in stages and its model checks
  imucal/calibration/unit_calibration.cpp
  imucal/calibration/model_check.cpp
  imucal/calibration/model_options.cpp
  imucal/calibration/first_still_noise.cpp
)
target_include_directories(imucal_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)  # the planner weighs its candidates on all cores
target_link_libraries(imucal_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE imucal::common)
imucal_precompile_headers(imucal_core CORE)
add_library(imucal::core ALIAS imucal_core)

# imucal_io: file formats (logs, specs, term files). QtCore only.
add_library(imucal_io STATIC
  imucal/io/input_error.cpp
  imucal/io/atomic_file.cpp
  imucal/io/json_source.cpp
  imucal/io/input_limits.cpp
  imucal/io/line_reader.cpp
  imucal/io/imu_log_csv.cpp
  imucal/io/imu_log_checks.cpp
  imucal/io/ros_imu_message.cpp
  imucal/io/bag_topics.cpp
  imucal/io/bag_imu_samples.cpp
  imucal/io/ros2_bag.cpp
  imucal/io/ros1_bag_magic.cpp
  imucal/io/imu_log_file.cpp
  imucal/io/spec_limits.cpp
  imucal/io/sensor_spec_json.cpp
  imucal/io/terms_json.cpp
  imucal/io/plan_json.cpp
  imucal/io/calibration_result_json.cpp
  imucal/io/compensation_json.cpp
  imucal/io/calibration_file.cpp
  imucal/io/calibration_export.cpp
  imucal/io/noise_json.cpp
  imucal/io/section_list_json.cpp
  imucal/io/discrete_result_json.cpp
  imucal/io/multi_position_json.cpp
  imucal/io/calibration_result_reader.cpp
  imucal/io/plan_steps_reader.cpp
)
target_include_directories(imucal_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imucal_io PUBLIC imucal_core Qt${QT_VERSION_MAJOR}::Core PRIVATE imucal::common SQLite::SQLite3)
imucal_precompile_headers(imucal_io QTCORE)
# The ROS 1 bag reader where rosbag_storage was found (top-level CMakeLists.txt), else
# the refusal of ROS 1 bags.
if(RosbagStorage_FOUND)
  target_sources(imucal_io PRIVATE imucal/io/ros1_bag.cpp)
  target_link_libraries(imucal_io PRIVATE RosbagStorage::RosbagStorage)
else()
  target_sources(imucal_io PRIVATE imucal/io/ros1_bag_absent.cpp)
endif()
add_library(imucal::io ALIAS imucal_io)
