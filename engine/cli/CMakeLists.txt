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
target_link_libraries(sdomain PRIVATE sdomain::engine)
target_compile_options(sdomain PRIVATE -Wall -Wextra)
set_target_properties(sdomain PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
