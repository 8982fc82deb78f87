config: workflow/configs/objects.yaml
commit: 6755c58
command: snakemake --cores 2 --configfile workflow/configs/objects.yaml
wall_s: 4890
jobs: 364
job_seconds: 9755
note: a fresh clone on the 2-core machine, alone; its tables are not kept here yet
