# libFuzzer targets; configure with -DCMAKE_CXX_COMPILER=clang++ -DTABULA_BUILD_FUZZERS=ON.
function(tabula_add_fuzzer name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

tabula_add_fuzzer(fuzz_pddl_parser pddl_parser_fuzz.cpp tabula::pddl)
tabula_add_fuzzer(fuzz_scene_reader scene_reader_fuzz.cpp tabula::scene)
tabula_add_fuzzer(fuzz_cli_options cli_options_fuzz.cpp tabula_cli)
tabula_add_fuzzer(fuzz_cloud_reader cloud_reader_fuzz.cpp tabula::perception)
