# Benchmarks: separate executables (not part of ctest), each prints its figures beside a baseline.
foreach(b bench_motive_parse bench_model_selection)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE nss_model)
  nss_warnings(${b})
endforeach()
