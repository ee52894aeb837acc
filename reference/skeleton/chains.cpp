#include "reference/skeleton/chains.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>

namespace locoid {

namespace {

enum class Side { kNone, kLeft, kRight };

// One entry of a name map: the joint's chain (or the pelvis / above it) and its canonical role.
enum class Where { kAbove, kPelvis, kRightLeg, kLeftLeg, kSpine, kRightArm, kLeftArm };
struct NameEntry {
  std::string_view name;
  Where where;
  std::string_view role;  // "" = not one of the 23 (connector, finger, end joint)
};
struct NameMap {
  std::string_view naming;
  std::vector<NameEntry> entries;
};

// Mirrors a left entry list to a right one: "Left" -> "Right", "_L" -> "_R", leading "L" -> "R",
// "left_" -> "right_".
std::string mirror(std::string_view s) {
  std::string r(s);
  auto replace = [&](std::string_view from, std::string_view to) {
    const auto pos = r.find(from);
    if (pos != std::string::npos) r.replace(pos, from.size(), to);
  };
  if (r.find("Left") != std::string::npos) {
    replace("Left", "Right");
  } else if (r.find("left_") != std::string::npos) {
    replace("left_", "right_");
  } else if (r.size() > 2 && r.substr(r.size() - 2) == "_L") {
    r[r.size() - 1] = 'R';
  } else if (!r.empty() && (r[0] == 'L' || r[0] == 'l')) {
    r[0] = r[0] == 'L' ? 'R' : 'r';
  }
  return r;
}

const std::vector<NameMap>& name_maps() {
  // Strings that the mirrored entries point at must outlive the maps; a deque never moves them.
  static std::deque<std::string> storage;
  static const std::vector<NameMap> maps = [] {
    struct Side2 {
      std::string_view name;
      bool leg;
      std::string_view role;
    };
    auto build =
        [](std::string_view naming, std::vector<NameEntry> central, std::vector<Side2> left) {
          NameMap m{naming, std::move(central)};
          for (const Side2& e : left) {
            m.entries.push_back({e.name, e.leg ? Where::kLeftLeg : Where::kLeftArm, e.role});
            storage.push_back(mirror(e.name));
            const std::string_view rname = storage.back();
            storage.push_back(mirror(e.role));
            const std::string_view rrole = storage.back();
            m.entries.push_back({rname, e.leg ? Where::kRightLeg : Where::kRightArm, rrole});
          }
          return m;
        };
    std::vector<NameMap> v;
    v.push_back(build("cmu-3dsmax",
                      {{"Hips", Where::kPelvis, "pelvis"},
                       {"LowerBack", Where::kSpine, "lower_back"},
                       {"Chest", Where::kSpine, "spine"},
                       {"Chest2", Where::kSpine, "chest"},
                       {"LowerNeck", Where::kSpine, "lower_neck"},
                       {"Neck", Where::kSpine, "upper_neck"},
                       {"Head", Where::kSpine, "head"}},
                      {{"LHipJoint", true, ""},
                       {"LeftHip", true, "left_hip"},
                       {"LeftKnee", true, "left_knee"},
                       {"LeftAnkle", true, "left_ankle"},
                       {"LeftToe", true, "left_toe"},
                       {"LeftCollar", false, "left_clavicle"},
                       {"LeftShoulder", false, "left_shoulder"},
                       {"LeftElbow", false, "left_elbow"},
                       {"LeftWrist", false, "left_wrist"},
                       {"LHand", false, ""},
                       {"LFingers", false, ""},
                       {"LThumb", false, ""}}));
    v.push_back(build("cmu-hips",
                      {{"Hips", Where::kPelvis, "pelvis"},
                       {"LowerBack", Where::kSpine, "lower_back"},
                       {"Spine", Where::kSpine, "spine"},
                       {"Spine1", Where::kSpine, "chest"},
                       {"Neck", Where::kSpine, "lower_neck"},
                       {"Neck1", Where::kSpine, "upper_neck"},
                       {"Head", Where::kSpine, "head"}},
                      {{"LHipJoint", true, ""},
                       {"LeftUpLeg", true, "left_hip"},
                       {"LeftLeg", true, "left_knee"},
                       {"LeftFoot", true, "left_ankle"},
                       {"LeftToeBase", true, "left_toe"},
                       {"LeftShoulder", false, "left_clavicle"},
                       {"LeftArm", false, "left_shoulder"},
                       {"LeftForeArm", false, "left_elbow"},
                       {"LeftHand", false, "left_wrist"},
                       {"LeftFingerBase", false, ""},
                       {"LeftHandIndex1", false, ""},
                       {"LThumb", false, ""}}));
    v.push_back(build("bandai",
                      {{"joint_Root", Where::kAbove, ""},
                       {"Hips", Where::kPelvis, "pelvis"},
                       {"Spine", Where::kSpine, "lower_back"},
                       {"Chest", Where::kSpine, "chest"},
                       {"Neck", Where::kSpine, "lower_neck"},
                       {"Head", Where::kSpine, "head"}},
                      {{"UpperLeg_L", true, "left_hip"},
                       {"LowerLeg_L", true, "left_knee"},
                       {"Foot_L", true, "left_ankle"},
                       {"Toes_L", true, "left_toe"},
                       {"Shoulder_L", false, "left_clavicle"},
                       {"UpperArm_L", false, "left_shoulder"},
                       {"LowerArm_L", false, "left_elbow"},
                       {"Hand_L", false, "left_wrist"}}));
    v.push_back(build("mixamo",
                      {{"Hips", Where::kPelvis, "pelvis"},
                       {"Spine", Where::kSpine, "lower_back"},
                       {"Spine1", Where::kSpine, "spine"},
                       {"Spine2", Where::kSpine, "chest"},
                       {"Neck", Where::kSpine, "lower_neck"},
                       {"Head", Where::kSpine, "head"},
                       {"HeadTop_End", Where::kSpine, ""}},
                      {{"LeftUpLeg", true, "left_hip"},
                       {"LeftLeg", true, "left_knee"},
                       {"LeftFoot", true, "left_ankle"},
                       {"LeftToeBase", true, "left_toe"},
                       {"LeftToe_End", true, ""},
                       {"LeftShoulder", false, "left_clavicle"},
                       {"LeftArm", false, "left_shoulder"},
                       {"LeftForeArm", false, "left_elbow"},
                       {"LeftHand", false, "left_wrist"}}));
    v.push_back(build("locoid",
                      {{"pelvis", Where::kPelvis, "pelvis"},
                       {"lower_back", Where::kSpine, "lower_back"},
                       {"spine", Where::kSpine, "spine"},
                       {"chest", Where::kSpine, "chest"},
                       {"lower_neck", Where::kSpine, "lower_neck"},
                       {"upper_neck", Where::kSpine, "upper_neck"},
                       {"head", Where::kSpine, "head"}},
                      {{"left_hip", true, "left_hip"},
                       {"left_knee", true, "left_knee"},
                       {"left_ankle", true, "left_ankle"},
                       {"left_toe", true, "left_toe"},
                       {"left_clavicle", false, "left_clavicle"},
                       {"left_shoulder", false, "left_shoulder"},
                       {"left_elbow", false, "left_elbow"},
                       {"left_wrist", false, "left_wrist"}}));
    return v;
  }();
  return maps;
}

// Drops a namespace prefix ("mixamorig:LeftArm" -> "LeftArm").
std::string_view bare(std::string_view name) {
  const auto pos = name.rfind(':');
  return pos == std::string_view::npos ? name : name.substr(pos + 1);
}

const NameEntry* lookup(const NameMap& map, std::string_view name) {
  const std::string_view b = bare(name);
  for (const NameEntry& e : map.entries)
    if (iequals(e.name, b)) return &e;
  return nullptr;
}

const NameMap* recognise(const Skeleton& s) {
  const NameMap* best = nullptr;
  int best_hits = 0;
  for (const NameMap& m : name_maps()) {
    int hits = 0;
    for (const Joint& j : s.joints()) hits += lookup(m, j.name) ? 1 : 0;
    // A style is recognised when at least half of the skeleton's joints are in it (fingers are
    // mostly not listed); the style with the most names wins.
    if (hits > best_hits && 2 * hits >= s.size()) {
      best = &m;
      best_hits = hits;
    }
  }
  return best;
}

Side pattern_side(std::string_view full) {
  const std::string_view n = bare(full);
  std::string lower(n);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto starts = [&](std::string_view p) { return lower.rfind(p, 0) == 0; };
  auto ends = [&](std::string_view p) {
    return lower.size() >= p.size() && lower.compare(lower.size() - p.size(), p.size(), p) == 0;
  };
  if (starts("left") || ends("left") || starts("l_") || starts("l.") || ends("_l") || ends(".l"))
    return Side::kLeft;
  if (starts("right") || ends("right") || starts("r_") || starts("r.") || ends("_r") || ends(".r"))
    return Side::kRight;
  if (n.size() >= 2 && std::isupper(static_cast<unsigned char>(n[1]))) {
    if (n[0] == 'L') return Side::kLeft;
    if (n[0] == 'R') return Side::kRight;
  }
  return Side::kNone;
}

struct Context {
  const Skeleton& s;
  const Motion* motion;
  const NameMap* map;
  std::vector<Eigen::Vector3d> rest_p;  // rest pose world positions (identity rotations)

