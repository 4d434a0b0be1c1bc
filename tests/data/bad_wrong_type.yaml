# Test fixture for tests/sim/cli_test.cpp: a word where a number is expected, on line 6.
name: bad-wrong-type
world:
  corridor:
    length: 20
    width: wide
