# Workflow profile for SLURM (snakemake-executor-plugin-slurm):
#   snakemake --executor slurm --workflow-profile config/profiles/slurm --configfile config/paper.yaml
# threads, mem_mb and runtime come from each rule (sized from the config in rules/common.smk);
# site settings (partition, account) stay out of the rules: pass them here or on the command
# line, e.g. --default-resources slurm_partition=compute slurm_account=myproject.
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
rerun-incomplete: true
printshellcmds: true
default-resources:
  mem_mb: 2000
  runtime: 60
