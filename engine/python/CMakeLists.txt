# The Python module: build/python/sdomain/ (the package) with _sdomain*.so inside.
# Built for Debian's /usr/bin/python3, the interpreter Debian's Jupyter runs.
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found: the Python module is not built")
  return()
endif()
# one bind_*.cpp per concept (binding.h); they register themselves with module.cpp
file(GLOB SDOMAIN_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_sdomain MODULE NO_EXTRAS ${SDOMAIN_PYTHON_SOURCES} $<TARGET_OBJECTS:sdomain_cli>)
target_link_libraries(_sdomain PRIVATE sdomain::engine)
target_include_directories(_sdomain PRIVATE ${PROJECT_SOURCE_DIR}/engine)
set(SDOMAIN_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/sdomain)
# the engine is compiled with default visibility: the bindings too, so that both see one
# copy of every inline function and its statics (hidden ones made the engine misread
# rules: "no transform rule covers Heaviside(t - T)" in-process, issue 18)
set_target_properties(_sdomain PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SDOMAIN_PYTHON_DIR}
                      CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF)
file(GLOB SDOMAIN_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdomain/*.py)
foreach(f ${SDOMAIN_PYTHON_FILES})
  add_custom_command(TARGET _sdomain POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SDOMAIN_PYTHON_DIR}/)
endforeach()
# the package's .py files also when only they changed (no relink of _sdomain)
add_custom_target(sdomain_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${SDOMAIN_PYTHON_FILES} ${SDOMAIN_PYTHON_DIR}/
  DEPENDS _sdomain ${SDOMAIN_PYTHON_FILES})
set(SDOMAIN_PYTHON_PATH ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")

# `cmake --install`: the package into <prefix>/lib/python3.X/dist-packages/sdomain, a folder
# Debian's python3 searches for the prefixes /usr/local (the default) and /usr.
set(SDOMAIN_PYTHON_INSTALL_DIR "lib/python3.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS _sdomain LIBRARY DESTINATION ${SDOMAIN_PYTHON_INSTALL_DIR}/sdomain)
install(FILES ${SDOMAIN_PYTHON_FILES} DESTINATION ${SDOMAIN_PYTHON_INSTALL_DIR}/sdomain)
