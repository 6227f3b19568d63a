"""Solar wing FE model: mass properties, spin matrices, mesh convergence of the spinning
frequencies, the calibrated geometry against its targets, bad config rejected, the typed
parameters and their config mapping."""
import copy
from dataclasses import FrozenInstanceError, replace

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


def _wing_mesh(wing, mesh=None, **geometry):
    """The mesh of the ``solar_wing`` section ``wing``, with another mesh density (a dict of
    WingMeshSpec fields) and geometry values."""
    p = ws.wing_params_from_config(wing)
    if geometry:
        p = replace(p, geometry=replace(p.geometry, **geometry))
    if mesh:
        p = replace(p, mesh=sw.WingMeshSpec(**mesh))
    return sw.build_mesh(p)


@pytest.fixture(scope="module")
def coarse(wing):
    mesh = _wing_mesh(wing, {"n_span": 2, "n_width_inner": 2, "n_width_outer": 1, "n_arm": 2})
    return mesh, sw.assemble(mesh), sw.assemble(mesh, full=True)


def test_mass_and_inertia_from_M_match_geometry_sums(coarse):
    mesh, _, full = coarse
    fe = sw.mass_properties(mesh, full["M"])
    geo = sw.geometric_mass_properties(mesh)
    assert fe["mass_kg"] == pytest.approx(geo["mass_kg"], rel=1e-10)
    assert np.allclose(fe["first_moment_kg_m"], geo["first_moment_kg_m"], rtol=1e-10, atol=1e-9)
    assert np.allclose(fe["hinge_inertia_kg_m2"], geo["hinge_inertia_kg_m2"], rtol=1e-9, atol=1e-8)


def test_inset_arms_mesh_is_consistent(wing):
    mesh = _wing_mesh(wing, {"n_span": 2, "n_width_inner": 2, "n_width_outer": 1, "n_arm": 2}, yoke_tip_fraction=0.6)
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
    mesh = _wing_mesh(wing, mesh_cfg)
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
    ev = wc.verify(ws.wing_params_from_config(wing), ws.targets_from_config(wing))
    tol = wing["calibration"]["tolerance_frequency"]
    assert max(abs(v) for k, v in ev.residuals.items() if k.startswith("mode_")) <= tol
    assert ev.description[:6] == [m["description"] for m in wing["calibration"]["targets"]["modes"]]


def test_unreachable_tolerance_fails_with_the_residuals(wing):
    bad = replace(ws.targets_from_config(wing), tolerance_frequency=1e-6)
    with pytest.raises(wc.CalibrationError, match=r"residuals: mode_1: [+-]\d"):
        wc.verify(ws.wing_params_from_config(wing), bad)


def test_spin_sweep_softens_the_first_mode_and_stiffens_the_second(wing, root, tmp_path):
    mesh = _wing_mesh(wing, {"n_span": 6, "n_width_inner": 6, "n_width_outer": 1, "n_arm": 8})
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
    # the spin table from the data in memory is the one from the artefact written from it
    import yaml

    from flexsc.io.artefacts import as_artefact, load, write_h5
    with open(root / "workflow" / "reference" / "book_values_solar_wing.yaml") as fh:
        book = yaml.safe_load(fh)
    write_h5(tmp_path / "modal.h5", data, config={})
    assert ws.spin_table(as_artefact(data), book).equals(ws.spin_table(load(tmp_path / "modal.h5"), book))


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
    cfg["calibration"].update(free=["nonstructural_mass", "panel_thickness"])
    params, targets = ws.wing_params_from_config(cfg), ws.targets_from_config(cfg)
    g = params.geometry
    start = replace(params, geometry=replace(g, nonstructural_mass=1.15 * g.nonstructural_mass,
                                             panel_thickness=0.93 * g.panel_thickness))
    before = np.array(list(wc.evaluate(start, targets).residuals.values()))
    geo, ev, opt = wc.calibrate(start, targets, ws.free_parameters_from_config(cfg), 15)
    after = np.array(list(ev.residuals.values()))
    assert opt.status > 0 and np.sum(after**2) < 0.2 * np.sum(before**2)
    for k in ("nonstructural_mass", "panel_thickness"):
        assert getattr(geo, k) == pytest.approx(wing["geometry"][k], rel=0.03)
    wc.verify(replace(params, geometry=geo), targets, ev)


