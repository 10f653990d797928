// The output table: the writer refuses what the table lacks, every row of a mode is written and
// read back by the studies' loader (tiny runs of each mode), N_coll(z), and the generated
// docs/output.md and studies loader against the committed ones.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <cstdlib>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "core/hdf5_file.hpp"
#include "core/scene.hpp"
#include "coupling/driver.hpp"
#include "coupling/output_schema.hpp"
#include "coupling/output_writer.hpp"

namespace shaker {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("shaker_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

TEST(CollisionsPerGrain, TwiceTheCountsOverGrainsAndCycles) {
  // Two phases, three slabs: nu averaged over the phases; the last slab empty (NaN or 0).
  const std::vector<double> nu{0.2, 0.1, 0.0, 0.4, 0.3, NAN};
  const std::vector<std::uint64_t> counts{30, 12, 5};
  const double area = 4.0, h = 0.5, cycles = 3.0;
  const auto n = collisions_per_grain_per_cycle(nu, 2, counts, area, h, cycles);
  ASSERT_EQ(n.size(), 3u);
  const double grains0 = 0.3 * area * h / (std::numbers::pi / 6.0), grains1 = 0.2 * area * h / (std::numbers::pi / 6.0);
  EXPECT_NEAR(n[0], 2.0 * 30 / (grains0 * cycles), 1e-12);
  EXPECT_NEAR(n[1], 2.0 * 12 / (grains1 * cycles), 1e-12);
  EXPECT_TRUE(std::isnan(n[2]));  // no grains: no rate
}

TEST(OutputTable, RowsAreUniqueAndWellFormed) {
  std::set<std::string> seen;
  for (const OutputRow& r : output_schema()) {
    const std::string k = std::string(r.path) + (r.attribute ? std::string("@") + r.attribute : "");
    EXPECT_TRUE(seen.insert(k).second) << "twice: " << k;
    EXPECT_NE(r.solvers, 0u) << k;
    EXPECT_NE(r.geometries, 0u) << k;
    EXPECT_GT(std::string(r.doc).size(), 5u) << k;
    EXPECT_EQ(r.path[0], '/') << k;
  }
}

TEST(SchemaWriter, RefusesWhatTheTableLacks) {
  const auto dir = temp_dir("schema_writer");
  SchemaWriter w((dir / "a.h5").string(), true, Mode::md, GeometryKind::vibrated_bed);
  EXPECT_THROW(w.write("/profiles/nonesuch", std::vector<double>{1.0}), std::logic_error);
  EXPECT_THROW(w.attribute("/run", "nonesuch", std::int64_t{1}), std::logic_error);
  EXPECT_THROW(w.write("/band/edges", std::vector<double>{1.0, 2.0}), std::logic_error);      // hybrid only
  EXPECT_THROW(w.write("/timeseries/a2", std::vector<double>{1.0}), std::logic_error);       // cube only
  EXPECT_THROW(w.attribute("/run", "steps", std::int64_t{1}), std::logic_error);             // dsmc only
  EXPECT_THROW(w.write("/profiles/nu", std::vector<double>{1.0}), std::logic_error);         // rank 1, not [np, nz]
  w.write("/profiles/nu", std::vector<double>{1.0, 2.0}, {1, 2});
  EXPECT_THROW(w.commit(), std::logic_error);  // most rows unwritten
  const auto missing = w.unwritten();
  EXPECT_EQ(std::count(missing.begin(), missing.end(), "/profiles/nu"), 0);
  EXPECT_EQ(std::count(missing.begin(), missing.end(), "/run@mode"), 1);
  std::filesystem::remove_all(dir);
}

// Every mode and geometry: a tiny run writes (SchemaWriter::commit throws otherwise) and the file
// holds each of the table's rows for it.
void expect_every_row(const std::string& scene_file) {
  const Scene s = load_scene(std::string(SHAKER_SOURCE_DIR) + "/tests/regression/" + scene_file);
  const auto dir = temp_dir("output_rows");
  const std::string out = (dir / "out.h5").string();
  ASSERT_EQ(run_scene(s, {out, true, true}), 0) << scene_file;
  H5Reader r(out);
  const unsigned g = s.scene.geometry == GeometryKind::vibrated_bed ? kBedBit : kCubeBit;
  int rows = 0;
  for (const OutputRow& row : output_schema()) {
    if (!(row.solvers & solver_bit(s.scene.mode)) || !(row.geometries & g)) continue;
    ++rows;
    if (row.attribute == nullptr) {
      EXPECT_TRUE(r.has(row.path)) << scene_file << ": " << row.path;
    } else if (std::string(row.shape) == "string") {
      EXPECT_NO_THROW(r.attribute_string(row.path, row.attribute)) << scene_file << ": " << row.path << " " << row.attribute;
    } else if (std::string(row.shape) == "int") {
      EXPECT_NO_THROW(r.attribute_int(row.path, row.attribute)) << scene_file << ": " << row.path << " " << row.attribute;
    } else {
      EXPECT_NO_THROW(r.attribute_double(row.path, row.attribute)) << scene_file << ": " << row.path << " " << row.attribute;
    }
  }
  EXPECT_GT(rows, 20) << scene_file;
  // The studies' loader reads it and finds every row with its shape.
  const std::string cmd = "/usr/bin/python3 -B -c \"import sys; sys.path.insert(0, '" + std::string(SHAKER_SOURCE_DIR) +
                          "/studies'); import shaker_output; shaker_output.load(sys.argv[1])\" " + out;
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::filesystem::remove_all(dir);
}

TEST(OutputTable, EveryRowWrittenMdBed) { expect_every_row("tiny.toml"); }
TEST(OutputTable, EveryRowWrittenMdCube) { expect_every_row("tiny_cube.toml"); }
TEST(OutputTable, EveryRowWrittenDsmcBed) { expect_every_row("tiny_dsmc.toml"); }
TEST(OutputTable, EveryRowWrittenDsmcCube) { expect_every_row("tiny_dsmc_cube.toml"); }
TEST(OutputTable, EveryRowWrittenHybridBed) { expect_every_row("tiny_hybrid.toml"); }

// The committed file equals the generated text; otherwise the generated text goes beside the
// build for a look, and the message names the command that regenerates the file.
void expect_committed(const std::string& generated, const std::string& committed, const std::string& command) {
  std::ifstream in(committed, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (text.str() == generated) return;
  const std::string name = std::filesystem::path(committed).filename().string() + ".generated";
  const std::string spill = std::string(SHAKER_BINARY_DIR) + "/" + name;
  std::ofstream(spill, std::ios::binary) << generated;
  ADD_FAILURE() << committed << " differs from the output table (coupling/output_schema.cpp); regenerate with `"
                << command << "` (the generated text is in " << spill << ")";
}

TEST(OutputTable, DocsPageIsTheGeneratedOne) {
  expect_committed(output_reference_page(), SHAKER_OUTPUT_PAGE, "build/shaker-docs output > docs/output.md");
}

TEST(OutputTable, StudiesLoaderIsTheGeneratedOne) {
  expect_committed(output_python_schema(), SHAKER_OUTPUT_PY, "build/shaker-docs python > studies/shaker_output.py");
}

}  // namespace
}  // namespace shaker
