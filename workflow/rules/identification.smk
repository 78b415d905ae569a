# The bridge between the papers (in neither): each subject's controller identified from
# unperturbed sway, by Lee et al.'s delay-free model and by Masani et al.'s delayed PID,
# each by OLS and by a correlation estimator, scored against the synthetic cohort's
# truth over a sensor-noise grid, and the whole loop by spectral maximum likelihood
# (Whittle) beside its Cramer-Rao bound; then the same on the HBEDB sample.
# draw_cohort -> identify (scattered over subjects) -> gather -> summarise -> plot;
# gather -> ml_summarise -> ml_targets, plot_ml_errors, plot_coverage;
# realdata_identify -> realdata_plot.

IDENT = config["identification"]
IDENT_DIR = "results/identification"
IDENTIFY_KEYS = (
    "seed",
    "fs",
    "recording",
    "n_trials",
    "durations",
    "transient",
    "designs",
    "white_sd_n3",
    "sensors",
    "default_sensors",
    "model1",
    "model2",
    "identifiable_se",
)
# the ML fits' keys the identify job reads (the targets are ml_summarise's)
ML_FIT_KEYS = ("fits", "inputs", "n_starts", "max_relative_se", "bin_width", "taper")
# the population's 1/wn the "population" fits hold: the cohort groups' mean, by size
POPULATION_INV_OMEGA_N = sum(
    float(g["n"]) * float(g["gains"]["inv_omega_n"][0])
    for g in MASANI_EXP["groups"].values()
) / sum(float(g["n"]) for g in MASANI_EXP["groups"].values())
# and its spread: the SD of 1/wn over the cohort, the groups' SDs and means pooled
POPULATION_INV_OMEGA_N_SD = (
    sum(
        float(g["n"])
        * (
            float(g["gains"]["inv_omega_n"][1]) ** 2
            + (float(g["gains"]["inv_omega_n"][0]) - POPULATION_INV_OMEGA_N) ** 2
        )
        for g in MASANI_EXP["groups"].values()
    )
    / sum(float(g["n"]) for g in MASANI_EXP["groups"].values())
) ** 0.5

# what a fit's held 1/wn and anthropometric body miss a person's by: the population's
# spread of 1/wn and the synthetic cohort's body errors (ml.inputs, realdata_ml.inputs)
INPUT_SD = {
    "inv_omega_n": float(POPULATION_INV_OMEGA_N_SD),
    **{
        name: float(MASANI_EXP["body"]["deviation_sd"][key])
        for name, key in (("m", "m"), ("h", "h"), ("shape", "k"))
    },
}


scattergather:
    identification_subjects=int(IDENT["chunks"]),


check_scatter(
    "identification_subjects",
    "identification.chunks",
    sum(int(g["n"]) for g in MASANI_EXP["groups"].values()),
    "subjects of the cohort ('masani2014.experiment.groups')",
)


IDENTIFICATION_OUTPUTS = [
    f"{IDENT_DIR}/tables/error_summary.csv",
    f"{IDENT_DIR}/tables/group_tests.csv",
    f"{IDENT_DIR}/tables/identifiability_summary.csv",
    f"{IDENT_DIR}/tables/hbedb_summary.csv",
    f"{IDENT_DIR}/tables/ml_summary.csv",
    f"{IDENT_DIR}/tables/ml_targets.csv",
    *expand(
        f"{IDENT_DIR}/figures/{{fig}}.{{ext}}",
        fig=[
            "heatmaps",
            "heatmaps_short",
            "scatter",
            "groups",
            "ml_errors",
            "coverage",
            "hbedb",
        ],
        ext=["png", "pdf"],
    ),
]


rule identification_synthetic_draw_cohort:
    output:
        default=f"{IDENT_DIR}/tables/cohort_default.csv",
        variant=f"{IDENT_DIR}/tables/cohort_variant.csv",
    log:
        "logs/identification/draw_cohort.log",
    benchmark:
        "benchmarks/identification/draw_cohort.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        # the Masani experiment's cohort (same groups, body, screen and seed), and its
        # variant with the configured gains of some groups changed
        groups={name: plain(group) for name, group in MASANI_EXP["groups"].items()},
        variant=plain(IDENT["variant"]),
        body=plain(MASANI_EXP["body"]),
        bounds=plain(MASANI_EXP["bounds"]),
        loop=LOOP.params(),
        screening=SCREEN.params() | {"gain_margin_reading": GAIN_MARGIN_READING},
        seed=int(MASANI_EXP["seed"]),
    script:
        "../scripts/identification_synthetic_draw_cohort.py"