# ------------------------------------------------------------------ typed parameters and their config mapping
def test_typed_parameters_hold_python_numbers_and_are_frozen(wing):
    p = ws.wing_params_from_config(wing)
    assert p.geometry.panel_length == wing["geometry"]["panel_length"]
    assert type(replace(p.geometry, panel_length=np.float64(1.5)).panel_length) is float
    assert type(sw.WingMeshSpec(np.int64(4), 4, 1, 5).n_span) is int
    assert p.yoke.G == pytest.approx(p.yoke.E / 2.6)
    assert p.drilling_factor == wing["drilling_factor"]
    with pytest.raises(FrozenInstanceError):
        p.geometry.panel_length = 2.0
    # the stage maps the dataclass fields one to one: every geometry key of the config is a field
    from dataclasses import fields
    assert {f.name for f in fields(sw.WingGeometry)} == set(wing["geometry"])
    t = ws.targets_from_config(wing)
    assert [m.description for m in t.modes] == [m["description"] for m in wing["calibration"]["targets"]["modes"]]
    assert t.tolerance_mass == wing["calibration"]["tolerance_mass"]
    fp = ws.free_parameters_from_config(wing)
    assert fp.names == tuple(wing["calibration"]["free"])
    assert fp.bounds[0] == tuple(wing["calibration"]["bounds"][fp.names[0]])
    with pytest.raises(ValueError, match="not WingGeometry fields"):
        wc.FreeParameters(names=("panel_mass",), bounds=((1.0, 2.0),))


@pytest.mark.parametrize("edit,words", [
    (lambda w: w["geometry"].pop("panel_length"), ["solar_wing.geometry.panel_length", "missing"]),
    (lambda w: w["geometry"].update(panel_lenght=1.0), ["solar_wing.geometry.panel_lenght", "unknown",
                                                         "panel_length"]),
    (lambda w: w["mesh"].pop("n_arm"), ["solar_wing.mesh.n_arm", "missing"]),
    (lambda w: w["materials"]["panel"].update(G=1e9), ["solar_wing.materials.panel.G", "unknown"]),
    (lambda w: w["materials"].pop("yoke"), ["solar_wing.materials.yoke", "missing"]),
    (lambda w: w["calibration"]["targets"]["modes"][1].pop("frequency_hz"),
     ["solar_wing.calibration.targets.modes[1].frequency_hz", "missing"]),
    (lambda w: w["calibration"].pop("tolerance_mass"), ["solar_wing.calibration.tolerance_mass", "missing"]),
    (lambda w: w["calibration"]["bounds"].pop("panel_width"), ["solar_wing.calibration.bounds.panel_width",
                                                               "missing"]),
])
def test_config_mapping_names_the_dotted_key(wing, edit, words):
    bad = copy.deepcopy(wing)
    edit(bad)
    with pytest.raises(ConfigError) as err:
        ws.wing_params_from_config(bad)
        ws.targets_from_config(bad)
        ws.free_parameters_from_config(bad)
    for w in words:
        assert w in str(err.value)


# ------------------------------------------------------------------ fast paths (assembly, modes, sweep, figure)
def _reference_assembly(mesh):
    """Independent assembly: every element's matrices computed on their own (fe.plate directly)
    and scattered entry by entry (np.add.at), free DOFs selected by fancy indexing."""
    import scipy.sparse as sp
    from flexsc.fe.plate import beam_element, beam_frame, plate_element, transform

    g, pm, ym = mesh.geometry, mesh.panel, mesh.yoke
    nt = mesh.n_nodes * sw.NDOF
    K, M = np.zeros((nt, nt)), np.zeros((nt, nt))
    for e, pid in zip(mesh.plates, mesh.plate_panel):
        P = mesh.xyz[e]
        jt = pid < 0
        dx, dy = (np.round((P[2, :2] - P[0, :2]) * 1e9) / 1e9)        # element sizes to 1 nm, as assembled
        el = plate_element(dx / 2, dy / 2,
                           g.joint_thickness if jt else g.panel_thickness, pm.E, pm.nu, pm.rho,
                           g.joint_nonstructural_mass if jt else g.nonstructural_mass, mesh.drill)
        d = (e[:, None] * 6 + np.arange(6)).ravel()
        np.add.at(K, (d[:, None], d[None, :]), el.K)
        np.add.at(M, (d[:, None], d[None, :]), el.M)
    r, tw = g.yoke_tube_radius, g.yoke_tube_wall
    A = np.pi * (r**2 - (r - tw) ** 2)
    I = np.pi / 4 * (r**4 - (r - tw) ** 4)
    for n0, n1 in mesh.beams:
        p0, p1 = mesh.xyz[n0], mesh.xyz[n1]
        el = beam_element(float(np.linalg.norm(p1 - p0)), ym.E, ym.G, ym.rho, A, I, I, 2 * I)
        Lam = transform(beam_frame(p0, p1), 2)
        d = np.concatenate([n0 * 6 + np.arange(6), n1 * 6 + np.arange(6)])
        np.add.at(K, (d[:, None], d[None, :]), Lam.T @ el.K @ Lam)
        np.add.at(M, (d[:, None], d[None, :]), Lam.T @ el.M @ Lam)
    idx = np.flatnonzero(mesh.dof_map.ravel() >= 0)
    return sp.csc_matrix(K), sp.csc_matrix(M), idx


