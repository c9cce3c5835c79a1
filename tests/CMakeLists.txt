find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of the core library, beside one another in tests/core.
file(GLOB SHARKSIM_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(sharksim_core_tests ${SHARKSIM_CORE_TEST_SOURCES})
target_link_libraries(sharksim_core_tests PRIVATE sharksim_core GTest::gtest_main PkgConfig::MATIO
                                                  nlohmann_json::nlohmann_json)
target_include_directories(sharksim_core_tests SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_compile_definitions(sharksim_core_tests PRIVATE
  SHARKSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHARKSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(sharksim_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Command-line tests: run the real sharksim-cli binary and check exit status, stdout and files.
file(GLOB SHARKSIM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sharksim_cli_tests ${SHARKSIM_CLI_TEST_SOURCES})
target_link_libraries(sharksim_cli_tests PRIVATE sharksim_core GTest::gtest_main nlohmann_json::nlohmann_json)
add_dependencies(sharksim_cli_tests sharksim-cli)
target_compile_definitions(sharksim_cli_tests PRIVATE
  SHARKSIM_CLI="$<TARGET_FILE:sharksim-cli>"
  SHARKSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHARKSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(sharksim_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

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
add_executable(sharksim_map_tests ${SHARKSIM_MAP_TEST_SOURCES})
target_link_libraries(sharksim_map_tests PRIVATE sharksim_map GDAL::GDAL GTest::gtest_main)
target_include_directories(sharksim_map_tests SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_compile_definitions(sharksim_map_tests PRIVATE
  SHARKSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SHARKSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(sharksim_map_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
