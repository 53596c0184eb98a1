#pragma once
/// The recordings in a folder, for recording lists: every `*.coxrec` file
/// summarised from its header and end marker (QuickSummary; a crashed file
/// is read whole once), cached by size and modification time so a list
/// costs one directory scan and a stat per file. Thread-safe.

#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "recording/summary.h"

namespace cox::recording {

class RecordingCatalog {
 public:
  explicit RecordingCatalog(std::string dir) : dir_(std::move(dir)) {}

  const std::string& dir() const { return dir_; }
  /// Every recording in the folder by file name, except `skip` (the file
  /// being written, whose live summary the writer has). A file that is not a
  /// recording is listed with its error in `problem`. A missing folder is empty.
  std::vector<RecordingSummary> List(const std::string& skip = "");

 private:
  struct Entry {
    uintmax_t size{0};
    std::filesystem::file_time_type mtime{};
    RecordingSummary summary;
  };

  std::string dir_;
  std::mutex mu_;
  std::map<std::string, Entry> cache_;  ///< by file name
};

}  // namespace cox::recording
