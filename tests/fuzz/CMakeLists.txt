# libFuzzer targets (configure with CXX=clang++ -DSDOMAIN_FUZZ=ON); run them with
# tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS. Seed corpora live in tests/fuzz/corpus/.
add_executable(fuzz_parser fuzz_parser.cpp)
target_link_libraries(fuzz_parser PRIVATE sdomain::engine)
target_link_options(fuzz_parser PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_commands fuzz_commands.cpp $<TARGET_OBJECTS:sdomain_cli>)
target_link_libraries(fuzz_commands PRIVATE sdomain::engine)
target_include_directories(fuzz_commands PRIVATE ${PROJECT_SOURCE_DIR}/engine)
target_link_options(fuzz_commands PRIVATE -fsanitize=fuzzer)
