# Render tests: offscreen VTK scenes read back as images. They need an X display: run ctest as
#   xvfb-run -a -s "-screen 0 1920x1080x24" ctest
# Without DISPLAY every test that renders fails with a message saying so (VTK would abort).
file(GLOB SHARKSIM_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sharksim_render_tests ${SHARKSIM_RENDER_TEST_SOURCES})
target_link_libraries(sharksim_render_tests PRIVATE sharksim_render GTest::gtest_main)
target_compile_definitions(sharksim_render_tests PRIVATE
  SHARKSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  SHARKSIM_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
  SHARKSIM_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/renders")
gtest_discover_tests(sharksim_render_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS render TIMEOUT 300 ENVIRONMENT "${SHARKSIM_GL_TEST_ENV}")
