deck: decks/psm.in
preset: tiny
variables:
  t_flow: 1.6
seed_variable: seed
seed: 1
seeds_measured:
- 1
- 2
- 3
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: 1c043d2ba9c3
made: '2026-12-16'
tolerance_rule: 2 x the standard deviation over the seeds measured
quantities:
  peak_left:
    reference: 0.263335
    tolerance: 0.04140175563105185
    scatter: 0.020700877815525924
    values:
    - 0.263335
    - 0.222373
    - 0.248066
  peak_middle:
    reference: 1.1086090826120811
    tolerance: 0.4248216290499659
    scatter: 0.21241081452498295
    values:
    - 1.1086090826120811
    - 0.893646499811027
    - 1.318457869171594
  peak_right:
    reference: 0.0586849
    tolerance: 0.03230421415625728
    scatter: 0.01615210707812864
    values:
    - 0.0586849
    - 0.0902444
    - 0.0804371
  lateral_spread:
    reference: 0.9431376799999998
    tolerance: 0.041791364526429765
    scatter: 0.020895682263214883
    values:
    - 0.9431376799999998
    - 0.9847915099999998
    - 0.9668984399999996
