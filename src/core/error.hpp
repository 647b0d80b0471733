#pragma once

#include <stdexcept>
#include <string>

namespace wmr {

/// Bad input from the user: a malformed scenario, trajectory file, model or argument.
/// The message is one line that names the file, the line and the key where they are known.
/// The command-line tool turns it into exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Another program that wmr drives (ffmpeg) failed, or wrote less than it was given: neither bad
/// input nor a fault of wmr's (a full disk, a missing codec). The command-line tool prints its
/// message as it is and exits with 1.
class ExternalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wmr
