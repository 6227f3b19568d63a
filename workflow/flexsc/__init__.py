"""flexsc: rigid-flexible coupling dynamics and control of flexible spacecraft with
time-varying parameters (Wang & Li, 2021), as an importable, unit-tested library behind
the project's Snakemake workflow."""
__version__ = "0.1.0"
