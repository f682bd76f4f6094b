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
pybind11_add_module(_sdomain MODULE NO_EXTRAS module.cpp $<TARGET_OBJECTS:sdomain_cli>)
target_link_libraries(_sdomain PRIVATE sdomain::engine)
target_include_directories(_sdomain PRIVATE ${PROJECT_SOURCE_DIR}/engine)
set(SDOMAIN_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/sdomain)
set_target_properties(_sdomain PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SDOMAIN_PYTHON_DIR})
add_custom_command(TARGET _sdomain POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/sdomain/__init__.py
          ${SDOMAIN_PYTHON_DIR}/__init__.py)
set(SDOMAIN_PYTHON_PATH ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
