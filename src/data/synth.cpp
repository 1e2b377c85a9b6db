// The synthetic two-person interaction benchmark. Each person is driven by timed, eased intentions
// (synth_rig.h turns them into joint rotations). The actor follows a per-class script; the reactor
// is a state machine fed by a delay line of the actor's joint positions (its reaction time), so a
// reactor frame depends only on what the actor did before it. See docs/synthetic_benchmark.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "arflow/errors.h"
#include "synth_internal.h"

namespace arflow::synth {

namespace {

constexpr double kPi = 3.14159265358979323846;
enum Class { kPush, kPunch, kHandshake, kHug, kWave, kKick, kHighFive, kHandOver, kBow, kPoint, kNumClasses };
const int kStyles[kNumClasses] = {3, 4, 3, 3, 3, 3, 3, 2, 3, 3};

constexpr int kPelvisJ = 0, kLeftAnkleJ = 7, kRightAnkleJ = 8, kHeadJ = 15, kLeftShoulderJ = 16, kRightShoulderJ = 17,
              kLeftWristJ = 20, kRightWristJ = 21;

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// A smooth random signal: a sum of three sinusoids of random frequency and phase.
struct Wiggle {
  double amp[3], freq[3], phase[3];
  Wiggle() = default;
  Wiggle(Random& r, double amplitude, double fmin, double fmax) {
    for (int i = 0; i < 3; ++i) {
      amp[i] = amplitude * r.uniform(0.3, 1.0) / 1.9;
      freq[i] = r.uniform(fmin, fmax);
      phase[i] = r.uniform(0, 2 * kPi);
    }
  }
  double at(double t) const {
    double v = 0;
    for (int i = 0; i < 3; ++i) v += amp[i] * std::sin(2 * kPi * freq[i] * t + phase[i]);
    return v;
  }
};

// Ground point of the pelvis and a point given in the person's body frame (x left, z forward,
// y absolute height).
Vec3 in_body(const Intent& I, const Vec3& local) {
  return Vec3(I.x, 0, I.z) + rot_y(I.yaw) * Vec3(local.x(), 0, local.z()) + Vec3(0, local.y(), 0);
}
Vec3 lerp(const Vec3& a, const Vec3& b, double w) { return a + (b - a) * w; }
double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }
// Envelope: rises over [start, start+rise], holds, falls over [end, end+fall].
double envelope(double t, double start, double rise, double end, double fall) {
  return ramp(t, start, rise) * (1 - ramp(t, end, fall));
}

// Foot placement: keeps each foot planted until the pelvis (extrapolated by its velocity) has
// left it behind, then steps it along a lifted arc, one foot at a time.
class Feet {
 public:
  void update(double t, double dt, double step_time, Intent& I) {
    const Vec3 g(I.x, 0, I.z);
    const Vec3 velocity = initialised_ ? Vec3((g - last_) / dt) : Vec3::Zero();
    last_ = g;
    I.pelvis_height -= 0.06 * std::min(1.0, velocity.norm() / 1.2);  // knees bend more on the move
    auto desired = [&](int s) -> Vec3 {
      return g + rot_y(I.yaw) * Vec3(s == 0 ? 0.105 : -0.105, 0, -0.035) + Vec3(0, 0.08, 0);
    };
    if (!initialised_) {
      for (int s = 0; s < 2; ++s) plant_[s] = desired(s), yaw_[s] = I.yaw;
      initialised_ = true;
    }
    if (swing_ >= 0 && t >= t0_ + duration_) {
      plant_[swing_] = to_;
      yaw_[swing_] = to_yaw_;
      swing_ = -1;
    }
    if (swing_ < 0 && !I.hold_feet) {
      Vec3 lead = velocity * step_time;
      if (lead.norm() > 0.3) lead *= 0.3 / lead.norm();
      double worst = 0;
      int pick = -1;
      for (int s = 0; s < 2; ++s) {
        double error = (desired(s) + lead - plant_[s]).norm() + 0.2 * std::abs(wrap_angle(I.yaw - yaw_[s]));
        if (error > worst) worst = error, pick = s;
      }
      if (worst > 0.06) {
        swing_ = pick;
        t0_ = t;
        duration_ = step_time;
        from_ = plant_[pick];
        from_yaw_ = yaw_[pick];
        to_ = desired(pick) + lead;
        to_yaw_ = I.yaw;
      }
    }
    for (int s = 0; s < 2; ++s) {
      if (s == swing_) {
        const double u = std::clamp((t - t0_) / duration_, 0.0, 1.0);
        I.ankle[s] = lerp(from_, to_, smoothstep(u)) + Vec3(0, 0.07 * std::sin(kPi * u), 0);
        I.foot_yaw[s] = from_yaw_ + wrap_angle(to_yaw_ - from_yaw_) * smoothstep(u);
      } else {
        I.ankle[s] = plant_[s];
        I.foot_yaw[s] = yaw_[s];
      }
    }
  }
  bool planted(int side) const { return swing_ != side; }

