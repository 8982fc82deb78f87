config: config.yaml workflow/configs/from_scratch.yaml
commit: 49b417d
command: snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch.yaml
wall_s: 1075
cpu_s: 1889
note: 'a fresh clone on the 2-core machine, alone: the run at e94847a (1043 s), its
  report rerun at this commit (32 s), whose intervals for a share of seeds are Wilson''s'
