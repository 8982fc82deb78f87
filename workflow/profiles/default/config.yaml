# Local defaults (snakemake --workflow-profile workflow/profiles/default, or picked up
# automatically). Every rule declares threads, mem_mb and runtime, so a cluster executor
# (e.g. --executor slurm) can schedule the same jobs.
cores: 2
printshellcmds: false
rerun-incomplete: true
keep-going: false
show-failed-logs: true
default-resources:
  mem_mb: 1000
  runtime: 10
