deck: decks/validation/heap.in
preset: tiny
variables: {}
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
git_revision: c4781d1c6ad2
tree_dirty: false
made: '2026-12-24'
reference_rule: the mean over the seeds measured
tolerance_rule: 'the two-sided 99 % prediction bound on one draw: t(n - 1) s sqrt(1
  + 1/n) over the n seeds measured (the test seed not among them)'
quantities:
  angle_free:
    reference: 17.679296676276536
    tolerance: 6.5331733182056215
    scatter: 1.7601269533963546
    values:
    - 16.203944581478552
    - 16.595672423646814
    - 15.064519747764278
    - 16.955383844965446
    - 18.92184869854522
    - 20.274558075221783
    - 18.173732148322046
    - 19.24471389026815
  angle_retarded:
    reference: 51.27040870516981
    tolerance: 20.948568305604116
    scatter: 5.643833082922952
    values:
    - 52.086436483166594
    - 45.66442128172774
    - 40.362238982624746
    - 55.690536086666285
    - 53.10434372958545
    - 56.55815298539863
    - 50.8595734993097
    - 55.83756659287933
