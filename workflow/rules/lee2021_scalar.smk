# Lee, Zhang & Hogan: the scalar system (Figs. 1 and 2).
# simulate + estimate -> per-iteration table -> summary table -> figure.

LEE_SCALAR = config["lee2021"]["scalar"]
LEE_SCALAR_DIR = "results/lee2021/scalar"

LEE2021_SCALAR_OUTPUTS = [
    f"{LEE_SCALAR_DIR}/tables/fig1_error_summary.csv",
    f"{LEE_SCALAR_DIR}/tables/fig2_abs_error_summary.csv",
    f"{LEE_SCALAR_DIR}/figures/fig1.png",
    f"{LEE_SCALAR_DIR}/figures/fig1.pdf",
    f"{LEE_SCALAR_DIR}/figures/fig2.png",
    f"{LEE_SCALAR_DIR}/figures/fig2.pdf",
]


def lee_scalar_common():
    """The keys shared by both scalar experiments, as plain Python values."""
    return {
        "seed": int(LEE_SCALAR["seed"]),
        "a_values": [float(a) for a in LEE_SCALAR["a_values"]],
        "g": float(LEE_SCALAR["g"]),
        "h": float(LEE_SCALAR["h"]),
        "n_samples": int(LEE_SCALAR["n_samples"]),
        "chunk_iterations": int(LEE_SCALAR["chunk_iterations"]),
    }


rule lee2021_scalar_fig1_simulate:
    output:
        estimates=f"{LEE_SCALAR_DIR}/tables/fig1_estimates.csv",
    params:
        common=lee_scalar_common(),
        fig1=LEE_SCALAR["fig1"],
    log:
        "logs/lee2021/scalar/fig1_simulate.log",
    benchmark:
        "benchmarks/lee2021/scalar/fig1_simulate.tsv"
    threads: 1
    resources:
        mem_mb=1500,
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/lee2021_scalar_fig1_simulate.py"


rule lee2021_scalar_fig1_summarise:
    input:
        estimates=rules.lee2021_scalar_fig1_simulate.output.estimates,
    output:
        summary=f"{LEE_SCALAR_DIR}/tables/fig1_error_summary.csv",
    params:
        g=float(LEE_SCALAR["g"]),
        h=float(LEE_SCALAR["h"]),
    log:
        "logs/lee2021/scalar/fig1_summarise.log",
    conda:
        QUIETSTANCE_ENV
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
    params:
        dpi=int(LEE_SCALAR["plot"]["dpi"]),
        clip_quantile=float(LEE_SCALAR["plot"]["fig1_clip_quantile"]),
    log:
        "logs/lee2021/scalar/fig1_plot.log",
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/lee2021_scalar_fig1_plot.py"


rule lee2021_scalar_fig2_simulate:
    output:
        estimates=f"{LEE_SCALAR_DIR}/tables/fig2_estimates.csv",
    params:
        common=lee_scalar_common(),
        fig2=LEE_SCALAR["fig2"],
    log:
        "logs/lee2021/scalar/fig2_simulate.log",
    benchmark:
        "benchmarks/lee2021/scalar/fig2_simulate.tsv"
    threads: 1
    resources:
        mem_mb=1500,
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/lee2021_scalar_fig2_simulate.py"


rule lee2021_scalar_fig2_summarise:
    input:
        estimates=rules.lee2021_scalar_fig2_simulate.output.estimates,
    output:
        summary=f"{LEE_SCALAR_DIR}/tables/fig2_abs_error_summary.csv",
    log:
        "logs/lee2021/scalar/fig2_summarise.log",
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
    params:
        dpi=int(LEE_SCALAR["plot"]["dpi"]),
    log:
        "logs/lee2021/scalar/fig2_plot.log",
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/lee2021_scalar_fig2_plot.py"
