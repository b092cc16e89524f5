# Helpers of rules/finite_size.smk: the default's box at other widths, at its length.

FINITE_SIZE = config["finite_size"]
FS_DELTA0 = {label(d): d for d in FINITE_SIZE["delta0"]}
FS_WIDTHS = {label(f): f for f in FINITE_SIZE["width_factors"]}
FS_SEEDS = {str(s): s for s in FINITE_SIZE["seeds"]}
#: nominal width and length of the default's box (diameters), near jamming
DEFAULT_BOX = box_size(
    N, sizing.PHI_JAMMED[DIMENSION], config["packing"]["aspect"], dimension=DIMENSION
)


wildcard_constraints:
    fs_delta0="|".join(FS_DELTA0),
    width="|".join(re.escape(w) for w in FS_WIDTHS),
    fs_seed="|".join(FS_SEEDS),


def scaled_box(factor):
    """(N, L/W) of the default's box with its width (and in 3D its depth) scaled by `factor`
    and its length kept."""
    return (
        int(round(N * factor ** (DIMENSION - 1))),
        config["packing"]["aspect"] / factor,
    )


def finite_size_box(wildcards):
    """(N, L/W) of a case's box."""
    return scaled_box(FS_WIDTHS[wildcards.width])


if not ALPHA_STUDY:
    # a box too narrow for its grains fails here, before any job runs
    for factor in FINITE_SIZE["width_factors"]:
        n, aspect = scaled_box(factor)
        try:
            check_packing_parameters(
                n,
                FINITE_SIZE["delta0"][0],
                aspect=aspect,
                alpha=MODEL["alpha"],
                dimension=DIMENSION,
            )
        except ValueError as error:
            raise ValueError(
                f"config finite_size.width_factors: {factor!r} is not allowed ({error})"
            ) from None


def finite_size_packing_file(wildcards):
    """The case's packing: the default's own where the case is one of its packings (the same
    box, delta0 and seed, so the same parameters and the same packing), else the study's.
    """
    if (
        finite_size_box(wildcards) == (N, config["packing"]["aspect"])
        and wildcards.fs_delta0 in DELTA0
        and wildcards.fs_seed in SEEDS
    ):
        return packing_file(wildcards.fs_delta0, wildcards.fs_seed)
    d, w, s = wildcards.fs_delta0, wildcards.width, wildcards.fs_seed
    return study_path(f"finite_size/packings/delta0_{d}/width_x{w}/seed_{s}.nc")


def finite_size_files(wildcards=None):
    return [
        study_path(f"finite_size/delta0_{d}/width_x{w}/seed_{s}.nc")
        for d in FS_DELTA0
        for w in FS_WIDTHS
        for s in FS_SEEDS
    ]


def nominal_width(width_label):
    """The nominal width (diameters) of a width factor's boxes."""
    return FS_WIDTHS[width_label] * DEFAULT_BOX[0]


def finite_size_packing_params(wildcards):
    n, aspect = finite_size_box(wildcards)
    return packing_args(
        n, aspect, FS_DELTA0[wildcards.fs_delta0], FS_SEEDS[wildcards.fs_seed], MODEL
    )


def finite_size_case_params(wildcards):
    return to_json(
        dict(
            width=nominal_width(wildcards.width),
            delta0=FS_DELTA0[wildcards.fs_delta0],
            seed=FS_SEEDS[wildcards.fs_seed],
            up_ratios=FINITE_SIZE["up_ratios"],
            shock=config["shock"],
            fronts=config["fronts"],
        )
    )


def finite_size_params(wildcards):
    return to_json(
        dict(
            cases=[
                (
                    nominal_width(w),
                    study_path(f"finite_size/delta0_{d}/width_x{w}/seed_{s}.nc"),
                )
                for d in FS_DELTA0
                for w in FS_WIDTHS
                for s in FS_SEEDS
            ],
            length=DEFAULT_BOX[1],
            weak_max=config["scaling"]["weak_max"],
            strain_max=config["scaling"]["strain_max"],
            alpha=MODEL["alpha"],
        )
    )


def finite_size_packing_runtime(wildcards):
    """Minutes for FIRE and the modulus on the case's box."""
    n, _ = finite_size_box(wildcards)
    seconds = 1.5 * sizing.packing_seconds(n, FS_DELTA0[wildcards.fs_delta0], THREADS)
    return sizing.minutes(seconds)


def finite_size_runtime(wildcards):
    """Minutes for the case's piston runs."""
    n, aspect = finite_size_box(wildcards)
    delta0 = FS_DELTA0[wildcards.fs_delta0]
    seconds = 0.0
    for ratio in FINITE_SIZE["up_ratios"]:
        steps = sizing.shock_steps(
            n,
            aspect,
            delta0,
            ratio,
            config["shock"]["dt_factor"],
            config["shock"]["stop_fraction"],
            dimension=DIMENSION,
            **MODEL,
        )
        seconds += sizing.md_seconds(steps, n, THREADS)
    return sizing.minutes(seconds)


def finite_size_memory_mb(wildcards):
    """MB for the case's grains and one run's recorded fields."""
    n, _ = finite_size_box(wildcards)
    bins = DEFAULT_BOX[1] / config["shock"]["bin_width"]
    return sizing.memory_mb(n, config["shock"]["frames"], int(bins) + 1)
