# Masani et al. 2014: the experimental study (Section 2.1, Figs. 2-3), on a synthetic
# cohort (draw_cohort -> record) or on real recordings (experiment.source: a folder);
# measure -> summarise -> plot run alike on both.

MASANI_EXP_GROUPS = list(MASANI_EXP["groups"])  # two: Fig. 2A compares them in order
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


rule masani2014_experiment_draw_cohort:
    output:
        cohort=f"{MASANI_EXP_DIR}/tables/cohort.csv",
    log:
        "logs/masani2014/experiment/draw_cohort.log",
    benchmark:
        "benchmarks/masani2014/experiment/draw_cohort.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        # in config order (it orders the cohort and Fig. 2A's comparison); each sorted
        groups={name: plain(group) for name, group in MASANI_EXP["groups"].items()},
        body=plain(MASANI_EXP["body"]),
        loop=LOOP.params(),
        screening=SCREEN.params() | {"gain_margin_reading": GAIN_MARGIN_READING},
        seed=int(MASANI_EXP["seed"]),
    script:
        "../scripts/masani2014_experiment_draw_cohort.py"


rule masani2014_experiment_record:
    input:
        cohort=rules.masani2014_experiment_draw_cohort.output.cohort,
    output:
        recordings=directory(f"{MASANI_EXP_DIR}/recordings"),
    log:
        "logs/masani2014/experiment/record.log",
    benchmark:
        "benchmarks/masani2014/experiment/record.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        protocol=plain(MASANI_EXP["protocol"]),
        sensors=plain(MASANI_EXP["sensors"]),
        noise_time_constants=[float(t) for t in MASANI_EXP["noise_time_constants"]],
        loop=LOOP.params(),
        seed=int(MASANI_EXP["seed"]),
    script:
        "../scripts/masani2014_experiment_record.py"


rule masani2014_experiment_measure:
    input:
        recordings=masani_recording_files,
    output:
        trials=f"{MASANI_EXP_DIR}/tables/trial_rms.csv",
        subjects=f"{MASANI_EXP_DIR}/tables/subject_rms.csv",
    log:
        "logs/masani2014/experiment/measure.log",
    benchmark:
        "benchmarks/masani2014/experiment/measure.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        folder=MASANI_RECORDINGS,
        contents=masani_recording_contents(),
        groups=MASANI_EXP_GROUPS,
        fs=float(MASANI_EXP["protocol"]["fs"]),
        analysis=plain(
            {k: MASANI_EXP["analysis"][k] for k in ("discard_s", "min_duration_s")}
        ),
        plausibility=plain(MASANI_EXP["plausibility"]),
        differentiator=DIFFERENTIATOR,
    script:
        "../scripts/masani2014_experiment_measure.py"


rule masani2014_experiment_summarise:
    input:
        subjects=rules.masani2014_experiment_measure.output.subjects,
    output:
        ttests=f"{MASANI_EXP_DIR}/tables/fig2_ttests.csv",
        correlations=f"{MASANI_EXP_DIR}/tables/fig2_correlations.csv",
        regressions=f"{MASANI_EXP_DIR}/tables/fig3_regressions.csv",
    log:
        "logs/masani2014/experiment/summarise.log",
    benchmark:
        "benchmarks/masani2014/experiment/summarise.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        groups=MASANI_EXP_GROUPS,
        min_group_size=int(MASANI_EXP["analysis"]["min_group_size"]),
    script:
        "../scripts/masani2014_experiment_summarise.py"


rule masani2014_experiment_plot_fig2:
    input:
        subjects=rules.masani2014_experiment_measure.output.subjects,
        ttests=rules.masani2014_experiment_summarise.output.ttests,
        correlations=rules.masani2014_experiment_summarise.output.correlations,
    output:
        png=report(
            f"{MASANI_EXP_DIR}/figures/fig2.png",
            caption="../report/masani2014_fig2.rst",
            category="Masani et al.",
            subcategory="Experiment (Figs. 2-3)",
        ),
        pdf=f"{MASANI_EXP_DIR}/figures/fig2.pdf",
    log:
        "logs/masani2014/experiment/plot_fig2.log",
    benchmark:
        "benchmarks/masani2014/experiment/plot_fig2.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        groups=MASANI_EXP_GROUPS,
        dpi=dpi(MASANI_EXP),
    script:
        "../scripts/masani2014_experiment_plot_fig2.py"


rule masani2014_experiment_plot_fig3:
    input:
        subjects=rules.masani2014_experiment_measure.output.subjects,
        regressions=rules.masani2014_experiment_summarise.output.regressions,
    output:
        png=report(
            f"{MASANI_EXP_DIR}/figures/fig3.png",
            caption="../report/masani2014_fig3.rst",
            category="Masani et al.",
            subcategory="Experiment (Figs. 2-3)",
        ),
        pdf=f"{MASANI_EXP_DIR}/figures/fig3.pdf",
    log:
        "logs/masani2014/experiment/plot_fig3.log",
    benchmark:
        "benchmarks/masani2014/experiment/plot_fig3.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        groups=MASANI_EXP_GROUPS,
        dpi=dpi(MASANI_EXP),
    script:
        "../scripts/masani2014_experiment_plot_fig3.py"
