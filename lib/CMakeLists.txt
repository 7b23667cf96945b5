# SPDX-License-Identifier: GPL-3.0-or-later
# liblp: the modules (core, the models, compare, animate, the runner and the
# experiment) as one shared library with the public API of include/lp/lp.h.
# The modules stay static libraries in their folders (lp and the tests link
# those); their objects are built PIC with hidden visibility and linked into
# liblp here, with the third-party libraries each one links, so that liblp
# exports the names lp.h declares and nothing else (ctest api.exports).
set(LP_LIBRARY_PARTS lp_core lp_reduced lp_multibody lp_compare lp_animate lp_runner
                     lp_experiment)
add_library(liblp SHARED api_core.c api_sweep.c api_experiment.c)
foreach(part ${LP_LIBRARY_PARTS})
  target_sources(liblp PRIVATE $<TARGET_OBJECTS:${part}>)
  target_include_directories(liblp
                             PRIVATE $<TARGET_PROPERTY:${part},INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(
    liblp PRIVATE "$<FILTER:$<TARGET_PROPERTY:${part},INTERFACE_LINK_LIBRARIES>,EXCLUDE,^lp_>")
endforeach()
target_include_directories(liblp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Calls between liblp's own functions bind inside it (no PLT), as in a static build.
target_link_options(liblp PRIVATE -Wl,-Bsymbolic-functions)
set_target_properties(liblp PROPERTIES OUTPUT_NAME lp VERSION ${LP_VERSION}
                                       SOVERSION ${LP_SOVERSION} EXPORT_NAME lp)

# cmake --install: the library, its header, pkg-config and CMake package files.
install(TARGETS liblp EXPORT looping-pendulum-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_COMPONENT Development)
install(FILES ${PROJECT_SOURCE_DIR}/include/lp/lp.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lp)
# The .pc file finds the prefix from where it lies, so a moved prefix works.
file(RELATIVE_PATH LP_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(looping-pendulum.pc.in ${CMAKE_CURRENT_BINARY_DIR}/looping-pendulum.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/looping-pendulum.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/looping-pendulum)
install(EXPORT looping-pendulum-targets NAMESPACE looping-pendulum:: DESTINATION ${cmake_dir})
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/looping-pendulumConfigVersion.cmake
                                 VERSION ${LP_VERSION} COMPATIBILITY SameMajorVersion)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/looping-pendulumConfig.cmake
     "include(\${CMAKE_CURRENT_LIST_DIR}/looping-pendulum-targets.cmake)\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/looping-pendulumConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/looping-pendulumConfigVersion.cmake DESTINATION ${cmake_dir})
