# rockerarm: a mechanical part of mostly smooth blends (genus 1) whose 30-degree creases fade out
# inside the surface: the example that every parameter is left at its default for, as
# `INPUT=any.obj` would run (target quads = input faces / 25, features at 30 degrees).
