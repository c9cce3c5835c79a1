# Render tests: offscreen VTK scenes read back as images. They need an X display: run ctest as
#   xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest
# Without DISPLAY every test that renders fails with a message saying so (VTK would abort).
file(GLOB SHARKSIM_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
sharksim_add_test_suite(sharksim_render_tests LABEL render GL SOURCES ${SHARKSIM_RENDER_TEST_SOURCES}
  LIBRARIES sharksim_render GTest::gtest_main
  DEFINITIONS SHARKSIM_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
              SHARKSIM_RENDER_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/renders")
