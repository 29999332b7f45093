# disk: the unit disk (scripts/make_disk.py); the paper's rotationally symmetric case for
# vibration enhancement (sec. 3.4): the QE vibrates mostly radially.
LAMBDA ?= -600
DENSITY ?= uniform
