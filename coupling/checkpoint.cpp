// Reading and writing checkpoint files (format version kCheckpointFormat). Every item written is
// covered by the checksum attribute /checkpoint:checksum, which a read verifies.
#include "coupling/checkpoint.hpp"

#include <cstdio>

#include "core/errors.hpp"
#include "core/hdf5_file.hpp"

namespace shaker {

namespace {
std::vector<double> flatten(const std::vector<GrainState>& g, Vec3 GrainState::*field) {
  std::vector<double> out;
  out.reserve(3 * g.size());
  for (const auto& x : g)
    for (int k = 0; k < 3; ++k) out.push_back((x.*field)[k]);
  return out;
}
void unflatten(const std::vector<double>& in, std::vector<GrainState>& g, Vec3 GrainState::*field) {
  for (std::size_t i = 0; i < g.size(); ++i)
    for (int k = 0; k < 3; ++k) (g[i].*field)[k] = in[3 * i + static_cast<std::size_t>(k)];
}

void write_header(H5Writer& w, const std::string& scene_toml, const char* solver, double time,
                  const RunRecord& rec) {
  w.attribute("/", "format", std::string("shaker-checkpoint"));
  w.attribute("/", "format_version", kCheckpointFormat);
  w.attribute("/scene", "toml", scene_toml);
  w.attribute("/checkpoint", "next_stop", rec.next_stop);
  w.attribute("/checkpoint", "wall_seconds", rec.wall_seconds);
  w.attribute("/checkpoint", "output_path", rec.output_path);
  w.attribute("/checkpoint", "overwrite", static_cast<std::int64_t>(rec.overwrite));
  w.attribute("/checkpoint", "solver", std::string(solver));
  w.attribute("/checkpoint", "time", time);
}

void write_grains(H5Writer& w, const std::string& at, const std::vector<GrainState>& grains) {
  const std::size_t n = grains.size();
  w.write(at + "/r", flatten(grains, &GrainState::r), {n, 3});
  w.write(at + "/v", flatten(grains, &GrainState::v), {n, 3});
  w.write(at + "/w", flatten(grains, &GrainState::w), {n, 3});
}

void write_record(H5Writer& w, const std::vector<double>& sampler_raw, const RunRecord& rec) {
  w.write("/sampler/raw", sampler_raw);
  w.write("/record/ncoll_counts", rec.ncoll_counts);
  std::string names;
  for (const auto& [name, v] : rec.series) {
    w.write("/record/series/" + name, v);
    names += (names.empty() ? "" : ",") + name;
  }
  w.attribute("/record", "series_names", names);
}

std::vector<GrainState> read_grains(const H5Reader& r, const std::string& at) {
  std::vector<GrainState> g;
  const auto rr = r.read_doubles(at + "/r"), v = r.read_doubles(at + "/v"), w = r.read_doubles(at + "/w");
  if (rr.size() % 3 != 0 || v.size() != rr.size() || w.size() != rr.size())
    throw InputError(r.path(), "state", "checkpoint state is inconsistent (grain arrays of different sizes)");
  g.resize(rr.size() / 3);
  unflatten(rr, g, &GrainState::r);
  unflatten(v, g, &GrainState::v);
  unflatten(w, g, &GrainState::w);
  return g;
}

// The digest of everything written, as hex, the last attribute of the file.
void write_checksum(H5Writer& w) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(w.digest()));
  w.attribute("/checkpoint", "checksum", std::string(hex));
}

std::vector<std::uint64_t> dsmc_counters(const kinetic::Counters& c) {
  return {c.events,          c.grain_collisions,   c.plate_collisions,   c.lid_collisions,  c.rest_starts,
          c.steps,           c.moves,              c.candidates,         c.majorant_misses, c.subcell_partners,
          c.chi_capped,      c.impact_caps,        c.coarse_dt_moves,    c.coarse_height_moves,
          c.coarse_width_moves};
}
constexpr std::size_t kDsmcCounters = 15;

// One solver's state under the group `at` ("/state" for a single solver).
void write_md_state(H5Writer& w, const std::string& at, const md::MDState& st) {
  write_grains(w, at, st.grains);
  w.write(at + "/last_collision", st.last_collision);
  w.write(at + "/resting", std::vector<std::uint64_t>(st.resting.begin(), st.resting.end()));
  const auto& b = st.budget;
  w.write(at + "/budget", std::vector<double>{b.injected, b.dissipated_grain, b.dissipated_plate, b.dissipated_lid});
  const auto& c = st.counters;
  w.write(at + "/counters", std::vector<std::uint64_t>{c.events, c.grain_collisions, c.plate_collisions,
                                                       c.lid_collisions, c.cell_crossings, c.tc_elastic,
                                                       c.rest_starts, c.repairs});
}

void write_dsmc_state(H5Writer& w, const std::string& at, const kinetic::DsmcState& st) {
  write_grains(w, at, st.grains);
  w.write(at + "/resting", std::vector<std::uint64_t>(st.resting.begin(), st.resting.end()));
  w.write(at + "/rng", std::vector<std::uint64_t>(st.rng.begin(), st.rng.end()));
  const auto& b = st.budget;
  w.write(at + "/budget", std::vector<double>{b.injected, b.dissipated_grain, b.dissipated_plate, b.dissipated_lid});
  w.write(at + "/counters", dsmc_counters(st.counters));
}

