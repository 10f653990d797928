#!/usr/bin/env bash
# End-to-end checks of the shaker executable: help, version, exit codes, error messages, output
# files, refusal to overwrite, and interrupted-then-resumed runs equal to uninterrupted ones.
set -u
: "${SHAKER:?}" "${SRC:?}"
. "$SRC/tests/unit/app/testlib.sh"

expect_status 0 "help" -- "$SHAKER" --help
grep -q "shaker run SCENE.toml" out.txt && ok || bad "help text"
expect_status 0 "version" -- "$SHAKER" --version
grep -qE "^shaker [0-9]+\.[0-9]+" out.txt && ok || bad "version text"
# In a checkout the version names the commit that was built (refreshed at build time, not at
# configure time); "-dirty" may differ if files changed since the build, so only the commit counts.
if head=$(git -C "$SRC" describe --always --tags 2>/dev/null); then
  grep -q "+$head" out.txt && ok || bad "version names the checked-out commit $head ($(cat out.txt))"
fi
for c in run check resume; do expect_status 0 "$c --help" -- "$SHAKER" $c --help; done
expect_status 2 "no arguments" -- "$SHAKER"
expect_status 2 "unknown command" -- "$SHAKER" chek x.toml
expect_err 'did you mean "check"' "command suggestion"
expect_status 2 "unknown option" -- "$SHAKER" run "$SRC/scenes/default.toml" --bogus
expect_status 0 "check default scene" -- "$SHAKER" check "$SRC/scenes/default.toml"
grep -q "a_max/g" out.txt && ok || bad "check prints a_max/g"
grep -q "layer depth" out.txt && ok || bad "check prints layer depth"
grep -q "^lateral_column_width = 10" out.txt && ok || bad "check prints sampling.lateral_column_width"
grep -q "^lateral_bands = \[0.0, 10.0, 20.0, 35.0, 60.0, 100.0\]" out.txt && ok || bad "check prints sampling.lateral_bands"
expect_status 2 "missing scene" -- "$SHAKER" check nothere.toml
expect_err '^error: nothere.toml: ' "missing scene message"

printf '[grains]\nrestitution = 1.5\nfriction = -1\n[box]\nwidht = 20\n' > bad.toml
expect_status 2 "bad scene" -- "$SHAKER" check bad.toml
expect_err '^error: bad.toml: grains.restitution: out of range \(given 1.5 at line 2, allowed 0 <= value <= 1\)$' "restitution message"
expect_err '^error: bad.toml: grains.friction: ' "friction message"
expect_err 'did you mean "box.width"' "key suggestion"
[ "$(wc -l < err.txt)" -eq 3 ] && ok || bad "one line per problem (got $(wc -l < err.txt))"

printf '[sampling]\nlateral_column_width = 60\nlateral_bands = [0, 20, 10]\n' > bad_lateral.toml
expect_status 2 "bad lateral keys" -- "$SHAKER" check bad_lateral.toml
expect_err '^error: bad_lateral.toml: sampling.lateral_column_width: wider than the box \(given 60 with box.width 50' "lateral_column_width message"
expect_err '^error: bad_lateral.toml: sampling.lateral_bands: must be strictly increasing' "lateral_bands message"
expect_status 2 "lateral column width 0" -- "$SHAKER" check "$SRC/scenes/default.toml" --set sampling.lateral_column_width=0
expect_err '^error: --set: sampling.lateral_column_width: out of range' "lateral_column_width range message"
expect_status 2 "one lateral band edge" -- "$SHAKER" check "$SRC/scenes/default.toml" --set 'sampling.lateral_bands=[5]'
expect_err '^error: .*: sampling.lateral_bands: needs at least 2 edges' "lateral_bands size message"

printf '[grains\ncount = 3\n' > broken.toml
expect_status 2 "malformed TOML" -- "$SHAKER" check broken.toml
expect_err 'line 1, column' "malformed TOML position"
expect_status 2 "bad override" -- "$SHAKER" check "$SRC/scenes/default.toml" --set grains.restitution=2
expect_err '^error: --set: grains.restitution: ' "override message"
expect_status 2 "malformed override" -- "$SHAKER" check "$SRC/scenes/default.toml" --set grains.restitution
expect_status 0 "good override" -- "$SHAKER" check "$SRC/scenes/default.toml" --set grains.restitution=0.85
grep -q "restitution = 0.85" out.txt && ok || bad "override visible in resolved scene"

