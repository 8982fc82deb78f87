# The headline across objects no one here made: 10 of pybullet's random objects, drawn (seed
# 0) from those the survey found learnable (workflow/configs/random_survey.yaml, run first:
# its results/random_survey/learnability.csv), each with the paper's four curves over 3
# independent replicates, and the comparisons per object and pooled by random effects
# (results/random_objects/objects.csv, figures/objects_forest.png). Needs the extra:
# pip install -e '.[objects]'
#   snakemake --cores 2 --configfile workflow/configs/random_objects.yaml
# At a smaller scale than the library objects' (workflow/configs/objects.yaml), to fit 2
# cores: 2000 hypotheses per object (not 6000), 1000 unlabeled grasps (not 4000) and 8
# realizations per replicate (not 20); the balanced labeled set of 200, the 4 folds, the
# initial sets of 10, 50 added and the paper's grid are the protocol's. `graspstudy objects-forest` draws both runs' objects in one forest plot.
seed: 0
results: results/random_objects

objects:
  random:
    source: pybullet_random
    count: 10
    seed: 0
    learnable_in: results/random_survey/learnability.csv

hypotheses:
  count: 2000
dataset:
  per_class: 100
  unlabeled: 1000
recordings: none

study:
  offline: [random]
  models: [klr, ssklr]
  strategies: [random, uncertainty]
  replicates: 3
  replicate_models: [klr, ssklr]
  train_sets: 2               # 8 realizations per replicate (objects.yaml has 4)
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
