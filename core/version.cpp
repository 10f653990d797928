// Version string from git, refreshed at every build (cmake/version_header.cmake).
#include "core/version.hpp"

#include "shaker_version_string.hpp"  // generated: SHAKER_VERSION_STRING
namespace shaker {
std::string version() { return SHAKER_VERSION_STRING; }
}  // namespace shaker
