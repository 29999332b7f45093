# beetle: open car body with 11 boundary loops and creases (paper Fig. 10, lambda = -8600).
LAMBDA ?= -8600
DENSITY ?= uniform
FEATURE_ANGLE ?= 30
# The car body lies along z with y up.
RENDER_UP ?= y
