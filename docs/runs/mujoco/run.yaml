config: workflow/configs/mujoco.yaml
commit: 7c034fa
command: snakemake --cores 2 --configfile config.yaml workflow/configs/mujoco.yaml
wall_s: 2040
note: wall time to the minute; its tables are not kept here yet
