# Selection by a proper scoring rule: KLR and SSKLR chosen by the paper's protocol on the
# paper's grid, but by the lowest mean validation log loss at the initial step instead of
# the 0-1 error (study.selection_score), which a model at p = 1/2 everywhere can win and a
# proper score does not; their curves run with that choice, and the paper's claims are judged
# on them (claims.csv), the perplexity claims among them, on the paddle of config.yaml, in
# results/log_loss. Each selection file also says what the error and the Brier score would
# choose (choices). Given after config.yaml, whose settings it changes only here:
#   snakemake --cores 2 --configfile config.yaml workflow/configs/log_loss.yaml
# The paper's content only (KLR and SSKLR, random and uncertainty sampling), as the wider
# grid's run has it, so that its claims compare with the default study's row by row.
results: results/log_loss

study:
  offline: [table_tennis_paddle]
  models: [klr, ssklr]
  selection_score: log_loss
  random_at_checkpoints: []
  query_strategies: []
  batch_size: 1
  nested_selection: []
  kernel_comparison: []
  unlabeled_sizes: []
  soft_label_noise: []
  soft_label_variants: []
  wide_grid: {models: []}

onpolicy:
  objects: []

solver_check:
  models: []

engines:
  objects: []

labels:
  robust: null
