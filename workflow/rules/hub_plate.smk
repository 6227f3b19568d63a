# Stage: the hub-plate system (book 6.2.2.1 / 6.3.2.1, testbed 7.2): the clamped
# aluminium plate meshed with the ACM plate element, its cantilever bending modes, the root offset
# r0 calibrated to the total inertia 10.00 kg m^2 (or given: hub_plate.r0), the hybrid-coordinate model of one axis.
# config checks: check_hub_plate (flexsc.stages.hub_plate) at parse time in common.smk
HP = config["hub_plate"]
HP_MESH_KEYS = ["plate", "mesh", "drilling_factor"]
HP_MODAL_KEYS = HP_MESH_KEYS + ["hub_inertia", "yoke_inertia", "target_total_inertia", "r0", "r0_bracket",
                                "calibration_tol", "n_modes", "n_eig", "eig_residual_tol", "damping_ratio",
                                "gauge_x"]


rule mesh_hub_plate:
    output:
        results("mesh/hub_plate.h5"),
    params:
        cfg={k: HP[k] for k in HP_MESH_KEYS},
    log:
        logs("mesh/hub_plate.log"),
    benchmark:
        benchmarks("mesh/hub_plate.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/mesh_hub_plate.py"


rule modal_hub_plate:
    input:
        mesh=results("mesh/hub_plate.h5"),
    output:
        system=results("system/hub_plate.h5"),
        calibration=report_file(results("tables/hub_plate_calibration.csv")),
    params:
        caption=report_caption(results("tables/hub_plate_calibration.csv")),
        cfg={k: HP[k] for k in HP_MODAL_KEYS},
    log:
        logs("system/hub_plate.log"),
    benchmark:
        benchmarks("system/hub_plate.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/modal_hub_plate.py"


rule hub_plate_parameters:
    input:
        system=results("system/hub_plate.h5"),
        book=reference("book_values_hub_plate.yaml"),
    output:
        table=report_file(results("tables/hub_plate_parameters.csv")),
        convergence=report_file(results("tables/hub_plate_convergence.csv")),
    params:
        caption=report_caption(results("tables/hub_plate_parameters.csv"), results("tables/hub_plate_convergence.csv")),
        cfg={k: HP[k] for k in HP_MODAL_KEYS + ["convergence_meshes"]},
    log:
        logs("tables/hub_plate_parameters.log"),
    benchmark:
        benchmarks("tables/hub_plate_parameters.tsv")
    resources:
        mem_mb=500,
        runtime=2,
    threads: 1
    conda:
        ENV
    script:
        "../scripts/hub_plate_parameters.py"


TARGETS["hub_plate"] = [
    results("system/hub_plate.h5"),
    results("tables/hub_plate_parameters.csv"),
    results("tables/hub_plate_calibration.csv"),
    results("tables/hub_plate_convergence.csv"),
]
