# Every test_md_*.cpp of this folder goes into one executable.
shaker_unit_test(test_md SOURCES
  test_md_basic.cpp
  test_md_parts.cpp
  test_md_overlap.cpp
  test_md_energy.cpp
  test_md_budget.cpp
  test_md_resume.cpp
  test_md_stability.cpp
  test_md_incremental.cpp
  test_md_stall.cpp
  LIBS shaker::md GSL::gsl)