md::MDState read_md_state(const H5Reader& r, const std::string& at, const std::string& path, double time) {
  md::MDState st;
  st.time = time;
  st.grains = read_grains(r, at);
  st.last_collision = r.read_doubles(at + "/last_collision");
  const auto resting = r.read_u64(at + "/resting");
  st.resting.assign(resting.begin(), resting.end());
  const auto b = r.read_doubles(at + "/budget");
  const auto c = r.read_u64(at + "/counters");
  if (b.size() != 4 || c.size() != 8 || st.last_collision.size() != st.grains.size())
    throw InputError(path, "state", "checkpoint state is inconsistent");
  st.budget = {b[0], b[1], b[2], b[3]};
  st.counters = {c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]};
  return st;
}

kinetic::DsmcState read_dsmc_state(const H5Reader& r, const std::string& at, const std::string& path, double time) {
  kinetic::DsmcState st;
  st.time = time;
  st.grains = read_grains(r, at);
  const auto resting = r.read_u64(at + "/resting");
  st.resting.reserve(resting.size());
  for (auto x : resting) st.resting.push_back(static_cast<std::uint8_t>(x));
  const auto rng = r.read_u64(at + "/rng");
  const auto b = r.read_doubles(at + "/budget");
  const auto c = r.read_u64(at + "/counters");
  if (b.size() != 4 || c.size() != kDsmcCounters || rng.size() != 4 ||
      (!st.resting.empty() && st.resting.size() != st.grains.size()))
    throw InputError(path, "state", "checkpoint state is inconsistent");
  for (std::size_t i = 0; i < 4; ++i) st.rng[i] = rng[i];
  st.budget = {b[0], b[1], b[2], b[3]};
  auto& k = st.counters;
  std::size_t i = 0;
  for (std::uint64_t* x : {&k.events, &k.grain_collisions, &k.plate_collisions, &k.lid_collisions, &k.rest_starts,
                           &k.steps, &k.moves, &k.candidates, &k.majorant_misses, &k.subcell_partners,
                           &k.chi_capped, &k.impact_caps, &k.coarse_dt_moves, &k.coarse_height_moves,
                           &k.coarse_width_moves})
    *x = c[i++];
  return st;
}
}  // namespace

void write_checkpoint(const std::string& path, const std::string& scene_toml, const md::MDState& st,
                      const std::vector<double>& sampler_raw, const RunRecord& rec) {
  H5Writer w(path, true);
  write_header(w, scene_toml, "md", st.time, rec);
  write_md_state(w, "/state", st);
  write_record(w, sampler_raw, rec);
  write_checksum(w);
  w.commit();
}

void write_checkpoint(const std::string& path, const std::string& scene_toml, const kinetic::DsmcState& st,
                      const std::vector<double>& sampler_raw, const RunRecord& rec) {
  H5Writer w(path, true);
  write_header(w, scene_toml, "dsmc", st.time, rec);
  write_dsmc_state(w, "/state", st);
  write_record(w, sampler_raw, rec);
  write_checksum(w);
  w.commit();
}

void write_checkpoint(const std::string& path, const std::string& scene_toml, const hybrid::HybridState& st,
                      const std::vector<double>& sampler_raw, const RunRecord& rec) {
  H5Writer w(path, true);
  write_header(w, scene_toml, "hybrid", st.time, rec);
  write_md_state(w, "/state/md", st.md);
  write_dsmc_state(w, "/state/dsmc", st.dsmc);
  auto ids = [](const std::vector<std::int64_t>& v) { return std::vector<std::uint64_t>(v.begin(), v.end()); };
  w.write("/state/md_ids", ids(st.md_ids));
  w.write("/state/dsmc_ids", ids(st.dsmc_ids));
  const auto& b = st.band;
  w.write("/state/band", std::vector<std::uint64_t>{b.exchanges, b.to_dsmc, b.to_md, b.cross_collisions,
                                                   b.cross_candidates, b.displaced, b.refused});
  w.write("/state/band_rng", std::vector<std::uint64_t>(st.rng.begin(), st.rng.end()));
  w.attribute("/checkpoint", "band_dissipated", st.band_dissipated);
  w.attribute("/checkpoint", "next_exchange", st.next_exchange);
  w.write("/state/band_edges", std::vector<double>{st.band_bottom, st.band_top});
  const hybrid::PilotRecord& pl = st.pilot;
  w.write("/state/pilot", std::vector<std::uint64_t>{pl.done, pl.found, static_cast<std::uint64_t>(pl.snapshots),
                                                    pl.md_events});
  if (!pl.collisions.empty()) {
    std::vector<double> counts = pl.collisions;
    counts.insert(counts.end(), pl.occupancy.begin(), pl.occupancy.end());
    w.write("/state/pilot_counts", counts, {2, pl.collisions.size()});
  }
  write_record(w, sampler_raw, rec);
  write_checksum(w);
  w.commit();
}

