# Benchmarks: built with the project, run by hand (never by CTest).
#   build/tests/bench/bench_core
file(GLOB SDOMAIN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${SDOMAIN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE sdomain::engine)
  target_compile_definitions(${name} PRIVATE SDOMAIN_BIN_PATH="$<TARGET_FILE:sdomain>")
endforeach()
