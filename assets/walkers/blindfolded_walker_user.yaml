name: blindfolded_walker_user
# Seed 004 Table II's subjects: sighted people without mobility impairment, eyes blocked,
# pushing a four-wheeled rollator, with a cane ("Walker/Cane") or with the smart walker alone.
# The rollator's frame goes first: whatever it touches is a hit (seed 004 section V counts the
# hallway's walls in the empty hallway). Sources per value as in vi_cane_only.yaml.
source: "seed 004 sections III-V (rollator 70 cm wide, Table II); Kim & Emerson 2018; Kallie et al. 2007; speed cap assumed"
preferred_speed: 0.7     # assumed (free): as blindfolded_sighted
speed_sd: 0.1            # assumed (free)
body_radius: 0.22        # as vi_cane_only
height: 1.75             # seed 003 section III
frame_width: 0.70        # seed 004 section IV-C: "the width of the walker is about 70 cm"
# assumed (free): a standard rollator is ~0.65-0.70 m long and the user stands at its rear.
frame_depth: 0.55
cane: true               # the Walker/Cane arm; the smart-walker arm takes it away (--no-cane)
# assumed (free): the cane held beside the frame must reach past its front to be any use.
cane_reach: 1.1
cane_height: 0.5         # seed 003 section I
cane_detect_center: 0.619  # Kim & Emerson 2018
cane_detect_side: 0.554    # Kim & Emerson 2018
cane_detect_large: 1.0     # assumed
reaction_time: 0.8       # assumed (free): as blindfolded_sighted
reaction_sd: 0.2         # assumed (free)
error_scale: 2.0         # seed 000 section 4.6 (untrained); the factor is assumed
scan_time: 3.0           # assumed (free)
sidestep: 0.6            # assumed (free)
stairs_speed: 0.35       # assumed (free)
memory: 2.5              # assumed (free)
comfortable_decel: 0.453  # fitted on seed003_table4 + seed004_table2 by etasim calibrate -n 32 on 2026-12-17 (see vi_cane_only.yaml)
unaided_clear: 0.1       # assumed (free): the frame goes first; without an aid the user shuffles into what it meets
veer: 0.15               # assumed: middle of Guth & LaDuke 1994's range (see vi_cane_only.yaml)
veer_time: 10.0
# How a rollator user finds the way (trials/walker_profile.h, RollatorOptions). All assumed:
# seed 004 describes the behaviour, not its numbers; nothing here is fitted.
rollator:
  # The smart walker's handles say only "close / mid / far" (seed 004 sections III and V): the
  # user turns the frame in 15 deg steps, alternately either side, until
  # the handles stay still for two of their 0.5 s code periods after the device's latency.
  # Up to 45 deg either way (assumed): past that a rollator turned in place points at a
  # hallway's wall, and the user shuffles the frame sideways instead (below).
  search_step_deg: 15
  search_max_deg: 45
  search_confirm: 1.0
  # No heading within 45 deg clears the handles: turn back to forward and shuffle the frame
  # sideways (rollator users shuffle their walker sideways), 4 cm per step, each step judged as
  # a heading is, out to 1 m or until the frame meets the wall, then the other way. Assumed: the smallest
  # deliberate shuffle of a rollator's wheels; the span is a 1.8 m hallway's free width.
  search_shuffle_step: 0.04
  search_shuffle_span: 1.0
  # Walker/Cane: "stop periodically and observe their surroundings using a white cane"
  # (seed 004 section I). Both hands push while walking; at each stop one hand sweeps the cane
  # for 2 s (two arcs of ~0.5 s, and the hand off the frame and back), ahead to 1.4 m: a
  # 1.3 m cane (sternum height) from a hand 0.9 m high at arm's length 0.5 m ahead of the body
  # axis reaches sqrt(1.3^2 - 0.9^2) + 0.5 = 1.44 m; across the frame and 0.1 m beyond each
  # side (the arc a little wider than what it protects). cane_reach above is then only the
  # dragged tip's contact range while walking.
  cane_probe_time: 2.0
  cane_probe_reach: 1.4
  cane_arc_margin: 0.1
  # The probe stop looks for what is in the probed stretch: two standing arcs (the 2 s above),
  # each felt with the walking cane's centre detection (cane_detect_center): 86 % per stop.
  cane_probe_arcs: 2
