"""Post-processing of solutions: results as numpy arrays, strain and stress anywhere in a beam, fatigue. SI units."""
