# Snakemake 7 profile for a Slurm cluster: `snakemake --profile studies/profiles/slurm all`, run
# from the repository root on a login node (README.md in this folder). Each job is one sbatch
# job with the rule's threads, memory (mem_mb: from the run's grain count) and time (runtime, min).
cluster: >-
  mkdir -p studies/out/slurm_logs &&
  sbatch --parsable
  --job-name=shaker-{rule}
  --cpus-per-task={threads}
  --mem={resources.mem_mb}M
  --time={resources.runtime}
  --output=studies/out/slurm_logs/{rule}-%j.out
cluster-status: status.sh   # found in this folder (Snakemake resolves profile-relative files)
cluster-cancel: scancel
snakefile: studies/Snakefile
jobs: 100
default-resources:
  - mem_mb=1000
  - runtime=30
latency-wait: 60
max-status-checks-per-second: 1
restart-times: 1
rerun-incomplete: true
keep-going: true
printshellcmds: true
