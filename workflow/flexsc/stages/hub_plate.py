"""Hub-plate stage: ``hub_plate`` config -> mesh, modal model, r0 calibration and the
results/system/hub_plate.h5 artefact (numerics in :mod:`flexsc.structures.hub_plate`)."""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ..io.artefacts import Q
from ..io.config import ConfigError
from ..structures import hub_plate as hpm

PLATE_KEYS = ("length", "width", "thickness", "E", "nu", "rho")


def check_hub_plate(cfg: dict) -> None:
    """Semantic checks of the ``hub_plate`` section; raises ConfigError naming the dotted key,
    the value and the allowed range."""
    def fail(key, msg):
        raise ConfigError(f"config key 'hub_plate.{key}': {msg}")

    for k in ("hub_inertia", "target_total_inertia"):
        if cfg.get(k) is not None and not cfg[k] > 0:
            fail(k, f"{cfg[k]!r} not allowed; allowed: > 0 (kg m^2)")
    if "target_total_inertia" in cfg:                 # r0 is calibrated to the total inertia, or given
        given, target = cfg.get("r0"), cfg["target_total_inertia"]
        if (given is None) == (target is None):
            fail("target_total_inertia", f"{target!r} not allowed with hub_plate.r0: {given!r}; allowed: a number with "
                 "r0: null (r0 calibrated to the total inertia, 7.2), or null with r0 a number (the root at r0 m, "
                 "J_total follows)")
    if "yoke_inertia" in cfg and not cfg["yoke_inertia"] >= 0:
        fail("yoke_inertia", f"{cfg['yoke_inertia']!r} not allowed; allowed: >= 0 (kg m^2)")
    if "hub_inertia" in cfg and cfg.get("target_total_inertia") is not None and \
            cfg["hub_inertia"] + cfg.get("yoke_inertia", 0.0) >= cfg["target_total_inertia"]:
        fail("target_total_inertia", f"{cfg['target_total_inertia']} not allowed; allowed: > hub_inertia + "
             f"yoke_inertia = {cfg['hub_inertia'] + cfg.get('yoke_inertia', 0.0)} (the plate adds inertia)")
    if "plate" in cfg:
        p = cfg["plate"]
        for k in ("length", "width", "thickness", "E", "rho"):
            if k in p and not p[k] > 0:
                fail(f"plate.{k}", f"{p[k]!r} not allowed; allowed: > 0")
        if "nu" in p and not (0 <= p["nu"] < 0.5):
            fail("plate.nu", f"{p['nu']!r} not allowed; allowed: 0 <= nu < 0.5")
    if "mesh" in cfg:
        m = cfg["mesh"]
        if "n_length" in m and not (isinstance(m["n_length"], int) and 2 <= m["n_length"] <= 200):
            fail("mesh.n_length", f"{m['n_length']!r} not allowed; allowed: integer 2..200")
        if "n_width" in m and not (isinstance(m["n_width"], int) and 2 <= m["n_width"] <= 40 and m["n_width"] % 2 == 0):
            fail("mesh.n_width", f"{m['n_width']!r} not allowed; allowed: even integer 2..40")
    if "n_modes" in cfg and not (1 <= cfg["n_modes"] <= 8):
        fail("n_modes", f"{cfg['n_modes']!r} not allowed; allowed: 1..8")
    if "n_modes" in cfg and "n_eig" in cfg and cfg["n_eig"] < 2 * cfg["n_modes"]:
        fail("n_eig", f"{cfg['n_eig']!r} not allowed; allowed: >= 2 n_modes = {2 * cfg['n_modes']} "
             "(torsion modes interleave with the bending modes)")
    if "damping_ratio" in cfg and not (0 <= cfg["damping_ratio"] < 1):
        fail("damping_ratio", f"{cfg['damping_ratio']!r} not allowed; allowed: 0 <= zeta < 1")
    if "r0_bracket" in cfg:
        lo, hi = cfg["r0_bracket"]
        if not (0 <= lo < hi):
            fail("r0_bracket", f"{cfg['r0_bracket']!r} not allowed; allowed: 0 <= lo < hi (m)")
    if "gauge_x" in cfg and "plate" in cfg and not (0 <= cfg["gauge_x"] < cfg["plate"]["length"]):
        fail("gauge_x", f"{cfg['gauge_x']!r} not allowed; allowed: 0 <= x < plate.length (m)")
    if all(k in cfg for k in ("hub_inertia", "yoke_inertia", "target_total_inertia", "r0_bracket", "plate")) \
            and cfg["target_total_inertia"] is not None:
        check_target_inertia_reachable(cfg)


