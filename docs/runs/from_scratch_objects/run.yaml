config: config.yaml workflow/configs/from_scratch_objects.yaml
commit: 495bbd6
command: snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch_objects.yaml
wall_s: 1952
cpu_s: 3584
note: 'a fresh clone on the 2-core machine: the run at 432a24a (1898 s; in its first
  two minutes a 70-second report and a 13-second test ran beside it), its report rerun
  at this commit (54 s): the pooling across objects'