 private:
  bool initialised_ = false;
  Vec3 last_ = Vec3::Zero();
  std::array<Vec3, 2> plant_{Vec3::Zero(), Vec3::Zero()};
  std::array<double, 2> yaw_{0, 0};
  int swing_ = -1;
  double t0_ = 0, duration_ = 0.3, from_yaw_ = 0, to_yaw_ = 0;
  Vec3 from_ = Vec3::Zero(), to_ = Vec3::Zero();
};

// Idle motion and mocap-like noise of one person, applied to its intentions.
struct Liveliness {
  Wiggle sway_x, sway_z, lean, twist, look, hand[2][3];
  explicit Liveliness(Random& r) {
    sway_x = Wiggle(r, 0.012, 0.1, 0.5);
    sway_z = Wiggle(r, 0.010, 0.1, 0.5);
    lean = Wiggle(r, 0.02, 0.2, 0.8);
    twist = Wiggle(r, 0.03, 0.1, 0.6);
    look = Wiggle(r, 0.15, 0.1, 0.5);
    for (auto& side : hand)
      for (auto& w : side) w = Wiggle(r, 0.012, 0.3, 1.5);
  }
  void apply(double t, Intent& I) const {
    I.x += sway_x.at(t);
    I.z += sway_z.at(t);
    I.lean += lean.at(t);
    I.twist += twist.at(t);
    I.look += Vec3(look.at(t), 0.3 * look.at(t + 7.0), 0);
    for (int s = 0; s < 2; ++s) I.hand[s] += Vec3(hand[s][0].at(t), hand[s][1].at(t), hand[s][2].at(t));
  }
};

// ---------------------------------------------------------------- the actor's scripts

// Pelvis distance from the reactor at which the actor performs each class (0 = stays).
double stand_distance(int c) {
  switch (c) {
    case kPush:
      return 0.58;
    case kPunch:
      return 0.85;
    case kHandshake:
      return 0.80;
    case kHug:
      return 0.34;
    case kKick:
      return 1.0;
    case kHighFive:
      return 0.85;
    case kHandOver:
      return 0.80;
    default:
      return 0;
  }
}

struct ActorPlan {
  double walk_start, walk_end, act;  // s
  double z_end;                      // pelvis z after the approach
};

ActorPlan plan_actor(const Params& p) {
  ActorPlan plan{p.onset, p.onset, p.onset, 0};
  const double stand = stand_distance(p.class_index);
  if (stand > 0 && p.distance > stand + 0.05) {
    const double length = p.distance - stand;
    plan.z_end = length;
    plan.walk_end = p.onset + p.tempo * (length / 1.1 + 0.25);
    // Gestures start as the last step lands; a kick needs both feet down first.
    plan.act = plan.walk_end + (p.class_index == kKick ? 0.35 : -0.25) * p.tempo;
  }
  return plan;
}

// The reactor's initial body (the actor knows where the other person stands).
Intent reactor_start(const Params& p) {
  Intent I;
  I.x = p.lateral;
  I.z = p.distance;
  I.yaw = kPi + p.facing;
  I.pelvis_height = p.reactor_height;
  return I;
}

// What every actor gesture reads: the parameters and plan, the time, the reactor's initial body and
// two spots derived from it before the gesture moves the actor's hands.
struct ActorScene {
  const Params& p;
  const ActorPlan& plan;
  double t, s;  // scene time; script time of the gesture (t - plan.act)
  double a, T;  // amplitude, tempo
  Intent R;     // the reactor's initial body
  Vec3 reactor_chest, mid;
};

void actor_push(const ActorScene& c, Intent& I) {
  const double a = c.a, T = c.T, s = c.s;
  const Intent& R = c.R;
  const Vec3& reactor_chest = c.reactor_chest;
  const Params& p = c.p;
  const double w = envelope(s, 0, 0.25 * T, 0.75 * T, 0.4 * T);
  const double shove = ramp(s, 0.22 * T, 0.15 * T) * (1 - ramp(s, 0.6 * T, 0.3 * T));
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 0.13 : -0.13;
    I.hand[side] = reactor_chest + rot_y(R.yaw) * Vec3(-x, 0, 0.07 - p.penetration - 0.08 * a * shove);
    I.hand[side].y() += -0.02;
    I.reach[side] = w;
  }
  I.lean = 0.2 * a * w + 0.1 * shove;
}

void actor_punch(const ActorScene& c, Intent& I) {
  const double a = c.a, T = c.T, s = c.s;
  const Intent& R = c.R;
  const double cock = envelope(s, 0, 0.2 * T, 0.2 * T, 0.12 * T);
  const double thrust = envelope(s, 0.22 * T, 0.13 * T, 0.45 * T, 0.35 * T);
  const Vec3 target = in_body(R, Vec3(0, 1.52, 0.25));  // stops short of the face
  const Vec3 cocked = in_body(I, Vec3(-0.22, 1.3, 0.05));
  I.hand[1] = thrust > 0 ? lerp(cocked, target, thrust) : cocked;
  I.reach[1] = std::max(cock, thrust);
  I.hand[0] = in_body(I, Vec3(0.12, 1.42, 0.25));  // guard
  I.reach[0] = envelope(s, 0, 0.2 * T, 0.8 * T, 0.3 * T);
  I.twist = 0.35 * a * thrust - 0.15 * cock;
  I.lean = 0.15 * thrust;
}

