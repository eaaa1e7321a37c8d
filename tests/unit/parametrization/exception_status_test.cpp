// Exceptions that escape an analysis become the run's status (parametrization/core/exception_status.hpp).
#include "parametrization/core/exception_status.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "parametrization/core/error.hpp"

namespace hf {
namespace {

template <class E>
Status Of(const E& e) {
  return ExceptionStatus(std::make_exception_ptr(e));
}

TEST(ExceptionStatus, EachKindOfExceptionMapsToItsStatus) {
  // Reference: exception_status.hpp (the mapping table) and docs/conventions.md 8 (exit 3 for all
  // but invalid_input).
  const Status nf = Of(NonFiniteOutput("solid.vtu", "point field 'von_mises'", "point 4"));
  EXPECT_EQ(nf.code, StatusCode::kNumericalError);
  EXPECT_NE(nf.message.find("solid.vtu"), std::string::npos) << nf.message;
  EXPECT_NE(nf.message.find("von_mises"), std::string::npos) << nf.message;
  EXPECT_EQ(Of(std::bad_alloc()).code, StatusCode::kFailure);
  EXPECT_NE(Of(std::bad_alloc()).message.find("out of memory"), std::string::npos);
  const Status eig = Of(std::runtime_error("TridiagEigen: eigen decomposition failed"));
  EXPECT_EQ(eig.code, StatusCode::kFailure);
  EXPECT_NE(eig.message.find("TridiagEigen"), std::string::npos) << eig.message;
  EXPECT_EQ(Of(Error("x.cpp:1: broken")).code, StatusCode::kFailure);
  const Status in = Of(InputError("mesh.layers", "must be positive"));
  EXPECT_EQ(in.code, StatusCode::kInvalidInput);
  EXPECT_NE(in.message.find("mesh.layers"), std::string::npos) << in.message;
  EXPECT_EQ(Of(42).code, StatusCode::kFailure);
}

}  // namespace
}  // namespace hf
