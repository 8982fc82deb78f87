# The whole study on every library object the simulated hand can learn from, for a cluster or
# a long local run:
#   snakemake --configfile workflow/configs/all_objects.yaml --workflow-profile workflow/profiles/slurm
#   snakemake --configfile workflow/configs/all_objects.yaml --cores 16        # one big machine
# Everything not set here takes the defaults of config.yaml's schema (the paper's protocol).
# The protocol needs 100 held grasps per object among its 6000 hypotheses. Measured on 200
# hypotheses each, the Barrett hand held 14.5% on the hammer, 13.5% on the sphere, 11% on the
# cylinder and 2.5% on the bowl, but 0.5% on the bottle and none on the mug, the book and the
# default box, too few for the balanced labeled set: those four are left out here (the
# dataset stage would stop on them, naming the object).
# Cost, from the default study's stage times: per object about 4 min of labeling, 1 min per
# Gram, 18 min of learning curves and 6 min of model selection (core minutes), plus the
# unlabeled-size curves and the solver check at u = 4000 (about 45 min per Clarabel solve).
# Report and summary then compare the objects side by side (figures/objects.png, one summary
# row per object, kernel, model and strategy).
seed: 0

objects:
  table_tennis_paddle: {}
  watering_can: {}
  hammer: {}
  bowl: {}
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
  offline: [table_tennis_paddle, watering_can, hammer, bowl, cylinder, sphere]
  models: [klr, ssklr, selftraining]
  strategies: [random, uncertainty]
  kernel_comparison: [klr, ssklr]
  unlabeled_sizes: [250, 500, 1000, 2000]
  realizations_per_job: 20

onpolicy:
  objects: [watering_can, hammer]

# the certification the default study cannot afford: SSKLR at u = 4000, on 2 realizations
solver_check:
  unlabeled: 4000
  realizations: 2
