"""Imported first by every rule script: puts the checkout's flexsc package (workflow/flexsc)
on sys.path, so that a rule runs the package of this checkout also in an environment
(e.g. `--sdm conda`) where it is not pip-installed."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
