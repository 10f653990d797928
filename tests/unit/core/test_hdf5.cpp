// HDF5 layer: write, read back, compare; atomic rename (a failed write leaves the old file).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

using namespace shaker;
namespace fs = std::filesystem;

namespace {
// Each test gets its own scratch folder (ctest runs every test in its own process) and removes it.
class Hdf5 : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("shaker_h5_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string temp_dir() const { return dir_.string(); }

 private:
  fs::path dir_;
};
}  // namespace

TEST_F(Hdf5, RoundTrip) {
  const std::string path = temp_dir() + "/rt.h5";
  fs::remove(path);
  {
    H5Writer w(path, false);
    w.write("/profiles/nu", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3});
    w.write("/vdf/counts", std::vector<std::uint64_t>{7, 8, 9});
    w.write("/profiles/z", std::vector<double>{NAN, 0.5});
    w.attribute("/scene", "toml", std::string("[grains]\ncount = 3\n"));
    w.attribute("/run", "wall_seconds", 1.25);
    w.attribute("/run", "events", std::int64_t{123456789012});
    w.commit();
  }
  H5Reader r(path);
  std::vector<std::size_t> dims;
  EXPECT_EQ(r.read_doubles("/profiles/nu", &dims), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(dims, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(r.read_u64("/vdf/counts"), (std::vector<std::uint64_t>{7, 8, 9}));
  EXPECT_TRUE(std::isnan(r.read_doubles("/profiles/z")[0]));
  EXPECT_EQ(r.attribute_string("/scene", "toml"), "[grains]\ncount = 3\n");
  EXPECT_DOUBLE_EQ(r.attribute_double("/run", "wall_seconds"), 1.25);
  EXPECT_EQ(r.attribute_int("/run", "events"), 123456789012);
  EXPECT_TRUE(r.has("/profiles/nu"));
  EXPECT_FALSE(r.has("/profiles/missing"));
  EXPECT_FALSE(r.has("/nogroup/x"));
}

TEST_F(Hdf5, RefusesToOverwriteUnlessAsked) {
  const std::string path = temp_dir() + "/exists.h5";
  { H5Writer w(path, true); w.write("/a", std::vector<double>{1}); w.commit(); }
  EXPECT_THROW(H5Writer(path, false), InputError);
  { H5Writer w(path, true); w.write("/a", std::vector<double>{2}); w.commit(); }
  EXPECT_EQ(H5Reader(path).read_doubles("/a")[0], 2.0);
}

TEST_F(Hdf5, FailedWriteLeavesEarlierFileIntact) {
  const std::string path = temp_dir() + "/atomic.h5";
  { H5Writer w(path, true); w.write("/a", std::vector<double>{42}); w.commit(); }
  std::string tmp;
  try {
    H5Writer w(path, true);
    tmp = w.temporary_path();
    w.write("/a", std::vector<double>{1, 2, 3});
    EXPECT_TRUE(fs::exists(tmp));
    // Half-way failure: dims that do not match the data throw before commit.
    w.write("/b", std::vector<double>{1, 2, 3}, {2, 2});
    w.commit();
    FAIL() << "expected the mismatched write to throw";
  } catch (const std::invalid_argument&) {
  }
  EXPECT_FALSE(fs::exists(tmp)) << "temporary left behind";
  H5Reader r(path);
  EXPECT_EQ(r.read_doubles("/a"), std::vector<double>{42});
}

TEST_F(Hdf5, ReaderErrors) {
  EXPECT_THROW(H5Reader("/nonexistent.h5"), InputError);
  const std::string txt = temp_dir() + "/not.h5";
  { FILE* f = fopen(txt.c_str(), "w"); fputs("hello", f); fclose(f); }
  EXPECT_THROW(H5Reader r(txt), InputError);
  EXPECT_THROW(H5Writer("/nonexistent-dir/x.h5", true), InputError);
}

// The digest a reader computes over everything it read is the writer's, in any reading order,
// and an altered item changes it.
TEST_F(Hdf5, ReaderDigestEqualsWriterDigest) {
  const std::string path = temp_dir() + "/digest.h5";
  std::uint64_t written = 0;
  {
    H5Writer w(path, false);
    w.write("/a/x", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3});
    w.write("/a/n", std::vector<std::uint64_t>{7, 8});
    w.attribute("/", "format", std::string("demo"));
    w.attribute("/a", "t", 0.5);
    w.attribute("/a", "k", std::int64_t{-3});
    written = w.digest();
    w.commit();
  }
  H5Reader r(path);
  (void)r.attribute_int("/a", "k");  // another order than written
  (void)r.read_u64("/a/n");
  (void)r.attribute_double("/a", "t");
  (void)r.read_doubles("/a/x");
  EXPECT_NE(r.digest(), written);  // one item still unread
  (void)r.attribute_string("/", "format");
  EXPECT_EQ(r.digest(), written);
  EXPECT_NE(digest_item("/a/x", "\1", 1), digest_item("/a/y", "\1", 1));
  EXPECT_NE(digest_item("/a/x", "\1", 1), digest_item("/a/x", "\2", 1));
}

// A directory or a device is never replaced, even with overwrite; a failed create leaves nothing.
TEST_F(Hdf5, NeverReplacesANonRegularFile) {
  const std::string dir = temp_dir() + "/adir";
  fs::create_directories(dir);
  EXPECT_THROW(H5Writer(dir, true), InputError);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_THROW(H5Writer("/dev/null", true), InputError);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_THROW(H5Writer("/proc/shaker-h5-test.h5", true), InputError);
  for (const auto& e : fs::directory_iterator(temp_dir())) EXPECT_EQ(e.path().filename(), "adir");
}

// A failed write names the dataset and the file ("HDF5: write dataset raw" said neither).
TEST_F(Hdf5, FailedWriteNamesDatasetAndFile) {
  const std::string path = temp_dir() + "/named.h5";
  H5Writer w(path, true);
  w.write("/raw/x", std::vector<double>{1.0});
  try {
    w.write("/raw/x", std::vector<double>{2.0});  // exists already: H5Dcreate fails
    ADD_FAILURE() << "second write of /raw/x accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/raw/x"), std::string::npos) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
  }
}
