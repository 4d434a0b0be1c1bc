# Test fixture for tests/sim/cli_test.cpp: an obstacle mesh that does not exist, on line 6.
name: bad-missing-mesh
world:
  corridor: {length: 20}
  obstacles:
    - {mesh: models/does_not_exist.glb, at: [0.0, 5.0]}