void actor_handshake(const ActorScene& c, Intent& I) {
  const double a = c.a, T = c.T, s = c.s;
  const Vec3& mid = c.mid;
  const double w = envelope(s, 0, 0.45 * T, 1.5 * T, 0.4 * T);
  const double shake = 0.035 * a * std::sin(2 * kPi * 2.4 * (s - 0.6 * T)) * envelope(s, 0.6 * T, 0.1, 1.4 * T, 0.1);
  I.hand[1] = Vec3(mid.x() - 0.02, 1.0 + shake, mid.z() - 0.06);
  I.reach[1] = w;
  I.curl[1] = 0.15 + 0.35 * w;
  I.lean = 0.08 * w;
  I.look = lerp(I.look, I.hand[1], 0.4 * w);
}

void actor_hug(const ActorScene& c, Intent& I) {
  const double T = c.T, s = c.s, t = c.t;
  const Intent& R = c.R;
  const ActorPlan& plan = c.plan;
  const Params& p = c.p;
  const double open = envelope(t, plan.walk_end - 0.6 * T, 0.4 * T, plan.act + 0.45 * T, 0.2 * T);
  const double wrap = envelope(s, 0.35 * T, 0.35 * T, 1.5 * T, 0.4 * T);
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1 : -1;
    const Vec3 wide = in_body(I, Vec3(0.55 * x, 1.35, 0.25));
    const Vec3 around = in_body(R, Vec3(-0.1 * x, 1.2 + 0.06 * x, -0.12 - p.penetration));
    I.hand[side] = wrap > 0 ? lerp(wide, around, wrap) : wide;
    I.reach[side] = std::max(open, wrap);
  }
  I.lean = 0.1 * wrap;
  I.look = in_body(R, Vec3(0.5, 1.5, -0.5));  // head beside the partner's
}

void actor_wave(const ActorScene& c, Intent& I) {
  const double a = c.a, T = c.T, s = c.s;
  const double up = envelope(s, 0, 0.35 * T, 1.35 * T, 0.35 * T);
  const double wave = std::sin(2 * kPi * 2.3 * (s - 0.35 * T)) * envelope(s, 0.3 * T, 0.1, 1.3 * T, 0.1);
  I.hand[1] = in_body(I, Vec3(-0.32 - 0.1 * a * wave, 1.62 + 0.05 * a, 0.12));
  I.reach[1] = up;
  I.wrist_pitch[1] = -0.3 * up;
  I.curl[1] = 0.05;
}

void actor_kick(const ActorScene& c, Intent& I) {
  const double a = c.a, T = c.T, s = c.s;
  I.hold_feet = s > -0.05 && s < 1.0 * T;
  I.lean = -0.25 * a * envelope(s, 0, 0.2 * T, 0.45 * T, 0.3 * T);
  for (int side = 0; side < 2; ++side) {
    I.hand[side] = in_body(I, Vec3(side == 0 ? 0.25 : -0.25, 1.15, 0.25));
    I.reach[side] = 0.6 * envelope(s, 0, 0.2 * T, 0.6 * T, 0.3 * T);
  }
  // the kicking foot is placed after the foot planner (see kick_foot)
}

void actor_high_five(const ActorScene& c, Intent& I) {
  const double a = c.a, T = c.T, s = c.s;
  const Vec3& mid = c.mid;
  const double up = envelope(s, 0, 0.45 * T, 1.1 * T, 0.4 * T);
  I.hand[1] = Vec3(mid.x() - 0.05, 1.72 + 0.05 * a, mid.z() - 0.05);
  I.reach[1] = up;
  I.wrist_pitch[1] = -0.7 * up;
  I.curl[1] = 0.0;
  I.look = lerp(I.look, I.hand[1], 0.5 * up);
}

void actor_hand_over(const ActorScene& c, Intent& I) {
  const double T = c.T, s = c.s;
  const Vec3& mid = c.mid;
  const double out = envelope(s, 0, 0.5 * T, 1.35 * T, 0.45 * T);
  I.hand[1] = Vec3(mid.x() - 0.04, 1.05, mid.z() - 0.08);
  I.reach[1] = out;
  I.curl[1] = 0.7 * (1 - ramp(s, 1.1 * T, 0.2 * T)) + 0.1;  // holds, then lets go
  I.look = lerp(I.look, I.hand[1], 0.6 * out);
}

void actor_bow(const ActorScene& c, Intent& I) {
  const double a = c.a, T = c.T, s = c.s;
  const double bow = envelope(s, 0, 0.5 * T, 0.85 * T, 0.5 * T);
  I.lean = (0.45 + 0.3 * a) * bow;
  I.nod = 0.3 * bow;
  for (int side = 0; side < 2; ++side) {
    I.hand[side] = in_body(I, Vec3(side == 0 ? 0.05 : -0.05, 0.85, 0.18));
    I.reach[side] = 0.8 * bow;
  }
}

void actor_point(const ActorScene& c, Intent& I) {
  const double T = c.T, s = c.s;
  const Params& p = c.p;
  const int side = p.side > 0 ? 0 : 1;  // pointing to the left uses the left arm
  const double up = envelope(s, 0, 0.4 * T, 1.3 * T, 0.4 * T);
  const Vec3 spot = in_body(I, Vec3(2.2 * p.side, 1.2, 1.4));
  const Vec3 shoulder = in_body(I, Vec3(side == 0 ? 0.18 : -0.18, 1.38, 0));
  I.hand[side] = shoulder + (spot - shoulder).normalized() * 0.56;
  I.reach[side] = up;
  I.curl[side] = 0.6;
  I.look = lerp(I.look, spot, up);
  I.twist = 0.25 * p.side * up;
}

