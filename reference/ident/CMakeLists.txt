add_library(locoid_ident
  state_space.cpp
)
add_library(locoid::ident ALIAS locoid_ident)
target_include_directories(locoid_ident PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(locoid_ident PUBLIC cxx_std_20)
target_link_libraries(locoid_ident PUBLIC Eigen3::Eigen PRIVATE PkgConfig::LAPACKE LAPACK::LAPACK locoid_warnings)
