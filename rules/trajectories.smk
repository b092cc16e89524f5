rule trajectories:
    input:
        snapshot=FIGURE_RUNS,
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
        args=trajectories_params,
        code=code_version("trajectories"),
    shell:
        stage_command("trajectories", ["snapshot", "curved"], ["fig1", "fig2c"])
