rule trajectories:
    input:
        snapshot=run_file(FIG_SNAPSHOT),
        curved="results/curved.nc",
    output:
        fig1="results/trajectories/fig1.gsd",
        fig2c="results/trajectories/fig2c.gsd",
    log:
        "logs/trajectories.log",
    conda:
        "envs/jamshock.yaml"
    threads: 1
    resources:
        mem_mb=memory_mb,
        runtime=10,
    params:
        args=lambda wildcards: to_json({}),
        code=code_version("trajectories"),
    shell:
        stage_command("trajectories", ["snapshot", "curved"], ["fig1", "fig2c"])
