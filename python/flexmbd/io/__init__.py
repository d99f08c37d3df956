"""Files: model files (TOML), results files (HDF5), sensor tables (CSV) and ParaView series. SI units."""