rule identification_synthetic_identify:
    input:
        default=rules.identification_synthetic_draw_cohort.output.default,
        variant=rules.identification_synthetic_draw_cohort.output.variant,
    output:
        estimates=f"{IDENT_DIR}/tables/chunks/estimates_{{scatteritem}}.csv",
        identifiability=f"{IDENT_DIR}/tables/chunks/identifiability_{{scatteritem}}.csv",
        ml=f"{IDENT_DIR}/tables/chunks/ml_{{scatteritem}}.csv",
    log:
        "logs/identification/identify_{scatteritem}.log",
    benchmark:
        "benchmarks/identification/identify_{scatteritem}.tsv"
    wildcard_constraints:
        scatteritem=r"\d+-of-\d+",
    # the study's long jobs first, when they and short ones (the HBEDB's) are ready together
    priority: 1
    conda:
        QUIETSTANCE_ENV
    threads: 1
    params:
        # the keys this rule reads, and no others (the variant's gains are
        # draw_cohort's, the group size summarise's, the references realdata_plot's)
        study=plain({k: IDENT[k] for k in IDENTIFY_KEYS}),
        loop=LOOP.params(),
        noise_taus=[float(t) for t in MASANI_EXP["noise_time_constants"]],
        ml=plain({k: IDENT["ml"][k] for k in ML_FIT_KEYS}),
        population_inv_omega_n=float(POPULATION_INV_OMEGA_N),
        # what the population and anthropometric fits' inputs miss by (ml.inputs)
        input_sd=INPUT_SD,
    script:
        "../scripts/identification_synthetic_identify.py"


rule identification_synthetic_gather:
    input:
        estimates=gather.identification_subjects(
            f"{IDENT_DIR}/tables/chunks/estimates_{{scatteritem}}.csv"
        ),
        identifiability=gather.identification_subjects(
            f"{IDENT_DIR}/tables/chunks/identifiability_{{scatteritem}}.csv"
        ),
        ml=gather.identification_subjects(
            f"{IDENT_DIR}/tables/chunks/ml_{{scatteritem}}.csv"
        ),
    output:
        estimates=f"{IDENT_DIR}/tables/estimates.csv",
        identifiability=f"{IDENT_DIR}/tables/identifiability.csv",
        ml=f"{IDENT_DIR}/tables/ml_estimates.csv",
    log:
        "logs/identification/gather.log",
    benchmark:
        "benchmarks/identification/gather.tsv"
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/identification_synthetic_gather.py"


rule identification_synthetic_summarise:
    input:
        estimates=rules.identification_synthetic_gather.output.estimates,
        identifiability=rules.identification_synthetic_gather.output.identifiability,
        default=rules.identification_synthetic_draw_cohort.output.default,
        variant=rules.identification_synthetic_draw_cohort.output.variant,
    output:
        summary=f"{IDENT_DIR}/tables/error_summary.csv",
        bias=f"{IDENT_DIR}/tables/delay_free_bias.csv",
        identifiability=f"{IDENT_DIR}/tables/identifiability_summary.csv",
        groups=f"{IDENT_DIR}/tables/group_tests.csv",
    log:
        "logs/identification/summarise.log",
    benchmark:
        "benchmarks/identification/summarise.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        levels=list(MASANI_EXP["groups"]),
        default_sensors=plain(IDENT["default_sensors"]),
        min_group_size=int(IDENT["min_group_size"]),
    script:
        "../scripts/identification_synthetic_summarise.py"


rule identification_synthetic_plot_heatmaps:
    input:
        summary=rules.identification_synthetic_summarise.output.summary,
    output:
        png=report(
            f"{IDENT_DIR}/figures/heatmaps.png",
            caption="../report/identification_heatmaps.rst",
            category="Identification (ours)",
            subcategory="Synthetic cohort",
        ),
        pdf=f"{IDENT_DIR}/figures/heatmaps.pdf",
        short_png=report(
            f"{IDENT_DIR}/figures/heatmaps_short.png",
            caption="../report/identification_heatmaps.rst",
            category="Identification (ours)",
            subcategory="Synthetic cohort",
        ),
        short_pdf=f"{IDENT_DIR}/figures/heatmaps_short.pdf",
    log:
        "logs/identification/plot_heatmaps.log",
    benchmark:
        "benchmarks/identification/plot_heatmaps.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        durations=sorted(float(d) for d in IDENT["durations"]),
        dpi=dpi(IDENT),
    script:
        "../scripts/identification_synthetic_plot_heatmaps.py"


