"""Readers of LAMMPS and LIGGGHTS dumps and force files, and the atomic output writers."""
