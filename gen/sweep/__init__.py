"""Design-space exploration: `stereovp sweep SPEC -o DIR` and `stereovp plot DIR`.

A sweep spec (YAML, gen/sweep/spec.py) names a base config, a firmware with its
arguments and parameters over --set keys; design.py turns it into points,
runner.py runs them (local workers or a Dask cluster) through the stereovp
binary, table.py writes one row per point as CSV and Parquet, plot.py draws
Pareto fronts and sensitivities.  Every point is validated by gen.config, the
validator `stereovp run` uses, before it runs.
"""
