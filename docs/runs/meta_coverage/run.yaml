config: ""
commit: a5740bd
command: python benchmarks/meta_coverage.py --studies 400 --resamples 499 --output meta_coverage.csv
wall_s: 290.87
note: simulated studies (seeded), no run's results; on one core of the 2-core machine
