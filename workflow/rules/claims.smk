# Every claim of both papers judged against our tables (quietstance.claims).


rule claims_judge:
    input:
        tables=claims_tables,
    output:
        csv="results/claims.csv",
        md=report(
            "results/claims.md", caption="../report/claims.rst", category="Claims"
        ),
    log:
        "logs/claims_judge.log",
    benchmark:
        "benchmarks/claims_judge.tsv"
    conda:
        QUIETSTANCE_ENV
    params:
        claims=CLAIMS,
    script:
        "../scripts/claims_judge.py"
