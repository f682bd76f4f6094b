cmake_minimum_required(VERSION 3.18)
project(sdomain VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact s-domain engine for classical control analysis")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SDOMAIN_BUILD_TESTS "Build the doctest suite" ON)
option(SDOMAIN_BUILD_BENCH "Build the benchmarks in tests/bench" ON)
option(SDOMAIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SDOMAIN_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang; implies sanitizers)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8 cln)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

if(SDOMAIN_SANITIZE OR SDOMAIN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SDOMAIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SDOMAIN_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The engine library. Every area adds its sources from engine/<area>/CMakeLists.txt.
add_library(sdomain_engine STATIC)
add_library(sdomain::engine ALIAS sdomain_engine)
include(GNUInstallDirs)
target_include_directories(sdomain_engine PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/sdomain>)
target_link_libraries(sdomain_engine PUBLIC PkgConfig::GINAC PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(sdomain_engine PRIVATE -Wall -Wextra)
set_target_properties(sdomain_engine PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME engine)

# Public headers (installed); private ones stay in the source tree.
set(SDOMAIN_PUBLIC_HEADERS "" CACHE INTERNAL "")
function(sdomain_public_headers)
  foreach(h ${ARGN})
    if(IS_ABSOLUTE ${h})
      set(abs ${h})
    else()
      set(abs ${CMAKE_CURRENT_SOURCE_DIR}/${h})
    endif()
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/engine ${abs})
    set(SDOMAIN_PUBLIC_HEADERS ${SDOMAIN_PUBLIC_HEADERS} ${rel} CACHE INTERNAL "")
  endforeach()
endfunction()

set(SDOMAIN_AREAS core render stability laplace response locus blocks frequency design)
foreach(area ${SDOMAIN_AREAS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/engine/${area}/CMakeLists.txt)
    add_subdirectory(engine/${area})
  endif()
endforeach()

# The command-line tool.
add_subdirectory(engine/cli)

# The Python module (pybind11).
option(SDOMAIN_BUILD_PYTHON "Build the Python module" ON)
if(SDOMAIN_BUILD_PYTHON)
  add_subdirectory(engine/python)
endif()

sdomain_public_headers(engine/sdomain/sdomain.h)
include(cmake/install.cmake)

if(SDOMAIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
