#include "standoff/error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace standoff {

InputError::InputError(std::string_view field, std::string_view value, std::string_view allowed)
    : Error(fmt::format("{} = {}: {}", field, value, allowed)) {}

std::string format_value(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{}", value);
}

}  // namespace standoff
