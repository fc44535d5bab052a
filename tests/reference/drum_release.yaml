deck: decks/drum.in
preset: tiny
variables:
  shapes: nonconvex
  protocol: rotate
  settle: 0.25
  turns: 0.001
  mass_centre_log: 1
seed_variable: nudge
seed: 1
seeds_measured:
- 11
- 12
- 13
- 14
- 15
- 16
- 17
- 18
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: c29190e3b9a4
tree_dirty: false
made: '2026-12-24'
reference_rule: the mean over the seeds measured
tolerance_rule: 'the two-sided 99 % prediction bound on one draw: t(n - 1) s sqrt(1
  + 1/n) over the n seeds measured (the test seed not among them)'
quantities:
  drop:
    reference: 0.0327005603736979
    tolerance: 1.0889956258996138e-06
    scatter: 2.9339043370168796e-07
    values:
    - 0.032700650662797925
    - 0.03270027167958641
    - 0.0327002116177919
    - 0.032700266967916475
    - 0.03270096272355163
    - 0.03270067453419105
    - 0.03270052758491194
    - 0.03270091721883588
  speed:
    reference: 0.12307118465284689
    tolerance: 6.0839271410304826e-05
    scatter: 1.6390938402914637e-05
    values:
    - 0.1230797645673269
    - 0.12308135249028677
    - 0.12308034762715195
    - 0.12307753457343368
    - 0.12304467321521599
    - 0.12307639537788813
    - 0.12308426703047777
    - 0.12304514234099395
  kinetic_energy:
    reference: 0.7512794571705358
    tolerance: 0.0008512925372833321
    scatter: 0.00022934994483034846
    values:
    - 0.7512130107742361
    - 0.751503879826525
    - 0.7515298039295528
    - 0.7515408868487734
    - 0.750985624986447
    - 0.7511617670613508
    - 0.7513066755334641
    - 0.750994008403937
