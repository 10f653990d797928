# The hybrid's band (handovers, conservation, restart); the driver's schedule and checkpoint rules.
shaker_unit_test(test_coupling SOURCES
  test_hybrid.cpp
  test_schedule.cpp
  test_checkpoint_rules.cpp
  LIBS shaker::coupling)
