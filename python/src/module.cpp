// arflow._arflow: the library's calls for the Python package (python/arflow/__init__.py), torch
// tensors in and out, shared with the caller's PyTorch without a copy (Debian's python3-torch and
// our library link the same libtorch). The Python side converts numpy arrays and documents the API;
// here every call releases the GIL while the library computes, turns Ctrl-C into the library's
// interrupt (KeyboardInterrupt), and every library error into a Python exception with the
// command line's one-line message.
#include <torch/extension.h>

#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "arflow/bvh.h"
#include "arflow/checkpoint.h"
#include "arflow/dataset.h"
#include "arflow/errors.h"
#include "arflow/evaluate.h"
#include "arflow/generate.h"
#include "arflow/log.h"
#include "arflow/motion_file.h"
#include "arflow/npz.h"
#include "arflow/physics.h"
#include "arflow/recognizer.h"
#include "arflow/render.h"
#include "arflow/stream.h"
#include "arflow/version.h"
#ifdef ARFLOW_WITH_SYNTH
#include "synth.h"
#endif

namespace py = pybind11;
using namespace arflow;

namespace {

// f() with the GIL released and Ctrl-C turned into the library's interrupt flag; a Ctrl-C that
// came too late for the library to see it still raises KeyboardInterrupt (Interrupted).
template <class F>
auto compute(F&& f) {
  py::gil_scoped_release release;
  InterruptScope scope;
  auto result = f();
  check_interrupted();
  return result;
}

// torch's default CPU generator, seeded for one call and then put back, so that a call's random
// numbers depend on its seed alone and the caller's own stream is left as it was.
class SeededCall {
 public:
  explicit SeededCall(uint64_t seed) : generator_(at::detail::getDefaultCPUGenerator()) {
    {
      std::lock_guard<std::mutex> lock(generator_.mutex());
      state_ = generator_.get_state();
    }
    torch::manual_seed(seed);
  }
  ~SeededCall() {
    std::lock_guard<std::mutex> lock(generator_.mutex());
    generator_.set_state(state_);
  }

 private:
  at::Generator generator_;
  at::Tensor state_;
};

// A motion from Python: float32, CPU, contiguous, finite, its last two dims [56,3] or [56,6] and
// `dims` of them in all (any of them when `dims` is empty). UserError naming `what` otherwise.
torch::Tensor checked_motion(const torch::Tensor& motion, const std::string& what, std::vector<int64_t> dims,
                             std::vector<int64_t> channels = {3, 6}) {
  const auto shape = c10::str(motion.sizes());
  bool rank_ok = dims.empty();
  for (auto d : dims) rank_ok = rank_ok || motion.dim() == d;
  bool channels_ok = false;
  for (auto c : channels) channels_ok = channels_ok || (motion.dim() >= 2 && motion.size(-1) == c);
  if (!rank_ok || !channels_ok || motion.size(-2) != kNumRows)
    fail_field(what, "has shape " + shape + "; see the docstring for the shapes it takes");
  if (!motion.is_floating_point())
    fail_field(what, "must hold floating-point numbers, not " + std::string(c10::toString(motion.scalar_type())));
  auto out = motion.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  if (!torch::isfinite(out).all().item<bool>()) fail_field(what, "holds NaN or Inf");
  return out;
}

// What a Python caller asks of a sampling call: the values (None = the run's own default, as the
// command line's flags that were not given) resolved against run `dir`.
struct SamplingRequest {
  SamplingSettings settings;
  GivenSampling given;
};
SamplingRequest sampling_request(int steps, const std::optional<std::string>& guidance, double lambda_pene, double zeta,
                                 double zeta_touch, double w, double lambda_foot, std::optional<double> beta,
                                 std::optional<double> beta_correlation, const std::string& x0_from,
                                 std::optional<double> smoothing, std::optional<bool> foot_lock) {
  SamplingRequest r;
  auto& s = r.settings;
  s.steps = steps;
  if (guidance) s.guidance = *guidance;
  s.lambda_pene = lambda_pene, s.zeta = zeta, s.zeta_touch = zeta_touch, s.w = w, s.lambda_foot = lambda_foot;
  if (beta) s.beta = *beta;
  if (beta_correlation) s.beta_correlation = *beta_correlation;
  s.x0_from = x0_from;
  if (smoothing) s.smoothing = *smoothing;
  if (foot_lock) s.foot_lock = *foot_lock;
  r.given = {guidance.has_value(), beta.has_value(), beta_correlation.has_value(), smoothing.has_value(),
             foot_lock.has_value()};
  return r;
}
GenerateOptions resolve(const SamplingRequest& r, bool reverse, const Config& run, const std::string& dir,
                        const Skeleton& skeleton) {
  auto g = generate_options(r.settings, reverse);
  g.skeleton = skeleton;
  fit_sampling_to_run(g, r.given, run, dir);
  return g;
}

#define SAMPLING_ARGS                                                                                          \
  py::arg("steps") = 5, py::arg("guidance") = py::none(), py::arg("lambda_pene") = 2.0, py::arg("zeta") = 0.5, \
  py::arg("zeta_touch") = 0.0, py::arg("w") = 0.7, py::arg("lambda_foot") = 0.0, py::arg("beta") = py::none(), \
  py::arg("beta_correlation") = py::none(), py::arg("x0_from") = "eq11", py::arg("smoothing") = py::none(),    \
  py::arg("foot_lock") = py::none()

// A loaded run folder: the partner model, and the streaming engine once a reactor asks for it.
class Model {
 public:
  Model(std::string dir, std::string device, std::string smplx, const std::string& weights)
      : dir_(std::move(dir)), device_(std::move(device)), skeleton_(load_skeleton(smplx)) {
    engine_options_.weights = parse_weight_format(weights);
    model_ = compute([&] { return load_model(dir_, device_, engine_options_.weights); });
  }
  const std::string& dir() const { return dir_; }
  std::string config_json() const { return to_json(model_->config()).dump(); }
  int64_t step() const { return model_->step(); }
  std::string describe() const { return model_->describe(); }

