config: ""
commit: 3b02b69
command: python benchmarks/thin_walls.py --output .
wall_s: 37
cpu_s: 13
note: the library's mug, cup, bowl and pot and slabs, with the simulator's and the hand's defaults
