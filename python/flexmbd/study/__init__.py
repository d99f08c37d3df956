"""Parameter studies: the study file, the sweep of its cases on Dask and the study figures."""
