# The study on a SLURM cluster, through snakemake-executor-plugin-slurm:
#   snakemake --workflow-profile workflow/profiles/slurm
# Each rule's threads, mem_mb and runtime (declared in workflow/rules) become its job's
# --cpus-per-task, --mem and --time. Account and partition are the cluster's, never the
# project's: pass them on the command line
#   --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION
# or let sbatch take them from SBATCH_ACCOUNT / SBATCH_PARTITION (or the cluster's default
# partition). The working directory must be on a filesystem every node shares.
executor: slurm
jobs: 100                 # jobs queued at once
latency-wait: 60          # s to wait for outputs to appear on the shared filesystem
rerun-incomplete: true
keep-going: false
show-failed-logs: true
printshellcmds: false
default-resources:
  mem_mb: 1000
  runtime: 10             # min
