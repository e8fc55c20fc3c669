# The workflow benchmark's 3-D study (benchmarks/workflow.py, issue 26): the derailment model's runs
# (the 3-D car on the swaying tube, config/derailment.yaml's set) for two speeds of a rough beam
# sea at one spacing, 12 seeds: 24 runs, the target results/aggregate/car3d.nc.
#   python benchmarks/workflow.py --baseline <commit> --configfile benchmarks/car3d.yaml \
#       --target results/aggregate/car3d.nc
study:
  sets:
    car3d:
      {sea: [rough], heading: [90], speed: [200, 300], mooring_spacing: [100], depth: [60], model.lateral: [true],
       vehicle.model: [3d], sea.current.speed: [1.0]}
