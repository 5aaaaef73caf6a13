"""Unit tests of the SEAICE Python tools (python3 -m unittest discover -s tools/tests)."""
