config: workflow/configs/library_survey.yaml
commit: a5740bd
command: snakemake --cores 2 --configfile workflow/configs/library_survey.yaml
wall_s: 175
cpu_s: 310
note: a fresh clone on the 2-core machine; three jobs of a few seconds ran beside
  it