// The gesture of each class, in Class order.
using ActorGesture = void (*)(const ActorScene&, Intent&);
constexpr ActorGesture kActorGestures[kNumClasses] = {actor_push, actor_punch, actor_handshake, actor_hug,
                                                      actor_wave, actor_kick,  actor_high_five, actor_hand_over,
                                                      actor_bow,  actor_point};

void actor_script(const Params& p, const ActorPlan& plan, double t, Intent& I) {
  const Intent R = reactor_start(p);
  const double walk = ramp(t, plan.walk_start, plan.walk_end - plan.walk_start);
  I.z = plan.z_end * walk;
  I.pelvis_height = p.actor_height - 0.02 * envelope(t, plan.walk_start, 0.2, plan.walk_end - 0.2, 0.2);
  I.look = in_body(R, Vec3(0, 1.58, 0));
  const ActorScene scene{p,
                         plan,
                         t,
                         t - plan.act,
                         p.amplitude,
                         p.tempo,
                         R,
                         in_body(R, Vec3(0, 1.25, 0.11)),
                         0.5 * (Vec3(I.x, 0, I.z) + Vec3(R.x, 0, R.z))};
  kActorGestures[p.class_index](scene, I);
}

// The kick overrides the planted right foot: out towards the partner's belly and back.
void kick_foot(const Params& p, const ActorPlan& plan, double t, Intent& I) {
  if (p.class_index != kKick) return;
  const double s = t - plan.act, T = p.tempo;
  const double w = envelope(s, 0.05 * T, 0.25 * T, 0.45 * T, 0.3 * T);
  const Vec3 target = in_body(I, Vec3(-0.08, 0.55 + 0.2 * p.amplitude, 0.55));
  I.ankle[1] = lerp(I.ankle[1], target, w);
  I.foot_pitch[1] = 0.5 * w;
}

// ---------------------------------------------------------------- the reactor's state machine

// What the reactor sees of the actor: joint positions through the delay line.
class DelayedView {
 public:
  DelayedView(const std::vector<Joints>& actor, int64_t delay) : actor_(actor), delay_(delay) {}
  void at_frame(int64_t k) { k_ = k; }
  const Joints& now() const { return actor_[index(k_ - delay_)]; }
  const Joints& before() const { return actor_[index(k_ - delay_ - 1)]; }
  const Joints& first() const { return actor_[0]; }

 private:
  size_t index(int64_t j) const { return static_cast<size_t>(std::max<int64_t>(j, 0)); }
  const std::vector<Joints>& actor_;
  int64_t delay_, k_ = 0;
};

struct ReactorState {
  double trigger = -1;  // time the (delayed) trigger fired
  Vec3 anchor = Vec3::Zero();
  Vec3 smoothed_hand = Vec3::Zero();
  bool smoothed_init = false;
};

double horizontal(const Vec3& v) { return std::hypot(v.x(), v.z()); }

bool trigger_condition(int c, const Joints& o, const Joints& before, const Joints& first, double fps,
                       const Intent& me) {
  const Vec3 my_chest = in_body(me, Vec3(0, 1.25, 0.1));
  const Vec3 my_head = in_body(me, Vec3(0, 1.55, 0.05));
  const Vec3 pelvis = o[kPelvisJ];
  auto reach_out = [&](int wrist) { return horizontal(o[wrist] - pelvis); };
  switch (c) {
    case kPush:
      return (o[kLeftWristJ] - my_chest).norm() < 0.22 || (o[kRightWristJ] - my_chest).norm() < 0.22;
    case kPunch: {
      const double speed = (o[kRightWristJ] - before[kRightWristJ]).norm() * fps;
      return speed > 1.6 && (o[kRightWristJ] - my_head).norm() < 0.8;
    }
    case kHandshake:
    case kHandOver:
      return reach_out(kRightWristJ) > 0.25 && o[kRightWristJ].y() < 1.25 && o[kRightWristJ].y() > 0.8;
    case kHug:
      return horizontal(pelvis - Vec3(me.x, 0, me.z)) < 0.8 && (o[kLeftWristJ] - o[kRightWristJ]).norm() > 0.75;
    case kWave:
    case kHighFive:
      return std::max(o[kLeftWristJ].y(), o[kRightWristJ].y()) > o[kHeadJ].y() - 0.05;
    case kKick:
      return std::max(o[kLeftAnkleJ].y(), o[kRightAnkleJ].y()) > 0.3;
    case kBow:
      return o[kHeadJ].y() < first[kHeadJ].y() - 0.08;
    case kPoint:
      return std::max(reach_out(kLeftWristJ), reach_out(kRightWristJ)) > 0.45 &&
             std::max(o[kLeftWristJ].y(), o[kRightWristJ].y()) > 1.15;
  }
  return false;
}

// What every reaction reads: the parameters, the actor as seen now, the time since the reactor
// noticed, its style, its own directions at that moment, and its state across frames.
struct ReactorScene {
  const Params& p;
  const Joints& o;  // the actor's joints as the reactor sees them now
  double r, T;      // time since the trigger; tempo
  int style;
  Vec3 back_dir, left_dir;  // the reactor's backward and left at the trigger frame's yaw
  ReactorState& st;
};

