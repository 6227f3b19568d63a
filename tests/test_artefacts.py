"""HDF5 artefacts: round trip, provenance, units, atomic writes, determinism."""
import h5py
import numpy as np
import pandas as pd
import pytest
import scipy.sparse as sp

from flexsc.io.artefacts import Q, load, write_h5, write_table
from flexsc.io.config import config_hash


def _data():
    rng = np.random.default_rng(1)
    return {
        "spin": {"Omega": Q(np.linspace(0, 3, 4), "rad/s")},
        "modes": {"lam": Q(rng.standard_normal(5) + 1j * rng.standard_normal(5), "1/s"),
                  "Phi": Q(rng.standard_normal((300, 20)) + 1j, "1"),
                  "stable": Q(np.array([True, False]), "1")},
        "K": Q(sp.random(30, 30, density=0.2, random_state=3, format="csc"), "N/m"),
        "names": Q(["u", "v", "w"], "1"),
        "label": Q("hello", "1"),
    }


def test_round_trip_with_units_and_provenance(tmp_path):
    cfg = {"a": 1, "b": [1.5, 2.0]}
    path = write_h5(tmp_path / "x.h5", _data(), config=cfg, attrs={"case": "demo"})
    art = load(path)
    np.testing.assert_array_equal(art["spin/Omega"], np.linspace(0, 3, 4))
    assert np.iscomplexobj(art["modes/lam"]) and art["modes/Phi"].shape == (300, 20)
    assert (art["K"] != _data()["K"].value).nnz == 0
    assert art["names"] == ["u", "v", "w"] and art["label"] == "hello"
    assert art.units["/spin/Omega"] == "rad/s" and art.units["/K"] == "N/m"
    assert art.attrs["config_sha256"] == config_hash(cfg) and art.attrs["case"] == "demo"
    for key in ("flexsc_version", "numpy_version", "scipy_version", "control_version", "h5py_version", "git_commit"):
        assert art.attrs[key]
    with h5py.File(path) as f:                       # every dataset has units
        def check(name, obj):
            if isinstance(obj, h5py.Dataset):
                assert "units" in obj.attrs, name
        f.visititems(check)


def test_values_without_units_are_refused(tmp_path):
    with pytest.raises(TypeError, match="Q\\(value, units\\)"):
        write_h5(tmp_path / "bad.h5", {"x": np.ones(3)}, config={})
    assert not list(tmp_path.iterdir())               # nothing half-written left behind


def test_interrupted_write_leaves_no_artefact(tmp_path):
    target = tmp_path / "out.h5"
    write_h5(target, {"x": Q(np.ones(2), "m")}, config={"v": 1})
    before = target.read_bytes()

    class Boom(Exception):
        pass

    class Exploding:
        def __array__(self, *a, **k):
            raise Boom()

    with pytest.raises(Boom):
        write_h5(target, {"x": Q(np.zeros(2), "m"), "y": Q(Exploding(), "m")}, config={"v": 2})
    assert target.read_bytes() == before              # old artefact intact
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.h5"]


def test_same_input_same_datasets(tmp_path):
    a = load(write_h5(tmp_path / "a.h5", _data(), config={"k": 1}))
    b = load(write_h5(tmp_path / "b.h5", _data(), config={"k": 1}))
    for key in ("spin/Omega", "modes/lam", "modes/Phi"):
        np.testing.assert_array_equal(a[key], b[key])
    assert a.attrs == b.attrs


def test_config_hash_is_canonical():
    assert config_hash({"a": 1, "b": {"c": 2}}) == config_hash({"b": {"c": 2}, "a": 1})
    assert config_hash({"a": 1}) != config_hash({"a": 1.5})


def test_write_table(tmp_path):
    df = pd.DataFrame({"mode": [1, 2], "value": [0.1234567890123, np.nan]})
    write_table(tmp_path / "t.csv", df)
    back = pd.read_csv(tmp_path / "t.csv")
    assert back["value"][0] == pytest.approx(0.123456789, rel=1e-9) and np.isnan(back["value"][1])
