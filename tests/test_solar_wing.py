"""Solar wing FE model: mass properties, spin matrices, mesh convergence of the spinning
frequencies, the calibrated geometry against its targets, bad config rejected."""
import copy

import numpy as np
import pytest

from conftest import expect_config_error

from flexsc.structures import solar_wing as sw
from flexsc.structures import wing_calibration as wc
from flexsc.stages import solar_wing as ws
from flexsc.stages.solar_wing import check_solar_wing
from flexsc.modal.complex_modes import complex_modes
from flexsc.io.config import ConfigError


@pytest.fixture(scope="module")
def cfg(default_config):
    return copy.deepcopy(default_config)


@pytest.fixture(scope="module")
def wing(cfg):
    return copy.deepcopy(cfg["solar_wing"])


@pytest.fixture(scope="module")
def coarse(wing):
    mesh = sw.wing_from_config(wing, mesh_cfg={"n_span": 2, "n_width_inner": 2, "n_width_outer": 1, "n_arm": 2})
    return mesh, sw.assemble(mesh), sw.assemble(mesh, full=True)


def test_mass_and_inertia_from_M_match_geometry_sums(coarse):
    mesh, _, full = coarse
    fe = sw.mass_properties(mesh, full["M"])
    geo = sw.geometric_mass_properties(mesh)
    assert fe["mass_kg"] == pytest.approx(geo["mass_kg"], rel=1e-10)
    assert np.allclose(fe["first_moment_kg_m"], geo["first_moment_kg_m"], rtol=1e-10, atol=1e-9)
    assert np.allclose(fe["hinge_inertia_kg_m2"], geo["hinge_inertia_kg_m2"], rtol=1e-9, atol=1e-8)


def test_inset_arms_mesh_is_consistent(wing):
    g = dict(wing["geometry"], yoke_tip_fraction=0.6)
    mesh = sw.wing_from_config(wing, geometry=g, mesh_cfg={"n_span": 2, "n_width_inner": 2, "n_width_outer": 1,
                                                           "n_arm": 2})
    full = sw.assemble(mesh, full=True)
    fe, geo = sw.mass_properties(mesh, full["M"]), sw.geometric_mass_properties(mesh)
    assert np.allclose(fe["hinge_inertia_kg_m2"], geo["hinge_inertia_kg_m2"], rtol=1e-9, atol=1e-8)
    from flexsc.fe.plate import rigid_body_vectors
    R = rigid_body_vectors(mesh.xyz)
    assert abs(full["K"] @ R).max() < 1e-9 * abs(full["K"]).max()


def test_free_wing_has_six_rigid_body_modes_and_spin_matrices_have_their_symmetry(coarse):
    mesh, mats, full = coarse
    K = full["K"].toarray()
    w = np.linalg.eigvalsh(K)
    assert np.sum(np.abs(w) < 1e-10 * np.abs(w).max()) == 6
    for A in (mats.M, mats.K0, mats.K_Omega):
        assert abs(A - A.T).max() <= 1e-12 * abs(A).max()
    assert abs(mats.G1 + mats.G1.T).max() <= 1e-12 * abs(mats.G1).max()
    assert np.linalg.eigvalsh(mats.M.toarray()).min() > 0
    assert np.linalg.eigvalsh(mats.K0.toarray()).min() > 0          # clamped root: no rigid modes


def test_cantilever_modes_are_mass_normalised_and_classified(coarse):
    mesh, mats, _ = coarse
    f, Phi = sw.cantilever_modes(mats, 8)
    assert np.allclose(Phi.T @ (mats.M @ Phi), np.eye(8), atol=1e-9)
    fam, fr = sw.classify_modes(mesh, mats.M, Phi)
    assert np.allclose(fr.sum(axis=1), 1.0) and np.all(fam >= 0) and fr.max(axis=1).min() > 0.99
    d = sw.describe(fam)
    assert d[0] == "1st out-of-plane bending"
    assert sw.mode_families(["2nd torsion", "1st in plane bending"]) == [(1, 2), (2, 1)]


def _spin_freqs(wing, mesh_cfg, star=0.5, n=6):
    mesh = sw.wing_from_config(wing, mesh_cfg=mesh_cfg)
    mats = sw.assemble(mesh)
    f0, _ = sw.cantilever_modes(mats, n)
    w10 = 2 * np.pi * f0[0]
    cm = complex_modes(*mats.at_spin(star * w10), n, sigma=-0.5 * w10)
    return np.sort(cm.frequency) / (2 * np.pi)


