# The paper's four sets at 48 seeds (Monte Carlo realisations of sea and track per case), and
# the paper's statements evaluated on them under the default reading only: 39 cases x 48 seeds
# = 1,872 runs, 21 minutes on 2 cores (docs/performance.md). The 12-seed study's runs are
# the first 12 seeds of each case and are kept. docs/paper-comparison.md, "Forty-eight seeds",
# shows what the extra seeds decide.
#   snakemake --cores 2 paper --configfile config/seeds-48.yaml
study:
  seeds: 48
  paper:
    statements: config/statements.yaml
    readings: [default]
