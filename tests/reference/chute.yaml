deck: decks/chute.in
preset: tiny
variables:
  dam: 1
  t_flow: 1.3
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
  peak_dam_force:
    reference: 2.8912135851451417
    tolerance: 0.30640045161783575
    scatter: 0.15320022580891787
    values:
    - 2.808525595958046
    - 3.067991443750057
    - 2.7971237157273228
  time_of_peak:
    reference: 1.1581733333333333
    tolerance: 0.07054065588958858
    scatter: 0.03527032794479429
    values:
    - 1.13781
    - 1.1989
    - 1.13781
  impulse:
    reference: 0.41628490899985987
    tolerance: 0.009820531772720562
    scatter: 0.004910265886360281
    values:
    - 0.41424723805701447
    - 0.41272153606034506
    - 0.42188595288222003
  runout_front:
    reference: 1.5610843333333333
    tolerance: 0.18589849828348068
    scatter: 0.09294924914174034
    values:
    - 1.6088345999999998
    - 1.6204528
    - 1.4539656
  mu_global:
    reference: 0.8318845576110223
    tolerance: 0.004031035551851156
    scatter: 0.002015517775925578
    values:
    - 0.8305168856218834
    - 0.8309376217323164
    - 0.834199165478867