# A real run writes the result with the resolved scene inside.
# (A 2 x 2 lateral map of columns of 4 sigma in the 8 sigma box, in 3 bands between 2 and 30 sigma.)
expect_status 0 "tiny run" -- "$SHAKER" run "$SRC/tests/regression/tiny.toml" -o tiny.h5 --quiet --set sampling.lateral_column_width=3 --set 'sampling.lateral_bands=[2, 5, 12, 30]'
[ -f tiny.h5 ] && ok || bad "tiny.h5 written"
[ ! -e tiny.checkpoint.h5 ] && ok || bad "checkpoint removed after success"
$PY - <<'PYEOF' && ok || bad "output layout"
import h5py, numpy as np
f = h5py.File("tiny.h5", "r")
assert "count = 213" in f["/scene"].attrs["toml"].decode() if isinstance(f["/scene"].attrs["toml"], bytes) else "count = 213" in f["/scene"].attrs["toml"]
for k in ("mode", "version", "seed", "wall_seconds", "events", "collisions", "events_per_second", "grains"):
    assert k in f["/run"].attrs, k
np_, nz = f["/profiles/nu"].shape
assert np_ == 5 and f["/profiles/z"].shape == (nz,)
for k in ("T", "Tx", "Tz", "gamma3", "gamma4", "nu_err", "T_err", "gamma4_err"):
    assert f["/profiles/" + k].shape == (np_, nz), k
assert f["/vdf/counts"].shape[:2] == (np_, nz)
assert f["/profiles/ncoll"].shape == (nz,)
for k in ("time", "kinetic", "rotational", "potential", "injected", "dissipated"):
    assert f["/energy/" + k].ndim == 1, k
# nu integrates to the number of grains: sum(nu) * area * h / (pi/6) == N for every phase
area = 64.0
n = f["/profiles/nu"][()].sum(axis=1) * area / (np.pi / 6)
assert np.allclose(n, 213, rtol=1e-9), n
# (z, v) histograms: every grain of every sampled snapshot is counted once per phase, in its slab,
# unless it is faster than phase_space_vmax (30 sqrt(g sigma)) in that component: slab by slab
# the counts are those of the nu profile (4 cycles), short by at most 1% in all.
vz, vx = f["/phase_space/vz_counts"][()], f["/phase_space/vx_counts"][()]
assert vz.shape == (np_, nz, 120) and vx.shape == vz.shape and f["/phase_space/v_edges"].shape == (121,)
dz = f["/profiles/z"][1] - f["/profiles/z"][0]
per_slab = np.nan_to_num(f["/profiles/nu"][()]) * area * dz / (np.pi / 6) * 4
for h in (vz, vx):
    short = per_slab - h.sum(axis=2)
    assert np.all(short > -1e-6) and short.sum() <= 0.01 * per_slab.sum(), short
# Lateral map: 2 x 2 columns of 4 sigma (wanted 3), bands [2, 5, 12, 30]. Per phase the counts
# sum to the grains within the bands (2 <= z < 30, whole slabs of the nu profile) x 4 sampled cycles.
edges = f["/lateral/band_edges"][()]
assert np.array_equal(edges, [2, 5, 12, 30]), edges
assert np.array_equal(f["/lateral/column_width"][()], [4.0])
c, lz, lx = (f["/lateral/" + k][()] for k in ("counts", "vz_sum", "vx_sum"))
assert c.shape == (np_, 3, 2, 2) and lz.shape == c.shape and lx.shape == c.shape, c.shape
assert np.all(c == np.round(c)) and np.all(c >= 0)
z = f["/profiles/z"][()]
inside = (z > 2) & (z < 30)
want = f["/profiles/nu"][()][:, inside].sum(axis=1) * area * 1.0 / (np.pi / 6) * 4
assert np.allclose(c.sum(axis=(1, 2, 3)), want, rtol=1e-9, atol=1e-6), (c.sum(axis=(1, 2, 3)), want)
assert 0 < c.sum() < 213 * 4 * np_
# Velocity sums are finite and the mean v_z of each band is bounded.
assert np.all(np.isfinite(lz)) and np.all(np.isfinite(lx))
assert np.all(np.abs(lz.sum(axis=(2, 3))) <= 30 * c.sum(axis=(2, 3)))
# Each column's horizontal temperature is >= 0 (sum v^2 >= (sum v)^2 / n, Cauchy-Schwarz).
ly, lh = f["/lateral/vy_sum"][()], f["/lateral/vh2_sum"][()]
assert ly.shape == c.shape and lh.shape == c.shape
n = np.where(c > 0, c, 1)
assert np.all(lh - (lx ** 2 + ly ** 2) / n >= -1e-9 * (1 + lh)), (lh - (lx ** 2 + ly ** 2) / n).min()
assert np.all(lh[c > 0] > 0) and np.all(lh[c == 0] == 0)
PYEOF

