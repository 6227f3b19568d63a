"""Rule mesh_beam: beam mesh of a modal case -> results/mesh/beam_<case>.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)
from flexsc.io.artefacts import write_h5
from flexsc.stages.spinning_beam import case_mesh, mesh_data
from flexsc.io.rule_io import rule_log


def main(snakemake):
    with rule_log(snakemake) as log:
        p = snakemake.params
        mesh = case_mesh(p.beam, p.case)
        data, attrs = mesh_data(mesh)
        attrs.update(case=snakemake.wildcards.case, beam=p.case["beam"])
        write_h5(snakemake.output[0], data, config={"beam": p.beam, "case": p.case}, attrs=attrs)
        log.info("%d elements, %d free DOFs", len(mesh.elements), mesh.n_free)


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
