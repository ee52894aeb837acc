// The HDF5 locomotion-model file: round trip and its error messages.
#include "reference/io/locomotion_model_file.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "reference/io/hdf5_files.hpp"
#include "reference/locomotion/training_feet.hpp"
#include "reference/locomotion/tuning.hpp"
#include "tests/reference/locomotion/procedural_captures.hpp"

namespace locoid {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("locoid_loco_" + std::to_string(::getpid()) + "_" + name);
}

// A small model learned from four short procedural trials (orders lowered: short records).
const LocomotionModel& small_model() {
  static const LocomotionModel model = [] {
    LearnOptions o;
    o.orders = {4, 4, 4, 4, 4, 4, 4};
    return learn_locomotion(test::procedural_captures(4, 3), o);
  }();
  return model;
}

std::string error_of(const fs::path& file) {
  try {
    io::read_locomotion_model(file);
  } catch (const io::FileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(LocomotionModelFile, RoundTripKeepsEveryField) {
  const LocomotionModel& m = small_model();
  const fs::path file = temp_file("round_trip.h5");
  io::write_locomotion_model(file, m);
  const LocomotionModel r = io::read_locomotion_model(file);
  fs::remove(file);
  ASSERT_EQ(r.skeleton.size(), m.skeleton.size());
  for (int j = 0; j < m.skeleton.size(); ++j) {
    EXPECT_EQ(r.skeleton.joint(j).name, m.skeleton.joint(j).name);
    EXPECT_EQ(r.skeleton.joint(j).parent, m.skeleton.joint(j).parent);
    EXPECT_EQ(r.skeleton.joint(j).channels, m.skeleton.joint(j).channels);
    EXPECT_EQ(r.skeleton.joint(j).offset, m.skeleton.joint(j).offset);
    EXPECT_EQ(r.skeleton.joint(j).end_site.has_value(), m.skeleton.joint(j).end_site.has_value());
  }
  EXPECT_EQ(r.chains.pelvis, m.chains.pelvis);
  EXPECT_EQ(r.chains.chains, m.chains.chains);
  EXPECT_EQ(r.frame_time_s, m.frame_time_s);
  EXPECT_EQ(r.meters_per_unit, m.meters_per_unit);
  EXPECT_EQ(r.lower_neck, m.lower_neck);
  EXPECT_EQ(r.template_frame, m.template_frame);
  EXPECT_EQ(r.turn_gain, m.turn_gain);
  for (std::size_t k = 0; k < kSubModelCount; ++k) {
    EXPECT_EQ(r.models[k].model.A, m.models[k].model.A);
    EXPECT_EQ(r.models[k].model.B, m.models[k].model.B);
    EXPECT_EQ(r.models[k].model.C, m.models[k].model.C);
    EXPECT_EQ(r.models[k].model.D, m.models[k].model.D);
    EXPECT_EQ(r.models[k].operating_point.y_mean, m.models[k].operating_point.y_mean);
    EXPECT_EQ(r.models[k].x0.size(), m.models[k].x0.size());
    EXPECT_EQ(r.models[k].block_rows, m.models[k].block_rows);
    EXPECT_EQ(r.models[k].principal_outputs, m.models[k].principal_outputs);
  }
  ASSERT_EQ(r.trials.size(), m.trials.size());
  EXPECT_EQ(r.trials[0].chains[Chain::kSpine], m.trials[0].chains[Chain::kSpine]);
  for (std::size_t j = 0; j < m.trials.size(); ++j) {
    EXPECT_EQ(r.trials[j].first_frame, m.trials[j].first_frame);
    EXPECT_EQ(r.trials[j].capture_frames, m.trials[j].capture_frames);
  }
}

TEST(LocomotionModelFile, TheTurnResponseIsKeptAndOptional) {
  LocomotionModel m = small_model();
  m.turn_gain << 0, 0, 0.2, -0.05, 0.01, -0.06;
  m.turn_input_limit << 0.9, 1.3;
  const fs::path file = temp_file("turn_gain.h5");
  io::write_locomotion_model(file, m);
  const LocomotionModel r = io::read_locomotion_model(file);
  EXPECT_EQ(r.turn_gain, m.turn_gain);
  EXPECT_EQ(r.turn_input_limit, m.turn_input_limit);
  // A file written before the limit has none: read as unclamped; before the turn response, zero.
  const auto remove = [&file](const char* name) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, name, H5P_DEFAULT), 0);
    H5Fclose(f);
  };
  remove("turn_input_limit");
  EXPECT_TRUE(std::isinf(io::read_locomotion_model(file).turn_input_limit.minCoeff()));
  remove("turn_gain");
  EXPECT_TRUE(io::read_locomotion_model(file).turn_gain.isZero());
  fs::remove(file);
}

