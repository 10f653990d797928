// Output reservation: path checks and the exclusive lock that keeps a second run off an output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/output_lock.hpp"

using namespace shaker;
namespace fs = std::filesystem;

namespace {
class OutputLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("shaker_lock_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }

 private:
  fs::path dir_;
};

std::string message(const InputError& e) { return e.diagnostics().at(0).format(); }
}  // namespace

TEST_F(OutputLockTest, PathChecks) {
  EXPECT_NO_THROW(check_output_path(at("new.h5"), false, "output"));
  EXPECT_THROW(check_output_path(at("missing/new.h5"), false, "output"), InputError);
  fs::create_directories(at("d"));
  EXPECT_THROW(check_output_path(at("d"), true, "output"), InputError);
  std::ofstream(at("old.h5")) << "x";
  EXPECT_THROW(check_output_path(at("old.h5"), false, "output"), InputError);
  EXPECT_NO_THROW(check_output_path(at("old.h5"), true, "output"));
  try {
    check_output_path("/dev/null", true, "output");
    ADD_FAILURE() << "a device accepted";
  } catch (const InputError& e) {
    EXPECT_NE(message(e).find("not a regular file"), std::string::npos) << message(e);
  }
}

// flock locks belong to an open file description, so a second lock in this process conflicts
// just as another process's would.
TEST_F(OutputLockTest, SecondLockIsRefusedAndTheFileGoesWithTheFirst) {
  const std::string lock = at("out.lock");
  {
    const OutputLock first(at("out.h5"), lock);
    EXPECT_TRUE(fs::exists(lock));
    try {
      const OutputLock second(at("out.h5"), lock);
      ADD_FAILURE() << "second lock granted";
    } catch (const InputError& e) {
      EXPECT_NE(message(e).find("another shaker run is using this output"), std::string::npos) << message(e);
      EXPECT_NE(message(e).find(std::to_string(::getpid())), std::string::npos) << message(e);
    }
  }
  EXPECT_FALSE(fs::exists(lock));
  EXPECT_NO_THROW(OutputLock(at("out.h5"), lock));  // free again
  EXPECT_THROW(OutputLock(at("x.h5"), "/proc/shaker-lock-test.lock"), InputError);
}
