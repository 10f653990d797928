# pytest on the studies' statistics (synthetic data with known answers); Debian's python3-pytest.
add_test(NAME studies_pytest
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=${PROJECT_SOURCE_DIR}/studies
          /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(studies_pytest PROPERTIES LABELS unit TIMEOUT 300)

# The studies' workflow (studies/Snakefile) end to end on a tiny case, killed and rerun, and
# through the Slurm profile with stand-ins for sbatch; Debian's snakemake (tools/setup.sh).
add_test(NAME studies_workflow
  COMMAND ${CMAKE_COMMAND} -E env SHAKER=$<TARGET_FILE:shaker> SRC=${PROJECT_SOURCE_DIR}
          bash ${CMAKE_CURRENT_SOURCE_DIR}/workflow_test.sh)
set_tests_properties(studies_workflow PROPERTIES LABELS unit TIMEOUT 300)
