# elephant: a smooth, closed, low-poly organic model whose 30-degree creases are mesh noise; every
# parameter at its default, as `INPUT=any.obj` would run. The QE's amplitude gathers in a few
# regions here: the case for persistence relative to the local amplitude (docs/DESIGN.md).
RENDER_UP ?= y
