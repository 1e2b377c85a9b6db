// src/io and src/physics/body: BVH export/import (against closed forms, our FK, and three.js's
// BVHLoader in node), the capsule body (against a float64 loop), GIFs (decoded with giflib), the
// HTML viewer (its data, and screenshots of it in headless Chromium).
#include <gif_lib.h>
#include <png.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "arflow/body.h"
#include "arflow/bvh.h"
#include "arflow/errors.h"
#include "arflow/motion_file.h"
#include "arflow/npy.h"
#include "arflow/npz.h"
#include "arflow/pair_layout.h"
#include "arflow/render.h"
#include "arflow/retarget.h"
#include "arflow/rotation.h"
#include "files.h"
#include "synth.h"
#include "test_helpers.h"

using namespace arflow;
using arflow::testing::max_abs_diff;
using arflow::testing::random_axis_angle;
using arflow::testing::random_person;
using arflow::testing::Result;
using arflow::testing::run;
using arflow::testing::run_shell;
using arflow::testing::TempDir;

namespace {

// Closed-form rotation about one axis, float64.
torch::Tensor closed_form(char axis, double degrees) {
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  if (axis == 'X') return torch::tensor({1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c}, torch::kFloat64).view({3, 3});
  if (axis == 'Y') return torch::tensor({c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c}, torch::kFloat64).view({3, 3});
  return torch::tensor({c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0}, torch::kFloat64).view({3, 3});
}

// A synthetic hug [T,56,6] (contact) from our benchmark generator.
torch::Tensor hug(int64_t frames = 60) {
  SynthOptions options;
  options.frames = frames;
  return synth_sequence(3, 7, options).motion;  // class 3 = hug
}

// Position of a joint in a BVH file's depth-first joint list (pelvis 0): its rotation values in a
// frame of our files start at 3 + 3 * rank (after the root's 3 position values).
size_t bvh_rank(const std::string& text, const std::string& joint) {
  std::vector<std::string> names;
  for (size_t p = text.find("JOINT "); p != std::string::npos && p < text.find("MOTION");
       p = text.find("JOINT ", p + 1))
    names.push_back(text.substr(p + 6, text.find('\n', p) - p - 6));
  return std::find(names.begin(), names.end(), joint) - names.begin() + 1;
}

// The OFFSET of a joint in a BVH file.
std::array<double, 3> bvh_offset(const std::string& text, const std::string& joint) {
  std::istringstream line(text.substr(text.find("OFFSET", text.find("JOINT " + joint + "\n")) + 6));
  std::array<double, 3> offset{};
  line >> offset[0] >> offset[1] >> offset[2];
  return offset;
}

bool have(const std::string& program) { return run_shell("command -v " + program).code == 0; }
const std::string kWeb = std::string(ARFLOW_SOURCE_DIR) + "/web";
bool have_node_packages() { return have("node") && std::filesystem::exists(kWeb + "/node_modules/three/package.json"); }

}  // namespace

// ---------------------------------------------------------------- Euler angles and BVH

TEST(Bvh, EulerChannelsComposeInFileOrderAsClosedForms) {
  auto angles = torch::tensor({{30.0, -45.0, 100.0}}, torch::kFloat64);
  for (std::string order : {"ZXY", "XYZ", "YZX", "ZYX"}) {
    auto expected =
        torch::matmul(torch::matmul(closed_form(order[0], 30), closed_form(order[1], -45)), closed_form(order[2], 100));
    EXPECT_LT(max_abs_diff(rotation_from_euler(angles, order)[0], expected), 1e-14) << order;
  }
}

TEST(Bvh, ZxyDecompositionInvertsIncludingGimbalLock) {
  torch::manual_seed(1);
  auto R = axis_angle_to_matrix(random_axis_angle(4000, M_PI, torch::kFloat64));
  auto back = rotation_from_euler(euler_zxy_from_rotation(R), "ZXY");
  EXPECT_LT(max_abs_diff(back, R), 1e-12);
  // b = +-90 exactly: a and c are not separable; c = 0 and the product is still R.
  for (double b : {90.0, -90.0}) {
    auto locked = rotation_from_euler(torch::tensor({{20.0, b, 35.0}}, torch::kFloat64), "ZXY");
    auto e = euler_zxy_from_rotation(locked);
    EXPECT_NEAR(e[0][1].item<double>(), b, 1e-9);
    EXPECT_NEAR(e[0][2].item<double>(), 0.0, 1e-9);
    EXPECT_LT(max_abs_diff(rotation_from_euler(e, "ZXY"), locked), 1e-12);
  }
}

TEST(Bvh, WriteThenReadGivesTheSameMotionAndJoints) {
  torch::manual_seed(2);
  auto person = random_person(25);
  auto skeleton = Skeleton::default_adult();
  const std::string text = bvh_text(person, skeleton, 30);
  EXPECT_EQ(text.rfind("HIERARCHY\nROOT pelvis\n{\n  OFFSET 0.000000 0.000000 0.000000\n", 0), 0u)
      << text.substr(0, 120);
  EXPECT_NE(text.find("Frames: 25\nFrame Time: 0.03333333\n"), std::string::npos);
  auto back = parse_bvh(text, "test.bvh", skeleton);
  EXPECT_NEAR(back.frame_time_s, 1.0 / 30, 1e-8);
  ASSERT_EQ(back.person.sizes(), person.sizes());
  auto [R0, t0] = person_to_rotations(person.to(torch::kFloat64));
  auto [R1, t1] = person_to_rotations(back.person.to(torch::kFloat64));
  EXPECT_LT(max_abs_diff(R0, R1), 2e-6);  // 6 decimals of a degree, then float32
  EXPECT_LT(max_abs_diff(t0, t1), 2e-6);
  EXPECT_LT(max_abs_diff(person_joints(skeleton, person), person_joints(skeleton, back.person)), 1e-5);
}

