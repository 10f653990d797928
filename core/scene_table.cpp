// The rows of the scene settings table and the names of every choice (to_string reads the same
// names). Row order is reading order: it sets the order of messages and of the keys listed in
// "unknown key" messages.
#include "core/scene_table.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace shaker {

namespace {

template <class E>
using Options = std::vector<std::pair<std::string, E>>;
using H = HydroSection;
using D = DsmcSection;

const Options<Mode> kModes = {
    {"md", Mode::md}, {"dsmc", Mode::dsmc}, {"hybrid", Mode::hybrid}, {"hydro", Mode::hydro}};
const Options<GeometryKind> kGeometries = {{"vibrated_bed", GeometryKind::vibrated_bed},
                                           {"periodic_cube", GeometryKind::periodic_cube}};
const Options<RestitutionLaw> kRestitutionLaws = {{"walton", RestitutionLaw::walton},
                                                  {"constant", RestitutionLaw::constant}};
const Options<H::Backend> kHydroBackends = {{"kinsol", H::Backend::kinsol}, {"snes", H::Backend::snes}};
const Options<H::LinearSolver> kHydroLinearSolvers = {{"direct", H::LinearSolver::direct},
                                                      {"krylov", H::LinearSolver::krylov}};
const Options<H::Closure> kHydroClosures = {{"garzo_dufty", H::Closure::garzo_dufty},
                                            {"jenkins_richman", H::Closure::jenkins_richman}};
const Options<H::G0> kHydroG0 = {{"carnahan_starling", H::G0::carnahan_starling}, {"diverging", H::G0::diverging}};
const Options<H::Theory> kHydroTheories = {{"enskog", H::Theory::enskog}, {"boltzmann", H::Theory::boltzmann}};
const Options<H::RestitutionModel> kHydroRestitution = {{"walton_average", H::RestitutionModel::walton_average},
                                                        {"normal", H::RestitutionModel::normal},
                                                        {"value", H::RestitutionModel::value},
                                                        {"cooling_run", H::RestitutionModel::cooling_run}};
const Options<H::Continuation> kHydroContinuation = {{"auto", H::Continuation::automatic},
                                                     {"none", H::Continuation::none},
                                                     {"restitution", H::Continuation::restitution},
                                                     {"mass", H::Continuation::mass}};
const Options<H::Fallback> kHydroFallback = {{"pseudo_transient", H::Fallback::pseudo_transient},
                                             {"none", H::Fallback::none}};
const Options<HybridSection::Band> kHybridBand = {{"auto", HybridSection::Band::automatic},
                                                  {"manual", HybridSection::Band::manual}};
const Options<D::Collision> kDsmcCollision = {{"boltzmann", D::Collision::boltzmann},
                                              {"enskog", D::Collision::enskog}};
const Options<D::EnskogDensity> kDsmcEnskogDensity = {{"layer", D::EnskogDensity::layer},
                                                      {"cell", D::EnskogDensity::cell}};

template <class E>
const char* name_of(const Options<E>& options, E v) {
  for (const auto& [name, x] : options)
    if (x == v) return name.c_str();
  return "?";
}

// Struct member <-> SettingValue.
SettingValue to_value(double x) { return x; }
SettingValue to_value(std::int64_t x) { return x; }
SettingValue to_value(std::uint64_t x) { return static_cast<std::int64_t>(x); }
SettingValue to_value(const std::string& x) { return x; }
SettingValue to_value(const std::vector<double>& x) { return x; }
void from_value(const SettingValue& v, double& x) { x = std::get<double>(v); }
void from_value(const SettingValue& v, std::int64_t& x) { x = std::get<std::int64_t>(v); }
void from_value(const SettingValue& v, std::uint64_t& x) { x = static_cast<std::uint64_t>(std::get<std::int64_t>(v)); }
void from_value(const SettingValue& v, std::string& x) { x = std::get<std::string>(v); }
void from_value(const SettingValue& v, std::vector<double>& x) { x = std::get<std::vector<double>>(v); }

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr bool open = true, closed = false;

// A row being filled in: a handle into the table (an index, so that later rows may grow it).
class Row {
 public:
  Row(std::vector<Setting>& rows, std::size_t i) : rows_(rows), i_(i) {}
  Row& range(double lo, double hi, bool lo_open = closed, bool hi_open = closed) {
    s().lo = lo, s().hi = hi, s().lo_open = lo_open, s().hi_open = hi_open;
    return *this;
  }
  Row& range(std::int64_t lo, std::int64_t hi) {
    s().int_lo = lo, s().int_hi = hi;
    return *this;
  }
  Row& unit(std::string u) { return s().unit = std::move(u), *this; }
  Row& note(std::string a) { return s().note = std::move(a), *this; }
  Row& doc(std::string d) { return s().doc = std::move(d), *this; }
  Row& default_from(std::function<SettingValue(const Scene&)> f, std::string text) {
    s().default_from = std::move(f), s().default_text = std::move(text);
    return *this;
  }
  Row& resolve(std::function<void(Scene&)> f) { return s().resolve = std::move(f), *this; }

