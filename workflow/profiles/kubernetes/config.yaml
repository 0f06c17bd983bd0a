# Snakemake 7 on Kubernetes: every job a pod running the container image below, which must hold
# rapid-anatomy and python3 (a Debian 12 image with the project installed by `make install`).
# Snakemake 7 stages files through a remote store on Kubernetes, so cases and outputs live in a
# bucket; the Kubernetes Python client and the store's credentials must be set up where Snakemake
# runs. Then:
#   snakemake -s workflow/Snakefile --profile workflow/profiles/kubernetes --config cases=DIR out=OUT
kubernetes: default
container-image: registry.example.org/rapidanatomy:latest
default-remote-provider: S3
default-remote-prefix: my-bucket/cohort
jobs: 50
keep-going: true