rule identification_synthetic_plot_scatter:
    input:
        estimates=rules.identification_synthetic_gather.output.estimates,
    output:
        png=report(
            f"{IDENT_DIR}/figures/scatter.png",
            caption="../report/identification_scatter.rst",
            category="Identification (ours)",
            subcategory="Synthetic cohort",
        ),
        pdf=f"{IDENT_DIR}/figures/scatter.pdf",
    log:
        "logs/identification/plot_scatter.log",
    benchmark:
        "benchmarks/identification/plot_scatter.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        default_sensors=plain(IDENT["default_sensors"]),
        duration=max(float(d) for d in IDENT["durations"]),
        dpi=dpi(IDENT),
    script:
        "../scripts/identification_synthetic_plot_scatter.py"


rule identification_synthetic_plot_groups:
    input:
        groups=rules.identification_synthetic_summarise.output.groups,
    output:
        png=report(
            f"{IDENT_DIR}/figures/groups.png",
            caption="../report/identification_groups.rst",
            category="Identification (ours)",
            subcategory="Synthetic cohort",
        ),
        pdf=f"{IDENT_DIR}/figures/groups.pdf",
    log:
        "logs/identification/plot_groups.log",
    benchmark:
        "benchmarks/identification/plot_groups.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        levels=list(MASANI_EXP["groups"]),
        dpi=dpi(IDENT),
    script:
        "../scripts/identification_synthetic_plot_groups.py"


rule identification_synthetic_ml_summarise:
    input:
        ml=rules.identification_synthetic_gather.output.ml,
        estimates=rules.identification_synthetic_gather.output.estimates,
    output:
        summary=f"{IDENT_DIR}/tables/ml_summary.csv",
    log:
        "logs/identification/ml_summarise.log",
    benchmark:
        "benchmarks/identification/ml_summarise.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        default_sensors=plain(IDENT["default_sensors"]),
        max_relative_se=float(IDENT["ml"]["max_relative_se"]),
    script:
        "../scripts/identification_synthetic_ml_summarise.py"


rule identification_synthetic_ml_targets:
    input:
        summary=rules.identification_synthetic_ml_summarise.output.summary,
    output:
        targets=f"{IDENT_DIR}/tables/ml_targets.csv",
    log:
        "logs/identification/ml_targets.log",
    benchmark:
        "benchmarks/identification/ml_targets.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        targets=plain(IDENT["ml"]["targets"]),
    script:
        "../scripts/identification_synthetic_ml_targets.py"


rule identification_synthetic_plot_ml_errors:
    input:
        summary=rules.identification_synthetic_ml_summarise.output.summary,
    output:
        png=report(
            f"{IDENT_DIR}/figures/ml_errors.png",
            caption="../report/identification_ml_errors.rst",
            category="Identification (ours)",
            subcategory="Synthetic cohort",
        ),
        pdf=f"{IDENT_DIR}/figures/ml_errors.pdf",
    log:
        "logs/identification/plot_ml_errors.log",
    benchmark:
        "benchmarks/identification/plot_ml_errors.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        dpi=dpi(IDENT),
    script:
        "../scripts/identification_synthetic_plot_ml_errors.py"


rule identification_synthetic_plot_coverage:
    input:
        summary=rules.identification_synthetic_ml_summarise.output.summary,
    output:
        png=report(
            f"{IDENT_DIR}/figures/coverage.png",
            caption="../report/identification_coverage.rst",
            category="Identification (ours)",
            subcategory="Synthetic cohort",
        ),
        pdf=f"{IDENT_DIR}/figures/coverage.pdf",
    log:
        "logs/identification/plot_coverage.log",
    benchmark:
        "benchmarks/identification/plot_coverage.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        targets=plain(
            {k: IDENT["ml"]["targets"][k] for k in ("max_spread_to_crlb", "coverage")}
        ),
        dpi=dpi(IDENT),
    script:
        "../scripts/identification_synthetic_plot_coverage.py"


