# bunny: scan with 5 holes and 1113 unreferenced vertices (dropped with a warning). Organic,
# so no sharp features.
QUADS ?= 1500
DENSITY ?= uniform
FEATURE_ANGLE ?= 0
# Scanned in the usual y-up frame.
RENDER_UP ?= y
