# Integration tests: run the executables on small meshes (see tests/README.md).