rule identification_realdata_identify:
    input:
        metadata=HBEDB_FILES[0],
        trials=HBEDB_FILES[1:],
    output:
        subjects=f"{IDENT_DIR}/tables/hbedb.csv",
        summary=f"{IDENT_DIR}/tables/hbedb_summary.csv",
    log:
        "logs/identification/realdata_identify.log",
    benchmark:
        "benchmarks/identification/realdata_identify.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        contents=HBEDB_CONTENTS,
        selection=plain(
            {
                k: HBEDB[k]
                for k in (
                    "vision",
                    "surface",
                    "group_column",
                    "groups",
                    "com_estimator",
                )
            }
        ),
        min_duration_s=float(HBEDB["analysis"]["min_duration_s"]),
        plausibility=plain(HBEDB["plausibility"]),
        study=plain({k: IDENT[k] for k in ("model1", "model2")}),
        tau=float(config["loop"]["tau"]),
    script:
        "../scripts/identification_realdata_identify.py"


rule identification_realdata_plot:
    input:
        subjects=rules.identification_realdata_identify.output.subjects,
    output:
        png=report(
            f"{IDENT_DIR}/figures/hbedb.png",
            caption="../report/identification_hbedb.rst",
            category="Identification (ours)",
            subcategory="Real recordings (HBEDB)",
        ),
        pdf=f"{IDENT_DIR}/figures/hbedb.pdf",
    log:
        "logs/identification/realdata_plot.log",
    benchmark:
        "benchmarks/identification/realdata_plot.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        references=plain(IDENT["references"]),
        dpi=dpi(IDENT),
    script:
        "../scripts/identification_realdata_plot.py"


# ---------------------------------------------------------------------------------
# The HBEDB by spectral maximum likelihood (identification.realdata_ml): the whole
# loop fitted by Whittle to each subject and condition of the force plate, its trials
# pooled and one by one; test-retest ICCs, eyes closed vs open, what is identifiable.
# fit (scattered over subject x condition) -> summarise -> plot.

HBEDB_ML = IDENT["realdata_ml"]
# every condition the block selects, from realdata.hbedb's folder, groups and bounds,
# of the subjects it names (all if none)
HBEDB_ML_DB = hbedb_selection(HBEDB_ML, "identification.realdata_ml")
HBEDB_ML_TRIALS = HBEDB_ML_DB.trials.assign(
    subject=HBEDB_ML_DB.trials["Subject"].astype(str)
)
HBEDB_ML_SUBJECTS = [str(s) for s in HBEDB_ML["subjects"]]
if sorted(set(HBEDB_ML_SUBJECTS) - set(HBEDB_ML_TRIALS["subject"])):
    raise WorkflowError(
        "Invalid configuration: config key 'identification.realdata_ml.subjects' has "
        f"{sorted(set(HBEDB_ML_SUBJECTS) - set(HBEDB_ML_TRIALS['subject']))}, with no "
        f"selected trial in 'realdata.hbedb.source' ({HBEDB_SOURCE})"
    )
if HBEDB_ML_SUBJECTS:
    HBEDB_ML_TRIALS = HBEDB_ML_TRIALS[
        HBEDB_ML_TRIALS["subject"].isin(HBEDB_ML_SUBJECTS)
    ]
HBEDB_ML_FILES = [
    os.path.join(HBEDB_SOURCE, "BDSinfo.txt"),
    *map(str, HBEDB_ML_TRIALS["path"]),
]
HBEDB_ML_CONTENTS = file_contents(HBEDB_ML_FILES, HBEDB_SOURCE)
HBEDB_ML_UNITS = len(HBEDB_ML_TRIALS.groupby(["subject", "Vision", "Surface"]))
# the population's NMS time constant: the cohort's groups' mean 1/wn, weighted by size
HBEDB_ML_INV_OMEGA_N = sum(
    float(g["n"]) * float(g["gains"]["inv_omega_n"][0])
    for g in MASANI_EXP["groups"].values()
) / sum(float(g["n"]) for g in MASANI_EXP["groups"].values())


scattergather:
    identification_hbedb_ml=int(HBEDB_ML["chunks"]),


check_scatter(
    "identification_hbedb_ml",
    "identification.realdata_ml.chunks",
    HBEDB_ML_UNITS,
    "subject x condition units of the HBEDB selection",
)


