deck: decks/chute.in
preset: tiny
variables:
  dam: 1
  t_flow: 1.3
seed_variable: seed
seed: 1
seeds_measured:
- 11
- 12
- 13
- 15
- 16
- 17
- 18
- 19
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: 6a6677a5f204
tree_dirty: false
made: '2026-12-19'
reference_rule: the mean over the seeds measured
tolerance_rule: 'the two-sided 99 % prediction bound on one draw: t(n - 1) s sqrt(1
  + 1/n) over the n seeds measured (the test seed not among them)'
quantities:
  peak_dam_force:
    reference: 3.027344863103254
    tolerance: 0.7560937162281606
    scatter: 0.20370207009789215
    values:
    - 2.9934426354146497
    - 2.893352953986626
    - 2.998605378875808
    - 3.0971032364563107
    - 3.5015277447839406
    - 2.912652612345031
    - 2.8936062183512776
    - 2.9284681246123894
  time_of_peak:
    reference: 1.17471875
    tolerance: 0.125235169475488
    scatter: 0.03374008105566519
    values:
    - 1.19381
    - 1.15817
    - 1.21417
    - 1.10727
    - 1.18363
    - 1.20399
    - 1.17854
    - 1.15817
  impulse:
    reference: 0.41278544800931627
    tolerance: 0.012678378367875763
    scatter: 0.0034157299070070478
    values:
    - 0.41552426714986146
    - 0.4054738795338046
    - 0.41109530822449775
    - 0.413665554260586
    - 0.4157074716436376
    - 0.41484348322392733
    - 0.4144401385846439
    - 0.4115334814535714
  runout_front:
    reference: 1.6102506
    tolerance: 0.0984407546674647
    scatter: 0.0265212963384954
    values:
    - 1.6411999
    - 1.6329259999999999
    - 1.5669896999999997
    - 1.6371012
    - 1.5815629999999998
    - 1.6101804
    - 1.6055637
    - 1.6064809
  mu_global:
    reference: 0.8318800753469948
    tolerance: 0.0037906947015887097
    scatter: 0.001021265408307823
    values:
    - 0.8316155278004485
    - 0.8305511664922642
    - 0.8322807912565237
    - 0.8317602709510088
    - 0.8322252485218685
    - 0.8331833019429503
    - 0.8330190578918507
    - 0.8304052379190434
