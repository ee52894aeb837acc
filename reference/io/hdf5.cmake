# HDF5 dataset/model files: target_sources(locoid_io PRIVATE ...)
target_sources(locoid_io PRIVATE
  hdf5_detail.cpp
  hdf5_detail.hpp
  hdf5_files.cpp
  hdf5_files.hpp
  hdf5_handle.hpp
)
target_link_libraries(locoid_io PRIVATE hdf5::hdf5)
# The locomotion model file (docs/file_formats.md).
target_sources(locoid_io PRIVATE locomotion_model_file.cpp locomotion_model_file.hpp)
target_link_libraries(locoid_io PUBLIC locoid::locomotion)
