"""Input/output: HDF5 artefacts, config validation, rule logging, figures."""
