"""Every subsystem's config is checked when the Snakefile is parsed: `snakemake -n` with one
bad value refuses before any job, naming the dotted key and the allowed range, and writes
nothing (docs/conventions.md, section 4).  Every case runs in-process through the parse-time
path of common.smk (Snakemake's own merge of the overlay, the schema with its defaults, the
semantic checks); a few of them, one of each kind, also as a subprocess dry run of the whole
workflow (~3.5 s of CPU each), which shows that the same message reaches the user before any
job and that nothing is written."""
import copy
import re
import subprocess
import sys

import pytest
import yaml


def _patches_with(default_config, index, **change):
    patches = copy.deepcopy(default_config["smart_beam"]["patches"])
    patches[index].update(change)
    return patches


# (config overlay, words the message must contain); a list in an overlay replaces the default's
CASES = {
    # schema
    "beam_negative_EI": ({"beams": {"example_2": {"EI_y": -1.0}}}, ["beams.example_2.EI_y", "-1.0", "> 0"]),
    "wing_thickness_zero": ({"solar_wing": {"geometry": {"panel_thickness": 0.0}}},
                            ["solar_wing.geometry.panel_thickness", "> 0"]),
    "spacecraft_negative_hinge_inertia": ({"spacecraft": {"wing": {"hinge_inertia": [-53.6, 1607.9, 1661.6]}}},
                                          ["spacecraft.wing.hinge_inertia", "-53.6", "> 0"]),
    "spacecraft_wing_mass_moved": ({"spacecraft": {"wing": {"mass": 120.0}}},
                                   ["spacecraft.wing.mass", "moved", "solar_wing.calibration.targets.mass_kg"]),
    "smart_beam_host_moved": ({"smart_beam": {"beam": {"m": 0.2}}}, ["smart_beam.beam.m", "moved", "beams."]),
    "plate_modes_fewer_than_its_users": ({"hub_plate": {"n_modes": 2}},
                                         ["attitude_smc.hub_plate.n_modes", "at most 2", "hub_plate.n_modes"]),
    "book_set_hinge_position": ({"spacecraft": {"wing": {"r_os": [1.5, 0.0, 0.0]}}},
                                ["spacecraft.wing.r_os", "parameter_set: book", "parameter_set: fe"]),
    # semantic checks of the stage modules (the other checks are wired the same way, see
    # test_common_smk_runs_each_check_once; their messages are tested in-process elsewhere)
    "smart_beam_overlapping_patch": (lambda d: {"smart_beam": {"patches": _patches_with(d, 3, x_start=1.02)}},
                                     ["smart_beam.patches[3].x_start", "overlaps", "smart_beam.patches[2]"]),
    # needs the FE beam's critical spin speed (built at parse time)
    "smart_beam_speed_past_critical": ({"smart_beam": {"ppf": {"Omega_if_divergent": 3.9}}},
                                       ["smart_beam.ppf.Omega_if_divergent", "3.9", "allowed: <", "critical"]),
    # needs the book-set spacecraft model's frequencies (built at parse time)
    "shaping_slew_shorter_than_period": ({"shaping": {"maneuver": {"duration": 2.0}}},
                                         ["shaping.maneuver.duration", "2.0", "longest shaped period", "allowed: >"]),
    # values the schema alone does not refuse (a float for an integer, NaN, inf, cross-key bounds)
    "integer_given_as_float": ({"beams": {"example_1": {"n_elements": 12.0}}},
                               ["beams.example_1.n_elements", "12.0", "integer"]),
    "beam_mass_nan": ({"beams": {"example_1": {"m": float("nan")}}}, ["beams.example_1.m", "nan", "finite"]),
    "solver_tol_nan": ({"modal_solver": {"tol": float("nan")}}, ["modal_solver.tol", "nan", "finite"]),
    "panel_modulus_inf": ({"solar_wing": {"materials": {"panel": {"E": float("inf")}}}},
                          ["solar_wing.materials.panel.E", "inf", "finite"]),
    "voltage_limit_zero": ({"smart_beam": {"voltage_limit": 0}}, ["smart_beam.voltage_limit", "0", "> 0"]),
    "odd_wing_mesh": ({"solar_wing": {"mesh": {"n_width_inner": 7}}}, ["solar_wing.mesh.n_width_inner", "even"]),
    "lqr_actuator_is_a_sensor": ({"smart_beam": {"lqr": {"actuators": ["a_root_z", "s_root_y"]}}},
                                 ["smart_beam.lqr.actuators[1]", "s_root_y", "not an actuator"]),
    "ppf_pairs_below_filters": ({"smart_beam": {"ppf": {"n_pairs": 3}}}, ["smart_beam.ppf.n_pairs", "3", ">= n_filters"]),
    "bode_band_inverted": ({"spacecraft": {"bode": {"f_min_hz": 20.0, "f_max_hz": 10.0}}},
                           ["spacecraft.bode.f_max_hz", "10.0", "> bode.f_min_hz"]),
    "sweep_bounds_inverted": ({"shaping": {"sweep": {"freq_error_pct": {"min": 10.0, "max": -10.0, "n": 3}}}},
                              ["shaping.sweep.freq_error_pct.max", "-10.0", ">= min"]),
    # chapters 6-7: one bad value per section
    "hub_plate_thickness_zero": ({"hub_plate": {"plate": {"thickness": 0.0}}}, ["hub_plate.plate.thickness", "> 0"]),
    "hinf_level_not_above_optimum": ({"attitude_hinf": {"level_factor": 0.5}}, ["attitude_hinf.level_factor", "0.5", "> 1"]),
    "smc_boundary_layer_zero": ({"attitude_smc": {"hub_plate": {"phi": 0.0}}}, ["attitude_smc.hub_plate.phi", "> 0"]),
    "smc_torque_limit_negative": ({"attitude_smc": {"hub_plate": {"torque_limit": -0.1}}},
                                  ["attitude_smc.hub_plate.torque_limit", "-0.1", "> 0"]),
    "coupling_voltage_limits_inverted": ({"coupling": {"voltage_limits": [500.0, -500.0]}},
                                         ["coupling.voltage_limits", "lo < 0 < hi"]),
    "testbed_sample_rate_zero": ({"testbed": {"sample_rate_hz": 0.0}}, ["testbed.sample_rate_hz", ">= 10"]),
    "wheel_lag_study_cases_swapped": ({"testbed": {"wheel_lag_study": {"cases": ["smc_ppf", "smc"]}}},
                                      ["testbed.wheel_lag_study.cases", "smc_ppf", "without PPF"]),
    "wheel_lag_zero": ({"testbed": {"wheel_lag_study": {"time_constant": [0.05, 0.0]}}},
                       ["testbed.wheel_lag_study.time_constant", "0.0", "> 0"]),
    "hub_plate_too_heavy_for_the_target_inertia": ({"hub_plate": {"plate": {"length": 1.8}}},
                                                   ["hub_plate.target_total_inertia", "not reachable", "10.27"]),
    "run_named_after_a_book_directory": ({"run": {"name": "tables"}}, ["run.name", "'tables'", "not a directory"]),
    "lqr_speed_past_critical": ({"smart_beam": {"lqr": {"Omega": 3.9}}},
                                ["smart_beam.lqr.Omega", "3.9", "critical speed"]),
    "ppf_speed_past_critical_not_substituted": ({"smart_beam": {"ppf": {"Omega_book": 3.9}}},
                                                ["smart_beam.ppf.Omega_book", "3.9", "critical speed"]),
    # the book set uses the printed J(gamma) of Eq 3.4: a platform it would ignore is refused
    "platform_inertia_ignored_by_the_book_set": ({"spacecraft": {"platform_inertia": [5333.4, 5333.4, 3333.4]}},
                                                 ["spacecraft.platform_inertia", "parameter_set: book", "Eq 3.4"]),
    "wing_calibration_mode_unknown": ({"solar_wing": {"calibration": {"mode": "skip"}}},
                                      ["solar_wing.calibration.mode", "skip"]),
}


