config: workflow/configs/random_objects.yaml
commit: e784684
command: snakemake --cores 2 --configfile workflow/configs/random_objects.yaml
wall_s: 2625
jobs: 405
job_seconds: 5191
note: a fresh clone on the 2-core machine beside other work on the same cores; its tables are not kept here yet
