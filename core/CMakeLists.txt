# shaker::core — what every solver shares: units, scene, collision rule, plate, sampling, output.
add_library(shaker_core
  units.cpp
  collision.cpp
  plate.cpp
  profile_sampler.cpp
  scene.cpp
  scene_doc.cpp
  scene_reader.cpp
  scene_table.cpp
  scene_check.cpp
  errors.cpp
  hdf5_file.cpp
  interrupt.cpp
  output_lock.cpp
  progress.cpp
  version.cpp
)
add_library(shaker::core ALIAS shaker_core)
target_include_directories(shaker_core PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(shaker_core shaker_version_header)  # the version header is refreshed first
target_include_directories(shaker_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(shaker_core
  PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus
  PRIVATE shaker_warnings GSL::gsl hdf5::hdf5)
