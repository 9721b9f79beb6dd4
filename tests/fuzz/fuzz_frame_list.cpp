// Harness: a --frames list ("0-99:5", "1,3,7-9") parsed, and described back for the log.

#include "batch/frame_list.h"
#include "core/error.h"
#include "fuzz_entry.h"

namespace pv::fuzz {

void feed_frame_list(const std::uint8_t* data, std::size_t size) {
  try {
    describe_frames(parse_frame_list(std::string(data, data + size)));
  } catch (const InputError&) {
  }
}

}  // namespace pv::fuzz

PV_FUZZ_TARGET(pv::fuzz::feed_frame_list)
