// polyview core: what a batch tells people and machines while it runs. A progress bar with an
// ETA on stderr when it is a terminal; with --log json, one JSON object per line per event
// (frame started, written, skipped, failed) on the stream given; nothing otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

namespace pv {

enum class LogStyle { Auto, Json, Quiet };  // Auto: a bar when the stream is a terminal

class ProgressLog {
 public:
  ProgressLog(LogStyle style, std::FILE* stream);
  void begin(size_t frames);
  void frame_started(int frame, const std::string& output);
  void frame_written(int frame, const std::string& output, double seconds);
  void frame_skipped(int frame, const std::string& output, const std::string& why);
  void frame_failed(int frame, const std::string& output, const std::string& error);
  void end();

 private:
  void emit(const std::string& json_line);
  void draw_bar();
  LogStyle style_;
  std::FILE* stream_;
  bool bar_ = false;
  size_t total_ = 0, done_ = 0, rendered_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;  // frames are written on the writer thread
};

}  // namespace pv
