// Any person's BVH onto the SMPL-X skeleton (retarget.h says how and why).
#include "arflow/retarget.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "arflow/rotation.h"
#include "files.h"

namespace arflow {

namespace {

// The body joints a convention names; the rest of SMPL-X (fingers, jaw, eyes) keeps its rest pose.
constexpr const char* kBody[] = {"pelvis",     "left_hip",      "right_hip",      "spine1",      "left_knee",
                                 "right_knee", "spine2",        "left_ankle",     "right_ankle", "spine3",
                                 "left_foot",  "right_foot",    "neck",           "left_collar", "right_collar",
                                 "head",       "left_shoulder", "right_shoulder", "left_elbow",  "right_elbow",
                                 "left_wrist", "right_wrist"};
// Without these a pose is not a body: refused, naming the missing ones.
constexpr const char* kRequired[] = {"pelvis",      "left_hip",    "right_hip",     "left_knee",      "right_knee",
                                     "left_ankle",  "right_ankle", "left_shoulder", "right_shoulder", "left_elbow",
                                     "right_elbow", "left_wrist",  "right_wrist"};

struct Convention {
  const char* name;
  // SMPL-X body joint -> the convention's name, kBody's order ("" where the convention has none).
  std::vector<std::string> names;
};

// Left-side names with "Left"/"L" and right with "Right"/"R", as each convention writes them.
const std::vector<Convention>& conventions() {
  static const std::vector<Convention> all = {
      {"CMU (cgspeed)", {"Hips",        "LeftUpLeg",    "RightUpLeg",    "LowerBack", "LeftLeg",     "RightLeg",
                         "Spine",       "LeftFoot",     "RightFoot",     "Spine1",    "LeftToeBase", "RightToeBase",
                         "Neck1",       "LeftShoulder", "RightShoulder", "Head",      "LeftArm",     "RightArm",
                         "LeftForeArm", "RightForeArm", "LeftHand",      "RightHand"}},
      {"Mixamo", {"Hips",        "LeftUpLeg",    "RightUpLeg",    "Spine",    "LeftLeg",     "RightLeg",
                  "Spine1",      "LeftFoot",     "RightFoot",     "Spine2",   "LeftToeBase", "RightToeBase",
                  "Neck",        "LeftShoulder", "RightShoulder", "Head",     "LeftArm",     "RightArm",
                  "LeftForeArm", "RightForeArm", "LeftHand",      "RightHand"}},
      {"Biovision / Motion Analysis",
       {"Hips",      "LeftHip",    "RightHip",    "Ab",        "LeftKnee",     "RightKnee",
        "Chest",     "LeftAnkle",  "RightAnkle",  "Chest2",    "LeftToes",     "RightToes",
        "Neck",      "LeftCollar", "RightCollar", "Head",      "LeftShoulder", "RightShoulder",
        "LeftElbow", "RightElbow", "LeftWrist",   "RightWrist"}},
      {"SMPL (L_Hip)", {"Pelvis",     "L_Hip",      "R_Hip",   "Spine1",  "L_Knee",  "R_Knee",   "Spine2",   "L_Ankle",
                        "R_Ankle",    "Spine3",     "L_Foot",  "R_Foot",  "Neck",    "L_Collar", "R_Collar", "Head",
                        "L_Shoulder", "R_Shoulder", "L_Elbow", "R_Elbow", "L_Wrist", "R_Wrist"}},
      {"SMPL-X names", std::vector<std::string>(std::begin(kBody), std::end(kBody))},
  };
  return all;
}

// The SMPL-X joint of a name, or -1 (joint_index refuses unknown names).
int smplx_joint(const std::string& name) {
  for (int j = 0; j < kNumJoints; ++j)
    if (name == kJointNames[size_t(j)]) return j;
  return -1;
}

// "mixamorig:LeftArm" -> "leftarm": a namespace prefix dropped, case ignored.
std::string key_of(const std::string& name) {
  std::string k = name.substr(name.find(':') == std::string::npos ? 0 : name.find(':') + 1);
  for (char& c : k) c = char(std::tolower(static_cast<unsigned char>(c)));
  return k;
}

bool is_ancestor(const BvhClip& clip, int ancestor, int joint) {
  for (int j = clip.joints[size_t(joint)].parent; j >= 0; j = clip.joints[size_t(j)].parent)
    if (j == ancestor) return true;
  return false;
}

// SMPL-X joint -> file joint index (-1: none), for one convention plus the user's map.
std::vector<int> place(const BvhClip& clip, const Convention& convention,
                       const std::map<std::string, std::string>& map) {
  std::map<std::string, int> by_key;
  for (int i = 0; i < int(clip.joints.size()); ++i) by_key.emplace(key_of(clip.joints[size_t(i)].name), i);
  std::vector<int> source(kNumJoints, -1);
  for (size_t b = 0; b < std::size(kBody); ++b) {
    const auto found = by_key.find(key_of(convention.names[b]));
    if (!convention.names[b].empty() && found != by_key.end()) source[size_t(joint_index(kBody[b]))] = found->second;
  }
  for (const auto& [smplx, file] : map) {
    const auto found = by_key.find(key_of(file));
    source[size_t(joint_index(smplx))] = found == by_key.end() ? -1 : found->second;
  }
  return source;
}

// The nearest placed SMPL-X ancestor of j, or -1.
int placed_ancestor(const std::vector<int>& source, int j) {
  for (int a = kParents[size_t(j)]; a >= 0; a = kParents[size_t(a)])
    if (source[size_t(a)] >= 0) return a;
  return -1;
}

// Whether every placed joint's nearest placed ancestor is its ancestor in the file too, and no file
// joint is taken twice: a table whose names mean other joints in this file fails here.
bool consistent(const BvhClip& clip, const std::vector<int>& source) {
  std::set<int> taken;
  for (int j = 0; j < kNumJoints; ++j) {
    if (source[size_t(j)] < 0) continue;
    if (!taken.insert(source[size_t(j)]).second) return false;
    const int a = placed_ancestor(source, j);
    if (a >= 0 && !is_ancestor(clip, source[size_t(a)], source[size_t(j)])) return false;
  }
  return true;
}

struct Placement {
  const Convention* convention = nullptr;
  std::vector<int> source;
};

Placement choose_placement(const BvhClip& clip, const std::map<std::string, std::string>& map,
                           const std::string& where) {
  for (const auto& [smplx, file] : map) {
    if (smplx_joint(smplx) < 0) fail(where, "the map names '" + smplx + "', which is not an SMPL-X joint");
    bool present = false;
    for (const auto& j : clip.joints) present = present || key_of(j.name) == key_of(file);
    if (!present) fail(where, "the map gives '" + file + "' for " + smplx + ", and the file has no such joint");
  }
  Placement best;
  int best_count = -1;
  for (const auto& c : conventions()) {
    auto source = place(clip, c, map);
    if (!consistent(clip, source)) continue;
    const int count = int(std::count_if(source.begin(), source.end(), [](int s) { return s >= 0; }));
    if (count > best_count) best = {&c, source}, best_count = count;
  }
  if (best.convention == nullptr)
    fail(where, "no joint convention fits this hierarchy (CMU, Mixamo, Biovision, SMPL): give a joint map (MAP.json)");
  std::string missing;
  for (const char* name : kRequired)
    if (best.source[size_t(joint_index(name))] < 0) missing += (missing.empty() ? "" : ", ") + std::string(name);
  if (best.source[size_t(joint_index("head"))] < 0 && best.source[size_t(joint_index("neck"))] < 0)
    missing += (missing.empty() ? "" : ", ") + std::string("head (or neck)");
  if (!missing.empty()) {
    std::string names;
    for (const auto& j : clip.joints) names += (names.empty() ? "" : " ") + j.name;
    fail(where, "cannot place the SMPL-X joints " + missing + " (closest convention: " + best.convention->name +
                    "; the file's joints: " + names.substr(0, 400) + "): give a joint map (MAP.json)");
  }
  return best;
}

// The signed axis nearest to v: e.g. (0.1, 0.9, -0.2) -> (0, 1, 0), "+y".
std::pair<torch::Tensor, std::string> snapped(const torch::Tensor& v) {
  const auto a = v.abs();
  const int64_t i = a.argmax().item<int64_t>();
  const double sign = v[i].item<double>() >= 0 ? 1 : -1;
  auto axis = torch::zeros({3}, torch::kFloat64);
  axis[i] = sign;
  return {axis, std::string(sign > 0 ? "+" : "-") + char('x' + i)};
}

// The smallest rotation turning unit a onto unit b: [3,3] (Rodrigues; a half turn about any normal).
torch::Tensor rotation_between(const torch::Tensor& a, const torch::Tensor& b) {
  auto axis = torch::cross(a, b, 0);
  const double s = axis.norm().item<double>(), c = torch::dot(a, b).item<double>();
  if (s < 1e-9) {
    if (c > 0) return torch::eye(3, torch::kFloat64);
    auto normal = torch::cross(a,
                               std::abs(a[0].item<double>()) < 0.9 ? torch::tensor({1.0, 0.0, 0.0}, torch::kFloat64)
                                                                   : torch::tensor({0.0, 1.0, 0.0}, torch::kFloat64),
                               0);
    return axis_angle_to_matrix(normal / normal.norm() * M_PI);
  }
  return axis_angle_to_matrix(axis / s * std::atan2(s, c));
}

// SMPL-X's primary child of each joint (the bone whose direction its rotation is fitted to): the
// spine for the pelvis, the neck for spine3, the middle finger for a wrist; -1 for leaves.
int primary_child(int j) {
  static const std::map<std::string, std::string> chosen = {{"pelvis", "spine1"},
                                                            {"spine3", "neck"},
                                                            {"left_wrist", "left_middle1"},
                                                            {"right_wrist", "right_middle1"},
                                                            {"head", ""}};
  const auto it = chosen.find(kJointNames[size_t(j)]);
  if (it != chosen.end()) return it->second.empty() ? -1 : joint_index(it->second);
  for (int c = 0; c < kNumJoints; ++c)
    if (kParents[size_t(c)] == j) return c;
  return -1;
}

struct Unit {
  const char* name;
  double metres;
};

// The nearest common unit to a scale found from the legs (log distance).
Unit nearest_unit(double metres_per_unit) {
  static const Unit units[] = {{"metres", 1},
                               {"centimetres", 0.01},
                               {"millimetres", 0.001},
                               {"inches", 0.0254},
                               {"CMU units (1/0.45 inch)", 0.0254 / 0.45}};
  const Unit* best = &units[0];
  for (const auto& u : units)
    if (std::abs(std::log(metres_per_unit / u.metres)) < std::abs(std::log(metres_per_unit / best->metres))) best = &u;
  return *best;
}

// rotations [T,55,3,3] local, translation [T,3] at fps_in -> at fps_out: slerp and lerp.
std::pair<torch::Tensor, torch::Tensor> resampled(const torch::Tensor& rotations, const torch::Tensor& translation,
                                                  double fps_in, double fps_out) {
  const int64_t T = rotations.size(0);
  if (std::abs(fps_in - fps_out) < 1e-9) return {rotations, translation};
  const int64_t n = int64_t(std::floor(double(T - 1) * fps_out / fps_in + 1e-9)) + 1;
  auto u = torch::arange(n, torch::kFloat64) * (fps_in / fps_out);  // source frame of each output frame
  auto i0 = u.floor().clamp_max(double(T - 1)).to(torch::kLong), i1 = (i0 + 1).clamp_max(T - 1);
  auto w = (u - i0.to(torch::kFloat64)).clamp(0, 1);  // [n]
  auto q = matrix_to_quaternion(rotations);           // [T,55,4]
  auto mixed = slerp(q.index_select(0, i0), q.index_select(0, i1), w.unsqueeze(1).expand({n, kNumJoints}));
  auto t = translation.index_select(0, i0) * (1 - w).unsqueeze(1) + translation.index_select(0, i1) * w.unsqueeze(1);
  return {axis_angle_to_matrix(quaternion_to_axis_angle(mixed)), t};
}

}  // namespace

std::string RetargetReport::describe() const {
  std::ostringstream out;
  out << "retargeted to SMPL-X: " << convention << " joint names, " << mapped.size() << " joints placed";
  out << "; unit " << unit << " (" << metres_per_unit << " m per unit, from the legs; rest height " << height_m
      << " m)";
  out << "; up " << up_axis << ", facing " << forward_axis << "; " << frames_in << " frames at " << fps_in << " fps -> "
      << frames_out << " at " << fps_out << " fps";
  if (!unused.empty()) {
    out << "; not used:";
    for (size_t i = 0; i < unused.size() && i < 12; ++i) out << " " << unused[i];
    if (unused.size() > 12) out << " and " << unused.size() - 12 << " more";
  }
  return out.str();
}

std::map<std::string, std::string> read_retarget_map(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file_bytes(path));
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) fail(path, "a map is a JSON object {\"smplx_joint\": \"file joint\", ...}");
  std::map<std::string, std::string> map;
  for (const auto& [key, value] : j.items()) {
    if (!value.is_string()) fail(path, "the value of '" + key + "' is not a joint name (a string)");
    if (smplx_joint(key) < 0) fail(path, "'" + key + "' is not an SMPL-X joint (pelvis, left_hip, ... as kJointNames)");
    map[key] = value.get<std::string>();
  }
  return map;
}

