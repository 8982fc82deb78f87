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
descriptors:
  segment_length: 0.007
  feature_angle_deg: 30.0
  position_noise: 0.0015
  direction_noise_deg: 3.0
  camera_distance: 0.6
  viewpoints:
  - - 0
    - 35
  - - -40
    - 35
  - - 40
    - 35
hypotheses:
  count: 6000
  coplanarity_tolerance_deg: 10.0
  min_distance: 0.01
  max_distance: 0.12
  min_spread_deg: 20.0
hand: {}
simulation:
  finger_friction: 1.0
  noise:
    position_sigma: 0.003
    rotation_sigma: 0.05
    friction_sigma: 0.1
  ferrari_canny: false
labels:
  chunks: 8
  robust: null
recordings: none
dataset:
  per_class: 100
  unlabeled: 4000
study:
  offline: []
  models:
  - klr
  - gaussian_process
  random_at_checkpoints: []
  strategies:
  - random
  - uncertainty
  query_strategies: []
  density_beta: 0.25
  batch_size: 5
  batch_strategies:
  - random
  - uncertainty
  - diverse
  stopping:
    thresholds:
    - 0.99
    - 0.95
    - 0.9
    window: 3
    form: mean
  folds: 4
  train_sets: 5
  initial: 10
  added: 50
  realizations_per_job: 20
  solver: newton
  unlabeled_sizes: []
  soft_label_noise: []
  soft_label_variants: []
  kernel_comparison: []
  nested_selection: []
  replicate_models: []
  wide_grid:
    models: []
onpolicy:
  objects: []
  params:
    initial_per_class: 10
    queries: 15
    disagreements: 10
    seeds: 10
    n_neighbors: 30
    epsilon: 0.001
    challenger: diverse_b5
solver_check:
  unlabeled: 500
  realizations: 4
  models: []
results: results/from_scratch_objects
engines:
  objects: []
cold_start:
  objects:
  - table_tennis_paddle
  - watering_can
  - hammer
  - pot
  - cylinder
  - mug
  - cup
  - bowl
  - bottle
  seeds: 10
  executions: 80
  baseline: klr_balanced_uncertainty
  at:
  - 20
  - 40
  arms:
    klr_random:
      model: klr
      strategy: random
    klr_uncertainty:
      model: klr
      strategy: uncertainty
    klr_uncertainty_k_center:
      model: klr
      strategy: uncertainty
      exploration: k_center
    klr_diverse_b5:
      model: klr
      strategy: diverse
      batch: 5
    klr_greedy:
      model: klr
      strategy: greedy
    klr_balanced_uncertainty:
      model: klr
      strategy: uncertainty
      start: balanced
    gp_ucb_4:
      model: gaussian_process
      strategy: ucb
      ucb_beta: 4.0
    gp_thompson:
      model: gaussian_process
      strategy: thompson
