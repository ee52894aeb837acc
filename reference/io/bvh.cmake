# BVH reader/writer sources: target_sources(locoid_io PRIVATE ...)
target_sources(locoid_io PRIVATE ${CMAKE_CURRENT_LIST_DIR}/bvh.hpp ${CMAKE_CURRENT_LIST_DIR}/bvh.cpp)
target_link_libraries(locoid_io PUBLIC locoid::skeleton locoid::rotation)
