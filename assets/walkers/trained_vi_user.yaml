name: trained_vi_user
# A VI user trained on the device (seed 000: 30 min training; seed 003: 0.6 m/s with the aid).
preferred_speed: 0.8
source: "seed 003 section V (0.6 m/s with the aid), seed 000 section 4.6"
