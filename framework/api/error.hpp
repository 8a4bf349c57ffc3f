#pragma once
#include <stdexcept>
#include <string>

namespace coagulum {
// An error the user can act on: the message names the file, key and reason.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
}  // namespace coagulum