// Moves the reactor's pelvis on the ground by `offset`.
void step_by(Intent& I, const Vec3& offset) { I.x += offset.x(), I.z += offset.z(); }

void reactor_push(const ReactorScene& c, Intent& I) {
  const double T = c.T, r = c.r;
  const int style = c.style;
  const Vec3& back_dir = c.back_dir;
  const Params& p = c.p;
  const double dist[3] = {0.45, 0.55, 0.35};
  const double dur[3] = {0.45, 0.8, 0.55};
  const double w = ramp(r, 0, dur[style] * T);
  step_by(I, back_dir * dist[style] * w);
  if (style == 2) I.yaw += 0.5 * p.side * w;
  const double hunch = envelope(r, 0, 0.12, 0.35 * T, 0.5 * T);
  I.lean = 0.3 * hunch;
  I.side_lean = style == 2 ? 0.15 * p.side * hunch : 0;
  for (int side = 0; side < 2; ++side) {
    I.hand[side] = in_body(I, Vec3(side == 0 ? 0.3 : -0.3, 1.15, 0.35));
    I.reach[side] = 0.7 * hunch;
  }
}

void reactor_punch(const ReactorScene& c, Intent& I) {
  const double T = c.T, r = c.r;
  const int style = c.style;
  const Vec3& back_dir = c.back_dir;
  const Vec3& left_dir = c.left_dir;
  const double w = envelope(r, 0, 0.22 * T, 0.7 * T, 0.45 * T);
  if (style == 0 || style == 1) {
    const double dir = style == 0 ? 1 : -1;
    I.side_lean = 0.35 * dir * w;
    step_by(I, left_dir * 0.12 * dir * w);
    I.lean = 0.1 * w;
  } else if (style == 2) {
    for (int side = 0; side < 2; ++side) {
      I.hand[side] = in_body(I, Vec3(side == 0 ? 0.09 : -0.09, 1.5, 0.24));
      I.reach[side] = w;
      I.curl[side] = 0.8 * w;
    }
    I.lean = -0.08 * w;
    I.nod = 0.2 * w;
  } else {
    I.lean = -0.3 * w;
    step_by(I, back_dir * 0.3 * ramp(r, 0, 0.4 * T));
  }
}

void reactor_handshake(const ReactorScene& c, Intent& I) {
  const Joints& o = c.o;
  const double T = c.T, r = c.r;
  const int style = c.style;
  ReactorState& st = c.st;
  const Params& p = c.p;
  // Hand to where the actor's hand was seen, smoothed; joins the shake with its own rhythm.
  const Vec3 seen = o[kRightWristJ];
  if (!st.smoothed_init) st.smoothed_hand = seen, st.smoothed_init = true;
  st.smoothed_hand = lerp(st.smoothed_hand, seen, 0.25);
  const double w = envelope(r, 0, 0.4 * T, 1.4 * T, 0.4 * T);
  const double shake = 0.03 * std::sin(2 * kPi * 2.4 * (r - 0.4 * T)) * envelope(r, 0.4 * T, 0.1, 1.3 * T, 0.1);
  // Palms clasp: the wrists stop a few centimetres apart (less when `penetration` is large).
  I.hand[1] = st.smoothed_hand + Vec3(0, shake, 0) - rot_y(I.yaw) * Vec3(0, 0, 0.05 - p.penetration);
  I.reach[1] = w;
  I.curl[1] = 0.15 + 0.35 * w;
  if (style == 1) I.lean = 0.3 * w, I.nod = 0.2 * w;
  if (style == 2) {
    I.hand[0] = st.smoothed_hand + Vec3(0, 0.07, 0);
    I.reach[0] = envelope(r, 0.2 * T, 0.4 * T, 1.2 * T, 0.4 * T);
    I.curl[0] = 0.4;
  }
}

void reactor_hug(const ReactorScene& c, Intent& I) {
  const Joints& o = c.o;
  const double T = c.T, r = c.r;
  const int style = c.style;
  const Params& p = c.p;
  const double open = envelope(r, 0, 0.3 * T, 0.35 * T, 0.2 * T);
  const double wrap = envelope(r, 0.3 * T, 0.35 * T, 1.4 * T, 0.4 * T);
  const Vec3 a_pelvis = o[kPelvisJ];
  const Vec3 a_left = (o[kLeftShoulderJ] - o[kRightShoulderJ]).normalized();
  const Vec3 a_back = a_left.cross(Vec3(0, 1, 0)).normalized() * -1;  // actor's backward
  for (int side = 0; side < 2; ++side) {
    if (style == 1 && side == 0) continue;  // one-arm hug: the right arm only
    const double x = side == 0 ? 1 : -1;
    const Vec3 wide = in_body(I, Vec3(0.5 * x, 1.35, 0.25));
    Vec3 around = Vec3(a_pelvis.x(), 1.22, a_pelvis.z()) + a_left * (0.1 * x) + a_back * (0.12 + p.penetration);
    if (style == 2 && side == 1) around.y() += 0.05 * std::sin(2 * kPi * 3 * r);
    I.hand[side] = wrap > 0 ? lerp(wide, around, wrap) : wide;
    I.reach[side] = std::max(open, wrap);
  }
  I.look = o[kHeadJ] + a_left * 0.5 + a_back * 0.5;
  if (style == 1) I.yaw += 0.3 * wrap;
}

