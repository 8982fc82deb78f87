# A pilot of workflow/configs/objects.yaml on its first object, the paddle, with the same
# settings: benchmarks/cost_model.py predicts the whole configuration from its jobs
#   snakemake --cores 2 --configfile benchmarks/objects_pilot.yaml
#   python benchmarks/cost_model.py --predict workflow/configs/objects.yaml . \
#       --reference-config benchmarks/objects_pilot.yaml
seed: 0
results: results/objects_pilot

objects:
  table_tennis_paddle: {}

recordings: none

study:
  offline: [table_tennis_paddle]
  models: [klr, ssklr]
  strategies: [random, uncertainty]
  replicates: 3
  replicate_models: [klr, ssklr]
  # 4 folds x 2 initial sets: 8 realizations per replicate, 24 per object (the default
  # study's one dataset has 20); the replicate, not the realization, is the unit here
  train_sets: 2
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
