#include "optimizer/core/replay_problem.hpp"

#include <chrono>

namespace hf {

ReplayProblem::ReplayProblem(Problem& inner, std::string run, std::vector<RecordedEvaluation> recorded,
                             std::function<void(const RecordedEvaluation&)> sink)
    : inner_(inner), run_(std::move(run)), recorded_(std::move(recorded)), sink_(std::move(sink)) {}

Status ReplayProblem::Evaluate(const Eigen::VectorXd& x, bool with_gradients, Evaluation* out) {
  const std::size_t k = sequence_.size();
  if (!diverged_ && k < recorded_.size()) {
    const RecordedEvaluation& r = recorded_[k];
    const bool same = r.with_gradients == with_gradients && r.x.size() == x.size() && (r.x.array() == x.array()).all() &&
                      r.values.g.size() == out->g.size() && r.values.h.size() == out->h.size();
    if (same) {
      ++replayed_;
      const bool had = out->has_gradients;
      *out = r.values;
      out->has_gradients = had;
      if (!with_gradients) {
        out->grad_f = Eigen::VectorXd();
        out->jac_g = Eigen::MatrixXd();
        out->jac_h = Eigen::MatrixXd();
      }
      sequence_.push_back(r);
      return r.status;
    }
    diverged_ = true;
  }
  const auto t0 = std::chrono::steady_clock::now();
  RecordedEvaluation rec;
  rec.run = run_;
  rec.index = static_cast<int>(k);
  rec.x = x;
  rec.with_gradients = with_gradients;
  rec.status = inner_.Evaluate(x, with_gradients, out);
  rec.values = *out;
  rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++computed_;
  sequence_.push_back(rec);
  if (sink_) sink_(rec);
  return rec.status;
}

}  // namespace hf
