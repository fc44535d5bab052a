deck: decks/validation/heap.in
preset: tiny
variables: {}
seed_variable: seed
seed: 1
seeds_measured:
- 1
- 2
- 3
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: f3e278877191
made: '2026-12-16'
reference_rule: the mean over the seeds measured
tolerance_rule: 2 x the standard deviation over the seeds measured
quantities:
  angle_free:
    reference: 16.114224890884874
    tolerance: 2.8006148008310103
    scatter: 1.4003074004155052
    values:
    - 14.779363416534856
    - 17.571889421870615
    - 15.991421834249152
  angle_retarded:
    reference: 51.709643494221574
    tolerance: 13.873623086506976
    scatter: 6.936811543253488
    values:
    - 58.96096842105955
    - 51.030685883800004
    - 45.13727617780517
