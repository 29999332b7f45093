# block: genus-3 CAD part, box with bosses and through holes. About 1,500 quads.
QUADS ?= 1500
DENSITY ?= uniform
FEATURE_ANGLE ?= 30
