# The workflow profile: Snakemake reads profiles/default by itself on every run of this workflow
# (`--workflow-profile none` turns it off; a profile named with `--workflow-profile`, such as
# config/profiles/slurm, replaces it).
#
# After a crash, Snakemake's metadata marks the outputs of the jobs that were running as
# incomplete and would refuse to go on.  Every jamshock job writes its outputs atomically (a
# temporary file, then a rename; a killed job leaves no output and a rerun removes its
# temporary files), so an output that exists is complete and remaking a marked one is safe.
rerun-incomplete: true
# Snakemake's default ILP scheduler cost its own process 6 min of CPU in a 34-minute default run
# on 2 cores (192 jobs), time the jobs then lacked; every job here takes one core and no temp
# files, which the greedy scheduler places as well.
scheduler: greedy
# Snakemake 9.27's job-rate limiter re-runs job selection when a timer of its timespan fires,
# and every selection starts a new timer, one more for each job that finishes: with the
# default 100/1s, Snakemake's process in a default run on 2 cores had 174 threads after 145
# finished jobs and had taken 3 min 40 s of CPU by the 28th minute, CPU the jobs lacked.  Jobs here
# take a second or more, so 1000 in 20 s never limits them, and 20 s timers cost the scheduler
# 20 times less; the Snakefile's onsuccess and onerror cancel the timers still pending, which
# Snakemake would otherwise wait out before it exits.
max-jobs-per-timespan: "1000/20s"
