deck: decks/drum.in
preset: tiny
variables:
  shapes: nonconvex
seed_variable: seed
seed: 1
seeds_measured:
- 1
- 2
- 3
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: 1050a9c9a50e
made: '2026-12-16'
tolerance_rule: 2 x the standard deviation over the seeds measured
quantities:
  final_surface_angle:
    reference: 2.5145235509808472
    tolerance: 9.73314840200229
    scatter: 4.866574201001145
    values:
    - 2.5145235509808472
    - 6.937456404152303
    - 12.23457720112616
  final_com_x:
    reference: 0.005282623858
    tolerance: 0.005161056196888815
    scatter: 0.0025805280984444075
    values:
    - 0.005282623858
    - 0.009096313476
    - 0.01020098065
  final_com_y:
    reference: -0.09190711499
    tolerance: 0.006671139240909038
    scatter: 0.003335569620454519
    values:
    - -0.09190711499
    - -0.08528075125
    - -0.08926217841