# Refuses to overwrite; the earlier result stays intact.
cp tiny.h5 tiny.keep.h5
expect_status 2 "no overwrite" -- "$SHAKER" run "$SRC/tests/regression/tiny.toml" -o tiny.h5 --quiet
expect_err 'exists' "overwrite message"
cmp -s tiny.h5 tiny.keep.h5 && ok || bad "existing file untouched"

# Interrupted after 9 schedule stops, then resumed: same result as the uninterrupted run.
expect_status 1 "interrupted run" -- "$SHAKER" run "$SRC/tests/regression/tiny.toml" -o resumed.h5 --stop-after 9 --quiet --set sampling.lateral_column_width=3 --set 'sampling.lateral_bands=[2, 5, 12, 30]'
[ -f resumed.checkpoint.h5 ] && ok || bad "checkpoint written on interruption"
[ ! -e resumed.h5 ] && ok || bad "no partial result"
expect_status 0 "resume" -- "$SHAKER" resume resumed.checkpoint.h5 --quiet
expect_status 1 "interrupted cube" -- "$SHAKER" run "$SRC/tests/regression/tiny_cube.toml" -o cube_r.h5 --stop-after 7 --quiet
expect_status 0 "resume cube" -- "$SHAKER" resume cube_r.checkpoint.h5 --quiet
expect_status 0 "cube run" -- "$SHAKER" run "$SRC/tests/regression/tiny_cube.toml" -o cube.h5 --quiet
SAME="$SRC/tests/unit/app/same_output.py"
$PY "$SAME" tiny.h5 resumed.h5 && ok || bad "resumed output equals uninterrupted output"
$PY "$SAME" cube.h5 cube_r.h5 && ok || bad "resumed cube output equals uninterrupted output"
$PY - <<'PYEOF' && ok || bad "the lateral map is in the output (and so compared)"
import h5py
with h5py.File("tiny.h5", "r") as f:
    assert {"counts", "vz_sum", "vx_sum", "vy_sum", "vh2_sum", "band_edges"} <= set(f["lateral"].keys())
PYEOF

# dsmc mode: the same driver with the DSMC; interrupted-then-resumed equals uninterrupted.
expect_status 0 "check dsmc scene" -- "$SHAKER" check "$SRC/tests/regression/tiny_dsmc.toml"
grep -q "^\[dsmc\]" out.txt && ok || bad "check prints the [dsmc] section"
expect_status 0 "check dsmc knob warnings" -- "$SHAKER" check "$SRC/tests/regression/tiny_dsmc_cube.toml" --set dsmc.time_step=2
grep -q "^# warning: .*dsmc.time_step" out.txt && ok || bad "check prints a dsmc.time_step warning"
expect_status 0 "dsmc bed run" -- "$SHAKER" run "$SRC/tests/regression/tiny_dsmc.toml" -o dbed.h5 --quiet
expect_status 1 "interrupted dsmc bed" -- "$SHAKER" run "$SRC/tests/regression/tiny_dsmc.toml" -o dbed_r.h5 --stop-after 9 --quiet
expect_status 0 "resume dsmc bed" -- "$SHAKER" resume dbed_r.checkpoint.h5 --quiet
expect_status 0 "dsmc cube run" -- "$SHAKER" run "$SRC/tests/regression/tiny_dsmc_cube.toml" -o dcube.h5 --quiet
expect_status 1 "interrupted dsmc cube" -- "$SHAKER" run "$SRC/tests/regression/tiny_dsmc_cube.toml" -o dcube_r.h5 --stop-after 7 --quiet
expect_status 0 "resume dsmc cube" -- "$SHAKER" resume dcube_r.checkpoint.h5 --quiet
for pair in "dbed.h5 dbed_r.h5" "dcube.h5 dcube_r.h5"; do
  $PY "$SAME" $pair --mode dsmc --attrs events,collisions,plate_collisions,steps,candidates && ok || bad "dsmc: resumed output equals uninterrupted output ($pair)"