TEST(Bvh, ReadsCentimetresAndOtherChannelOrders) {
  torch::manual_seed(3);
  auto skeleton = Skeleton::default_adult();
  auto person = random_person(4);
  std::string text = bvh_text(person, skeleton, 24);
  // Centimetres: every OFFSET and the root position channels x100.
  std::string cm;
  std::istringstream lines(text);
  bool motion = false;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first == "MOTION") motion = true;
    if (first == "OFFSET" ||
        (motion && !first.empty() && first != "MOTION" && first != "Frames:" && first != "Frame")) {
      std::vector<double> v;
      if (first != "OFFSET") v.push_back(std::stod(first));
      for (double x; words >> x;) v.push_back(x);
      std::string rebuilt = line.substr(0, line.find_first_not_of(' ')) + (first == "OFFSET" ? "OFFSET" : "");
      for (size_t i = 0; i < v.size(); ++i) {
        const bool length = first == "OFFSET" || i < 3;
        rebuilt += (i || first == "OFFSET" ? " " : "") + std::to_string(length ? v[i] * 100 : v[i]);
      }
      line = rebuilt;
    }
    cm += line + "\n";
  }
  auto metres = parse_bvh(text, "m.bvh", skeleton).person, centimetres = parse_bvh(cm, "cm.bvh", skeleton).person;
  EXPECT_LT(max_abs_diff(metres, centimetres), 1e-5);

  // One joint (left_elbow) with channels in YXZ order and values (a, b, c): R = Ry(a) Rx(b) Rz(c).
  const std::string zxy = "JOINT left_elbow\n";
  const size_t channels = text.find("CHANNELS 3 Zrotation Xrotation Yrotation", text.find(zxy));
  std::string yxz = text;
  yxz.replace(channels, 40, "CHANNELS 3 Yrotation Xrotation Zrotation");
  auto R_file = person_to_rotations(parse_bvh(yxz, "yxz.bvh", skeleton).person.to(torch::kFloat64)).rotations;
  // the elbow's three values in frame 0: find its position in the depth-first channel list
  const size_t rank = bvh_rank(text, "left_elbow");
  std::istringstream frame0(text.substr(text.find('\n', text.find("Frame Time:")) + 1));
  std::vector<double> values(6 + 3 * kNumJoints);
  for (double& v : values) frame0 >> v;
  const double a = values[3 + 3 * rank], b = values[4 + 3 * rank], c = values[5 + 3 * rank];
  auto expected = torch::matmul(torch::matmul(closed_form('Y', a), closed_form('X', b)), closed_form('Z', c));
  EXPECT_LT(max_abs_diff(R_file[0][joint_index("left_elbow")], expected), 1e-6);
}

