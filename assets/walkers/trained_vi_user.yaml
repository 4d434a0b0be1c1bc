name: trained_vi_user
# A VI user trained on the device (seed 000: 30 min of training; seed 003: ~30 min to >= 95 %
# correct responses, 0.6 m/s with the aid on its course) who also carries a cane, as seeds 002
# and 003 recommend (device + cane). Sources per value as in vi_cane_only.yaml; fit set seed 003
# Table 4 and seed 004 Table II, held out seed 002 Table 7 and seed 000 section 4.6.
source: "seed 003 section V (0.6 m/s, 30 min training), seed 000 section 4.6, seed 002 section 3.9; Kim & Emerson 2018; Kallie et al. 2007"
# The cap: the speed law lets a device with a long preview bring the user near it. assumed
# (free): between seed 003's 0.6 m/s with its aid and Clark-Carter et al.'s 0.9-1.0 m/s.
preferred_speed: 0.8
speed_sd: 0.08           # assumed (free)
body_radius: 0.22        # as vi_cane_only
height: 1.75             # seed 003 section III
cane: true
cane_reach: 1.0          # seed 000 section 1
cane_height: 0.5         # seed 003 section I
cane_detect_center: 0.619  # Kim & Emerson 2018
cane_detect_side: 0.554    # Kim & Emerson 2018
cane_detect_large: 1.0     # assumed
reaction_time: 0.6       # assumed (free): tactile choice reaction time of a code, ~0.6 s
reaction_sd: 0.12        # assumed (free)
error_scale: 1.0         # trained: the perception model's calibration (seed 000 Fig. 24)
scan_time: 1.5           # assumed (free)
sidestep: 0.6            # assumed (free)
stairs_speed: 0.35       # assumed (free)
memory: 2.5              # assumed (free)
comfortable_decel: 0.453  # fitted on seed003_table4 + seed004_table2 by etasim calibrate -n 32 on 2026-12-17 (see vi_cane_only.yaml)
unaided_clear: 0.1       # assumed (free): a foot slid ahead (see vi_cane_only.yaml)
veer: 0.15               # assumed: middle of Guth & LaDuke 1994's range (see vi_cane_only.yaml)
veer_time: 10.0
# Perception under load (trials/perception_load.h). walking_rt: Bao et al. 2019 (PLoS One
# e0219737), a secondary task adds > 130 ms to vibrotactile reaction times, walking without
# sight taken as that task (Pradel et al. 2019, Gait Posture 67:43). The others are assumed,
# not fitted: free parameters for calibration.
perception_load:
  walking_rt: 0.13        # s at the preferred speed (Bao et al. 2019)
  walking_errors: 0.5     # assumed
  processing_time: 0.25   # s per code in the central stage (PRP, Pashler 1994), assumed
  rate_errors: 1.0        # assumed
# Trust in the device (trials/trust_model.h): probability matching (Bliss, Gilson & Deaton
# 1995), slower responses to a less trusted warning (Getty et al. 1995); the start is the
# training's (seed 003 section V: >= 95 % right after ~30 min). Magnitudes assumed, not fitted.
trust:
  initial: 0.95           # assumed (seed 003's training criterion)
  prior_weight: 20        # warnings of experience, assumed
  matching: 1.0           # Bliss et al. 1995
  hesitation: 0.5         # s at trust 0, assumed
