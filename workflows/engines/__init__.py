"""Running decks and engines: the LAMMPS runtime set-up, the deck runner, run records, the LIGGGHTS runner."""
