# The library objects left out of workflow/configs/all_objects.yaml, surveyed as
# workflow/configs/random_survey.yaml surveys pybullet's: each with its descriptors, 2400
# hypotheses labeled in the simulation (as many as the plate's three edge rings give
# distinct enough pairs for) and results/library_survey/learnability.csv: the held share
# with its Wilson interval, judged for the 6000 hypotheses per object of the default study.
# The library's nine learnable objects are measured on all 6000 by workflow/configs/objects.yaml
# (its learnability.csv); docs/robot.md shows both.
#   snakemake --cores 2 --configfile workflow/configs/library_survey.yaml
seed: 0
results: results/library_survey

objects:
  book: {}
  box: {}
  bucket: {}
  plate: {}

hypotheses:
  count: 2400
labels:
  chunks: 2
recordings: none
simulation:
  ferrari_canny: false          # nothing here reads it
learnability:
  hypotheses: 6000
  survey: true                  # labels only: none of them has 100 held grasps to learn on

study:
  offline: []
onpolicy:
  objects: []
engines:
  objects: []
solver_check:
  models: []
