configure_file(${CMAKE_CURRENT_SOURCE_DIR}/sdomain_version.h.in
               ${PROJECT_BINARY_DIR}/generated/sdomain_version.h @ONLY)

# The sub-commands (cmd_*.cpp, one per command) register themselves from static
# initialisers, so they are linked into the executable directly (a static library would
# drop them).
# They form an object library so that other front ends (fuzz targets, the Python
# module) get every command too.
file(GLOB SDOMAIN_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(sdomain_cli OBJECT command.cpp common.cpp ${SDOMAIN_COMMANDS})
target_link_libraries(sdomain_cli PUBLIC sdomain::engine PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(sdomain_cli PRIVATE -Wall -Wextra)
set_target_properties(sdomain_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(sdomain main.cpp $<TARGET_OBJECTS:sdomain_cli>)
target_compile_options(sdomain PRIVATE -Wall -Wextra)
# A short command is mostly process start: the dynamic loader relocating libginac and
# libcln costs ~7 ms of a ~15 ms `sdomain ilaplace`. Linked fully static the CLI starts in
# ~4.5 ms (issue 4's whole-command target). The library, the Python module and the fuzz
# targets keep the shared GiNaC; the sanitizer build keeps it too.
option(SDOMAIN_STATIC_CLI "Link the sdomain executable statically (GiNaC, CLN, GMP, C++ and C runtime)" ON)
find_library(SDOMAIN_GINAC_STATIC NAMES libginac.a)
find_library(SDOMAIN_CLN_STATIC NAMES libcln.a)
find_library(SDOMAIN_GMP_STATIC NAMES libgmp.a)
if(SDOMAIN_STATIC_CLI AND NOT SDOMAIN_SANITIZE AND NOT SDOMAIN_FUZZ AND SDOMAIN_GINAC_STATIC
   AND SDOMAIN_CLN_STATIC AND SDOMAIN_GMP_STATIC)
  target_include_directories(sdomain PRIVATE $<TARGET_PROPERTY:sdomain_engine,INTERFACE_INCLUDE_DIRECTORIES>)
  add_dependencies(sdomain sdomain_engine)
  target_link_libraries(sdomain PRIVATE $<TARGET_FILE:sdomain_engine> ${SDOMAIN_GINAC_STATIC}
                        ${SDOMAIN_CLN_STATIC} ${SDOMAIN_GMP_STATIC})
  target_link_options(sdomain PRIVATE -static)
  message(STATUS "sdomain CLI: linked statically")
else()
  target_link_libraries(sdomain PRIVATE sdomain::engine)
endif()
set_target_properties(sdomain PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