TEST(Bvh, OtherSkeletonsAndBrokenFilesAreUserErrorsNamingTheFile) {
  auto skeleton = Skeleton::default_adult();
  const std::string good = bvh_text(random_person(3), skeleton, 30);
  auto message = [&](const std::string& text) {
    try {
      parse_bvh(text, "in.bvh", skeleton);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_NE(message("not a bvh").find("in.bvh: not a BVH file"), std::string::npos);
  EXPECT_NE(message(good.substr(0, good.size() - 40)).find("values"), std::string::npos);
  EXPECT_NE(message(good.substr(0, good.find("MOTION") - 30)).find("in.bvh:"), std::string::npos);
  EXPECT_NE(message(replaced("JOINT left_knee", "JOINT knee_l")).find("not an SMPL-X skeleton"), std::string::npos);
  EXPECT_NE(message(replaced("JOINT left_knee", "JOINT knee_l")).find("no joint named left_knee"), std::string::npos);
  EXPECT_NE(message(replaced("Xrotation", "Qrotation")).find("unknown channel 'Qrotation'"), std::string::npos);
  // a rest pose with the left thigh pointing forward instead of down
  const std::string knee = good.substr(good.find("JOINT left_knee"));
  const std::string offset =
      knee.substr(knee.find("OFFSET"), knee.find('\n', knee.find("OFFSET")) - knee.find("OFFSET"));
  EXPECT_NE(message(replaced(offset, "OFFSET 0.0 0.0 0.37")).find("left_knee's rest offset points"), std::string::npos);
  // a skeleton in inches is neither metres nor centimetres
  std::string inches = good;
  for (size_t p = inches.find("OFFSET"); p != std::string::npos; p = inches.find("OFFSET", p + 1)) {
    const size_t end = inches.find('\n', p);
    std::istringstream v(inches.substr(p + 6, end - p - 6));
    double x, y, z;
    v >> x >> y >> z;
    inches.replace(
        p, end - p,
        "OFFSET " + std::to_string(x * 39.37) + " " + std::to_string(y * 39.37) + " " + std::to_string(z * 39.37));
  }
  EXPECT_NE(message(inches).find("neither metres nor centimetres"), std::string::npos);
  // hostile or mistaken numbers: clear errors, no huge allocation, no wrap-around
  EXPECT_NE(
      message(replaced("Frame Time: 0.03333333", "Frame Time: 33.333")).find("Frame Time must be 0.0001 to 1 seconds"),
      std::string::npos);
  EXPECT_NE(message(replaced("Frames: 3", "Frames: 2305843009213693952")).find("frames allowed"), std::string::npos);
  EXPECT_NE(message(replaced("Frames: 3", "Frames: 4")).find("MOTION has"), std::string::npos);
  EXPECT_NE(message(replaced("Zrotation Xrotation Yrotation", "Zrotation Xrotation Zrotation")).find("listed twice"),
            std::string::npos);
  std::string deep = "HIERARCHY\nROOT pelvis\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
  for (int i = 0; i < 100; ++i) deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 0 0\nCHANNELS 0\n";
  EXPECT_NE(message(deep).find("more than 64 joints deep"), std::string::npos);
}

TEST(Bvh, StillPositionChannelsBelowTheRootAreIgnoredMovingOnesRejected) {
  // Blender's exporter writes CHANNELS 6 on unconnected bones, the position holding the OFFSET.
  torch::manual_seed(8);
  auto skeleton = Skeleton::default_adult();
  auto person = random_person(3);
  const std::string text = bvh_text(person, skeleton, 30);
  // left_knee gets Xposition Yposition Zposition first; its values: its OFFSET in every frame
  const size_t knee = text.find("JOINT left_knee");
  const size_t channels = text.find("CHANNELS 3 Zrotation Xrotation Yrotation", knee);
  const auto knee_offset = bvh_offset(text, "left_knee");  // captured below: an array, not a structured binding
  const size_t rank = bvh_rank(text, "left_knee");
  auto with_positions = [&](double dx) {
    std::string s = text;
    s.replace(channels, 40, "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation");
    const size_t motion = s.find('\n', s.find("Frame Time:")) + 1;
    std::istringstream lines(s.substr(motion));
    std::string rebuilt = s.substr(0, motion);
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      std::vector<std::string> v;
      for (std::string w; words >> w;) v.push_back(w);
      const size_t at = 3 + 3 * rank;  // the knee's first rotation value
      v.insert(v.begin() + at,
               {std::to_string(knee_offset[0] + dx), std::to_string(knee_offset[1]), std::to_string(knee_offset[2])});
      for (size_t i = 0; i < v.size(); ++i) rebuilt += (i ? " " : "") + v[i];
      rebuilt += "\n";
    }
    return rebuilt;
  };
  auto still = parse_bvh(with_positions(0), "still.bvh", skeleton).person;
  EXPECT_LT(max_abs_diff(still, parse_bvh(text, "plain.bvh", skeleton).person), 1e-6);
  try {
    parse_bvh(with_positions(0.05), "moving.bvh", skeleton);
    ADD_FAILURE() << "a moving knee position was accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("moving.bvh: joint left_knee's Xposition channel moves it"), std::string::npos)
        << e.what();
  }
}

TEST(Bvh, ThreeJsBvhLoaderPlaysOurFileToOurForwardKinematics) {
  if (!have_node_packages()) GTEST_SKIP() << "node or web/node_modules missing: scripts/setup-deps.sh installs them";
  TempDir dir;
  auto pair = hug();
  write_npy(dir / "hug.npy", pair);
  auto exported = run("export --motion " + (dir / "hug.npy") + " --format bvh --out " + (dir / "hug.bvh"));
  ASSERT_EQ(exported.code, 0) << exported.output;
  auto skeleton = Skeleton::default_adult();
  for (int p = 0; p < 2; ++p) {
    const std::string who = p == 0 ? "actor" : "reactor";
    auto node = run_shell("node " + kWeb + "/test/bvh_world_positions.mjs " + (dir / ("hug_" + who + ".bvh")) + " " +
                          (dir / (who + ".json")));
    ASSERT_EQ(node.code, 0) << node.output;
    auto json = nlohmann::json::parse(read_file_bytes(dir / (who + ".json")));
    ASSERT_EQ(json["frames"].get<int>(), pair.size(0));
    auto ours = person_joints(skeleton, pair.narrow(-1, 3 * p, 3).to(torch::kFloat64));  // [T,55,3]
    ASSERT_EQ(json["names"].size(), size_t(kNumJoints));
    double worst = 0;
    for (int t = 0; t < pair.size(0); ++t)
      for (int i = 0; i < kNumJoints; ++i) {
        const int j = joint_index(json["names"][i].get<std::string>());
        for (int k = 0; k < 3; ++k)
          worst = std::max(worst, std::abs(json["positions"][t][i][k].get<double>() - ours[t][j][k].item<double>()));
      }
    EXPECT_LT(worst, 5e-6) << who << ": three.js and our FK disagree by " << worst << " m";  // measured 5.8e-7 m
    std::printf("%s: three.js BVHLoader + AnimationMixer vs our FK, %lld frames: max |difference| %.2e m\n",
                who.c_str(), (long long)pair.size(0), worst);
  }
}

TEST(Bvh, SampleTakesABvhActorAndRejectsOtherSkeletons) {
  TempDir dir;
  auto pair = hug(20);
  write_npy(dir / "hug.npy", pair);
  ASSERT_EQ(
      run("export --motion " + (dir / "hug.npy") + " --format bvh --person actor --out " + (dir / "actor.bvh")).code,
      0);
  auto info = run("info --motion " + (dir / "actor.bvh") + " --json");
  ASSERT_EQ(info.code, 0) << info.output;
  EXPECT_NE(info.output.find("\"one person\""), std::string::npos);
  // fk of the imported BVH = fk of the original actor
  ASSERT_EQ(run("fk --motion " + (dir / "actor.bvh") + " --out " + (dir / "j.npy")).code, 0);
  EXPECT_LT(max_abs_diff(read_npy(dir / "j.npy"), person_joints(Skeleton::default_adult(), pair.narrow(-1, 0, 3))),
            1e-5);
  // a tiny model, then sample from the BVH
  ASSERT_EQ(run("synth --out " + (dir / "d") + " --train 8 --test 2 --seed 1").code, 0);
  auto trained = run("train --data " + (dir / "d/synth_train.h5") + " --out " + (dir / "run") +
                     " --config tiny --steps 2 --batch 4");
  ASSERT_EQ(trained.code, 0) << trained.output;
  auto sampled =
      run("sample --model " + (dir / "run") + " --actor " + (dir / "actor.bvh") + " --out " + (dir / "out.npy"));
  ASSERT_EQ(sampled.code, 0) << sampled.output;
  auto out = read_npy(dir / "out.npy");
  EXPECT_EQ(out.sizes(), pair.sizes());
  EXPECT_LT(max_abs_diff(out.narrow(-1, 0, 3), pair.narrow(-1, 0, 3)), 1e-5);
  // a 24 fps BVH (Blender's default) is resampled to 30 fps for the model; export keeps its rate
  ASSERT_EQ(
      run("export --motion " + (dir / "hug.npy") + " --format bvh --person actor --fps 24 --out " + (dir / "a24.bvh"))
          .code,
      0);
  auto resampled =
      run("sample --model " + (dir / "run") + " --actor " + (dir / "a24.bvh") + " --out " + (dir / "out24.npy"));
  ASSERT_EQ(resampled.code, 0) << resampled.output;
  EXPECT_NE(resampled.output.find("24 fps resampled to the models' 30 fps (20 -> 24 frames)"), std::string::npos)
      << resampled.output;
  EXPECT_EQ(read_npy(dir / "out24.npy").size(0), 24);
  ASSERT_EQ(run("export --motion " + (dir / "a24.bvh") + " --format bvh --out " + (dir / "again.bvh")).code, 0);
  EXPECT_NE(read_file_bytes(dir / "again.bvh").find("Frame Time: 0.04166667\n"), std::string::npos);
  EXPECT_NE(run("info --motion " + (dir / "a24.bvh")).output.find("20 frames (0.83 s at 24 fps)"), std::string::npos);
  // a BVH of another skeleton: one line naming the file, exit 2, no output
  std::string other = read_file_bytes(dir / "actor.bvh");
  other.replace(other.find("JOINT left_wrist"), 16, "JOINT LeftHand");
  write_file_atomic(dir / "other.bvh", other);
  auto rejected =
      run("sample --model " + (dir / "run") + " --actor " + (dir / "other.bvh") + " --out " + (dir / "bad.npy"));
  EXPECT_EQ(rejected.code, 2) << rejected.output;
  EXPECT_NE(rejected.output.find("arflow: error: " + (dir / "other.bvh") + ": is not an SMPL-X skeleton"),
            std::string::npos)
      << rejected.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.npy"));
}

TEST(Bvh, ExportAndImportUseTheSmplxRestJointsWhenGiven) {
  TempDir dir;
  // An SMPL-X file whose rest joints are ours, each moved up to 1 cm (J_regressor = identity).
  torch::manual_seed(9);
  auto rest = Skeleton::default_adult().rest_joints.to(torch::kFloat64);
  auto moved = rest + (torch::rand({kNumJoints, 3}, torch::kFloat64) - 0.5) * 0.02;
  write_npz(dir / "SMPLX_NEUTRAL.npz",
            {{"v_template", moved}, {"J_regressor", torch::eye(kNumJoints, torch::kFloat64)}});
  auto pair = hug(10);
  write_npy(dir / "hug.npy", pair);
  const std::string smplx = " --smplx " + (dir / "SMPLX_NEUTRAL.npz");
  ASSERT_EQ(
      run("export --motion " + (dir / "hug.npy") + " --format bvh --person reactor --out " + (dir / "r.bvh") + smplx)
          .code,
      0);
  const std::string text = read_file_bytes(dir / "r.bvh");
  const auto [x, y, z] = bvh_offset(text, "left_knee");
  auto expected = moved[joint_index("left_knee")] - moved[joint_index("left_hip")];
  EXPECT_NEAR(x, expected[0].item<double>(), 1e-6);
  EXPECT_NEAR(y, expected[1].item<double>(), 1e-6);
  EXPECT_NEAR(z, expected[2].item<double>(), 1e-6);
  // read back on the same skeleton: the reactor's joints on that skeleton
  ASSERT_EQ(run("fk --motion " + (dir / "r.bvh") + " --out " + (dir / "j.npy") + smplx).code, 0);
  auto smplx_skeleton = read_smplx_skeleton(dir / "SMPLX_NEUTRAL.npz");
  EXPECT_LT(max_abs_diff(read_npy(dir / "j.npy"), person_joints(smplx_skeleton, pair.narrow(-1, 3, 3))), 1e-5);
}

// ---------------------------------------------------------------- GIF

namespace {

struct DecodedGif {
  int width = 0, height = 0, frames = 0, total_delay_cs = 0;
  bool loops = false;
  std::vector<std::vector<uint8_t>> rgb;  // composited frames, RGB
};

DecodedGif decode_gif(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (!gif || DGifSlurp(gif) != GIF_OK) throw std::runtime_error("giflib cannot read " + path);
  DecodedGif out;
  out.width = gif->SWidth, out.height = gif->SHeight, out.frames = gif->ImageCount;
  std::vector<uint8_t> canvas(size_t(out.width) * out.height * 3, 0);
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& image = gif->SavedImages[i];
    for (int e = 0; e < image.ExtensionBlockCount; ++e) {
      const ExtensionBlock& block = image.ExtensionBlocks[e];
      if (block.Function == APPLICATION_EXT_FUNC_CODE && block.ByteCount == 11 &&
          std::string(reinterpret_cast<char*>(block.Bytes), 11) == "NETSCAPE2.0")
        out.loops = true;
    }
    GraphicsControlBlock control;
    if (DGifSavedExtensionToGCB(gif, i, &control) == GIF_OK) out.total_delay_cs += control.DelayTime;
    const ColorMapObject* map = image.ImageDesc.ColorMap ? image.ImageDesc.ColorMap : gif->SColorMap;
    const GifImageDesc& d = image.ImageDesc;
    for (int y = 0; y < d.Height; ++y)
      for (int x = 0; x < d.Width; ++x) {
        const GifColorType c = map->Colors[image.RasterBits[size_t(y) * d.Width + x]];
        uint8_t* p = &canvas[(size_t(d.Top + y) * out.width + d.Left + x) * 3];
        p[0] = c.Red, p[1] = c.Green, p[2] = c.Blue;
      }
    out.rgb.push_back(canvas);
  }
  // the loop extension precedes the first image; giflib files it under the first image or the trailer
  for (int e = 0; e < gif->ExtensionBlockCount; ++e)
    if (gif->ExtensionBlocks[e].Function == APPLICATION_EXT_FUNC_CODE) out.loops = true;
  DGifCloseFile(gif, &error);
  return out;
}

// Pixels clearly of the actor's blue / the reactor's green (any shade) / alarm red.
struct ColorCounts {
  int blue = 0, green = 0, red = 0;
};
bool is_blue(const uint8_t* p) { return p[2] > p[0] + 60 && p[2] > p[1] + 40; }
bool is_green(const uint8_t* p) { return p[1] > p[0] + 50 && p[1] > p[2] + 30; }
bool is_red(const uint8_t* p) { return p[0] > 180 && p[1] < 90 && p[2] < 90; }
ColorCounts count_colors(const std::vector<uint8_t>& rgb, int stride = 3) {
  ColorCounts c;
  for (size_t i = 0; i + 2 < rgb.size(); i += stride) {
    c.blue += is_blue(&rgb[i]);
    c.green += is_green(&rgb[i]);
    c.red += is_red(&rgb[i]);
  }
  return c;
}
// Pixels that are blue or green in one picture and not the same in the other.
int moved_pixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int stride = 3) {
  int n = 0;
  for (size_t i = 0; i + 2 < std::min(a.size(), b.size()); i += stride)
    n += (is_blue(&a[i]) != is_blue(&b[i])) || (is_green(&a[i]) != is_green(&b[i]));
  return n;
}

}  // namespace

