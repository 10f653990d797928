# The shaker executable: argument parsing, progress, exit codes (thin).
add_executable(shaker main.cpp cli.cpp)
target_link_libraries(shaker PRIVATE shaker::coupling shaker::core shaker_warnings)
set_target_properties(shaker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Reference pages generated from the code's tables (docs/scene.md), for developers.
add_executable(shaker-docs shaker_docs.cpp)
target_link_libraries(shaker-docs PRIVATE shaker::core shaker::coupling shaker_warnings)
set_target_properties(shaker-docs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
