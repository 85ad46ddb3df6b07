# libFuzzer targets (clang: configure with CC=clang CXX=clang++ -DNSS_FUZZ=ON; see run-fuzzers.sh).
foreach(t fuzz_motive_csv fuzz_c3d fuzz_skill_file fuzz_object_library fuzz_project fuzz_urdf fuzz_task)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE nss_solver)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
