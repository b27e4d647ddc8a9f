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

# One target per folder (a layer), each with the layers and libraries it uses declared; a
# header of a layer that is not declared cannot be found, so a wrong-way include fails to
# build (cmake/girdle_layer.cmake). Lowest first.
include(cmake/girdle_layer.cmake)
girdle_layer(multibody LIBRARIES girdle_suitesparse)
girdle_layer(geometry LAYERS multibody LIBRARIES PkgConfig::FCL)
girdle_layer(muscles LAYERS geometry multibody)
girdle_layer(io LAYERS geometry multibody muscles LIBRARIES yaml-cpp pugixml::pugixml)
girdle_layer(motion LAYERS io multibody)
girdle_layer(optim LAYERS geometry motion multibody muscles LIBRARIES PkgConfig::IPOPT LAPACK::LAPACK girdle_suitesparse)
girdle_layer(emg LAYERS io motion)
girdle_layer(report LAYERS geometry io motion multibody muscles optim)
girdle_layer(variants LAYERS io motion multibody muscles optim LIBRARIES PkgConfig::FCL yaml-cpp)
girdle_layer(study LAYERS io motion report variants LIBRARIES yaml-cpp)
girdle_layer(subject LAYERS geometry io motion multibody muscles variants)
girdle_layer(pipeline LAYERS io motion multibody muscles optim report variants)
target_sources(girdle_io PRIVATE ${BUILTIN_MODELS_HEADER})
target_include_directories(girdle_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The library the front-ends (cli/, python/) and users link: every layer in one archive.
add_library(girdle_lib STATIC)
foreach(layer ${GIRDLE_LAYERS})
  target_sources(girdle_lib PRIVATE $<TARGET_OBJECTS:girdle_${layer}>)
endforeach()
# Position-independent so that the Python extension module can link the static library.
set_target_properties(girdle_lib PROPERTIES OUTPUT_NAME girdle POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE CXX)
target_include_directories(girdle_lib
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/girdle>)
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
# Fixtures the tests and benchmarks share (not part of the library or its install).
if(GIRDLE_BUILD_TESTS OR GIRDLE_BUILD_BENCH)
  file(GLOB TESTING_SOURCES CONFIGURE_DEPENDS tests/fixtures/*.cpp)
  add_library(girdle_testing STATIC ${TESTING_SOURCES})
  target_link_libraries(girdle_testing PUBLIC girdle_lib)
  target_compile_options(girdle_testing PRIVATE -Wall -Wextra -Wpedantic)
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
