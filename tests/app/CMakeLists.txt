# GUI smoke tests: the real main window under an X display. Run ctest as
#   xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest
# Without DISPLAY the tests fail with a message saying so (Qt and VTK would abort).
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Test)
find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 InteractionStyle)
set(SHARKSIM_APP_TEST_OUTPUT SHARKSIM_APP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")

sharksim_add_test_suite(sharksim_app_tests LABEL app GL SERIAL
  SOURCES app_test_main.cpp test_main_window.cpp test_window_grab.cpp test_window_playback.cpp
          test_window_layout.cpp test_kinematics_export.cpp test_window_map_layers.cpp
          test_window_hostile_input.cpp test_window_session.cpp
          test_window_camera_input.cpp
  LIBRARIES sharksim_app Qt5::Test GTest::gtest
  DEFINITIONS SHARKSIM_CLI="$<TARGET_FILE:sharksim-cli>" SHARKSIM_APP="$<TARGET_FILE:sharksim>"
              ${SHARKSIM_APP_TEST_OUTPUT})
add_dependencies(sharksim_app_tests sharksim-cli sharksim)
vtk_module_autoinit(TARGETS sharksim_app_tests MODULES ${VTK_LIBRARIES})

# The kinematics plots and the playback bar: pure Qt widgets, so they also run on the offscreen
# platform.
sharksim_add_test_suite(sharksim_plots_tests LABEL app GL
  SOURCES test_kinematics_plots.cpp test_playback_bar.cpp test_qc_table_fit.cpp
          test_settings_dialog.cpp
  LIBRARIES sharksim_app Qt5::Test GTest::gtest_main
  DEFINITIONS ${SHARKSIM_APP_TEST_OUTPUT})
vtk_module_autoinit(TARGETS sharksim_plots_tests MODULES ${VTK_LIBRARIES})
