// Errors that come from bad input: a file, the key (or line, or offset) in it, and the reason.
// Loaders throw InputError; programs print "error: FILE: KEY: reason" and exit with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace singletrack {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string reason)
      : std::runtime_error(file + ": " + key + ": " + reason),
        file_(std::move(file)),
        key_(std::move(key)),
        reason_(std::move(reason)) {}

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string key_;
  std::string reason_;
};

}  // namespace singletrack
