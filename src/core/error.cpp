#include "softlight/error.hpp"

namespace softlight {

std::string InputError::describe() const {
  std::string out;
  if (!file_.empty()) {
    out += file_;
    if (line_ > 0) {
      out += ':';
      out += std::to_string(line_);
      if (column_ > 0) {
        out += ':';
        out += std::to_string(column_);
      }
    }
    out += ": ";
  }
  out += "error: ";
  out += what();
  return out;
}

}  // namespace softlight
