# DSMC validation against literature oracles and against MD (ctest -L validation): minutes.
find_package(Threads REQUIRED)  # the convergence test runs its independent replicas on all cores
add_executable(validate_dsmc
  validate_dsmc_cooling.cpp
  validate_dsmc_equilibrium.cpp
  validate_dsmc_convergence.cpp)
target_link_libraries(validate_dsmc PRIVATE shaker::kinetic shaker::coupling shaker::md shaker::core Threads::Threads
                      GSL::gsl GTest::gtest GTest::gtest_main shaker_warnings)
gtest_discover_tests(validate_dsmc DISCOVERY_TIMEOUT 60 PROPERTIES LABELS validation TIMEOUT 3600)

# The reference case in dsmc mode beside MD (a measurement for docs/dsmc_results.md §4, not a test).
add_executable(dsmc_reference_case dsmc_reference_case.cpp)
target_link_libraries(dsmc_reference_case PRIVATE shaker::kinetic shaker::coupling shaker::md shaker::core
                      GSL::gsl hdf5::hdf5 shaker_warnings)

# One run of the convergence test's driven bed with free knobs (side measurements in docs/dsmc_results.md).
add_executable(dsmc_bed_probe dsmc_bed_probe.cpp)
target_link_libraries(dsmc_bed_probe PRIVATE shaker::kinetic shaker::core shaker_warnings)
