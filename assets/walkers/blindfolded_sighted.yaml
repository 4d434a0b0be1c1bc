name: blindfolded_sighted
# A sighted person with the eyes covered, given a cane for the test: the subjects of seed 002
# section 3.9 (38 of its 41). No cane or device training (novice perception, twice the errors),
# slow and cautious. Sources per value as in vi_cane_only.yaml. Seed 004's subjects pushed a
# rollator: blindfolded_walker_user.yaml.
source: "seed 002 section 3.9, seed 004 section V; speed cap and reaction assumed; Kim & Emerson 2018; Kallie et al. 2007"
# assumed (free): the cap, sighted 1.3 m/s (Bohannon 1997) cut by about half for walking blind in
# an unfamiliar place; the speed law with the cane sets the speed below it.
preferred_speed: 0.7
speed_sd: 0.1            # assumed (free)
body_radius: 0.22        # as vi_cane_only
height: 1.75             # seed 003 section III
cane: true
cane_reach: 0.9          # assumed (free): an untrained cane hold, a little shorter than seed 000's ~1 m
cane_height: 0.5         # seed 003 section I
cane_detect_center: 0.619  # Kim & Emerson 2018 (experienced users: an upper bound for novices)
cane_detect_side: 0.554    # Kim & Emerson 2018
cane_detect_large: 1.0     # assumed
reaction_time: 0.8       # assumed (free): unpractised
reaction_sd: 0.2         # assumed (free)
error_scale: 2.0         # seed 000 section 4.6 (untrained); the factor is assumed
scan_time: 3.0           # assumed (free): slow, unpractised exploring
sidestep: 0.6            # assumed (free)
stairs_speed: 0.35       # assumed (free)
memory: 2.5              # assumed (free)
comfortable_decel: 0.453  # fitted on seed003_table4 + seed004_table2 by etasim calibrate -n 32 on 2026-12-17 (see vi_cane_only.yaml)
unaided_clear: 0.1       # assumed (free): a foot slid ahead; the hand guards the upper body only (as vi_cane_only.yaml)
# Kallie, Schrater & Legge 2007 (blindfolded veer like blind); size assumed: the middle of
# Guth & LaDuke 1994's range (see vi_cane_only.yaml).
veer: 0.15
veer_time: 10.0
# Untrained (trials/trust_model.h): the same start, held with less experience, so a few false
# alarms cost more trust (assumed, not fitted). Load: the defaults (trials/perception_load.h).
trust:
  initial: 0.95           # assumed
  prior_weight: 5         # assumed: no training with the device
