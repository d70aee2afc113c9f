# The clairvoyant optimum of bench_optimum (bench/optimum/).
if(FLEETPLAN_BUILD_BENCH)
  fleetplan_add_test(bench_optimum_test
    SOURCES optimum_test.cc
    LIBS fleetplan_optimum)
endif()
