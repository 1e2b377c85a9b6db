// Animated GIFs of a pair motion: a fixed perspective camera, shaded capsules painted far to near
// on our Canvas, giflib for the file.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>

#include "arflow/body.h"
#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "arflow/render.h"
#include "files.h"
#include "progress.h"

#ifdef ARFLOW_WITH_GIF
#include <gif_lib.h>
#endif

namespace arflow {

namespace {

using Vec3 = std::array<double, 3>;
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalized(const Vec3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// A pinhole camera beside the pair, as the viewer's first view.
struct Camera {
  Vec3 eye, right, up, forward;
  double focal, cx, cy;

  // joints: [2,55,3] accessor of frame 0 (actor, reactor).
  static Camera beside(const torch::TensorAccessor<double, 3>& j, const GifOptions& o) {
    const Vec3 a{j[0][0][0], 0, j[0][0][2]}, b{j[1][0][0], 0, j[1][0][2]};
    Vec3 across = sub(b, a);
    const double gap = std::sqrt(dot(across, across));
    if (gap < 1e-3) across = {1, 0, 0};
    const Vec3 side = normalized({-across[2], 0, across[0]});
    const Vec3 target{(a[0] + b[0]) / 2, 0.85, (a[2] + b[2]) / 2};
    const double distance = std::max(3.8, 1.7 * gap + 2.6), elevation = 20.0 * M_PI / 180;
    Camera c;
    c.eye = {target[0] + side[0] * distance * std::cos(elevation), target[1] + distance * std::sin(elevation),
             target[2] + side[2] * distance * std::cos(elevation)};
    c.forward = normalized(sub(target, c.eye));
    c.right = normalized(cross(c.forward, {0, 1, 0}));
    c.up = cross(c.right, c.forward);
    c.focal = o.height / 2.0 / std::tan(20.0 * M_PI / 180);
    c.cx = o.width / 2.0;
    c.cy = o.height / 2.0;
    return c;
  }
  // -> (x pixel, y pixel, depth metres); depth <= 0 is behind the camera.
  Vec3 project(const Vec3& p) const {
    const Vec3 d = sub(p, eye);
    const double z = dot(d, forward);
    return {cx + focal * dot(d, right) / z, cy - focal * dot(d, up) / z, z};
  }
};

constexpr Rgb kBackground{244, 245, 247}, kFloor{226, 228, 232}, kGrid{200, 203, 210}, kShadow{186, 189, 197},
    kAlarm{220, 40, 40};
constexpr int kShades = 16;

// Shade `level` (0 = far and dark .. kShades-1 = near and light) of a person's colour; highlight
// is the lit stripe along a capsule.
Rgb shade(Rgb base, int level, bool highlight) {
  const double k = 0.72 + 0.28 * level / (kShades - 1) + (highlight ? 0.25 : 0.0);
  auto f = [&](uint8_t v) {
    const double x = k <= 1 ? v * k : v + (255 - v) * (k - 1) * 1.4;
    return static_cast<uint8_t>(std::clamp(x, 0.0, 255.0));
  };
  return {f(base.r), f(base.g), f(base.b)};
}

std::vector<Rgb> palette() {
  std::vector<Rgb> colors = {kBackground, kFloor, kGrid, kShadow, kAlarm};
  for (Rgb base : {kActorBlue, kReactorGreen})
    for (int level = 0; level < kShades; ++level)
      for (bool highlight : {false, true}) colors.push_back(shade(base, level, highlight));
  return colors;
}

// What every frame shares (the camera is fixed): background, the floor below the horizon, its grid.
Canvas draw_scenery(const Camera& camera, const GifOptions& o) {
  Canvas canvas(o.width, o.height, kBackground);
  const Vec3 far =
      camera.project({camera.eye[0] + camera.forward[0] * 100, 0, camera.eye[2] + camera.forward[2] * 100});
  canvas.fill_rect(0, std::clamp(int(far[1]), 0, o.height), o.width - 1, o.height - 1, kFloor);
  const double x0 = std::round(camera.eye[0]), z0 = std::round(camera.eye[2]);
  for (double u = -8; u <= 8; u += 0.5)
    for (int axis = 0; axis < 2; ++axis) {  // grid lines, clipped to in front of the camera
      Vec3 p{x0 + u, 0, z0 - 8}, q{x0 + u, 0, z0 + 8};
      if (axis) p = {x0 - 8, 0, z0 + u}, q = {x0 + 8, 0, z0 + u};
      const int n = 32;
      for (int i = 0; i < n; ++i) {
        auto at = [&](double s) { return Vec3{p[0] + s * (q[0] - p[0]), 0, p[2] + s * (q[2] - p[2])}; };
        const Vec3 a = camera.project(at(double(i) / n)), b = camera.project(at(double(i + 1) / n));
        if (a[2] > 0.3 && b[2] > 0.3) canvas.line(a[0], a[1], b[0], b[1], 1, kGrid);
      }
    }
  return canvas;
}

// One frame: the two bodies over a copy of the scenery. joints: [2,55,3] accessor of one frame.
Canvas draw_frame(const torch::TensorAccessor<double, 3>& joints, const Camera& camera, bool penetrating,
                  const Canvas& scenery) {
  Canvas canvas = scenery;
  struct Bone {
    double depth;
    Vec3 a, b;  // projected ends
    double radius_px;
    int person;
  };
  std::vector<Bone> bones;
  for (int p = 0; p < 2; ++p)
    for (int j = 1; j < kNumJoints; ++j) {
      const int q = kParents[j];
      const Vec3 wa{joints[p][q][0], joints[p][q][1], joints[p][q][2]},
          wb{joints[p][j][0], joints[p][j][1], joints[p][j][2]};
      const Vec3 a = camera.project(wa), b = camera.project(wb);
      if (a[2] <= 0.1 || b[2] <= 0.1) continue;
      bones.push_back({(a[2] + b[2]) / 2, a, b, camera.focal * kCapsuleRadius[j] / ((a[2] + b[2]) / 2), p});
      // shadow: the bone flattened onto the floor
      const Vec3 sa = camera.project({wa[0], 0, wa[2]}), sb = camera.project({wb[0], 0, wb[2]});
      if (sa[2] > 0.1 && sb[2] > 0.1)
        canvas.line(sa[0], sa[1], sb[0], sb[1], 2 * bones.back().radius_px * 0.8, kShadow);
    }
  std::sort(bones.begin(), bones.end(), [](const Bone& x, const Bone& y) { return x.depth > y.depth; });
  const double near = camera.project({joints[0][0][0], 0, joints[0][0][2]})[2] - 1.0;
  for (const Bone& bone : bones) {
    const Rgb base = bone.person == 0 ? kActorBlue : kReactorGreen;
    const int level = std::clamp(int(std::round((kShades - 1) * (1 - (bone.depth - near) / 2.5))), 0, kShades - 1);
    const double r = std::max(0.75, bone.radius_px);
    canvas.line(bone.a[0], bone.a[1], bone.b[0], bone.b[1], 2 * r, shade(base, level, false));
    const double lift = 0.35 * r;  // light from above
    canvas.line(bone.a[0], bone.a[1] - lift, bone.b[0], bone.b[1] - lift, 0.7 * r, shade(base, level, true));
  }
  if (penetrating) canvas.fill_rect(0, 0, canvas.width() - 1, 6, kAlarm);
  return canvas;
}

}  // namespace

void write_gif(const std::string& path, const torch::Tensor& pair_in, const Skeleton& skeleton, const GifOptions& o) {
#ifdef ARFLOW_WITH_GIF
  auto pair = check_motion(pair_in, path).data;
  if (pair.dim() != 3 || pair.size(-1) != 6) fail(path, "a GIF shows one pair [T,56,6]");
  if (o.width < 16 || o.height < 16 || o.width > 4096 || o.height > 4096)
    fail(path, "GIF size must be 16..4096 pixels");
  const int64_t T = pair.size(0);
  auto joints = pair_joints(skeleton, pair);  // [T,2,55,3]
  auto hits = penetrating_frames(joints).contiguous();
  joints = joints.to(torch::kFloat64).contiguous();
  auto j = joints.accessor<double, 4>();
  const Camera camera = Camera::beside(j[0], o);
  const Canvas scenery = draw_scenery(camera, o);

  const auto colors = palette();
  std::map<uint32_t, uint8_t> index_of;
  for (size_t i = 0; i < colors.size(); ++i)
    index_of[(colors[i].r << 16) | (colors[i].g << 8) | colors[i].b] = uint8_t(i);
  std::vector<GifColorType> map(256, GifColorType{0, 0, 0});
  for (size_t i = 0; i < colors.size(); ++i) map[i] = {colors[i].r, colors[i].g, colors[i].b};

  AtomicOutput out(path);
  int error = 0;
  // Closed on every path out (an error or Ctrl-C leaves no file: AtomicOutput removes the temp).
  std::unique_ptr<GifFileType, void (*)(GifFileType*)> owner(EGifOpenFileName(out.temp_path().c_str(), false, &error),
                                                             [](GifFileType* g) {
                                                               int ignored = 0;
                                                               if (g) EGifCloseFile(g, &ignored);
                                                             });
  GifFileType* gif = owner.get();
  if (!gif) fail(path, std::string("cannot create GIF: ") + GifErrorString(error));
  auto check = [&](int status, const char* what) {
    if (status == GIF_ERROR) fail(path, std::string("GIF ") + what + " failed: " + GifErrorString(gif->Error));
  };
  ColorMapObject* color_map = GifMakeMapObject(256, map.data());
  EGifSetGifVersion(gif, true);
  check(EGifPutScreenDesc(gif, o.width, o.height, 8, 0, color_map), "header");
  GifFreeMapObject(color_map);
  // NETSCAPE2.0 application extension: loop forever
  const unsigned char loop[3] = {1, 0, 0};
  check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), "loop extension");
  check(EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0"), "loop extension");
  check(EGifPutExtensionBlock(gif, 3, loop), "loop extension");
  check(EGifPutExtensionTrailer(gif), "loop extension");

  std::vector<GifPixelType> previous, indices(size_t(o.width) * o.height);
  std::unique_ptr<Progress> progress;                                     // a bar for the long ones
  if (T >= 1500) progress = std::make_unique<Progress>("gif", T, T / 4);  // about 3 s and more
  // Browsers play delays under 2 cs as 10 cs: above 50 fps, keep every `stride`-th frame.
  const int64_t stride = std::max<int64_t>(1, int64_t(std::ceil(o.fps / 50.0 - 1e-9)));
  const double gif_fps = o.fps / stride;
  for (int64_t t = 0, k = 0; t < T; t += stride, ++k) {
    check_interrupted();
    if (progress) progress->update(t);
    const Canvas canvas = draw_frame(j[t], camera, hits[t].item<bool>(), scenery);
    const auto& rgb = canvas.pixels();
    for (size_t i = 0; i < indices.size(); ++i) {
      const uint32_t key = (rgb[3 * i] << 16) | (rgb[3 * i + 1] << 8) | rgb[3 * i + 2];
      auto it = index_of.find(key);
      indices[i] = it == index_of.end() ? 0 : it->second;
    }
    // Only the rectangle that changed since the previous frame (the rest stays: DISPOSE_DO_NOT).
    int x0 = 0, y0 = 0, x1 = o.width - 1, y1 = o.height - 1;
    if (!previous.empty()) {
      x0 = o.width, y0 = o.height, x1 = -1, y1 = -1;
      for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x)
          if (indices[size_t(y) * o.width + x] != previous[size_t(y) * o.width + x])
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      if (x1 < 0) x0 = y0 = x1 = y1 = 0;  // identical frame: one pixel
    }
    GraphicsControlBlock control{DISPOSE_DO_NOT, false,
                                 int(std::lround(100.0 * (k + 1) / gif_fps) - std::lround(100.0 * k / gif_fps)),
                                 NO_TRANSPARENT_COLOR};
    GifByteType extension[4];
    EGifGCBToExtension(&control, extension);
    check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, extension), "frame delay");
    check(EGifPutImageDesc(gif, x0, y0, x1 - x0 + 1, y1 - y0 + 1, false, nullptr), "frame");
    for (int y = y0; y <= y1; ++y) check(EGifPutLine(gif, &indices[size_t(y) * o.width + x0], x1 - x0 + 1), "frame");
    previous = indices;
  }
  if (progress) progress->finish();
  if (EGifCloseFile(owner.release(), &error) == GIF_ERROR)
    fail(path, std::string("GIF close failed: ") + GifErrorString(error));
  out.commit();
#else
  (void)pair_in, (void)skeleton, (void)o;
  fail(path, "this arflow was built without GIF support (giflib)");
#endif
}

}  // namespace arflow
