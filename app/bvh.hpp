/// @file
/// `bvh info` and `bvh convert`: a BVH file with what locoid makes of it (the pelvis and the five
/// chains, DESIGN.md section 2.6; the estimated length unit), and a BVH file rewritten at another
/// frame rate or rotation order. What `locoid bvh` (cli/) runs; its printing stays in cli/.
#pragma once

#include <optional>
#include <string>

#include "reference/io/bvh.hpp"
#include "reference/rotation/euler.hpp"
#include "reference/skeleton/chains.hpp"

namespace locoid::app {

struct BvhInfoRequest {
  std::string file = {};
  io::BvhReadOptions read = {};  ///< its scale multiplies all lengths
};

struct BvhInfoResult {
  io::BvhFile bvh = {};
  ChainAssignment chains = {};  ///< the pelvis, the five chains, the dropped joints and why
  UnitsEstimate units = {};     ///< from the hip height
};

/// Reads the file and assigns the chains. Throws io::FileError for a bad file.
BvhInfoResult run_bvh_info(const BvhInfoRequest& request);

struct BvhConvertRequest {
  std::string input = {}, output = {};
  io::BvhReadOptions read = {};
  double fps = 0;                        ///< resample to this rate (slerp); 0: keep the file's
  std::optional<EulerOrder> order = {};  ///< every 3-axis joint's rotation channels; none: kept
  io::BvhWriteOptions write = {};
};

struct BvhConvertResult {
  io::BvhFile bvh = {};  ///< what was written
};

/// Reads `input`, rewrites the rotation order, resamples, and writes `output` atomically. Throws
/// std::invalid_argument for an fps that is not > 0, io::FileError for a bad file.
BvhConvertResult run_bvh_convert(const BvhConvertRequest& request);

}  // namespace locoid::app
