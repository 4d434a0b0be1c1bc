name: novice_vi_user
# First use of the device: slower, slower to react, twice the misreadings of a trained user
# (seed 000 section 4.6: users who did not follow the training read codes worse). Sources per
# value as in vi_cane_only.yaml.
source: "seed 003 section V, seed 000 section 4.6; Kim & Emerson 2018; Kallie et al. 2007"
preferred_speed: 0.6     # assumed (free): seed 003's 0.6 m/s with its aid, before training
speed_sd: 0.08           # assumed (free)
body_radius: 0.22        # as vi_cane_only
height: 1.75             # seed 003 section III
cane: true
cane_reach: 1.0          # seed 000 section 1
cane_height: 0.5         # seed 003 section I
cane_detect_center: 0.619  # Kim & Emerson 2018
cane_detect_side: 0.554    # Kim & Emerson 2018
cane_detect_large: 1.0     # assumed
reaction_time: 0.9       # assumed (free): a code not yet learnt
reaction_sd: 0.2         # assumed (free)
error_scale: 2.0         # seed 000 section 4.6 (untrained users misread more); the factor is assumed
scan_time: 2.5           # assumed (free)
sidestep: 0.6            # assumed (free)
stairs_speed: 0.35       # assumed (free)
memory: 2.5              # assumed (free)
comfortable_decel: 0.453  # fitted on seed003_table4 + seed004_table2 by etasim calibrate -n 32 on 2026-12-17 (see vi_cane_only.yaml)
unaided_clear: 0.1       # assumed (free): a foot slid ahead (see vi_cane_only.yaml)
veer: 0.15               # assumed: middle of Guth & LaDuke 1994's range (see vi_cane_only.yaml)
veer_time: 10.0
# Untrained (trials/trust_model.h): the same start, held with less experience, so a few false
# alarms cost more trust (assumed, not fitted). Load: the defaults (trials/perception_load.h).
trust:
  initial: 0.95           # assumed
  prior_weight: 5         # assumed: no training with the device
