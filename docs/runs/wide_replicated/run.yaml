config: workflow/configs/replicated.yaml workflow/configs/wide_replicated.yaml
commit: 084a67c
command: snakemake --cores 2 --configfile workflow/configs/replicated.yaml workflow/configs/wide_replicated.yaml
wall_s: 3101
cpu_s: 5656
note: 'a fresh clone on the 2-core machine, in three legs: the first (680 s) stopped
  to fix the grid before any selection finished (labels and Grams kept), the second
  (2411 s, at 1cc2470) ran every selection, the third (10 s) the comparison at 084a67c,
  which reads --comparisons as a list; unit tests of about 2 CPU-minutes ran beside
  it'
