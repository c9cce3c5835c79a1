# GUI smoke tests: the real main window under an X display. Run ctest as
#   xvfb-run -a -s "-screen 0 1920x1080x24" ctest
# Without DISPLAY the tests fail with a message saying so (Qt and VTK would abort).
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)
find_package(VTK 9.1 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 InteractionStyle)
add_executable(sharksim_app_tests app_test_main.cpp test_main_window.cpp test_window_grab.cpp
                                  test_window_playback.cpp test_window_layout.cpp
                                  test_kinematics_export.cpp test_window_map_layers.cpp
                                  test_window_hostile_input.cpp)
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
target_link_libraries(sharksim_app_tests PRIVATE sharksim_app Qt5::Test GTest::gtest)
add_dependencies(sharksim_app_tests sharksim-cli sharksim)
target_compile_definitions(sharksim_app_tests PRIVATE
  SHARKSIM_CLI="$<TARGET_FILE:sharksim-cli>"
  SHARKSIM_APP="$<TARGET_FILE:sharksim>"
  SHARKSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SHARKSIM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  SHARKSIM_APP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
vtk_module_autoinit(TARGETS sharksim_app_tests MODULES ${VTK_LIBRARIES})
gtest_discover_tests(sharksim_app_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS app TIMEOUT 300 RUN_SERIAL TRUE
                                ENVIRONMENT "${SHARKSIM_GL_TEST_ENV}")

# The kinematics plots and the playback bar: pure Qt widgets, so they also run on the offscreen
# platform.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
add_executable(sharksim_plots_tests test_kinematics_plots.cpp test_playback_bar.cpp
                                    test_qc_table_fit.cpp)
target_link_libraries(sharksim_plots_tests PRIVATE sharksim_app Qt5::Test GTest::gtest)
target_compile_definitions(sharksim_plots_tests PRIVATE
  SHARKSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SHARKSIM_APP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
vtk_module_autoinit(TARGETS sharksim_plots_tests MODULES ${VTK_LIBRARIES})
gtest_discover_tests(sharksim_plots_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS app TIMEOUT 300 ENVIRONMENT "${SHARKSIM_GL_TEST_ENV}")
