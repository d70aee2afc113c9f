# The workload generator and lower bound of bench_workload (bench/workload/).
if(FLEETPLAN_BUILD_BENCH)
  fleetplan_add_test(bench_workload_test
    SOURCES workload_test.cc lower_bound_test.cc
    LIBS fleetplan_workload)
endif()