def _overlay(default_config, case):
    overlay, words = CASES[case]
    return (overlay(default_config) if callable(overlay) else overlay), words


@pytest.mark.parametrize("case", list(CASES))
def test_parse_time_checks_refuse_a_bad_value_naming_its_key(root, default_config, schema_path, case):
    """The parse-time path of common.smk on the default config with the overlay merged in as
    `--configfile` merges it (snakemake.utils.update_config; the overlay through YAML, as a file)."""
    from snakemake.utils import update_config

    from flexsc.io.config import ConfigError, validate_config
    from flexsc.stages.checks import check_config

    overlay, words = _overlay(default_config, case)
    cfg = copy.deepcopy(default_config)
    update_config(cfg, yaml.safe_load(yaml.safe_dump(overlay)))
    with pytest.raises(ConfigError) as err:
        validate_config(cfg, schema_path, fill_defaults=True)
        check_config(cfg)
    for w in ["config key", *words]:
        assert w in str(err.value), f"{w!r} not in: {err.value}"


# one case of each kind: the schema, a non-finite value, a semantic check that builds a model
# at parse time (the FE beam's critical speed), the run name
DRY_RUN_CASES = ["beam_negative_EI", "beam_mass_nan", "smart_beam_speed_past_critical", "run_named_after_a_book_directory"]


