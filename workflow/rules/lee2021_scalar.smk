# Lee, Zhang & Hogan: the scalar system (Figs. 1 and 2).
# simulate (+ estimate) -> summarise (the figure's table) -> plot.

LEE_SCALAR_DIR = "results/lee2021/scalar"

LEE2021_SCALAR_OUTPUTS = [
    f"{LEE_SCALAR_DIR}/tables/fig1_error_summary.csv",
    f"{LEE_SCALAR_DIR}/tables/fig2_abs_error_summary.csv",
    f"{LEE_SCALAR_DIR}/figures/fig1.png",
    f"{LEE_SCALAR_DIR}/figures/fig1.pdf",
    f"{LEE_SCALAR_DIR}/figures/fig2.png",
    f"{LEE_SCALAR_DIR}/figures/fig2.pdf",
]


rule lee2021_scalar_simulate_fig1:
    output:
        estimates=f"{LEE_SCALAR_DIR}/tables/fig1_estimates.csv",
    log:
        "logs/lee2021/scalar/simulate_fig1.log",
    benchmark:
        "benchmarks/lee2021/scalar/simulate_fig1.tsv"
    conda:
        QUIETSTANCE_ENV
    threads: 1
    resources:
        chunk_iterations=int(LEE_SCALAR["chunk_iterations"]),
    params:
        common=LEE_SCALAR_SETTINGS.params(),
        fig1=plain(LEE_SCALAR["fig1"]),
    script:
        "../scripts/lee2021_scalar_simulate_fig1.py"


rule lee2021_scalar_summarise_fig1:
    input:
        estimates=rules.lee2021_scalar_simulate_fig1.output.estimates,
    output:
        summary=f"{LEE_SCALAR_DIR}/tables/fig1_error_summary.csv",
    log:
        "logs/lee2021/scalar/summarise_fig1.log",
    benchmark:
        "benchmarks/lee2021/scalar/summarise_fig1.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        g=float(LEE_SCALAR["g"]),
        h=float(LEE_SCALAR["h"]),
    script:
        "../scripts/lee2021_scalar_summarise_fig1.py"


rule lee2021_scalar_plot_fig1:
    input:
        summary=rules.lee2021_scalar_summarise_fig1.output.summary,
    output:
        png=report(
            f"{LEE_SCALAR_DIR}/figures/fig1.png",
            caption="../report/lee2021_scalar_fig1.rst",
            category="Lee et al.",
            subcategory="Scalar system (Figs. 1-2)",
        ),
        pdf=f"{LEE_SCALAR_DIR}/figures/fig1.pdf",
    log:
        "logs/lee2021/scalar/plot_fig1.log",
    benchmark:
        "benchmarks/lee2021/scalar/plot_fig1.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        dpi=dpi(LEE_SCALAR),
        clip_quantile=float(LEE_SCALAR["plot"]["fig1_clip_quantile"]),
    script:
        "../scripts/lee2021_scalar_plot_fig1.py"


rule lee2021_scalar_simulate_fig2:
    output:
        estimates=f"{LEE_SCALAR_DIR}/tables/fig2_estimates.csv",
    log:
        "logs/lee2021/scalar/simulate_fig2.log",
    benchmark:
        "benchmarks/lee2021/scalar/simulate_fig2.tsv"
    conda:
        QUIETSTANCE_ENV
    threads: 1
    resources:
        chunk_iterations=int(LEE_SCALAR["chunk_iterations"]),
    params:
        common=LEE_SCALAR_SETTINGS.params(),
        fig2=plain(LEE_SCALAR["fig2"]),
    script:
        "../scripts/lee2021_scalar_simulate_fig2.py"


rule lee2021_scalar_summarise_fig2:
    input:
        estimates=rules.lee2021_scalar_simulate_fig2.output.estimates,
    output:
        summary=f"{LEE_SCALAR_DIR}/tables/fig2_abs_error_summary.csv",
    log:
        "logs/lee2021/scalar/summarise_fig2.log",
    benchmark:
        "benchmarks/lee2021/scalar/summarise_fig2.tsv"
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/lee2021_scalar_summarise_fig2.py"


rule lee2021_scalar_plot_fig2:
    input:
        summary=rules.lee2021_scalar_summarise_fig2.output.summary,
    output:
        png=report(
            f"{LEE_SCALAR_DIR}/figures/fig2.png",
            caption="../report/lee2021_scalar_fig2.rst",
            category="Lee et al.",
            subcategory="Scalar system (Figs. 1-2)",
        ),
        pdf=f"{LEE_SCALAR_DIR}/figures/fig2.pdf",
    log:
        "logs/lee2021/scalar/plot_fig2.log",
    benchmark:
        "benchmarks/lee2021/scalar/plot_fig2.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        dpi=dpi(LEE_SCALAR),
    script:
        "../scripts/lee2021_scalar_plot_fig2.py"