#: the keys of other stages that count modes of results/system/hub_plate.h5 (hub_plate.n_modes kept)
PLATE_MODE_CONSUMERS = (("attitude_smc", "hub_plate", "n_modes"), ("attitude_hinf", "hub_plate", "n_modes"),
                        ("coupling", "patches", "n_basis"))


def check_hub_plate_consumers(config: dict) -> None:
    """The stages that read the hub-plate artefact ask for at most the ``hub_plate.n_modes`` bending
    modes it keeps (a larger count is refused here, never truncated in a job)."""
    n = config["hub_plate"]["n_modes"]
    for path in PLATE_MODE_CONSUMERS:
        node = config
        for part in path:
            node = node.get(part, {}) if isinstance(node, dict) else {}
        if isinstance(node, int) and node > n:
            raise ConfigError(f"config key '{'.'.join(path)}': {node} not allowed; allowed: at most {n} (the bending modes "
                              "of results/system/hub_plate.h5, hub_plate.n_modes)")


def rigid_plate_inertia(p: dict, r0: float) -> float:
    """Inertia [kg m^2] of the rigid uniform plate about the hub axis with its root at r0 [m]:
    m (r0^2 + r0 L + L^2 / 3) + m t^2 / 12 (the thin-plate estimate of what the FE model computes)."""
    m = p["rho"] * p["length"] * p["width"] * p["thickness"]
    return m * (r0 ** 2 + r0 * p["length"] + p["length"] ** 2 / 3.0) + m * p["thickness"] ** 2 / 12.0


def check_target_inertia_reachable(cfg: dict, margin: float = 1e-3) -> None:
    """The root offset r0 is calibrated so that hub + yoke + plate = target_total_inertia (7.2); refuse,
    before any job, a plate too heavy (or too light) for any r0 in r0_bracket to give the target."""
    lo, hi = (float(v) for v in cfg["r0_bracket"])
    need = cfg["target_total_inertia"] - cfg["hub_inertia"] - cfg["yoke_inertia"]
    j_lo, j_hi = rigid_plate_inertia(cfg["plate"], lo), rigid_plate_inertia(cfg["plate"], hi)
    keys = ("hub_plate.plate.length, .width, .thickness, .rho (the plate's mass), hub_plate.r0_bracket, "
            "hub_plate.hub_inertia, hub_plate.yoke_inertia")
    base = cfg["hub_inertia"] + cfg["yoke_inertia"]
    if need < j_lo * (1.0 - margin) or need > j_hi * (1.0 + margin):
        raise ConfigError(
            f"config key 'hub_plate.target_total_inertia': value {cfg['target_total_inertia']} not reachable; "
            f"allowed for this plate and r0_bracket {list(cfg['r0_bracket'])} m: "
            f"{base + j_lo:.4g} .. {base + j_hi:.4g} kg m^2 (hub + yoke + plate, the plate's root offset r0 is "
            f"calibrated to the target, 7.2); or change {keys}; or give the root offset, hub_plate.r0 "
            "(with target_total_inertia: null)")


def plate_spec(cfg: dict) -> hpm.PlateSpec:
    return hpm.PlateSpec(**{k: float(cfg["plate"][k]) for k in PLATE_KEYS})


