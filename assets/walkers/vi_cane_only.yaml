name: vi_cane_only
# Long-cane users in unfamiliar indoor routes walk well below sighted speed; seed 003 measured
# 0.6 m/s with its aid and reports a 63% improvement over the cane alone (~0.37 m/s) on its
# obstacle course; on clear routes cane users reach ~0.9 m/s (Clark-Carter et al. 1986).
preferred_speed: 0.9
source: "Clark-Carter, Heyes & Howarth 1986; seed 003 section V"
