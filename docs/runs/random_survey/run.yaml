config: workflow/configs/random_survey.yaml
commit: 01a8a45
command: snakemake --cores 2 --configfile workflow/configs/random_survey.yaml
wall_s: 1157
cpu_s: 1520
note: a fresh clone on the 2-core machine, beside two benchmarks (about 10 CPU-minutes),
  so its wall time is an upper bound
