config: config.yaml workflow/configs/from_scratch.yaml
commit: 347b24d
command: snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch.yaml
wall_s: 939
cpu_s: 1716