Checkpoint read_checkpoint(const std::string& path) {
  H5Reader r(path);
  Checkpoint cp;
  try {
    if (r.attribute_string("/", "format") != "shaker-checkpoint")
      throw InputError(path, "", "not a shaker checkpoint file");
  } catch (const InputError&) {
    throw InputError(path, "", "not a shaker checkpoint file (no format attribute)");
  }
  const auto version = r.attribute_int("/", "format_version");
  if (version != kCheckpointFormat) {
    throw InputError(path, "format_version", "unsupported checkpoint format (given " + std::to_string(version) +
                                                 ", allowed " + std::to_string(kCheckpointFormat) + ")");
  }
  cp.scene_toml = r.attribute_string("/scene", "toml");
  cp.record.next_stop = r.attribute_int("/checkpoint", "next_stop");
  cp.record.wall_seconds = r.attribute_double("/checkpoint", "wall_seconds");
  cp.record.output_path = r.attribute_string("/checkpoint", "output_path");
  cp.record.overwrite = r.attribute_int("/checkpoint", "overwrite") != 0;
  try {
    cp.solver = r.attribute_string("/checkpoint", "solver");
  } catch (const InputError&) {
    cp.solver = "md";  // written before the solver tag existed
  }
  const double time = r.attribute_double("/checkpoint", "time");
  if (cp.solver == "md") {
    cp.state = read_md_state(r, "/state", path, time);
  } else if (cp.solver == "dsmc") {
    cp.dsmc_state = read_dsmc_state(r, "/state", path, time);
  } else if (cp.solver == "hybrid") {
    auto& st = cp.hybrid_state;
    st.time = time;
    st.next_exchange = r.attribute_int("/checkpoint", "next_exchange");
    st.md = read_md_state(r, "/state/md", path, time);
    st.dsmc = read_dsmc_state(r, "/state/dsmc", path, time);
    const auto mi = r.read_u64("/state/md_ids"), di = r.read_u64("/state/dsmc_ids"), b = r.read_u64("/state/band");
    if (b.size() != 7 || mi.size() != st.md.grains.size() || di.size() != st.dsmc.grains.size())
      throw InputError(path, "state", "checkpoint state is inconsistent");
    st.md_ids.assign(mi.begin(), mi.end());
    st.dsmc_ids.assign(di.begin(), di.end());
    st.band = {b[0], b[1], b[2], b[3], b[4], b[5], b[6]};
    const auto rng = r.read_u64("/state/band_rng");
    if (rng.size() != 4) throw InputError(path, "state", "checkpoint state is inconsistent");
    for (std::size_t i = 0; i < 4; ++i) st.rng[i] = rng[i];
    st.band_dissipated = r.attribute_double("/checkpoint", "band_dissipated");
    if (r.has("/state/band_edges")) {  // (older checkpoints: the scene's manual band)
      const auto edges = r.read_doubles("/state/band_edges");
      const auto pl = r.read_u64("/state/pilot");
      if (edges.size() != 2 || pl.size() != 4) throw InputError(path, "state", "checkpoint state is inconsistent");
      st.band_bottom = edges[0];
      st.band_top = edges[1];
      st.pilot.done = pl[0] != 0;
      st.pilot.found = pl[1] != 0;
      st.pilot.snapshots = static_cast<std::int64_t>(pl[2]);
      st.pilot.md_events = pl[3];
      if (r.has("/state/pilot_counts")) {
        std::vector<std::size_t> dims;
        const auto counts = r.read_doubles("/state/pilot_counts", &dims);
        if (dims.size() != 2 || dims[0] != 2) throw InputError(path, "state", "checkpoint state is inconsistent");
        st.pilot.collisions.assign(counts.begin(), counts.begin() + static_cast<std::ptrdiff_t>(dims[1]));
        st.pilot.occupancy.assign(counts.begin() + static_cast<std::ptrdiff_t>(dims[1]), counts.end());
      }
    }
  } else {
    throw InputError(path, "solver", "unknown solver in checkpoint (given \"" + cp.solver +
                                         "\", allowed \"md\", \"dsmc\" or \"hybrid\")");
  }
  cp.sampler_raw = r.read_doubles("/sampler/raw");
  cp.record.ncoll_counts = r.read_u64("/record/ncoll_counts");
  const std::string names = r.attribute_string("/record", "series_names");
  std::size_t pos = 0;
  while (pos < names.size()) {
    auto comma = names.find(',', pos);
    if (comma == std::string::npos) comma = names.size();
    const std::string name = names.substr(pos, comma - pos);
    cp.record.series[name] = r.read_doubles("/record/series/" + name);
    pos = comma + 1;
  }
  // Every item has been read once: the reader's digest must be the writer's.
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(r.digest()));
  const std::string stored = r.attribute_string("/checkpoint", "checksum");
  if (stored != hex)
    throw InputError(path, "checkpoint.checksum",
                     "the checkpoint's contents do not match its checksum (the file was altered or damaged; "
                     "stored " + stored + ", computed " + hex + "): it cannot be resumed");
  return cp;
}

}  // namespace shaker
