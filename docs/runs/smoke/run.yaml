config: tests/smoke.yaml
commit: 8791ac0
command: snakemake --cores 2 --configfile tests/smoke.yaml
wall_s: 210
cpu_s: 387
note: a fresh clone on the 2-core machine; a 10-second unit test ran beside it
