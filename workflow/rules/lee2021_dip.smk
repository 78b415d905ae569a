# Lee, Zhang & Hogan: the double inverted pendulum (Tables 1-2, Figs. 4-5).
# identify (one job per LQR case) -> summarise -> plot Fig. 4 and Fig. 5, each of the
# case that config names (lee2021.dip.figures), never by the order of the cases.

LEE_DIP = config["lee2021"]["dip"]
LEE_DIP_DIR = "results/lee2021/dip"
LEE_DIP_CASES = sorted(LEE_DIP["cases"])
LEE_DIP_FIGURES = plain(LEE_DIP["figures"])

LEE2021_DIP_OUTPUTS = [
    f"{LEE_DIP_DIR}/tables/summary.csv",
    f"{LEE_DIP_DIR}/tables/cell_means.csv",
    *expand(
        f"{LEE_DIP_DIR}/figures/{{fig}}.{{ext}}",
        fig=["fig4", "fig5"],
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
        dip=lambda wildcards: DipCaseSettings.from_config(
            LEE_DIP, wildcards.case
        ).params(),
    script:
        "../scripts/lee2021_dip_identify.py"


rule lee2021_dip_summarise:
    input:
        errors=expand(f"{LEE_DIP_DIR}/tables/errors_{{case}}.csv", case=LEE_DIP_CASES),
    output:
        summary=f"{LEE_DIP_DIR}/tables/summary.csv",
        cells=f"{LEE_DIP_DIR}/tables/cell_means.csv",
    log:
        "logs/lee2021/dip/summarise.log",
    benchmark:
        "benchmarks/lee2021/dip/summarise.tsv"
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/lee2021_dip_summarise.py"


rule lee2021_dip_plot_fig4:
    input:
        cells=rules.lee2021_dip_summarise.output.cells,
    output:
        png=report(
            f"{LEE_DIP_DIR}/figures/fig4.png",
            caption="../report/lee2021_dip.rst",
            category="Lee et al.",
            subcategory="Double inverted pendulum (Figs. 4-5)",
        ),
        pdf=f"{LEE_DIP_DIR}/figures/fig4.pdf",
    log:
        "logs/lee2021/dip/plot_fig4.log",
    benchmark:
        "benchmarks/lee2021/dip/plot_fig4.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        case=LEE_DIP_FIGURES["fig4"],
        dpi=dpi(LEE_DIP),
    script:
        "../scripts/lee2021_dip_plot_fig4.py"


rule lee2021_dip_plot_fig5:
    input:
        cells=rules.lee2021_dip_summarise.output.cells,
    output:
        png=report(
            f"{LEE_DIP_DIR}/figures/fig5.png",
            caption="../report/lee2021_dip.rst",
            category="Lee et al.",
            subcategory="Double inverted pendulum (Figs. 4-5)",
        ),
        pdf=f"{LEE_DIP_DIR}/figures/fig5.pdf",
    log:
        "logs/lee2021/dip/plot_fig5.log",
    benchmark:
        "benchmarks/lee2021/dip/plot_fig5.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        case=LEE_DIP_FIGURES["fig5"],
        dpi=dpi(LEE_DIP),
    script:
        "../scripts/lee2021_dip_plot_fig5.py"