@pytest.mark.integration          # a dry run of the whole workflow per case
@pytest.mark.parametrize("case", DRY_RUN_CASES)
def test_dry_run_refuses_a_bad_value_before_any_job(root, default_config, tmp_path, case):
    overlay, words = _overlay(default_config, case)
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(yaml.safe_dump(overlay))
    work = tmp_path / "work"
    work.mkdir()
    run = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(root / "Snakefile"), "--directory", str(work),
                          "--configfile", str(cfg), "-n"], capture_output=True, text=True, timeout=180)
    out = run.stdout + run.stderr
    assert run.returncode != 0, out[-2000:]
    for w in words:
        assert w in out, f"{w!r} not in:\n{out[-2000:]}"
    assert "config key" in out and "Building DAG" not in out, out[-2000:]
    # nothing written: no results, logs or benchmarks (Snakemake's own .snakemake/ aside)
    assert [p.name for p in work.iterdir() if p.name != ".snakemake"] == []


CHAINS = ("spinning_beam", "solar_wing", "spacecraft", "smart_beam", "shaping")


def _scripts(root):
    """The scripts of the rules of the five chapter 3-5 rules files."""
    names = set()
    for chain in CHAINS:
        names |= set(re.findall(r'"\.\./scripts/(\w+\.py)"', (root / "workflow" / "rules" / f"{chain}.smk").read_text()))
    return [root / "workflow" / "scripts" / n for n in sorted(names)]


def test_no_rule_script_repeats_a_parse_time_check(root):
    """The semantic checks run once, at parse time (common.smk); a rule keeps only a check
    that needs an artefact (shaping on the fe parameter set)."""
    scripts = _scripts(root)
    assert len(scripts) > 30
    for path in scripts:
        src = path.read_text()
        calls = set(re.findall(r"\b(check_\w+)\(", src))
        assert calls <= {"check_shaping_fe"}, f"{path.name} calls {calls}"


def test_every_rule_script_is_standalone(root):
    """main(snakemake) and the command-line entry (flexsc.io.debug) in every rule script."""
    for path in _scripts(root):
        src = path.read_text()
        assert "\ndef main(snakemake):\n" in src, path.name
        assert 'if __name__ == "__main__":' in src and "run_rule_script(main, globals(), __file__)" in src, path.name
        assert src.split('"""', 2)[2].lstrip().startswith("import _checkout"), path.name