TEST(LocomotionModelFile, TheTuningTheFloorAndTheSwingAreRecorded) {
  LocomotionModel m = small_model();
  m.tuning.foot_lock.swing_lift = 0.5;
  m.swing_height_m = Eigen::VectorXd::LinSpaced(kSwingProfileBins, 0.01, 0.16);
  m.stance_height_m = 0.004;
  m.tuning.turn.balance = 0.25;
  const fs::path file = temp_file("tuning.h5");
  io::write_locomotion_model(file, m);
  LocomotionModel r = io::read_locomotion_model(file);
  EXPECT_EQ(r.floor_m, m.floor_m);
  EXPECT_EQ(r.swing_height_m, m.swing_height_m);
  EXPECT_EQ(r.stance_height_m, m.stance_height_m);
  for (const TuningField& f : tuning_fields()) EXPECT_EQ(f.value(r.tuning), f.value(m.tuning));
  // A file written before them: the defaults, and the floor and swing its learn would have
  // stored.
  const auto remove = [&file](const char* name) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, name, H5P_DEFAULT), 0);
    H5Fclose(f);
  };
  remove("tuning");
  remove("swing_height_m");
  const hid_t h = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(h, 0);
  ASSERT_GE(H5Adelete(h, "floor_m"), 0);
  ASSERT_GE(H5Adelete(h, "stance_height_m"), 0);
  H5Fclose(h);
  r = io::read_locomotion_model(file);
  EXPECT_EQ(r.tuning.foot_lock.swing_lift, FootLockTuning{}.swing_lift);
  EXPECT_DOUBLE_EQ(r.floor_m, training_floor_m(r));
  EXPECT_EQ(r.stance_height_m, training_feet(r).stance_height_m);
  EXPECT_EQ(r.swing_height_m, training_feet(r).swing_height_m);
  // A recorded value out of its range is refused, naming it.
  m.tuning.foot_lock.toe_pivot = 3;
  EXPECT_THROW(io::write_locomotion_model(file, m), std::exception);
  fs::remove(file);
}

TEST(LocomotionModelFile, ANegativeTurnInputLimitIsRefused) {
  LocomotionModel m = small_model();
  m.turn_input_limit << 0.9, -1;
  const fs::path file = temp_file("bad_turn_limit.h5");
  try {
    io::write_locomotion_model(file, m);
    FAIL() << "a negative limit was written";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/turn_input_limit"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

TEST(LocomotionModelFile, ErrorsNameTheFileAndWhatIsWrong) {
  EXPECT_NE(error_of(temp_file("missing.h5")).find("missing.h5"), std::string::npos);
  const fs::path text = temp_file("text.h5");
  std::ofstream(text) << "not hdf5";
  EXPECT_NE(error_of(text).find("locomotion model"), std::string::npos) << error_of(text);
  fs::remove(text);
  // A plain model file is another format.
  const fs::path other = temp_file("other.h5");
  io::ModelFile plain;
  plain.model = small_model().models[1].model;
  io::write_model(other, plain);
  const std::string message = error_of(other);
  fs::remove(other);
  EXPECT_NE(message.find("format"), std::string::npos) << message;
  EXPECT_NE(message.find("locoid-model"), std::string::npos) << message;
}

TEST(LocomotionModelFile, InconsistentModelIsNotWritten) {
  LocomotionModel m = small_model();
  m.models[2].model.B.conservativeResize(Eigen::NoChange, 2);  // S1 with 2 inputs, not 3
  const fs::path file = temp_file("bad.h5");
  try {
    io::write_locomotion_model(file, m);
    FAIL() << "expected a FileError";
  } catch (const io::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("/s1"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

}  // namespace
}  // namespace locoid
