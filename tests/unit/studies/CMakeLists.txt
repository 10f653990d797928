# pytest on the studies' statistics (synthetic data with known answers); Debian's python3-pytest.
add_test(NAME studies_pytest
  COMMAND ${CMAKE_COMMAND} -E env PYTHONDONTWRITEBYTECODE=1
          /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(studies_pytest PROPERTIES LABELS unit TIMEOUT 300)
