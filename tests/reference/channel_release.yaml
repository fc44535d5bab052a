deck: decks/channel.in
preset: tiny
variables:
  angle: 50
  cs: cs4
  t_flow: 0.07
  mass_centre_log: 1
  start_in: tests/reference/starts/channel_release.data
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
start_sha256: 7bade11342edfecfefa1b2f2210254627967e7327e737aec9e19c18028b38ee2
start_seed: 1
quantities:
  drop:
    reference: 0.04018265165724647
    tolerance: 5.79636158430746e-07
    scatter: 1.561619715145242e-07
    values:
    - 0.04018227632797558
    - 0.04018272494513961
    - 0.04018261944543419
    - 0.040182717786502176
    - 0.04018273527855429
    - 0.040182723356234545
    - 0.04018272473951559
    - 0.0401826913786158
  speed:
    reference: 1.2255257455519883
    tolerance: 5.0688480121789385e-05
    scatter: 1.3656175298524175e-05
    values:
    - 1.2255235695021396
    - 1.225533428254979
    - 1.2254936698436774
    - 1.2255278840271406
    - 1.2255372735341454
    - 1.225529067042084
    - 1.225533571655788
    - 1.225527500555954
  kinetic_energy:
    reference: 2.1044281378658063
    tolerance: 2.5217210615297293e-05
    scatter: 6.793864165484623e-06
    values:
    - 2.104431448121827
    - 2.1044297903889815
    - 2.104423415779271
    - 2.1044427123199205
    - 2.104422273677092
    - 2.104428137308601
    - 2.1044240170260693
    - 2.1044233083046846
  travel:
    reference: 0.04036731589830518
    tolerance: 3.7397128873589626e-07
    scatter: 1.007530204756929e-07
    values:
    - 0.04036707252120128
    - 0.040367357953780963
    - 0.04036730087763682
    - 0.04036734611989484
    - 0.04036737102405161
    - 0.040367351284787745
    - 0.04036735838212785
    - 0.040367369022960314
