"""Bad config is rejected before any work is done, with the key and its allowed range."""
import copy
import re
import subprocess
import sys

import pytest

from conftest import expect_config_error

from flexsc.io.config import ConfigError, beam_properties, check_yaml_syntax, validate_config


@pytest.fixture(scope="module")
def cfg(default_config):
    return copy.deepcopy(default_config)


@pytest.fixture(scope="module")
def schema(schema_path):
    return schema_path


def test_default_config_is_valid(cfg, schema):
    validate_config(copy.deepcopy(cfg), schema)


@pytest.mark.parametrize("path,value,words", [
    (("beams", "example_1", "L"), -1.0, ["beams.example_1.L", "> 0"]),
    (("beams", "example_2", "EI_y"), 0.0, ["beams.example_2.EI_y", "> 0"]),
    (("beams", "example_3", "m"), "heavy", ["beams.example_3.m", "type number"]),
    (("beams", "symmetric", "n_elements"), 0, ["beams.symmetric.n_elements", ">= 1"]),
    (("beams", "example_1", "n_elements"), 2.5, ["beams.example_1.n_elements", "integer"]),
    (("modal_cases", "example_1", "root_warping"), "loose", ["modal_cases.example_1.root_warping", "clamped"]),
    (("modal_cases", "example_3", "beam"), "example_9", ["modal_cases.example_3.beam", "unknown beam"]),
    (("modal_solver", "shift_fraction"), 2.0, ["modal_solver.shift_fraction", "<= 0.95"]),
    (("beams", "example_3", "I_s"), 1e-6, ["beams.example_3.I_s", "must exceed"]),
    # integers must be integers (JSON Schema counts 12.0 as one), no NaN or infinity anywhere
    (("beams", "symmetric", "n_elements"), 12.0, ["beams.symmetric.n_elements", "12.0", "type integer"]),
    (("smart_beam", "ppf", "de", "seed"), 1.0, ["smart_beam.ppf.de.seed", "type integer"]),
    (("beams", "example_2", "EI_y"), float("nan"), ["beams.example_2.EI_y", "nan", "finite"]),
    (("shaping", "maneuver", "duration"), float("inf"), ["shaping.maneuver.duration", "inf", "finite"]),
    (("smart_beam", "modal", "Omega"), [0.0, float("nan")], ["smart_beam.modal.Omega.1", "finite"]),
])
def test_rejections_name_the_key(cfg, schema, path, value, words):
    expect_config_error(cfg, schema, path, value, words)


def test_missing_key(cfg, schema):
    bad = copy.deepcopy(cfg)
    del bad["beams"]["example_2"]["m"]
    with pytest.raises(ConfigError, match="beams.example_2.m': required key is missing"):
        validate_config(bad, schema)


def test_unknown_key(cfg, schema):
    bad = copy.deepcopy(cfg)
    bad["beams"]["example_2"]["EI_x"] = 1.0
    with pytest.raises(ConfigError, match="EI_x"):
        validate_config(bad, schema)


@pytest.mark.parametrize("path, home", [
    (("coupling", "zeta"), "hub_plate.damping_ratio"), (("attitude_smc", "hub_plate", "zeta"), "hub_plate.damping_ratio"),
    (("attitude_hinf", "hub_plate", "damping_ratio"), "hub_plate.damping_ratio"),
    (("attitude_hinf", "spacecraft", "wing_rate_deg_s"), "attitude_hinf.spacecraft.wing_rate_dps"),
    (("coupling", "ppf", "xi_c"), "coupling.ppf.zeta_c"),
    (("spacecraft", "wing", "mass"), "solar_wing.calibration.targets.mass_kg"),
    (("smart_beam", "beam"), "beams.<smart_beam.beam>")])
