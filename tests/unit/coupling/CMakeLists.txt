# The hybrid's band (handovers, conservation, restart, automatic placement); the driver's schedule, checkpoint rules
# and output table.
shaker_unit_test(test_coupling SOURCES
  test_hybrid.cpp
  test_auto_band.cpp
  test_schedule.cpp
  test_checkpoint_rules.cpp
  test_output.cpp
  LIBS shaker::coupling)
target_compile_definitions(test_coupling PRIVATE
  SHAKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHAKER_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SHAKER_OUTPUT_PAGE="${PROJECT_SOURCE_DIR}/docs/output.md"
  SHAKER_OUTPUT_PY="${PROJECT_SOURCE_DIR}/studies/shaker_output.py")
