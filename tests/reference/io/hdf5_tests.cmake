# HDF5 tests
