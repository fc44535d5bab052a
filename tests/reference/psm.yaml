deck: decks/psm.in
preset: tiny
variables:
  t_flow: 1.6
seed_variable: seed
seed: 1
seeds_measured:
- 11
- 13
- 14
- 15
- 16
- 17
- 18
- 19
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: 3cf7093067be
tree_dirty: true
made: '2026-12-19'
reference_rule: the mean over the seeds measured
tolerance_rule: 'the two-sided 99 % prediction bound on one draw: t(n - 1) s sqrt(1
  + 1/n) over the n seeds measured (the test seed not among them)'
quantities:
  peak_left:
    reference: 0.207953375
    tolerance: 0.16995709951201537
    scatter: 0.045788785510794794
    values:
    - 0.151789
    - 0.293983
    - 0.209826
    - 0.227798
    - 0.217368
    - 0.215839
    - 0.149015
    - 0.198009
  peak_middle:
    reference: 1.1789031864482693
    tolerance: 0.6806914120431684
    scatter: 0.1833876499103305
    values:
    - 1.0974198249065852
    - 1.2391388730987742
    - 0.9411428623033274
    - 1.0580304416605886
    - 1.5240696718982372
    - 1.0393055469879875
    - 1.2757910459947976
    - 1.2563272247358568
  peak_right:
    reference: 0.08141778999999999
    tolerance: 0.14854618546216297
    scatter: 0.040020390110816546
    values:
    - 0.0876101
    - 0.0826522
    - 0.00908792
    - 0.0446974
    - 0.0809945
    - 0.117733
    - 0.137866
    - 0.0907012
  lateral_spread:
    reference: 0.9637874449999999
    tolerance: 0.15327510392507068
    scatter: 0.04129442593407917
    values:
    - 0.9714379599999998
    - 0.99105055
    - 0.9036383399999999
    - 0.9336163799999998
    - 0.9385668899999995
    - 0.94047138
    - 1.01927936
    - 1.0122387
  mu_global:
    reference: 0.9298199618513302
    tolerance: 0.019870554306952976
    scatter: 0.005353401250986554
    values:
    - 0.9252895793753023
    - 0.9282993476584722
    - 0.9292688961718083
    - 0.9322899278437349
    - 0.9394046603517812
    - 0.9302415091725564
    - 0.9324539881285235
    - 0.9213117861084625
  runout_front:
    reference: 1.9199020999999998
    tolerance: 0.13760692216106768
    scatter: 0.03707320177694792
    values:
    - 1.9488794
    - 1.9499542
    - 1.9210462999999998
    - 1.893678
    - 1.8419652999999996
    - 1.9454387999999998
    - 1.9170308999999999
    - 1.9412239
