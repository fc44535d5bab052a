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
- 4
- 5
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: 2e681b7cab47
made: '2026-12-16'
reference_rule: the mean over the seeds measured
tolerance_rule: 2 x the standard deviation over the seeds measured
quantities:
  peak_left:
    reference: 0.23382699999999995
    tolerance: 0.134001086241866
    scatter: 0.067000543120933
    values:
    - 0.209936
    - 0.186853
    - 0.192041
    - 0.349683
    - 0.230622
  peak_middle:
    reference: 1.1887504438714207
    tolerance: 0.5754619069095711
    scatter: 0.28773095345478555
    values:
    - 1.4785673505288828
    - 1.0324621675596641
    - 1.5242393775257217
    - 0.9641153474105161
    - 0.9443679763323193
  peak_right:
    reference: 0.0564817
    tolerance: 0.04381747213133135
    scatter: 0.021908736065665676
    values:
    - 0.0550742
    - 0.0530182
    - 0.0695975
    - 0.0232047
    - 0.0815139
  lateral_spread:
    reference: 0.9632843959999999
    tolerance: 0.13897892844977366
    scatter: 0.06948946422488683
    values:
    - 0.9029333199999998
    - 1.0380164399999998
    - 1.0402012699999998
    - 0.9190773999999999
    - 0.9161935499999999