  Side name_side(int j) const {
    if (map) {
      if (const NameEntry* e = lookup(*map, s.joint(j).name)) {
        if (e->where == Where::kLeftLeg || e->where == Where::kLeftArm) return Side::kLeft;
        if (e->where == Where::kRightLeg || e->where == Where::kRightArm) return Side::kRight;
        return Side::kNone;
      }
    }
    return pattern_side(s.joint(j).name);
  }

  // Majority of the sides named in the subtree of j.
  Side subtree_side(int j) const {
    int left = 0, right = 0;
    std::vector<int> stack = {j};
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      const Side side = name_side(k);
      left += side == Side::kLeft;
      right += side == Side::kRight;
      for (int c : s.children(k)) stack.push_back(c);
    }
    if (left > right) return Side::kLeft;
    if (right > left) return Side::kRight;
    return Side::kNone;
  }

  int subtree_size(int j) const {
    int n = 1;
    for (int c : s.children(j)) n += subtree_size(c);
    return n;
  }

  // Mean rest-pose x of a subtree (the character's left is +X).
  double subtree_x(int j) const {
    double sum = 0;
    int n = 0;
    std::vector<int> stack = {j};
    while (!stack.empty()) {
      const int k = stack.back();
      stack.pop_back();
      sum += rest_p[static_cast<std::size_t>(k)].x();
      ++n;
      for (int c : s.children(k)) stack.push_back(c);
    }
    return sum / n;
  }

