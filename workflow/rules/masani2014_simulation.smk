# Masani et al. 2014: the simulation study (Section 2.2, Figs. 4-5, Appendix 2).
# screen -> plan -> simulate (scattered in chunks) -> gather -> measure (RMS per
# simulation) -> summarise (the figures' tables) -> plot.

MASANI_SIM_DIR = "results/masani2014/simulation"


# The grid's simulations are scattered over `run.chunks` jobs by default; on a cluster,
# `--set-scatter masani2014_grid=N` overrides it from the command line (the tables do
# not depend on N).
scattergather:
    masani2014_grid=int(MASANI_SIM["run"]["chunks"]),


check_scatter("masani2014_grid", "masani2014.simulation.run.chunks")


MASANI2014_SIMULATION_OUTPUTS = [
    f"{MASANI_SIM_DIR}/tables/screening_counts.csv",
    f"{MASANI_SIM_DIR}/tables/fig4_correlations.csv",
    f"{MASANI_SIM_DIR}/tables/fig5_order.csv",
    f"{MASANI_SIM_DIR}/tables/sensitivity.csv",
    f"{MASANI_SIM_DIR}/tables/noise_map.csv",
    f"{MASANI_SIM_DIR}/tables/plausibility.csv",
    *expand(
        f"{MASANI_SIM_DIR}/figures/{{fig}}.{{ext}}",
        fig=["fig4", "fig5", "screening", "sway", "sensitivity", "noise_map"],
        ext=["png", "pdf"],
    ),
]


rule masani2014_simulation_screen:
    output:
        screening=f"{MASANI_SIM_DIR}/tables/screening.csv",
        counts=f"{MASANI_SIM_DIR}/tables/screening_counts.csv",
        ranges=f"{MASANI_SIM_DIR}/tables/screening_ranges.csv",
    log:
        "logs/masani2014/simulation/screen.log",
    benchmark:
        "benchmarks/masani2014/simulation/screen.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        pendulums=plain(MASANI_SIM["pendulums"]),
        loop=LOOP.params(),
        grid=plain(MASANI_SIM["grid"]),
        screening=SCREEN.params(),
    script:
        "../scripts/masani2014_simulation_screen.py"


rule masani2014_simulation_plan:
    input:
        screening=rules.masani2014_simulation_screen.output.screening,
    output:
        plan=f"{MASANI_SIM_DIR}/tables/simulation_plan.csv",
    log:
        "logs/masani2014/simulation/plan.log",
    benchmark:
        "benchmarks/masani2014/simulation/plan.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        reading=GAIN_MARGIN_READING,
        time_constants=plain(MASANI_SIM["noise"]["time_constants"]),
        design=MASANI_SIM["noise"]["design"],
    script:
        "../scripts/masani2014_simulation_plan.py"


rule masani2014_simulation_simulate:
    input:
        plan=rules.masani2014_simulation_plan.output.plan,
    output:
        covariances=f"{MASANI_SIM_DIR}/tables/chunks/covariances_{{scatteritem}}.csv",
    log:
        "logs/masani2014/simulation/simulate_{scatteritem}.log",
    benchmark:
        "benchmarks/masani2014/simulation/simulate_{scatteritem}.tsv"
    wildcard_constraints:
        scatteritem=r"\d+-of-\d+",
    conda:
        QUIETSTANCE_ENV
    threads: 1
    params:
        loop=LOOP.params(),
        run=MASANI_RUN.params(),
    script:
        "../scripts/masani2014_simulation_simulate.py"


rule masani2014_simulation_gather:
    input:
        chunks=gather.masani2014_grid(
            f"{MASANI_SIM_DIR}/tables/chunks/covariances_{{scatteritem}}.csv"
        ),
    output:
        covariances=f"{MASANI_SIM_DIR}/tables/simulation_covariances.csv",
    log:
        "logs/masani2014/simulation/gather.log",
    benchmark:
        "benchmarks/masani2014/simulation/gather.tsv"
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/masani2014_simulation_gather.py"


rule masani2014_simulation_simulate_examples:
    input:
        plan=rules.masani2014_simulation_plan.output.plan,
    output:
        series=f"{MASANI_SIM_DIR}/tables/example_series.csv",
    log:
        "logs/masani2014/simulation/simulate_examples.log",
    benchmark:
        "benchmarks/masani2014/simulation/simulate_examples.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        loop=LOOP.params(),
        run=MASANI_RUN.params(),
        examples=plain(MASANI_SIM["examples"]),
    script:
        "../scripts/masani2014_simulation_simulate_examples.py"


