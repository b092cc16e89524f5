rule trajectories:
    input:
        snapshot=FIGURE_RUNS,
        ordered="results/ordered.nc",
        curved="results/curved.nc",
    output:
        fig1="results/trajectories/fig1.gsd",
        fig2b="results/trajectories/fig2b.gsd",
        fig2c="results/trajectories/fig2c.gsd",
    log:
        "logs/trajectories.log",
    priority: PRIORITY["study"]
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
        job_command(
            "trajectories",
            ["snapshot", "ordered", "curved"],
            ["fig1", "fig2b", "fig2c"],
        )
