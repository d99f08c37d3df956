"""The run report: figures, summary and the HTML page built from a run directory."""
