# Test fixture for tests/sim/cli_test.cpp: an obstacle mesh (broken.glb, next to this file)
# that is not a readable binary glTF.
name: bad-broken-gltf
world:
  corridor: {length: 20}
  obstacles:
    - {mesh: broken.glb, at: [0.0, 5.0]}
