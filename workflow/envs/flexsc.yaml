# Software environment of every rule, for `snakemake --sdm conda`.  The default install
# is pip (`pip install -e .`, see pyproject.toml); the package versions match its ranges.
channels:
  - conda-forge
dependencies:
  - python>=3.10
  - numpy>=1.24,<3
  - scipy>=1.11,<2
  - python-control>=0.10,<0.11
  - slycot>=0.6,<0.8
  - pandas>=2.0,<4
  - matplotlib>=3.7,<4
  - h5py>=3.9,<4
  - pyyaml>=6,<7
  - jsonschema>=4,<5
  - threadpoolctl>=3,<4
  - numba>=0.60,<1
  - pygments>=2
