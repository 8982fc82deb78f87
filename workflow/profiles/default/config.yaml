# Local defaults (snakemake --workflow-profile workflow/profiles/default, or picked up
# automatically). Every rule declares threads, mem_mb and runtime, so a cluster executor
# (e.g. --executor slurm) can schedule the same jobs.
cores: 2
printshellcmds: false
rerun-incomplete: true
keep-going: false
# Snakemake re-runs its scheduler one timespan after every pass that leaves a job waiting for
# a core, and these timers pile up as jobs finish: at its default timespan (100/1s) they
# take CPU time from the jobs all through a run on few cores. A longer one keeps them few;
# the price is that a run may wait up to one timespan after its last job before it exits.
max-jobs-per-timespan: 1000/5s
show-failed-logs: true
default-resources:
  mem_mb: 1000
  runtime: 10
