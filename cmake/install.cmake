# Installing sdomain: the CLI, the library, the public headers (include/sdomain/...), the
# rules, a CMake package (find_package(sdomain) -> sdomain::engine) and a pkg-config file.
include(CMakePackageConfigHelpers)

install(TARGETS sdomain RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sdomain_engine EXPORT sdomainTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sdomain)
foreach(h ${SDOMAIN_PUBLIC_HEADERS})
  get_filename_component(dir ${h} DIRECTORY)
  if(dir STREQUAL "sdomain") # the umbrella header: include/sdomain/sdomain.h
    set(dir "")
  endif()
  install(FILES ${PROJECT_SOURCE_DIR}/engine/${h}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sdomain/${dir})
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/generated/sdomain_version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sdomain)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/rules/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sdomain/rules
        PATTERN "README.md" EXCLUDE)

install(EXPORT sdomainTargets NAMESPACE sdomain::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdomain)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sdomainConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sdomainConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdomain)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sdomainConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sdomainConfig.cmake ${PROJECT_BINARY_DIR}/sdomainConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdomain)

configure_file(${PROJECT_SOURCE_DIR}/cmake/sdomain.pc.in ${PROJECT_BINARY_DIR}/sdomain.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/sdomain.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
