# Snakemake 7 on a Slurm cluster: every job an sbatch with the rule's threads, memory and time
# (from the Snakefile's resources). Fill in the partition and account, then:
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm --config cases=DIR out=OUT
# rapid-anatomy must be on the compute nodes' PATH (or give config ra=PATH on a shared file system).
slurm: true
jobs: 100
default-resources:
  - slurm_partition=normal
  - slurm_account=my_account
latency-wait: 60
keep-going: true
rerun-incomplete: true