void reactor_wave(const ReactorScene& c, Intent& I) {
  const double T = c.T, r = c.r;
  const int style = c.style;
  const double up = envelope(r, 0, 0.35 * T, 1.1 * T, 0.35 * T);
  const double wave = std::sin(2 * kPi * 2.2 * (r - 0.35 * T)) * envelope(r, 0.3 * T, 0.1, 1.0 * T, 0.1);
  if (style == 2) {
    I.nod = 0.3 * std::max(0.0, std::sin(2 * kPi * 1.6 * r)) * envelope(r, 0, 0.1, 1.2 * T, 0.2);
    I.hand[1] = in_body(I, Vec3(-0.3, 1.3, 0.25));
    I.reach[1] = 0.7 * up;
  } else {
    const int side = style == 0 ? 1 : 0;
    const double x = side == 0 ? 1 : -1;
    I.hand[side] = in_body(I, Vec3(x * (0.32 + 0.1 * wave), 1.62, 0.12));
    I.reach[side] = up;
    I.wrist_pitch[side] = -0.3 * up;
  }
}

void reactor_kick(const ReactorScene& c, Intent& I) {
  const double T = c.T, r = c.r;
  const int style = c.style;
  const Vec3& back_dir = c.back_dir;
  const Vec3& left_dir = c.left_dir;
  const double w = ramp(r, 0, 0.4 * T);
  if (style == 0)
    step_by(I, back_dir * 0.45 * w), I.lean = 0.2 * envelope(r, 0, 0.2, 0.6 * T, 0.4);
  else
    step_by(I, left_dir * 0.45 * w * (style == 1 ? 1 : -1));
  for (int side = 0; side < 2; ++side) {
    I.hand[side] = in_body(I, Vec3(side == 0 ? 0.2 : -0.2, 1.05, 0.3));
    I.reach[side] = 0.6 * envelope(r, 0, 0.2, 0.8 * T, 0.4);
  }
}

void reactor_high_five(const ReactorScene& c, Intent& I) {
  const Joints& o = c.o;
  const double T = c.T, r = c.r;
  const int style = c.style;
  const Vec3& left_dir = c.left_dir;
  const Params& p = c.p;
  const double up = envelope(r, 0, 0.35 * T, 0.7 * T, 0.4 * T);
  const Vec3 seen = o[kRightWristJ] - rot_y(I.yaw) * Vec3(0, 0, 0.05 - p.penetration);
  const int first = style == 1 ? 1 : 0;
  for (int side = 0; side < 2; ++side) {
    if (style != 2 && side != first) continue;
    const double spread = style == 2 ? (side == 0 ? 0.12 : -0.12) : 0;
    I.hand[side] = seen + left_dir * spread;
    I.reach[side] = up;
    I.wrist_pitch[side] = -0.7 * up;
    I.curl[side] = 0;
  }
}

void reactor_hand_over(const ReactorScene& c, Intent& I) {
  const Joints& o = c.o;
  const double T = c.T, r = c.r;
  const int style = c.style;
  ReactorState& st = c.st;
  const int side = style == 0 ? 1 : 0;
  if (!st.smoothed_init) st.anchor = o[kRightWristJ], st.smoothed_init = true;
  const double take = envelope(r, 0, 0.45 * T, 0.85 * T, 0.5 * T);
  const double keep = ramp(r, 0.85 * T, 0.5 * T) * (1 - ramp(r, 1.6 * T, 0.4 * T));
  const Vec3 grasp = st.anchor + Vec3(0, 0.04, 0);
  const Vec3 chest = in_body(I, Vec3(side == 0 ? 0.1 : -0.1, 1.12, 0.28));
  I.hand[side] = keep > 0 ? lerp(grasp, chest, ramp(r, 0.85 * T, 0.5 * T)) : grasp;
  I.reach[side] = std::max(take, keep);
  I.curl[side] = 0.15 + 0.6 * ramp(r, 0.4 * T, 0.15 * T);
  I.lean = 0.12 * take;
  I.look = lerp(I.look, grasp, take);
}

void reactor_bow(const ReactorScene& c, Intent& I) {
  const double T = c.T, r = c.r;
  const int style = c.style;
  const double depth[3] = {0.75, 0.35, 0.0};
  const double w = envelope(r, 0, 0.45 * T, 0.75 * T, 0.45 * T);
  I.lean = depth[style] * w;
  I.nod = (style == 2 ? 0.45 : 0.3) * w;
}

