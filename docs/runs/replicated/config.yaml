# The headline comparisons (SSKLR against KLR, uncertainty against random sampling) over
# independent replicates of the offline study on the paddle: each replicate draws its own
# labeled set of 200, unlabeled set of 4000 and test set from the 6000 simulated hypotheses,
# its own folds and initial sets, and selects its own hyperparameters (the paper's protocol).
#   snakemake --cores 2 --configfile workflow/configs/replicated.yaml
# Results: results/replicates.csv, results/figures/table_tennis_paddle_replicates.png and the
# paper's claims judged over the replicates, results/claims_replicates.csv (and .md)
# (22 minutes on 2 cores, labeling included; the replicates run in parallel with more cores).
seed: 0

objects:
  table_tennis_paddle: {}

study:
  offline: [table_tennis_paddle]
  models: [klr, ssklr]
  replicate_models: [klr, ssklr]
  replicates: 10
  nested_selection: []
  kernel_comparison: []
  wide_grid: {models: []}     # the wider grid's verdicts are the default study's

onpolicy:
  objects: []

solver_check:
  realizations: 4
