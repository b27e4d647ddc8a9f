find_package(GTest REQUIRED)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(girdle_tests ${TEST_SOURCES})
target_link_libraries(girdle_tests PRIVATE girdle_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(girdle_tests PRIVATE GIRDLE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
include(GoogleTest)
gtest_discover_tests(girdle_tests DISCOVERY_TIMEOUT 60)
# The command-line tool is tested through its real binary.
add_test(NAME cli_tests COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh $<TARGET_FILE:girdle> ${CMAKE_SOURCE_DIR})
# The report in a real browser (Debian's chromium, headless); skipped (77) only when chromium
# cannot run at all. The screenshot stays in the build folder for a look.
add_test(NAME report_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/run_browser_test.sh $<TARGET_FILE:girdle>
         ${CMAKE_BINARY_DIR}/report-screenshot.png)
set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
