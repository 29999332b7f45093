#include "specquad/core/errors.hpp"

namespace specquad {

int exit_code_for(const std::exception& e) {
  if (dynamic_cast<const InvalidInput*>(&e)) return kExitBadInput;
  if (dynamic_cast<const SolverError*>(&e)) return kExitNumerical;
  if (dynamic_cast<const IoError*>(&e)) return kExitIo;
  return kExitInternal;
}

}  // namespace specquad
