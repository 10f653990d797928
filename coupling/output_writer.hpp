// Writes a run's result file: every dataset and attribute checked against the output table
// (coupling/output_schema.hpp), the /run counters from the table, and N_coll derived from the
// collision counts.
#pragma once
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "core/hdf5_file.hpp"
#include "core/lateral_map.hpp"
#include "core/phase_space.hpp"
#include "core/profile_sampler.hpp"
#include "core/scene.hpp"
#include "coupling/checkpoint.hpp"
#include "coupling/output_schema.hpp"

namespace shaker {

// H5Writer that accepts only the table's rows for its mode and geometry: writing anything else
// throws std::logic_error, and so does commit() while a row of its mode and geometry is unwritten.
class SchemaWriter {
 public:
  SchemaWriter(const std::string& path, bool overwrite, Mode mode, GeometryKind geometry);
  void write(const std::string& path, const std::vector<double>& data, const std::vector<std::size_t>& dims);
  void write(const std::string& path, const std::vector<std::uint64_t>& data, const std::vector<std::size_t>& dims);
  void write(const std::string& path, const std::vector<double>& data) { write(path, data, {data.size()}); }
  void write(const std::string& path, const std::vector<std::uint64_t>& data) { write(path, data, {data.size()}); }
  void attribute(const std::string& group, const std::string& name, const std::string& value);
  void attribute(const std::string& group, const std::string& name, double value);
  void attribute(const std::string& group, const std::string& name, std::int64_t value);
  // The table's rows for this mode and geometry not written so far ("/run@events", "/profiles/nu").
  std::vector<std::string> unwritten() const;
  void commit();

 private:
  void check(const std::string& path, const char* attribute, std::size_t rank);
  H5Writer w_;
  unsigned solver_, geometry_;
  std::set<std::string> written_;
};

// The solver's counters as /run attributes, one loop over the table's counter rows each.
void write_counters(SchemaWriter& w, const md::Counters& c);
void write_counters(SchemaWriter& w, const kinetic::Counters& c);
void write_counters(SchemaWriter& w, const hybrid::Counters& c);

// N_coll(z): grain-grain collisions per grain per cycle in each slab, 2 x counts[k] / (mean
// grains in slab k x cycles), the mean occupancy nu (flat [np][nz]) averaged over the phases and
// turned into grains by area x bin_height / (pi/6); NaN where the slab holds no grains.
std::vector<double> collisions_per_grain_per_cycle(const std::vector<double>& nu, std::size_t nphases,
                                                   const std::vector<std::uint64_t>& counts, double area,
                                                   double bin_height, double cycles);

// Everything a finished run writes besides its counters.
struct ResultInputs {
  const Scene& scene;
  const std::string& scene_toml;
  const RunRecord& record;              // time series, (z, v) histograms, lateral maps, collision counts
  ProfileSampler& sampler;              // vibrated_bed: finished here
  const PhaseSpaceGrid& phase_space;
  const LateralGrid& lateral;
  std::vector<ProfileSampler>* owners;  // hybrid: the MD's and the DSMC's samplers; else nullptr
  std::uint64_t events;                 // for events_per_second
  std::vector<double> band_edges;       // hybrid: the band in use (bottom, top)
};

// Hybrid: the band in use and what its pilot found and cost (/run attributes).
void write_band_attributes(SchemaWriter& w, const std::vector<double>& band_edges, const hybrid::PilotRecord& pilot);

// Writes the result file atomically (opt.output; overwrite as --force).
void write_result(const std::string& output, bool overwrite, const ResultInputs& in,
                  const std::function<void(SchemaWriter&)>& counters);

}  // namespace shaker
