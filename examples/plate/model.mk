# A coarse CAD export: 272 triangles, a quarter of the area in slivers below 10 degrees, which
# prep-features' --refine auto remeshes (docs/DESIGN.md "Remeshing slivers").
QUADS ?= 600
DENSITY ?= uniform
FEATURE_ANGLE ?= 30
