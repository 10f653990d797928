// The result file's writer (coupling/output_writer.hpp).
#include "coupling/output_writer.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/version.hpp"

namespace shaker {

namespace {

std::size_t rank_of(const char* shape) {
  std::size_t n = 1;
  for (const char* p = shape; *p; ++p) n += *p == ',';
  return n;
}

std::string key(const std::string& path, const char* attribute) {
  return attribute ? path + "@" + attribute : path;
}

}  // namespace

SchemaWriter::SchemaWriter(const std::string& path, bool overwrite, Mode mode, GeometryKind geometry)
    : w_(path, overwrite), solver_(solver_bit(mode)),
      geometry_(geometry == GeometryKind::vibrated_bed ? kBedBit : kCubeBit) {}

void SchemaWriter::check(const std::string& path, const char* attribute, std::size_t rank) {
  const OutputRow* r = find_output_row(path, attribute);
  const std::string k = key(path, attribute);
  if (r == nullptr) throw std::logic_error("output " + k + " is not in the output table (coupling/output_schema.cpp)");
  if (!(r->solvers & solver_) || !(r->geometries & geometry_))
    throw std::logic_error("output " + k + " is not in the output table for this mode and geometry");
  if (attribute == nullptr && rank != rank_of(r->shape))
    throw std::logic_error("output " + k + " has another rank than the table's [" + r->shape + "]");
  written_.insert(k);
}

void SchemaWriter::write(const std::string& path, const std::vector<double>& data, const std::vector<std::size_t>& dims) {
  check(path, nullptr, dims.size());
  w_.write(path, data, dims);
}

void SchemaWriter::write(const std::string& path, const std::vector<std::uint64_t>& data,
                         const std::vector<std::size_t>& dims) {
  check(path, nullptr, dims.size());
  w_.write(path, data, dims);
}

void SchemaWriter::attribute(const std::string& group, const std::string& name, const std::string& value) {
  check(group, name.c_str(), 0);
  w_.attribute(group, name, value);
}

void SchemaWriter::attribute(const std::string& group, const std::string& name, double value) {
  check(group, name.c_str(), 0);
  w_.attribute(group, name, value);
}

void SchemaWriter::attribute(const std::string& group, const std::string& name, std::int64_t value) {
  check(group, name.c_str(), 0);
  w_.attribute(group, name, value);
}

std::vector<std::string> SchemaWriter::unwritten() const {
  std::vector<std::string> out;
  for (const OutputRow& r : output_schema()) {
    if (!(r.solvers & solver_) || !(r.geometries & geometry_)) continue;
    const std::string k = key(r.path, r.attribute);
    if (!written_.contains(k)) out.push_back(k);
  }
  return out;
}

void SchemaWriter::commit() {
  const auto missing = unwritten();
  if (!missing.empty()) throw std::logic_error("output table row never written: " + missing.front());
  w_.commit();
}

void write_counters(SchemaWriter& w, const md::Counters& c) {
  for (const CounterRow& r : run_counters())
    if (r.md) w.attribute("/run", r.name, static_cast<std::int64_t>(r.md(c)));
}

void write_counters(SchemaWriter& w, const kinetic::Counters& c) {
  for (const CounterRow& r : run_counters())
    if (r.dsmc) w.attribute("/run", r.name, static_cast<std::int64_t>(r.dsmc(c)));
}

void write_counters(SchemaWriter& w, const hybrid::Counters& c) {
  for (const CounterRow& r : run_counters())
    if (r.hybrid) w.attribute("/run", r.name, static_cast<std::int64_t>(r.hybrid(c)));
}

std::vector<double> collisions_per_grain_per_cycle(const std::vector<double>& nu, std::size_t np,
                                                   const std::vector<std::uint64_t>& counts, double area,
                                                   double bin_height, double cycles) {
  const std::size_t nz = counts.size();
  std::vector<double> ncoll(nz, NAN);
  const double per_grain_volume = std::numbers::pi / 6.0;
  for (std::size_t k = 0; k < nz; ++k) {
    double nu_mean = 0;
    for (std::size_t ph = 0; ph < np; ++ph) nu_mean += nu[ph * nz + k] / static_cast<double>(np);
    const double grains = nu_mean * area * bin_height / per_grain_volume;
    if (grains > 0) ncoll[k] = 2.0 * static_cast<double>(counts[k]) / (grains * cycles);
  }
  return ncoll;
}

void write_band_attributes(SchemaWriter& w, const std::vector<double>& band_edges, const hybrid::PilotRecord& pilot) {
  w.attribute("/run", "band_bottom", band_edges.at(0));
  w.attribute("/run", "band_top", band_edges.at(1));
  w.attribute("/run", "pilot_md_events", static_cast<std::int64_t>(pilot.md_events));
  w.attribute("/run", "pilot_found", static_cast<std::int64_t>(pilot.found ? 1 : 0));
}

void write_result(const std::string& output, bool overwrite, const ResultInputs& in,
                  const std::function<void(SchemaWriter&)>& counters) {
  const Scene& s = in.scene;
  const bool bed = s.scene.geometry == GeometryKind::vibrated_bed;
  const RunRecord& rec = in.record;
  SchemaWriter w(output, overwrite, s.scene.mode, s.scene.geometry);
  w.attribute("/scene", "toml", in.scene_toml);
  w.attribute("/run", "mode", std::string(to_string(s.scene.mode)));
  w.attribute("/run", "geometry", std::string(to_string(s.scene.geometry)));
  w.attribute("/run", "version", version());
  w.attribute("/run", "seed", static_cast<std::int64_t>(s.scene.seed));
  w.attribute("/run", "wall_seconds", rec.wall_seconds);
  counters(w);
  w.attribute("/run", "events_per_second",
              rec.wall_seconds > 0 ? static_cast<double>(in.events) / rec.wall_seconds : 0.0);
  w.attribute("/run", "grains", static_cast<std::int64_t>(s.grains.count));
  w.attribute("/run", "time_unit_seconds", bed ? std::sqrt(s.grains.diameter / s.scene.gravity) : 0.0);
  for (const auto& [name, v] : rec.series)
    if (name.rfind("phase_space/", 0) != 0 && name.rfind("lateral/", 0) != 0)
      w.write("/" + name, v);  // those are written shaped below
  if (bed) {
    ProfileSampler& sampler = in.sampler;
    Profiles p = sampler.finish();
    const auto np = static_cast<std::size_t>(sampler.grid().nphases), nz = static_cast<std::size_t>(sampler.grid().nz);
    w.write("/profiles/z", p.z);
    w.write("/profiles/phase", s.sampling.phases);
    const std::vector<std::size_t> d2{np, nz};
    w.write("/profiles/nu", p.nu, d2);
    w.write("/profiles/T", p.T, d2);
    w.write("/profiles/Tx", p.Tx, d2);
    w.write("/profiles/Tz", p.Tz, d2);
    w.write("/profiles/gamma3", p.gamma3, d2);
    w.write("/profiles/gamma4", p.gamma4, d2);
    w.write("/profiles/nu_err", p.nu_err, d2);
    w.write("/profiles/T_err", p.T_err, d2);
    w.write("/profiles/Tx_err", p.Tx_err, d2);
    w.write("/profiles/Tz_err", p.Tz_err, d2);
    w.write("/profiles/gamma3_err", p.gamma3_err, d2);
    w.write("/profiles/gamma4_err", p.gamma4_err, d2);
    w.write("/profiles/nu_dev_err", p.nu_dev_err, d2);
    w.write("/profiles/T_dev_err", p.T_dev_err, d2);
    w.write("/profiles/Tx_dev_err", p.Tx_dev_err, d2);
    w.write("/profiles/Tz_dev_err", p.Tz_dev_err, d2);
    w.write("/profiles/gamma3_dev_err", p.gamma3_dev_err, d2);
    w.write("/profiles/gamma4_dev_err", p.gamma4_dev_err, d2);
    w.write("/profiles/err_rho", p.err_rho, {6, nz});
    w.attribute("/profiles", "err_rho_fields", "nu T Tx Tz gamma3 gamma4");
    w.attribute("/profiles", "err_batch_cycles", static_cast<std::int64_t>(p.err_batch_blocks * s.run.block_cycles));
    w.attribute("/profiles", "err_batches", static_cast<std::int64_t>(p.err_batches));
    w.write("/profiles/jackknife", p.jackknife, {6, static_cast<std::size_t>(p.err_batches), np, nz});
    const std::vector<std::size_t> d3{np, nz, static_cast<std::size_t>(in.phase_space.nv)};
    w.write("/phase_space/v_edges", in.phase_space.v_edges());
    w.write("/phase_space/vz_counts", rec.series.at(kVzCountsSeries), d3);
    w.write("/phase_space/vx_counts", rec.series.at(kVxCountsSeries), d3);
    const auto nb = static_cast<std::size_t>(in.lateral.nbands()), ncol = static_cast<std::size_t>(in.lateral.nc);
    const std::vector<std::size_t> d4{np, nb, ncol, ncol};
    w.write("/lateral/band_edges", in.lateral.band_edges);
    w.write("/lateral/column_width", std::vector<double>{in.lateral.column_width()});
    for (const char* k : kLateralSeries) w.write(std::string("/") + k, rec.series.at(k), d4);
    w.write("/vdf/c_edges", p.c_edges);
    w.write("/vdf/counts", p.vdf_counts, {np, nz, static_cast<std::size_t>(sampler.grid().nc)});
    w.write("/profiles/ncoll", collisions_per_grain_per_cycle(p.nu, np, rec.ncoll_counts, sampler.grid().area,
                                                              sampler.grid().bin_height,
                                                              static_cast<double>(s.run.sample_cycles)));
    if (in.owners) {
      // The band's fields from each solver: the profiles of the grains each one held at the
      // sampled instants.
      w.write("/band/edges", in.band_edges);
      const char* owner[2] = {"md", "dsmc"};
      for (std::size_t k = 0; k < 2; ++k) {
        const Profiles q = (*in.owners)[k].finish();
        const std::string o = owner[k];
        w.write("/band/nu_" + o, q.nu, d2);
        w.write("/band/T_" + o, q.T, d2);
        w.write("/band/Tx_" + o, q.Tx, d2);
        w.write("/band/Tz_" + o, q.Tz, d2);
        w.write("/band/nu_" + o + "_err", q.nu_err, d2);
        w.write("/band/T_" + o + "_err", q.T_err, d2);
      }
    }
    w.write("/profiles/ncoll_counts", rec.ncoll_counts);
  }
  w.commit();
}

}  // namespace shaker
