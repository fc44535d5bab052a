deck: decks/validation/heap.in
preset: tiny
variables:
  settle_time: 0.03
  mass_centre_log: 1
  start_in: tests/reference/starts/heap_release.data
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
start_sha256: 02cd8478c4853ad72bac76debe008cdddb9a92d0cb03cd63a6c03cc673defbd5
start_seed: 1
quantities:
  drop:
    reference: 0.005315871225911884
    tolerance: 1.5651980663780387e-06
    scatter: 4.216859357394955e-07
    values:
    - 0.0053160994103114145
    - 0.005314922801500158
    - 0.005316074608425356
    - 0.005315636787602475
    - 0.00531625961177018
    - 0.005316004283784155
    - 0.005316016700969255
    - 0.0053159556029320765
  speed:
    reference: 0.24828429085473586
    tolerance: 0.0009734702353728759
    scatter: 0.0002622663009466121
    values:
    - 0.24839476730433924
    - 0.24774190510539668
    - 0.24834970161143177
    - 0.24802734155642056
    - 0.2485111437333628
    - 0.2484200637624445
    - 0.24843574765479995
    - 0.24839365610969116
  kinetic_energy:
    reference: 0.010810069472914102
    tolerance: 3.878500354068539e-06
    scatter: 1.0449214615093548e-06
    values:
    - 0.010809820097895882
    - 0.010812498852968203
    - 0.010809317556959916
    - 0.010810193198369329
    - 0.010809185179513589
    - 0.010809518490778632
    - 0.01081006560142134
    - 0.01080995680540593
