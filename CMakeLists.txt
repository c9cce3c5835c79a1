cmake_minimum_required(VERSION 3.16)
# C is enabled because Debian's VTK 9.1 config looks for MPI::MPI_C at generate time.
project(sharksim VERSION 0.1.0 DESCRIPTION "Leopard shark track simulator" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SHARKSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHARKSIM_BUILD_APP "Build the Qt desktop application" ON)
option(SHARKSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHARKSIM_BUILD_BENCH "Build the Google Benchmark targets" ON)
# The Python module `sharksim` (pybind11; off in sanitizer builds: python3 itself is not built
# with ASan, so the module could not be loaded into it).
option(SHARKSIM_BUILD_PYTHON "Build the Python module" ON)
# The libFuzzer targets of tests/fuzz: clang, the core only, ASan + UBSan (scripts/fuzz.sh).
option(SHARKSIM_FUZZ "Build only the core library and its libFuzzer targets (clang)" OFF)
# CI builds with warnings as errors (.ci/run sets SHARKSIM_WERROR=ON for scripts/build.sh).
option(SHARKSIM_WERROR "Treat compiler warnings as errors" OFF)

if(SHARKSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHARKSIM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(SHARKSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra)
if(SHARKSIM_WERROR)
  add_compile_options(-Werror)
endif()

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)  # Debian ships FindGeographicLib there
find_package(GeographicLib REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(FastFloat REQUIRED)
find_package(CLI11 REQUIRED)

configure_file(src/core/Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/Version.h @ONLY)

add_subdirectory(src/core)
if(SHARKSIM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(src/render)
add_subdirectory(src/cli)
if(SHARKSIM_BUILD_PYTHON AND NOT SHARKSIM_SANITIZE)
  add_subdirectory(src/python)
endif()
if(SHARKSIM_BUILD_APP)
  add_subdirectory(src/app)
endif()

if(SHARKSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHARKSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
