name: trained_vi_user
# A VI user trained on the device (seed 000: 30 min of training; seed 003: ~30 min to >= 95 %
# correct responses, 0.6 m/s with the aid on its course) who also carries a cane, as seeds 002
# and 003 recommend (device + cane). Tactile choice reaction time ~0.6 s.
source: "seed 003 section V (0.6 m/s, 30 min training), seed 000 section 4.6, seed 002 section 3.9"
preferred_speed: 0.8
speed_sd: 0.08
cane: true
reaction_time: 0.6
reaction_sd: 0.12
error_scale: 1.0
