"""What leaves the pipeline: netCDF files, figures, GSD trajectories and the HTML report."""