@pytest.mark.parametrize("tip", [1.0, 0.6])
def test_assembly_matches_an_element_by_element_reference(wing, tip):
    mesh = _wing_mesh(wing, {"n_span": 3, "n_width_inner": 2, "n_width_outer": 1, "n_arm": 3}, yoke_tip_fraction=tip)
    K, M, idx = _reference_assembly(mesh)
    full, free = sw.assemble_all(mesh)
    for A, B in ((full["K"], K), (full["M"], M), (free.K0, K[idx][:, idx]), (free.M, M[idx][:, idx])):
        assert abs(A - B).max() <= 1e-13 * abs(B).max()
    # the restriction of assemble_all is restrict()'s, and a second mesh (another pattern in the
    # kept caches) does not disturb the first
    other = _wing_mesh(wing, {"n_span": 2, "n_width_inner": 4, "n_width_outer": 1, "n_arm": 2})
    sw.assemble(other)
    again = sw.restrict(mesh, sw.assemble(mesh, full=True))
    for k in ("M", "K0", "G1", "K_Omega"):
        assert abs(getattr(again, k) - getattr(free, k)).max() == 0.0
    assert np.array_equal(again.f_c, free.f_c)


def test_spin_integrals_match_the_einsum_definition():
    from flexsc.fe.plate import E_SPIN, P_SPIN, plate_element, spin_integrals

    e = plate_element(0.3, 0.2, 0.015, 28e9, 0.3, 150.0, 4.0)
    r = np.column_stack([e.xy + [2.0, 0.5], np.full(len(e.weight), 0.1)])
    G1, KO, fc = spin_integrals(e.N, e.weight, r)
    assert np.allclose(G1, 2 * np.einsum("q,qia,ij,qjb->ab", e.weight, e.N, E_SPIN, e.N), rtol=0, atol=1e-14 * abs(G1).max())
    assert np.allclose(KO, np.einsum("q,qia,ij,qjb->ab", e.weight, e.N, P_SPIN, e.N), rtol=0, atol=1e-14 * abs(KO).max())
    assert np.allclose(fc, np.einsum("q,qia,ij,qj->a", e.weight, e.N, P_SPIN, r), rtol=0, atol=1e-14 * abs(fc).max())


@pytest.fixture(scope="module")
def study_mesh(wing):
    mesh = _wing_mesh(wing, {"n_span": 4, "n_width_inner": 4, "n_width_outer": 1, "n_arm": 5})
    return mesh, sw.assemble(mesh)


def test_banded_cantilever_modes_match_arpack_generalized_mode(study_mesh):
    """The banded symmetric shift-invert (structures.solar_wing._BandedShiftInvert) against
    eigsh's own generalized shift-invert mode with SuperLU: the wing's two lowest frequencies
    are reproducible to ~1e-10 only (ill-conditioned in double precision: the same solver on
    matrices equal to 1e-16 moves them that much), the others to ~1e-12."""
    import scipy.sparse.linalg as spla

    _, mats = study_mesh
    before = [(X.data.copy(), X.indices.copy(), X.indptr.copy()) for X in (mats.K0, mats.M)]
    f, Phi = sw.cantilever_modes(mats, 12)
    for X, (d, i, p) in zip((mats.K0, mats.M), before):       # the inputs are left alone
        assert np.array_equal(X.data, d) and np.array_equal(X.indices, i) and np.array_equal(X.indptr, p)
    lam, ref = spla.eigsh(mats.K0, k=12, M=mats.M, sigma=-1e-2, which="LM", v0=np.ones(mats.M.shape[0]))
    fref = np.sqrt(np.sort(lam)) / (2 * np.pi)
    assert np.max(np.abs(f / fref - 1)) < 1e-8
    ref = ref[:, np.argsort(lam)]
    ref /= np.sqrt(np.einsum("ij,ij->j", ref, mats.M @ ref))
    s = np.sign(np.sum(ref * Phi, axis=0))
    assert np.abs(Phi - ref * s).max() < 1e-6 * np.abs(ref).max()
    assert np.allclose(Phi.T @ (mats.M @ Phi), np.eye(12), atol=1e-10)
    # sign convention: the first of the (mirror-tied) largest entries is positive
    a = np.abs(Phi)
    first = np.argmax(a >= (1 - 1e-6) * a.max(axis=0), axis=0)
    assert np.all(Phi[first, np.arange(12)] > 0)


