# Local defaults (snakemake --workflow-profile workflow/profiles/default, or picked up
# automatically). Every rule declares threads, mem_mb and runtime, so a cluster executor
# (e.g. --executor slurm) can schedule the same jobs.
cores: 2
# which ready jobs run next: the greedy heuristic rather than an ILP solved by a CBC
# subprocess at each round; the order of the jobs moves no result
scheduler: greedy
printshellcmds: false
rerun-incomplete: true
keep-going: false
show-failed-logs: true
default-resources:
  mem_mb: 1000
  runtime: 10
