# A robot from its first grasp (cold_start): from zero labels on each object's pool (every
# hypothesis but the test set, at its natural success rate), every execution counted: the
# exploration's until a success and a failure are seen, and the paper's search for its
# 10 + 10 (the `balanced` arm). Each arm is a model and a strategy; the measures a robot user
# reads (the held share of the grasp the model would pick, and of its top 10; the successes
# so far; the balanced test error and AUC) against the executions, over 10 seeds (the unit),
# each arm against the paper's start and strategy, Holm-corrected per object
# (results/cold_start*.csv, .md, figures/cold_start_*.png). Given after config.yaml:
#   snakemake --cores 2 --configfile config.yaml workflow/configs/from_scratch.yaml
# Each model's hyperparameters are the study's selection of it (the paper's protocol on the
# object's 200 balanced labeled grasps, selection/MODEL.json): a cold-started robot has no
# folds to choose them on, so they are the best a robot could be handed, stated as such.
# GP-UCB's width beta is swept (1, 4, 16: Srinivas et al.'s beta_t grows like log t, a few
# units at these sizes); density's power is the study's 0.25; the diverse batch (kernel
# k-center among the uncertain) picks 5 grasps at once, executed before the model is fit again.
results: results/from_scratch

study:
  offline: []
  models: [klr, ssklr, gaussian_process]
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
  objects: [table_tennis_paddle, watering_can]
  seeds: 10
  executions: 80
  baseline: klr_balanced_uncertainty   # the paper's start and strategy, its search counted
  at: [20, 40]
  arms:
    klr_random: {model: klr, strategy: random}
    klr_uncertainty: {model: klr, strategy: uncertainty}
    klr_uncertainty_k_center: {model: klr, strategy: uncertainty, exploration: k_center}
    klr_density: {model: klr, strategy: density, beta: 0.25}
    klr_diverse_b5: {model: klr, strategy: diverse, batch: 5}   # 5 picked at once, then a fit
    klr_greedy: {model: klr, strategy: greedy}
    klr_balanced_uncertainty: {model: klr, strategy: uncertainty, start: balanced}
    ssklr_uncertainty: {model: ssklr, strategy: uncertainty}
    gp_uncertainty: {model: gaussian_process, strategy: uncertainty}
    gp_greedy: {model: gaussian_process, strategy: greedy}
    gp_ucb_1: {model: gaussian_process, strategy: ucb, ucb_beta: 1.0}
    gp_ucb_4: {model: gaussian_process, strategy: ucb, ucb_beta: 4.0}
    gp_ucb_16: {model: gaussian_process, strategy: ucb, ucb_beta: 16.0}
    gp_thompson: {model: gaussian_process, strategy: thompson}
