config: config.yaml
commit: 084a67c
command: python benchmarks/explain_grasps.py results config.yaml --output explain_grasps.csv
note: on the results of docs/runs/default (084a67c), the benchmark at the same commit