void reactor_point(const ReactorScene& c, Intent& I) {
  const Joints& o = c.o;
  const double T = c.T, r = c.r;
  const int style = c.style;
  const int arm = o[kLeftWristJ].y() > o[kRightWristJ].y() ? kLeftWristJ : kRightWristJ;
  const int shoulder = arm == kLeftWristJ ? kLeftShoulderJ : kRightShoulderJ;
  const Vec3 spot = o[arm] + 3.0 * (o[arm] - o[shoulder]);
  const double w = envelope(r, 0, 0.4 * T, 1.3 * T, 0.5 * T);
  I.look = lerp(I.look, spot, w);
  if (style == 1) {
    const Vec3 to = spot - Vec3(I.x, 0, I.z);
    const double want = std::atan2(to.x(), to.z());
    I.yaw += std::clamp(wrap_angle(want - I.yaw), -0.7, 0.7) * ramp(r, 0.1 * T, 0.6 * T);
  }
  if (style == 2) {  // points along, with the arm on the spot's side
    const Vec3 local = rot_y(I.yaw).transpose() * (spot - Vec3(I.x, 0, I.z));
    const int hand = local.x() > 0 ? 0 : 1;
    const Vec3 my_shoulder = in_body(I, Vec3(hand == 0 ? 0.18 : -0.18, 1.38, 0));
    I.hand[hand] = my_shoulder + (spot - my_shoulder).normalized() * 0.56;
    I.reach[hand] = envelope(r, 0.15 * T, 0.4 * T, 1.1 * T, 0.4 * T);
    I.curl[hand] = 0.6;
  }
}

// The reaction of each class, in Class order.
using Reaction = void (*)(const ReactorScene&, Intent&);
constexpr Reaction kReactions[kNumClasses] = {reactor_push, reactor_punch, reactor_handshake, reactor_hug,
                                              reactor_wave, reactor_kick,  reactor_high_five, reactor_hand_over,
                                              reactor_bow,  reactor_point};

void reactor_script(const Params& p, double t, ReactorState& st, const DelayedView& view, Intent& I) {
  const Joints& o = view.now();
  I.look = o[kHeadJ];
  if (st.trigger < 0 && trigger_condition(p.class_index, o, view.before(), view.first(), p.fps, I)) st.trigger = t;
  if (st.trigger < 0) return;
  const ReactorScene scene{
      p, o, t - st.trigger, p.tempo, p.style, rot_y(I.yaw) * Vec3(0, 0, -1), rot_y(I.yaw) * Vec3(1, 0, 0), st};
  kReactions[p.class_index](scene, I);
}

}  // namespace

// ---------------------------------------------------------------- public pieces

Random::Random(uint64_t seed) : state_(splitmix64(seed) | 1) {}
uint64_t Random::next() {  // xorshift64*
  state_ ^= state_ >> 12;
  state_ ^= state_ << 25;
  state_ ^= state_ >> 27;
  return state_ * 0x2545F4914F6CDD1DULL;
}
double Random::uniform(double lo, double hi) { return lo + (hi - lo) * ((next() >> 11) * 0x1.0p-53); }
double Random::normal() {
  const double u = std::max(uniform(), 1e-300), v = uniform();
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * kPi * v);
}
int Random::integer(int n) { return static_cast<int>(uniform() * n) % n; }

Params sample_params(int class_index, uint64_t seed, const SynthOptions& options) {
  if (class_index < 0 || class_index >= kNumClasses)
    fail("synth", "unknown class index " + std::to_string(class_index));
  Random r(seed);
  Params p;
  p.class_index = class_index;
  p.style = r.integer(kStyles[class_index]);
  p.fps = options.fps;
  p.frames = options.frames;
  const double clip = options.frames / options.fps;
  const double stretch = std::clamp(clip / 2.0, 1.0, 2.0);  // Chi3D-length clips move slower
  p.tempo = r.uniform(0.8, 1.15) * stretch;
  p.onset = r.uniform(0.05, 0.3) * stretch;
  p.reaction_time = r.uniform(0.15, 0.4);
  const double stand = stand_distance(class_index);
  p.distance = stand > 0 ? r.uniform(std::max(0.6, stand), std::max(0.6, stand) + 0.5 * stretch) : r.uniform(1.0, 2.0);
  p.lateral = r.uniform(-0.12, 0.12);
  p.facing = r.uniform(-0.35, 0.35);
  p.amplitude = r.uniform(0.7, 1.3);
  p.actor_height = r.uniform(0.885, 0.91);
  p.reactor_height = r.uniform(0.885, 0.91);
  p.penetration = r.uniform(-0.02, 0.04);
  p.side = r.coin() ? 1 : -1;
  p.world_yaw = r.uniform(-kPi, kPi);
  p.world_x = r.uniform(-2, 2);
  p.world_z = r.uniform(-2, 2);
  p.noise_seed = r.next();
  return p;
}

DatasetEntry dataset_entry(uint64_t dataset_seed, int split, int64_t index) {
  if ((split != 0 && split != 1) || index < 0)
    fail("synth", "dataset_entry: split must be 0 or 1 and index at least 0, got " + std::to_string(split) + ", " +
                      std::to_string(index));
  const int c = static_cast<int>(index % kNumClasses);
  char key[32];
  std::snprintf(key, sizeof key, "N%06lldA%03d", static_cast<long long>(index), c + 1);
  return {c, Random(dataset_seed * 0x100000001B3ULL + (uint64_t(split) << 40) + uint64_t(index)).next(), key};
}

int64_t delay_frames(const Params& p) { return std::llround(p.reaction_time * p.fps); }

