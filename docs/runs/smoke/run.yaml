config: tests/smoke.yaml
commit: b0be356
command: snakemake --cores 2 --configfile tests/smoke.yaml
wall_s: 216
cpu_s: 380
note: a fresh clone on the 2-core machine; renderings of the documents (about 30 CPU-seconds)
  ran beside it
