# A small configuration that runs every stage of the workflow (docs/speed.md names its runs
# and their times on 2 cores):
#   snakemake --cores 2 --configfile tests/smoke.yaml
seed: 0
objects:
  table_tennis_paddle: {}
  watering_can: {}
hypotheses:
  count: 600
labels:
  chunks: 2
  robust: {trials: 3, test_subset: 10}   # the 24 labeled and 10 test grasps, three times each
simulation:
  noise: {position_sigma: 0.005, rotation_sigma: 0.05, friction_sigma: 0.1}
dataset:
  per_class: 12
  unlabeled: 300
study:
  offline: [table_tennis_paddle]
  models: [klr, ssklr, selftraining, ssklr_consistent, klr_sum, ssklr_sum, labelspreading,
           labelspreading_knn, gaussian_process]
  folds: 3
  train_sets: 2
  initial: 4
  added: 4
  realizations_per_job: 6        # one curve job per curve
  random_at_checkpoints: [ssklr_consistent]
  query_strategies: [density]
  batch_size: 2                  # two rounds of two
  batch_strategies: [diverse]    # the on-policy challenger's (random and top-b: unit tests)
  stopping: {thresholds: [0.9], window: 1}
  unlabeled_sizes: [100]        # beside the 300 of the main curves
  soft_label_noise: [0, 30]
  soft_label_variants: [success_flips]
  wide_grid:                     # a grid past the paper's, at two bandwidths
    models: [klr, ssklr]
    bandwidth_scale: [1.0, 2.0]
    klr: {epsilon: [10.0, 0.1, 0.001]}
    ssklr: {epsilon: [10.0, 0.1], n_neighbors: [1, 10], unlabeled_weight: [0.3, 1.0]}
  replicates: 2                  # the main study and one more (klr and ssklr)
  across_objects: [table_tennis_paddle, watering_can]   # the cross-object summary
onpolicy:                        # on the offline object: the SLURM test's second run needs no other
  objects: [table_tennis_paddle]
  params: {initial_per_class: 3, queries: 4, disagreements: 4, seeds: 2, challenger: diverse_b2}
engines:                         # both objects (the default: the offline and on-policy ones)
  objects: [table_tennis_paddle, watering_can]
solver_check:
  unlabeled: 100
  realizations: -1
cold_start:                      # robots from their first grasp, two seeds of a few arms
  objects: [table_tennis_paddle]
  seeds: 2
  executions: 12
  baseline: klr_random
  at: [6]
  arms:
    klr_random: {model: klr, strategy: random}
    klr_greedy: {model: klr, strategy: greedy, exploration: k_center}
    gp_ucb: {model: gaussian_process, strategy: ucb, ucb_beta: 4.0}