rule masani2014_simulation_measure:
    input:
        plan=rules.masani2014_simulation_plan.output.plan,
        covariances=rules.masani2014_simulation_gather.output.covariances,
    output:
        simulations=f"{MASANI_SIM_DIR}/tables/simulations.csv",
        plausibility=f"{MASANI_SIM_DIR}/tables/plausibility.csv",
    log:
        "logs/masani2014/simulation/measure.log",
    benchmark:
        "benchmarks/masani2014/simulation/measure.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        sd=MASANI_NOISE_SD,
        duration=float(MASANI_SIM["run"]["duration"]),
        bound_m=float(MASANI_SIM["plausibility"]["max_excursion_m"]),
    script:
        "../scripts/masani2014_simulation_measure.py"


rule masani2014_simulation_summarise:
    input:
        simulations=rules.masani2014_simulation_measure.output.simulations,
    output:
        fig4=f"{MASANI_SIM_DIR}/tables/fig4_correlations.csv",
        contributions=f"{MASANI_SIM_DIR}/tables/fig5_contributions.csv",
        friedman=f"{MASANI_SIM_DIR}/tables/fig5_friedman.csv",
        wilcoxon=f"{MASANI_SIM_DIR}/tables/fig5_wilcoxon.csv",
        order=f"{MASANI_SIM_DIR}/tables/fig5_order.csv",
        correlations=f"{MASANI_SIM_DIR}/tables/fig5_correlations.csv",
    log:
        "logs/masani2014/simulation/summarise.log",
    benchmark:
        "benchmarks/masani2014/simulation/summarise.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        alpha=float(MASANI_SIM["stats"]["alpha"]),
        exclude=bool(MASANI_SIM["plausibility"]["exclude"]),
    script:
        "../scripts/masani2014_simulation_summarise.py"


rule masani2014_simulation_summarise_noise:
    input:
        covariances=rules.masani2014_simulation_gather.output.covariances,
        cohort=masani_cohort_table,
    output:
        noise_map=f"{MASANI_SIM_DIR}/tables/noise_map.csv",
        marks=f"{MASANI_SIM_DIR}/tables/noise_map_marks.csv",
        sensitivity=f"{MASANI_SIM_DIR}/tables/sensitivity.csv",
        settings=f"{MASANI_SIM_DIR}/tables/sway_settings.csv",
    log:
        "logs/masani2014/simulation/summarise_noise.log",
    benchmark:
        "benchmarks/masani2014/simulation/summarise_noise.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        claims=MAP_CLAIMS,
        sd=MASANI_NOISE_SD,
        scales=[float(s) for s in MASANI_SIM["sensitivity"]["scales"]],
        noise_map=plain(MASANI_SIM["noise_map"]),
        alpha=float(MASANI_SIM["stats"]["alpha"]),
        duration=float(MASANI_SIM["run"]["duration"]),
        bound_m=float(MASANI_SIM["plausibility"]["max_excursion_m"]),
        exclude=bool(MASANI_SIM["plausibility"]["exclude"]),
    script:
        "../scripts/masani2014_simulation_summarise_noise.py"


rule masani2014_simulation_plot_fig4:
    input:
        simulations=rules.masani2014_simulation_measure.output.simulations,
        correlations=rules.masani2014_simulation_summarise.output.fig4,
    output:
        png=report(
            f"{MASANI_SIM_DIR}/figures/fig4.png",
            caption="../report/masani2014_fig4.rst",
            category="Masani et al.",
            subcategory="Simulation (Figs. 4-5, Appendix 2)",
        ),
        pdf=f"{MASANI_SIM_DIR}/figures/fig4.pdf",
    log:
        "logs/masani2014/simulation/plot_fig4.log",
    benchmark:
        "benchmarks/masani2014/simulation/plot_fig4.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        exclude=bool(MASANI_SIM["plausibility"]["exclude"]),
        dpi=dpi(MASANI_SIM),
    script:
        "../scripts/masani2014_simulation_plot_fig4.py"


