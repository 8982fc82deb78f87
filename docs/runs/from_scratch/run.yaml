config: config.yaml workflow/configs/from_scratch.yaml
commit: 113ebe5
command: snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch.yaml
wall_s: 1075
cpu_s: 1889
note: 'a fresh clone on the 2-core machine, alone: the run at e94847a (1043 s), its
  report rerun at this commit (32 s): Wilson''s interval for a share of seeds, the
  paired test of the study''s own helper'