def test_spinning_frequencies_converge_with_the_mesh(wing):
    # three meshes, each twice as fine as the last (docs/solar_wing.md reports 6-12-24)
    meshes = [{"n_span": n, "n_width_inner": n, "n_width_outer": 1, "n_arm": n + n // 4} for n in (4, 8, 16)]
    f = [_spin_freqs(wing, m) for m in meshes]
    d_coarse = np.abs(f[0] / f[2] - 1)
    d_medium = np.abs(f[1] / f[2] - 1)
    assert np.all(d_medium <= d_coarse + 1e-6)       # the differences shrink with refinement
    assert d_medium.max() < 0.01                     # and the middle mesh is within 1 % of the finest


def test_pinned_geometry_meets_the_calibration_targets(wing):
    ev = wc.verify(wing, wing["geometry"])
    tol = wing["calibration"]["tolerance_frequency"]
    assert max(abs(v) for k, v in ev.residuals.items() if k.startswith("mode_")) <= tol
    assert ev.description[:6] == [m["description"] for m in wing["calibration"]["targets"]["modes"]]


def test_unreachable_tolerance_fails_with_the_residuals(wing):
    bad = copy.deepcopy(wing)
    bad["calibration"]["tolerance_frequency"] = 1e-6
    with pytest.raises(wc.CalibrationError, match=r"residuals: mode_1: [+-]\d"):
        wc.verify(bad, bad["geometry"])


def test_spin_sweep_softens_the_first_mode_and_stiffens_the_second(wing, root):
    mesh = sw.wing_from_config(wing, mesh_cfg={"n_span": 6, "n_width_inner": 6, "n_width_outer": 1, "n_arm": 8})
    w = copy.deepcopy(wing)
    w["modal"] = {"n_modes": 6, "spin": {"omega_star_max": 0.5, "n_points": 6, "extra_points": [0.1]}}
    data, _ = ws.modal_data(mesh, w, {"tol": 1e-8, "shift_fraction": 0.5})
    ft = data["modes"]["tracked_frequency_hz"].value
    star = data["spin"]["omega_star"].value
    assert np.all(np.diff(ft[:, 0]) < 0) and np.all(np.diff(ft[:, 1]) > 0)
    # the book's shape of the curve: f1(0.5)/f1(0) = 0.257/0.318, f1(0.1)/f1(0) = 0.315/0.318
    r05 = ft[star == 0.5, 0][0] / ft[0, 0]
    r01 = ft[np.isclose(star, 0.1), 0][0] / ft[0, 0]
    assert r05 == pytest.approx(0.257 / 0.318, rel=0.03)
    assert r01 == pytest.approx(0.315 / 0.318, rel=0.01)
    Phi = data["cantilever"]["Phi"].value
    M = data["matrices"]["M"].value
    assert np.allclose(Phi.T @ (M @ Phi), np.eye(Phi.shape[1]), atol=1e-9)
    assert data["hinge_inertia_kg_m2"].value.shape == (3, 3)


@pytest.fixture(scope="module")
def schema(root):
    return root / "workflow" / "schemas" / "config.schema.yaml"


@pytest.mark.parametrize("path,value,words", [
    (("geometry", "panel_thickness"), 0.0, ["solar_wing.geometry.panel_thickness", "> 0"]),
    (("geometry", "yoke_length"), -1.0, ["solar_wing.geometry.yoke_length", "> 0"]),
    (("materials", "panel", "E"), 0.0, ["solar_wing.materials.panel.E", "> 0"]),
    (("materials", "yoke", "rho"), -2700.0, ["solar_wing.materials.yoke.rho", "> 0"]),
    (("materials", "yoke", "nu"), 0.5, ["solar_wing.materials.yoke.nu", "< 0.5"]),
    (("mesh", "n_span"), 1, ["solar_wing.mesh.n_span", ">= 2", "six modes"]),
])
def test_schema_rejects_bad_wing_config(cfg, schema, path, value, words):
    expect_config_error(cfg, schema, path, value, words, root_key="solar_wing")


def test_semantic_checks(wing):
    bad = copy.deepcopy(wing)
    bad["geometry"]["yoke_tube_wall"] = bad["geometry"]["yoke_tube_radius"]
    with pytest.raises(ConfigError, match="yoke_tube_wall"):
        check_solar_wing(bad)
    bad = copy.deepcopy(wing)
    bad["mesh"]["n_width_inner"] = 3
    with pytest.raises(ConfigError, match="n_width_inner"):
        check_solar_wing(bad)


def test_refit_recovers_a_perturbed_geometry(wing):
    cfg = copy.deepcopy(wing)
    cfg["mesh"] = {"n_span": 4, "n_width_inner": 4, "n_width_outer": 1, "n_arm": 5}
    cfg["calibration"].update(free=["nonstructural_mass", "panel_thickness"], max_evaluations=15)
    start = dict(cfg["geometry"], nonstructural_mass=1.15 * cfg["geometry"]["nonstructural_mass"],
                 panel_thickness=0.93 * cfg["geometry"]["panel_thickness"])
    before = np.array(list(wc.evaluate(cfg, start).residuals.values()))
    geo, ev, opt = wc.calibrate(cfg, x0=start)
    after = np.array(list(ev.residuals.values()))
    assert opt.status > 0 and np.sum(after**2) < 0.2 * np.sum(before**2)
    for k in ("nonstructural_mass", "panel_thickness"):
        assert geo[k] == pytest.approx(wing["geometry"][k], rel=0.03)
    wc.verify(cfg, geo, ev)
