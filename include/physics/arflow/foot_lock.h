#pragma once
// Ours, not the paper's (docs/physics.md, "Foot lock"): a causal fix of a generated person's foot
// skate. A foot joint in ground contact (foot_contacts' rule: within kFootContactHeight of the
// floor) in this frame and the last one is held where it stood, and the leg reaches it by two-bone
// IK: the hip and knee rotations bend the leg, the ankle keeps its world orientation (so the toes
// come along), and the root, the spine and the other leg stay where the generator put them. A
// hold moves a foot at most kFootLockReach (asked for more, the foot slides along that far behind);
// when the foot lifts, its offset fades by kFootLockRelease per frame, so that nothing jumps. The floor is the known
// person's (the metrics' rule: both stand on one floor), the lowest of its foot joints so far.
//
// Each output frame reads only the frames up to its own: a stream that carries a FootLockState
// from frame to frame gives offline sampling's output frame by frame.
#include <torch/torch.h>

#include "arflow/skeleton.h"

namespace arflow {

constexpr double kFootLockRelease = 0.5;  // share of a released foot's offset kept each frame
constexpr double kFootLockReach = 0.25;   // m: the most a hold moves a foot from where the generator put it

// What the lock carries from one frame to the next, per sequence; undefined before the first.
struct FootLockState {
  torch::Tensor floor;    // [B,4] float64: the known person's lowest foot joints so far (kFootJoints order)
  torch::Tensor feet;     // [B,4,3] float64: the locked person's foot joints in the last frame
  torch::Tensor contact;  // [B,4] bool: which of them were in contact
  torch::Tensor offset;   // [B,2,3] float64: how far each foot (left, right) was moved in the last frame
};

// person, known: [B,T,56,3] axis-angle in the world; state: empty for a clip's first frame, then
// replaced by the state after the last frame (new tensors: the old ones are not written).
// -> person with the legs' rotations (rows 1, 2, 4, 5, 7, 8) changed where a foot is held, [B,T,56,3]
// in person's dtype; frames where no foot is moved are returned unchanged, bit for bit.
torch::Tensor lock_feet(const Skeleton& skeleton, const torch::Tensor& person, const torch::Tensor& known,
                        FootLockState& state);

}  // namespace arflow
