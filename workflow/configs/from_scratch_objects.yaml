# A robot from its first grasp across the nine learnable objects (those of
# workflow/configs/objects.yaml: at least 100 held of 6000 hypotheses), pooled as the
# cross-object summary pools: each arm minus the paper's start per seed (the unit within an
# object), the objects pooled by the random-effects model on the seeds (graspstudy.analysis.
# across_objects.pool), beside the unweighted mean over objects (the object the unit) and the
# permutation test of whether the objects differ (results/from_scratch_objects/
# cold_start_objects.csv, .md, figures/cold_start_objects_*.png; the per-object tables and
# figures as in workflow/configs/from_scratch.yaml). Given after config.yaml:
#   snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch_objects.yaml
# The arms a robot would choose among (from_scratch.yaml's answer on the paddle and the can),
# not all fourteen: random, uncertainty (random and k-center exploration), the diverse batch of
# 5, greedy, the paper's start, GP-UCB at beta 4 and Thompson sampling; SSKLR is left out for its cost (about 45
# CPU-seconds a robot against about 1 for the others: seven minutes an object). Each model's
# hyperparameters are the study's selection of it, as in from_scratch.yaml.
results: results/from_scratch_objects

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
# no Ferrari-Canny epsilon: nothing here reads it (as in objects.yaml)
simulation:
  ferrari_canny: false

study:
  offline: []
  models: [klr, gaussian_process]
  random_at_checkpoints: []
  query_strategies: []
  nested_selection: []
  kernel_comparison: []
  replicate_models: []
  unlabeled_sizes: []
  soft_label_noise: []
  soft_label_variants: []
  wide_grid: {models: []}

onpolicy:
  objects: []

engines:
  objects: []

solver_check:
  models: []

labels:
  robust: null

cold_start:
  objects: [table_tennis_paddle, watering_can, hammer, pot, cylinder, mug, cup, bowl, bottle]
  seeds: 10
  executions: 80
  baseline: klr_balanced_uncertainty   # the paper's start and strategy, its search counted
  at: [20, 40]
  arms:
    klr_random: {model: klr, strategy: random}
    klr_uncertainty: {model: klr, strategy: uncertainty}
    klr_uncertainty_k_center: {model: klr, strategy: uncertainty, exploration: k_center}
    klr_diverse_b5: {model: klr, strategy: diverse, batch: 5}
    klr_greedy: {model: klr, strategy: greedy}
    klr_balanced_uncertainty: {model: klr, strategy: uncertainty, start: balanced}
    gp_ucb_4: {model: gaussian_process, strategy: ucb, ucb_beta: 4.0}
    gp_thompson: {model: gaussian_process, strategy: thompson}
