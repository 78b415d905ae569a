# Lee, Zhang & Hogan: the scalar system (Figs. 1 and 2).
# simulate + estimate -> per-iteration table -> summary table -> figure.

LEE_SCALAR_DIR = "results/lee2021/scalar"

LEE2021_SCALAR_OUTPUTS = [
    f"{LEE_SCALAR_DIR}/tables/fig1_error_summary.csv",
    f"{LEE_SCALAR_DIR}/tables/fig2_abs_error_summary.csv",
    f"{LEE_SCALAR_DIR}/figures/fig1.png",
    f"{LEE_SCALAR_DIR}/figures/fig1.pdf",
    f"{LEE_SCALAR_DIR}/figures/fig2.png",
    f"{LEE_SCALAR_DIR}/figures/fig2.pdf",
]


rule lee2021_scalar_fig1_simulate:
    output:
        estimates=f"{LEE_SCALAR_DIR}/tables/fig1_estimates.csv",
    log:
        "logs/lee2021/scalar/fig1_simulate.log",
    benchmark:
        "benchmarks/lee2021/scalar/fig1_simulate.tsv"
    conda:
        QUIETSTANCE_ENV
    threads: 1
    resources:
        chunk_iterations=int(LEE_SCALAR["chunk_iterations"]),
    params:
        common=lee_scalar_common(),
        fig1=LEE_SCALAR["fig1"],
    script:
        "../scripts/lee2021_scalar_fig1_simulate.py"


rule lee2021_scalar_fig1_summarise:
    input:
        estimates=rules.lee2021_scalar_fig1_simulate.output.estimates,
    output:
        summary=f"{LEE_SCALAR_DIR}/tables/fig1_error_summary.csv",
    log:
        "logs/lee2021/scalar/fig1_summarise.log",
    benchmark:
        "benchmarks/lee2021/scalar/fig1_summarise.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        g=float(LEE_SCALAR["g"]),
        h=float(LEE_SCALAR["h"]),
    script:
        "../scripts/lee2021_scalar_fig1_summarise.py"


rule lee2021_scalar_fig1_plot:
    input:
        summary=rules.lee2021_scalar_fig1_summarise.output.summary,
    output:
        png=report(
            f"{LEE_SCALAR_DIR}/figures/fig1.png",
            caption="../report/lee2021_scalar_fig1.rst",
            category="Lee et al.: scalar system",
        ),
        pdf=f"{LEE_SCALAR_DIR}/figures/fig1.pdf",
    log:
        "logs/lee2021/scalar/fig1_plot.log",
    benchmark:
        "benchmarks/lee2021/scalar/fig1_plot.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        dpi=int(LEE_SCALAR["plot"]["dpi"]),
        clip_quantile=float(LEE_SCALAR["plot"]["fig1_clip_quantile"]),
    script:
        "../scripts/lee2021_scalar_fig1_plot.py"


rule lee2021_scalar_fig2_simulate:
    output:
        estimates=f"{LEE_SCALAR_DIR}/tables/fig2_estimates.csv",
    log:
        "logs/lee2021/scalar/fig2_simulate.log",
    benchmark:
        "benchmarks/lee2021/scalar/fig2_simulate.tsv"
    conda:
        QUIETSTANCE_ENV
    threads: 1
    resources:
        chunk_iterations=int(LEE_SCALAR["chunk_iterations"]),
    params:
        common=lee_scalar_common(),
        fig2=LEE_SCALAR["fig2"],
    script:
        "../scripts/lee2021_scalar_fig2_simulate.py"


rule lee2021_scalar_fig2_summarise:
    input:
        estimates=rules.lee2021_scalar_fig2_simulate.output.estimates,
    output:
        summary=f"{LEE_SCALAR_DIR}/tables/fig2_abs_error_summary.csv",
    log:
        "logs/lee2021/scalar/fig2_summarise.log",
    benchmark:
        "benchmarks/lee2021/scalar/fig2_summarise.tsv"
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/lee2021_scalar_fig2_summarise.py"


rule lee2021_scalar_fig2_plot:
    input:
        summary=rules.lee2021_scalar_fig2_summarise.output.summary,
    output:
        png=report(
            f"{LEE_SCALAR_DIR}/figures/fig2.png",
            caption="../report/lee2021_scalar_fig2.rst",
            category="Lee et al.: scalar system",
        ),
        pdf=f"{LEE_SCALAR_DIR}/figures/fig2.pdf",
    log:
        "logs/lee2021/scalar/fig2_plot.log",
    benchmark:
        "benchmarks/lee2021/scalar/fig2_plot.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        dpi=int(LEE_SCALAR["plot"]["dpi"]),
    script:
        "../scripts/lee2021_scalar_fig2_plot.py"
