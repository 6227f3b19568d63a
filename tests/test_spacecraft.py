"""Spacecraft with rotating wings (book 2.4, 3.3): inertia structure, Eq 3.4, the fe path
against a brute-force particle computation, the equations against the Lagrangian, quaternion
norm, angular-momentum invariant, first- vs zero-order, frequency limits, bad config."""
import copy
from pathlib import Path

import numpy as np
import pytest
import yaml

from flexsc import spacecraft as sc
from flexsc.stages.spacecraft import book_model_from_config, check_spacecraft, fe_model_from_config
from spacecraft_fixtures import _DictArt, synthetic_wing
from flexsc.io.artefacts import Q, load, write_h5
from flexsc.io.config import ConfigError, validate_config

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
BOOK = yaml.safe_load((ROOT / "workflow" / "reference" / "book_values_spacecraft.yaml").read_text())
CFG = CONFIG["spacecraft"]


@pytest.fixture(scope="module")
def book():
    return book_model_from_config(CFG)


@pytest.fixture(scope="module")
def synth():
    """A two-wing model from a synthetic point-mass wing written and read in the artefact
    interface of results/modal/solar_wing.h5."""
    rng = np.random.default_rng(7)
    w = synthetic_wing(rng, nx=5, ny=3)
    return w, _DictArt(w)


@pytest.fixture(scope="module")
def fe(synth, tmp_path_factory):
    w, _ = synth
    path = tmp_path_factory.mktemp("wing") / "solar_wing.h5"
    data = {"matrices": {k: Q(v, "SI") for k, v in w["matrices"].items()},
            "nodes": {"xyz": Q(w["nodes"]["xyz"], "m")}, "dof_map": Q(w["dof_map"], "1"),
            "cantilever": {"frequency_hz": Q(w["cantilever"]["frequency_hz"], "Hz"),
                           "Phi": Q(w["cantilever"]["Phi"], "kg^-0.5"),
                           "description": Q(w["cantilever"]["description"], "1")},
            "mass_kg": Q(w["mass_kg"], "kg"), "first_moment_kg_m": Q(w["first_moment_kg_m"], "kg m"),
            "hinge_inertia_kg_m2": Q(w["hinge_inertia_kg_m2"], "kg m^2")}
    write_h5(path, data, config={})
    blocks, omega, desc = sc.wing_from_artefact(load(path), 5)
    return fe_model_from_config(CFG, blocks, omega, desc)


def _brute(model, w, g, gd, om, eta, deta):
    """Kinetic energy and angular momentum about o summed over the point masses."""
    m, xyz = w["point_mass"], w["nodes"]["xyz"]
    Phi = w["cantilever"]["Phi"][:, :model.parts[0].n]
    Jp = np.diag(CFG["platform_inertia"])
    T, H, J = 0.5 * om @ Jp @ om, Jp @ om, Jp.copy()
    for part, sl in zip(model.parts, model._slices):
        u = (Phi @ eta[sl]).reshape(-1, 3)
        ud = (Phi @ deta[sl]).reshape(-1, 3)
        Qm, dQ = part.P @ sc.Rx(g), part.P @ sc.dRx(g)
        r = part.r + (xyz + u) @ Qm
        v = np.cross(om, r) + gd * (xyz + u) @ dQ + ud @ Qm
        T += 0.5 * (m * (v * v).sum(1)).sum()
        H += (m[:, None] * np.cross(r, v)).sum(0)
        r0 = part.r + xyz @ Qm
        J += sum(mi * (ri @ ri * np.eye(3) - np.outer(ri, ri)) for mi, ri in zip(m, r0))
    return T, H, J


def test_inertia_symmetric_positive_definite(book, fe):
    for model in (book, fe):
        for g in np.radians(np.arange(0, 360, 15)):
            c = model.coefficients(g)
            np.testing.assert_allclose(c["J"], c["J"].T, atol=1e-9)
            np.testing.assert_allclose(c["J_g"], c["J_g"].T, atol=1e-9)
            assert np.linalg.eigvalsh(c["J"]).min() > 0
            N = model.N
            Mm = np.block([[c["J"], c["D"]], [c["D"].T, np.eye(N)]])
            assert np.linalg.eigvalsh(Mm).min() > 0


