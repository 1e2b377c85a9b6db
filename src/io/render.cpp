#include "arflow/render.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "arflow/body.h"
#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "files.h"

#ifdef ARFLOW_WITH_PNG
#include <png.h>
#endif

namespace arflow {

Canvas::Canvas(int width, int height, Rgb background)
    : width_(width), height_(height), pixels_(static_cast<size_t>(width) * height * 3) {
  for (size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = background.r;
    pixels_[i + 1] = background.g;
    pixels_[i + 2] = background.b;
  }
}

void Canvas::disc(double cx, double cy, double radius, Rgb color) {
  const int x0 = std::max(0, int(std::floor(cx - radius))), x1 = std::min(width_ - 1, int(std::ceil(cx + radius)));
  const int y0 = std::max(0, int(std::floor(cy - radius))), y1 = std::min(height_ - 1, int(std::ceil(cy + radius)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius) {
        uint8_t* p = &pixels_[(static_cast<size_t>(y) * width_ + x) * 3];
        p[0] = color.r, p[1] = color.g, p[2] = color.b;
      }
}

void Canvas::line(double x0, double y0, double x1, double y1, double thickness, Rgb color) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, int(std::ceil(length / std::max(0.5, thickness * 0.3))));
  for (int i = 0; i <= steps; ++i) {
    const double u = double(i) / steps;
    disc(x0 + u * (x1 - x0), y0 + u * (y1 - y0), thickness / 2, color);
  }
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Rgb color) {
  x0 = std::max(0, x0), y0 = std::max(0, y0), x1 = std::min(width_ - 1, x1), y1 = std::min(height_ - 1, y1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      uint8_t* p = &pixels_[(static_cast<size_t>(y) * width_ + x) * 3];
      p[0] = color.r, p[1] = color.g, p[2] = color.b;
    }
}

void Canvas::write_png(const std::string& path) const {
#ifdef ARFLOW_WITH_PNG
  AtomicOutput out(path);
  FILE* file = std::fopen(out.temp_path().c_str(), "wb");
  if (!file) fail(path, "cannot create");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    fail(path, "PNG encoding failed");
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width_, height_, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height_; ++y)
    png_write_row(png, const_cast<png_bytep>(&pixels_[static_cast<size_t>(y) * width_ * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) fail(path, std::string("cannot write (") + std::strerror(errno) + ")");  // buffered bytes
  out.commit();
#else
  fail(path, "this arflow was built without PNG support (libpng)");
#endif
}

namespace {

Rgb shade(Rgb c, double depth) {  // depth in [-1, 1]: far limbs paler
  const double w = std::clamp(0.5 + 0.35 * depth, 0.0, 1.0);
  auto mix = [&](uint8_t v) { return static_cast<uint8_t>(v * (0.55 + 0.45 * w) + 255 * (1 - (0.55 + 0.45 * w))); };
  return {mix(c.r), mix(c.g), mix(c.b)};
}

}  // namespace

Canvas contact_sheet(const torch::Tensor& pair_in, const Skeleton& skeleton, int panels) {
  auto pair = check_motion(pair_in, "contact_sheet").data;
  if (pair.dim() == 4) pair = pair[0];
  if (pair.size(-1) != 6) fail("contact_sheet", "needs a pair [T,56,6]");
  const int64_t T = pair.size(0);
  panels = static_cast<int>(std::clamp<int64_t>(panels, 1, T));
  auto joints = pair_joints(skeleton, pair).to(torch::kFloat64).transpose(0, 1);  // [2,T,55,3]
  // Camera: right = horizontal direction actor -> reactor at frame 0; up = y.
  auto d = (joints[1][0][0] - joints[0][0][0]).index_put_({1}, 0.0);
  if (d.norm().item<double>() < 1e-6) d = torch::tensor({1.0, 0.0, 0.0}, torch::kFloat64);
  d = d / d.norm();
  const double rx = d[0].item<double>(), rz = d[2].item<double>();
  const auto mid = ((joints[0][0][0] + joints[1][0][0]) / 2);
  const double mx = mid[0].item<double>(), mz = mid[2].item<double>();
  const int pw = 260, side_h = 280, top_h = 180, scale = 100;
  Canvas canvas(pw * panels, side_h + top_h);
  const Rgb grey{200, 200, 200};
  for (int k = 0; k < panels; ++k) {
    const int64_t f = panels == 1 ? 0 : k * (T - 1) / (panels - 1);
    const double ox = k * pw + pw / 2.0, ground = side_h - 20, top_cy = side_h + top_h / 2.0;
    canvas.line(k * pw + 10, ground, (k + 1) * pw - 10, ground, 2, grey);
    canvas.line(k * pw + 10, side_h, (k + 1) * pw - 10, side_h, 1, grey);
    for (int p = 0; p < 2; ++p) {
      auto J = joints[p][f].contiguous();
      auto a = J.accessor<double, 2>();
      const Rgb color = p == 0 ? kActorBlue : kReactorGreen;
      auto u = [&](int j) { return ((a[j][0] - mx) * rx + (a[j][2] - mz) * rz); };   // along the pair
      auto v = [&](int j) { return ((a[j][0] - mx) * -rz + (a[j][2] - mz) * rx); };  // across (depth)
      for (int j = 1; j < kNumJoints; ++j) {
        if (j >= 25 || j == 22 || j == 23 || j == 24) continue;  // hands and face: too small here
        const int q = kParents[j];
        const double depth = -(v(j) + v(q)) / 2 / 0.3;
        canvas.line(ox + scale * u(q), ground - scale * a[q][1], ox + scale * u(j), ground - scale * a[j][1], 5,
                    shade(color, depth));
        canvas.line(ox + scale * u(q), top_cy + scale * v(q), ox + scale * u(j), top_cy + scale * v(j), 4, color);
      }
      canvas.disc(ox + scale * u(15), ground - scale * (a[15][1] + 0.06), 11, color);
      canvas.disc(ox + scale * u(15), top_cy + scale * v(15), 9, color);
    }
  }
  return canvas;
}

torch::Tensor penetrating_frames(const torch::Tensor& joints) {
  auto actor = joints.select(-3, 0), reactor = joints.select(-3, 1);                                  // [...,T,55,3]
  auto depth = torch::maximum(penetration_depth(actor, reactor), penetration_depth(reactor, actor));  // [...,T]
  return depth > kPenetratingDepth;
}

}  // namespace arflow
