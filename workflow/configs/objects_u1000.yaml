# A control for the comparison across objects: the nine library objects of
# workflow/configs/objects.yaml with the unlabeled set of workflow/configs/random_objects.yaml
# (1000 grasps, not 4000), nothing else changed. Where the library group and pybullet's random
# objects differ at small l, this tells the unlabeled set's share from the objects'. Its
# labels are objects.yaml's (the same objects, hypotheses and seeds): copied into its results
# folder they are reused (snakemake --rerun-triggers mtime), or relabeled in about 70 minutes.
#   snakemake --cores 2 --configfile workflow/configs/objects_u1000.yaml
seed: 0
results: results/objects_u1000

objects:
  table_tennis_paddle: {}
  watering_can: {}
  hammer: {}
  pot: {}
  cylinder: {}
  mug: {}
  cup: {}
  bowl: {}
  bottle: {}

recordings: none
# no Ferrari-Canny epsilon: nothing here reads it, and its 6-D hulls take up to a third of an
# object's labeling (the labels' success and outcome are the same with or without it)
simulation:
  ferrari_canny: false
dataset:
  unlabeled: 1000             # as workflow/configs/random_objects.yaml

study:
  offline: [table_tennis_paddle, watering_can, hammer, pot, cylinder, mug, cup, bowl, bottle]
  models: [klr, ssklr]
  strategies: [random, uncertainty]
  replicates: 3
  replicate_models: [klr, ssklr]
  # 4 folds x 1 initial set: 4 realizations per replicate, 12 per object (the default
  # study's one dataset has 20); the replicate, not the realization, is the unit here
  train_sets: 1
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
