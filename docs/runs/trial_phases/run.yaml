config: config.yaml
commit: 1fe2733
command: taskset -c 0 python benchmarks/trial_phases.py results --config config.yaml
