deck: decks/bidisperse.in
preset: small
variables:
  ratio: 3
  vs: 0.6
  preset: small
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
  mu_global:
    reference: 0.3449147206055699
    tolerance: 0.034978944656041365
    scatter: 0.009423809884071417
    values:
    - 0.3478904723955624
    - 0.33042495543183487
    - 0.3422687658376174
    - 0.3362989057147745
    - 0.3554418407479144
    - 0.3404311004319964
    - 0.34824559373032116
    - 0.3583161305545381
  mu_body:
    reference: 0.41617694410258327
    tolerance: 0.03840042198178175
    scatter: 0.010345603041569368
    values:
    - 0.41548150250134064
    - 0.4127217597199888
    - 0.41694959567692813
    - 0.4108440236863103
    - 0.41993820714806634
    - 0.4171453960923605
    - 0.39966413360655584
    - 0.4366709343891153
  runaway_count:
    reference: 32.75
    tolerance: 32.64603160323251
    scatter: 8.79529094783924
    values:
    - 36.0
    - 41.0
    - 34.0
    - 15.0
    - 35.0
    - 27.0
    - 31.0
    - 43.0
  gini_small:
    reference: 0.4724222898076613
    tolerance: 0.10905370422033614
    scatter: 0.02938057125027372
    values:
    - 0.5143325073675342
    - 0.4439385034168283
    - 0.45098415462781416
    - 0.4459929530645307
    - 0.4655599704679172
    - 0.4710645719779263
    - 0.46769797071965635
    - 0.5198076868190835
