config: tests/smoke.yaml
commit: 10ccb33
command: snakemake --cores 2 --configfile tests/smoke.yaml
wall_s: 181
cpu_s: 345
