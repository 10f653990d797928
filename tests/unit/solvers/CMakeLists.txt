# Unit tests of shaker::solvers (closures, the steady model against exact solutions, the two
# backends, the hydro run) and an end-to-end test of `shaker run` in mode hydro.
shaker_unit_test(test_solvers SOURCES
  test_closures.cpp
  test_effective_restitution.cpp
  test_steady_model.cpp
  test_backends.cpp
  test_hydro_run.cpp
  LIBS shaker::solvers)
# Which backends this build has: tests needing a missing one skip (require_backend.hpp).
target_compile_definitions(test_solvers PRIVATE SHAKER_BUILT_KINSOL=$<BOOL:${SHAKER_WITH_SUNDIALS}>
                                                SHAKER_BUILT_SNES=$<BOOL:${SHAKER_WITH_PETSC}>)

# PETSc starts MPI; Debian's OpenMPI refuses to run as root (as CI does) without these. The
# library also sets them before PetscInitialize when they are unset.
set(SHAKER_OMPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME hydro_cli_end_to_end
  COMMAND ${CMAKE_COMMAND} -E env SHAKER=$<TARGET_FILE:shaker> SRC=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/hydro_cli_test.sh)
set_tests_properties(hydro_cli_end_to_end PROPERTIES LABELS unit TIMEOUT 120 ENVIRONMENT "${SHAKER_OMPI_ENV}")
