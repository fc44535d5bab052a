deck: decks/bidisperse.in
preset: tiny
variables:
  ratio: 3
  vs: 0.6
seed_variable: seed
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
  mu_global:
    reference: 0.380163167967228
    tolerance: 0.04242922656901777
    scatter: 0.01143101853547649
    values:
    - 0.3752779829698825
    - 0.3788167487060761
    - 0.37648039693083374
    - 0.36649530646195755
    - 0.37433920438745866
    - 0.39344922601985566
    - 0.3750274293658927
    - 0.4014190488958671
  mu_body:
    reference: 0.4574095444541082
    tolerance: 0.11764290919554773
    scatter: 0.031694621474991816
    values:
    - 0.4658221788895429
    - 0.38268408131559584
    - 0.4716512928704052
    - 0.4773458305991507
    - 0.473822117572038
    - 0.4685785170014581
    - 0.44604050068885526
    - 0.4733318366958195
  runaway_count:
    reference: 47.5
    tolerance: 82.23519826290563
    scatter: 22.155296045350937
    values:
    - 56.0
    - 94.0
    - 55.0
    - 51.0
    - 32.0
    - 36.0
    - 28.0
    - 28.0
  gini_small:
    reference: 0.5057093954502073
    tolerance: 0.17321568563061712
    scatter: 0.046666693531592474
    values:
    - 0.4556534702978109
    - 0.5534018437969743
    - 0.4373141980296108
    - 0.5526552871141055
    - 0.49372586414637987
    - 0.5606868993891796
    - 0.4853394924226859
    - 0.5068981084049116
