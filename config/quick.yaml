# A tiny version of the whole study, for tests and CI: every rule and every figure of the
# paper, on a 200 m tunnel with coarse meshes, a short pre-run and two seeds.
#   snakemake --cores 2 --configfile config/quick.yaml
# The physics and the study's factors are the paper's; only the sizes are small.
tunnel:
  length: 200.0
run:
  pre_run: 30.0
numerics:
  reference:
    time_step: 1.0e-3
    pre_run_time_step: 0.1
    rail_element_length: 0.6
    tunnel_element_length: 1.2
study:
  seeds: 2
  design:
    heading: 90
    mooring_spacing: {start: 25, stop: 100, step: 25}
    peak_period: {start: 3, stop: 14, step: 2.75}
    limit: 0.01
  maxima: {records: 200, rate: 40.0, seed: 0}
  modes:
    mooring_spacing: [25, 50, 100, 150]
    count: 5
  waves:
    sea: [operational, rough]
    seed: 0
    duration: 300.0
  velocity:
    sea: operational
    heading: [90, 30]
    duration: 20.0
    time_step: 0.5
    spacing: 10.0
  history_seeds: [0, 1]
  history_point: 100.0
  paper:        # the default and one other reading: the readings matrix end to end, quickly
    statements: config/statements.yaml
    readings: [default, band-in-time]
