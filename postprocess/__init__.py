"""Post-processing of LAMMPS dump and force files (reader and analyses)."""