rule masani2014_simulation_plot_fig5:
    input:
        simulations=rules.masani2014_simulation_measure.output.simulations,
        contributions=rules.masani2014_simulation_summarise.output.contributions,
        friedman=rules.masani2014_simulation_summarise.output.friedman,
        order=rules.masani2014_simulation_summarise.output.order,
        correlations=rules.masani2014_simulation_summarise.output.correlations,
        series=rules.masani2014_simulation_simulate_examples.output.series,
    output:
        png=report(
            f"{MASANI_SIM_DIR}/figures/fig5.png",
            caption="../report/masani2014_fig5.rst",
            category="Masani et al.",
            subcategory="Simulation (Figs. 4-5, Appendix 2)",
        ),
        pdf=f"{MASANI_SIM_DIR}/figures/fig5.pdf",
    log:
        "logs/masani2014/simulation/plot_fig5.log",
    benchmark:
        "benchmarks/masani2014/simulation/plot_fig5.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        sd=MASANI_NOISE_SD,
        exclude=bool(MASANI_SIM["plausibility"]["exclude"]),
        dpi=dpi(MASANI_SIM),
    script:
        "../scripts/masani2014_simulation_plot_fig5.py"


rule masani2014_simulation_plot_screening:
    input:
        screening=rules.masani2014_simulation_screen.output.screening,
    output:
        png=report(
            f"{MASANI_SIM_DIR}/figures/screening.png",
            caption="../report/masani2014_screening.rst",
            category="Masani et al.",
            subcategory="Simulation (Figs. 4-5, Appendix 2)",
        ),
        pdf=f"{MASANI_SIM_DIR}/figures/screening.pdf",
    log:
        "logs/masani2014/simulation/plot_screening.log",
    benchmark:
        "benchmarks/masani2014/simulation/plot_screening.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        reading=GAIN_MARGIN_READING,
        dpi=dpi(MASANI_SIM),
    script:
        "../scripts/masani2014_simulation_plot_screening.py"


rule masani2014_simulation_plot_sway:
    input:
        series=rules.masani2014_simulation_simulate_examples.output.series,
    output:
        png=report(
            f"{MASANI_SIM_DIR}/figures/sway.png",
            caption="../report/masani2014_sway.rst",
            category="Masani et al.",
            subcategory="Simulation (Figs. 4-5, Appendix 2)",
        ),
        pdf=f"{MASANI_SIM_DIR}/figures/sway.pdf",
    log:
        "logs/masani2014/simulation/plot_sway.log",
    benchmark:
        "benchmarks/masani2014/simulation/plot_sway.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        sd=MASANI_NOISE_SD,
        dpi=dpi(MASANI_SIM),
    script:
        "../scripts/masani2014_simulation_plot_sway.py"


rule masani2014_simulation_plot_sensitivity:
    input:
        sensitivity=rules.masani2014_simulation_summarise_noise.output.sensitivity,
    output:
        png=report(
            f"{MASANI_SIM_DIR}/figures/sensitivity.png",
            caption="../report/masani2014_sensitivity.rst",
            category="Masani et al.",
            subcategory="Simulation (Figs. 4-5, Appendix 2)",
        ),
        pdf=f"{MASANI_SIM_DIR}/figures/sensitivity.pdf",
    log:
        "logs/masani2014/simulation/plot_sensitivity.log",
    benchmark:
        "benchmarks/masani2014/simulation/plot_sensitivity.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        dpi=dpi(MASANI_SIM),
    script:
        "../scripts/masani2014_simulation_plot_sensitivity.py"


rule masani2014_simulation_plot_noise_map:
    input:
        noise_map=rules.masani2014_simulation_summarise_noise.output.noise_map,
        marks=rules.masani2014_simulation_summarise_noise.output.marks,
    output:
        png=report(
            f"{MASANI_SIM_DIR}/figures/noise_map.png",
            caption="../report/masani2014_noise_map.rst",
            category="Masani et al.",
            subcategory="Simulation (Figs. 4-5, Appendix 2)",
        ),
        pdf=f"{MASANI_SIM_DIR}/figures/noise_map.pdf",
    log:
        "logs/masani2014/simulation/plot_noise_map.log",
    benchmark:
        "benchmarks/masani2014/simulation/plot_noise_map.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        claims=MAP_CLAIMS,
        bound_m=float(MASANI_SIM["plausibility"]["max_excursion_m"]),
        dpi=dpi(MASANI_SIM),
    script:
        "../scripts/masani2014_simulation_plot_noise_map.py"
