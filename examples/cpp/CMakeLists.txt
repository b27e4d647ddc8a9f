# A user's analysis program against the installed girdle package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=<girdle's install prefix>
cmake_minimum_required(VERSION 3.25)
project(girdle_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(girdle 0.1 REQUIRED)
add_executable(abduction_summary abduction_summary.cpp)
target_link_libraries(abduction_summary PRIVATE girdle::girdle)
