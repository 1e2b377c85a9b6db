#pragma once
// Pictures of motions: a software rasteriser (RGB canvas, thick lines, discs) and contact sheets.
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

struct Rgb {
  uint8_t r, g, b;
};
constexpr Rgb kActorBlue{40, 90, 220};
constexpr Rgb kReactorGreen{30, 160, 60};

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = {255, 255, 255});
  int width() const { return width_; }
  int height() const { return height_; }
  void disc(double x, double y, double radius, Rgb color);
  void line(double x0, double y0, double x1, double y1, double thickness, Rgb color);
  const std::vector<uint8_t>& pixels() const { return pixels_; }  // RGB, row-major
  // PNG via libpng; atomic. UserError when built without libpng.
  void write_png(const std::string& path) const;

 private:
  int width_, height_;
  std::vector<uint8_t> pixels_;
};

// A contact sheet of a pair motion [T,56,6]: `panels` frames evenly spaced, each drawn from the side
// (camera perpendicular to the line between the two persons at frame 0) over a top view.
// Actor blue, reactor green. Labels are not drawn (no font); the caption goes in the document.
Canvas contact_sheet(const torch::Tensor& pair, const Skeleton& skeleton, int panels);

}  // namespace arflow
