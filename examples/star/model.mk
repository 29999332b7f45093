# star: planar five-pointed star with concave corners (paper's inset, lambda = -1200).
LAMBDA ?= -1200
DENSITY ?= uniform
