// polyview batch: per-frame records. Next to every output, "<output>.record.json" says what made
// it (scene hash, polyview version, the sweep's values) and what it is (sha256, size), so a
// resumed or verified job can tell a finished frame from a missing, damaged or stale one.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pv {

struct FrameRecord {
  std::string polyview;    // version that wrote it
  std::string scene;       // scene file, as given
  std::string scene_hash;  // the frame's scene (overrides, sweep values and tracks applied)
  int frame = 0;
  nlohmann::json sweep = nlohmann::json::object();  // swept pointer -> value
  std::string output;                               // file name of the output (same folder)
  std::string sha256;                               // of the output's bytes, hex
  uint64_t bytes = 0;
  double seconds = 0.0;  // render + encode
  std::string written;   // UTC, ISO 8601
};

enum class FrameState { Complete, Missing, Damaged, Stale };
const char* frame_state_name(FrameState state);  // "complete" | "missing" | "damaged" | "stale"

std::string record_path(const std::string& output);

// Writes the record atomically (temporary file + rename). Throws RuntimeFailure on I/O errors.
void write_frame_record(const FrameRecord& record, const std::string& output);

// The record beside `output`, or nullopt when it is missing or unreadable.
std::optional<FrameRecord> read_frame_record(const std::string& output);

// Complete: the output and its record exist, the record names this scene hash and version, and the
// output's sha256 matches. Missing: no output or no record. Stale: made from another scene or
// version. Damaged: the bytes differ from the record, or the record is unreadable.
FrameState check_frame(const std::string& output, const std::string& scene_hash);

// Removes ".NAME.tmpPID" files beside the outputs (NAME = an output's or its record's file name)
// left by a killed process (PID no longer running). Each folder is read once.
void remove_stale_temporaries(const std::vector<std::string>& outputs);

}  // namespace pv