TEST(Gif, OneLoopingFrameOfBothPersonsPerMotionFrameAtTheRightSpeed) {
  TempDir dir;
  auto pair = hug(45);
  write_gif(dir / "hug.gif", pair, Skeleton::default_adult(), GifOptions{30, 320, 240});
  auto gif = decode_gif(dir / "hug.gif");
  EXPECT_EQ(gif.width, 320);
  EXPECT_EQ(gif.height, 240);
  EXPECT_EQ(gif.frames, 45);
  EXPECT_TRUE(gif.loops);
  EXPECT_EQ(gif.total_delay_cs, 150);  // 45 frames at 30 fps = 1.5 s
  for (int t : {0, 44}) {
    auto c = count_colors(gif.rgb[t]);
    EXPECT_GT(c.blue, 300) << "frame " << t;
    EXPECT_GT(c.green, 300) << "frame " << t;
  }
  EXPECT_GT(moved_pixels(gif.rgb[0], gif.rgb[44]), 200);
  // the red bar marks exactly the penetrating frames
  auto hits = penetrating_frames(pair_joints(Skeleton::default_adult(), pair));
  for (int t = 0; t < 45; ++t) EXPECT_EQ(count_colors(gif.rgb[t]).red > 300, hits[t].item<bool>()) << "frame " << t;
}

TEST(Gif, TwoBodiesInOnePlacePenetrateInEveryFrame) {
  TempDir dir;
  auto pair = hug(6);
  pair.narrow(-1, 3, 3).copy_(pair.narrow(-1, 0, 3));  // reactor = actor
  EXPECT_TRUE(penetrating_frames(pair_joints(Skeleton::default_adult(), pair)).all().item<bool>());
  write_gif(dir / "same.gif", pair, Skeleton::default_adult(), GifOptions{});
  for (const auto& frame : decode_gif(dir / "same.gif").rgb) EXPECT_GT(count_colors(frame).red, 300);
}

// ---------------------------------------------------------------- the HTML viewer

namespace {

// The JSON a viewer page carries.
nlohmann::json viewer_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"arflow-data\">";
  const size_t start = html.find(open) + open.size(), end = html.find("</script>", start);
  return nlohmann::json::parse(html.substr(start, end - start));
}

}  // namespace

