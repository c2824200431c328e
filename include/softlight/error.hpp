// Errors thrown by softlight. Errors about input carry the file and, where known, the
// line and column (1-based; 0 means unknown), so the command can print
// `file:line:col: error: message`.
#pragma once

#include <stdexcept>
#include <string>

namespace softlight {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Bad input: a file, or a value passed through the API, that cannot be used.
class InputError : public Error {
 public:
  InputError(std::string file, int line, int column, const std::string& message)
      : Error(message), file_(std::move(file)), line_(line), column_(column) {}
  explicit InputError(const std::string& message) : InputError("", 0, 0, message) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  // "file:line:col: error: message", leaving out the parts that are unknown.
  std::string describe() const;

 private:
  std::string file_;
  int line_ = 0, column_ = 0;
};

// A request beyond a documented limit (image size, counts, memory). The GL front end
// reports it as GL_OUT_OF_MEMORY, as it does std::bad_alloc.
class LimitError : public Error {
 public:
  using Error::Error;
};

// An operating-system failure reading or writing a file or stream the input itself
// did not cause (a full disk, a missing output folder, permissions); the message names
// the path and the system's reason.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace softlight
