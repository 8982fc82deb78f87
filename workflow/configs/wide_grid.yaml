# The wider grid: KLR and SSKLR chosen again by the paper's protocol on a grid past both of
# the paper's edges (epsilon 1e-5 .. 1e3, SSKLR's 1e-3 .. 1e3; K 1 .. 100; lambda, the weight
# of the soft-labeled term, 0.03 .. 3), at 0.125 to 2 times both bandwidths (a Gram per
# multiplier); their curves run with that choice, and every claim is judged under both grids
# (summary_wide.csv, claims.csv), on the paddle of config.yaml, in results/wide_grid. Given
# after config.yaml, whose settings it changes only here:
#   snakemake --cores 2 --configfile config.yaml workflow/configs/wide_grid.yaml
# The paper's content only beside it (KLR and SSKLR, random and uncertainty sampling, the
# paper's grid), so that both grids' claims stand on the same curves.
results: results/wide_grid

study:
  offline: [table_tennis_paddle]
  models: [klr, ssklr]
  random_at_checkpoints: []
  query_strategies: []
  batch_size: 1
  nested_selection: []
  kernel_comparison: []
  unlabeled_sizes: []
  soft_label_noise: []
  soft_label_variants: []
  wide_grid:
    models: [klr, ssklr]
    bandwidth_scale: [0.125, 0.25, 0.5, 1.0, 2.0]
    klr: {epsilon: [1000.0, 100.0, 10.0, 1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001]}
    ssklr:
      epsilon: [1000.0, 100.0, 10.0, 1.0, 0.1, 0.01, 0.001]
      n_neighbors: [1, 3, 10, 30, 50, 100]
      unlabeled_weight: [0.03, 0.1, 0.3, 1.0, 3.0]

onpolicy:
  objects: []

solver_check:
  models: []

engines:
  objects: []

labels:
  robust: null
