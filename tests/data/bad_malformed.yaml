# Test fixture for tests/sim/cli_test.cpp: not valid YAML (a second ':' in a value) on line 6.
name: bad-malformed
world:
  corridor:
    length: 20
    width: 2.2: 3
