# Unit tests of shaker::core, one executable per part (collision rule, plate search, sampler, scene
# and units, HDF5 files, lateral map and phase-space histograms).
shaker_unit_test(test_collision SOURCES test_collision.cpp LIBS shaker::core)
shaker_unit_test(test_plate SOURCES test_plate.cpp LIBS shaker::core)
shaker_unit_test(test_profile_sampler SOURCES test_profile_sampler.cpp LIBS shaker::core GSL::gsl)
shaker_unit_test(test_scene SOURCES test_scene.cpp test_scene_input.cpp test_scene_table.cpp test_scene_doc.cpp test_units.cpp
                 LIBS shaker::core)
# The drift test reads the committed page.
target_compile_definitions(test_scene PRIVATE SHAKER_SCENE_DOC="${PROJECT_SOURCE_DIR}/docs/scene.md")
shaker_unit_test(test_hdf5 SOURCES test_hdf5.cpp test_output_lock.cpp LIBS shaker::core hdf5::hdf5)
shaker_unit_test(test_lateral_map SOURCES test_lateral_map.cpp test_phase_space.cpp LIBS shaker::core)
