# Run by `cmake --install` (cmake/install_package.cmake sets GIRDLE_SOURCE, GIRDLE_LAYERS and
# GIRDLE_INCLUDE_DESTINATION): installs the headers the front-ends include, and what those
# include, from the source tree as it is now.
cmake_policy(PUSH)
cmake_policy(SET CMP0057 NEW)  # if(... IN_LIST ...) in a script run by install
file(GLOB queue ${GIRDLE_SOURCE}/cli/*.cpp ${GIRDLE_SOURCE}/cli/*.hpp ${GIRDLE_SOURCE}/python/*.cpp
     ${GIRDLE_SOURCE}/examples/cpp/*.cpp)
set(public_headers "")
while(queue)
  list(POP_FRONT queue file)
  file(STRINGS ${file} includes REGEX "^#include \"[a-z_]+/[a-z_0-9]+\\.hpp\"")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
    string(REGEX REPLACE "/.*" "" folder "${header}")
    if(folder IN_LIST GIRDLE_LAYERS AND NOT header IN_LIST public_headers AND EXISTS ${GIRDLE_SOURCE}/${header})
      list(APPEND public_headers ${header})
      list(APPEND queue ${GIRDLE_SOURCE}/${header})
    endif()
  endforeach()
endwhile()
foreach(header ${public_headers})
  get_filename_component(folder ${header} DIRECTORY)
  file(INSTALL ${GIRDLE_SOURCE}/${header} DESTINATION ${CMAKE_INSTALL_PREFIX}/${GIRDLE_INCLUDE_DESTINATION}/${folder})
endforeach()
cmake_policy(POP)
