# Which of pybullet's random objects (pybullet_data/random_urdfs: Bousmalis et al. 2018;
# pybullet's KukaDiverseObjectEnv, Quillen et al. 2018) the paper's edge hypotheses and the
# simulated Barrett hand can learn on: a seeded sample of 50, each with its descriptors,
# 200 hypotheses labeled in the simulation, and results/random_survey/learnability.csv (and
# figures/learnability.png): the held share with its Wilson interval, judged for the
# cross-object study's 2000 hypotheses per object (workflow/configs/random_objects.yaml
# draws its objects from the learnable ones). Needs the extra: pip install -e '.[objects]'
#   snakemake --cores 2 --configfile workflow/configs/random_survey.yaml
# Every object is pybullet's as shipped: its OBJ's convex pieces, the URDF's scale (0.015),
# mass (0.1 kg) and lateral friction (1.0) (graspstudy.geometry.random_objects).
seed: 0
results: results/random_survey

objects:
  random: {source: pybullet_random, count: 50, seed: 0}

hypotheses:
  count: 200
labels:
  chunks: 1
recordings: none
learnability:
  hypotheses: 2000
  survey: true                # labels only: no datasets of 100 held per object needed

study:
  offline: []
onpolicy:
  objects: []
engines:
  objects: []
solver_check:
  models: []
