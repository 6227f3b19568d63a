"""Rule attitude_metrics: concatenates the per-case metric CSVs of the attitude controllers
(H-infinity and sliding mode, book 6.2-6.3) into results/tables/attitude_metrics.csv
(columns case, metric, value, unit, book)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import pandas as pd

from flexsc.io.artefacts import write_table
from flexsc.io.rule_io import rule_log

COLUMNS = ["case", "metric", "value", "unit", "book"]


def main(smk):
    with rule_log(smk) as log:
        frames = []
        for case, path in zip(smk.params.cases, smk.input):
            df = pd.read_csv(path)
            missing = set(COLUMNS) - set(df.columns)
            if missing:
                raise ValueError(f"{path}: columns {sorted(missing)} missing (need {COLUMNS})")
            if set(df["case"]) != {case}:
                raise ValueError(f"{path}: case column {sorted(set(df['case']))}, expected {case!r}")
            frames.append(df[COLUMNS])
        out = pd.concat(frames, ignore_index=True)
        log.info("\n%s", out.to_string())
        write_table(smk.output[0], out)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
