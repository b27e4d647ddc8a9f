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
# include in turn, found when installing (cmake/install_public_headers.cmake); the rest are a
# layer's internals and stay out of the install.
install(CODE "set(GIRDLE_SOURCE \"${CMAKE_SOURCE_DIR}\")
set(GIRDLE_LAYERS \"${GIRDLE_LAYERS}\")
set(GIRDLE_INCLUDE_DESTINATION \"${CMAKE_INSTALL_INCLUDEDIR}/girdle\")" COMPONENT cpp)
install(SCRIPT ${CMAKE_CURRENT_LIST_DIR}/install_public_headers.cmake COMPONENT cpp)
set(GIRDLE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/girdle)
install(EXPORT girdleTargets NAMESPACE girdle:: DESTINATION ${GIRDLE_CMAKE_DIR} COMPONENT cpp)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/girdleConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/girdleConfig.cmake INSTALL_DESTINATION ${GIRDLE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/girdleConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/girdleConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/girdleConfigVersion.cmake
        DESTINATION ${GIRDLE_CMAKE_DIR} COMPONENT cpp)