TEST(Render, CliWritesEachFormatWithItsFlagsAndRejectsMisuse) {
  TempDir dir;
  auto a = hug(30);
  write_npy(dir / "hug.npy", a);
  write_npy(dir / "samples.npy", torch::stack({a, a.flip(0)}));  // [2,30,56,6]
  write_npy(dir / "person.npy", a.narrow(-1, 0, 3).contiguous());
  auto html = run("render --motion " + (dir / "hug.npy") + " --motion " + (dir / "samples.npy") + " --out " +
                  (dir / "v.html") + " --title 'my title' --fps 15");
  ASSERT_EQ(html.code, 0) << html.output;
  auto data = viewer_data(read_file_bytes(dir / "v.html"));
  EXPECT_EQ(data["title"], "my title");
  EXPECT_EQ(data["fps"], 15.0);
  ASSERT_EQ(data["samples"].size(), 3u);
  EXPECT_EQ(data["samples"][0]["name"], "hug.npy");
  EXPECT_EQ(data["samples"][2]["name"], "samples.npy \u00b7 sample 1");

  auto gif = run("render --motion " + (dir / "samples.npy") + " --sample 1 --out " + (dir / "s.gif") +
                 " --width 200 --height 150 --fps 15");
  ASSERT_EQ(gif.code, 0) << gif.output;
  auto decoded = decode_gif(dir / "s.gif");
  EXPECT_EQ(decoded.width, 200);
  EXPECT_EQ(decoded.height, 150);
  EXPECT_EQ(decoded.frames, 30);
  EXPECT_EQ(decoded.total_delay_cs, 200);  // 30 frames at 15 fps
  // above 50 fps every other frame is kept, at delays browsers honour: 30 frames at 60 fps = 0.5 s
  ASSERT_EQ(
      run("render --motion " + (dir / "hug.npy") + " --out " + (dir / "fast.gif") + " --width 64 --height 48 --fps 60")
          .code,
      0);
  auto fast = decode_gif(dir / "fast.gif");
  EXPECT_EQ(fast.frames, 15);
  EXPECT_EQ(fast.total_delay_cs, 50);
  // --sample 1 drew sample 1 (sample 0 backwards), not sample 0
  ASSERT_EQ(
      run("render --motion " + (dir / "hug.npy") + " --out " + (dir / "h.gif") + " --width 200 --height 150").code, 0);
  EXPECT_GT(moved_pixels(decode_gif(dir / "h.gif").rgb[0], decoded.rgb[0]), 100);

  ASSERT_EQ(
      run("export --motion " + (dir / "hug.npy") + " --format bvh --person actor --fps 24 --out " + (dir / "a.bvh"))
          .code,
      0);
  EXPECT_NE(read_file_bytes(dir / "a.bvh").find("Frame Time: 0.04166667\n"), std::string::npos);

  // a long GIF (1,500 frames, about 3 s of work) reports progress; a short one stays quiet
  write_npy(dir / "long.npy", a.repeat({50, 1, 1}));
  auto long_gif =
      run("render --motion " + (dir / "long.npy") + " --out " + (dir / "long.gif") + " --width 64 --height 48");
  ASSERT_EQ(long_gif.code, 0) << long_gif.output;
  EXPECT_NE(long_gif.output.find("1500/1500"), std::string::npos) << long_gif.output;
  EXPECT_EQ(gif.output.find("30/30"), std::string::npos) << gif.output;

  struct Misuse {
    std::string args, says;
  };
  const std::vector<Misuse> misuses = {
      {"--motion " + (dir / "samples.npy") + " --sample 2 --out " + (dir / "x.gif"),
       "has 2 samples, --sample 2 does not exist"},
      {"--motion " + (dir / "hug.npy") + " --motion " + (dir / "hug.npy") + " --out " + (dir / "x.gif"),
       "give one --motion"},
      {"--motion " + (dir / "person.npy") + " --out " + (dir / "x.html"), "render draws pairs"},
      {"--motion " + (dir / "hug.npy") + " --out " + (dir / "x.jpg"), "--out must end in .html"},
      {"--motion " + (dir / "hug.npy") + " --out " + (dir / "x.gif") + " --width 8", "--width"},
  };
  for (const auto& m : misuses) {
    auto r = run("render " + m.args);
    EXPECT_EQ(r.code, 2) << m.args << "\n" << r.output;
    EXPECT_NE(r.output.find(m.says), std::string::npos) << r.output;
  }
  for (const char* name : {"x.gif", "x.html", "x.jpg"}) EXPECT_FALSE(std::filesystem::exists(dir / name)) << name;
}

TEST(Viewer, PageCarriesEverySampleAsOurJointsAndTheBundle) {
  auto skeleton = Skeleton::default_adult();
  auto a = hug(30), b = hug(12);
  const std::string html = viewer_html({{"first </script>", a}, {"second", b}}, skeleton, 30, "two <!--<script>");
  auto data = viewer_data(html);
  EXPECT_EQ(data["title"], "two <!--<script>");  // intact in the data, no '<' in the page's JSON
  EXPECT_EQ(html.find("<!--"), std::string::npos);
  ASSERT_EQ(data["samples"].size(), 2u);
  EXPECT_EQ(data["samples"][0]["name"], "first </script>");  // escaped in the page, intact in the data
  EXPECT_EQ(data["samples"][1]["frames"], 12);
  EXPECT_EQ(data["parents"].size(), size_t(kNumJoints));
  // decode the base64 float32 joints and compare with our FK
  const std::string b64 = data["samples"][1]["reactor"];
  std::string bytes;
  int bits = 0;
  unsigned value = 0;  // the undecoded bits (at most 14): masked, so the shift never overflows
  for (char c : b64) {
    if (c == '=') break;
    const unsigned d = std::isupper(c)   ? c - 'A'
                       : std::islower(c) ? c - 'a' + 26
                       : std::isdigit(c) ? c - '0' + 52
                       : c == '+'        ? 62
                                         : 63;
    value = ((value << 6) | d) & 0xFFFFu, bits += 6;
    if (bits >= 8) bytes += char((value >> (bits - 8)) & 255), bits -= 8;
  }
  ASSERT_EQ(bytes.size(), size_t(12 * kNumJoints * 3 * 4));
  auto decoded = torch::from_blob(bytes.data(), {12, kNumJoints, 3}, torch::kFloat32).clone();
  EXPECT_EQ(max_abs_diff(decoded, person_joints(skeleton, b.narrow(-1, 3, 3))), 0.0);
  EXPECT_EQ(data["samples"][0]["penetrating"].size(), 30u);
  EXPECT_NE(html.find("window.arflowViewer"), std::string::npos);  // the bundle is inlined
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);           // and nothing is fetched
}

TEST(Viewer, CheckedInBundleIsBuiltFromTheSources) {
  if (!have_node_packages() || !std::filesystem::exists(kWeb + "/node_modules/esbuild"))
    GTEST_SKIP() << "node or web/node_modules missing: scripts/setup-deps.sh installs them";
  TempDir dir;
  auto built = run_shell("node " + kWeb + "/build.mjs " + (dir / "bundle.js"));
  ASSERT_EQ(built.code, 0) << built.output;
  EXPECT_TRUE(read_file_bytes(dir / "bundle.js") == read_file_bytes(kWeb + "/dist/viewer.bundle.js"))
      << "web/dist/viewer.bundle.js is stale: run `make web` and commit it";
}

namespace {

struct Picture {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

Picture read_png(const std::string& path) {
  Picture picture;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) throw std::runtime_error("cannot read " + path);
  image.format = PNG_FORMAT_RGBA;
  picture.width = int(image.width), picture.height = int(image.height);
  picture.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, picture.rgba.data(), 0, nullptr))
    throw std::runtime_error("cannot decode " + path);
  return picture;
}

// Headless Chromium opening `url`: a screenshot (PNG) or the DOM after `budget_ms` of virtual time.
Result chromium(const std::string& url, const std::string& profile, const std::string& what, int budget_ms = 2500) {
  return run_shell(
      "chromium --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --disable-quic "
      "--user-data-dir=" +
      profile + " --window-size=800,600 --virtual-time-budget=" + std::to_string(budget_ms) + " " + what + " '" + url +
      "'");
}

}  // namespace

