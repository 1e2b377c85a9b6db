#pragma once
// Physical plausibility of two persons (paper Sec. 3.2, App. D.4 and H): the metrics (intersection
// volume IV, Eq. 25; intersection frequency IF, Eq. 26; foot skate) and the losses that guidance
// descends (the penetration loss, Eq. 10; the foot-slide loss of App. D.4). Bodies are the capsules
// of body.h; lengths are metres unless a name says otherwise. docs/physics.md explains the choices.
#include <torch/torch.h>

#include "arflow/body.h"

namespace arflow {

// ---------------------------------------------------------------- metrics

constexpr double kIntersectionResolution = 0.01;  // m: the lattice spacing of the intersection volume
constexpr double kFootContactHeight = 0.05;       // m above the foot joint's floor: in contact
constexpr int kFootJoints[4] = {7, 8, 10, 11};    // left/right ankle, left/right foot (toes)

// Whether two unions of capsules overlap anywhere, exactly (some capsule pair whose segments are
// closer than the sum of their radii). a, b: Capsules [N,C,3] -> [N] bool.
torch::Tensor capsules_intersect(const Capsules& a, const Capsules& b);

// Volume of the intersection of two unions of capsules per frame, m³: the number of lattice cells
// (centres at (i + 1/2) h on a world grid of spacing h = resolution) inside both, times h³.
// Frames apart cost one distance test per capsule pair (body boxes, then bounding spheres, then
// the exact segment distance find the overlapping pairs); in the others the cells are counted per
// vertical lattice column, from the closed-form spans of height each capsule covers there, so the
// cost grows with the floor area of the overlap, not its volume (200 x 60 frames of two bodies in
// one place: docs/benchmarks.md). a, b: Capsules [N,C,3] -> [N], float64.
torch::Tensor intersection_volume(const Capsules& a, const Capsules& b, double resolution = kIntersectionResolution);

// Both at once (one search for the overlapping capsule pairs): volume [N] m³ and intersects [N]
// bool. resolution = infinity skips the volume (zeros).
struct Intersection {
  torch::Tensor volume, intersects;
};
Intersection intersect(const Capsules& a, const Capsules& b, double resolution = kIntersectionResolution);

// The floor under each foot joint of a person: the lowest height the joint reaches (a person
// stands at some point; a joint in contact is near the lowest it gets). Over the whole clip
// (metrics): [...,1,4]; causal (guidance, so that frame h never depends on later frames): the
// lowest up to each frame, [...,T,4]. joints: [...,T,55,3]; columns in kFootJoints order.
// real: [...,T] bool, the frames that count (padding does not stand on the floor); undefined: all.
torch::Tensor foot_floor(const torch::Tensor& joints, bool causal = false, const torch::Tensor& real = {});

// Foot joints in ground contact: within kFootContactHeight of their floor. joints: [...,T,55,3],
// floor: [...,1,4] or [...,T,4] (foot_floor) -> [...,T,4] bool.
torch::Tensor foot_contacts(const torch::Tensor& joints, const torch::Tensor& floor);

// The horizontal moves of a person's foot joints between adjacent frames, and whether the joint is
// in contact (foot_contacts on `floor`) in both frames, of `planted_by` (another person's joints,
// e.g. the true one a prediction is scored against) or, undefined, of the person itself:
// joints [...,T,55,3] -> move [...,T-1,4,3] (y = 0), both [...,T-1,4] bool.
struct FootSteps {
  torch::Tensor move, both;
};
FootSteps foot_steps(const torch::Tensor& joints, const torch::Tensor& floor, const torch::Tensor& planted_by = {});

struct PhysicalMetrics {
  double iv_cm3 = 0;      // Eq. 25: intersection volume per frame, cm³, averaged over frames and samples
  double if_percent = 0;  // Eq. 26: frames whose bodies intersect (capsules_intersect), % of all frames
  double skate_cm =
      0;  // foot skate of person 1: mean horizontal move of a foot joint in contact in two adjacent frames, cm
  // Jitter of person 1 (ours, not the paper's): the mean length of a joint's acceleration, the
  // second difference of its position over three adjacent frames, mm/frame^2 (0 for a person at
  // rest or in uniform motion; an alternating offset of d mm gives 4d)
  double jitter_mm = 0;
  int64_t frames = 0;
};

// The metrics of pairs: joints [N,2,T,55,3] (person 0 known, person 1 generated or real). The
// floor of person 1's feet is person 0's (foot_floor of the known person: both stand on one floor).
PhysicalMetrics physical_metrics(const torch::Tensor& joints);

// The per-sequence sums behind PhysicalMetrics, so that the metrics of any subset or resample of
// the sequences (the bootstrap over persons of evaluate.h) are ratios of sums. Each [N] float64.
struct PhysicalSums {
  torch::Tensor volume_m3;       // intersection volume summed over the sequence's frames
  torch::Tensor intersecting;    // frames whose bodies intersect
  torch::Tensor slide_m;         // horizontal foot moves in contact, summed
  torch::Tensor contacts;        // foot joints in contact in two adjacent frames
  torch::Tensor acceleration_m;  // lengths of person 1's joint accelerations, summed
  torch::Tensor accelerations;   // how many
  int64_t frames_each = 0;       // T
};
PhysicalSums physical_sums(const torch::Tensor& joints);  // joints as physical_metrics'
// The metrics of the sequences `rows` ([M] int64, repeats allowed) of `sums`; undefined rows: all.
// physical_metrics(j) == physical_metrics(physical_sums(j)).
PhysicalMetrics physical_metrics(const PhysicalSums& sums, const torch::Tensor& rows = {});

// ---------------------------------------------------------------- guidance losses

constexpr double kPenetrationUnit = 0.1;  // m: the length unit of L_pene (so zeta = 0.5 is 5 cm)
constexpr double kGuidanceFrames = 60;    // per-frame weight 1/60 of the guidance losses (docs/physics.md)
constexpr int kPointsPerCapsule = 4;      // L_pene's points on each of the 26 collision capsules' axes
constexpr int kCollisionPoints = 26 * kPointsPerCapsule;  // P = 104

// Eq. 10, the penetration loss of a person against another, summed over the batch:
//   L_pene = 1/(P * 60) * sum over samples, frames h and points i of relu(zeta - c_i^h / 0.1 m),
// c = SDF of the other's collision body at point i of this person's collision body minus i's
// capsule radius (surface-to-surface clearance, negative = penetration), P = 104 points. Equals the
// paper's sum of -min(SDF, zeta) up to a constant and a scale. Differentiable in `joints` (only the
// capsule pairs within reach of zeta are evaluated with gradients).
// zeta_touch (ours, not the paper's; docs/physics.md): the safe distance where a forearm or hand of
// either person is involved (touch_capsules), so that hands may rest on the other body without
// being pushed off it; < 0 means zeta (the paper's one safe distance).
// joints, other: [...,T,55,3] -> scalar
torch::Tensor penetration_loss(const torch::Tensor& joints, const torch::Tensor& other, double zeta,
                               double zeta_touch = -1);
// d penetration_loss / d joints (the other person fixed): plain loops in double for at most 64 CPU
// frames (a stream step's RE-GUID, where autograd's small LibTorch ops cost more than the
// arithmetic), autograd otherwise. joints, other: [...,T,55,3] -> [...,T,55,3].
torch::Tensor penetration_loss_gradient(const torch::Tensor& joints, const torch::Tensor& other, double zeta,
                                        double zeta_touch = -1);
// The collision capsules that may touch the other person (forearms and hands): [26] bool.
torch::Tensor touch_capsules();

// Which frames can have a nonzero L_pene (some capsule pairs within reach of zeta): the others
// give it no gradient. joints, other: [...,T,55,3] -> [...,T] bool.
torch::Tensor penetration_frames(const torch::Tensor& joints, const torch::Tensor& other, double zeta);

// The foot-slide loss (App. D.4, the zero-velocity constraint of Zou et al. 2020): for each foot
// joint in contact (foot_contacts) in frames h-1 and h, its squared horizontal displacement in
// units of 0.1 m, summed with L_pene's per-element weight 1/(104 * 60). Its gradient is
// proportional to the slide, so a guidance step removes a share of it (docs/physics.md).
// Contacts are decided without gradient.
// joints: [...,T,55,3], floor: [...,1,4] or [...,T,4] -> scalar
torch::Tensor foot_slide_loss(const torch::Tensor& joints, const torch::Tensor& floor);

}  // namespace arflow
