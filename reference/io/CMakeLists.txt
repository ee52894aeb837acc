# locoid_io: the only target that knows file formats: DaISy text files, HDF5 data and model files
# (HDF5 C library), the locomotion model file, BVH, and the walking-path JSON file.
locoid_add_library(io
  SOURCES
    atomic_file.cpp
    daisy.cpp
    hdf5_detail.cpp
    dataset_checks.cpp
    dataset_reader.cpp
    hdf5_files.cpp
    locomotion_model_file.cpp
    model_file_attributes.cpp
    bvh.cpp
    path_json.cpp
  PUBLIC locoid::ident locoid::locomotion locoid::skeleton locoid::rotation Eigen3::Eigen
         nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:locoid_hdf5> $<INSTALL_INTERFACE:hdf5::hdf5>)
