# The whole study on every library object the simulated hand can learn from, for a cluster or
# a long local run:
#   snakemake --configfile workflow/configs/all_objects.yaml --workflow-profile workflow/profiles/slurm
#   snakemake --configfile workflow/configs/all_objects.yaml --cores 16        # one big machine
# Everything not set here takes the defaults of config.yaml's schema (the paper's protocol).
# The protocol needs 100 held grasps per object among its 6000 hypotheses. Measured on all
# 6000 (README, "Which objects the hand can learn on"): hammer 757, pot 722, cylinder 541,
# mug 370, cup 227, bowl 178, bottle 123 held, and the paddle and the watering can of the
# default study. Left out, because the paper's hypothesis type cannot grasp them: the book
# (48 held: a 3 cm slab held at an edge of its 24 x 17 cm faces), the 6 cm box (0), the
# bucket (1: a rim grasp holds it 5.5 cm below the rim, the hypotheses sit at the rim), the
# plate (2 of the 2400 hypotheses its three edge rings give: it is held from the side, in its
# plane, while co-planar pairs on its rims approach it from above) and the sphere (no edges:
# its contours give 1900 co-planar pairs, fewer than the 3000 needed).
# Cost, from the default study's stage times: per object about 4 min of labeling, 1 min per
# Gram, 18 min of learning curves and 6 min of model selection (core minutes), plus the
# unlabeled-size curves, the solver check at u = 4000 (about 45 min per Clarabel solve) and
# the wider grid (study.wide_grid: about 20 core minutes per object, 1200 job-seconds on the
# paddle in the default study at aafbcf4; `wide_grid: {models: []}` skips it) and the second
# engine's labels of each object's 200 labeled and 1000 test grasps (engines: MuJoCo, about
# 2 core minutes per object; `engines: {objects: []}` skips them).
# Report and summary then compare the objects side by side (figures/objects.png, one summary
# row per object, kernel, model and strategy).
seed: 0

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

hypotheses:
  count: 6000
labels:
  chunks: 8
recordings: labeled
dataset:
  per_class: 100
  unlabeled: 4000

study:
  offline: [table_tennis_paddle, watering_can, hammer, pot, cylinder, mug, cup, bowl, bottle]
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