namespace {
// Frame loop shared by both persons: intentions from `script`, idle life, foot planning, then
// `after_feet` (overrides of the planner, may be empty), then the rig.
std::vector<Pose> animate(const Params& p, const Rig& rig, uint64_t noise_seed, double step_time,
                          const std::function<Intent(int64_t k, double t)>& script,
                          const std::function<void(double t, Intent&)>& after_feet) {
  Random noise(noise_seed);
  const Liveliness live(noise);
  Feet feet;
  std::vector<Pose> poses;
  poses.reserve(p.frames);
  const double dt = 1 / p.fps;
  for (int64_t k = 0; k < p.frames; ++k) {
    const double t = k * dt;
    Intent I = script(k, t);
    live.apply(t, I);
    feet.update(t, dt, step_time, I);
    if (after_feet) after_feet(t, I);
    poses.push_back(rig.solve(I));
  }
  return poses;
}
}  // namespace

std::vector<Pose> generate_actor(const Params& p, const Rig& rig) {
  const ActorPlan plan = plan_actor(p);
  return animate(
      p, rig, p.noise_seed, 0.32 * p.tempo,
      [&](int64_t, double t) {
        Intent I;
        I.pelvis_height = p.actor_height;
        actor_script(p, plan, t, I);
        return I;
      },
      [&](double t, Intent& I) { kick_foot(p, plan, t, I); });
}

std::vector<Pose> generate_reactor(const Params& p, const Rig& rig, const std::vector<Joints>& actor_joints) {
  DelayedView view(actor_joints, delay_frames(p));
  ReactorState state;
  return animate(p, rig, p.noise_seed ^ 0x5eed5eedULL, 0.3 * p.tempo,
                 [&](int64_t k, double t) {
                   view.at_frame(k);
                   Intent I = reactor_start(p);
                   reactor_script(p, t, state, view, I);
                   return I;
                 },
                 {});
}

torch::Tensor to_pair(const Params& p, const Rig& rig, const std::vector<Pose>& actor,
                      const std::vector<Pose>& reactor) {
  const int64_t T = static_cast<int64_t>(actor.size());
  auto pair = torch::zeros({T, kNumRows, 6});
  auto a = pair.accessor<float, 3>();
  const Mat3 world = rot_y(p.world_yaw);
  const Vec3 offset(p.world_x, 0, p.world_z);
  const Vec3 rest_pelvis = rig.rest()[0];
  for (int64_t k = 0; k < T; ++k) {
    for (int person = 0; person < 2; ++person) {
      const Pose& pose = person == 0 ? actor[k] : reactor[k];
      const int c = 3 * person;
      for (int j = 0; j < kNumJoints; ++j) {
        Vec3 r = pose.axis_angle[j];
        if (j == 0) {  // rigid transform of the scene: rotate the root orientation
          Eigen::AngleAxisd aa(world * pose.global[0]);
          r = aa.axis() * aa.angle();
        }
        for (int i = 0; i < 3; ++i) a[k][j][c + i] = static_cast<float>(r[i]);
      }
      const Vec3 pelvis = world * pose.joints[0] + offset;
      const Vec3 transl = pelvis - rest_pelvis;
      for (int i = 0; i < 3; ++i) a[k][kTranslationRow][c + i] = static_cast<float>(transl[i]);
    }
  }
  return pair;
}

}  // namespace arflow::synth

namespace arflow {

const std::vector<std::string>& synth_class_names() {
  static const std::vector<std::string> names = {"push", "punch",     "handshake", "hug", "wave",
                                                 "kick", "high_five", "hand_over", "bow", "point"};
  return names;
}

int synth_style_count(int class_index) { return synth::kStyles[class_index]; }

SynthSequence synth_sequence(int class_index, uint64_t seed, const SynthOptions& options) {
  static const synth::Rig rig(Skeleton::default_adult());
  const auto p = synth::sample_params(class_index, seed, options);
  const auto actor = synth::generate_actor(p, rig);
  std::vector<synth::Joints> seen;
  seen.reserve(actor.size());
  for (const auto& pose : actor) seen.push_back(pose.joints);
  const auto reactor = synth::generate_reactor(p, rig, seen);
  return {synth::to_pair(p, rig, actor, reactor), class_index, p.style, p.reaction_time, p.distance};
}

}  // namespace arflow

#include <filesystem>

#include "arflow/dataset.h"
#include "progress.h"

namespace arflow {

void write_synth_dataset(const std::string& dir, int64_t train, int64_t test, const SynthOptions& options) {
  if (train < 1 || test < 1) fail("synth", "train and test (sequence counts) must be at least 1");
  if (options.frames < 2) fail("synth", "frames must be at least 2");
  if (!(options.fps > 0)) fail("synth", "fps must be positive");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) fail(dir, "cannot create the folder (" + ec.message() + ")");
  const auto& classes = synth_class_names();
  Progress progress("synth", train + test);
  int64_t done = 0;
  for (int split = 0; split < 2; ++split) {
    const int64_t count = split == 0 ? train : test;
    std::vector<RawSequence> sequences;
    sequences.reserve(count);
    for (int64_t i = 0; i < count; ++i) {
      check_interrupted();
      const auto entry = synth::dataset_entry(options.seed, split, i);
      auto seq = synth_sequence(entry.class_index, entry.seed, options);
      sequences.push_back(
          {entry.key,
           seq.motion,
           entry.class_index,
           {{"style", double(seq.style)}, {"reaction_time_s", seq.reaction_time}, {"distance_m", seq.distance}}});
      progress.update(++done);
    }
    write_dataset(dir + (split == 0 ? "/synth_train.h5" : "/synth_test.h5"), classes, sequences);
  }
  progress.finish();
}

}  // namespace arflow
