#include "arflow/bvh.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "arflow/retarget.h"
#include "arflow/rotation.h"
#include "files.h"

namespace arflow {

namespace {

constexpr double kDegrees = 180.0 / M_PI;

// Rotation about one axis ('X', 'Y' or 'Z') by angle [...] radians -> [...,3,3].
torch::Tensor axis_rotation(char axis, const torch::Tensor& angle) {
  auto c = angle.cos(), s = angle.sin(), one = torch::ones_like(angle), zero = torch::zeros_like(angle);
  std::vector<torch::Tensor> m;
  if (axis == 'X')
    m = {one, zero, zero, zero, c, -s, zero, s, c};
  else if (axis == 'Y')
    m = {c, zero, s, zero, one, zero, -s, zero, c};
  else
    m = {c, -s, zero, s, c, zero, zero, zero, one};
  auto sizes = angle.sizes().vec();
  sizes.insert(sizes.end(), {3, 3});
  return torch::stack(m, -1).reshape(sizes);
}

// Children of each joint in SMPL-X order.
std::vector<std::vector<int>> children_of() {
  std::vector<std::vector<int>> children(kNumJoints);
  for (int j = 1; j < kNumJoints; ++j) children[kParents[j]].push_back(j);
  return children;
}

void append_numbers(std::string& s, const double* v, int n) {
  char buf[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.6f", s.empty() || s.back() == '\n' || s.back() == ' ' ? "" : " ",
                  v[i] == 0 ? 0.0 : v[i]);
    s += buf;
  }
}

void append_joint(std::string& s, int j, const torch::TensorAccessor<double, 2>& offsets,
                  const std::vector<std::vector<int>>& children, int depth) {
  const std::string pad(2 * depth, ' ');
  s += pad + (j == 0 ? "ROOT " : "JOINT ") + kJointNames[j] + "\n" + pad + "{\n" + pad + "  OFFSET ";
  const double zero[3] = {0, 0, 0}, offset[3] = {offsets[j][0], offsets[j][1], offsets[j][2]};
  append_numbers(s, j == 0 ? zero : offset, 3);
  s += "\n" + pad +
       (j == 0 ? "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
               : "  CHANNELS 3 Zrotation Xrotation Yrotation\n");
  for (int child : children[j]) append_joint(s, child, offsets, children, depth + 1);
  if (children[j].empty()) {  // End Site: half the incoming bone, in its direction
    const double end[3] = {offset[0] / 2, offset[1] / 2, offset[2] / 2};
    s += pad + "  End Site\n" + pad + "  {\n" + pad + "    OFFSET ";
    append_numbers(s, end, 3);
    s += "\n" + pad + "  }\n";
  }
  s += pad + "}\n";
}

// Joints in the order the hierarchy lists them (depth first, children in SMPL-X order).
void depth_first(int j, const std::vector<std::vector<int>>& children, std::vector<int>& order) {
  order.push_back(j);
  for (int child : children[j]) depth_first(child, children, order);
}

}  // namespace

torch::Tensor rotation_from_euler(const torch::Tensor& angles_deg, const std::string& order) {
  TORCH_CHECK(angles_deg.size(-1) == 3 && order.size() == 3, "rotation_from_euler: [...,3] angles and 3 axes");
  auto radians = angles_deg / kDegrees;
  auto R = axis_rotation(order[0], radians.select(-1, 0));
  for (int i = 1; i < 3; ++i) R = torch::matmul(R, axis_rotation(order[i], radians.select(-1, i)));
  return R;
}

torch::Tensor euler_zxy_from_rotation(const torch::Tensor& R) {
  auto at = [&](int i, int j) { return R.select(-2, i).select(-1, j); };
  // R = Rz(a)Rx(b)Ry(c): row 2 = [-cos b sin c, sin b, cos b cos c], column 1 = [-sin a cos b, cos a cos b, sin b].
  auto cos_b = torch::hypot(at(2, 0), at(2, 2));
  auto b = torch::atan2(at(2, 1), cos_b);
  auto locked = cos_b < 1e-9;
  auto a = torch::where(locked, torch::atan2(at(1, 0), at(0, 0)), torch::atan2(-at(0, 1), at(1, 1)));
  auto c = torch::where(locked, torch::zeros_like(b), torch::atan2(-at(2, 0), at(2, 2)));
  return torch::stack({a, b, c}, -1) * kDegrees;
}

