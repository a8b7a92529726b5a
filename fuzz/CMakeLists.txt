# libFuzzer targets; configure with -DCMAKE_CXX_COMPILER=clang++ -DTABULA_BUILD_FUZZERS=ON.
add_executable(fuzz_pddl_parser pddl_parser_fuzz.cpp)
target_compile_options(fuzz_pddl_parser PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_pddl_parser PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_pddl_parser PRIVATE tabula::pddl)