def build(cfg: dict, mesh: dict | None = None, E_factor: float = 1.0):
    """The HubPlate and details of a ``hub_plate`` config (mesh overridable; E_factor scales
    the plate's Young's modulus, for the rigid-limit test)."""
    spec = plate_spec(cfg)
    if E_factor != 1.0:
        spec = hpm.PlateSpec(spec.length, spec.width, spec.thickness, spec.E * E_factor, spec.nu, spec.rho)
    m = mesh or cfg["mesh"]
    try:
        return _build(cfg, spec, m)
    except ValueError as err:
        if "calibrate_r0" not in str(err):
            raise
        raise ConfigError(f"config key 'hub_plate.target_total_inertia': {err}; change hub_plate.target_total_inertia, "
                          "hub_plate.r0_bracket or the plate (hub_plate.plate.*)") from None


def _optional(value) -> float | None:
    return None if value is None else float(value)


def model_arguments(cfg: dict) -> dict:
    """The keyword arguments of :func:`flexsc.structures.hub_plate.hub_plate_model` from the
    ``hub_plate`` section: r0 given (``r0``) or calibrated to ``target_total_inertia`` (7.2)."""
    return dict(J_hub=float(cfg["hub_inertia"]), J_yoke=float(cfg["yoke_inertia"]), r0=_optional(cfg.get("r0")),
                J_target=_optional(cfg["target_total_inertia"]), r0_bracket=tuple(float(v) for v in cfg["r0_bracket"]),
                n_modes=int(cfg["n_modes"]), n_eig=int(cfg["n_eig"]), zeta=float(cfg["damping_ratio"]),
                x_gauge=float(cfg["gauge_x"]), residual_tol=float(cfg["eig_residual_tol"]),
                calib_tol=float(cfg["calibration_tol"]))


def _build(cfg: dict, spec, m):
    return hpm.build_hub_plate(spec, int(m["n_length"]), int(m["n_width"]), drill=float(cfg["drilling_factor"]),
                               **model_arguments(cfg))


def mesh_to_h5(mesh: hpm.PlateMesh, K, M) -> dict:
    return {"mesh": {"xyz": Q(mesh.xyz, "m", "node coordinates (plate frame: x radial from the root, y vertical)"),
                     "plates": Q(mesh.plates, "1", "plate elements (node ids i, j, k, l)"),
                     "grid": Q(mesh.grid, "1", "node ids on the (n_x+1, n_y+1) grid"),
                     "dof_map": Q(mesh.dof_map, "1", "free DOF index per node and DOF (u,v,w,rx,ry,rz), -1 clamped")},
            "matrices": {"K": Q(sp.csr_matrix(K), "N/m | N | N m", "unconstrained stiffness (all nodes)"),
                         "M": Q(sp.csr_matrix(M), "kg | kg m | kg m^2", "unconstrained consistent mass")}}


