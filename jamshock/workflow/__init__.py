"""What the Snakemake rules call: one job per rule, the jobs' code versions and their sizes on
a cluster.
"""
