file(GLOB SAS_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SAS_BENCH_SOURCES)
  add_executable(sas_bench ${SAS_BENCH_SOURCES})
  target_link_libraries(sas_bench PRIVATE sas::io sas::hull sas::waves sas::strip sas::motion sas::survey sas::risk benchmark::benchmark_main
                                          sas_warnings)
  target_compile_definitions(sas_bench PRIVATE SAS_SOURCE_DIR="${SAS_SOURCE_DIR}")
  if(TARGET sas::roll_advisor)  # the service latency bench (DDS shared memory)
    target_link_libraries(sas_bench PRIVATE sas::roll_advisor sas::dds_common)
  endif()
  # Benchmarks are measured by hand (build/bin/sas_bench); ctest only checks that they run.
  # The database builds (tens of seconds each) and the service evaluation with its shipboard
  # configuration (20 evaluations of seconds each) are left out of the smoke run.
  set(SAS_BENCH_LEFT_OUT "HydroDatabase|ServiceEvaluationDefaultConfig|SupersededEvaluationStops")
  add_test(NAME bench_smoke COMMAND sas_bench --benchmark_min_time=0.01
                                    --benchmark_filter=-${SAS_BENCH_LEFT_OUT})
  set_tests_properties(bench_smoke PROPERTIES LABELS bench)
endif()