std::string bvh_text(const torch::Tensor& person_in, const Skeleton& skeleton, double fps) {
  auto person = check_motion(person_in, "bvh_text").data.to(torch::kFloat64);
  if (person.dim() != 3 || person.size(-1) != 3) fail("bvh_text", "needs one person [T,56,3]");
  const auto children = children_of();
  auto offsets = skeleton.offsets(torch::kFloat64).contiguous();
  std::string s = "HIERARCHY\n";
  append_joint(s, 0, offsets.accessor<double, 2>(), children, 0);

  const int64_t T = person.size(0);
  auto euler = euler_zxy_from_rotation(axis_angle_to_matrix(person.narrow(1, 0, kNumJoints))).contiguous();  // [T,55,3]
  auto root = (person.select(1, kTranslationRow) + offsets[0]).contiguous();                                 // [T,3]
  auto e = euler.accessor<double, 3>();
  auto r = root.accessor<double, 2>();
  std::vector<int> order;
  depth_first(0, children, order);
  char buf[64];
  std::snprintf(buf, sizeof buf, "MOTION\nFrames: %lld\nFrame Time: %.8f\n", (long long)T, 1.0 / fps);
  s += buf;
  s.reserve(s.size() + T * (3 + 3 * kNumJoints) * 11);
  for (int64_t t = 0; t < T; ++t) {
    const double pos[3] = {r[t][0], r[t][1], r[t][2]};
    append_numbers(s, pos, 3);
    for (int j : order) {
      const double angles[3] = {e[t][j][0], e[t][j][1], e[t][j][2]};
      append_numbers(s, angles, 3);
    }
    s += "\n";
  }
  return s;
}

void write_bvh(const std::string& path, const torch::Tensor& person, const Skeleton& skeleton, double fps) {
  write_file_atomic(path, bvh_text(person, skeleton, fps));
}

namespace {

// The text's whitespace-separated tokens, read one at a time from the text (no copy of the whole
// file as tokens: a 32 MiB body of one-character numbers would be 16M strings), with the line of each.
class Tokens {
 public:
  Tokens(const std::string& text, std::string where) : text_(text), where_(std::move(where)) {}

