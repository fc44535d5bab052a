deck: decks/drum.in
preset: tiny
variables:
  model: clump
  shapes: nonconvex
seed_variable: seed
seed: 1
seeds_measured:
- 11
- 12
- 13
- 14
- 16
- 17
- 18
- 19
- 20
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: c4781d1c6ad2
tree_dirty: false
made: '2026-12-24'
reference_rule: the mean over the seeds measured
tolerance_rule: 'the two-sided 99 % prediction bound on one draw: t(n - 1) s sqrt(1
  + 1/n) over the n seeds measured (the test seed not among them)'
quantities:
  final_surface_angle:
    reference: 1.5437079436139827
    tolerance: 15.163377114349048
    scatter: 4.287207761706544
    values:
    - 3.6315132598399344
    - -1.318546355231697
    - 9.263029532025536
    - -2.282217609576629
    - 6.980844843821237
    - 1.033214270482193
    - 0.2566989753718862
    - -0.11141971446876979
    - -3.5597457097378475
  final_com_x:
    reference: 0.0021871644258666667
    tolerance: 0.011223912124978001
    scatter: 0.0031733856393628044
    values:
    - 0.003040146327
    - 0.000224131514
    - 0.008616250044
    - -0.001900447096
    - -0.0006765833812
    - 0.003651279354
    - 0.004491910468
    - 0.001093467596
    - 0.001144325007
  final_com_y:
    reference: -0.0909387523811111
    tolerance: 0.0071018221955676765
    scatter: 0.0020079291710212548
    values:
    - -0.09013178951
    - -0.09136770132
    - -0.09155080272
    - -0.09094148236
    - -0.08809660146
    - -0.09484959303
    - -0.09117197238
    - -0.08837584428
    - -0.09196298437
