/// @file
/// The pelvis and the five chains of the locomotion model (../shared/DESIGN.md section 2.6; the
/// paper's Fig. 1): 1 right leg, 2 left leg, 3 spine (to the head), 4 right arm, 5 left arm, found
/// by topology, with name maps for the common skeletons, and the units estimate from the hip
/// height.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "reference/skeleton/skeleton.hpp"

namespace locoid {

/// The paper's chain numbers minus one.
enum class Chain { kRightLeg = 0, kLeftLeg = 1, kSpine = 2, kRightArm = 3, kLeftArm = 4 };
inline constexpr std::array<Chain, 5> kAllChains = {
    Chain::kRightLeg, Chain::kLeftLeg, Chain::kSpine, Chain::kRightArm, Chain::kLeftArm};
inline constexpr std::size_t kChainCount = kAllChains.size();

/// One value per chain (its signals, its range, ...), indexed by Chain only, never by number:
/// which chain a sub-model drives is the cascade table's (reference/locomotion/cascade.hpp).
template <typename T>
class PerChain {
 public:
  T& operator[](Chain c) { return values_[static_cast<std::size_t>(c)]; }
  const T& operator[](Chain c) const { return values_[static_cast<std::size_t>(c)]; }
  /// In kAllChains order.
  auto begin() { return values_.begin(); }
  auto end() { return values_.end(); }
  auto begin() const { return values_.begin(); }
  auto end() const { return values_.end(); }

 private:
  std::array<T, kChainCount> values_{};
};

/// The one spelling of each chain: the model file's chain attributes and datasets, eval's JSON,
/// messages.
constexpr std::array<EnumName<Chain>, 5> enum_names(Chain) {
  return {{{Chain::kRightLeg, "right_leg"},
           {Chain::kLeftLeg, "left_leg"},
           {Chain::kSpine, "spine"},
           {Chain::kRightArm, "right_arm"},
           {Chain::kLeftArm, "left_arm"}}};
}
/// "right_leg", ...
inline std::string_view to_string(Chain chain) { return enum_name(chain); }

/// A joint that is in neither the pelvis nor a chain, and why.
struct DroppedJoint {
  int joint = -1;
  std::string reason;
};

struct ChainAssignment {
  int pelvis = -1;
  std::array<std::vector<int>, 5> chains;  ///< joint indices, from the pelvis outwards
  std::vector<DroppedJoint> dropped;       ///< every other joint, with the reason
  std::string naming = "unknown";  ///< "cmu-3dsmax", "cmu-hips", "bandai", "mixamo", "locoid", ...
  std::vector<std::string> warnings;  ///< e.g. a limb with other than 4 joints

  const std::vector<int>& chain(Chain c) const { return chains[static_cast<std::size_t>(c)]; }
};

/// Finds the pelvis and the five chains.
///  - Pelvis: the first joint from the root with 3 or more children; the single-child joints
///    above it (Bandai's static joint_Root) are dropped.
///  - Spine: the pelvis child with the largest subtree, followed down to the head; at the joint
///    where it branches, the children with a left/right side are the arms, the other one (the
///    largest, if several) continues the spine.
///  - Legs: two other pelvis children, one left and one right.
///  - Limbs (legs, arms): followed from their first joint down through single-child joints to a
///    leaf or a branching joint (a wrist with fingers, a foot with toes); joints below are dropped
///    as fingers/toes. A limb longer than the canonical 4 joints sheds joints that carry no data,
///    nearest the pelvis first (CMU's LHipJoint, RHipJoint); data-less end joints of the spine
///    are dropped too.
///  - Left/right: the name map of a recognised skeleton, else name patterns (Left*, *_L, L +
///  capital
///    letter, ...), else the rest pose (BVH faces +Z, so the character's left is +X).
/// "Carries no data": with a motion, every rotation channel is zero in every frame and every
/// position channel constant; without one, a zero offset.
/// Throws std::invalid_argument (expected/got/hint) if no pelvis, legs or arms can be found.
ChainAssignment assign_chains(const Skeleton& skeleton, const Motion* motion = nullptr);

/// Canonical role of a joint name in a known naming style ("right_hip", ..., "" for a joint the
/// style knows but that is not one of the 23, e.g. a connector or finger), or nullopt.
std::optional<std::string> canonical_role(std::string_view naming, std::string_view joint_name);

/// Estimated length unit. BVH files do not state theirs.
struct UnitsEstimate {
  double hip_height = 0;  ///< pelvis above the lowest leg joint (median over frames), file units
  double meters_per_unit = 0;    ///< of the named unit below
  std::string unit = "unknown";  ///< "m", "cm", "mm", "inch", "foot", "cmu" (CMU's 1/0.45 inch)
};

/// Takes the named unit that makes the hip height closest (in log ratio) to a typical adult's
/// 0.9 m. Uses up to 200 evenly spaced frames, or the rest pose when there are none. Assumes
/// the BVH convention that +Y is up.
UnitsEstimate estimate_units(const Skeleton& skeleton,
                             const Motion& motion,
                             const ChainAssignment& chains);

/// The paper's canonical 23-joint skeleton (../shared/DESIGN.md 2.6): pelvis with 6 channels
/// (Xposition Yposition Zposition Zrotation Xrotation Yrotation), 22 joints with 3 rotation
/// channels (Zrotation Xrotation Yrotation), adult proportions in meters, Y up, facing +Z,
/// left = +X. Joint names are the canonical roles ("pelvis", "right_hip", ...).
Skeleton canonical_skeleton();

}  // namespace locoid
