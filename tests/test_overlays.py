"""A researcher's overlays on the reduced config, each as its own named run beside the reduced
build: each builds with changed results (the table it should move does move: no silent no-op) or
is refused at parse time naming its key (the refusals are the CASES of
tests/test_parse_time_validation.py).  Each runs in its own copy of the session's build."""
import pandas as pd
import pytest
import yaml
from conftest import snakemake_output

pytestmark = pytest.mark.integration

# name -> (overlay, the table it must change, the table's columns that must move)
OVERLAYS = {
    "heavier_hub": ({"hub_plate": {"hub_inertia": 8.0, "target_total_inertia": 10.7}},
                    "tables/hub_plate_parameters.csv", ["value"]),
    "other_plate_material": ({"hub_plate": {"plate": {"E": 7.2e10, "rho": 2810.0}}},
                             "tables/hub_plate_parameters.csv", ["value"]),
    "thicker_plate": ({"hub_plate": {"plate": {"thickness": 1.6e-3}}},
                      "tables/hub_plate_parameters.csv", ["value"]),
    "stiffer_example_1": ({"beams": {"example_1": {"EI_y": 7000.0}}}, "tables/table_3_5.csv", ["value"]),
    "hinge_further_out": ({"spacecraft": {"parameter_set": "fe", "wing": {"r_os": [1.5, 0.0, 0.0]}}},
                          "tables/spacecraft_parameters.csv", ["fe_set"]),      # the fe set follows the hinge
    "slower_slew": ({"shaping": {"maneuver": {"duration": 10.0}}}, "tables/shaping_residuals.csv", ["peak"]),
    "smc_other_slew": ({"attitude_smc": {"hub_plate": {"theta0_deg": 30.0}}},
                       "attitude/metrics/smc_hub_plate.csv", ["value"]),
    "plate_root_given": ({"hub_plate": {"r0": 0.2, "target_total_inertia": None}},
                         "tables/hub_plate_calibration.csv", ["value"]),      # J_total follows the root
    "damped_spacecraft": ({"spacecraft": {"damping_ratio": 0.01}}, "tables/shaping_tradeoff.csv",
                          ["eta1_peak"]),                # the nominal plant (and the design) damped
}


def _numbers(df, columns):
    return df[[c for c in columns if c in df.columns]].apply(pd.to_numeric, errors="coerce")


@pytest.mark.parametrize("name", list(OVERLAYS))
def test_overlay_builds_with_changed_results(root, reduced_build_copy, tmp_path, name):
    overlay, table, columns = OVERLAYS[name]
    build = reduced_build_copy
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump({**overlay, "run": {"name": f"overlay_{name}"}}))
    out = snakemake_output(root, build, "--cores", "2", f"results/overlay_{name}/{table}", timeout=900,
                           configfiles=[root / "tests" / "config" / "config.yaml", path])
    assert "Traceback" not in out
    book = pd.read_csv(build / "results" / table)
    mine = pd.read_csv(build / "results" / f"overlay_{name}" / table)
    a, b = _numbers(book, columns), _numbers(mine, columns)
    assert a.shape == b.shape and a.size > 0, (a.shape, b.shape)
    assert not a.fillna(-1.2345e300).equals(b.fillna(-1.2345e300)), f"{name}: {table} did not change"
