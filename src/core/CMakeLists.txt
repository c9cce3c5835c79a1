# The core library: data, readers, geo-referencing, QC (and later paths and kinematics).
# Plain C++17 + GLM + GeographicLib + matio: no Qt, no VTK.
file(GLOB_RECURSE SHARKSIM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Map layers need GDAL: they are their own library (map/CMakeLists.txt), so core stays GDAL-free.
list(FILTER SHARKSIM_CORE_SOURCES EXCLUDE REGEX "^${CMAKE_CURRENT_SOURCE_DIR}/map/")
add_library(sharksim_core STATIC ${SHARKSIM_CORE_SOURCES})
target_include_directories(sharksim_core PUBLIC ${PROJECT_SOURCE_DIR}/src
                                                ${PROJECT_BINARY_DIR}/generated)
target_include_directories(sharksim_core SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # MatV5Check inflates the head of compressed .mat variables
target_link_libraries(sharksim_core PUBLIC ${GeographicLib_LIBRARIES} glm::glm Threads::Threads
                                           nlohmann_json::nlohmann_json  # InfoJson.h
                                    PRIVATE PkgConfig::MATIO ZLIB::ZLIB
                                            FastFloat::fast_float)

if(NOT SHARKSIM_FUZZ)  # map layers need GDAL, which the fuzz build leaves out
  add_subdirectory(map)
endif()
