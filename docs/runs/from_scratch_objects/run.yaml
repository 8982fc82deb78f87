config: config.yaml workflow/configs/from_scratch_objects.yaml
commit: 347b24d
command: snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch_objects.yaml
wall_s: 1777
cpu_s: 3373
