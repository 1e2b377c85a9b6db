#pragma once
// Pictures of motions: a software rasteriser (RGB canvas, thick lines, discs), contact sheets,
// animated GIFs (giflib) and the self-contained HTML viewer (three.js, web/).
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
  // Fills rows y0..y1 and columns x0..x1 (inclusive, clipped to the canvas).
  void fill_rect(int x0, int y0, int x1, int y1, Rgb color);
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

// Frames in which the two bodies (capsules, body.h) reach more than kPenetratingDepth into each
// other. joints: [...,T,2,55,3] (pair_joints of a pair) -> [...,T] bool.
constexpr double kPenetratingDepth = 0.01;  // metres
torch::Tensor penetrating_frames(const torch::Tensor& joints);

struct GifOptions {
  // GIF delays are hundredths of a second: rounded so that the total duration is exact. Browsers
  // slow delays under 2 cs down to 10 cs, so above 50 fps only every ceil(fps/50)-th frame is kept.
  double fps = 30;
  int width = 480, height = 360;
};
// An animated GIF of a pair motion [T,56,6], one GIF frame per motion frame (up to 50 fps), from a fixed camera
// beside the pair (perpendicular to the line between them at frame 0, 20 degrees above, 40 degree
// field of view): shaded capsules on a grid floor, actor blue, reactor green, a red bar on top in
// penetrating frames. Loops forever. Atomic; UserError when built without giflib.
void write_gif(const std::string& path, const torch::Tensor& pair, const Skeleton& skeleton, const GifOptions& options);

struct ViewerMotion {
  std::string name;    // shown in the sample menu
  torch::Tensor pair;  // [T,56,6]
};
// The HTML viewer: one self-contained page (three.js bundled in, no network) showing the motions,
// selectable, with play/pause, scrub bar, speed, orbit camera, frame counter and penetrating
// frames marked red. fps: the motions' frame rate.
std::string viewer_html(const std::vector<ViewerMotion>& motions, const Skeleton& skeleton, double fps,
                        const std::string& title);
void write_viewer(const std::string& path, const std::vector<ViewerMotion>& motions, const Skeleton& skeleton,
                  double fps, const std::string& title);

// The live page of `arflow serve` (docs/serving.md), the same bundle as the viewer: pick one of
// `actors` or drop a .bvh (the page posts it to /bvh), play it at `fps` into /stream and draw the
// partner as its frames come back, with the round trip's p50 / p99 and a RE-GUID toggle. The page
// does FK itself, from `skeleton`'s rest joints.
struct LiveActor {
  std::string name;      // shown in the actor menu
  torch::Tensor person;  // [T,56,3] axis-angle, the stream's frames
};
struct LivePageSettings {
  std::string title = "arflow serve";
  double fps = 30;
  int steps = 5;        // the page's /stream?steps=
  bool re_guid = true;  // the toggle's first state
  double beta = 0;      // /stream?beta=
};
std::string live_page_html(const std::vector<LiveActor>& actors, const Skeleton& skeleton,
                           const LivePageSettings& settings);

}  // namespace arflow
