# The Python module: python/girdle/ (pure Python) plus girdle._core (pybind11).
# The build tree is importable with PYTHONPATH=<build>/python; `cmake --install` puts the
# package where Debian's python3 looks (see GIRDLE_PYTHON_INSTALL_DIR).
find_package(pybind11 2.10 REQUIRED CONFIG)

set(GIRDLE_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/girdle)
# NO_EXTRAS: no LTO (the static library is not built with it, and it costs minutes here).
pybind11_add_module(girdle_python MODULE NO_EXTRAS girdle_core.cpp)
set_target_properties(girdle_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${GIRDLE_PYTHON_PACKAGE_DIR})
target_link_libraries(girdle_python PRIVATE girdle_lib)
target_compile_options(girdle_python PRIVATE -Wall -Wextra)
# Copied at configure time; CMake re-configures when the file changes.
configure_file(girdle/__init__.py ${GIRDLE_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)
# What the package was built for, readable before the compiled part is imported: the
# version, and the interpreter to name when another one (without numpy, or of another
# Python version) tries to import it.
file(GENERATE OUTPUT ${GIRDLE_PYTHON_PACKAGE_DIR}/_build_info.py CONTENT
     "# Written by the build (python/CMakeLists.txt).\nVERSION = \"${PROJECT_VERSION}\"\nPYTHON = \"${Python3_EXECUTABLE}\"\nPYTHON_VERSION = \"${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}\"\n")

# Debian's python3 searches /usr/lib/python3/dist-packages (Debian's own packages) and
# /usr/local/lib/python3.X/dist-packages (local installs); lib/python3/dist-packages under
# /usr/local is not on its path.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(GIRDLE_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING "where `cmake --install` puts the girdle package (relative to the prefix)")
install(TARGETS girdle_python LIBRARY DESTINATION ${GIRDLE_PYTHON_INSTALL_DIR}/girdle COMPONENT python)
install(FILES girdle/__init__.py ${GIRDLE_PYTHON_PACKAGE_DIR}/_build_info.py DESTINATION ${GIRDLE_PYTHON_INSTALL_DIR}/girdle
        COMPONENT python)