TEST(Viewer, LivePageForwardKinematicsEqualsOurs) {
  // The live page draws the server's replies with its own FK (web/src/fk.js) from the page's rest
  // joints; node runs it on the page's actors, as the page decodes them, against person_joints.
  if (!have_node_packages()) GTEST_SKIP() << "node or web/node_modules missing: scripts/setup-deps.sh installs them";
  TempDir dir;
  auto pair = hug(40);
  auto skeleton = Skeleton::default_adult();
  std::vector<LiveActor> actors = {{"actor", pair.narrow(-1, 0, 3)}, {"reactor", pair.narrow(-1, 3, 3)}};
  write_file_atomic(dir / "live.html", live_page_html(actors, skeleton, LivePageSettings{}));
  auto node = run_shell("node " + kWeb + "/test/live_page_fk.mjs " + (dir / "live.html") + " " + (dir / "fk.json"));
  ASSERT_EQ(node.code, 0) << node.output;
  auto json = nlohmann::json::parse(read_file_bytes(dir / "fk.json"));
  ASSERT_EQ(json["actors"].size(), 2u);
  for (int p = 0; p < 2; ++p) {
    // The page carries float32 frames: our FK of those same floats, in float64.
    auto ours = person_joints(skeleton, pair.narrow(-1, 3 * p, 3).to(torch::kFloat32).to(torch::kFloat64));
    const auto& positions = json["actors"][p]["positions"];
    ASSERT_EQ(positions.size(), size_t(pair.size(0)));
    double worst = 0;
    for (int t = 0; t < pair.size(0); ++t)
      for (int j = 0; j < kNumJoints; ++j)
        for (int k = 0; k < 3; ++k)
          worst = std::max(worst, std::abs(positions[t][j][k].get<double>() - ours[t][j][k].item<double>()));
    EXPECT_LT(worst, 1e-5) << p << ": the page's FK and ours disagree by " << worst << " m";
    std::printf("person %d: the live page's FK vs ours, %lld frames: max |difference| %.2e m\n", p,
                (long long)pair.size(0), worst);
  }
}

TEST(Viewer, HeadlessChromiumShowsBothFiguresMovingAndPlaying) {
  if (!have("chromium")) GTEST_SKIP() << "chromium is not installed (scripts/setup-deps.sh installs Debian's chromium)";
  TempDir dir;
  write_npy(dir / "hug.npy", hug(60));
  auto rendered = run("render --motion " + (dir / "hug.npy") + " --out " + (dir / "hug.html"));
  ASSERT_EQ(rendered.code, 0) << rendered.output;
  const std::string page = "file://" + (dir / "hug.html");
  std::vector<Picture> shots;
  for (int frame : {0, 45}) {
    const std::string png = dir / ("frame" + std::to_string(frame) + ".png");
    auto shot = chromium(page + "#play=0&frame=" + std::to_string(frame), dir / "profile", "--screenshot=" + png);
    ASSERT_TRUE(std::filesystem::exists(png)) << shot.output;
    shots.push_back(read_png(png));
    EXPECT_EQ(shots.back().width, 800);
    auto c = count_colors(shots.back().rgba, 4);
    EXPECT_GT(c.blue, 1500) << "frame " << frame << ": the actor is not on screen";
    EXPECT_GT(c.green, 1500) << "frame " << frame << ": the reactor is not on screen";
  }
  EXPECT_GT(moved_pixels(shots[0].rgba, shots[1].rgba, 4), 1000) << "the figures did not move between frames 0 and 45";
  // A penetrating frame gets a red frame around the view (the scrub bar's red ticks are in both).
  auto hits = penetrating_frames(pair_joints(Skeleton::default_adult(), read_npy(dir / "hug.npy")));
  ASSERT_FALSE(hits[0].item<bool>());
  ASSERT_TRUE(hits.any().item<bool>()) << "the test hug should touch";
  const int hit = int(hits.nonzero()[0][0].item<int64_t>());
  const std::string png = dir / "hit.png";
  chromium(page + "#play=0&frame=" + std::to_string(hit), dir / "profile", "--screenshot=" + png);
  const int red_hit = count_colors(read_png(png).rgba, 4).red, red_quiet = count_colors(shots[0].rgba, 4).red;
  EXPECT_GT(red_hit - red_quiet, 6000) << "frame " << hit << " penetrates: " << red_hit << " red pixels vs "
                                       << red_quiet;
  // The frame counter, read back from the DOM: paused at 45, and playing from 0 advances.
  auto paused = chromium(page + "#play=0&frame=45", dir / "profile", "--dump-dom");
  EXPECT_NE(paused.output.find("frame 46 / 60"), std::string::npos) << paused.output.substr(0, 400);
  // Playing from 0 at a quarter speed (the 2 s clip lasts 8 s, so no budget below wraps it) must leave
  // frame 1. Chromium's virtual time runs on while a loaded machine is still starting the page
  // (CI once saw frame 1 after 1000 ms beside another test), so a second, longer look is allowed.
  std::string counter;
  int shown = 0;
  for (int budget_ms : {1500, 5000}) {
    auto playing = chromium(page + "#play=1&speed=0.25&frame=0", dir / "profile", "--dump-dom", budget_ms);
    const size_t at = playing.output.find("id=\"counter\"");
    ASSERT_NE(at, std::string::npos) << playing.output.substr(0, 400);
    counter = playing.output.substr(at, 60);
    const size_t number = counter.find(">frame ");
    ASSERT_NE(number, std::string::npos) << counter;
    shown = std::atoi(counter.c_str() + number + 7);
    if (shown > 1) break;
  }
  EXPECT_GT(shown, 1) << "playback did not advance: " << counter;
}

// ---------------------------------------------------------------- real motion capture (retarget.h)

namespace {

const std::string kCmu = "/usr/share/assimp/models/BVH/";  // Debian's assimp-testmodels: two CMU clips
bool have_cmu() { return std::filesystem::exists(kCmu + "01_01.bvh") && std::filesystem::exists(kCmu + "01_03.bvh"); }

// three.js's BVHLoader + AnimationMixer on a file: names [J] and world positions [T,J,3] (file units).
std::pair<std::vector<std::string>, torch::Tensor> three_js_positions(const std::string& bvh, const std::string& json) {
  auto node = run_shell("node " + kWeb + "/test/bvh_world_positions.mjs " + bvh + " " + json);
  EXPECT_EQ(node.code, 0) << node.output;
  auto j = nlohmann::json::parse(read_file_bytes(json));
  std::vector<std::string> names = j["names"].get<std::vector<std::string>>();
  auto flat = j["positions"].get<std::vector<std::vector<std::vector<double>>>>();
  auto positions = torch::empty({int64_t(flat.size()), int64_t(names.size()), 3}, torch::kFloat64);
  auto p = positions.accessor<double, 3>();
  for (size_t t = 0; t < flat.size(); ++t)
    for (size_t i = 0; i < names.size(); ++i)
      for (int k = 0; k < 3; ++k) p[int64_t(t)][int64_t(i)][k] = flat[t][i][size_t(k)];
  return {names, positions};
}

}  // namespace

