# io tests: HDF5 files (hdf5_tests.cmake) and BVH (bvh_tests.cmake).
include(hdf5_tests.cmake)
include(bvh_tests.cmake)
