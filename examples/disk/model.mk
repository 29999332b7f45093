# disk: the unit disk (scripts/make_disk.py); the paper's rotationally symmetric case for
# vibration enhancement (sec. 3.4): without its seam (SEAMS=0) the QE vibrates mostly radially.
# By default prep-features adds a seam across it (docs/DESIGN.md "Round disks").
LAMBDA ?= -600
DENSITY ?= uniform
