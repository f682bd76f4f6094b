find_package(doctest REQUIRED)
include(doctest)

# Unit tests mirror engine/: tests/<area>/*_test.cpp, one binary.
file(GLOB_RECURSE SDOMAIN_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER SDOMAIN_TEST_SOURCES EXCLUDE REGEX "/(bench|fuzz)/")
add_executable(sdomain_tests main.cpp ${SDOMAIN_TEST_SOURCES})
target_link_libraries(sdomain_tests PRIVATE sdomain::engine doctest::doctest Eigen3::Eigen)
target_include_directories(sdomain_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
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
add_test(NAME cli.golden COMMAND ${SDOMAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py ${SDOMAIN_BIN})
add_test(NAME cli.round_trip COMMAND ${SDOMAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_round_trip.py ${SDOMAIN_BIN})
add_test(NAME cli.stability COMMAND ${SDOMAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_stability.py ${SDOMAIN_BIN})
add_test(NAME cli.tour COMMAND ${SDOMAIN_BIN} tour)
file(GLOB SDOMAIN_CASE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.json)
foreach(cases ${SDOMAIN_CASE_FILES})
  get_filename_component(name ${cases} NAME_WE)
  add_test(NAME cases.${name}
           COMMAND ${SDOMAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cases/check_cases.py
                   --bin ${SDOMAIN_BIN} --verbose ${cases})
endforeach()

if(SDOMAIN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
