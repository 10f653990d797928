# End-to-end tests of the shaker executable (exit codes, messages, files).

# A bash script of this folder run against the built shaker (label unit).
function(shaker_script_test name script timeout)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env SHAKER=$<TARGET_FILE:shaker> SRC=${PROJECT_SOURCE_DIR}
            bash ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT ${timeout})
endfunction()

shaker_script_test(cli_end_to_end cli_test.sh 300)

# The paper studies end to end on short runs (python scripts included).
shaker_script_test(studies_smoke studies_smoke.sh 600)

# The automatic hybrid band through the CLI (placement written out, resume mid-pilot).
shaker_script_test(auto_band_end_to_end auto_band_test.sh 300)

# Output paths, locks, signals inside advances, checkpoint integrity (exit codes, files left).
shaker_script_test(io_end_to_end io_test.sh 300)

# Every command-line message, the default output name and --stop-after.
shaker_script_test(cli_messages cli_messages_test.sh 120)

# A fuzz of the scene reader and --set through `shaker check` in-process (test_input_fuzz.cpp):
# 200 fixed-seed cases in the unit label, 20000 in the validation label.
add_executable(test_input_fuzz test_input_fuzz.cpp ${PROJECT_SOURCE_DIR}/app/cli.cpp)
target_include_directories(test_input_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_input_fuzz PRIVATE shaker::coupling shaker::core GTest::gtest GTest::gtest_main shaker_warnings)
target_compile_definitions(test_input_fuzz PRIVATE SHAKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME input_fuzz_short COMMAND ${CMAKE_COMMAND} -E env SHAKER_FUZZ_CASES=200 $<TARGET_FILE:test_input_fuzz>)
set_tests_properties(input_fuzz_short PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME input_fuzz_long COMMAND ${CMAKE_COMMAND} -E env SHAKER_FUZZ_CASES=20000 $<TARGET_FILE:test_input_fuzz>)
set_tests_properties(input_fuzz_long PROPERTIES LABELS validation TIMEOUT 1800)

# End-to-end refusals of bad input (cli_input_test.sh).
shaker_script_test(cli_input cli_input_test.sh 300)

# A run that cannot progress: exit 1, the reason, the last stop's checkpoint (stall_test.sh).
shaker_script_test(stall_end_to_end stall_test.sh 120)