def test_banded_shift_invert_refuses_an_indefinite_pencil(study_mesh):
    _, mats = study_mesh
    f, _ = sw.cantilever_modes(mats, 3)
    with pytest.raises(ValueError, match="positive definite"):
        sw._BandedShiftInvert(mats.K0, mats.M, (2 * np.pi * f[1]) ** 2)     # between modes 2 and 3


def test_sweep_with_the_wing_lu_options_matches_the_default_factorisation(study_mesh):
    from flexsc.modal.spin_sweep import spin_sweep

    _, mats = study_mesh
    f, _ = sw.cantilever_modes(mats, 1)
    w10 = 2 * np.pi * f[0]
    Om = np.array([0.0, 0.25, 0.5]) * w10
    a = spin_sweep(mats, Om, 6, tol=1e-8)
    b = spin_sweep(mats, Om, 6, tol=1e-8, lu_options=sw.PENCIL_LU_OPTIONS, omega_lowest=w10)
    assert np.nanmax(np.abs(b.frequency / a.frequency - 1)) < 1e-8
    assert np.array_equal(a.branch, b.branch) and np.array_equal(a.stable, b.stable)


def test_real_times_complex_is_the_complex_product():
    import scipy.sparse as sp
    from flexsc.modal.complex_modes import _real_times

    rng = np.random.default_rng(3)
    A = sp.random(40, 30, density=0.2, random_state=4, format="csc")
    X = rng.standard_normal((30, 5)) + 1j * rng.standard_normal((30, 5))
    assert np.array_equal(_real_times(A, X), A @ X)
    assert np.array_equal(_real_times(A, X[:, ::2]), A @ X[:, ::2])          # a non-contiguous view


def _per_element_mode_shapes(modal, mesh_art, n: int, path, title: str) -> None:
    """Fig 3.9 as it was drawn before: one line artist per element (the reference)."""
    from flexsc.io.figures import plt, save_figure

    xyz, dmap = np.asarray(mesh_art["nodes/xyz"]), np.asarray(mesh_art["dof_map"])
    Phi, f = np.asarray(modal["cantilever/Phi"]), np.asarray(modal["cantilever/frequency_hz"])
    desc = modal["cantilever/description"]
    plates, beams = np.asarray(mesh_art["plates"]), np.asarray(mesh_art["beams"])
    fig = plt.figure(figsize=(13, 7))
    span = np.ptp(xyz, axis=0).max()
    for i in range(n):
        u = np.zeros(dmap.shape)
        u[dmap >= 0] = Phi[dmap[dmap >= 0], i]
        p = xyz + u[:, :3] * (0.15 * span / np.abs(u[:, :3]).max())
        ax = fig.add_subplot(2, 3, i + 1, projection="3d")
        for e in plates:
            q = p[np.append(e, e[0])]
            ax.plot(q[:, 0], q[:, 1], q[:, 2], color="tab:blue", lw=0.4)
        for e in beams:
            q = p[e]
            ax.plot(q[:, 0], q[:, 1], q[:, 2], color="tab:red", lw=1.5)
        ax.set_title(f"#{i + 1}: {f[i]:.3f} Hz\n{desc[i]}", fontsize=9)
        ax.set_xlabel("x_s [m]")
        ax.set_ylabel("y_s [m]")
        ax.set_zlim(-0.3 * span, 0.3 * span)
        ax.view_init(elev=25, azim=-60)
    fig.suptitle(title)
    fig.tight_layout()
    save_figure(fig, path, dpi=110)


