# End-to-end tests of the shaker executable (exit codes, messages, files).
add_test(NAME cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env SHAKER=$<TARGET_FILE:shaker> SRC=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh)
set_tests_properties(cli_end_to_end PROPERTIES LABELS unit TIMEOUT 300)

# The paper studies end to end on short runs (python scripts included).
add_test(NAME studies_smoke
  COMMAND ${CMAKE_COMMAND} -E env SHAKER=$<TARGET_FILE:shaker> SRC=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/studies_smoke.sh)
set_tests_properties(studies_smoke PROPERTIES LABELS unit TIMEOUT 600)

# The automatic hybrid band through the CLI (placement written out, resume mid-pilot).
add_test(NAME auto_band_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env SHAKER=$<TARGET_FILE:shaker> SRC=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/auto_band_test.sh)
set_tests_properties(auto_band_end_to_end PROPERTIES LABELS unit TIMEOUT 300)

# Output paths, locks, signals inside advances, checkpoint integrity (exit codes, files left).
add_test(NAME io_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env SHAKER=$<TARGET_FILE:shaker> SRC=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/io_test.sh)
set_tests_properties(io_end_to_end PROPERTIES LABELS unit TIMEOUT 300)

# Every command-line message, the default output name and --stop-after.
add_test(NAME cli_messages
  COMMAND ${CMAKE_COMMAND} -E env SHAKER=$<TARGET_FILE:shaker> SRC=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_messages_test.sh)
set_tests_properties(cli_messages PROPERTIES LABELS unit TIMEOUT 120)
