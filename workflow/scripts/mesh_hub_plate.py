"""Rule mesh_hub_plate: the clamped aluminium plate of the hub-plate system meshed with the ACM
plate element, its unconstrained K and M -> results/mesh/hub_plate.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages import hub_plate as stage
from flexsc.structures import hub_plate as hpm


def main(snakemake):
    with rule_log(snakemake) as log:
        cfg = dict(snakemake.params.cfg)
        spec = stage.plate_spec(cfg)
        mesh = hpm.build_plate_mesh(spec, int(cfg["mesh"]["n_length"]), int(cfg["mesh"]["n_width"]))
        K, M = hpm.assemble_plate(mesh, float(cfg["drilling_factor"]))
        log.info("plate mesh: %d nodes, %d elements, %d free DOFs; plate mass %.4f kg", mesh.n_nodes,
                 len(mesh.plates), mesh.n_free, spec.mass)
        write_h5(snakemake.output[0], stage.mesh_to_h5(mesh, K, M), config=cfg)


if __name__ == "__main__":
    if "snakemake" not in globals():   # run from the command line (--help, --target): see flexsc.io.debug
        from flexsc.io.debug import snakemake_from_cli

        snakemake = snakemake_from_cli(__file__)
    main(snakemake)  # noqa: F821  (under Snakemake's `script:` a global set by its preamble)
