#include "parametrization/core/exception_status.hpp"

#include <new>
#include <string>

#include "parametrization/core/error.hpp"

namespace hf {

Status ExceptionStatus(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const NonFiniteOutput& x) {
    return Status::Make(StatusCode::kNumericalError, x.what());
  } catch (const InputError& x) {
    return Status::Make(StatusCode::kInvalidInput, (x.key().empty() ? "" : "key '" + x.key() + "': ") + x.what());
  } catch (const std::bad_alloc&) {
    return Status::Make(StatusCode::kFailure, "out of memory (std::bad_alloc)");
  } catch (const std::exception& x) {
    return Status::Make(StatusCode::kFailure, std::string("the analysis stopped with an exception: ") + x.what());
  } catch (...) {
    return Status::Make(StatusCode::kFailure, "the analysis stopped with an unknown exception");
  }
}

}  // namespace hf
