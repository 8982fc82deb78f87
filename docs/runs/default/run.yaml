config: config.yaml
commit: 084a67c
command: make study
wall_s: 1384
cpu_s: 2664
note: 'a fresh clone on the 2-core machine: make study''s workflow run (snakemake
  --cores 2 --configfile config.yaml), its report step not timed; document rendering
  (about 15 CPU-seconds) ran beside it'