  // actor [T,56,3], [B,T,56,3] or a pair [T,56,6] -> pairs in the file layout: [T,56,6], [K,T,56,6]
  // (count K > 1), [B,T,56,6] or [B,K,T,56,6] (batch and count > 1): what `arflow sample` writes.
  torch::Tensor sample(const torch::Tensor& actor, const SamplingRequest& request, int count, bool reverse,
                       uint64_t seed, int label) const {
    if (count < 1 || count > 10000) fail_field("count", "must be in [1, 10000]");
    auto input = checked_motion(actor, "actor", {3, 4});
    if (input.dim() == 4 && input.size(-1) != 3) fail_field("actor", "a batch is of persons [B,T,56,3]");
    const int classes = model_->config().model.num_classes;
    if (classes > 0 && (label < 0 || label >= classes))
      fail_field("label", "this model is label-conditioned: give label 0.." + std::to_string(classes - 1));
    const auto options = resolve(request, reverse, model_->config(), dir_, skeleton_);
    auto known = input.size(-1) == 6 ? input.narrow(-1, reverse ? 3 : 0, 3).contiguous() : input;
    return compute([&] {
      SeededCall seeded(seed);
      auto pairs_of = [&](const torch::Tensor& person) {  // [T,56,3] -> [K,T,56,6]
        auto partner = generate_partner(*model_, person, count, options, label);
        auto k = person.unsqueeze(0).expand_as(partner);
        return reverse ? torch::cat({partner, k}, -1) : torch::cat({k, partner}, -1);
      };
      if (known.dim() == 3) {
        auto pairs = pairs_of(known);
        return count == 1 ? pairs[0].contiguous() : pairs.contiguous();
      }
      std::vector<torch::Tensor> each;
      for (int64_t b = 0; b < known.size(0); ++b) each.push_back(pairs_of(known[b]));
      auto pairs = torch::stack(each);  // [B,K,T,56,6]
      return count == 1 ? pairs.select(1, 0).contiguous() : pairs.contiguous();
    });
  }

  std::shared_ptr<const StreamEngine> engine() {
    if (!engine_) engine_ = compute([&] { return StreamEngine::load(dir_, device_, engine_options_); });
    return engine_;
  }
  const PartnerModel& partner_model() const { return *model_; }
  const Skeleton& skeleton() const { return skeleton_; }

