"""Judge every claim of the spec against the result tables; write claims.csv and .md."""

from quietstance.claims import evaluate, to_markdown
from quietstance.io import atomic_path, setup_logging, write_table

log = setup_logging(snakemake.log[0])
table = evaluate(snakemake.params.claims, ".")
write_table(table, snakemake.output.csv)
with atomic_path(snakemake.output.md) as tmp:
    tmp.write_text(to_markdown(table) + "\n")
counts = table["verdict"].value_counts().to_dict()
log.info("claims: %s", counts)
