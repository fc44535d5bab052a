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
git_revision: f05a20796e1a
made: '2026-12-16'
reference_rule: the mean over the seeds measured
tolerance_rule: 2 x the standard deviation over the seeds measured
quantities:
  final_surface_angle:
    reference: 4.625726267447529
    tolerance: 5.224268307278244
    scatter: 2.612134153639122
    values:
    - 1.7920135695720774
    - 6.937456404152303
    - 5.1477088286182076
  final_com_x:
    reference: 0.008112717240666666
    tolerance: 0.005330386761114128
    scatter: 0.002665193380557064
    values:
    - 0.005095516266
    - 0.009096313476
    - 0.01014632198
  final_com_y:
    reference: -0.08884640267666666
    tolerance: 0.006850868345226656
    scatter: 0.003425434172613328
    values:
    - -0.09211186007
    - -0.08528075125
    - -0.08914659671
