# The wider grid taken apart over the 10 replicates of replicated.yaml (replicate 0 the main
# dataset): is "SSKLR beats KLR at the initial labels on a wider grid" soft labels, or a
# smoother kernel, or a larger search? Each arm is a model on a kernel with its own grid,
# chosen by nested selection (each outer fold chosen inside the other folds, over the arm's
# whole grid at every bandwidth multiplier) and judged on the outer folds at the initial
# labels, by the paper's error; the arms are compared paired over replicates, Holm-corrected
# (results/claims_wide_replicated.csv, .md, figures/table_tennis_paddle_wide_replicated.png).
#   snakemake --cores 2 --configfile workflow/configs/replicated.yaml \
#     workflow/configs/wide_replicated.yaml
# The grid is fixed here, before the run, from the axes of config.yaml's wider grid alone
# (none of its choices): the same ranges at coarser steps, sized so that the ten replicates'
# nested selections of both SSKLR forms fit an hour on 2 cores (a nested SSKLR point costs
# about 7 CPU-seconds a replicate): three bandwidth multipliers a factor 4 apart, epsilon
# every third decade (its plateau, the middle, the paper's edge), K at the paper's bottom and
# the wider grid's top, lambda low and at the paper's 1; SSKLR searches 3 x 3 x 2 x 2 = 36
# points. The controls:
#   klr        KLR on the same bandwidths, epsilon every decade (27 points);
#   klr_fine   KLR searching as many points as SSKLR (36): 9 bandwidth multipliers sqrt(2)
#              apart, the intermediate ones included, x 4 epsilons;
#   klr_twohop KLR on the two-hop kernel K K / n, the smoother kernel that spreading labels
#              to the unlabeled grasps amounts to, at the same bandwidths;
#   ssklr_weighted  lambda on the whole unlabeled term (soft labels and log-partition, so
#              lambda -> 0 is KLR), beside ssklr, whose lambda weighs the soft labels only;
#   klr_paper, ssklr_paper  the paper's grid, nested, for reference.
# Only the selections run beside the main study's paper content (no replicate curves, no
# other analyses): the question is the initial labels'.
results: results/wide_replicated

study:
  models: [klr, ssklr]
  replicate_models: []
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
        bandwidth_scale: [0.125, 0.5, 2.0]
        epsilon: [1000.0, 100.0, 10.0, 1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001]
      klr_fine:
        model: klr
        bandwidth_scale: [0.125, 0.18, 0.25, 0.35, 0.5, 0.71, 1.0, 1.41, 2.0]
        epsilon: [1000.0, 10.0, 0.1, 0.001]
      klr_twohop:
        model: klr
        kernel: two_hop
        bandwidth_scale: [0.125, 0.5, 2.0]
        epsilon: [1000.0, 100.0, 10.0, 1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001]
      ssklr:
        model: ssklr
        bandwidth_scale: [0.125, 0.5, 2.0]
        epsilon: [1000.0, 1.0, 0.001]
        n_neighbors: [10, 100]
        unlabeled_weight: [0.03, 1.0]
      ssklr_weighted:
        model: ssklr_weighted
        bandwidth_scale: [0.125, 0.5, 2.0]
        epsilon: [1000.0, 1.0, 0.001]
        n_neighbors: [10, 100]
        unlabeled_weight: [0.03, 1.0]
      klr_paper:
        model: klr
        bandwidth_scale: [1.0]
        epsilon: [0.01, 0.001, 0.0001]
      ssklr_paper:
        model: ssklr
        bandwidth_scale: [1.0]
        epsilon: [0.01, 0.001, 0.0001]
        n_neighbors: [10, 20, 30, 50]
        unlabeled_weight: [1.0]
    comparisons:
      - [ssklr, klr]
      - [ssklr, klr_fine]
      - [ssklr, klr_twohop]
      - [klr_fine, klr]
      - [ssklr_weighted, klr]
      - [ssklr, ssklr_weighted]
      - [ssklr_paper, klr_paper]

engines:
  objects: []

solver_check:
  models: []

labels:
  robust: null
