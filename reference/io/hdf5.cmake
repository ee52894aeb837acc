# HDF5 dataset/model files: target_sources(locoid_io PRIVATE ...)