 private:
  std::string dir_, device_;
  Skeleton skeleton_;
  std::unique_ptr<PartnerModel> model_;
  std::shared_ptr<const StreamEngine> engine_;
  EngineOptions engine_options_;
};

// A streaming session (stream.h): push one frame of the known person, get the partner's frame.
class PyReactor {
 public:
  PyReactor(Model& model, const SamplingRequest& request, bool reverse, int64_t context, int64_t fade, uint64_t seed,
            int label) {
    auto engine = model.engine();
    StreamOptions o;
    o.generate = resolve(request, reverse, engine->run().config, model.dir(), model.skeleton());
    o.context = context;
    o.fade = fade;
    o.seed = seed;
    o.label = label;
    reactor_ = std::make_unique<Reactor>(std::move(engine), o);
  }
  // The GIL is released while a frame runs, so two Python threads could push into one session at
  // once: each session's lock makes them take turns (taken with the GIL released: no deadlock).
  torch::Tensor push(const torch::Tensor& frame) {
    auto f = checked_motion(frame, "frame", {2}, {3});
    return compute([&] {
      std::lock_guard<std::mutex> lock(mutex_);
      return reactor_->push(f);
    });
  }
  static torch::Tensor push_batch(const std::vector<PyReactor*>& sessions, const torch::Tensor& frames) {
    auto f = checked_motion(frames, "frames", {3}, {3});
    if (f.size(0) != int64_t(sessions.size()))
      fail_field("frames",
                 "has " + std::to_string(f.size(0)) + " frames for " + std::to_string(sessions.size()) + " sessions");
    std::vector<Reactor*> reactors;
    for (auto* s : sessions) reactors.push_back(s->reactor_.get());
    std::vector<PyReactor*> ordered(sessions);  // locked in one order by every caller: no deadlock
    std::sort(ordered.begin(), ordered.end());
    ordered.erase(std::unique(ordered.begin(), ordered.end()), ordered.end());  // a repeat: push_batch refuses it
    return compute([&] {
      std::vector<std::unique_lock<std::mutex>> locks;
      for (auto* s : ordered) locks.emplace_back(s->mutex_);
      return Reactor::push_batch(reactors, f);
    });
  }
  void reset() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    reactor_->reset();
  }
  int64_t frames() const { return reactor_->frames(); }
  int64_t context() const { return reactor_->context(); }

 private:
  std::unique_ptr<Reactor> reactor_;
  std::mutex mutex_;
};

// Joints of a person [T,56,3] ([...,T,55,3]) or a pair [...,T,56,6] ([...,T,2,55,3]), as `arflow fk`.
torch::Tensor fk(const torch::Tensor& motion, const std::string& smplx) {
  auto m = checked_motion(motion, "motion", {});
  const auto skeleton = load_skeleton(smplx);
  return compute([&] { return m.size(-1) == 3 ? person_joints(skeleton, m) : pair_joints(skeleton, m); });
}

// physical_metrics of pairs [T,56,6] or [N,T,56,6] (person 1, the reactor, is the one whose skate
// and jitter count, as `arflow eval` counts the generated person's).
py::dict physics_metrics(const torch::Tensor& pair, const std::string& smplx) {
  auto p = checked_motion(pair, "pair", {3, 4}, {6});
  if (p.dim() == 3) p = p.unsqueeze(0);
  const auto skeleton = load_skeleton(smplx);
  const auto m = compute([&] { return physical_metrics(pair_joints(skeleton, p).permute({0, 2, 1, 3, 4})); });
  py::dict d;
  d["iv_cm3"] = m.iv_cm3;
  d["if_percent"] = m.if_percent;
  d["skate_cm"] = m.skate_cm;
  d["jitter_mm"] = m.jitter_mm;
  d["frames"] = m.frames;
  return d;
}

// key -> motion [T,56,6] of every sequence, in the file's order; classes and labels beside.
py::tuple read_h5(const std::string& path, bool skip_bad) {
  const auto data = compute([&] { return read_dataset(path, Flavour::Auto, skip_bad); });
  py::list keys, motions, labels;
  for (const auto& s : data.sequences) {
    keys.append(s.key);
    motions.append(s.motion);
    labels.append(s.label);
  }
  return py::make_tuple(keys, motions, labels, data.classes);
}

py::tuple read_bvh_file(const std::string& path, const std::string& smplx) {
  const auto skeleton = load_skeleton(smplx);
  const auto m = compute([&] { return read_bvh(path, skeleton); });
  return py::make_tuple(m.person, m.frame_time_s > 0 ? 1.0 / m.frame_time_s : 0.0);
}

void write_bvh_file(const std::string& path, const torch::Tensor& person, double fps, const std::string& smplx) {
  auto p = checked_motion(person, "person", {3}, {3});
  if (!(fps > 0)) fail_field("fps", "must be positive");
  const auto skeleton = load_skeleton(smplx);
  compute([&] {
    write_bvh(path, p, skeleton, fps);
    return 0;
  });
}

void export_npz(const std::string& path, const torch::Tensor& motion, const std::string& person) {
  auto m = checked_motion(motion, "motion", {3});
  compute([&] {
    write_npz(path, smplx_arrays_of(m, person));
    return 0;
  });
}

