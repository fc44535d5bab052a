deck: decks/bidisperse.in
preset: tiny
variables:
  ratio: 3
  vs: 0.6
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
  mu_global:
    reference: 0.37545310168120216
    tolerance: 0.004994146923355311
    scatter: 0.0024970734616776556
    values:
    - 0.3756258184473523
    - 0.37785933282751866
    - 0.3728741537687354
  mu_body:
    reference: 0.4522531949433268
    tolerance: 0.02386268903937343
    scatter: 0.011931344519686716
    values:
    - 0.43915276776613665
    - 0.4624967928713607
    - 0.4551100241924829
  runaway_count:
    reference: 26.666666666666668
    tolerance: 20.526405757787536
    scatter: 10.263202878893768
    values:
    - 24.0
    - 38.0
    - 18.0
  gini_small:
    reference: 0.5356913855645278
    tolerance: 0.17194965187347888
    scatter: 0.08597482593673944
    values:
    - 0.5991304214455555
    - 0.5701027018824513
    - 0.43784103336557667
