find_package(doctest REQUIRED)
include(doctest)

# Unit tests mirror engine/: tests/<area>/*_test.cpp, one binary.
file(GLOB_RECURSE SDOMAIN_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER SDOMAIN_TEST_SOURCES EXCLUDE REGEX "/(bench|fuzz)/")
# The CLI's commands are linked in too (tests/cli/command_test.cpp runs cli::run in-process).
add_executable(sdomain_tests main.cpp ${SDOMAIN_TEST_SOURCES} $<TARGET_OBJECTS:sdomain_cli>)
target_link_libraries(sdomain_tests PRIVATE sdomain::engine doctest::doctest Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
target_include_directories(sdomain_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/engine)
target_compile_definitions(sdomain_tests PRIVATE
  SDOMAIN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}"
  SDOMAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(sdomain_tests)

# Tests that run the built CLI (golden JSON fields, errors, round trips through SymPy,
# the course's worked examples) are Python scripts on Debian's own interpreter.
find_program(SDOMAIN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SDOMAIN_PYTHON)
  find_program(SDOMAIN_PYTHON NAMES python3 REQUIRED)
endif()
set(SDOMAIN_BIN $<TARGET_FILE:sdomain>)
# Every tests/cli/test_<name>.py is the CTest test cli.<name>.
file(GLOB SDOMAIN_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.py)
foreach(script ${SDOMAIN_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  if(name STREQUAL "cli")
    set(name golden)
  endif()
  add_test(NAME cli.${name} COMMAND ${SDOMAIN_PYTHON} ${script} ${SDOMAIN_BIN})
endforeach()
add_test(NAME cli.tour COMMAND ${SDOMAIN_BIN} tour)
# The SymPy half of the printing property test: the texts printed by
# tests/core/print_round_trip_test.cpp must be read by sympify as the same functions.
add_test(NAME core.print_round_trip_sympy
         COMMAND ${SDOMAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/core/print_round_trip_sympy.py
                 $<TARGET_FILE:sdomain_tests>)
file(GLOB SDOMAIN_CASE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.json)
foreach(cases ${SDOMAIN_CASE_FILES})
  get_filename_component(name ${cases} NAME_WE)
  add_test(NAME cases.${name}
           COMMAND ${SDOMAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_cases.py
                   --bin ${SDOMAIN_BIN} --verbose ${cases})
endforeach()

if(SDOMAIN_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SDOMAIN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# The installed package works for a consumer project (find_package(sdomain)).
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/package-test
                 -DPYTHON=$<IF:$<TARGET_EXISTS:_sdomain>,${SDOMAIN_PYTHON},>
                 -DPYTHON_DIR=${SDOMAIN_PYTHON_INSTALL_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
set_tests_properties(package.consumer PROPERTIES TIMEOUT 600)

# The Python module and the notebooks (Debian's python3, the build's module).
if(TARGET _sdomain)
  # one CTest per tests/python/test_NAME.py: python.NAME
  file(GLOB SDOMAIN_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test ${SDOMAIN_PYTHON_TESTS})
    get_filename_component(name ${test} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME python.${name} COMMAND ${SDOMAIN_PYTHON} ${test})
    set_tests_properties(python.${name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${SDOMAIN_PYTHON_PATH};SDOMAIN_BIN=$<TARGET_FILE:sdomain>")
  endforeach()
endif()
if(TARGET _sdomain)
  add_test(NAME python.notebooks
           COMMAND ${SDOMAIN_PYTHON} -Xfrozen_modules=off ${CMAKE_CURRENT_SOURCE_DIR}/notebooks/run_notebooks.py
                   ${PROJECT_SOURCE_DIR}/notebooks)
  set_tests_properties(python.notebooks PROPERTIES
    ENVIRONMENT "PYTHONPATH=${SDOMAIN_PYTHON_PATH};PYDEVD_DISABLE_FILE_VALIDATION=1" TIMEOUT 900)
endif()
