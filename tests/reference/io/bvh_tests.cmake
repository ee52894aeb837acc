# BVH tests