def test_eq_3_4_values(book):
    for gdeg, ref in BOOK["eq_3_4"].items():
        J = book.coefficients(np.radians(float(gdeg)), derivatives=False)["J"]
        for key, (i, j) in {"xx": (0, 0), "yy": (1, 1), "zz": (2, 2), "xy": (0, 1), "xz": (0, 2), "yz": (1, 2)}.items():
            assert J[i, j] == pytest.approx(ref[key], abs=0.15), (gdeg, key)   # printed to 0.1


def test_eq_3_5_structure(book):
    D0 = np.asarray(CFG["book"]["D_gamma0"])
    for g in np.radians([0.0, 30.0, 45.0, 120.0]):
        D = book.coefficients(g, derivatives=False)["D"]
        c, s = np.cos(g), np.sin(g)
        np.testing.assert_allclose(D[1], [63.5 * c, -67.3 * s, 0, 19.26 * c, 8.99 * c, 0], atol=1e-12)
        np.testing.assert_allclose(D[2], [63.5 * s, 67.3 * c, 0, 19.26 * s, 8.99 * s, 0], atol=1e-12)
        np.testing.assert_allclose(D[0], D0[0], atol=1e-12)


def test_inertia_structure_rotating_wings(book, fe, synth):
    """J(g) = J_fixed + sum R^T J_w R: the book set by construction; the fe set against the
    particle sum of the two rotated wings."""
    Jw = 2 * np.diag(CFG["wing"]["hinge_inertia"])
    for g in np.radians([0.0, 20.0, 45.0, 90.0, 200.0]):
        J = book.coefficients(g, derivatives=False)["J"]
        np.testing.assert_allclose(J - sc.Rx(g).T @ Jw @ sc.Rx(g), book.J_fixed, atol=1e-9)
        _, _, Jb = _brute(fe, synth[0], g, 0.0, np.zeros(3), np.zeros(fe.N), np.zeros(fe.N))
        np.testing.assert_allclose(fe.coefficients(g, derivatives=False)["J"], Jb, rtol=1e-10)
    # x inertia does not change with gamma (3.3.2.1)
    Jx = [book.coefficients(g, False)["J"][0, 0] for g in np.linspace(0, np.pi, 7)]
    assert np.ptp(Jx) < 1e-9


def test_fe_coefficients_against_particles(fe, synth):
    """T and H of the model agree with the point-mass sums to O(eps^3) and O(eps^2)."""
    rng = np.random.default_rng(3)
    g, gd = 0.7, 0.35
    errs = []
    for eps in (1e-2, 1e-3):
        om, eta, deta = (eps * rng.standard_normal(k) for k in (3, fe.N, fe.N))
        Tb, Hb, _ = _brute(fe, synth[0], g, gd, om, eta, deta)
        Tm = sc.kinetic_energy(fe, g, gd, om, eta, deta)
        Hm = sc.angular_momentum_body(fe, np.concatenate([[1, 0, 0, 0], om, eta, deta]), g, gd)
        errs.append((abs(Tb - Tm), np.abs(Hb - Hm).max()))
    assert errs[1][0] < 1e-6 * 10 and errs[1][0] < errs[0][0] / 50        # third order
    assert errs[1][1] < errs[0][1] / 20                                    # second order


def test_gamma_derivatives_and_harmonics(book, fe):
    for model in (book, fe):
        for g in (0.3, 2.1):
            c, cp, cm = (model.coefficients(x) for x in (g, g + 1e-6, g - 1e-6))
            for k in ("J", "D", "B", "h", "C", "S"):
                np.testing.assert_allclose((cp[k] - cm[k]) / 2e-6, c[k + "_g"], atol=1e-6 * max(1, np.abs(c[k]).max()))
            fast = model.fast_coefficients(g)
            for k, v in zip(("J", "D", "B", "h", "J_g", "D_g", "B_g", "h_g"), fast):
                np.testing.assert_allclose(v, c[k], atol=1e-9 * max(1, np.abs(c[k]).max()))


