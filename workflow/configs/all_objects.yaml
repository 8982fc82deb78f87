# The whole study on every library object the simulated hand can learn from, for a cluster or
# a long local run:
#   snakemake --configfile workflow/configs/all_objects.yaml --workflow-profile workflow/profiles/slurm
#   snakemake --configfile workflow/configs/all_objects.yaml --cores 16        # one big machine
# Everything not set here takes the defaults of config.yaml's schema (the paper's protocol).
# The protocol needs 100 held grasps per object among its 6000 hypotheses: these are the
# library objects that have them (docs/robot.md, "Which objects the hand can learn on", from
# workflow/configs/objects.yaml and workflow/configs/library_survey.yaml). Left out, because
# the paper's hypothesis type cannot grasp them: the book, the box, the bucket, the plate and
# the sphere (no edges). Cost: docs/speed.md gives each stage's cost per object and how to
# predict a config's; the wider grid (study.wide_grid; `wide_grid: {models: []}` skips it)
# and the second engine's labels (`engines: {objects: []}` skips them) are among them.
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
