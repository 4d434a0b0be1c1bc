name: vi_cane_only
# Long-cane user without a device. Clark-Carter, Heyes & Howarth (1986) measured blind
# pedestrians with a cane at ~0.9-1.0 m/s on familiar routes (PPWS ~ 80-85 %); seed 003 reports
# its aid 63 % faster than the cane alone on its obstacle course (0.6 vs ~0.37 m/s): in
# unfamiliar, cluttered places cane users stop and probe often. The cane sweeps ~1 m ahead at
# floor level and misses what is above the knee (seed 000 section 1).
source: "Clark-Carter, Heyes & Howarth 1986; seed 003 section V; seed 000 section 1"
preferred_speed: 0.9
speed_sd: 0.1
cane: true
cane_reach: 1.0
cane_height: 0.5
reaction_time: 0.4
reaction_sd: 0.1
scan_time: 2.0
