# BVH reader/writer sources: target_sources(locoid_io PRIVATE ...)
