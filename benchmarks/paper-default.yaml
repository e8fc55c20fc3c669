# The `paper` target under the default reading alone, at the study's 12 seeds: the baseline of
# config/seeds-48.yaml's 48 (benchmarks/workflow.py --baseline-configfile).
study:
  paper:
    statements: config/statements.yaml
    readings: [default]