// `arflow eval --json`'s object, as a JSON string: recognizer-free (needs train) or the paper's
// protocol (with a recognizer).
std::string evaluate(const Model& model, const std::string& test, const std::optional<std::string>& recognizer,
                     const std::optional<std::string>& train, const std::optional<std::string>& reference,
                     const std::optional<std::string>& alone_recognizer, const SamplingRequest& request, bool reverse,
                     int samples, int repeats, int halves, uint64_t seed, bool skip_bad) {
  const auto options = resolve(request, reverse, model.partner_model().config(), model.dir(), model.skeleton());
  if (!recognizer && !train)
    fail_field("train", "is needed without a recognizer (the reference distribution and the baselines)");
  if (samples < 0) fail_field("samples", "must be 0 (the default) or more");
  if (repeats < 1) fail_field("repeats", "must be 1 or more");
  if (halves < 0) fail_field("halves", "must be 0 (none) or more");
  if (alone_recognizer && !recognizer) fail_field("alone_recognizer", "needs recognizer (the paper's protocol)");
  return compute([&] {
    const auto test_data = read_dataset(test, Flavour::Auto, skip_bad);
    std::unique_ptr<RawDataset> train_data, reference_data;
    if (train) train_data = std::make_unique<RawDataset>(read_dataset(*train, Flavour::Auto, skip_bad));
    if (reference) reference_data = std::make_unique<RawDataset>(read_dataset(*reference, Flavour::Auto, skip_bad));
    if (!recognizer) {
      EvalOptions o;
      if (samples > 0) o.samples = samples;  // else EvalOptions' default
      o.generate = options;
      o.seed = seed;
      o.halves = halves;
      o.reference_set = reference_data.get();
      return to_json(evaluate_generation(model.partner_model(), test_data, *train_data, model.skeleton(), o)).dump();
    }
    const auto r = Recognizer::load(*recognizer);
    std::optional<Recognizer> alone;
    if (alone_recognizer) alone = Recognizer::load(*alone_recognizer);
    RecognitionEvalOptions o;
    if (samples > 0) o.samples = samples;  // else RecognitionEvalOptions' default
    o.repeats = repeats;
    o.halves = halves;
    o.reference = reference_data.get();
    o.alone_recognizer = alone ? &*alone : nullptr;
    o.seed = seed;
    o.generate = options;
    return to_json(evaluate_recognition(model.partner_model(), r, test_data, train_data.get(), model.skeleton(), o))
        .dump();
  });
}

// The HTML viewer (`arflow render --out X.html`): pairs [T,56,6], each under its name.
void write_viewer_page(const std::string& path, const std::vector<std::string>& names,
                       const std::vector<torch::Tensor>& pairs, const std::string& title, double fps,
                       const std::string& smplx) {
  if (names.size() != pairs.size() || pairs.empty())
    fail_field("motions", "give one name for each pair, and one pair or more");
  std::vector<ViewerMotion> motions;
  for (size_t i = 0; i < pairs.size(); ++i) motions.push_back({names[i], checked_motion(pairs[i], names[i], {3}, {6})});
  const auto skeleton = load_skeleton(smplx);
  compute([&] {
    write_viewer(path, motions, skeleton, fps, title);
    return 0;
  });
}

#ifdef ARFLOW_WITH_SYNTH
// One pair of the synthetic benchmark (docs/synthetic_benchmark.md): (pair [T,56,6], class, style).
py::tuple benchmark_pair(int class_index, uint64_t seed, int64_t frames) {
  const auto& names = synth_class_names();
  if (class_index < 0 || class_index >= int(names.size()))
    fail_field("class_index", "is 0.." + std::to_string(names.size() - 1));
  if (frames < 2 || frames > 100000) fail_field("frames", "must be in [2, 100000]");
  SynthOptions o;
  o.frames = frames;
  const auto s = compute([&] { return synth_sequence(class_index, seed, o); });
  return py::make_tuple(s.motion, names[class_index], s.style);
}
#endif

py::dict default_sampling() {
  const SamplingSettings s;
  return py::dict(py::arg("steps") = s.steps, py::arg("guidance") = s.guidance, py::arg("lambda_pene") = s.lambda_pene,
                  py::arg("zeta") = s.zeta, py::arg("zeta_touch") = s.zeta_touch, py::arg("w") = s.w,
                  py::arg("lambda_foot") = s.lambda_foot, py::arg("beta") = s.beta,
                  py::arg("beta_correlation") = s.beta_correlation, py::arg("x0_from") = s.x0_from,
                  py::arg("smoothing") = s.smoothing, py::arg("foot_lock") = s.foot_lock);
}

}  // namespace

