# Lee, Zhang & Hogan: the double inverted pendulum (Tables 1-2, Figs. 4-5).
# identify (one job per LQR case) -> summary tables -> heatmap figures.

LEE_DIP = config["lee2021"]["dip"]
LEE_DIP_DIR = "results/lee2021/dip"
LEE_DIP_CASES = list(LEE_DIP["cases"])
LEE_DIP_FIGURES = {"fig4": LEE_DIP_CASES[0], "fig5": LEE_DIP_CASES[-1]}

LEE2021_DIP_OUTPUTS = [
    f"{LEE_DIP_DIR}/tables/summary.csv",
    f"{LEE_DIP_DIR}/tables/cell_means.csv",
    *expand(
        f"{LEE_DIP_DIR}/figures/{{fig}}.{{ext}}",
        fig=LEE_DIP_FIGURES,
        ext=["png", "pdf"],
    ),
]


rule lee2021_dip_identify:
    output:
        errors=f"{LEE_DIP_DIR}/tables/errors_{{case}}.csv",
        gains=f"{LEE_DIP_DIR}/tables/true_gains_{{case}}.csv",
    log:
        "logs/lee2021/dip/identify_{case}.log",
    benchmark:
        "benchmarks/lee2021/dip/identify_{case}.tsv"
    wildcard_constraints:
        case="|".join(LEE_DIP_CASES),
    conda:
        QUIETSTANCE_ENV
    threads: 1
    params:
        dip=lambda wildcards: lee_dip_params(wildcards.case),
    script:
        "../scripts/lee2021_dip_identify.py"


rule lee2021_dip_summary:
    input:
        errors=expand(f"{LEE_DIP_DIR}/tables/errors_{{case}}.csv", case=LEE_DIP_CASES),
    output:
        summary=f"{LEE_DIP_DIR}/tables/summary.csv",
        cells=f"{LEE_DIP_DIR}/tables/cell_means.csv",
    log:
        "logs/lee2021/dip/summary.log",
    benchmark:
        "benchmarks/lee2021/dip/summary.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        cases=LEE_DIP_CASES,
    script:
        "../scripts/lee2021_dip_summary.py"


rule lee2021_dip_figure:
    input:
        cells=rules.lee2021_dip_summary.output.cells,
    output:
        png=report(
            f"{LEE_DIP_DIR}/figures/{{fig}}.png",
            caption="../report/lee2021_dip.rst",
            category="Lee et al.: double inverted pendulum",
        ),
        pdf=f"{LEE_DIP_DIR}/figures/{{fig}}.pdf",
    log:
        "logs/lee2021/dip/{fig}.log",
    benchmark:
        "benchmarks/lee2021/dip/figure_{fig}.tsv"
    wildcard_constraints:
        fig="fig4|fig5",
    conda:
        QUIETSTANCE_ENV
    params:
        case=lambda wildcards: LEE_DIP_FIGURES[wildcards.fig],
        dpi=int(LEE_DIP["plot"]["dpi"]),
    script:
        "../scripts/lee2021_dip_figure.py"
