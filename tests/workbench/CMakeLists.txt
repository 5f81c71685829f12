# Tests of the workbench: session state machine, data sources, session folder, main window.
imucal_add_test(test_session LIBS imucal::workbench)
imucal_add_test(test_simulated_session LIBS imucal::workbench)
imucal_add_test(test_replanning LIBS imucal::workbench)
imucal_add_test(test_workbench_end_to_end LIBS imucal::workbench)
imucal_add_test(test_workbench_problems LIBS imucal::workbench)
imucal_add_test(test_workbench_replay LIBS imucal::workbench)
imucal_add_test(test_results_pane LIBS imucal::workbench)
imucal_add_test(test_findings LIBS imucal::workbench)
imucal_add_test(test_serial_source LIBS imucal::workbench)
target_link_libraries(test_serial_source PRIVATE util)  # openpty
imucal_add_test(test_session_folder LIBS imucal::workbench)

# Kills the headless workbench mid-session, then replays its folder.
imucal_add_test(test_session_kill LIBS imucal::workbench)
target_compile_definitions(test_session_kill PRIVATE IMUCAL_WORKBENCH_PATH="$<TARGET_FILE:imucal-workbench>")
add_dependencies(test_session_kill imucal-workbench)

# The headless run's faults: signals, a locked or full folder, an empty --out.
imucal_add_test(test_headless_faults LIBS imucal::workbench)
target_compile_definitions(test_headless_faults PRIVATE IMUCAL_WORKBENCH_PATH="$<TARGET_FILE:imucal-workbench>")
add_dependencies(test_headless_faults imucal-workbench)

# Pictures of the window at each stage of a session, in screenshots/ of this build folder.
imucal_add_test(test_workbench_screenshots LIBS imucal::workbench)
target_compile_definitions(test_workbench_screenshots PRIVATE
  IMUCAL_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")

# The window in Simplified Chinese (and a picture of it).
imucal_add_test(test_workbench_chinese LIBS imucal::workbench)
target_compile_definitions(test_workbench_chinese PRIVATE
  IMUCAL_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}/screenshots")
