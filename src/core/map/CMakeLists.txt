# Map layers: vector files through GDAL/OGR, Natural Earth land, projection into a track's plane.
# A library of its own so that core (and everything that only needs tracks) never links GDAL.
find_package(GDAL REQUIRED)
file(GLOB SHARKSIM_MAP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sharksim_map STATIC ${SHARKSIM_MAP_SOURCES})
target_include_directories(sharksim_map SYSTEM PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(sharksim_map PUBLIC sharksim_core PRIVATE GDAL::GDAL FastFloat::fast_float)
# GEOS's C API (constrained Delaunay triangulation of land and areas); GDAL uses the same GEOS.
pkg_check_modules(GEOS REQUIRED IMPORTED_TARGET geos)
target_link_libraries(sharksim_map PRIVATE PkgConfig::GEOS)