PYBIND11_MODULE(_arflow, m) {
  m.doc() = "arflow's C++ library (the package arflow documents and wraps it)";
  m.attr("__version__") = ARFLOW_VERSION;
  // FileNotFoundError for a missing file, ValueError for every other bad input, KeyboardInterrupt
  // for Ctrl-C, each with the library's message ("<file>: ..." or "<field>: ...").
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileNotFound& e) {
      PyErr_SetString(PyExc_FileNotFoundError, e.what());
    } catch (const UserError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });

  // The library's warnings become Python warnings (UserWarning) and its notes records of the
  // logger "arflow" (log.h), from whichever thread logs; after the interpreter is gone, stderr.
  set_log_sink([](LogLevel level, const std::string& message) {
    if (!Py_IsInitialized()) {
      std::fprintf(stderr, "arflow: %s%s\n", level == LogLevel::Warning ? "warning: " : "", message.c_str());
      return;
    }
    py::gil_scoped_acquire gil;
    try {
      if (level == LogLevel::Warning)
        py::module_::import("warnings").attr("warn")(message, py::handle(PyExc_UserWarning), 2);
      else
        py::module_::import("logging").attr("getLogger")("arflow").attr("info")(message);
    } catch (py::error_already_set& e) {  // a warnings filter set to "error": it cannot be raised from here
      e.discard_as_unraisable("arflow's log sink");
    }
  });
  py::module_::import("atexit").attr("register")(py::cpp_function([] { set_log_sink(nullptr); }));

  py::class_<SamplingRequest>(m, "SamplingRequest").def(py::init(&sampling_request), SAMPLING_ARGS);
  m.def("default_sampling", &default_sampling);

  py::class_<Model>(m, "Model")
      .def(py::init<std::string, std::string, std::string, std::string>(), py::arg("run_dir"),
           py::arg("device") = "cpu", py::arg("smplx") = "", py::arg("weights") = "fp32")
      .def_property_readonly("dir", &Model::dir)
      .def_property_readonly("config_json", &Model::config_json)
      .def_property_readonly("step", &Model::step)
      .def_property_readonly("description", &Model::describe)
      .def("sample", &Model::sample, py::arg("actor"), py::arg("sampling"), py::arg("count"), py::arg("reverse"),
           py::arg("seed"), py::arg("label"));

  py::class_<PyReactor>(m, "Reactor")
      .def(py::init<Model&, const SamplingRequest&, bool, int64_t, int64_t, uint64_t, int>(), py::arg("model"),
           py::arg("sampling"), py::arg("reverse"), py::arg("context"), py::arg("fade"), py::arg("seed"),
           py::arg("label"), py::keep_alive<1, 2>())
      .def("push", &PyReactor::push, py::arg("frame"))
      .def_static("push_batch", &PyReactor::push_batch, py::arg("sessions"), py::arg("frames"))
      .def("reset", &PyReactor::reset)
      .def_property_readonly("frames", &PyReactor::frames)
      .def_property_readonly("context", &PyReactor::context);

  m.def("fk", &fk, py::arg("motion"), py::arg("smplx") = "");
  m.def("physics_metrics", &physics_metrics, py::arg("pair"), py::arg("smplx") = "");
  m.def("read_h5", &read_h5, py::arg("path"), py::arg("skip_bad") = false);
  m.def("read_bvh", &read_bvh_file, py::arg("path"), py::arg("smplx") = "");
  m.def("write_bvh", &write_bvh_file, py::arg("path"), py::arg("person"), py::arg("fps"), py::arg("smplx") = "");
  m.def("export_npz", &export_npz, py::arg("path"), py::arg("motion"), py::arg("person") = "both");
  m.def("write_viewer", &write_viewer_page, py::arg("path"), py::arg("names"), py::arg("pairs"), py::arg("title"),
        py::arg("fps"), py::arg("smplx") = "");
#ifdef ARFLOW_WITH_SYNTH
  m.def("benchmark_pair", &benchmark_pair, py::arg("class_index"), py::arg("seed"), py::arg("frames"));
  m.def("benchmark_classes", &synth_class_names);
#endif
  m.def("evaluate", &evaluate, py::arg("model"), py::arg("test"), py::arg("recognizer"), py::arg("train"),
        py::arg("reference"), py::arg("alone_recognizer"), py::arg("sampling"), py::arg("reverse"), py::arg("samples"),
        py::arg("repeats"), py::arg("halves"), py::arg("seed"), py::arg("skip_bad"));
}
