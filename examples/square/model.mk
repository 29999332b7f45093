# square [-1,1]^2: lambda = -(4 pi)^2 gives the exact QE cos(ku)+cos(kv), 64 quads (QE issue).
LAMBDA ?= -157.91367041742973
DENSITY ?= uniform
