#include "batch/frame_record.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <memory>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_depth.h"
#include "core/file_hash.h"
#include "core/version.h"

namespace pv {

namespace fs = std::filesystem;

const char* frame_state_name(FrameState state) {
  switch (state) {
    case FrameState::Complete:
      return "complete";
    case FrameState::Missing:
      return "missing";
    case FrameState::Damaged:
      return "damaged";
    case FrameState::Stale:
      return "stale";
  }
  return "?";
}

std::string record_path(const std::string& output) { return output + ".record.json"; }

void write_frame_record(const FrameRecord& r, const std::string& output) {
  const nlohmann::json j = {{"polyview", r.polyview}, {"scene", r.scene}, {"scene_hash", r.scene_hash},
                            {"frame", r.frame},       {"sweep", r.sweep}, {"output", r.output},
                            {"sha256", r.sha256},     {"bytes", r.bytes}, {"seconds", r.seconds},
                            {"written", r.written}};
  write_text_atomically(record_path(output), j.dump(2) + "\n", "the record");
}

std::optional<FrameRecord> read_frame_record(const std::string& output) {
  std::ifstream in(record_path(output), std::ios::binary);
  if (!in) return std::nullopt;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (json_too_deep_at(text) != std::string::npos) return std::nullopt;  // not one we wrote
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    FrameRecord r;
    r.polyview = j.at("polyview").get<std::string>();
    r.scene = j.at("scene").get<std::string>();
    r.scene_hash = j.at("scene_hash").get<std::string>();
    r.frame = j.at("frame").get<int>();
    r.sweep = j.at("sweep");
    r.output = j.at("output").get<std::string>();
    r.sha256 = j.at("sha256").get<std::string>();
    r.bytes = j.at("bytes").get<uint64_t>();
    r.seconds = j.at("seconds").get<double>();
    r.written = j.at("written").get<std::string>();
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

FrameState check_frame(const std::string& output, const std::string& scene_hash) {
  std::error_code ec;
  if (!fs::is_regular_file(output, ec) || !fs::exists(record_path(output), ec)) return FrameState::Missing;
  const std::optional<FrameRecord> record = read_frame_record(output);
  if (!record) return FrameState::Damaged;
  if (record->scene_hash != scene_hash || record->polyview != kPolyviewVersion) return FrameState::Stale;
  const uintmax_t size = fs::file_size(output, ec);
  if (ec || size != record->bytes || sha256_file(output) != record->sha256) return FrameState::Damaged;
  return FrameState::Complete;
}

void remove_stale_temporaries(const std::vector<std::string>& outputs) {
  std::map<fs::path, std::set<std::string>> names;  // folder -> file names whose temporaries may go
  for (const std::string& output : outputs) {
    const fs::path path(output);
    std::set<std::string>& in_folder = names[path.parent_path().empty() ? fs::path(".") : path.parent_path()];
    in_folder.insert(path.filename().string());
    in_folder.insert(fs::path(record_path(output)).filename().string());
  }
  for (const auto& [folder, files] : names) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string file = it->path().filename().string();
      const size_t tmp = file.rfind(".tmp");
      if (file.size() < 2 || file[0] != '.' || tmp == std::string::npos || !files.count(file.substr(1, tmp - 1)))
        continue;
      const long pid = temporary_owner(file, file.substr(1, tmp - 1));
      if (pid < 0 || pid == ::getpid()) continue;
      if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // still running (or not ours to judge)
      std::error_code remove_ec;
      fs::remove(it->path(), remove_ec);
    }
  }
}

}  // namespace pv
