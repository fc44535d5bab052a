deck: decks/channel.in
preset: tiny
variables:
  angle: 50
  cs: cs4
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
  peak_plate_force:
    reference: 56.560633333333335
    tolerance: 37.51988429850675
    scatter: 18.759942149253376
    values:
    - 55.4792
    - 75.8379
    - 38.3648
  time_of_peak:
    reference: 0.622742
    tolerance: 0.1696154236854655
    scatter: 0.08480771184273275
    values:
    - 0.532564
    - 0.634766
    - 0.700896
