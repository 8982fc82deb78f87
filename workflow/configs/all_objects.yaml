# The whole study on every object of the library, for a cluster or a long local run:
#   snakemake --configfile workflow/configs/all_objects.yaml --workflow-profile workflow/profiles/slurm
#   snakemake --configfile workflow/configs/all_objects.yaml --cores 16        # one big machine
# Everything not set here takes the defaults of config.yaml's schema (the paper's protocol).
# Cost, from the default study's measured stage times: per object about 4 min of labeling,
# 1 min for each Gram, about 30 min of learning curves and 15 min of model selection (core
# minutes), plus the unlabeled-size curves below and the solver check at u = 4000 (about
# 30 min per Clarabel solve). Report and summary then compare the objects side by side
# (figures/objects.png, one summary row per object, model and strategy).
seed: 0

objects:
  table_tennis_paddle: {}
  watering_can: {}
  mug: {}
  bottle: {}
  hammer: {}
  bowl: {}
  book: {}
  box: {}
  cylinder: {}
  sphere: {}

hypotheses:
  count: 6000
labels:
  chunks: 8
recordings: labeled
dataset:
  per_class: 100
  unlabeled: 4000

study:
  offline: [table_tennis_paddle, watering_can, mug, bottle, hammer, bowl, book, box,
            cylinder, sphere]
  models: [klr, ssklr, selftraining]
  strategies: [random, uncertainty]
  kernel_comparison: [klr, ssklr]
  unlabeled_sizes: [250, 500, 1000, 2000]
  chunk: 5

onpolicy:
  objects: [watering_can, mug, hammer]

# the certification the default study cannot afford: SSKLR at u = 4000, on 2 realizations
solver_check:
  unlabeled: 4000
  realizations: 2
