config: config.yaml
commit: 492567e
command: python benchmarks/explain_grasps.py results config.yaml --output explain_grasps.csv
note: on the results of docs/runs/default (82a7f3d), the benchmark at this commit