 private:
  Setting& s() { return rows_[i_]; }
  std::vector<Setting>& rows_;
  std::size_t i_;
};

// The rows of one section: member pointers into its struct give each row's accessors.
template <class Sec>
class SectionRows {
 public:
  SectionRows(std::vector<Setting>& rows, const char* name, Sec Scene::*sec) : rows_(rows), name_(name), sec_(sec) {}

  template <class T>
  Row add(SettingType type, const char* key, T Sec::*m, T def) {
    Setting r = start(type, key, to_value(def));
    const auto sec = sec_;
    r.get = [sec, m](const Scene& s) { return to_value(s.*sec.*m); };
    r.set = [sec, m](Scene& s, const SettingValue& v) { from_value(v, s.*sec.*m); };
    return push(std::move(r));
  }
  Row number(const char* key, double Sec::*m, double def) { return add(SettingType::number, key, m, def); }
  template <class I>
  Row integer(const char* key, I Sec::*m, I def) { return add(SettingType::integer, key, m, def); }
  Row numbers(const char* key, std::vector<double> Sec::*m, std::vector<double> def) {
    return add(SettingType::number_array, key, m, std::move(def));
  }
  Row path(const char* key, std::string Sec::*m) { return add(SettingType::path, key, m, std::string()); }
  template <class E>
  Row choice(const char* key, E Sec::*m, const Options<E>& opts, E def) {
    Setting r = start(SettingType::choice, key, std::string(name_of(opts, def)));
    for (const auto& o : opts) r.options.push_back(o.first);
    const auto sec = sec_;
    const Options<E>* o = &opts;
    r.get = [sec, m, o](const Scene& s) -> SettingValue { return std::string(name_of(*o, s.*sec.*m)); };
    r.set = [sec, m, o](Scene& s, const SettingValue& v) {
      for (const auto& [name, x] : *o)
        if (name == std::get<std::string>(v)) s.*sec.*m = x;
    };
    return push(std::move(r));
  }

