config: config.yaml workflow/configs/log_loss.yaml
commit: 084a67c
command: snakemake --cores 2 --configfile config.yaml workflow/configs/log_loss.yaml
wall_s: 444
cpu_s: 760
note: 'a fresh clone on the 2-core machine; started at 1cc2470, its checkout moved
  to 084a67c while it ran (the changes between them are off its path: the cold start,
  suggest, the wider grid''s comparison command); about 20 CPU-seconds of other work
  ran beside it'