  bool carries_no_data(int j) const {
    const Joint& joint = s.joint(j);
    if (joint.channels.empty()) return true;
    if (!motion || motion->frames() == 0) return joint.offset.norm() == 0.0;
    const int c0 = s.first_channel(j);
    for (std::size_t i = 0; i < joint.channels.size(); ++i) {
      const auto col = motion->values.col(c0 + static_cast<int>(i));
      if (is_rotation(joint.channels[i])) {
        if (col.cwiseAbs().maxCoeff() > 1e-9) return false;
      } else if (col.maxCoeff() - col.minCoeff() > 1e-9) {
        return false;
      }
    }
    return true;
  }
};

void drop_subtree(const Skeleton& s, int j, const std::string& reason, ChainAssignment& out) {
  out.dropped.push_back({j, reason});
  for (int c : s.children(j)) drop_subtree(s, c, reason, out);
}

// Follows a limb from `first` down through single-child joints; everything below the last joint
// is dropped. Then sheds data-less joints, pelvis side first, while longer than 4.
std::vector<int> limb(const Context& ctx, int first, std::string_view what, ChainAssignment& out) {
  std::vector<int> chain = {first};
  while (ctx.s.children(chain.back()).size() == 1) chain.push_back(ctx.s.children(chain.back())[0]);
  for (int c : ctx.s.children(chain.back()))
    drop_subtree(ctx.s,
                 c,
                 "below " + ctx.s.joint(chain.back()).name + ", the end of the " +
                     std::string(what) + " (fingers/toes)",
                 out);
  for (std::size_t i = 0; i < chain.size() && chain.size() > 4;) {
    if (ctx.carries_no_data(chain[i])) {
      out.dropped.push_back(
          {chain[i], "carries no data (connector in the " + std::string(what) + ")"});
      chain.erase(chain.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  if (chain.size() != 4)
    out.warnings.push_back(std::string(what) + " has " + std::to_string(chain.size()) +
                           " joints (canonical: 4)");
  return chain;
}

// Orders two sided candidates as (right, left); falls back to the rest pose.
std::pair<int, int> right_left(
    const Context& ctx, int a, int b, std::string_view what, ChainAssignment& out) {
  const Side sa = ctx.subtree_side(a), sb = ctx.subtree_side(b);
  if (sa == Side::kRight && sb != Side::kRight) return {a, b};
  if (sa == Side::kLeft && sb != Side::kLeft) return {b, a};
  if (sb == Side::kLeft) return {a, b};
  if (sb == Side::kRight) return {b, a};
  out.warnings.push_back(std::string(what) +
                         ": sides not named, chosen from the rest pose (left = +X)");
  return ctx.subtree_x(a) < ctx.subtree_x(b) ? std::pair{a, b} : std::pair{b, a};
}

}  // namespace

std::optional<std::string> canonical_role(std::string_view naming, std::string_view joint_name) {
  for (const NameMap& m : name_maps())
    if (m.naming == naming)
      if (const NameEntry* e = lookup(m, joint_name)) return std::string(e->role);
  return std::nullopt;
}

ChainAssignment assign_chains(const Skeleton& s, const Motion* motion) {
  if (s.size() == 0)
    throw std::invalid_argument("assign_chains: expected a skeleton, got no joints");
  if (motion && motion->values.cols() != s.channel_count())
    throw std::invalid_argument("assign_chains: expected a motion with " +
                                std::to_string(s.channel_count()) + " channels, got " +
                                std::to_string(motion->values.cols()));
  Context ctx{s, motion, recognise(s), {}};
  ctx.rest_p.resize(static_cast<std::size_t>(s.size()));
  for (int j = 0; j < s.size(); ++j) {
    const Joint& joint = s.joint(j);
    ctx.rest_p[static_cast<std::size_t>(j)] =
        joint.parent < 0
            ? joint.offset
            : Eigen::Vector3d(ctx.rest_p[static_cast<std::size_t>(joint.parent)] + joint.offset);
  }
  ChainAssignment out;
  if (ctx.map) out.naming = std::string(ctx.map->naming);

  // Pelvis.
  int p = 0;
  while (s.children(p).size() == 1) {
    out.dropped.push_back({p,
                           ctx.carries_no_data(p)
                               ? "above the pelvis; static, carries no data"
                               : "above the pelvis; WARNING: it moves, its motion is in no chain"});
    if (!ctx.carries_no_data(p))
      out.warnings.push_back(s.joint(p).name + " above the pelvis carries motion");
    p = s.children(p)[0];
  }
  if (s.children(p).size() < 3)
    throw std::invalid_argument(
        "assign_chains: expected a pelvis with 3 or more children (two legs and the spine), got '" +
        s.joint(p).name + "' with " + std::to_string(s.children(p).size()) +
        " (hint: is this a human skeleton with a single root?)");
  out.pelvis = p;

  // Spine: the largest subtree. Legs: a left and a right among the rest.
  std::vector<int> kids = s.children(p);
  std::stable_sort(kids.begin(), kids.end(), [&](int a, int b) {
    return ctx.subtree_size(a) > ctx.subtree_size(b);
  });
  const int spine_first = kids[0];
  std::vector<int> rest(kids.begin() + 1, kids.end());
  int leg_a = -1, leg_b = -1;
  for (int c : rest) {
    const Side side = ctx.subtree_side(c);
    if (side == Side::kLeft && leg_a < 0) leg_a = c;
    if (side == Side::kRight && leg_b < 0) leg_b = c;
  }
  if (leg_a < 0 || leg_b < 0) {
    leg_a = rest[0];  // the two largest remaining
    leg_b = rest[1];
  }
  for (int c : rest)
    if (c != leg_a && c != leg_b) drop_subtree(s, c, "extra branch at the pelvis", out);
  const auto [right_leg, left_leg] = right_left(ctx, leg_a, leg_b, "legs", out);
  out.chains[0] = limb(ctx, right_leg, "right leg", out);
  out.chains[1] = limb(ctx, left_leg, "left leg", out);

  // Spine down to the arm branch, then on to the head.
  std::vector<int>& spine = out.chains[2];
  int j = spine_first;
  int right_arm = -1, left_arm = -1;
  while (true) {
    spine.push_back(j);
    const std::vector<int>& ch = s.children(j);
    if (ch.empty()) break;
    if (ch.size() == 1) {
      j = ch[0];
      continue;
    }
    if (right_arm >= 0) {
      for (int c : ch) drop_subtree(s, c, "below " + s.joint(j).name + ", the head", out);
      break;
    }
    // The arm branch: sided children are arms; the largest unsided one continues the spine.
    std::vector<int> sided, unsided;
    for (int c : ch) (ctx.subtree_side(c) == Side::kNone ? unsided : sided).push_back(c);
    if (sided.size() < 2) {
      // No names: the two largest subtrees are the arms, the smallest continues (neck/head).
      std::vector<int> by_size = ch;
      std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) {
        return ctx.subtree_size(a) > ctx.subtree_size(b);
      });
      sided = {by_size[0], by_size[1]};
      unsided.assign(by_size.begin() + 2, by_size.end());
    }
    std::tie(right_arm, left_arm) = right_left(ctx, sided[0], sided[1], "arms", out);
    for (std::size_t k = 2; k < sided.size(); ++k)
      drop_subtree(s, sided[k], "extra branch at " + s.joint(j).name, out);
    if (unsided.empty()) break;
    std::stable_sort(unsided.begin(), unsided.end(), [&](int a, int b) {
      return ctx.subtree_size(a) > ctx.subtree_size(b);
    });
    for (std::size_t k = 1; k < unsided.size(); ++k)
      drop_subtree(s, unsided[k], "extra branch at " + s.joint(j).name, out);
    j = unsided[0];
  }
  if (right_arm < 0)
    throw std::invalid_argument("assign_chains: expected the spine from '" +
                                s.joint(spine_first).name +
                                "' to branch into two arms, got no branch (hint: is the largest "
                                "subtree of the pelvis the upper body?)");
  while (spine.size() > 1 && s.children(spine.back()).empty() &&
         ctx.carries_no_data(spine.back())) {
    out.dropped.push_back({spine.back(), "end joint of the spine; carries no data"});
    spine.pop_back();
  }
  out.chains[3] = limb(ctx, right_arm, "right arm", out);
  out.chains[4] = limb(ctx, left_arm, "left arm", out);

  // Cross-check against the name map.
  if (ctx.map) {
    for (Chain c : kAllChains) {
      for (int k : out.chain(c)) {
        const NameEntry* e = lookup(*ctx.map, s.joint(k).name);
        if (e && static_cast<int>(e->where) - 2 != static_cast<int>(c))
          out.warnings.push_back(s.joint(k).name + " is in the " + std::string(to_string(c)) +
                                 " by topology but not by the " + out.naming + " name map");
      }
    }
  }
  std::sort(out.dropped.begin(),
            out.dropped.end(),
            [](const DroppedJoint& a, const DroppedJoint& b) { return a.joint < b.joint; });
  return out;
}

UnitsEstimate estimate_units(const Skeleton& s, const Motion& motion, const ChainAssignment& ch) {
  std::vector<int> leg_joints = ch.chain(Chain::kRightLeg);
  leg_joints.insert(
      leg_joints.end(), ch.chain(Chain::kLeftLeg).begin(), ch.chain(Chain::kLeftLeg).end());
  auto height = [&](const Pose& pose) {
    double lowest = INFINITY;
    for (int j : leg_joints) {
      lowest = std::min(lowest, pose.world_p[static_cast<std::size_t>(j)].y());
      if (s.joint(j).end_site)
        lowest = std::min(lowest, pose.end_site_p[static_cast<std::size_t>(j)].y());
    }
    return pose.world_p[static_cast<std::size_t>(ch.pelvis)].y() - lowest;
  };
  std::vector<double> h;
  if (motion.frames() == 0) {
    Eigen::VectorXd rest = Eigen::VectorXd::Zero(s.channel_count());
    for (int j = 0; j < s.size(); ++j)
      for (std::size_t i = 0; i < s.joint(j).channels.size(); ++i)
        if (!is_rotation(s.joint(j).channels[i]))
          rest[s.first_channel(j) + static_cast<int>(i)] =
              s.joint(j).offset[channel_axis(s.joint(j).channels[i])];
    h.push_back(height(forward_kinematics(s, rest)));
  } else {
    const int n = std::min(200, motion.frames());
    for (int k = 0; k < n; ++k) {
      const int f =
          n == 1 ? 0
                 : static_cast<int>((static_cast<long long>(k) * (motion.frames() - 1)) / (n - 1));
      h.push_back(height(forward_kinematics(s, motion, f)));
    }
  }
  std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(h.size() / 2), h.end());
  UnitsEstimate u;
  u.hip_height = h[h.size() / 2];
  static constexpr std::array<std::pair<std::string_view, double>, 6> kUnits = {
      {{"m", 1.0},
       {"cm", 0.01},
       {"mm", 0.001},
       {"inch", 0.0254},
       {"foot", 0.3048},
       {"cmu", 0.0254 / 0.45}}};
  double best = INFINITY;
  if (u.hip_height > 0 && std::isfinite(u.hip_height)) {
    for (const auto& [name, m] : kUnits) {
      const double d = std::abs(std::log(u.hip_height * m / 0.9));
      if (d < best) {
        best = d;
        u.unit = std::string(name);
        u.meters_per_unit = m;
      }
    }
  }
  return u;
}

}  // namespace locoid
