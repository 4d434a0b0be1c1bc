name: sighted
# Comfortable gait speed of adults 20-59: 1.3-1.4 m/s (Bohannon 1997, Age Ageing 26:15); sees
# the way: the reference a device is measured against (PPWS = 100 %).
source: "Bohannon 1997, comfortable gait speed of adults"
preferred_speed: 1.3
speed_sd: 0.12
sighted: true
sight_range: 6.0
reaction_time: 0.25
reaction_sd: 0.05
