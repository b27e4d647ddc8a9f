find_package(GTest REQUIRED)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(girdle_tests ${TEST_SOURCES})
target_link_libraries(girdle_tests PRIVATE girdle_testing GTest::gtest GTest::gtest_main)
target_compile_definitions(girdle_tests PRIVATE GIRDLE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
include(GoogleTest)
gtest_discover_tests(girdle_tests DISCOVERY_TIMEOUT 60)

# Time limits of the long script tests, scaled for slow builds (scripts/sanitize.sh sets 4:
# ASan and UBSan make the population solve about three times slower).
set(GIRDLE_TEST_TIMEOUT_SCALE 1 CACHE STRING "factor on the long tests' time limits")
function(girdle_test_timeout name seconds)
  math(EXPR scaled "${seconds} * ${GIRDLE_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${scaled})
endfunction()
# The command-line tool is tested through its real binary.
add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh $<TARGET_FILE:girdle> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_outputs_tests.sh $<TARGET_FILE:girdle> ${CMAKE_SOURCE_DIR})
# The report and the 3-D view in a real browser (Debian's chromium, headless); skipped (77) only
# when chromium cannot run at all. The screenshots stay in the build folder for a look.
add_test(NAME report_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/run_browser_test.sh $<TARGET_FILE:girdle>
         ${CMAKE_BINARY_DIR}/report-screenshot.png ${CMAKE_BINARY_DIR}/view-shots)
set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77)
girdle_test_timeout(report_browser 600)
# The Python module: one ctest per pytest file (they run in parallel), against the build tree.
if(GIRDLE_BUILD_PYTHON)
  set(python_test_env
    PYTHONPATH=${CMAKE_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
    GIRDLE_CLI=$<TARGET_FILE:girdle> GIRDLE_SOURCE_DIR=${CMAKE_SOURCE_DIR}
    GIRDLE_BUILD_DIR=${CMAKE_BINARY_DIR} GIRDLE_CMAKE=${CMAKE_COMMAND}
    GIRDLE_INSTALL_PREFIX=${CMAKE_INSTALL_PREFIX} GIRDLE_PYTHON_INSTALL_DIR=${GIRDLE_PYTHON_INSTALL_DIR})
  file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test ${PYTHON_TESTS})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python_${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test})
    set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_test_env}")
  endforeach()
endif()
# The installed C++ package works for a user's own project (examples/cpp).
add_test(NAME cpp_install_example COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
# `girdle study`: plan, worker processes, statuses, resume after a kill, merge, sensitivity.
add_test(NAME study_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/run_study_tests.sh $<TARGET_FILE:girdle>)
girdle_test_timeout(study_cli 600)
# A 4-subject Slurm job array on a single-node Slurm started by the test (munge, slurmctld,
# slurmd on localhost) against a local 2-worker run; skipped (77) with a message only when
# Slurm cannot start here.
add_test(NAME study_slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study/run_slurm_test.sh $<TARGET_FILE:girdle>)
set_tests_properties(study_slurm PROPERTIES SKIP_RETURN_CODE 77)
girdle_test_timeout(study_slurm 600)
# The stdlib-only test scripts run under the Python the module uses, or any python3.
if(Python3_EXECUTABLE)
  set(script_python ${Python3_EXECUTABLE})
else()
  set(script_python python3)
endif()
# Scripts that need numpy run under Debian's interpreter (python3-numpy, scripts/setup-debian.sh)
# unless the module's interpreter is set: a python3 found first on the PATH may lack numpy.
if(Python3_EXECUTABLE)
  set(numpy_python ${Python3_EXECUTABLE})
elseif(EXISTS /usr/bin/python3)
  set(numpy_python /usr/bin/python3)
else()
  set(numpy_python python3)
endif()
# The independent OpenSim forward-kinematics evaluator (validation/osim_forward_kinematics.py,
# issue 20) against OpenSim's own IK of the thoracoscapular model: the PointConstraint AC closes
# to IK's accuracy with OpenSim's conventions and opens by millimetres to centimetres with any
# one of them wrong; analytic cases of every joint type, SIMM's spline, the degree rules; its marker
# tables through `girdle subject fit` and `girdle motion markers`.
add_test(NAME osim_forward_kinematics COMMAND ${numpy_python} ${CMAKE_CURRENT_SOURCE_DIR}/thoracoscapular/run_forward_kinematics.py
         ${CMAKE_SOURCE_DIR} $<TARGET_FILE:girdle>)
girdle_test_timeout(osim_forward_kinematics 300)
# Hostile inputs (issue 18): every file of tests/data/hostile/ through its command: no crash,
# bounded, a clear error naming the file, nothing left behind, no silent acceptance.
add_test(NAME hostile_corpus COMMAND ${script_python} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/run_corpus.py
         $<TARGET_FILE:girdle> ${CMAKE_SOURCE_DIR})
girdle_test_timeout(hostile_corpus 900)
# Determinism (issue 18): repeated solves and worker counts give byte-identical results.
add_test(NAME determinism COMMAND ${script_python} ${CMAKE_CURRENT_SOURCE_DIR}/determinism/run_determinism.py
         $<TARGET_FILE:girdle> ${CMAKE_SOURCE_DIR})
girdle_test_timeout(determinism 600)
# Population regression (issue 18): 100 subjects of seed 002 on 2 workers, none failed, peaks
# as stored (tests/data/population/seed002_100.csv; --update regenerates it).
add_test(NAME population_regression COMMAND ${script_python} ${CMAKE_CURRENT_SOURCE_DIR}/study/run_population_regression.py
         $<TARGET_FILE:girdle> ${CMAKE_SOURCE_DIR})
girdle_test_timeout(population_regression 900)