def model_to_h5(hp: hpm.HubPlate, d: dict) -> dict:
    keep = d["keep"]
    mesh = d["mesh"]
    out = {"J_total": Q(hp.J_total, "kg m^2", "hub + yoke + plate inertia about the hub axis y"),
           "J_hub": Q(hp.J_hub, "kg m^2", "hub alone (7.2)"),
           "J_yoke": Q(d["J_yoke"], "kg m^2", "yoke (config)"),
           "J_plate": Q(d["J_plate"], "kg m^2", "plate about the hub axis, R^T M R"),
           "residual_inertia": Q(hp.residual_inertia, "kg m^2", "J_total - D^T D"),
           "omega": Q(hp.omega, "rad/s", "cantilever frequencies of the kept bending modes"),
           "frequency_hz": Q(hp.omega / (2 * np.pi), "Hz", "the same in Hz"),
           "D": Q(hp.D, "kg^0.5 m", "coupling D_i = int rho (r0 + x) phi_i dA"),
           "tip": Q(hp.tip, "m / (kg^0.5 m)", "tangential tip displacement (mid-width) per unit eta"),
           "root_strain": Q(hp.root_strain, "1 / (kg^0.5 m)", "root-gauge surface strain per unit eta"),
           "zeta": Q(hp.zeta, "1", "modal damping ratio"),
           "r0": Q(d["r0"], "m", "plate-root offset from the hub axis (calibrated)"),
           "plate_mass": Q(mesh.spec.mass, "kg", "plate mass"),
           "gauge_x": Q(float(d.get("gauge_x", np.nan)), "m", "root-gauge position from the root"),
           "modes": {"Phi": Q(d["Phi_all"][:, keep], "1", "kept mass-normalised modes, all nodal DOFs"),
                     "Phi_all": Q(d["Phi_all"], "1", "all computed modes"),
                     "omega_all": Q(d["omega_all"], "rad/s", "all computed frequencies"),
                     "family": Q(d["families"], "1", "0 bending, 1 torsion, 2 in-plane"),
                     "fractions": Q(d["fractions"], "1", "kinetic-energy fractions per family"),
                     "residual": Q(d["residuals"], "1", "relative eigen-residuals"),
                     "D_all": Q(d["D_all"], "kg^0.5 m", "coupling of every computed mode"),
                     "kept": Q(keep, "1", "indices of the kept modes")},
           "calibration": {"iterations": Q(d["calibration"]["iterations"], "1", "brentq iterations"),
                           "residual": Q(d["calibration"]["residual"], "kg m^2", "J_total - target")},
           "R": Q(d["R"], "m | 1", "rigid rotation vector about the hub axis (all nodal DOFs)")}
    out.update(mesh_to_h5(mesh, d["K"], d["M"]))
    return out


def parameter_rows(hp: hpm.HubPlate, r0: float, plate_mass: float, book: dict) -> list[dict]:
    """Rows ``quantity, value, unit, book`` of results/tables/hub_plate_parameters.csv."""
    rows = [("J_hub", hp.J_hub, "kg m^2"), ("J_total", hp.J_total, "kg m^2"), ("plate_mass", plate_mass, "kg"),
            ("r0", r0, "m"), ("residual_inertia", hp.residual_inertia, "kg m^2")]
    rows += [(f"f{i + 1}", f, "Hz") for i, f in enumerate(hp.omega / (2 * np.pi))]
    rows += [(f"D{i + 1}", v, "kg^0.5 m") for i, v in enumerate(hp.D)]
    rows += [(f"tip{i + 1}", v, "m/(kg^0.5 m)") for i, v in enumerate(hp.tip)]
    rows += [(f"root_strain{i + 1}", v, "1/(kg^0.5 m)") for i, v in enumerate(hp.root_strain)]
    return [{"quantity": q, "value": float(v), "unit": u, "book": float(book.get(q, np.nan))} for q, v, u in rows]


def calibration_rows(cfg: dict, d: dict, J_total: float) -> list[dict]:
    """Rows of results/tables/hub_plate_calibration.csv: the root offset used (calibrated to the
    total inertia, or given) and the inertias it gives."""
    target = cfg["target_total_inertia"]
    r0_note = (f"calibrated: brentq on {list(cfg['r0_bracket'])} m so that J_total = hub_plate.target_total_inertia"
               if cfg.get("r0") is None else "given: hub_plate.r0")
    return [{"quantity": "r0", "value": d["r0"], "unit": "m", "target": np.nan, "note": r0_note},
            {"quantity": "J_hub", "value": float(cfg["hub_inertia"]), "unit": "kg m^2", "target": np.nan, "note": "fixed"},
            {"quantity": "J_yoke", "value": float(cfg["yoke_inertia"]), "unit": "kg m^2", "target": np.nan, "note": "fixed"},
            {"quantity": "J_plate", "value": d["J_plate"], "unit": "kg m^2", "target": np.nan, "note": "R^T M R"},
            {"quantity": "J_total", "value": J_total, "unit": "kg m^2",
             "target": np.nan if target is None else float(target),
             "note": "follows r0" if target is None else f"residual {d['calibration']['residual']:.2e}"}]
