config: ""
commit: 35d2709
command: graspstudy objects-forest docs/runs/across_objects/figures/objects_forest.png docs/runs/objects/objects.csv docs/runs/random_objects/objects.csv --output docs/runs/across_objects/objects.csv
note: the library's nine learnable objects (docs/runs/objects) and ten of pybullet's random objects (docs/runs/random_objects) pooled again, per group and over all, from their objects.csv and objects_replicates.csv
