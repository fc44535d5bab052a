"""Glue between decks and post-processing: LAMMPS runtime set-up, run records, sweeps."""
