config: config.yaml workflow/configs/from_scratch.yaml
commit: 495bbd6
command: snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch.yaml
wall_s: 1076
cpu_s: 1891
note: 'a fresh clone on the 2-core machine, alone: the run at e94847a (1043 s), its
  report rerun at this commit (33 s): the summary''s fitted seeds and the comparisons
  across objects'
