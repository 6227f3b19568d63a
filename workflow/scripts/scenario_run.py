"""Rule scenario_run: one scenario of config/scenarios.yaml built as its own named run by a nested
Snakemake of this workflow -> results/<scenario>/ (its whole tree), and
results/scenarios/<scenario>/{config.yaml, validation.csv} (the config it ran with, its validation
report)."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

from flexsc.io.artefacts import atomic_output
from flexsc.io.config import merge_overlay
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        name = snakemake.wildcards.scenario
        cfg = merge_overlay(dict(snakemake.config), {**snakemake.params.overlay, "run": {"name": name}})
        with atomic_output(snakemake.output.config) as tmp:
            Path(tmp).write_text(yaml.safe_dump(cfg, sort_keys=False))
        target = f"results/{name}/validation/validation.csv"
        cmd = [sys.executable, "-m", "snakemake", "--snakefile", snakemake.params.snakefile, "--directory", ".",
               "--configfile", snakemake.output.config, "--cores", str(snakemake.threads), "--nolock",
               "--rerun-incomplete", target]
        log.info("scenario %s: %s", name, " ".join(cmd))
        run = subprocess.run(cmd, capture_output=True, text=True)
        log.info("nested build of scenario %s:\n%s%s", name, run.stdout, run.stderr)
        if run.returncode != 0:
            lines = [ln for ln in (run.stdout + run.stderr).splitlines() if ln.strip()]
            raise SystemExit(f"scenario {name!r}: its build failed (logs/{name}/ and {snakemake.log[0]}):\n"
                             + "\n".join(lines[-15:]))
        with atomic_output(snakemake.output.validation) as tmp:
            shutil.copyfile(target, tmp)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
