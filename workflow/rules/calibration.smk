# Stage: calibration of models whose geometry the book does not give.

# --- solar wing (issue 4) ---


rule wing_calibration:
    input:
        book=WING_BOOK,
    output:
        h5="results/calibration/solar_wing.h5",
        table="results/tables/table_3_8.csv",
    params:
        wing=config.get("solar_wing", {}),
    log:
        "logs/calibration/solar_wing.log",
    benchmark:
        "benchmarks/calibration/solar_wing.tsv"
    conda:
        ENV
    script:
        "../scripts/wing_calibration.py"

