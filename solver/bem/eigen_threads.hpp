/// \file eigen_threads.hpp
/// \brief Eigen's own parallelism switched off for a scope (docs/conventions.md 9.7: Eigen's
/// parallel LU and GEMM lose on two cores against the OpenMP influence loops; dense solves and
/// products run on one thread), the caller's setting restored on exit.
#pragma once

#include <Eigen/Core>

namespace hf {

class ScopedEigenSingleThread {
 public:
  ScopedEigenSingleThread() : threads_(Eigen::nbThreads()) { Eigen::setNbThreads(1); }
  ~ScopedEigenSingleThread() { Eigen::setNbThreads(threads_); }
  ScopedEigenSingleThread(const ScopedEigenSingleThread&) = delete;
  ScopedEigenSingleThread& operator=(const ScopedEigenSingleThread&) = delete;

 private:
  int threads_;
};

}  // namespace hf
