"""The run record ``run.json`` that ``flexmbd run`` writes and the report reads: its format name and version (its
fields are listed in ``docs/report.md``)."""

RUN_FORMAT, RUN_VERSION = "flexmbd-run", 1
