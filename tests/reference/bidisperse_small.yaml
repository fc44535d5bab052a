deck: decks/bidisperse.in
preset: small
variables:
  ratio: 3
  vs: 0.6
  preset: small
seed_variable: seed
seed: 1
seeds_measured:
- 1
- 2
- 3
lammps_version: 2025.7.22.4.0
plugin_version: 0.1.0
git_revision: 5c8c1a04ffc9
made: '2026-12-17'
reference_rule: the mean over the seeds measured
tolerance_rule: 2 x the standard deviation over the seeds measured
quantities:
  mu_global:
    reference: 0.3362882077900739
    tolerance: 0.0369240228123427
    scatter: 0.01846201140617135
    values:
    - 0.3272564133154863
    - 0.3575273188808173
    - 0.32408089117391814
  mu_body:
    reference: 0.4172452138931895
    tolerance: 0.0075919792911301924
    scatter: 0.0037959896455650962
    values:
    - 0.41719281914793244
    - 0.41347569282496405
    - 0.42106712970667215
  runaway_count:
    reference: 30.666666666666668
    tolerance: 9.865765724632494
    scatter: 4.932882862316247
    values:
    - 25.0
    - 33.0
    - 34.0
  gini_small:
    reference: 0.46211430882531196
    tolerance: 0.05607875816164134
    scatter: 0.02803937908082067
    values:
    - 0.46986408444327643
    - 0.4310151209768178
    - 0.48546372105584157
