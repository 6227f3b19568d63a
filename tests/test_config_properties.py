"""Property-based check of the parse-time checks: a value drawn inside the schema's range of a key
(one key changed at a time, on the default config) either passes every check or is refused with a
``ConfigError`` that names a dotted config key, never an exception of another kind (a traceback)."""
import copy

import numpy as np
import pytest
import yaml

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from flexsc.io.config import ConfigError, validate_config  # noqa: E402
from flexsc.stages.checks import check_config  # noqa: E402

KEYS = ["hub_plate.hub_inertia", "hub_plate.target_total_inertia", "hub_plate.plate.thickness",
        "hub_plate.plate.length", "hub_plate.plate.E", "hub_plate.n_modes", "smart_beam.lqr.Omega",
        "smart_beam.saturated.Omega", "smart_beam.ppf.Omega_book", "spacecraft.damping_ratio",
        "shaping.maneuver.duration", "testbed.sample_rate_hz", "solar_wing.geometry.panel_length",
        "attitude_smc.hub_plate.lam", "hub_plate.damping_ratio", "attitude_hinf.level_factor", "hub_plate.r0"]


def _schema_node(schema, key):
    node = schema
    for part in key.split("."):
        node = node["properties"][part]
    numeric = [b for b in node.get("anyOf", []) if b.get("type") in ("number", "integer")]
    return {**node, **numeric[0]} if numeric else node      # a number-or-null key: its number branch


def _get(cfg, key):
    for part in key.split("."):
        cfg = cfg[part]
    return cfg


def _set(cfg, key, value):
    *head, last = key.split(".")
    for part in head:
        cfg = cfg[part]
    cfg[last] = value


@pytest.fixture(scope="module")
def base(default_config, schema_path):
    cfg = copy.deepcopy(default_config)
    validate_config(cfg, schema_path, fill_defaults=True)
    return cfg


@pytest.fixture(scope="module")
def ranges(base, schema_path):
    """key -> (strategy of values inside the schema's range; the default's tenfold where it is open)."""
    schema = yaml.safe_load(open(schema_path))
    out = {}
    for key in KEYS:
        node, default = _schema_node(schema, key), _get(base, key)
        lo = node.get("minimum", node.get("exclusiveMinimum"))
        hi = node.get("maximum", node.get("exclusiveMaximum", 10.0 * abs(default or 0.0) + 1.0))
        if node.get("type") == "integer":
            out[key] = st.integers(int(np.ceil(lo)) + ("exclusiveMinimum" in node), int(hi))
        else:
            out[key] = st.floats(float(lo), float(hi), exclude_min="exclusiveMinimum" in node,
                                 exclude_max="exclusiveMaximum" in node, allow_nan=False)
    return out


@settings(max_examples=12, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(data=st.data())
def test_a_value_inside_the_schema_range_passes_or_is_refused_naming_a_key(base, ranges, schema_path, data):
    key = data.draw(st.sampled_from(KEYS), label="key")
    value = data.draw(ranges[key], label="value")
    cfg = copy.deepcopy(base)
    _set(cfg, key, value)
    try:
        validate_config(cfg, schema_path)
        check_config(cfg)
    except ConfigError as err:
        assert "config key '" in str(err), (key, value, str(err))
