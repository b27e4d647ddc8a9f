# `cmake --install` of the C++ library for analysis code: lib/libgirdle.a, the public
# headers under include/girdle/<folder>/ (below), and lib/cmake/girdle/ so that a user's project
# does find_package(girdle) and target_link_libraries(app PRIVATE girdle::girdle).
# The library is static: its private dependencies (Ipopt, FCL, CHOLMOD, yaml-cpp, pugixml)
# are linked into the user's program, so girdleConfig.cmake finds them again.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

set_target_properties(girdle_lib PROPERTIES EXPORT_NAME girdle)
set_target_properties(girdle_suitesparse PROPERTIES EXPORT_NAME suitesparse)
install(TARGETS girdle_lib girdle_suitesparse EXPORT girdleTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT cpp)
# The public headers: those the front-ends (cli/, python/, examples/) include, and what they
# include in turn; the rest are a layer's internals and stay out of the install.
set(queue "")
file(GLOB front_ends cli/*.cpp cli/*.hpp python/*.cpp examples/cpp/*.cpp)
list(APPEND queue ${front_ends})
set(public_headers "")
while(queue)
  list(POP_FRONT queue file)
  file(STRINGS ${file} includes REGEX "^#include \"[a-z_]+/[a-z_0-9]+\\.hpp\"")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
    string(REGEX REPLACE "/.*" "" folder "${header}")
    if(folder IN_LIST GIRDLE_LAYERS AND NOT header IN_LIST public_headers AND EXISTS ${CMAKE_SOURCE_DIR}/${header})
      list(APPEND public_headers ${header})
      list(APPEND queue ${CMAKE_SOURCE_DIR}/${header})
    endif()
  endforeach()
endwhile()
foreach(header ${public_headers})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/girdle/${folder} COMPONENT cpp)
endforeach()
set(GIRDLE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/girdle)
install(EXPORT girdleTargets NAMESPACE girdle:: DESTINATION ${GIRDLE_CMAKE_DIR} COMPONENT cpp)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/girdleConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/girdleConfig.cmake INSTALL_DESTINATION ${GIRDLE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/girdleConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/girdleConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/girdleConfigVersion.cmake
        DESTINATION ${GIRDLE_CMAKE_DIR} COMPONENT cpp)
