// The checkpoint rules: the path beside the output, when a periodic checkpoint is due, and the
// checkpoints a run refuses on resume (another solver's, a mismatched grid, another run's).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/errors.hpp"
#include "coupling/checkpoint_rules.hpp"

namespace shaker {
namespace {

TEST(CheckpointRules, PathBesideTheOutput) {
  EXPECT_EQ(checkpoint_path_for("out/run.h5"), "out/run.checkpoint.h5");
  EXPECT_EQ(checkpoint_path_for("run"), "run.checkpoint.h5");
  EXPECT_EQ(checkpoint_path_for("run.hdf5"), "run.hdf5.checkpoint.h5");
  EXPECT_EQ(checkpoint_path_for(".h5"), ".h5.checkpoint.h5");  // no name left to keep
}

TEST(CheckpointRules, DueAtBoundariesThatAreMultiplesOfTheInterval) {
  const Stop boundary4{0.0, 4, -1, false, true}, boundary3{0.0, 3, -1, false, true}, start{0.0, 0, -1, true, true};
  const Stop inside{0.0, 4, 1, true, false};
  EXPECT_TRUE(checkpoint_due(boundary4, false, 2));
  EXPECT_FALSE(checkpoint_due(boundary3, false, 2));
  EXPECT_FALSE(checkpoint_due(start, false, 2));     // never at the very start
  EXPECT_FALSE(checkpoint_due(inside, false, 2));    // only at cycle boundaries
  EXPECT_FALSE(checkpoint_due(boundary4, true, 2));  // the last stop writes the result instead
  EXPECT_FALSE(checkpoint_due(boundary4, false, 0)); // checkpoint_every = 0: never
}

TEST(CheckpointRules, AnotherSolversCheckpointIsRefused) {
  EXPECT_NO_THROW(check_checkpoint_solver("dsmc", "dsmc", Mode::dsmc, "out.h5"));
  try {
    check_checkpoint_solver("dsmc", "md", Mode::md, "out.h5");
    FAIL() << "accepted a DSMC checkpoint for an MD scene";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("solver \"dsmc\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_checkpoint_solver("md", "hybrid", Mode::hybrid, "out.h5"), InputError);
}

RunRecord bed_record(std::size_t nz, std::size_t ps, std::size_t lat) {
  RunRecord r;
  r.next_stop = 3;
  r.ncoll_counts.assign(nz, 0);
  r.series[kVzCountsSeries].assign(ps, 0.0);
  r.series[kVxCountsSeries].assign(ps, 0.0);
  for (const char* k : kLateralSeries) r.series[k].assign(lat, 0.0);
  return r;
}

std::string message(const RunRecord& r, const RecordShape& e) {
  try {
    check_checkpoint_record(r, e, "out.h5");
  } catch (const InputError& x) {
    return x.what();
  }
  return "";
}

TEST(CheckpointRules, AMismatchedGridIsRefused) {
  const RecordShape e{true, false, 10, 40, 12, 20};
  EXPECT_EQ(message(bed_record(10, 40, 12), e), "");
  EXPECT_NE(message(bed_record(11, 40, 12), e).find("does not match"), std::string::npos);  // other slabs
  EXPECT_NE(message(bed_record(10, 41, 12), e).find("does not match"), std::string::npos);  // other v bins
  EXPECT_NE(message(bed_record(10, 40, 13), e).find("does not match"), std::string::npos);  // other columns
  RunRecord late = bed_record(10, 40, 12);
  late.next_stop = 21;  // past the schedule's end
  EXPECT_NE(message(late, e).find("does not match"), std::string::npos);
  RunRecord old = bed_record(10, 40, 12);
  old.series.erase(kLateralSeries[2]);
  EXPECT_NE(message(old, e).find("no lateral map"), std::string::npos);
}

TEST(CheckpointRules, CubeRecordNeedsNoMaps) {
  RunRecord r;
  r.ncoll_counts.assign(10, 0);
  EXPECT_EQ(message(r, {false, false, 10, 0, 0, 5}), "");
}

TEST(CheckpointRules, HybridNeedsTheBandSamplers) {
  const RecordShape e{true, true, 10, 40, 12, 20};
  RunRecord r = bed_record(10, 40, 12);
  EXPECT_NE(message(r, e).find("no band fields"), std::string::npos);
  for (const char* k : kOwnerSamplerSeries) r.series[k] = {1.0};
  EXPECT_EQ(message(r, e), "");
}

TEST(CheckpointRules, AnotherRunsCheckpointIsNotOverwritten) {
  const auto dir = std::filesystem::temp_directory_path() / ("shaker_cp_rules_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "b.h5").string(), mine = (dir / "a.checkpoint.h5").string();
  std::ofstream(mine) << "x";
  EXPECT_NO_THROW(check_resume_target(mine, out));  // b has no checkpoint yet
  std::ofstream(checkpoint_path_for(out)) << "y";
  EXPECT_THROW(check_resume_target(mine, out), InputError);
  EXPECT_NO_THROW(check_resume_target(checkpoint_path_for(out), out));  // its own
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shaker
