config: workflow/configs/parallel_jaw.yaml
commit: bf4c388
command: snakemake --cores 2 --configfile config.yaml workflow/configs/parallel_jaw.yaml
wall_s: 1298
jobs: 52
job_seconds: 2542
note: beside two other studies on the same cores for most of its run, so its wall time is an upper bound; its tables are not kept here yet
