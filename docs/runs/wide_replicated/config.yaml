seed: 0
objects:
  table_tennis_paddle: {}
study:
  offline:
  - table_tennis_paddle
  models:
  - klr
  - ssklr
  replicate_models: []
  replicates: 10
  nested_selection: []
  kernel_comparison: []
  wide_grid:
    models: []
  random_at_checkpoints: []
  query_strategies: []
  batch_size: 1
  unlabeled_sizes: []
  soft_label_noise: []
  soft_label_variants: []
  wide_replicated:
    arms:
      klr:
        model: klr
        bandwidth_scale:
        - 0.125
        - 0.5
        - 2.0
        epsilon:
        - 1000.0
        - 100.0
        - 10.0
        - 1.0
        - 0.1
        - 0.01
        - 0.001
        - 0.0001
        - 1.0e-05
      klr_fine:
        model: klr
        bandwidth_scale:
        - 0.125
        - 0.18
        - 0.25
        - 0.35
        - 0.5
        - 0.71
        - 1.0
        - 1.41
        - 2.0
        epsilon:
        - 1000.0
        - 10.0
        - 0.1
        - 0.001
      klr_twohop:
        model: klr
        kernel: two_hop
        bandwidth_scale:
        - 0.125
        - 0.5
        - 2.0
        epsilon:
        - 1000.0
        - 100.0
        - 10.0
        - 1.0
        - 0.1
        - 0.01
        - 0.001
        - 0.0001
        - 1.0e-05
      ssklr:
        model: ssklr
        bandwidth_scale:
        - 0.125
        - 0.5
        - 2.0
        epsilon:
        - 1000.0
        - 1.0
        - 0.001
        n_neighbors:
        - 10
        - 100
        unlabeled_weight:
        - 0.03
        - 1.0
      ssklr_weighted:
        model: ssklr_weighted
        bandwidth_scale:
        - 0.125
        - 0.5
        - 2.0
        epsilon:
        - 1000.0
        - 1.0
        - 0.001
        n_neighbors:
        - 10
        - 100
        unlabeled_weight:
        - 0.03
        - 1.0
      klr_paper:
        model: klr
        bandwidth_scale:
        - 1.0
        epsilon:
        - 0.01
        - 0.001
        - 0.0001
      ssklr_paper:
        model: ssklr
        bandwidth_scale:
        - 1.0
        epsilon:
        - 0.01
        - 0.001
        - 0.0001
        n_neighbors:
        - 10
        - 20
        - 30
        - 50
        unlabeled_weight:
        - 1.0
    comparisons:
    - - ssklr
      - klr
    - - ssklr
      - klr_fine
    - - ssklr
      - klr_twohop
    - - klr_fine
      - klr
    - - ssklr_weighted
      - klr
    - - ssklr
      - ssklr_weighted
    - - ssklr_paper
      - klr_paper
onpolicy:
  objects: []
solver_check:
  realizations: 4
  models: []
results: results/wide_replicated
engines:
  objects: []
labels:
  robust: null
