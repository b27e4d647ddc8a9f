# girdle_layer(NAME [LAYERS lower ...] [LIBRARIES lib ...]): the folder NAME/ as an object
# library girdle_NAME that sees its own headers and those of the LAYERS it declares, and no
# other: its include path is a folder of links made here (build/layers/NAME/), one per
# visible folder, so `#include "optim/..."` in multibody/ fails to compile. The declared
# layers' own visible folders come with them (their includes are PUBLIC). LIBRARIES are the
# third-party targets the folder's sources include. Appends NAME to GIRDLE_LAYERS.
function(girdle_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LAYERS;LIBRARIES")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${name}/*.cpp)
  add_library(girdle_${name} OBJECT ${sources})
  set(view ${CMAKE_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${view})
  if(NOT EXISTS ${view}/${name})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${name} ${view}/${name} SYMBOLIC)
  endif()
  target_include_directories(girdle_${name} PUBLIC ${view})
  set(layer_targets "")
  foreach(lower ${arg_LAYERS})
    if(NOT TARGET girdle_${lower})
      message(FATAL_ERROR "girdle_layer(${name}): layer '${lower}' is not declared before it")
    endif()
    list(APPEND layer_targets girdle_${lower})
  endforeach()
  target_link_libraries(girdle_${name} PUBLIC ${layer_targets} Eigen3::Eigen nlohmann_json::nlohmann_json
                                       PRIVATE ${arg_LIBRARIES})
  set_target_properties(girdle_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # A switch over a closed set of kinds (obstacle solids, objectives, joint types and steps)
  # has no default: a forgotten kind is a compile error (docs/contributing.md).
  target_compile_options(girdle_${name} PRIVATE -Wall -Wextra -Wpedantic -Werror=switch)
  target_compile_definitions(girdle_${name} PUBLIC GIRDLE_WITH_FCL)
  set(GIRDLE_LAYERS ${GIRDLE_LAYERS} ${name} PARENT_SCOPE)
endfunction()