TEST(Retarget, BothCmuClipsAreReadWithTheirConventionUnitAxesRateGroundAndScale) {
  if (!have_cmu()) GTEST_SKIP() << "assimp-testmodels is missing: scripts/setup-deps.sh installs it";
  const auto skeleton = Skeleton::default_adult();
  const auto rest = skeleton.rest_joints.to(torch::kFloat64);
  for (const auto& [file, frames_in, frames_out] :
       std::vector<std::tuple<std::string, int64_t, int64_t>>{{"01_01.bvh", 2752, 688}, {"01_03.bvh", 4511, 1128}}) {
    const auto motion = read_bvh(kCmu + file, skeleton);
    ASSERT_EQ(motion.person.size(0), frames_out) << file;
    EXPECT_TRUE(torch::isfinite(motion.person).all().item<bool>()) << file;
    EXPECT_NEAR(motion.frame_time_s, 1.0 / 30, 1e-12);
    for (const std::string& words : std::vector<std::string>{
             "CMU (cgspeed) joint names, 22 joints placed", "unit CMU units", "up +y", "facing +z",
             std::to_string(frames_in) + " frames at 120 fps -> " + std::to_string(frames_out) + " at 30 fps"})
      EXPECT_NE(motion.detected.find(words), std::string::npos) << file << ": " << motion.detected;
    auto joints = person_joints(skeleton, motion.person.to(torch::kFloat64));  // [T,55,3]
    // Ground: the lowest foot joint of each frame; in most frames a foot is down, at SMPL-X's own height
    // of that joint over the soles (within 3 cm).
    auto feet = joints.index_select(1, torch::tensor({7, 8, 10, 11})).select(-1, 1);  // ankles, toes [T,4]
    const double rest_low = rest.index_select(0, torch::tensor({7, 8, 10, 11})).select(-1, 1).min().item<double>();
    auto lowest = std::get<0>(feet.min(1));  // [T]
    const double least = lowest.min().item<double>();
    EXPECT_NEAR(least, rest_low, 0.03) << file;  // frame by frame against the source: the next test
    // Scale: frame 0 is the T-pose CMU's clips start with; its pelvis stands where SMPL-X's does (5 %).
    const double pelvis = joints[0][0][1].item<double>() - (lowest[0].item<double>() - rest_low);
    EXPECT_NEAR(pelvis / rest[0][1].item<double>(), 1.0, 0.05) << file << ": pelvis height " << pelvis << " m";
    std::printf("%s: %lld frames, lowest foot joint %.3f m (rest %.3f), frame-0 pelvis %.3f m (rest %.3f)\n",
                file.c_str(), (long long)frames_out, least, rest_low, pelvis, rest[0][1].item<double>());
  }
}

// The bound: each placed bone is fitted exactly (its rest correction turns SMPL-X's bone onto the
// source's, then both turn with the same world rotation), output frame k is source frame 4k (120 ->
// 30 fps, no interpolation), and what is left is float32: three.js's matrices and our stored
// axis-angles (about 1e-6 rad). 0.5 degrees leaves room for neither to be wrong by more.
TEST(Retarget, PlacedBonesPointWhereThreeJsBvhLoaderPutsTheSourceBonesOnBothCmuClips) {
  if (!have_cmu()) GTEST_SKIP() << "assimp-testmodels is missing: scripts/setup-deps.sh installs it";
  if (!have_node_packages()) GTEST_SKIP() << "node or web/node_modules missing: scripts/setup-deps.sh installs them";
  TempDir dir;
  const auto skeleton = Skeleton::default_adult();
  // SMPL-X bone (parent, child) and the CMU joints at its two ends.
  const std::vector<std::array<std::string, 4>> bones = {{"left_hip", "left_knee", "LeftUpLeg", "LeftLeg"},
                                                         {"left_knee", "left_ankle", "LeftLeg", "LeftFoot"},
                                                         {"left_ankle", "left_foot", "LeftFoot", "LeftToeBase"},
                                                         {"right_hip", "right_knee", "RightUpLeg", "RightLeg"},
                                                         {"right_knee", "right_ankle", "RightLeg", "RightFoot"},
                                                         {"right_ankle", "right_foot", "RightFoot", "RightToeBase"},
                                                         {"spine2", "spine3", "Spine", "Spine1"},
                                                         {"spine3", "neck", "Spine1", "Neck1"},
                                                         {"neck", "head", "Neck1", "Head"},
                                                         {"left_collar", "left_shoulder", "LeftShoulder", "LeftArm"},
                                                         {"left_shoulder", "left_elbow", "LeftArm", "LeftForeArm"},
                                                         {"left_elbow", "left_wrist", "LeftForeArm", "LeftHand"},
                                                         {"right_shoulder", "right_elbow", "RightArm", "RightForeArm"},
                                                         {"right_elbow", "right_wrist", "RightForeArm", "RightHand"}};
  for (const std::string file : {"01_01.bvh", "01_03.bvh"}) {
    const auto clip = parse_bvh_clip(read_file_bytes(kCmu + file), file);
    const auto [names, three] = three_js_positions(kCmu + file, dir / (file + ".json"));
    ASSERT_EQ(three.size(0), clip.values.size(0));
    // 1. Our reading of the file's own skeleton is three.js's.
    const auto ours = bvh_forward_kinematics(clip).positions;  // [T,J,3]
    std::map<std::string, int> index;
    for (size_t i = 0; i < clip.joints.size(); ++i) index[clip.joints[i].name] = int(i);
    double worst_position = 0;
    for (size_t i = 0; i < names.size(); ++i)
      worst_position =
          std::max(worst_position, max_abs_diff(three.select(1, int64_t(i)), ours.select(1, index.at(names[i]))));
    EXPECT_LT(worst_position, 1e-3) << file << ": our BVH forward kinematics and three.js's disagree (file units)";
    // 2. The retargeted SMPL-X bones point along the source bones, every output frame.
    const auto person = read_bvh(kCmu + file, skeleton).person.to(torch::kFloat64);
    const auto joints = person_joints(skeleton, person);  // [T',55,3]
    std::map<std::string, int> three_index;
    for (size_t i = 0; i < names.size(); ++i) three_index[names[i]] = int(i);
    const auto frames = torch::arange(joints.size(0), torch::kLong) * 4;
    double worst_degrees = 0;
    std::string worst_bone;
    for (const auto& [a, b, sa, sb] : bones) {
      auto ours_dir = joints.select(1, joint_index(b)) -
                      joints.select(1, joint_index(a));  // [T',3], SMPL-X axes (= CMU's: +y up, +z forward)
      auto theirs = three.index_select(0, frames);
      auto their_dir = theirs.select(1, three_index.at(sb)) - theirs.select(1, three_index.at(sa));
      auto cosine = (ours_dir * their_dir).sum(-1) / (ours_dir.norm(2, -1) * their_dir.norm(2, -1));
      const double degrees = (cosine.clamp(-1, 1).acos().max() * 180 / M_PI).item<double>();
      if (degrees > worst_degrees) worst_degrees = degrees, worst_bone = a + "->" + b;
    }
    EXPECT_LT(worst_degrees, 0.5) << file << ": " << worst_bone;
    // 3. Feet on the ground: in every frame where the source stands (its lowest foot joint within
    // 5 cm of its floor), ours is as high over our floor, within 3 cm. (In the air they differ by up
    // to 4 cm: SMPL-X's thigh, shin and foot are not the subject's in proportion, only in sum.)
    const double scale = retarget_bvh(clip, skeleton, {}, file).report.metres_per_unit;
    auto source_feet =
        three.index_select(0, frames)
            .index_select(1, torch::tensor({three_index.at("LeftFoot"), three_index.at("RightFoot"),
                                            three_index.at("LeftToeBase"), three_index.at("RightToeBase")}))
            .select(-1, 1);
    auto source_low = std::get<0>(source_feet.min(1)) * scale;                                               // [T']
    auto our_low = std::get<0>(joints.index_select(1, torch::tensor({7, 8, 10, 11})).select(-1, 1).min(1));  // [T']
    const double rest_low =
        skeleton.rest_joints.index_select(0, torch::tensor({7, 8, 10, 11})).select(-1, 1).min().item<double>();
    auto source_up = source_low - source_low.min(), our_up = our_low - rest_low;  // over each one's floor
    auto standing = source_up < 0.05;
    const double ground = (our_up - source_up).abs().masked_select(standing).max().item<double>();
    const double airborne = (our_up - source_up).abs().max().item<double>();
    std::printf("%s: %.0f %% of the frames stand; lowest foot vs the source's: %.3f m apart standing, %.3f m at most\n",
                file.c_str(), 100 * standing.to(torch::kFloat64).mean().item<double>(), ground, airborne);
    EXPECT_LT(ground, 0.03) << file << ": the feet leave the ground the source stands on, by " << ground << " m";
    std::printf(
        "%s: our FK vs three.js, max |difference| %.2e units; %lld frames x %zu bones, worst %.4f degrees (%s); "
        "lowest foot over the floor vs the source's: at most %.3f m apart\n",
        file.c_str(), worst_position, (long long)joints.size(0), bones.size(), worst_degrees, worst_bone.c_str(),
        ground);
  }
}

