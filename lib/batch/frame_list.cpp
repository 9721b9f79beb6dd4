#include "batch/frame_list.h"

#include <charconv>
#include <set>

#include "core/error.h"
#include "core/resource_limits.h"

namespace pv {
namespace {

// A whole non-negative decimal integer, else -1.
long long parse_count(std::string_view text) {
  long long value = -1;
  if (text.empty() || text.size() > 9) return -1;  // frames stay far below int's range
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return -1;
  return value;
}

}  // namespace

std::vector<int> parse_frame_list(const std::string& text, const std::string& option) {
  auto fail = [&](const std::string& item, const std::string& why) -> void {
    throw InputError("", option,
                     "\"" + item + "\" " + why + " in \"" + text + "\"; expected N, A-B or A-B:STEP, comma-separated");
  };
  if (text.empty()) throw InputError("", option, "is empty; expected frames such as 0-99, 0-99:5 or 1,3,7-9");
  std::vector<int> frames;
  std::set<int> seen;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    start = comma + 1;
    if (item.empty()) fail(item, "is an empty item");
    std::string_view range = item;
    long long step = 1;
    if (const size_t colon = range.find(':'); colon != std::string_view::npos) {
      step = parse_count(range.substr(colon + 1));
      if (step <= 0) fail(item, "has a step that is not a whole number > 0");
      range = range.substr(0, colon);
    }
    long long first = -1, last = -1;
    if (const size_t dash = range.find('-', 1); dash != std::string_view::npos) {
      first = parse_count(range.substr(0, dash));
      last = parse_count(range.substr(dash + 1));
      if (first < 0 || last < 0) fail(item, "is not a range of whole numbers >= 0");
      if (last < first) fail(item, "ends before it starts");
    } else {
      if (step != 1) fail(item, "has a step but no range");
      first = last = parse_count(range);
      if (first < 0) fail(item, "is not a whole number >= 0");
    }
    // The job_items limit (a million frames by default, 11.5 hours at 24 fps): a typo like
    // 0-99999999 must neither allocate gigabytes nor take seconds to check for repeats.
    const long long limit = resource_limits().job_items;
    if (static_cast<long long>(frames.size()) + (last - first) / step + 1 > limit)
      fail(item, "makes more frames than " + limit_text("job_items", limit));
    for (long long f = first; f <= last; f += step) {
      if (!seen.insert(static_cast<int>(f)).second) fail(item, "repeats frame " + std::to_string(f));
      frames.push_back(static_cast<int>(f));
    }
    if (comma == text.size()) break;
  }
  return frames;
}

std::string describe_frames(const std::vector<int>& frames) {
  std::string out;
  for (size_t i = 0; i < frames.size();) {
    size_t j = i + 1;
    while (j < frames.size() && frames[j] == frames[j - 1] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(frames[i]);
    if (j - i > 1) out.append(1, '-').append(std::to_string(frames[j - 1]));  // not "-" + ...: GCC 12 -Wrestrict
    i = j;
  }
  return out;
}

}  // namespace pv