done
$PY - <<'PYEOF' && ok || bad "dsmc bed output: lateral map, every grain sampled, collisions"
import h5py, numpy as np
with h5py.File("dbed.h5", "r") as f:
    assert {"counts", "vz_sum", "vx_sum", "vy_sum", "vh2_sum"} <= set(f["lateral"].keys())
    n = f["/profiles/nu"][()].sum(axis=1) * 64.0 / (np.pi / 6)
    assert np.allclose(n, 213, rtol=1e-9), n
    assert f["/run"].attrs["collisions"] > 0
PYEOF
# hybrid mode: MD below the band, DSMC above; interrupted-then-resumed equals uninterrupted, and
# the band's bookkeeping is in /run.
expect_status 0 "check hybrid scene" -- "$SHAKER" check "$SRC/tests/regression/tiny_hybrid.toml"
grep -q "^\[hybrid\]" out.txt && ok || bad "check prints the [hybrid] section"
grep -q "^# warning" out.txt && bad "tiny hybrid scene gets no warning" || ok
expect_status 0 "check hybrid band warning" -- "$SHAKER" check "$SRC/tests/regression/tiny_hybrid.toml" --set hybrid.exchange_interval=2
grep -q "^# warning: hybrid.exchange_interval: a grain falling from the lid covers" out.txt && ok || bad "check warns of a band thinner than a flight per interval"
expect_status 0 "hybrid run" -- "$SHAKER" run "$SRC/tests/regression/tiny_hybrid.toml" -o hyb.h5 --quiet
expect_status 1 "interrupted hybrid" -- "$SHAKER" run "$SRC/tests/regression/tiny_hybrid.toml" -o hyb_r.h5 --stop-after 9 --quiet
expect_status 0 "resume hybrid" -- "$SHAKER" resume hyb_r.checkpoint.h5 --quiet
$PY "$SAME" hyb.h5 hyb_r.h5 --mode hybrid --attrs events,collisions,md_events,dsmc_events,band_to_dsmc,band_to_md,band_exchanges && ok || bad "hybrid: resumed output equals uninterrupted output"
$PY - <<'PYEOF' && ok || bad "hybrid output: handovers both ways, every grain sampled, the band's fields"
import h5py, numpy as np
with h5py.File("hyb.h5", "r") as f:
    a = f["/run"].attrs
    assert a["band_to_dsmc"] > 0 and a["band_to_md"] > 0, (a["band_to_dsmc"], a["band_to_md"])
    # 20 exchanges per cycle over 14 cycles; the last one, at the final stop, may round past it
    assert a["band_exchanges"] in (279, 280), a["band_exchanges"]
    n = f["/profiles/nu"][()].sum(axis=1) * 64.0 / (np.pi / 6)
    assert np.allclose(n, 213, rtol=1e-9), n  # every grain is sampled once, whichever solver holds it
    # the band's fields from each solver add up to the whole
    md, ds = np.nan_to_num(f["/band/nu_md"][()]), np.nan_to_num(f["/band/nu_dsmc"][()])
    assert np.allclose(md + ds, np.nan_to_num(f["/profiles/nu"][()]), rtol=0, atol=1e-12)
    assert md.sum() > 0 and ds.sum() > 0
    assert list(f["/band/edges"][()]) == [14.0, 20.0]
    assert not any(k.startswith("band_sampler") for k in f.keys())
PYEOF
printf '[scene]\nmode = "hybrid"\n[hybrid]\nband = "manual"\nband_bottom = 40\nband_top = 30\n' > bad_hybrid.toml
expect_status 2 "bad hybrid scene" -- "$SHAKER" check bad_hybrid.toml
expect_err '^error: bad_hybrid.toml: hybrid.band_top: must lie above hybrid.band_bottom \(given 30 with band_bottom 40' "hybrid band message"
printf '[scene]\nmode = "dsmc"\n[dsmc]\ncollison = "enskog"\nweight = 2\n' > bad_dsmc.toml
expect_status 2 "bad dsmc scene" -- "$SHAKER" check bad_dsmc.toml
expect_err '^error: bad_dsmc.toml: dsmc.collison: .*did you mean "dsmc.collision"' "dsmc key suggestion"
expect_err '^error: bad_dsmc.toml: dsmc.weight: not available in this version \(given 2, allowed 1' "dsmc weight message"
expect_status 2 "resume of a non-checkpoint" -- "$SHAKER" resume tiny.h5
expect_status 2 "resume of a missing file" -- "$SHAKER" resume nothere.h5

finish
