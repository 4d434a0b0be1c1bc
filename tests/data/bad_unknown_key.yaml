# Test fixture for tests/sim/cli_test.cpp: a misspelt key (lenght) on line 6.
name: bad-unknown-key
world:
  corridor:
    length: 20
    lenght: 25
