"""Rule coupling_plant: the hub-plate with the MFC patches and the PPF design (book 6.4.2-6.4.3,
Eq 6.58-6.62, 6.65) -> results/coupling/plant.h5."""
import _checkout  # noqa: F401  (the checkout's flexsc first)

from flexsc.io.artefacts import load, write_h5
from flexsc.io.rule_io import rule_log
from flexsc.stages import coupling as stage


def main(smk):
    with rule_log(smk) as log:
        cfg = dict(smk.params.cfg)
        pm = stage.plate_modes_from_artefact(load(smk.input.system), cfg["patches"]["n_basis"],
                                            thickness=smk.params.plate_thickness)
        plant = stage.build_plant(cfg, pm)
        if cfg["ppf"]["rule"] == "designed":
            ppf, tradeoff = stage.choose_ppf(cfg, plant)
        else:
            ppf, tradeoff = stage.design_ppf(plant, cfg["ppf"]), None
        data = {"plant": stage.plant_data(plant), "ppf": stage.ppf_data(plant, ppf, cfg["cases"])}
        if tradeoff is not None:
            data["ppf_tradeoff"] = tradeoff
            log.info("PPF trade-off (%s): kappa %s, energy ratio %s, decay %s 1/s, V %s .. %s, chosen %d",
                     cfg["ppf"]["criterion"], tradeoff["kappa"].value, tradeoff["free_hub_energy_ratio"].value.round(3),
                     tradeoff["decay_rate"].value.round(3),
                     tradeoff["voltage_min"].value.round(0), tradeoff["voltage_max"].value.round(0),
                     int(tradeoff["chosen"].value))
        log.info("patched frequencies %s Hz (bare %s), B_a %s, G %s, 6.62 margin %.4f",
                 plant.omega / 6.283185307179586, plant.omega_bare / 6.283185307179586, plant.B_a.ravel(),
                 ppf.G.ravel(), data["ppf"]["margin_6_62"].value)
        write_h5(smk.output[0], data, config=cfg, inputs=[smk.input.system])


if __name__ == "__main__":
    from flexsc.io.debug import run_rule_script

    run_rule_script(main, globals(), __file__)   # under Snakemake or from the command line (--target, --help)
