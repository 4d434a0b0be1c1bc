name: sighted
# Comfortable gait speed of adults 20-59: 1.3-1.4 m/s (Bohannon 1997, Age Ageing 26:15); sees
# the way: the reference a device is measured against (PPWS = 100 %). No veering: sight keeps
# the line. Sources per value as in vi_cane_only.yaml.
source: "Bohannon 1997, comfortable gait speed of adults"
preferred_speed: 1.3     # Bohannon 1997
speed_sd: 0.12           # Bohannon 1997 (sd of comfortable speed, rounded)
body_radius: 0.22        # as vi_cane_only
height: 1.75             # seed 003 section III
sighted: true
sight_range: 6.0         # assumed (free): the range a walker attends to in a corridor
reaction_time: 0.25      # assumed (free): simple visual reaction
reaction_sd: 0.05        # assumed (free)
comfortable_decel: 0.453  # fitted on seed003_table4 + seed004_table2 by etasim calibrate -n 32 on 2026-12-17 (see vi_cane_only.yaml); never binding at 6 m of sight
veer: 0.0                # sight keeps the line
