# Every claim of both papers judged against our tables (quietstance.claims).


rule claims:
    input:
        spec=os.path.join(workflow.basedir, CLAIMS_SPEC),
        tables=claims_tables,
    output:
        csv="results/claims.csv",
        md=report(
            "results/claims.md", caption="../report/claims.rst", category="Claims"
        ),
    log:
        "logs/claims.log",
    benchmark:
        "benchmarks/claims.tsv"
    conda:
        QUIETSTANCE_ENV
    script:
        "../scripts/claims.py"