HBEDB_ML_OUTPUTS = [
    f"{IDENT_DIR}/tables/hbedb_ml.csv",
    f"{IDENT_DIR}/tables/hbedb_ml_icc.csv",
    f"{IDENT_DIR}/tables/hbedb_ml_vision.csv",
    f"{IDENT_DIR}/tables/hbedb_ml_vision_tests.csv",
    f"{IDENT_DIR}/tables/hbedb_ml_identifiability.csv",
    f"{IDENT_DIR}/tables/hbedb_ml_identifiable.md",
    *expand(f"{IDENT_DIR}/figures/hbedb_ml.{{ext}}", ext=["png", "pdf"]),
]
IDENTIFICATION_OUTPUTS += HBEDB_ML_OUTPUTS


rule identification_realdata_ml_fit:
    input:
        metadata=HBEDB_ML_FILES[0],
        trials=HBEDB_ML_FILES[1:],
    output:
        fits=f"{IDENT_DIR}/tables/chunks/hbedb_ml_{{scatteritem}}.csv",
    log:
        "logs/identification/realdata_ml_fit_{scatteritem}.log",
    benchmark:
        "benchmarks/identification/realdata_ml_fit_{scatteritem}.tsv"
    wildcard_constraints:
        scatteritem=r"\d+-of-\d+",
    conda:
        QUIETSTANCE_ENV
    threads: 1
    params:
        contents=HBEDB_ML_CONTENTS,
        selection=plain(
            {k: HBEDB[k] for k in ("group_column", "groups", "com_estimator")}
        ),
        analysis=plain(
            {k: HBEDB["analysis"][k] for k in ("discard_s", "min_duration_s")}
        ),
        plausibility=plain(HBEDB["plausibility"]),
        ml=plain(
            {
                k: HBEDB_ML[k]
                for k in (
                    "vision",
                    "surface",
                    "subjects",
                    "signals",
                    "readings",
                    "trial_readings",
                    "lowpass",
                    "starts",
                    "inputs",
                    "max_relative_se",
                    "seed",
                )
            }
        ),
        tau=float(config["loop"]["tau"]),
        inv_omega_n=HBEDB_ML_INV_OMEGA_N,
        input_sd=INPUT_SD,
        noise_taus=[float(t) for t in MASANI_EXP["noise_time_constants"]],
    script:
        "../scripts/identification_realdata_ml_fit.py"


rule identification_realdata_ml_summarise:
    input:
        fits=gather.identification_hbedb_ml(
            f"{IDENT_DIR}/tables/chunks/hbedb_ml_{{scatteritem}}.csv"
        ),
    output:
        fits=f"{IDENT_DIR}/tables/hbedb_ml.csv",
        icc=f"{IDENT_DIR}/tables/hbedb_ml_icc.csv",
        vision=f"{IDENT_DIR}/tables/hbedb_ml_vision.csv",
        vision_tests=f"{IDENT_DIR}/tables/hbedb_ml_vision_tests.csv",
        identifiability=f"{IDENT_DIR}/tables/hbedb_ml_identifiability.csv",
        note=f"{IDENT_DIR}/tables/hbedb_ml_identifiable.md",
    log:
        "logs/identification/realdata_ml_summarise.log",
    benchmark:
        "benchmarks/identification/realdata_ml_summarise.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        icc=plain({k: HBEDB_ML[k] for k in ("icc_kind", "alpha")}),
        max_relative_se=float(HBEDB_ML["max_relative_se"]),
    script:
        "../scripts/identification_realdata_ml_summarise.py"


rule identification_realdata_ml_plot:
    input:
        fits=rules.identification_realdata_ml_summarise.output.fits,
    output:
        png=report(
            f"{IDENT_DIR}/figures/hbedb_ml.png",
            caption="../report/identification_hbedb_ml.rst",
            category="Identification (ours)",
            subcategory="Real recordings (HBEDB)",
        ),
        pdf=f"{IDENT_DIR}/figures/hbedb_ml.pdf",
    log:
        "logs/identification/realdata_ml_plot.log",
    benchmark:
        "benchmarks/identification/realdata_ml_plot.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        references=plain(IDENT["references"]),
        dpi=dpi(IDENT),
    script:
        "../scripts/identification_realdata_ml_plot.py"
