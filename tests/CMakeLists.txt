find_package(GTest REQUIRED)
include(GoogleTest)

# What every suite shares: temporary directories, the bundled data, whole-file reads.
add_library(sharksim_test_support STATIC support/TestFiles.cpp)
target_include_directories(sharksim_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
set(SHARKSIM_TEST_DIRS SHARKSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                       SHARKSIM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
target_compile_definitions(sharksim_test_support PRIVATE ${SHARKSIM_TEST_DIRS})

# One way to add a suite: a GoogleTest executable linked with the support library, every test
# registered with ctest under its label and a timeout.
#   sharksim_add_test_suite(TARGET LABEL label SOURCES ... [LIBRARIES ...] [DEFINITIONS ...]
#                           [TIMEOUT seconds] [SERIAL] [GL])
# SERIAL: never beside another test (the window tests, whose timing is the display's).
# GL: renders through VTK and Mesa (the sanitizers' leak check is off: see below).
function(sharksim_add_test_suite target)
  cmake_parse_arguments(ARG "SERIAL;GL" "LABEL;TIMEOUT" "SOURCES;LIBRARIES;DEFINITIONS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE sharksim_test_support ${ARG_LIBRARIES})
  target_compile_definitions(${target} PRIVATE ${SHARKSIM_TEST_DIRS} ${ARG_DEFINITIONS})
  set(properties LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT})
  if(ARG_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  if(ARG_GL AND SHARKSIM_GL_TEST_ENV)
    list(APPEND properties ENVIRONMENT "${SHARKSIM_GL_TEST_ENV}")
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# Unit tests of the core library, beside one another in tests/core.
file(GLOB SHARKSIM_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
sharksim_add_test_suite(sharksim_core_tests LABEL core SOURCES ${SHARKSIM_CORE_TEST_SOURCES}
  LIBRARIES sharksim_core GTest::gtest_main PkgConfig::MATIO nlohmann_json::nlohmann_json)
target_include_directories(sharksim_core_tests SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})

# Command-line tests: run the real sharksim-cli binary and check exit status, stdout and files.
file(GLOB SHARKSIM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
sharksim_add_test_suite(sharksim_cli_tests LABEL cli SOURCES ${SHARKSIM_CLI_TEST_SOURCES}
  LIBRARIES sharksim_core GTest::gtest_main nlohmann_json::nlohmann_json
  DEFINITIONS SHARKSIM_CLI="$<TARGET_FILE:sharksim-cli>")
add_dependencies(sharksim_cli_tests sharksim-cli)

# The Python module: pytest against the command line's CSVs (tests/python).
if(TARGET _sharksim)
  add_test(NAME python.module
           COMMAND ${SHARKSIM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.module PROPERTIES LABELS python ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SHARKSIM_CLI=$<TARGET_FILE:sharksim-cli>;SHARKSIM_DATA=${PROJECT_SOURCE_DIR}/data")
endif()

# Render and GUI tests need an X display (Xvfb); they live in their own folders. Under the
# sanitizers, leak checking stays on for core and CLI tests but not for these: Mesa's llvmpipe
# driver keeps about 100 bytes per process that it never frees (seen in every GL test).
set(SHARKSIM_GL_TEST_ENV "")
if(SHARKSIM_SANITIZE)
  set(SHARKSIM_GL_TEST_ENV "ASAN_OPTIONS=detect_leaks=0")
endif()
add_subdirectory(render)
if(TARGET sharksim)
  add_subdirectory(app)
endif()

# Map layers (sharksim_map, GDAL): fixtures are written by the tests, some through OGR itself.
find_package(GDAL REQUIRED)  # imported targets are per directory: src/core/map's is not seen here
file(GLOB SHARKSIM_MAP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/map/*.cpp)
sharksim_add_test_suite(sharksim_map_tests LABEL core SOURCES ${SHARKSIM_MAP_TEST_SOURCES}
  LIBRARIES sharksim_map GDAL::GDAL GTest::gtest_main)
target_include_directories(sharksim_map_tests SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
