# A stand-in LAMMPS package of another version, for the configure-error test.
