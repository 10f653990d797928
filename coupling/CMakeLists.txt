# shaker::coupling — the driver that runs a scene in its mode, and the hybrid's band between MD and DSMC.
add_library(shaker_coupling
  driver.cpp
  run_loop.cpp
  schedule.cpp
  checkpoint.cpp
  checkpoint_rules.cpp
  output_schema.cpp
  output_writer.cpp
  md_setup.cpp
  dsmc_setup.cpp
  hybrid_setup.cpp
  setup_check.cpp
  hybrid.cpp
)
add_library(shaker::coupling ALIAS shaker_coupling)
target_link_libraries(shaker_coupling PUBLIC shaker::core shaker::md shaker::kinetic shaker::solvers PRIVATE shaker_warnings GSL::gsl)
