#pragma once
// The one error type of the DDS layer: creation of an entity failed. Services catch it in
// main(), print what() and exit non-zero (DESIGN.md section 6).
#include <stdexcept>
#include <string>

namespace usv::dds {

class DdsError : public std::runtime_error {
 public:
  explicit DdsError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace usv::dds