 private:
  Setting start(SettingType type, const char* key, SettingValue def) const {
    Setting r;
    r.section = name_;
    r.key = key;
    r.type = type;
    r.default_value = std::move(def);
    return r;
  }
  Row push(Setting r) {
    rows_.push_back(std::move(r));
    return Row(rows_, rows_.size() - 1);
  }
  std::vector<Setting>& rows_;
  const char* name_;
  Sec Scene::*sec_;
};

std::vector<Setting> make_rows() {
  std::vector<Setting> rows;
  using I = std::int64_t;
  using G = GrainsSection;
  using R = RunSection;
  using S = SamplingSection;
  using B = HybridSection;

  SectionRows<SceneSection> scene(rows, "scene", &Scene::scene);
  scene.choice("mode", &SceneSection::mode, kModes, Mode::md)
      .doc("solver: event-driven MD, DSMC ([dsmc.md](dsmc.md), keys in [`[dsmc]`](#dsmc)), MD below a band and "
           "DSMC above ([hybrid.md](hybrid.md), keys in [`[hybrid]`](#hybrid)), or steady continuum profiles "
           "([hydro.md](hydro.md), keys in [`[hydro]`](#hydro))");
  scene.choice("geometry", &SceneSection::geometry, kGeometries, GeometryKind::vibrated_bed)
      .doc("box with plate and lid, or cooling cube");
  scene.integer<std::uint64_t>("seed", &SceneSection::seed, 1).range(I{0}, std::numeric_limits<I>::max())
      .doc("seeds the initial state; a run is a pure function of scene and seed");
  scene.number("gravity", &SceneSection::gravity, 9.81).range(0.0, inf, open).unit("m/s²")
      .note("m/s^2").doc("sets the units; acts only in vibrated_bed");

  SectionRows<GrainsSection> grains(rows, "grains", &Scene::grains);
  grains.integer<I>("count", &G::count, 8333).range(I{1}, I{100'000'000}).doc("N, the number of grains");
  grains.number("diameter", &G::diameter, 165e-6).range(0.0, inf, open).unit("m").note("metres")
      .doc("σ, the length unit");
  grains.number("restitution", &G::restitution, 0.9).range(0.0, 1.0)
      .doc("e0; 0 is refused in md and hybrid modes (a perfectly inelastic pair would collide again at once "
           "in the event-driven MD)");
  grains.choice("restitution_law", &G::restitution_law, kRestitutionLaws, RestitutionLaw::walton)
      .doc("e = max[e0, 1 − (1 − e0)(v_n/√(gσ))^¾] or e = e0");
  grains.number("friction", &G::friction, 0.5).range(0.0, inf).note("finite")
      .doc("μ; 0 = smooth grains (no rotation stored)");
  grains.number("tangential_restitution", &G::tangential_restitution, 0.35).range(-1.0, 1.0).doc("β0");
  grains.number("temperature_ratio", &G::temperature_ratio, 1.0).range(0.0, inf).note("finite")
      .doc("periodic_cube: initial T_rot/T_tr (rough grains)");

  SectionRows<BoxSection> box(rows, "box", &Scene::box);
  box.number("width", &BoxSection::width, 50.0).range(4.0, 1e6).unit("σ").note("sigma")
      .doc("periodic square bottom side (vibrated_bed) or cube side (periodic_cube)");
  box.number("height", &BoxSection::height, 300.0).range(4.0, 1e7).unit("σ").note("sigma")
      .doc("lid height above the plate's mean position (vibrated_bed)");

  SectionRows<PlateSection> plate(rows, "plate", &Scene::plate);
  plate.number("amplitude", &PlateSection::amplitude, 3.0).range(0.0, 1e6).unit("σ").note("sigma")
      .doc("A; 0 = still plate");
  plate.number("frequency", &PlateSection::frequency, 169.0).range(0.0, 1e7, open).unit("Hz")
      .note("Hz").doc("f");

  SectionRows<RunSection> run(rows, "run", &Scene::run);
  run.integer<I>("transient_cycles", &R::transient_cycles, 50).range(I{0}, I{100'000'000})
      .doc("cycles discarded before sampling");
  run.integer<I>("sample_cycles", &R::sample_cycles, 40).range(I{1}, I{100'000'000}).doc("cycles sampled");
  run.number("duration", &R::duration, 0.0).range(0.0, 1e9).unit("τ0").note("mean free times")
      .doc("periodic_cube run time in initial mean free times τ0 (> 0 there, 0 in vibrated_bed)");
  run.integer<I>("checkpoint_every", &R::checkpoint_every, 10).range(I{0}, I{100'000'000})
      .doc("cycles between checkpoints (0 = only on SIGINT/SIGTERM)");
  // 0: one-cycle blocks, or longer ones for long runs so that at most 128 are kept (each holds
  // every slab and phase's moments); the error bars join them into batches anyway.
  run.integer<I>("block_cycles", &R::block_cycles, 0).range(I{0}, I{100'000'000})
      .resolve([](Scene& s) {
        if (s.run.block_cycles == 0) s.run.block_cycles = std::max<I>(1, s.run.sample_cycles / 128);
      })
      .doc("cycles per block, the unit the error bars' batches are made of, at most `sample_cycles`; 0 is "
           "resolved to 1, or to sample_cycles / 128 for long runs so that at most 128 blocks (each holding "
           "every slab and phase's moments) are kept");

  SectionRows<SamplingSection> sampling(rows, "sampling", &Scene::sampling);
  sampling.number("bin_height", &S::bin_height, 1.0).range(0.0, 1e6, open).unit("σ").note("sigma")
      .doc("slab height");
  sampling.numbers("phases", &S::phases, {0.0, 0.2, 0.4, 0.6, 0.8}).range(0.0, 1.0, closed, open)
      .doc("ft (mod 1) of the snapshots, strictly increasing; ft = 0 at the mean position moving up");
  sampling.integer<I>("vdf_bins", &S::vdf_bins, 80).range(I{2}, I{100'000}).doc("c_x histogram bins");
  sampling.number("vdf_cmax", &S::vdf_cmax, 5.0).range(0.0, 1e3, open)
      .doc("histogram range [−cmax, cmax]");
  sampling.integer<I>("energy_points_per_cycle", &S::energy_points_per_cycle, 5).range(I{1}, I{10'000})
      .doc("vibrated_bed: energy budget samples per cycle");
  sampling.integer<I>("timeseries_points", &S::timeseries_points, 100).range(I{2}, I{10'000'000})
      .doc("periodic_cube: samples over the duration");
  sampling.integer<I>("phase_space_bins", &S::phase_space_bins, 120).range(I{2}, I{100'000})
      .doc("velocity bins of the (z, v_z) and (z, v_x) histograms");
  sampling.number("phase_space_vmax", &S::phase_space_vmax, 30.0).range(0.0, 1e6, open).unit("√(gσ)")
      .note("sqrt(g sigma)").doc("their range [−vmax, vmax]");
  // Checked against box.width in scene_check.
  sampling.number("lateral_column_width", &S::lateral_column_width, 10.0).range(0.0, 1e6, open).unit("σ")
      .note("sigma; at most box.width")
      .default_from([](const Scene& s) { return SettingValue(std::min(10.0, s.box.width)); },
                    "10, or `box.width` if narrower")
      .doc("wanted side of the columns of the lateral map (vibrated_bed), at most `box.width`: "
           "nc = floor(`box.width` / value) columns per side, each `box.width` / nc wide");
  sampling.numbers("lateral_bands", &S::lateral_bands, {0.0, 10.0, 20.0, 35.0, 60.0, 100.0}).range(-inf, inf)
      .unit("σ")
      .doc("height band edges of the lateral map above the plate's mean position, at least 2, strictly "
           "increasing; grains outside [first, last) are not counted");

  SectionRows<MdSection> md(rows, "md", &Scene::md);
  md.number("collapse_time", &MdSection::collapse_time, 1e-5).range(0.0, 1.0)
      .doc("TC model t_c in internal time units (√(σ/g); periodic_cube σ/√T0); 0 disables");
  md.number("rest_speed", &MdSection::rest_speed, 1e-3).range(0.0, 1.0).unit("√(gσ)")
      .doc("below this approach speed relative to the plate a grain rests on the plate and rides with it until "
           "the plate accelerates downward faster than g ([physics.md](physics.md)); shared by dsmc mode");

  SectionRows<HydroSection> hydro(rows, "hydro", &Scene::hydro);
  hydro.choice("backend", &H::backend, kHydroBackends, H::Backend::kinsol)
      .doc("SUNDIALS KINSOL (Newton, band LU) or PETSc SNES (Newton on a DMDA)");
  hydro.choice("linear_solver", &H::linear_solver, kHydroLinearSolvers, H::LinearSolver::direct)
      .doc("LU, or (snes only) GMRES preconditioned with ILU(0)");
  hydro.choice("closure", &H::closure, kHydroClosures, H::Closure::garzo_dufty)
      .doc("Enskog coefficients of Garzó & Dufty (with the μ_D heat flux), or Lun et al. / Jenkins & Richman "
           "(without)");
  hydro.choice("g0", &H::g0, kHydroG0, H::G0::carnahan_starling)
      .doc("contact value: CS, or Lun & Savage's, which diverges at `max_volume_fraction`");
  hydro.choice("theory", &H::theory, kHydroTheories, H::Theory::enskog)
      .doc("dense gas, or the dilute limit of the same closure (g0 = 1, p = nT)");
  hydro.number("max_volume_fraction", &H::max_volume_fraction, 0.64).range(0.3, 0.74)
      .doc("close packing: pole of the diverging g0; a solution above it is rejected");
  hydro.integer<I>("grid_points", &H::grid_points, 400).range(I{8}, I{1'000'000})
      .doc("nodes, uniform in the log of the mass coordinate");
  hydro.number("z_bottom", &H::z_bottom, 35.0).range(0.0, 1e7).unit("σ").note("sigma; below box.height")
      .doc("z0: where the boundary data apply; below `box.height`");
  hydro.number("z_top", &H::z_top, 300.0).range(0.0, 1e7, open).unit("σ")
      .note("sigma; default box.height, at most box.height")
      .default_from([](const Scene& s) { return SettingValue(s.box.height); }, "`box.height`")
      .doc("top of the column, zero heat flux (the lid); above `z_bottom`, at most `box.height`");
  hydro.path("boundary_file", &H::boundary_file)
      .doc("an existing .h5 of a particle run, or \"\": boundary data from its time-averaged profile, T(z0) "
           "and the mass above z0");
  hydro.number("boundary_temperature", &H::boundary_temperature, 0.0).range(0.0, 1e12).unit("gσ")
      .note("g sigma; 0 = from boundary_file")
      .doc("T(z0); required (> 0) without `boundary_file`, must stay 0 with it");
  hydro.number("mass_above", &H::mass_above, 0.0).range(0.0, 1e9).unit("grains/σ²")
      .note("grains per sigma^2; 0 = from boundary_file")
      .doc("mass between z0 and z_top; required (> 0) without `boundary_file`, must stay 0 with it");
  hydro.choice("restitution_model", &H::restitution_model, kHydroRestitution, H::RestitutionModel::walton_average)
      .doc("the effective restitution that stands for friction: the Walton rule of `[grains]` averaged at "
           "T(z0), `grains.restitution`, `restitution_value`, or a Haff fit of `cooling_file`");
  hydro.number("restitution_value", &H::restitution_value, 0.9).range(0.0, 1.0, open)
      .doc("e used with `restitution_model = \"value\"`");
  hydro.path("cooling_file", &H::cooling_file)
      .doc("an existing .h5 of a periodic_cube run, needed with `restitution_model = \"cooling_run\"`");
  hydro.number("tolerance", &H::tolerance, 1e-12).range(0.0, 1e-2, open)
      .doc("converged when the max-norm of the scaled residual (the ln T correction each node still asks "
           "for) is below it");
  hydro.integer<I>("max_iterations", &H::max_iterations, 50).range(I{1}, I{10'000}).doc("Newton iterations per solve");
  hydro.choice("continuation", &H::continuation, kHydroContinuation, H::Continuation::automatic)
      .doc("what to try when Newton fails: both continuations (auto), none, or one");
  hydro.choice("fallback", &H::fallback, kHydroFallback, H::Fallback::pseudo_transient)
      .doc("last resort after the continuations");
  hydro.integer<I>("max_pseudo_steps", &H::max_pseudo_steps, 500).range(I{1}, I{1'000'000})
      .doc("pseudo-time steps of that fallback");

  SectionRows<DsmcSection> dsmc(rows, "dsmc", &Scene::dsmc);
  dsmc.choice("collision", &D::collision, kDsmcCollision, D::Collision::boltzmann)
      .doc("collision model: dilute Boltzmann, or Enskog (g0 of Carnahan–Starling, partner displaced by σ)");
  dsmc.choice("enskog_density", &D::enskog_density, kDsmcEnskogDensity, D::EnskogDensity::layer)
      .doc("where Enskog's g0 takes its density: the horizontal layer of cells or the cell alone");
  dsmc.number("time_step", &D::time_step, 0.0).range(0.0, 1e6).unit("plate periods (bed), τ0 (cube)")
      .note("bed: plate periods, cube: tau0; 0 = auto")
      .doc("time step; 0 = 0.02 (bed) / 0.05 (cube)");
  dsmc.number("cell_height", &D::cell_height, 0.0).range(0.0, 1e7).unit("σ").note("sigma; 0 = auto")
      .doc("collision-cell layer height, at most `box.height` (bed) / `box.width` (cube); 0 = 0.5 (bed) / λ0/4 "
           "(cube)");
  dsmc.number("cell_width", &D::cell_width, 0.0).range(0.0, 1e7).unit("σ")
      .note("sigma; 0 = whole layers")
      .doc("lateral cell edge, at most `box.width`; 0 = whole layers (one cell across the periodic box)");
  dsmc.number("subcell_simulators", &D::subcell_simulators, 0.0).range(0.0, 1e9)
      .note("simulators per sub-cell; 0 = off")
      .doc("mean simulators per Boltzmann sub-cell (partner from the sub-cell); 0 = off");
  dsmc.number("weight", &D::weight, 1.0).range(0.0, 1e9, open).note("grains per simulator")
      .doc("grains per simulator; only 1 in dsmc and hybrid modes: the sampler would have to scale ν and the "
           "collision counts by the weight");

  SectionRows<HybridSection> hybrid(rows, "hybrid", &Scene::hybrid);
  hybrid.choice("band", &B::band, kHybridBand, B::Band::automatic)
      .doc("where the band goes: \"auto\" places it after a pure-MD pilot where the collisions per grain per "
           "cycle fall below `band_ncoll` (docs/hybrid.md §7); \"manual\" at `band_bottom` … `band_top`");
  hybrid.number("band_ncoll", &B::band_ncoll, 0.25).range(0.0, 1e3, open).unit("collisions per grain per cycle")
      .doc("auto band: the band's own collision rate and that of every band above it must be below this");
  hybrid.number("band_width", &B::band_width, 10.0).range(0.0, 1e7, open).unit("σ")
      .doc("auto band: `band_top` − `band_bottom`");
  hybrid.integer<std::int64_t>("pilot_cycles", &B::pilot_cycles, 10).range(std::int64_t{1}, std::int64_t{100'000'000})
      .default_from([](const Scene& s) { return SettingValue(std::clamp<std::int64_t>(s.run.transient_cycles, 1, 10)); },
                    "10, or `run.transient_cycles` when shorter")
      .doc("auto band: cycles of pure MD before the band is placed, counted in `run.transient_cycles`; "
           "collisions are counted over the last half");
  hybrid.number("band_bottom", &B::band_bottom, 35.0).range(0.0, 1e7, open).unit("σ")
      .note("sigma above the plate's mean position")
      .doc("manual band: a DSMC grain below this height is handed to the MD (at the next exchange); at least "
           "`plate.amplitude` + 1, below `band_top`");
  hybrid.number("band_top", &B::band_top, 45.0).range(0.0, 1e7, open).unit("σ")
      .note("sigma above the plate's mean position")
      .doc("manual band: an MD grain above this height is handed to the DSMC (at the next exchange); at most "
           "`box.height` − 1");
  hybrid.number("exchange_interval", &B::exchange_interval, 0.1).range(0.0, 1e3, open).unit("plate periods")
      .note("plate periods").doc("time between exchanges (handovers happen at multiples of it)");
  hybrid.number("cross_cell_width", &B::cross_cell_width, 10.0).range(0.0, 1e7).unit("σ")
      .note("sigma; 0 = whole layers")
      .doc("lateral side of the band's MD–DSMC collision cells, rounded to a whole number per box side (wider "
           "than the box: one); 0 = whole layers. Their height is `dsmc.cell_height`. Local cells let the cross "
           "collisions follow the frictional layer's convection");
  return rows;
}

}  // namespace

const std::vector<Setting>& scene_settings() {
  static const std::vector<Setting> rows = make_rows();
  return rows;
}

const std::vector<std::string>& scene_sections() {
  static const std::vector<std::string> sections = {"scene", "grains", "box", "plate", "run",
                                                    "sampling", "md", "dsmc", "hybrid", "hydro"};
  return sections;
}

const char* to_string(Mode m) { return name_of(kModes, m); }
const char* to_string(GeometryKind g) { return name_of(kGeometries, g); }
const char* to_string(RestitutionLaw l) { return name_of(kRestitutionLaws, l); }
const char* to_string(HydroSection::Backend v) { return name_of(kHydroBackends, v); }
const char* to_string(HydroSection::LinearSolver v) { return name_of(kHydroLinearSolvers, v); }
const char* to_string(HydroSection::Closure v) { return name_of(kHydroClosures, v); }
const char* to_string(HydroSection::G0 v) { return name_of(kHydroG0, v); }
const char* to_string(HydroSection::Theory v) { return name_of(kHydroTheories, v); }
const char* to_string(HydroSection::RestitutionModel v) { return name_of(kHydroRestitution, v); }
const char* to_string(HydroSection::Continuation v) { return name_of(kHydroContinuation, v); }
const char* to_string(HydroSection::Fallback v) { return name_of(kHydroFallback, v); }
const char* to_string(HybridSection::Band v) { return name_of(kHybridBand, v); }
const char* to_string(DsmcSection::Collision v) { return name_of(kDsmcCollision, v); }
const char* to_string(DsmcSection::EnskogDensity v) { return name_of(kDsmcEnskogDensity, v); }

}  // namespace shaker
