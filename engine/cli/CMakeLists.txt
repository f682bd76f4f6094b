configure_file(${CMAKE_CURRENT_SOURCE_DIR}/sdomain_version.h.in
               ${PROJECT_BINARY_DIR}/generated/sdomain_version.h @ONLY)

# The sub-commands (cmd_*.cpp, one per command) register themselves from static
# initialisers, so they are linked into the executable directly (a static library would
# drop them).
file(GLOB SDOMAIN_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(sdomain main.cpp command.cpp common.cpp ${SDOMAIN_COMMANDS})
target_link_libraries(sdomain PRIVATE sdomain::engine)
target_compile_options(sdomain PRIVATE -Wall -Wextra)
set_target_properties(sdomain PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