def test_each_subsystem_check_runs_once(root, default_config, schema_path, monkeypatch):
    """common.smk calls flexsc.stages.checks.check_config once per parse; it calls every subsystem's
    check exactly once (counted on the default config, the checks replaced by counters)."""
    import copy
    import importlib

    from flexsc.io.config import validate_config
    from flexsc.stages import SUBSYSTEMS
    from flexsc.stages.checks import check_config

    text = (root / "workflow" / "rules" / "common.smk").read_text()
    assert len(re.findall(r"^\s*check_config\(config\)", text, re.M)) == 1
    calls = {}
    names = {"spinning_beam": ["check_spinning_beam"], "solar_wing": ["check_solar_wing"],
             "spacecraft": ["check_spacecraft"], "smart_beam": ["check_smart_beam", "check_smart_beam_speeds"],
             "shaping": ["check_shaping_section"], "hub_plate": ["check_hub_plate"],
             "attitude_hinf": ["check_attitude_hinf"], "attitude_smc": ["check_attitude_smc"],
             "coupling": ["check_coupling"], "testbed": ["check_testbed"], "montecarlo": ["check_montecarlo"]}
    assert set(names) == set(SUBSYSTEMS)
    for sub, fns in names.items():
        module = importlib.import_module(f"flexsc.stages.{sub}")
        for fn in fns:
            monkeypatch.setattr(module, fn, lambda *a, _fn=fn, **k: calls.__setitem__(_fn, calls.get(_fn, 0) + 1))
    cfg = copy.deepcopy(default_config)
    validate_config(cfg, schema_path, fill_defaults=True)
    check_config(cfg)
    assert calls == {fn: 1 for fns in names.values() for fn in fns}


def _dry_run(root, work, cfg=None):
    args = [sys.executable, "-m", "snakemake", "-s", str(root / "Snakefile"), "--directory", str(work), "-n"]
    return subprocess.run(args + (["--configfile", str(cfg)] if cfg else []), capture_output=True, text=True,
                          timeout=180)


def test_a_config_that_passed_is_not_checked_again_and_a_changed_one_is(root, tmp_path):
    """The parse-time checks run once per (config, schema, code): the second dry run of the same
    config finds its key in .snakemake/flexsc/parse_checks.json (and does not import the stage
    modules), while a bad value in the same working directory is still refused."""
    import json

    work = tmp_path / "work"
    work.mkdir()
    first = _dry_run(root, work)
    assert first.returncode == 0, first.stderr[-2000:]
    memo = json.loads((work / ".snakemake" / "flexsc" / "parse_checks.json").read_text())
    assert len(memo) == 1
    (defaults,) = [v["defaults"] for v in memo.values()]
    assert ["beams", "symmetric", "values", "corrected"] in defaults, defaults   # a schema default
    # the second parse: a memo hit, so no stage module is imported while parsing
    probe = tmp_path / "probe.py"
    probe.write_text(
        "import sys, runpy\n"
        "sys.argv = ['snakemake', '-s', sys.argv[1], '--directory', sys.argv[2], '-n']\n"
        "try:\n    runpy.run_module('snakemake', run_name='__main__')\n"
        "except SystemExit:\n    pass\n"
        "print('STAGES', sorted(m for m in sys.modules if m.startswith('flexsc.stages.')))\n")
    second = subprocess.run([sys.executable, str(probe), str(root / "Snakefile"), str(work)], capture_output=True,
                            text=True, timeout=180)
    assert "STAGES []" in second.stdout, second.stdout[-2000:] + second.stderr[-2000:]
    assert len(json.loads((work / ".snakemake" / "flexsc" / "parse_checks.json").read_text())) == 1
    # a bad value, in the same directory: checked, refused, not memoised
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"smart_beam": {"ppf": {"Omega_if_divergent": 3.9}}}))
    refused = _dry_run(root, work, bad)
    assert refused.returncode != 0 and "smart_beam.ppf.Omega_if_divergent" in refused.stdout + refused.stderr
    assert len(json.loads((work / ".snakemake" / "flexsc" / "parse_checks.json").read_text())) == 1


def test_rules_files_share_names_only_through_common(root):
    """A name a subsystem's rules file defines (WING_BOOK, SC_RATES, ...) is used by no other
    rules file: shared values live in common.smk."""
    rules = root / "workflow" / "rules"
    texts = {p.stem: p.read_text() for p in rules.glob("*.smk") if p.stem != "common"}
    owner = {}
    for chain in CHAINS:
        for name in re.findall(r"^([A-Z_][A-Z0-9_]*)\s*=", texts[chain], re.M):
            owner[name] = chain
    for stem, text in texts.items():
        used = {n for n, o in owner.items() if o != stem and re.search(r"\b" + n + r"\b", text)}
        assert not used, f"{stem}.smk uses {used} of another rules file"
    assert not re.search(r"^\s*def ", "".join(texts[c] for c in CHAINS), re.M), "helpers belong in common.smk"
