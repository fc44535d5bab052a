deck: decks/channel.in
preset: tiny
variables:
  angle: 50
  cs: cs4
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
  peak_plate_force:
    reference: 45.3088375
    tolerance: 24.759053027752728
    scatter: 6.670430195580129
    values:
    - 40.5271
    - 45.5578
    - 55.3412
    - 50.7618
    - 46.2964
    - 35.4334
    - 49.6394
    - 38.9136
  time_of_peak:
    reference: 0.7127950000000001
    tolerance: 0.2032129242695838
    scatter: 0.05474836314056733
    values:
    - 0.63677
    - 0.711918
    - 0.638774
    - 0.725946
    - 0.792077
    - 0.706908
    - 0.769031
    - 0.720936
  impulse:
    reference: 0.2128595203040873
    tolerance: 0.3380736392625091
    scatter: 0.09108169884924672
    values:
    - 0.27485943161999876
    - 0.09146887259999832
    - 0.3156390662640004
    - 0.29191359085800084
    - 0.22627950570000063
    - 0.09740482080000029
    - 0.2695887671806988
    - 0.1357221074100004
  travel_cm:
    reference: 0.3885662288786599
    tolerance: 0.05111162457313005
    scatter: 0.013770176246870266
    values:
    - 0.3959518515569784
    - 0.37333756039966853
    - 0.4082985289628046
    - 0.3846869690118261
    - 0.38569175043411275
    - 0.36657366306879996
    - 0.39589099985560244
    - 0.3980985077394865
