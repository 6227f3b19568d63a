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
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
