# fandisk: CAD part with sharp creases (paper Fig. 12/13). About 1,000 quads, denser near features.
QUADS ?= 1000
DENSITY ?= uniform
FEATURE_ANGLE ?= 30
