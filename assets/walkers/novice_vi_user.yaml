name: novice_vi_user
# First use of the device: slower and more cautious (seed 000 section 4.6 notes users who did
# not follow the training walked at irregular speeds).
preferred_speed: 0.6
source: "seed 003 section V, seed 000 section 4.6"
