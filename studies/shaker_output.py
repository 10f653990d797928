"""Reads shaker's result files: the table of their datasets and attributes, and load().

Generated from coupling/output_schema.cpp (build/shaker-docs python > studies/shaker_output.py);
docs/output.md is the same table as a page.
"""

import h5py
import numpy as np

# (path, attribute or None, shape symbols or type, unit, modes, geometries, doc)
SCHEMA = [
    ("/scene", "toml", "string", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "the fully resolved scene as run (`shaker run` of it repeats the run)"),
    ("/run", "mode", "string", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "scene.mode: md, dsmc or hybrid"),
    ("/run", "geometry", "string", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "scene.geometry: vibrated_bed or periodic_cube"),
    ("/run", "version", "string", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "the shaker version that wrote the file"),
    ("/run", "seed", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "scene.seed"),
    ("/run", "wall_seconds", "double", "s", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "wall-clock time of the run, resumed parts included"),
    ("/run", "events", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "events executed (dsmc: `collisions` + `plate_collisions` + `lid_collisions`; hybrid: the MD's, the DSMC's and the band's)"),
    ("/run", "collisions", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "grain–grain collisions (hybrid: the MD's, the DSMC's and the band's MD–DSMC collisions)"),
    ("/run", "md_events", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "the MD's events"),
    ("/run", "md_collisions", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "the MD's grain–grain collisions"),
    ("/run", "plate_collisions", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "collisions with the plate"),
    ("/run", "lid_collisions", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "collisions with the lid"),
    ("/run", "cell_crossings", "int", "", ("md", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "the MD's cell crossings"),
    ("/run", "tc_elastic", "int", "", ("md", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "collisions the TC model made elastic"),
    ("/run", "rest_starts", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "grains that came to rest on the plate"),
    ("/run", "repairs", "int", "", ("md", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "round-off overlaps the MD repaired"),
    ("/run", "dsmc_events", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "the DSMC's events"),
    ("/run", "dsmc_collisions", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "the DSMC's grain–grain collisions"),
    ("/run", "dsmc_steps", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "the DSMC's time steps"),
    ("/run", "steps", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "collision phases (a step split by a stop counts twice)"),
    ("/run", "moves", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "simulator free flights"),
    ("/run", "candidates", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "candidate pairs drawn"),
    ("/run", "majorant_misses", "int", "", ("dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "candidates whose acceptance ratio exceeded 1 (a bug if > 0)"),
    ("/run", "subcell_partners", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "Boltzmann partners taken from the sub-cell"),
    ("/run", "chi_capped", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "Enskog collisions whose g0 density was capped"),
    ("/run", "impact_caps", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "flights that hit the plate-impact limit"),
    ("/run", "coarse_dt_moves", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "simulator-steps in cells whose time step is coarse (docs/dsmc.md)"),
    ("/run", "coarse_height_moves", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "simulator-steps in cells taller than the local mean free path"),
    ("/run", "coarse_width_moves", "int", "", ("dsmc",), ("vibrated_bed", "periodic_cube"),
     "simulator-steps in cells wider than the local mean free path"),
    ("/run", "band_exchanges", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "exchange times passed (docs/hybrid.md)"),
    ("/run", "band_to_dsmc", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "grains handed up, MD to DSMC"),
    ("/run", "band_to_md", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "grains handed down, DSMC to MD"),
    ("/run", "band_cross_collisions", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "MD–DSMC pairs collided in the band at exchange times"),
    ("/run", "band_cross_candidates", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "the band's MD–DSMC candidate pairs"),
    ("/run", "band_displaced", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "grains handed down after a sideways shift off an MD grain"),
    ("/run", "band_refused", "int", "", ("hybrid",), ("vibrated_bed", "periodic_cube"),
     "handovers down postponed: no clear spot within one diameter"),
    ("/run", "band_bottom", "double", "σ", ("hybrid",), ("vibrated_bed",),
     "the band's bottom in use: `hybrid.band_bottom`, or where the pilot placed it (`hybrid.band = \"auto\"`)"),
    ("/run", "band_top", "double", "σ", ("hybrid",), ("vibrated_bed",),
     "the band's top in use"),
    ("/run", "pilot_md_events", "int", "", ("hybrid",), ("vibrated_bed",),
     "automatic band: the MD's events over the pilot (its cost); 0 with a manual band"),
    ("/run", "pilot_found", "int", "", ("hybrid",), ("vibrated_bed",),
     "automatic band: 1 when a height was dilute enough, 0 when the band went to the top and the run stayed pure MD; 1 with a manual band"),
    ("/run", "events_per_second", "double", "1/s", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "`events` / `wall_seconds` (0 when no time was measured)"),
    ("/run", "grains", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "grains.count"),
    ("/run", "time_unit_seconds", "double", "s", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "vibrated_bed: the internal time unit √(σ/g) in seconds; periodic_cube: 0"),
    ("/energy/dissipated", None, "nt", "mgσ", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "energy dissipated so far, `dissipated_grain` + `dissipated_plate` + the lid's: E(t) − E(0) = `injected` − `dissipated` to round-off"),
    ("/energy/dissipated_grain", None, "nt", "mgσ", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "energy dissipated so far in grain–grain collisions"),
    ("/energy/dissipated_plate", None, "nt", "mgσ", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "energy dissipated so far in collisions with the plate"),
    ("/energy/injected", None, "nt", "mgσ", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "energy injected so far by the plate"),
    ("/energy/kinetic", None, "nt", "mgσ", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "translational kinetic energy of all grains"),
    ("/energy/potential", None, "nt", "mgσ", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "gravitational potential energy of all grains"),
    ("/energy/rotational", None, "nt", "mgσ", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "rotational kinetic energy of all grains"),
    ("/energy/time", None, "nt", "√(σ/g); τ0", ("md", "dsmc", "hybrid"), ("vibrated_bed", "periodic_cube"),
     "time of each energy point: vibrated_bed in internal units, periodic_cube in mean free times τ = ω0 t"),
    ("/timeseries/T_rotational", None, "nt", "T0", ("md", "dsmc", "hybrid"), ("periodic_cube",),
     "rotational temperature per degree of freedom"),
    ("/timeseries/T_translational", None, "nt", "T0", ("md", "dsmc", "hybrid"), ("periodic_cube",),
     "translational temperature per degree of freedom"),
    ("/timeseries/a2", None, "nt", "", ("md", "dsmc", "hybrid"), ("periodic_cube",),
     "Sonine coefficient a2 of the velocity distribution"),
    ("/timeseries/time", None, "nt", "τ0", ("md", "dsmc", "hybrid"), ("periodic_cube",),
     "time of each point in mean free times"),
    ("/profiles/z", None, "nz", "σ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "slab centres above the plate's mean position"),
    ("/profiles/phase", None, "np", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "sampled phases ft (sampling.phases)"),
    ("/profiles/nu", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "volume fraction (NaN in an empty slab)"),
    ("/profiles/T", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "granular temperature per unit mass"),
    ("/profiles/Tx", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "horizontal temperature (x and y pooled)"),
    ("/profiles/Tz", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "vertical temperature"),
    ("/profiles/gamma3", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "skewness of c_x (x and y pooled)"),
    ("/profiles/gamma4", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "kurtosis of c_x (x and y pooled)"),
    ("/profiles/nu_err", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "one standard error: delete-one-batch jackknife over batches of consecutive blocks of run.block_cycles cycles (the longest leaving at least 10), times the AR(1) factor √((1+ρ)/(1−ρ)) where consecutive batches are significantly correlated (core/profile_sampler.hpp)"),
    ("/profiles/T_err", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "one standard error of T, as `nu_err`"),
    ("/profiles/Tx_err", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "one standard error of Tx, as `nu_err`"),
    ("/profiles/Tz_err", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "one standard error of Tz, as `nu_err`"),
    ("/profiles/gamma3_err", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "one standard error of gamma3, as `nu_err` (none for a slab seen in fewer than 3 batches)"),
    ("/profiles/gamma4_err", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "one standard error of gamma4, as `gamma3_err`"),
    ("/profiles/nu_dev_err", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "one standard error of each phase's deviation from the mean over the phases, the same jackknife taken on the deviation, no AR(1) factor: for comparing phases (a difference of two phases is noisy by about √2 × this)"),
    ("/profiles/T_dev_err", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "as `nu_dev_err`, for T"),
    ("/profiles/Tx_dev_err", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "as `nu_dev_err`, for Tx"),
    ("/profiles/Tz_dev_err", None, "np, nz", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "as `nu_dev_err`, for Tz"),
    ("/profiles/gamma3_dev_err", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "as `nu_dev_err`, for gamma3"),
    ("/profiles/gamma4_dev_err", None, "np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "as `nu_dev_err`, for gamma4"),
    ("/profiles/err_rho", None, "6, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "lag-1 autocorrelation ρ of consecutive batches per field (order of `err_rho_fields`) and slab, bias-corrected, at most 0.9; the AR(1) factor applies only where the raw ρ exceeds 3/√(pairs of consecutive batches)"),
    ("/profiles", "err_rho_fields", "string", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "the fields of `err_rho` and `jackknife`: \"nu T Tx Tz gamma3 gamma4\""),
    ("/profiles", "err_batch_cycles", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "cycles per batch of the errors"),
    ("/profiles", "err_batches", "int", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "batches of the errors (nbatch)"),
    ("/profiles/jackknife", None, "6, nbatch, np, nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "delete-one-batch estimates behind the errors: [f, b, ph, k] is field f of phase ph and slab k from every batch but b (NaN where b gave none); the error of a derived quantity θ is √((nb−1)/nb Σ_b (θ_b − θ̄)²) (studies/paper/common.py `window_mean`)"),
    ("/phase_space/v_edges", None, "nv+1", "√(gσ)", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "velocity bin edges, ±sampling.phase_space_vmax"),
    ("/phase_space/vz_counts", None, "np, nz, nv", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "grains by phase, slab and v_z over the sampled cycles (grains beyond the edges are not counted)"),
    ("/phase_space/vx_counts", None, "np, nz, nv", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "as `vz_counts`, by v_x"),
    ("/lateral/band_edges", None, "nbands+1", "σ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "the lateral map's height bands above the plate's mean position (sampling.lateral_bands)"),
    ("/lateral/column_width", None, "1", "σ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "the column side W / ncol, ncol = floor(W / sampling.lateral_column_width) ≥ 1"),
    ("/lateral/counts", None, "np, nbands, ncol, ncol", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "grains per phase, band and column (iy, ix) over the sampled cycles, positions wrapped periodically (grains outside the bands are not counted)"),
    ("/lateral/vz_sum", None, "np, nbands, ncol, ncol", "√(gσ)", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "sum of v_z over the grains of `counts` (vz_sum / counts is the column-mean v_z)"),
    ("/lateral/vx_sum", None, "np, nbands, ncol, ncol", "√(gσ)", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "sum of v_x, as `vz_sum`"),
    ("/lateral/vy_sum", None, "np, nbands, ncol, ncol", "√(gσ)", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "sum of v_y, as `vz_sum`"),
    ("/lateral/vh2_sum", None, "np, nbands, ncol, ncol", "gσ", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "sum of v_x² + v_y²: a column's horizontal temperature is (vh2_sum/n − (vx_sum² + vy_sum²)/n²)/2"),
    ("/vdf/c_edges", None, "nc+1", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "bin edges of the scaled velocity c_x (sampling.vdf_cmax)"),
    ("/vdf/counts", None, "np, nz, nc", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "histograms of c_x per phase and slab"),
    ("/profiles/ncoll", None, "nz", "1/cycle", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "grain–grain collisions per grain per cycle: 2 × collisions in the slab / (mean grains in the slab over the phases × sampled cycles); NaN in an empty slab (collisions_per_grain_per_cycle)"),
    ("/band/edges", None, "2", "σ", ("hybrid",), ("vibrated_bed",),
     "the band's bottom and top in use (as /run `band_bottom`, `band_top`)"),
    ("/band/nu_md", None, "np, nz", "", ("hybrid",), ("vibrated_bed",),
     "volume fraction of the grains the MD held at the sampled instants (`nu_md` + `nu_dsmc` = /profiles/nu)"),
    ("/band/T_md", None, "np, nz", "gσ", ("hybrid",), ("vibrated_bed",),
     "temperature of the MD's grains"),
    ("/band/Tx_md", None, "np, nz", "gσ", ("hybrid",), ("vibrated_bed",),
     "horizontal temperature of the MD's grains"),
    ("/band/Tz_md", None, "np, nz", "gσ", ("hybrid",), ("vibrated_bed",),
     "vertical temperature of the MD's grains"),
    ("/band/nu_md_err", None, "np, nz", "", ("hybrid",), ("vibrated_bed",),
     "one standard error of `nu_md`, as /profiles/nu_err"),
    ("/band/T_md_err", None, "np, nz", "gσ", ("hybrid",), ("vibrated_bed",),
     "one standard error of `T_md`"),
    ("/band/nu_dsmc", None, "np, nz", "", ("hybrid",), ("vibrated_bed",),
     "volume fraction of the grains the DSMC held"),
    ("/band/T_dsmc", None, "np, nz", "gσ", ("hybrid",), ("vibrated_bed",),
     "temperature of the DSMC's grains"),
    ("/band/Tx_dsmc", None, "np, nz", "gσ", ("hybrid",), ("vibrated_bed",),
     "horizontal temperature of the DSMC's grains"),
    ("/band/Tz_dsmc", None, "np, nz", "gσ", ("hybrid",), ("vibrated_bed",),
     "vertical temperature of the DSMC's grains"),
    ("/band/nu_dsmc_err", None, "np, nz", "", ("hybrid",), ("vibrated_bed",),
     "one standard error of `nu_dsmc`"),
    ("/band/T_dsmc_err", None, "np, nz", "gσ", ("hybrid",), ("vibrated_bed",),
     "one standard error of `T_dsmc`"),
    ("/profiles/ncoll_counts", None, "nz", "", ("md", "dsmc", "hybrid"), ("vibrated_bed",),
     "grain–grain collisions by slab over the sampled cycles (behind `ncoll`)"),
]


def _text(v):
    return v.decode() if isinstance(v, bytes) else v


class Output(dict):
    """The datasets of a result file by path ("/profiles/nu": numpy array), and .attrs:
    the attributes by group ("/run": {name: value}, strings decoded)."""

    def __init__(self, path):
        super().__init__()
        self.path = path
        self.attrs = {}

    def group(self, name):
        """The datasets of one group by their names: group("/profiles")["nu"]."""
        prefix = name.rstrip("/") + "/"
        return {k[len(prefix):]: v for k, v in self.items() if k.startswith(prefix) and "/" not in k[len(prefix):]}


def _bind(sizes, symbol, n, where):
    name, plus = (symbol[:-2], 1) if symbol.endswith("+1") else (symbol, 0)
    if name.isdigit():
        ok = n == int(name) + plus
    else:
        ok = sizes.setdefault(name, n - plus) == n - plus
    if not ok:
        raise ValueError(f"{where}: dimension {symbol} is {n}, not as the other datasets say")


def load(path, check=True):
    """Every dataset and attribute of the file at path, checked (check_shapes) unless told not."""
    out = Output(path)
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out["/" + name] = obj[()]
        f.visititems(visit)
        for g in ["/"] + ["/" + k for k, v in f.items() if isinstance(v, h5py.Group)]:
            if len(f[g].attrs):
                out.attrs[g] = {k: _text(v) for k, v in f[g].attrs.items()}
    if check:
        check_shapes(out)
    return out


def check_shapes(out):
    """ValueError unless every row of the table for the file's mode and geometry is there with
    its shape, each symbol of one size throughout (files of mode hydro, which the table does not
    describe, pass unchecked)."""
    run = out.attrs.get("/run", {})
    mode, geometry = run.get("mode"), run.get("geometry")
    if not any(mode in m for _, _, _, _, m, _, _ in SCHEMA):
        return
    sizes = {}
    for p, a, shape, _, modes, geometries, _ in SCHEMA:
        if mode not in modes or geometry not in geometries:
            continue
        where = f"{out.path}:{p}" + (f" attribute {a}" if a else "")
        if a is not None:
            if a not in out.attrs.get(p, {}):
                raise ValueError(f"{where}: missing")
            continue
        if p not in out:
            raise ValueError(f"{where}: missing")
        dims = [s.strip() for s in shape.split(",")]
        got = np.shape(out[p])
        if len(got) != len(dims):
            raise ValueError(f"{where}: shape {got}, the table says [{shape}]")
        for s, n in zip(dims, got):
            _bind(sizes, s, n, where)