TEST(Retarget, MapsExtraFramesAndUnknownSkeletonsAreClear) {
  if (!have_cmu()) GTEST_SKIP() << "assimp-testmodels is missing: scripts/setup-deps.sh installs it";
  TempDir dir;
  const std::string text = read_file_bytes(kCmu + "01_01.bvh");
  // An extra frame line after the declared frames: read, with a warning (three.js and Blender read on).
  const std::string last_line = text.substr(text.rfind('\n', text.size() - 2) + 1);
  const auto longer = parse_bvh_clip(text + last_line, "longer.bvh");
  EXPECT_EQ(longer.values.size(0), 2752);
  ASSERT_EQ(longer.warnings.size(), 1u);
  EXPECT_NE(longer.warnings[0].find("ignored"), std::string::npos) << longer.warnings[0];
  // A skeleton whose names it does not know: refused naming the joints it could not place; a map places them.
  std::string renamed = text;
  for (const std::string side : {"Left", "Right"}) {
    const std::string from = "JOINT " + side + "UpLeg", to = "JOINT " + side + "Thigh";
    renamed.replace(renamed.find(from), from.size(), to);
  }
  write_file_atomic(dir / "renamed.bvh", renamed);
  const std::string what =
      arflow::testing::expect_user_error([&] { read_bvh(dir / "renamed.bvh", Skeleton::default_adult()); });
  EXPECT_NE(what.find("cannot place the SMPL-X joints left_hip, right_hip"), std::string::npos) << what;
  write_file_atomic(dir / "map.json", R"({"left_hip": "LeftThigh", "right_hip": "RightThigh"})");
  auto mapped =
      run("retarget --in " + (dir / "renamed.bvh") + " --map " + (dir / "map.json") + " --out " + (dir / "mapped.npy"));
  ASSERT_EQ(mapped.code, 0) << mapped.output;
  EXPECT_NE(mapped.output.find("CMU (cgspeed) + the given map joint names, 22 joints placed"), std::string::npos)
      << mapped.output;
  EXPECT_LT(max_abs_diff(read_npy(dir / "mapped.npy"), read_bvh(kCmu + "01_01.bvh", Skeleton::default_adult()).person),
            1e-6);
  // Bad maps and bad files: one line, exit 2.
  write_file_atomic(dir / "bad_map.json", R"({"left_thumb9": "LeftThigh"})");
  write_file_atomic(dir / "three.bvh",
                    "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition "
                    "Zposition\nJOINT A\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\nEnd Site\n{\nOFFSET "
                    "0 1 0\n}\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.0333\n0 0 0 0\n");
  for (const auto& [args, words] : std::vector<std::pair<std::string, std::string>>{
           {"retarget --in " + (dir / "renamed.bvh") + " --map " + (dir / "bad_map.json") + " --out " + (dir / "x.npy"),
            "'left_thumb9' is not an SMPL-X joint"},
           {"retarget --in " + (dir / "three.bvh") + " --out " + (dir / "x.npy"), "cannot place the SMPL-X joints"},
           {"info --motion " + (dir / "three.bvh"), "cannot place the SMPL-X joints"}}) {
    auto r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  auto info = run("info --motion " + (kCmu + "01_01.bvh"));
  EXPECT_NE(info.output.find("retargeted to SMPL-X: CMU (cgspeed)"), std::string::npos) << info.output;
}

// The whole of 01_03 (1128 frames at 30 fps) through `arflow stream` with the shipped model.
TEST(Retarget, ALongRealClipStreamsWithoutNanAndThePartnerStaysNear) {
  if (!have_cmu()) GTEST_SKIP() << "assimp-testmodels is missing: scripts/setup-deps.sh installs it";
  if (!have("python3")) GTEST_SKIP() << "python3 is missing";
  TempDir dir;
  ASSERT_EQ(run("retarget --in " + kCmu + "01_03.bvh --out " + (dir / "actor.npy")).code, 0);
  const std::string model = std::string(ARFLOW_SOURCE_DIR) + "/models/synth-small";
  auto r = run_shell("(/usr/bin/python3 -c \"import numpy, sys; numpy.load('" + (dir / "actor.npy") +
                     "').astype('<f4').tofile(sys.stdout.buffer)\" | " + ARFLOW_BINARY +
                     " --threads 1 stream --model " + model + " --format f32 > " + (dir / "partner.f32") + ")");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string bytes = read_file_bytes(dir / "partner.f32");
  ASSERT_EQ(bytes.size(), size_t(1128 * 168 * 4));
  auto partner = torch::from_blob(const_cast<char*>(bytes.data()), {1128, 56, 3}, torch::kFloat32).clone();
  EXPECT_TRUE(torch::isfinite(partner).all().item<bool>());
  auto actor = read_npy(dir / "actor.npy");
  auto ground = torch::tensor({0, 2});
  auto distance =
      (actor.select(1, 55).index_select(1, ground) - partner.select(1, 55).index_select(1, ground)).norm(2, 1);
  const double lo = distance.min().item<double>(), hi = distance.max().item<double>();
  std::printf("01_03 streamed: partner's distance to the actor %.2f..%.2f m (median %.2f)\n", lo, hi,
              distance.median().item<double>());
  EXPECT_GT(lo, 0.3);  // measured 0.82..2.82 m
  EXPECT_LT(hi, 4.0);
}