  [[noreturn]] void error(const std::string& what) {
    if (!done()) peek();  // the line of the token that is wrong
    fail(where_ + ":" + std::to_string(token_line_), what);
  }
  bool done() {
    skip_space();
    return at_ >= text_.size();
  }
  const std::string& peek() {
    if (!peeked_) {
      if (done()) {
        token_line_ = line_;
        fail(where_ + ":" + std::to_string(line_), "unexpected end of file");
      }
      const size_t from = at_;
      while (at_ < text_.size() && !is_space(text_[at_])) ++at_;
      token_.assign(text_, from, at_ - from);
      token_line_ = line_;
      peeked_ = true;
    }
    return token_;
  }
  std::string take() {
    std::string t = peek();
    peeked_ = false;
    return t;
  }
  void expect(const std::string& token) {
    if (peek() != token) error("expected '" + token + "', found '" + peek() + "'");
    peeked_ = false;
  }
  double number() {
    const std::string& t = peek();
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || !std::isfinite(v)) error("expected a number, found '" + t + "'");
    peeked_ = false;
    return v;
  }
  // The tokens left, counted without reading them as tokens (a peeked one included).
  size_t remaining() const {
    size_t count = peeked_ ? 1 : 0;
    bool in_token = false;
    for (size_t i = at_; i < text_.size(); ++i) {
      const bool space = is_space(text_[i]);
      if (!space && !in_token) ++count;
      in_token = !space;
    }
    return count;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
  void skip_space() {
    if (peeked_) return;
    for (; at_ < text_.size() && is_space(text_[at_]); ++at_)
      if (text_[at_] == '\n') ++line_;
  }

  const std::string& text_;
  std::string where_;
  size_t at_ = 0;
  int line_ = 1, token_line_ = 1;
  std::string token_;
  bool peeked_ = false;
};

// One joint's channels at every frame: its local rotation [T,3,3] (the rotation channels in the
// file's order; axes it does not rotate about: angle 0) and its position channels [T,3] (0 where it
// has none). values: [T, channels], the MOTION block.
std::pair<torch::Tensor, torch::Tensor> joint_channels(const BvhJoint& joint, const torch::Tensor& values) {
  const int64_t T = values.size(0);
  auto angles = torch::zeros({T, 3}, torch::kFloat64), position = torch::zeros({T, 3}, torch::kFloat64);
  std::string order;
  for (size_t i = 0; i < joint.channels.size(); ++i) {
    const char axis = joint.channels[i][0];
    auto column = values.select(1, joint.first_value + int(i));
    if (joint.channels[i].find("rotation") != std::string::npos) {
      angles.select(1, int(order.size())).copy_(column);
      order += axis;
    } else {
      position.select(1, axis - 'X').copy_(column);
    }
  }
  for (char axis : {'X', 'Y', 'Z'})
    if (order.size() < 3 && order.find(axis) == std::string::npos) order += axis;
  return {rotation_from_euler(angles, order), position};
}

constexpr int kMaxDepth = 64;  // SMPL-X is 15 deep; a limit keeps a hostile file from exhausting the stack

void parse_joint(Tokens& tok, int parent, std::vector<BvhJoint>& joints, int& values, int depth) {
  if (depth > kMaxDepth) tok.error("the hierarchy is more than " + std::to_string(kMaxDepth) + " joints deep");
  BvhJoint joint;
  joint.name = tok.take();
  joint.parent = parent;
  tok.expect("{");
  tok.expect("OFFSET");
  for (double& v : joint.offset) v = tok.number();
  tok.expect("CHANNELS");
  const double count = tok.number();
  if (count < 0 || count > 6 || count != std::floor(count)) tok.error("CHANNELS needs 0 to 6 channels");
  for (int i = 0; i < int(count); ++i) {
    std::string c = tok.take();
    static const char* valid[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
    if (std::find(std::begin(valid), std::end(valid), c) == std::end(valid)) tok.error("unknown channel '" + c + "'");
    if (std::find(joint.channels.begin(), joint.channels.end(), c) != joint.channels.end())
      tok.error("channel '" + c + "' is listed twice");
    joint.channels.push_back(c);
  }
  joint.first_value = values;
  values += int(count);
  const int index = int(joints.size());
  joints.push_back(joint);
  while (tok.peek() != "}") {
    const std::string keyword = tok.peek();
    if (keyword == "JOINT") {
      tok.take();
      parse_joint(tok, index, joints, values, depth + 1);
    } else if (keyword == "End") {
      tok.take();
      tok.expect("Site");
      tok.expect("{");
      tok.expect("OFFSET");
      for (int i = 0; i < 3; ++i) tok.number();
      tok.expect("}");
    } else {
      tok.error("expected JOINT, End Site or '}', found '" + keyword + "'");
    }
  }
  tok.expect("}");
}

// Maps the file's joints onto SMPL-X's: file index of each SMPL-X joint. Rejects other skeletons.
std::vector<int> match_smplx(const std::vector<BvhJoint>& joints, const std::string& where) {
  std::map<std::string, int> by_name;
  for (int i = 0; i < int(joints.size()); ++i) by_name[joints[i].name] = i;
  std::vector<int> file_index(kNumJoints);
  std::string missing;
  for (int j = 0; j < kNumJoints; ++j) {
    auto it = by_name.find(kJointNames[j]);
    if (it == by_name.end())
      missing += (missing.empty() ? "" : ", ") + std::string(kJointNames[j]);
    else
      file_index[j] = it->second;
  }
  if (!missing.empty() || joints.size() != size_t(kNumJoints)) {
    std::string what = "is not an SMPL-X skeleton:";
    if (joints.size() != size_t(kNumJoints))
      what += " it has " + std::to_string(joints.size()) + " joints, SMPL-X has 55;";
    if (!missing.empty()) what += " no joint named " + missing.substr(0, 300) + " (a BVH export writes the names)";
    fail(where, what);
  }
  for (int j = 1; j < kNumJoints; ++j) {
    const int parent = joints[file_index[j]].parent;
    if (parent < 0 || joints[parent].name != kJointNames[kParents[j]])
      fail(where, std::string("is not an SMPL-X skeleton: joint ") + kJointNames[j] + "'s parent is " +
                      (parent < 0 ? "none" : joints[parent].name) + ", SMPL-X's is " + kJointNames[kParents[j]]);
  }
  if (joints[file_index[0]].parent != -1) fail(where, "is not an SMPL-X skeleton: pelvis is not the root");
  return file_index;
}

// Position channels below the root (Blender's exporter writes them for unconnected bones) are
// accepted when they hold still at the joint's OFFSET or at 0, and ignored; moving ones are rejected.
// values: [T, channels per frame]
void check_static_positions(const std::vector<BvhJoint>& joints, const std::vector<int>& file_index,
                            const torch::Tensor& values, const std::string& where) {
  for (int j = 1; j < kNumJoints; ++j) {
    const BvhJoint& joint = joints[file_index[j]];
    for (size_t i = 0; i < joint.channels.size(); ++i) {
      if (joint.channels[i].find("position") == std::string::npos) continue;
      const double offset = joint.offset[joint.channels[i][0] - 'X'];
      auto column = values.select(1, joint.first_value + int(i));
      const double from_offset = (column - offset).abs().max().item<double>(),
                   from_zero = column.abs().max().item<double>();
      if (from_offset > 1e-5 + 1e-4 * std::abs(offset) && from_zero > 1e-5)
        fail(where, std::string("joint ") + kJointNames[j] + "'s " + joint.channels[i] +
                        " channel moves it (by up to " + std::to_string(std::min(from_offset, from_zero)) +
                        "): arflow takes translation on the root only (export with root translation only)");
    }
  }
}

// Units of the file's offsets relative to ours (1 for metres, 0.01 for centimetres); rejects bones
// that point elsewhere than ours (another rest pose) or lengths that are neither.
double offset_scale(const std::vector<BvhJoint>& joints, const std::vector<int>& file_index, const Skeleton& skeleton,
                    const std::string& where) {
  auto ours = skeleton.offsets(torch::kFloat64).contiguous();
  auto o = ours.accessor<double, 2>();
  std::vector<double> ratios;
  for (int j = 1; j < kNumJoints; ++j) {
    const double* f = joints[file_index[j]].offset;
    const double lo = std::sqrt(o[j][0] * o[j][0] + o[j][1] * o[j][1] + o[j][2] * o[j][2]);
    const double lf = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    if (lo < 0.02) continue;
    ratios.push_back(lf / lo);
    const double cosine = lf > 0 ? (o[j][0] * f[0] + o[j][1] * f[1] + o[j][2] * f[2]) / (lo * lf) : -1;
    if (cosine < std::cos(30.0 / kDegrees))
      fail(where,
           std::string("joint ") + kJointNames[j] + "'s rest offset points " +
               std::to_string(int(std::acos(std::clamp(cosine, -1.0, 1.0)) * kDegrees)) +
               " degrees away from SMPL-X's: another rest pose (arflow needs the SMPL-X T-pose rest, y up, facing +z)");
  }
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  const double median = ratios[ratios.size() / 2];
  if (median > 0.75 && median < 1.33) return 1.0;
  if (median > 75 && median < 133) return 0.01;
  fail(where,
       "bone lengths are " + std::to_string(median) + "x SMPL-X's: neither metres nor centimetres of an SMPL-X body");
}

}  // namespace

BvhClip parse_bvh_clip(const std::string& text, const std::string& where, int64_t max_frames) {
  Tokens tok(text, where);
  if (tok.done() || tok.peek() != "HIERARCHY") fail(where, "not a BVH file (it does not start with HIERARCHY)");
  tok.take();
  tok.expect("ROOT");
  BvhClip clip;
  int values_per_frame = 0;
  parse_joint(tok, -1, clip.joints, values_per_frame, 0);
  if (values_per_frame == 0) fail(where, "has no channels: no motion to read");
  tok.expect("MOTION");
  tok.expect("Frames:");
  const std::string frames_text = tok.peek();
  const double frames = tok.number();
  if (frames < 1 || frames != std::floor(frames)) tok.error("Frames: needs a whole number >= 1");
  if (frames > double(max_frames))  // before anything is allocated for them
    tok.error("Frames: " + frames_text + " is more than the " + std::to_string(max_frames) + " frames allowed");
  tok.expect("Frame");
  tok.expect("Time:");
  clip.frame_time_s = tok.number();
  if (!(clip.frame_time_s >= 1e-4 && clip.frame_time_s <= 1))
    tok.error("Frame Time must be 0.0001 to 1 seconds (1 to 10,000 fps), found " + std::to_string(clip.frame_time_s));
  const size_t present = tok.remaining();
  const double needed = frames * values_per_frame;  // in double: a huge Frames: cannot wrap around
  if (double(present) < needed)
    fail(where, "MOTION has " + std::to_string(present) + " values, " + frames_text + " frames x " +
                    std::to_string(values_per_frame) + " channels need " + std::to_string(int64_t(needed)));
  // More values than the header declares (a real export's extra frame line): three.js's BVHLoader
  // and Blender's importer read the declared frames and go on; so do we, and say so.
  if (double(present) > needed)
    clip.warnings.push_back(where + ": MOTION has " + std::to_string(present - size_t(needed)) + " values after the " +
                            frames_text + " declared frames (" +
                            std::to_string(double(present - size_t(needed)) / values_per_frame) +
                            " frames' worth): ignored, as three.js and Blender ignore them");
  const int64_t T = int64_t(frames);
  clip.values = torch::empty({T, values_per_frame}, torch::kFloat64);
  auto v = clip.values.accessor<double, 2>();
  for (int64_t t = 0; t < T; ++t)
    for (int i = 0; i < values_per_frame; ++i) v[t][i] = tok.number();
  return clip;
}

bool is_smplx_skeleton(const BvhClip& clip) {
  if (clip.joints.size() != size_t(kNumJoints)) return false;
  for (const auto& j : clip.joints)
    if (j.name == "pelvis") return true;
  return false;
}

namespace {

// An SMPL-X skeleton's clip, joint by joint by name (the header's "What we read").
BvhMotion smplx_motion(const BvhClip& clip, const std::string& where, const Skeleton& skeleton) {
  const auto& joints = clip.joints;
  const auto& values = clip.values;
  const int64_t T = values.size(0);
  const double frame_time = clip.frame_time_s;
  const auto file_index = match_smplx(joints, where);
  const double scale = offset_scale(joints, file_index, skeleton, where);
  check_static_positions(joints, file_index, values, where);
  auto person = torch::zeros({T, kNumRows, 3}, torch::kFloat64);
  for (int j = 0; j < kNumJoints; ++j) {
    const BvhJoint& joint = joints[file_index[j]];
    const auto [rotation, position] = joint_channels(joint, values);  // below the root: static (checked), ignored
    person.select(1, j).copy_(matrix_to_axis_angle(rotation));
    if (j == 0) {
      auto root_offset = torch::tensor({joint.offset[0], joint.offset[1], joint.offset[2]}, torch::kFloat64);
      person.select(1, kTranslationRow)
          .copy_((position + root_offset) * scale - skeleton.rest_joints[0].to(torch::kFloat64));
    }
  }
  auto result = person.to(torch::kFloat32);
  check_motion(result, where);
  return {result, frame_time, clip.warnings, ""};
}

}  // namespace

BvhPose bvh_forward_kinematics(const BvhClip& clip) {
  const int64_t T = clip.values.size(0), J = int64_t(clip.joints.size());
  auto positions = torch::zeros({T, J, 3}, torch::kFloat64), rotations = torch::zeros({T, J, 3, 3}, torch::kFloat64);
  auto rest = torch::zeros({J, 3}, torch::kFloat64);
  for (int64_t j = 0; j < J; ++j) {
    const BvhJoint& joint = clip.joints[size_t(j)];
    auto offset = torch::tensor({joint.offset[0], joint.offset[1], joint.offset[2]}, torch::kFloat64);
    const auto [local, position] = joint_channels(joint, clip.values);  // [T,3,3], [T,3]
    auto translation = position + offset;                               // OFFSET + position channels
    if (joint.parent < 0) {
      positions.select(1, j).copy_(translation);
      rotations.select(1, j).copy_(local);
      rest.select(0, j).copy_(offset);
    } else {
      auto parent_rotation = rotations.select(1, joint.parent);  // [T,3,3]
      positions.select(1, j).copy_(positions.select(1, joint.parent) +
                                   torch::matmul(parent_rotation, translation.unsqueeze(-1)).squeeze(-1));
      rotations.select(1, j).copy_(torch::matmul(parent_rotation, local));
      rest.select(0, j).copy_(rest.select(0, joint.parent) + offset);
    }
  }
  return {positions, rotations, rest};
}

BvhMotion parse_bvh(const std::string& text, const std::string& where, const Skeleton& skeleton, int64_t max_frames) {
  const BvhClip clip = parse_bvh_clip(text, where, max_frames);
  if (is_smplx_skeleton(clip)) return smplx_motion(clip, where, skeleton);
  auto retargeted = retarget_bvh(clip, skeleton, {}, where);
  return {retargeted.person, 1.0 / retargeted.report.fps_out, clip.warnings, retargeted.report.describe()};
}

BvhMotion read_bvh(const std::string& path, const Skeleton& skeleton, int64_t max_frames) {
  return parse_bvh(read_file_bytes(path), path, skeleton, max_frames);
}

}  // namespace arflow
