"""Glue between decks and post-processing, by role.

* ``engines``: the LAMMPS runtime set-up, running decks and LIGGGHTS, run records;
* ``sweeps``: sweep specs and their runner;
* ``checks``: validation, scene references, fingerprints, the cross-check;
* ``geometry``: the meshes and particle sets that decks read;
* ``reports``: the studies' reports;
* ``publish``: the scorecard and the generated tables;
* ``demo``: the main job (``make demo``).
"""
