config: config.yaml workflow/configs/from_scratch.yaml
commit: e71380e
command: snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch.yaml
wall_s: 1616
cpu_s: 2919
note: 'a fresh clone on the 2-core machine, alone, in two legs (their sum, an upper
  bound): the run at e94847a (1043 s), its cold start and report again at this commit
  with the diverse batch''s arm (573 s; every other arm''s rows byte-identical)'
