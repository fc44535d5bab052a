"""Checks of the physics and of the runs: the contact-law validation table, scene reference values, deck fingerprints, the two-engine cross-check, and the chute's scalars they read."""
