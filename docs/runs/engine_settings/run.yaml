config: config.yaml
commit: b297ea6
command: python benchmarks/engine_settings.py results --output .
wall_s: 683
cpu_s: 453
note: on the results of docs/runs/default (82a7f3d), the benchmark at this commit, on one core beside a study; its seconds column is wall time per setting
