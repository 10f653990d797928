// The table of a result file's contents: every dataset and attribute the driver writes, with its
// shape, unit, the modes and geometries it appears in, and a line of doc. It drives the writer's
// checks (coupling/output_writer.hpp), the /run counters, docs/output.md and the studies' loader.
#pragma once
#include <cstdint>
#include <span>
#include <string>

#include "core/scene.hpp"
#include "coupling/hybrid.hpp"
#include "kinetic/simulation.hpp"
#include "md/simulation.hpp"

namespace shaker {

// Which solvers (scene.mode) and geometries a row appears in: bit masks.
enum SolverBits : unsigned { kMdBit = 1, kDsmcBit = 2, kHybridBit = 4, kAllSolvers = 7 };
enum GeometryBits : unsigned { kBedBit = 1, kCubeBit = 2, kBothGeometries = 3 };

struct OutputRow {
  const char* path;       // dataset path, or the group of an attribute ("/run")
  const char* attribute;  // the attribute's name; nullptr for a dataset
  const char* shape;      // datasets: symbols of the dimensions ("np, nz"); attributes: "string", "int" or "double"
  const char* unit;       // "" when dimensionless or not a number
  unsigned solvers;       // SolverBits
  unsigned geometries;    // GeometryBits
  const char* doc;        // one line: what it is and how it is computed
};

// A /run counter: its row and where each solver's counters hold it (nullptr: not written there).
struct CounterRow {
  const char* name;
  const char* doc;
  std::uint64_t (*md)(const md::Counters&);
  std::uint64_t (*dsmc)(const kinetic::Counters&);
  std::uint64_t (*hybrid)(const hybrid::Counters&);
};

// Every row, in the order the writer creates them.
std::span<const OutputRow> output_schema();
// The /run counters, in the order they are written (a merge of the three solvers' orders).
std::span<const CounterRow> run_counters();

// The row of a dataset or attribute, or nullptr.
const OutputRow* find_output_row(const std::string& path, const char* attribute = nullptr);
unsigned solver_bit(Mode mode);  // md, dsmc, hybrid; 0 for hydro

// docs/output.md, generated from the table.
std::string output_reference_page();
// studies/shaker_output.py: the table as Python data and a load(path) that checks shapes.
std::string output_python_schema();

}  // namespace shaker
