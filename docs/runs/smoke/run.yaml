config: tests/smoke.yaml
commit: 00276f8
command: snakemake --cores 2 --configfile tests/smoke.yaml
wall_s: 215
cpu_s: 417
