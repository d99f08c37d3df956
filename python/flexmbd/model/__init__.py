"""What a user declares: the model-building API (``Model``), its markers, sections and materials, time functions
and solver options. SI units throughout (m, kg, s, N, Pa, rad)."""
