// The channel registry (channels.hpp). The built-in channels are listed here, one line each, in
// the order of h; a channel's definition lives in its own source file.
#include <array>
#include <string_view>

#include "standoff/sensing/channels.hpp"

namespace standoff {

// Each built-in channel's source file defines one of these.
const MeasurementChannel& range_channel();
const MeasurementChannel& bearing_channel();
const MeasurementChannel& elevation_channel();
const MeasurementChannel& range_rate_channel();

namespace {

const std::array<const MeasurementChannel*, channel_count>& registered() {
  static const std::array<const MeasurementChannel*, channel_count> channels = {
      &range_channel(),
      &bearing_channel(),
      &elevation_channel(),
      &range_rate_channel(),
  };
  return channels;
}

}  // namespace

std::span<const MeasurementChannel* const> measurement_channels() { return registered(); }

const MeasurementChannel& measurement_channel(Channel channel) {
  return *registered()[static_cast<std::size_t>(channel)];
}

const MeasurementChannel* find_measurement_channel(std::string_view name) {
  for (const MeasurementChannel* channel : registered()) {
    if (channel->name() == name) return channel;
  }
  return nullptr;
}

std::string bias_sigma_key(const MeasurementChannel& channel) {
  std::string key(channel.sigma_key());
  const std::size_t at = key.find("_sigma_");
  return at == std::string::npos ? key + "_bias" : key.insert(at, "_bias");
}

}  // namespace standoff
