"""The generator of the project's own test objects (a development tool: not installed).

``objects`` defines the eight objects as implicit solids, ``isosurface`` meshes them
(marching tetrahedra, remeshing) and checks the result with the engine's own validation.
Run ``python data/generate_objects.py`` from the repository root.
"""