Retargeted retarget_bvh(const BvhClip& clip, const Skeleton& skeleton, const RetargetOptions& options,
                        const std::string& where) {
  if (!(options.fps > 0 && options.fps <= 1000)) fail_field("fps", "must be in (0, 1000]");
  const Placement placement = choose_placement(clip, options.map, where);
  const auto& source = placement.source;
  auto at = [&](const char* name) { return source[size_t(joint_index(name))]; };
  const BvhPose pose = bvh_forward_kinematics(clip);
  const auto& rest = pose.rest_positions;                            // [J,3]
  const auto smplx_rest = skeleton.rest_joints.to(torch::kFloat64);  // [55,3]

  // Axes: up from the feet to the head, the person's left from the right hip to the left.
  const int top = at("head") >= 0 ? at("head") : at("neck");
  auto feet = (rest[at("left_ankle")] + rest[at("right_ankle")]) / 2;
  auto [up, up_name] = snapped(rest[top] - feet);
  auto side = rest[at("left_hip")] - rest[at("right_hip")];
  side = side - torch::dot(side, up) * up;
  auto [left, left_name] = snapped(side);
  if (left_name.substr(1) == up_name.substr(1))
    fail(where, "cannot tell the person's left from the hips (the rest pose's hips lie along the up axis)");
  auto forward = torch::cross(left, up, 0);
  auto A = torch::stack({left, up, forward});  // file axes -> SMPL-X's: x left, y up, z forward
  const std::string forward_name = snapped(forward).second;

  // Scale: SMPL-X's legs over the file's.
  auto leg = [](const torch::Tensor& p, int hip, int knee, int ankle) {
    return ((p[knee] - p[hip]).norm() + (p[ankle] - p[knee]).norm()).item<double>();
  };
  const double legs_file = leg(rest, at("left_hip"), at("left_knee"), at("left_ankle")) +
                           leg(rest, at("right_hip"), at("right_knee"), at("right_ankle"));
  const double legs_smplx =
      leg(smplx_rest, joint_index("left_hip"), joint_index("left_knee"), joint_index("left_ankle")) +
      leg(smplx_rest, joint_index("right_hip"), joint_index("right_knee"), joint_index("right_ankle"));
  if (!(legs_file > 0)) fail(where, "the legs have no length in the rest pose (all OFFSETs 0?)");
  const double scale = legs_smplx / legs_file;

  // World rotations of SMPL-X's joints [T,55,3,3]: the source joint's, in SMPL-X's axes, times the
  // rest correction; unplaced joints follow their parent.
  const int64_t T = clip.values.size(0);
  auto G = torch::matmul(torch::matmul(A, pose.rotations), A.t());  // [T,J,3,3]
  auto rest_smplx_axes = torch::matmul(rest, A.t());                // [J,3]
  std::vector<torch::Tensor> world(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    const int s = source[size_t(j)];
    if (s < 0) {
      world[size_t(j)] = j == 0 ? torch::eye(3, torch::kFloat64).expand({T, 3, 3}) : world[size_t(kParents[size_t(j)])];
      continue;
    }
    // The bone to the next placed joint down the chain, and the source joint that carries it: the
    // parent of that joint in the file (CMU's Neck1 hangs from Neck, an unplaced joint with its own
    // rotation, not from Spine1). The root keeps its own rotation: the axes already align it.
    auto correction = torch::eye(3, torch::kFloat64);
    int carrier = s;
    for (int c = primary_child(j); j != 0 && c >= 0; c = primary_child(c)) {
      if (source[size_t(c)] < 0) continue;
      auto d_file = rest_smplx_axes[source[size_t(c)]] - rest_smplx_axes[s];
      auto d_smplx = smplx_rest[c] - smplx_rest[j];
      if (d_file.norm().item<double>() < 1e-9 || d_smplx.norm().item<double>() < 1e-9) continue;
      correction = rotation_between(d_smplx / d_smplx.norm(), d_file / d_file.norm());
      carrier = clip.joints[size_t(source[size_t(c)])].parent;
      break;
    }
    world[size_t(j)] = torch::matmul(G.select(1, carrier), correction);
  }
  auto rotations = torch::empty({T, kNumJoints, 3, 3}, torch::kFloat64);
  for (int j = 0; j < kNumJoints; ++j) {
    const int p = kParents[size_t(j)];
    rotations.select(1, j).copy_(p < 0 ? world[size_t(j)]
                                       : torch::matmul(world[size_t(p)].transpose(-1, -2), world[size_t(j)]));
  }
  // The root's path in metres, SMPL-X's axes; transl = pelvis world position - rest pelvis.
  auto root = torch::matmul(pose.positions.select(1, at("pelvis")), A.t()) * scale;  // [T,3]
  auto translation = root - smplx_rest[0];

  const double fps_in = 1.0 / clip.frame_time_s;
  std::tie(rotations, translation) = resampled(rotations, translation, fps_in, options.fps);
  // Ground. The source's lowest foot joint over its own floor, frame by frame (metres, at the output
  // rate), and ours: where the source stands (within 5 cm of its floor) ours should stand as high.
  // SMPL-X's legs match the subject's in sum, not thigh, shin and foot each, so the two differ by a
  // few cm as the pose changes; the height is set by the median over the standing frames, with the
  // floor at SMPL-X's rest height of its lowest foot joint above the soles.
  std::vector<int64_t> foot_ids = {joint_index("left_ankle"), joint_index("right_ankle"), joint_index("left_foot"),
                                   joint_index("right_foot")};
  std::vector<int64_t> source_feet;
  for (auto f : foot_ids)
    if (source[size_t(f)] >= 0) source_feet.push_back(source[size_t(f)]);
  auto source_low =
      std::get<0>(
          torch::matmul(pose.positions.index_select(1, torch::tensor(source_feet)), A.t()).select(-1, 1).min(1)) *
      scale;                                                                                         // [T]
  auto joints = forward_kinematics(skeleton, rotations, translation).joints;                         // [T',55,3]
  auto our_low = std::get<0>(joints.index_select(1, torch::tensor(foot_ids)).select(-1, 1).min(1));  // [T']
  {  // the source's at the output frames: linear between its frames
    auto u = (torch::arange(our_low.size(0), torch::kFloat64) * (fps_in / options.fps)).clamp_max(double(T - 1));
    auto i0 = u.floor().to(torch::kLong), i1 = (i0 + 1).clamp_max(T - 1);
    auto w = u - i0.to(torch::kFloat64);
    source_low = source_low.index_select(0, i0) * (1 - w) + source_low.index_select(0, i1) * w;
  }
  auto source_up = source_low - source_low.min();
  auto standing = source_up < 0.05;
  auto rest_feet_y = smplx_rest.index_select(0, torch::tensor(foot_ids)).select(-1, 1);
  const double sole = skeleton.source == "default" ? 0.0 : smplx_rest.select(1, 1).min().item<double>() - 0.02;
  const double lowest_rest = rest_feet_y.min().item<double>() - sole;  // the lowest foot joint above the soles
  translation.select(1, 1).add_((lowest_rest + source_up - our_low).masked_select(standing).median().item<double>());

  Retargeted out;
  out.person = torch::cat({matrix_to_axis_angle(rotations), translation.unsqueeze(1)}, 1).to(torch::kFloat32);
  check_motion(out.person, where);
  auto& r = out.report;
  r.convention = placement.convention->name;
  if (!options.map.empty()) r.convention += " + the given map";
  const Unit unit = nearest_unit(scale);
  r.unit = unit.name;
  r.metres_per_unit = scale;
  r.up_axis = up_name;
  r.forward_axis = forward_name;
  r.fps_in = fps_in;
  r.fps_out = options.fps;
  r.frames_in = T;
  r.frames_out = out.person.size(0);
  r.height_m = ((rest[top] - feet).norm() * scale).item<double>();
  std::vector<bool> used(clip.joints.size(), false);
  for (int j = 0; j < kNumJoints; ++j)
    if (source[size_t(j)] >= 0) {
      r.mapped.emplace_back(kJointNames[size_t(j)], clip.joints[size_t(source[size_t(j)])].name);
      used[size_t(source[size_t(j)])] = true;
    }
  for (size_t i = 0; i < used.size(); ++i)
    if (!used[i]) r.unused.push_back(clip.joints[i].name);
  return out;
}

}  // namespace arflow