def test_mode_shape_figure_is_the_per_element_drawing(tmp_path, coarse):
    """Fig 3.9 draws each element kind as one line collection: pixel for pixel the drawing with
    one line artist per element."""
    from PIL import Image

    from flexsc.reports import solar_wing as wr

    mesh, mats, _ = coarse
    f, Phi = sw.cantilever_modes(mats, 6)
    modal = {"cantilever/Phi": Phi, "cantilever/frequency_hz": f,
             "cantilever/description": sw.describe(sw.classify_modes(mesh, mats.M, Phi)[0])}
    art = {"nodes/xyz": mesh.xyz, "dof_map": mesh.dof_map, "plates": mesh.plates, "beams": mesh.beams}
    wr.plot_mode_shapes(modal, art, 6, tmp_path / "new.png", "t")
    _per_element_mode_shapes(modal, art, 6, tmp_path / "ref.png", "t")
    a = np.asarray(Image.open(tmp_path / "new.png").convert("RGB"))
    b = np.asarray(Image.open(tmp_path / "ref.png").convert("RGB"))
    assert a.shape == b.shape and np.array_equal(a, b)


# ------------------------------------------------ your own wing: solar_wing.calibration.mode
def _longer_panels(wing, mode):
    w = copy.deepcopy(wing)
    w["geometry"]["panel_length"] = 1.686             # 25 % longer panels: misses Table 3.8
    w["calibration"]["mode"] = mode
    return w


def test_verify_of_a_changed_wing_names_the_keys_and_what_to_do(wing):
    with pytest.raises(ConfigError) as err:
        ws.calibration_data(_longer_panels(wing, "verify"))
    msg = str(err.value)
    for words in ("solar_wing.calibration.mode", "'verify'", "solar_wing.calibration.targets.modes[0]",
                  "solar_wing.calibration.targets.hinge_inertia_kg_m2", "solar_wing.calibration.tolerance_frequency",
                  "set solar_wing.calibration.mode: none to use this wing as it is, or refit"):
        assert words in msg, msg


def test_mode_none_uses_the_wing_as_given(wing):
    data, attrs, geo = ws.calibration_data(_longer_panels(wing, "none"))
    assert attrs["mode"] == "none" and attrs["status"] == "as given"
    assert geo.panel_length == 1.686
    assert attrs["max_abs_frequency_residual"] > 0.1            # reported, not checked
    assert data["geometry"]["panel_length"].description.startswith("as given")


def test_mode_verify_of_the_default_wing_passes(wing):
    data, attrs, geo = ws.calibration_data(copy.deepcopy(wing))
    assert attrs["mode"] == "verify" and attrs["status"] == "pinned"
    assert attrs["max_abs_frequency_residual"] <= wing["calibration"]["tolerance_frequency"]


def test_unknown_calibration_mode_is_refused(wing):
    w = copy.deepcopy(wing)
    w["calibration"]["mode"] = "skip"
    with pytest.raises(ConfigError, match=r"solar_wing\.calibration\.mode.*'skip'.*verify"):
        check_solar_wing(w)


_SCRIPT = """
import sys
from types import SimpleNamespace
from flexsc.io.config import ConfigError
from flexsc.core.errors import NumericalFailure
from flexsc.io.debug import run_rule_script

def main(smk):
    if smk.rule == "other":
        raise KeyError("a bug")
    if smk.rule == "numerical":
        raise NumericalFailure("a solve failed", {"rtol": 1e-8}, ("x.rtol",))
    raise ConfigError("config key 'a.b': value 1 not allowed; allowed: 2")

run_rule_script(main, {"snakemake": SimpleNamespace(rule=sys.argv[1])}, __file__)
"""


@pytest.mark.parametrize("rule, words", [("my_rule", ["rule my_rule: ConfigError: config key 'a.b'"]),
                                         ("numerical", ["NumericalFailure", "x.rtol"])])
def test_a_job_error_naming_its_keys_prints_no_traceback(tmp_path, root, rule, words):
    """A ConfigError or NumericalFailure of a rule job ends it with its message only (and leaves
    it for the Snakefile's onerror, flexsc.io.rule_io.print_job_errors); other errors keep their
    traceback."""
    import subprocess
    import sys

    from flexsc.io import rule_io

    script = tmp_path / "job.py"
    script.write_text(_SCRIPT)
    env = {"PYTHONPATH": str(root / "workflow"), "PATH": "/usr/bin:/bin"}
    run = subprocess.run([sys.executable, str(script), rule], cwd=tmp_path, capture_output=True, text=True, env=env)
    assert run.returncode == 1
    assert "Traceback" not in run.stderr, run.stderr
    for w in words:
        assert w in run.stderr, run.stderr
    saved = (tmp_path / rule_io.ERROR_DIR / f"{rule}.txt").read_text()
    assert words[0] in saved
    bug = subprocess.run([sys.executable, str(script), "other"], cwd=tmp_path, capture_output=True, text=True, env=env)
    assert bug.returncode == 1 and "Traceback" in bug.stderr and "KeyError" in bug.stderr