def test_one_home_per_quantity(cfg, schema, path, home):
    """The plate's damping is hub_plate.damping_ratio only (testbed.zeta: null follows it), a wing
    rate is wing_rate_dps, a compensator damping zeta_c, the wing mass the calibration target, the
    smart beam's host an entry of beams: a copy or another spelling is refused naming its home."""
    bad = copy.deepcopy(cfg)
    node = bad
    for part in path[:-1]:
        node = node[part]
    key = ".".join(path)
    if path == ("smart_beam", "beam"):        # the host beam's properties given in place of its name
        node[path[-1]], key = {"m": 0.2}, "smart_beam.beam.m"
    else:
        node[path[-1]] = 0.01
    with pytest.raises(ConfigError, match=rf"'{re.escape(key)}': moved; set {re.escape(home)}"):
        validate_config(bad, schema)
    assert cfg["testbed"]["zeta"] is None and cfg["hub_plate"]["damping_ratio"] == 0.01
    assert isinstance(cfg["smart_beam"]["beam"], str) and "mass" not in cfg["spacecraft"]["wing"]


def test_printed_values_are_selectable(cfg):
    beam = copy.deepcopy(cfg["beams"]["example_3"])
    assert beam_properties(beam)["m"] == pytest.approx(0.1134)
    beam["values"] = "printed"
    assert beam_properties(beam)["m"] == pytest.approx(0.133)


def test_snakemake_refuses_bad_config_before_any_rule(root, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("beams:\n  example_1:\n    L: -0.82\n")
    run = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(root / "Snakefile"), "--directory",
                          str(tmp_path), "--configfile", str(bad), "--cores", "1"],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode != 0
    assert "beams.example_1.L" in run.stdout + run.stderr
    assert not (tmp_path / "results").exists()


def test_yaml_syntax_error_names_file_line_and_column(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("beams:\n  example_1:\n    L: [0.82, 1.0\n    m: 0.835\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml:4:\d+: YAML syntax error"):
        check_yaml_syntax(bad)
    good = tmp_path / "good.yaml"
    good.write_text("beams:\n  example_1: {L: 0.82}\n")
    check_yaml_syntax(good)


def test_default_config_file_is_valid_yaml(root):
    check_yaml_syntax(root / "config" / "config.yaml")


def test_parse_check_memo_keys_passes_only_and_survives_a_read_only_directory(tmp_path):
    """flexsc.io.config.ParseCheckMemo (common.smk): a key depends on the config, the schema's
    bytes and the code hash; put/get round-trip the filled-in defaults; a config that is not plain
    JSON (NaN) has no key; a directory it cannot write only disables the memo."""
    from flexsc.io.config import ParseCheckMemo, added_entries, apply_entries

    schema = tmp_path / "schema.yaml"
    schema.write_text("type: object\n")
    cfg = {"a": {"b": 1}, "l": [{"x": 1}]}
    k = ParseCheckMemo.key(cfg, schema, "code1")
    assert k == ParseCheckMemo.key(copy.deepcopy(cfg), schema, "code1")
    assert k != ParseCheckMemo.key(cfg, schema, "code2") != ParseCheckMemo.key({"a": {"b": 2}, "l": []}, schema, "code1")
    schema.write_text("type: object\nadditionalProperties: true\n")
    assert ParseCheckMemo.key(cfg, schema, "code1") != k
    assert ParseCheckMemo.key({"a": float("nan")}, schema, "code1") is None

    filled = copy.deepcopy(cfg)
    filled["a"]["c"] = [0.5]
    filled["l"][0]["side"] = 1
    entries = added_entries(cfg, filled)
    memo = ParseCheckMemo(tmp_path / "memo" / "parse_checks.json")
    assert memo.get(k) is None
    memo.put(k, entries)
    again = copy.deepcopy(cfg)
    apply_entries(again, memo.get(k))
    assert again == filled

    blocked = tmp_path / "not_a_directory"           # (root ignores permissions: a file in the way)
    blocked.write_text("")
    ParseCheckMemo(blocked / "sub" / "parse_checks.json").put(k, entries)     # no error, nothing kept
    assert ParseCheckMemo(blocked / "sub" / "parse_checks.json").get(k) is None
