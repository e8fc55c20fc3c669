# Snakemake profile: the sftrail study on a SLURM cluster through Snakemake's own executor plugin.
#   pip install -r environment.txt -r environment-cluster.txt
#   snakemake --workflow-profile profiles/slurm                       # the paper's study
#   snakemake --workflow-profile profiles/slurm factorial             # the full factorial
# Site settings (account, partition, status command) are best given on the command line or in
# a profile of your own (README, "Running on a cluster"); everything here is the same on any cluster.

executor: slurm                  # snakemake-executor-plugin-slurm (pinned in environment-cluster.txt)
jobs: 100                        # cluster jobs queued or running at once
cores: 1                         # cores of one cluster job: the jobs of a group run one after another
latency-wait: 60                 # s an output may take to appear on the shared file system
retries: 1                       # one resubmission of a failed job (node failure, preemption)
rerun-incomplete: true           # a job killed by the scheduler is redone, never trusted
keep-going: true                 # one failed case does not stop the other thousands
printshellcmds: false
seconds-between-status-checks: 20  # s between rounds of status queries (one squeue/sacct per round)
# Job status: the plugin asks sacct, which needs SLURM's accounting database. Where sacct says
# "accounting storage is disabled", uncomment both (squeue sees a finished job for MinJobAge s):
# slurm-status-command: squeue
# slurm-no-account: true

# Resources from the benchmarks of the paper's study (results/benchmarks/, 2-core VM):
# simulation median 1.7 s (3.4 s before the faster step loop), at most 5.8 s and 220 MB; design
# chart 8 s (108-135 s before the compiled harmonic solve), 225 MB; figure at most 8 s, 224 MB;
# compile (the first job) 16 s; aggregate of 192 runs 11 s, 305 MB (the factorial's 4,320: more);
# modes, waves, spectral 1-3 s, < 190 MB. Requests are about three times the measured peaks,
# runtimes (minutes) generous enough for a slow or shared node.
default-resources:
  runtime: 15                    # min
  mem_mb: 1000                   # MB
  cpus_per_task: 1               # every job is single-threaded
  # slurm_account: my_account    # your account (or --slurm-no-account where there is none)
  # slurm_partition: short       # your partition (the cluster's default partition otherwise)

set-resources:
  simulate_batch:                # a case's study.runs_per_job runs (12) in one process, one after another
    mem_mb: 700                  # about three times a batch's measured peak (docs/performance.md)
    runtime: 12                  # 1 min a run, as a single run had
  sensitivity_batch:             # the same, 12 sample points
    mem_mb: 700
    runtime: 12
  simulate:                      # a single run, when a target asks for one alone
    mem_mb: 700
    runtime: 1
  design:                        # one chart: 25 spacings x 24 peak periods
    mem_mb: 1000
    runtime: 10
  aggregate:                     # the factorial's aggregate reads 4,320 files
    mem_mb: 4000
    runtime: 30

# Thousands of simulations would flood the scheduler one by one: a job already runs a case's
# 12 seeds in one process (study.runs_per_job), and the jobs run in groups, 4 batches (48
# runs) per cluster job (Snakemake groups, one connected component each). With `cores: 1`
# the jobs of a group run one after another on one core, so a group asks for the largest
# memory of its jobs and the sum of their runtimes (4 x 12 min), and lasts a few minutes.
# (Without it Snakemake would add up the cores and memory of all of them.)
groups:
  simulate_batch: simulations
  sensitivity_batch: simulations
  simulate: simulations
  spectral: frequency_domain
  figure: figures
group-components:
  simulations: 4
  frequency_domain: 20
  figures: 10