def _euler_lagrange_residuals(model, order):
    """Residuals of d/dt(dL/d eta') - dL/d eta and d/dt(dT/dw) + w x dT/dw along the RHS
    (L = T - U from :func:`kinetic_energy`; L is quadratic in the state, so central
    differences of step 0.1 are exact; the time derivative by central differences along
    the flow), relative to the size of the momenta."""
    rate = 0.4
    f = sc.rhs_factory(model, 0.2, order=order, rate=rate)
    rng = np.random.default_rng(5)
    N = model.N
    x = np.concatenate([[1, 0, 0, 0], 0.01 * rng.standard_normal(3), 0.05 * rng.standard_normal(2 * N)])
    t = 0.3

    def L(tt, xx):
        g = 0.2 + rate * tt
        w, eta, deta = xx[4:7], xx[7:7 + N], xx[7 + N:]
        return sc.kinetic_energy(model, g, rate, w, eta, deta) - 0.5 * eta @ model.Lam2 @ eta

    def grad(tt, xx, idx, h=0.1):
        out = np.zeros(len(idx))
        for k, i in enumerate(idx):
            e = np.zeros_like(xx)
            e[i] = h
            out[k] = (L(tt, xx + e) - L(tt, xx - e)) / (2 * h)
        return out

    iw, ie, ied = np.arange(4, 7), np.arange(7, 7 + N), np.arange(7 + N, 7 + 2 * N)
    dx = f(t, x)
    h = 1e-4
    xp, xm = x + h * dx, x - h * dx
    res_eta = (grad(t + h, xp, ied) - grad(t - h, xm, ied)) / (2 * h) - grad(t, x, ie)
    res_w = (grad(t + h, xp, iw) - grad(t - h, xm, iw)) / (2 * h) + np.cross(x[4:7], grad(t, x, iw))
    scale = max(1.0, np.abs(grad(t, x, ie)).max(), np.abs(grad(t, x, iw)).max())
    return np.abs(res_eta).max() / scale, np.abs(res_w).max() / scale


def test_equations_are_euler_lagrange_of_the_kinetic_energy(fe, book):
    """The first-order RHS is the Euler-Lagrange system of T (gyroscopic, softening, D2 terms
    included); the zero-order RHS is not."""
    for model in (fe, book):
        r_eta, r_w = _euler_lagrange_residuals(model, 1)
        assert r_eta < 1e-6 and r_w < 1e-6
        z_eta, z_w = _euler_lagrange_residuals(model, 0)
        assert max(z_eta, z_w) > 1e3 * max(r_eta, r_w, 1e-12)


def _run(model, rate_dps, order, duration=4.0, rtol=1e-10):
    eta0 = sc.static_tip_initial(model, 0.1)
    return sc.simulate(model, rate=np.radians(rate_dps), duration=duration, order=order, eta0=eta0,
                       output_step=0.05, rtol=rtol, atol=rtol * 1e-2)


def test_quaternion_norm_preserved(book):
    r = _run(book, 20.0, 1)
    assert np.abs(np.linalg.norm(r.X[:, :4], axis=1) - 1).max() < 1e-9
    # small-angle check: the Euler angles follow the integrated rates
    assert np.abs(r.euler).max() < np.radians(5)


@pytest.mark.parametrize("which", ["book", "fe"])
def test_angular_momentum_invariant(which, book, fe):
    """First-order model conserves R(q) H to solver precision (drift falls with rtol); the
    zero-order model's drift is a property of the model (independent of rtol) and >= 10x."""
    model = book if which == "book" else fe
    drift = {}
    for order in (1, 0):
        for rtol in (1e-7, 1e-10):
            H = _run(model, 20.0, order, rtol=rtol).H_inertial
            drift[order, rtol] = np.linalg.norm(H - H[0], axis=1).max()
    H0 = np.linalg.norm(H[0])
    assert drift[1, 1e-10] < 1e-8 * H0
    assert drift[1, 1e-10] < drift[1, 1e-7] / 10                 # solver-limited, falls with rtol
    assert drift[0, 1e-10] == pytest.approx(drift[0, 1e-7], rel=1e-2)   # model-limited
    assert drift[0, 1e-10] > 10 * drift[1, 1e-10]
    assert drift[0, 1e-10] > 1e-3 * H0


