# The paper's offline study on every library object the protocol can learn (at least 100
# held of 6000 hypotheses: workflow/configs/all_objects.yaml lists them with their counts),
# each over 3 independent replicates, and the headline comparisons per object and pooled
# across them (results/objects/objects.csv, figures/objects_forest.png):
# The unlabeled set's share in SSKLR's lag, paired: SSKLR's curves again on a nested subset
# of 1000 of each object's 4000 unlabeled grasps (the same labeled sets, folds, selection and
# test set; results/objects/unlabeled_size_paired.csv, the difference per object and pooled).
#   snakemake --cores 2 --configfile workflow/configs/objects.yaml
#   snakemake --configfile workflow/configs/objects.yaml --workflow-profile workflow/profiles/slurm
# The paper's content only: KLR and SSKLR with random and uncertainty sampling on the paper's
# grid, 50 added per curve; none of the analyses beyond it (on-policy test, robust labels,
# second engine, wider grid, ablations). To fit 2 cores in 90 minutes each replicate has 4
# realizations (4 folds x 1 initial set), not the paper's 20, and the trials compute no
# epsilon; 3 independent replicates give more independent evidence than one dataset's 20
# realizations, which share their labels. `python
# benchmarks/cost_model.py --predict workflow/configs/objects.yaml REFERENCE_RUN` predicts
# its cost; docs/speed.md names the run and its time.
seed: 0
results: results/objects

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
  unlabeled_sizes: [1000]        # the paired control of the unlabeled set's size (above)
  soft_label_noise: []
  soft_label_variants: []
  wide_grid: {models: []}

onpolicy:
  objects: []

solver_check:
  models: []

engines:
  objects: []
