cmake_minimum_required(VERSION 3.25)
project(girdle VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GIRDLE_BUILD_TESTS "Build the unit tests" ON)
option(GIRDLE_BUILD_BENCH "Build the benchmarks" ON)
option(GIRDLE_BUILD_PYTHON "Build the Python module (pybind11)" ON)
option(GIRDLE_BUILD_FUZZ "Build the libFuzzer harnesses of the readers (clang; scripts/fuzz.sh)" OFF)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)  # the .osim reader (io/osim_reader.cpp)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(FCL REQUIRED IMPORTED_TARGET fcl)
find_package(LAPACK REQUIRED)  # band Cholesky of optim/schur_kkt_solver.cpp

# SuiteSparse 5.x on Debian 12 ships no CMake config: find the pieces by hand.
# Only CHOLMOD's Core and Cholesky modules (LGPL-2.1+) and AMD/COLAMD (BSD) are
# called; see docs/licences.md.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(girdle_suitesparse INTERFACE)
target_include_directories(girdle_suitesparse SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(girdle_suitesparse INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})

# One library; each folder contributes its sources (one concept per file).
set(GIRDLE_CORE_DIRS multibody geometry muscles optim io motion emg report variants study subject)
set(GIRDLE_SOURCES "")
foreach(dir ${GIRDLE_CORE_DIRS})
  file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(APPEND GIRDLE_SOURCES ${dir_sources})
endforeach()
# Built-in models: every models/*.yaml is compiled into the library (io/builtin_models.cpp).
file(GLOB BUILTIN_MODEL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.yaml)
set(BUILTIN_MODEL_ARGS "")
foreach(path ${BUILTIN_MODEL_FILES})
  get_filename_component(model_name ${path} NAME_WE)
  list(APPEND BUILTIN_MODEL_ARGS "${model_name}=${path}")
endforeach()
set(BUILTIN_MODELS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/io/builtin_models_data.hpp)
string(JOIN "|" BUILTIN_MODEL_LIST ${BUILTIN_MODEL_ARGS})
add_custom_command(
  OUTPUT ${BUILTIN_MODELS_HEADER}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${BUILTIN_MODELS_HEADER}" "-DMODELS=${BUILTIN_MODEL_LIST}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_models.cmake
  DEPENDS ${BUILTIN_MODEL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_models.cmake
  COMMENT "Embedding built-in models"
  VERBATIM)  # the model list is joined by '|', which a shell would read as a pipe

add_library(girdle_lib ${GIRDLE_SOURCES} ${BUILTIN_MODELS_HEADER})
# Position-independent so that the Python extension module can link the static library.
set_target_properties(girdle_lib PROPERTIES OUTPUT_NAME girdle POSITION_INDEPENDENT_CODE ON)
target_include_directories(girdle_lib
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/girdle>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(girdle_lib PRIVATE -Wall -Wextra -Wpedantic)
# Dispatches over a closed set of kinds are switches without a default (obstacle solids,
# objectives, joint types and steps): in these files a forgotten kind is a compile error
# (docs/contributing.md).
set_source_files_properties(
  geometry/obstacle_solid.cpp geometry/path_collision.cpp io/model_reader.cpp io/osim_joint_reader.cpp
  multibody/joint_coordinates.cpp multibody/joint_coordinate_inverse.cpp optim/objective_kind.cpp optim/sharing_nlp.cpp
  PROPERTIES COMPILE_OPTIONS -Werror=switch)
target_link_libraries(girdle_lib
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp pugixml::pugixml girdle_suitesparse PkgConfig::IPOPT PkgConfig::FCL LAPACK::LAPACK)
# FCL segment/solid collision checks (geometry/path_collision.cpp).
target_compile_definitions(girdle_lib PUBLIC GIRDLE_WITH_FCL)
# For the tests (model files of the source tree); not part of the installed package.
target_compile_definitions(girdle_lib PUBLIC $<BUILD_INTERFACE:GIRDLE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}">)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(girdle ${CLI_SOURCES})
target_link_libraries(girdle PRIVATE girdle_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(girdle PRIVATE GIRDLE_VERSION="${PROJECT_VERSION}")
target_compile_options(girdle PRIVATE -Wall -Wextra -Wpedantic)

install(TARGETS girdle RUNTIME DESTINATION bin)
include(cmake/install_package.cmake)  # the C++ library, its headers and find_package(girdle)
if(GIRDLE_BUILD_PYTHON)
  # Debian's interpreter, for which python3-numpy and python3-pytest are installed; a
  # python3 found earlier on PATH (pyenv, a venv) may lack them. -DPython3_EXECUTABLE=...
  # overrides. Found here rather than in python/ so that tests/ sees Python3_EXECUTABLE.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  add_subdirectory(python)
endif()
if(GIRDLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GIRDLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GIRDLE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
