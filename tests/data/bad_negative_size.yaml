# Test fixture for tests/sim/cli_test.cpp: a box with a negative depth, on line 6.
name: bad-negative-size
world:
  corridor: {length: 20}
  obstacles:
    - {kind: box, at: [0.0, 5.0], size: [0.5, -0.4, 0.4]}