def test_first_vs_zero_order_grows_with_rate(book):
    dev = {}
    for rate in (5.0, 20.0):
        a, b = _run(book, rate, 1, duration=6.0, rtol=1e-9), _run(book, rate, 0, duration=6.0, rtol=1e-9)
        dev[rate] = np.abs(a.euler - b.euler).max()
    assert dev[5.0] > 1e-5
    assert dev[20.0] > 2 * dev[5.0]


def test_zero_rate_models_coincide(book):
    a, b = _run(book, 1e-12, 1, duration=2.0), _run(book, 1e-12, 0, duration=2.0)
    np.testing.assert_allclose(a.X, b.X, atol=1e-9)


def test_linear_frequencies_tend_to_cantilever(book, fe):
    for model in (book, fe):
        big = sc.SpacecraftModel(J_fixed=model.J_fixed * 1e7, parts=model.parts, omega=model.omega,
                                 mode_types=model.mode_types, labels=model.labels)
        f, _, _ = sc.linear_modes(big, np.radians(45.0))
        np.testing.assert_allclose(np.sort(f), np.sort(model.omega / (2 * np.pi)), rtol=1e-5)
        f0, _, _ = sc.linear_modes(model, 0.0)
        assert f0.min() >= model.omega.min() / (2 * np.pi) - 1e-12   # coupling stiffens (free-free)


def test_torsion_frequencies_independent_of_gamma(book):
    fs = [sc.linear_modes(book, np.radians(g))[0] for g in (0.0, 45.0, 90.0)]
    for ftors in (1.797, 5.197):
        vals = [f[np.argmin(np.abs(f - ftors))] for f in fs]
        assert np.ptp(vals) < 1e-9


def test_static_tip_initial(book, fe):
    for model in (book, fe):
        eta = sc.static_tip_initial(model, 0.1)
        assert model.tip_displacement(eta, 0)[2] == pytest.approx(0.1)
    eta = sc.static_tip_initial(fe, 0.1, pattern="antisymmetric")
    assert fe.tip_displacement(eta, 1)[2] == pytest.approx(-0.1)


def _bad(path, value, base=None):
    cfg = copy.deepcopy(CONFIG if base is None else base)
    node = cfg
    keys = path.split(".")
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    return cfg


