# The Python module `sharksim` (pybind11): the compiled part `_sharksim` beside the package's
# Python files in ${CMAKE_BINARY_DIR}/python/sharksim, so the build tree is importable with
# PYTHONPATH=build/python (the tests do that); `cmake --install` puts the package in Debian's
# dist-packages. Built for Debian's own python3 (/usr/bin/python3, with its numpy and pandas),
# not whatever python3 comes first in PATH.
find_program(SHARKSIM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(PYTHON_EXECUTABLE ${SHARKSIM_PYTHON} CACHE FILEPATH "Python for the sharksim module" FORCE)
find_package(pybind11 CONFIG REQUIRED)

# A shared object links only position-independent code. Debian's GCC makes PIE by default, so
# for the programs that link the core this changes little (docs/python.md).
set_target_properties(sharksim_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

set(SHARKSIM_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/sharksim)
pybind11_add_module(_sharksim SharksimModule.cpp ModuleOptions.cpp)
target_link_libraries(_sharksim PRIVATE sharksim_core)
set_target_properties(_sharksim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SHARKSIM_PYTHON_PACKAGE_DIR})

set(SHARKSIM_PYTHON_FILES sharksim/__init__.py sharksim/dask.py)
foreach(file ${SHARKSIM_PYTHON_FILES})
  configure_file(${file} ${CMAKE_BINARY_DIR}/python/${file} COPYONLY)
endforeach()

set(SHARKSIM_PYTHON_INSTALL_DIR lib/python3/dist-packages/sharksim
    CACHE STRING "Where cmake --install puts the sharksim Python package")
install(TARGETS _sharksim LIBRARY DESTINATION ${SHARKSIM_PYTHON_INSTALL_DIR})
install(FILES ${SHARKSIM_PYTHON_FILES} DESTINATION ${SHARKSIM_PYTHON_INSTALL_DIR})
