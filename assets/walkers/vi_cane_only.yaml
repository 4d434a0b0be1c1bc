name: vi_cane_only
# Long-cane user without a device. Every value below says where it comes from: a source, an
# assumption (free, not fitted yet), or "fitted: on what". Fit set (issue 13): seed 003 Table 4
# and seed 004 Table II; seed 002 Table 7 and seed 000 section 4.6 are held out (never tuned on).
source: "Clark-Carter, Heyes & Howarth 1986; seed 003 section V; seed 000 section 1; Kim & Emerson 2018; Kallie et al. 2007"
# Clark-Carter, Heyes & Howarth (1986): blind pedestrians with a cane ~0.9-1.0 m/s on familiar
# routes (PPWS ~80-85 %). The cap only: in unfamiliar places the speed law (the cane's short
# preview) sets the speed, which is how seed 003's ~0.37 m/s with the cane arises.
preferred_speed: 0.9
speed_sd: 0.1            # assumed (free): spread between individuals
body_radius: 0.22        # shoulder half-width of an adult (biacromial breadth ~0.40-0.44 m)
height: 1.75             # seed 003 section III: "average height of a person as 1.75 m"
cane: true
cane_reach: 1.0          # seed 000 section 1: the cane sweeps ~1 m ahead
cane_height: 0.5         # below the knee (seed 003 section I: the cane finds knee-height obstacles)
cane_detect_center: 0.619  # Kim & Emerson 2018 (JVIB 112:435): obstacles in the centre of the path
cane_detect_side: 0.554    # Kim & Emerson 2018: obstacles slightly off to the side
cane_detect_large: 1.0     # assumed: a wall across the way or a stair edge fills the sweep
reaction_time: 0.4       # assumed (free): simple tactile reaction, seasoned cane user
reaction_sd: 0.1         # assumed (free)
error_scale: 1.0         # not used without a device
scan_time: 2.0           # assumed (free): s exploring with the cane after a contact
sidestep: 0.6            # assumed (free): m of one step round an obstacle
stairs_speed: 0.35       # assumed (free): m/s on known stairs
memory: 2.5              # assumed (free): s a percept guides the walker
# fitted on seed003_table4 + seed004_table2 by etasim calibrate on 2026-12-17 (`calibrate -n 32
# --params comfortable_decel`, loss 36.4 vs 40.8 at the earlier fit's 0.313, after the rollator
# users' stop-and-probe; README, Calibration). Near deliberate pedestrian stops (Goldhammer et
# al. 2014, IEEE ITSC: intended stops over ~3 s from walking speed, 0.4 m/s^2; fast stops in 2-3
# steps, ~1 m/s^2), the profiles' value before any fit.
comfortable_decel: 0.453
# assumed (free): what is known clear of the legs' path without the cane, a foot slid ahead
# (as blindfolded_walker_user). A hand held out in front guards the upper body only
# (upper hand and forearm technique), not where the cane finds things; at 0.5 m it
# outran the two-point touch cane in the speed law (trials/speed_law.h).
unaided_clear: 0.1
# Veering: blind and blindfolded walkers veer alike, from undetected errors of step direction
# (Kallie, Schrater & Legge 2007); untrained blind pedestrians left a 2 m wide, 20 m long lane
# (Guth & LaDuke 1994; Guth's training study): a lateral error of sd ~0.5-1 m over 20 m, i.e.
# veer = sd / sqrt(T - veer_time) = 0.11-0.23 m/sqrt(s) at 0.7 m/s (trials/walker_profile.h).
# assumed: the middle of that range (heading error sd 2.7 deg); checked, not searched, on seed
# 004 Table II's empty hallway (fit set): README, seed 004 Table II.
veer: 0.15
veer_time: 10.0          # s: correlation time of the drift (same fit)