@pytest.mark.parametrize("path,value,key", [
    ("spacecraft.wing.hinge_inertia", [-1.0, 1.0, 1.0], "spacecraft.wing.hinge_inertia"),
    ("spacecraft.wing.mass", 120.0, "spacecraft.wing.mass"),     # moved: refused naming its new home
    ("spacecraft.parameter_set", "mine", "spacecraft.parameter_set"),
    ("spacecraft.simulation.rtol", 0.1, "spacecraft.simulation.rtol"),
    ("spacecraft.platform_inertia", [1.0, 2.0], "spacecraft.platform_inertia"),
    ("spacecraft.simulation.initial.direction", "w", "spacecraft.simulation.initial.direction"),
])
def test_schema_rejects_bad_values(path, value, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        validate_config(_bad(path, value), SCHEMA)


def test_schema_rejects_unknown_key():
    cfg = _bad("spacecraft.wing_mass", 1.0)
    with pytest.raises(ConfigError, match="spacecraft"):
        validate_config(cfg, SCHEMA)


@pytest.mark.parametrize("path,value,key", [
    ("book.D_gamma0", [[0.0] * 6, [90.0, 0, 0, 0, 0, 0], [0.0, 67.3, 0, 0, 0, 0]], "spacecraft.book.D_gamma0"),
    ("platform_inertia", [100.0, 100.0, 1000.0], "spacecraft.platform_inertia"),
    ("book.mode_types", ["torsion"], "spacecraft.book.mode_types"),
    ("simulation.initial.attitude_quaternion", [1.0, 0.5, 0.0, 0.0], "spacecraft.simulation.initial.attitude_quaternion"),
    ("simulation.output_step", 100.0, "spacecraft.simulation.output_step"),
])
def test_semantic_check_rejects(path, value, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        check_spacecraft(_bad(path, value, base=CFG))


def test_fe_rejects_too_many_modes(synth):
    with pytest.raises(ValueError, match="exceeds the"):
        sc.wing_from_artefact(synth[1], 1000)


def test_momentum_invariant_with_accelerating_wings(fe):
    """gamma(t) not uniform (gamma'' terms of the RHS), with a damping and a torque-free
    platform: the first-order model still conserves R(q) H."""
    from scipy.integrate import solve_ivp

    def gam(t):
        return 0.3 * np.sin(1.1 * t) + 0.1 * t, 0.33 * np.cos(1.1 * t) + 0.1, -0.363 * np.sin(1.1 * t)

    model = sc.SpacecraftModel(J_fixed=fe.J_fixed, parts=fe.parts, omega=fe.omega, mode_types=fe.mode_types,
                               labels=fe.labels, zeta=0.02)
    f = sc.rhs_factory(model, gam, order=1)
    x0 = np.concatenate([[1, 0, 0, 0], [0.01, -0.02, 0.005], sc.static_tip_initial(model, 0.1), np.zeros(model.N)])
    sol = solve_ivp(f, (0, 4.0), x0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=np.linspace(0, 4, 41))
    H = sc.momentum_inertial(model, sol.t, sol.y.T, gam)
    assert np.linalg.norm(H - H[0], axis=1).max() < 1e-7 * np.linalg.norm(H[0])
    # an external torque changes it by its impulse
    tau = np.array([0.0, 0.0, 2.0])
    f2 = sc.rhs_factory(model, gam, order=1, torque=lambda t, x: sc.quat_to_dcm(x[:4] / np.linalg.norm(x[:4])).T @ tau)
    sol = solve_ivp(f2, (0, 4.0), x0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=[0.0, 4.0])
    H = sc.momentum_inertial(model, sol.t, sol.y.T, gam)
    np.testing.assert_allclose(H[-1] - H[0], 4.0 * tau, atol=1e-6)


# ------------------------------------------------ configs that are not the book's
def test_table_3_9_variants_reports_a_forced_inertia_that_does_not_fit_the_wings(book):
    """fe_J_eq34 forces Eq 3.4's J(0) onto the fe wings; wings whose coupling D D^T exceeds it
    (another wing than the book's) make the mass matrix indefinite: the variant is reported as
    not comparable, with the reason, and the other variants are computed."""
    from dataclasses import replace

    from flexsc.stages.spacecraft import table_3_9_variants

    p = book.parts[0]
    other = replace(book, parts=[replace(p, Dh=1.3 * p.Dh, g10=1.3 * p.g10)], J_fixed=book.J_fixed + 5000 * np.eye(3))
    df = table_3_9_variants({"book": book, "fe": other}, CFG, [0.0, 90.0], 6)
    skipped = df[df.variant == "fe_J_eq34"]
    assert len(skipped) == 2 and skipped.value_hz.isna().all()
    assert skipped.description.str.startswith("not comparable").all()
    assert "not positive definite" in skipped.description.iloc[0]
    for v in ("book", "book_Jzz_consistent", "book_Jyy_consistent", "fe"):
        assert np.isfinite(df[df.variant == v].value_hz).all() and (df.variant == v).sum() == 12


def test_platform_inertia_the_book_set_ignores_is_refused():
    cfg = copy.deepcopy(CFG)
    cfg["platform_inertia"] = [2 * v for v in CFG["platform_inertia"]]
    with pytest.raises(ConfigError, match=r"spacecraft\.platform_inertia.*parameter_set: book.*Eq 3\.4"):
        check_spacecraft(cfg)
    cfg["parameter_set"] = "fe"                 # the fe set computes J(gamma) from it
    check_spacecraft(cfg)
