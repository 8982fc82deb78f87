config: config.yaml workflow/configs/from_scratch_objects.yaml
commit: e71380e
command: snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch_objects.yaml
wall_s: 2307
cpu_s: 4159
note: 'a fresh clone on the 2-core machine, in three legs (their sum, an upper bound):
  the run at 432a24a (1898 s; in its first two minutes a 70-second report and a 13-second
  test ran beside it), its report at 495bbd6 (54 s), its cold start and report again
  at this commit with the diverse batch''s arm (355 s; every other arm''s rows byte-identical)'
