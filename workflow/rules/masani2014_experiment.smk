# Masani et al. 2014: the experimental study (Section 2.1, Figs. 2-3), on a synthetic
# cohort (cohort -> record) or on real recordings (experiment.source: a folder);
# analyse -> stats -> figures run alike on both.

MASANI_EXP = config["masani2014"]["experiment"]
MASANI_EXP_DIR = "results/masani2014/experiment"
MASANI_EXP_GROUPS = list(MASANI_EXP["groups"])  # two: Fig. 2A compares them in order
MASANI_RECORDINGS = (
    f"{MASANI_EXP_DIR}/recordings"
    if MASANI_EXP["source"] == "synthetic"
    else MASANI_EXP["source"]
)

MASANI2014_EXPERIMENT_OUTPUTS = [
    f"{MASANI_EXP_DIR}/tables/fig2_ttests.csv",
    f"{MASANI_EXP_DIR}/tables/fig2_correlations.csv",
    f"{MASANI_EXP_DIR}/tables/fig3_regressions.csv",
    *expand(
        f"{MASANI_EXP_DIR}/figures/{{fig}}.{{ext}}",
        fig=["fig2", "fig3"],
        ext=["png", "pdf"],
    ),
]


rule masani2014_cohort:
    output:
        cohort=f"{MASANI_EXP_DIR}/tables/cohort.csv",
    log:
        "logs/masani2014/experiment/cohort.log",
    benchmark:
        "benchmarks/masani2014/experiment/cohort.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        groups=MASANI_EXP["groups"],
        body=MASANI_EXP["body"],
        loop=masani_controller_params(),
        screening=masani_screen_params()
        | {"gain_margin_reading": MASANI_SIM["screening"]["gain_margin_reading"]},
        seed=int(MASANI_EXP["seed"]),
    script:
        "../scripts/masani2014_cohort.py"


rule masani2014_record:
    input:
        cohort=rules.masani2014_cohort.output.cohort,
    output:
        recordings=directory(f"{MASANI_EXP_DIR}/recordings"),
    log:
        "logs/masani2014/experiment/record.log",
    benchmark:
        "benchmarks/masani2014/experiment/record.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        protocol=MASANI_EXP["protocol"],
        sensors=MASANI_EXP["sensors"],
        noise_time_constants=[float(t) for t in MASANI_EXP["noise_time_constants"]],
        loop=masani_controller_params(),
        seed=int(MASANI_EXP["seed"]),
    script:
        "../scripts/masani2014_record.py"


rule masani2014_analyse:
    input:
        recordings=MASANI_RECORDINGS,
    output:
        trials=f"{MASANI_EXP_DIR}/tables/trial_rms.csv",
        subjects=f"{MASANI_EXP_DIR}/tables/subject_rms.csv",
    log:
        "logs/masani2014/experiment/analyse.log",
    benchmark:
        "benchmarks/masani2014/experiment/analyse.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        groups=MASANI_EXP_GROUPS,
        fs=float(MASANI_EXP["protocol"]["fs"]),
        analysis=MASANI_EXP["analysis"],
        differentiator=dict(DIFFERENTIATOR),
    script:
        "../scripts/masani2014_analyse.py"


rule masani2014_experiment_stats:
    input:
        subjects=rules.masani2014_analyse.output.subjects,
    output:
        ttests=f"{MASANI_EXP_DIR}/tables/fig2_ttests.csv",
        correlations=f"{MASANI_EXP_DIR}/tables/fig2_correlations.csv",
        regressions=f"{MASANI_EXP_DIR}/tables/fig3_regressions.csv",
    log:
        "logs/masani2014/experiment/stats.log",
    benchmark:
        "benchmarks/masani2014/experiment/stats.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        groups=MASANI_EXP_GROUPS,
    script:
        "../scripts/masani2014_experiment_stats.py"


rule masani2014_experiment_figure:
    input:
        subjects=rules.masani2014_analyse.output.subjects,
        ttests=rules.masani2014_experiment_stats.output.ttests,
        correlations=rules.masani2014_experiment_stats.output.correlations,
        regressions=rules.masani2014_experiment_stats.output.regressions,
    output:
        png=report(
            f"{MASANI_EXP_DIR}/figures/{{fig}}.png",
            caption="../report/masani2014_experiment.rst",
            category="Masani et al.: experiment",
        ),
        pdf=f"{MASANI_EXP_DIR}/figures/{{fig}}.pdf",
    log:
        "logs/masani2014/experiment/{fig}.log",
    benchmark:
        "benchmarks/masani2014/experiment/figure_{fig}.tsv"
    wildcard_constraints:
        fig="fig2|fig3",
    conda:
        QUIETSTANCE_ENV
    params:
        groups=MASANI_EXP_GROUPS,
        dpi=int(MASANI_EXP["plot"]["dpi"]),
    script:
        "../scripts/masani2014_experiment_figure.py"
