name: sighted
# Comfortable gait speed of adults 20-59: 1.3-1.4 m/s (Bohannon 1997, Age Ageing 26:15).
preferred_speed: 1.3
source: "Bohannon 1997, comfortable gait speed of adults"
