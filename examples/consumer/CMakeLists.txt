# A project of its own that uses the installed locoid package (docs/install.md):
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=P && cmake --build build-consumer
# where P is the prefix of `cmake --install build --prefix P` (or /usr for the .deb).
cmake_minimum_required(VERSION 3.25)
project(locoid_consumer LANGUAGES CXX)

find_package(locoid 0.1 CONFIG REQUIRED)

add_executable(identify_dataset identify_dataset.cpp)
target_link_libraries(identify_dataset PRIVATE locoid::reference)
